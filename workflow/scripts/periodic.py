"""Periodic orbits of one design on one pair by shooting (bogiesim.stability.periodic.periodic_job), started
from the brute-force cycles the bifurcation job stored in its artefact's metadata, within the config's point
budget and wall-time cap; one row per orbit with its Floquet verdict and converged/reason, and the per-branch
summary (status, why it ended, Newton's reason) in the metadata."""

import json

from bogiesim.artefacts import read_table, script_logging, write_table
from bogiesim.contact.geometry import ContactTable
from bogiesim.stability.designs import design_vehicle
from bogiesim.stability.periodic import periodic_job, periodic_settings_from_config
from bogiesim.vehicle.run import table_arrays

log = script_logging(snakemake.log[0])
design, pair = snakemake.wildcards.design, snakemake.wildcards.pair
settings = periodic_settings_from_config({"stability": dict(snakemake.params.stability)})
table3 = read_table(snakemake.input.table3)[0] if "table3" in snakemake.input.keys() else None
reference = {design: snakemake.params.design} if snakemake.params.design else {}
params = design_vehicle(snakemake.params.vehicle, design, reference, table3)
wr = table_arrays(ContactTable.from_frame(*read_table(snakemake.input.table)), params, pair)
_, meta = read_table(snakemake.input.branches)
starts = json.loads(meta.get("cycle_starts", "{}"))
log.info("%s %s: shooting from %s (budget %d orbits per branch, %.0f s)", design, pair,
         {k: round(v["speed_m_per_s"] * 3.6, 2) for k, v in starts.items()} or "no brute-force cycle",
         settings.max_points, settings.max_wall_s)  # fmt: skip
orbits, info = periodic_job(params, wr, starts, settings, design, pair, log=log.info)
write_table(orbits, snakemake.output[0], {"branches": json.dumps(info), "design": design, "pair": pair})
n_conv = int(orbits["converged"].astype(bool).sum()) if len(orbits) else 0
log.info("%s %s: %d orbits, %d converged", design, pair, len(orbits), n_conv)
