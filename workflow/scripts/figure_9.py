"""Figure 9 (bifurcation diagrams, one panel per pair, designs overlaid) from the branch tables, the
periodic-orbit tables and the critical-speed table."""

import pandas as pd

from bogiesim.artefacts import read_table, script_logging
from bogiesim.io import save_figure
from bogiesim.plots.bifurcation import figure_9
from bogiesim.units import MM

log = script_logging(snakemake.log[0])
branches = pd.concat([read_table(p)[0] for p in snakemake.input.branches], ignore_index=True)
critical = read_table(snakemake.input.critical)[0]
orbits = [t for t in (read_table(p)[0] for p in snakemake.input.periodic) if len(t)]
periodic = pd.concat(orbits, ignore_index=True) if orbits else None
fig = figure_9(branches, pairs=snakemake.params.pairs, critical=critical, periodic=periodic,
               stationary_amplitude=snakemake.params.stationary_amplitude_mm * MM)  # fmt: skip
save_figure(fig, snakemake.output.png, snakemake.output.pdf)
log.info("figure 9 from %d branch tables, %d rows; %d periodic orbits", len(snakemake.input.branches),
         len(branches), 0 if periodic is None else len(periodic))  # fmt: skip
