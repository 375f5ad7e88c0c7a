"""Figures 11-13 and the worn wheel's stability from the wear campaigns' tables (bogiesim.plots.wear)."""

import pandas as pd

from bogiesim.artefacts import read_table, script_logging
from bogiesim.io import save_figure
from bogiesim.plots import wear

log = script_logging(snakemake.log[0])


def table(paths):
    return pd.concat([read_table(p)[0] for p in paths], ignore_index=True)


summary = table(snakemake.input.summary)
out = snakemake.output
save_figure(wear.figure_11(table(snakemake.input.distributions)), out.f11, out.f11_pdf)
save_figure(wear.figure_12(table(snakemake.input.depth), snakemake.params.distances_km), out.f12, out.f12_pdf)
save_figure(wear.figure_13(summary), out.f13, out.f13_pdf)
fig = wear.figure_wear_stability(summary, main_amplitude_mm=snakemake.params.conicity_amplitude_mm)
save_figure(fig, out.stability, out.stability_pdf)
log.info("wear figures from %d campaigns", len(snakemake.input.summary))
