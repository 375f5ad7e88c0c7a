"""Bifurcation branches and critical speeds of one design on one pair (bogiesim.stability.bifurcation):
both brute-force branches, the fold and loss-of-stability bisections and the ramps; every finished run kept
in a bogiesim.state.Checkpoint under <results>/.state/stability/ (a killed job resumes); progress in the
log. The artefact's metadata carries the summary and the brute-force cycles (full end states) the periodic
job starts its shooting from."""

import json
from pathlib import Path

from bogiesim.artefacts import read_table, script_logging, write_table
from bogiesim.contact.conicity import equivalent_conicity
from bogiesim.contact.geometry import ContactTable
from bogiesim.parallel import Progress
from bogiesim.stability.bifurcation import bifurcation, run_count, settings_from_config
from bogiesim.stability.designs import design_vehicle
from bogiesim.state import Checkpoint
from bogiesim.vehicle.run import table_arrays

log = script_logging(snakemake.log[0])
design, pair = snakemake.wildcards.design, snakemake.wildcards.pair
stab = {**snakemake.params.stability, "pairs": [pair]}
settings = settings_from_config(
    {"stability": stab, "simulation": snakemake.params.simulation, "pairs": {pair: {}}}
)
table3 = read_table(snakemake.input.table3)[0] if "table3" in snakemake.input.keys() else None
# a Table 3 design comes with its config values; a representative ({} here) from the clustering's Table 3
reference = {design: snakemake.params.design} if snakemake.params.design else {}
params = design_vehicle(snakemake.params.vehicle, design, reference, table3)
# the linear model's conicity is EN 15302's, from the rigid table; the runs use stability.contact_model's
rigid = ContactTable.from_frame(*read_table(snakemake.input.table))
lam = equivalent_conicity(rigid, settings.conicity_amplitude, r0=snakemake.params.r0_m)
wr = table_arrays(ContactTable.from_frame(*read_table(snakemake.input.run_table)), params, pair)
out = Path(snakemake.output[0])
key = Checkpoint.key_for(
    {k: v for k, v in snakemake.params.items()},
    ["bogiesim.stability.bifurcation"],
    table=snakemake.input.run_table,
)
ckpt = Checkpoint(out.parent.parent / ".state" / "stability" / f"{design}_{pair}", key)
progress = Progress(run_count(settings), desc=f"bifurcation {design} {pair}", unit="run", every_s=20.0,
                    logger=log)  # fmt: skip
branches, summary = bifurcation(params, wr, settings, lam, design, pair, checkpoint=ckpt, progress=progress)
starts = branches.attrs.get("cycle_starts", {})
meta = {"summary": json.dumps(summary), "design": design, "pair": pair, "cycle_starts": json.dumps(starts)}
write_table(branches, out, meta)
ckpt.clear()
log.info("%s %s: conicity %.4f, %s", design, pair, lam, json.dumps(summary))
