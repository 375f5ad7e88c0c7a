"""Wear campaign of one design (bogiesim.wear.campaign), resumable per step -> summary, depth, profiles and
distributions tables and the worn profiles as CSV and SIMPACK .prw files."""

from pathlib import Path

import numba

from bogiesim.artefacts import read_table, script_logging
from bogiesim.stability.designs import resolve_design
from bogiesim.wear.campaign import (
    CampaignSetup,
    CampaignStopped,
    checkpoint_for,
    run_campaign,
    stored_steps,
    write_campaign,
)

log = script_logging(snakemake.log[0])
numba.set_num_threads(snakemake.threads)
name = snakemake.wildcards.design
table3 = read_table(snakemake.input.table3)[0] if "table3" in snakemake.input.keys() else None
# a Table 3 design comes with its config values; a representative ({} here) from the clustering's Table 3
reference = {name: snakemake.params.design} if snakemake.params.design else {}
x = resolve_design(name, reference, table3)
setup = CampaignSetup.from_config(dict(snakemake.params.config))
results = Path(snakemake.output.summary).parents[2]  # <results>/wear/<design>/summary.parquet
ckpt = checkpoint_for(results / ".state" / "wear", setup, x, name)
log.info("wear campaign of design %s (code %s), state %s", name, snakemake.params.code, ckpt.path)
try:
    recs = run_campaign(setup, x, checkpoint=ckpt, resume=True, label=f"wear {name}").records
    stopped = ""
except CampaignStopped as exc:
    # a bad step ends this design's campaign, not the whole run: the finished steps are the artefacts,
    # with the reason in their metadata (the campaign's state stays in the checkpoint)
    recs = stored_steps(ckpt)
    stopped = str(exc)
    log.error("campaign of design %s stopped: %s; artefacts hold its %d finished steps", name, exc,
              len(recs) - 1)  # fmt: skip
out = snakemake.output
paths = {k: getattr(out, k) for k in ("summary", "depth", "profiles", "distributions", "files")}
write_campaign(recs, setup, paths, name, stopped, stem=f"wheel_{name}")
last = recs[-1]
log.info(
    "design %s: %d steps, max depth %.4f mm, width %.1f mm, conicity %.4f at %.0f km%s",
    name,
    last.step,
    last.max_depth * 1e3,
    last.width * 1e3,
    last.conicity,
    last.distance / 1e3,
    f" (stopped: {stopped})" if stopped else "",
)
