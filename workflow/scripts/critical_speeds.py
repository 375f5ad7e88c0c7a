"""Critical-speed table (per design and pair: the linear critical speed on the equivalent cone; the fold of
the large branch with its bracket and the check halving; the small kick's loss of stability; the bifurcation
type from the two with its reason and the hysteresis; the ramp's estimate, rate and lag; the amplitude at
the top speed; the shooting's orbits, fold and per-branch status) from the branch tables' summaries and the
periodic tables' metadata."""

import json

import pandas as pd

from bogiesim.artefacts import read_table, script_logging, write_table
from bogiesim.stability.bifurcation import critical_speed_table
from bogiesim.stability.periodic import shooting_summary

log = script_logging(snakemake.log[0])
rows = {}
for p in snakemake.input.branches:
    s = json.loads(read_table(p)[1]["summary"])
    rows[(s["design"], s["pair"])] = s
for p in snakemake.input.periodic:
    orbits, meta = read_table(p)
    key = (meta["design"], meta["pair"])
    rows[key].update(shooting_summary(orbits, json.loads(meta["branches"])))
table = critical_speed_table(pd.DataFrame(list(rows.values())))
write_table(table, snakemake.output[0])
for r in table.itertuples():
    log.info("%s %s: linear (cone) %.1f km/h; fold %.2f-%.2f km/h (%s, halving changes it %.2f km/h); "
             "small kick grows from %.2f-%.2f km/h; %s (%s); ramp %.1f km/h at %.3g km/h/s (lag %.2f km/h); "
             "shooting %d orbits (%d unstable): %s", r.design, r.pair, r.linear_critical_speed_kmh,
             r.fold_lo_kmh, r.fold_hi_kmh, r.fold_status, r.fold_change_on_halving_kmh,
             r.small_kick_instability_lo_kmh, r.small_kick_instability_hi_kmh, r.bifurcation_type,
             r.type_reason, r.ramp_fold_kmh, r.ramp_rate_kmh_per_s, r.ramp_lag_kmh, r.shooting_converged,
             r.shooting_unstable, r.shooting_status)  # fmt: skip
