"""The contact table of one pair that the nonlinear sweeps and the shooting run on (stability.contact_model):
the rigid table, or the elastic one built from it (bogiesim.stability.bifurcation.stability_tables)."""

from bogiesim.artefacts import read_profile_parquet, read_table, script_logging, write_table
from bogiesim.contact.geometry import ContactTable, TrackGeometry
from bogiesim.scenarios.build import elastic_model

log = script_logging(snakemake.log[0])
model = snakemake.params.model
rigid = ContactTable.from_frame(*read_table(snakemake.input.rigid))
if model == "rigid":
    table = rigid
else:
    wheel = read_profile_parquet(snakemake.input.wheel)
    rail = read_profile_parquet(snakemake.input.rail)
    track = TrackGeometry.from_config(snakemake.params.track)
    table = elastic_model(snakemake.params.elastic).table(wheel, rail, track, rigid)
write_table(table.to_frame(), snakemake.output[0], table.metadata())
log.info("stability contact table %s: %s, %d shifts", snakemake.wildcards.pair, model, len(table.y))
