# Shared helpers for the rules: result paths, per-pair track geometry, code hashes.
from bogiesim.optimise.evaluators import (
    problem_code_modules,
    problem_config,
    simulated_pairs_only,
)
from bogiesim.clustering import LABELS
from bogiesim.optimise.settings import OptimisationSettings
from bogiesim.provenance import code_hash
from bogiesim.scenarios import CONFIG_SECTIONS, resolve_fidelity
from snakemake.exceptions import WorkflowError
from bogiesim.stability.designs import design_names, is_representative
from bogiesim.stability.linear import SPEED_RANGE as LINEAR_SPEED_RANGE
from bogiesim.units import KMH
import re

RESULTS = config["results"]
ALL_PROFILES = {**config["profiles"], **config.get("user_profiles", {})}


def res(*parts):
    return "/".join([RESULTS, *parts])


def pairs():
    """Pairs from the config plus one per user wheel on the Figure 3 rail."""
    out = {name: dict(p) for name, p in config["pairs"].items()}
    rail = (
        config.get("figures", {}).get("figure_3", {}).get("rail_for_user_wheels", "SR")
    )
    for name, spec in config.get("user_profiles", {}).items():
        if spec["kind"] == "wheel":
            out.setdefault(f"{name}-{rail}", {"wheel": name, "rail": rail})
    return out


def pair_track(pair):
    """Track geometry of one pair: the config's track section with the pair's overrides (sorted)."""
    track = {**config["track"], **pairs()[pair].get("track", {})}
    return dict(sorted(track.items()))


# Library code each stage runs (code_hash follows bogiesim imports transitively).
CODE_PROFILES = code_hash(["bogiesim.profiles", "bogiesim.artefacts"])
CODE_GEOMETRY = code_hash(["bogiesim.contact.geometry", "bogiesim.artefacts"])
CODE_CONICITY = code_hash(["bogiesim.contact.conicity", "bogiesim.contact.geometry"])
CODE_SIMULATOR = code_hash(["bogiesim.scenarios", "bogiesim.artefacts"])
CODE_FIGURES_2_3 = code_hash(
    ["bogiesim.plots.profiles", "bogiesim.contact.distribution", "bogiesim.artefacts"]
)


def profile_targets():
    fig = [
        res("figures", f"figure_{n}.{ext}") for n in (2, 3) for ext in ("png", "pdf")
    ]
    con = [res("profiles", f"conicity_{p}.parquet") for p in pairs()]
    return fig + con


def figure_3_pairs():
    rail = config["figures"]["figure_3"].get("rail_for_user_wheels", "SR")
    users = [
        f"{n}-{rail}"
        for n, s in config.get("user_profiles", {}).items()
        if s["kind"] == "wheel"
    ]
    return list(config["figures"]["figure_3"]["pairs"]) + users


def optimisation_execution():
    """How designs are evaluated (backend, chunks, dask): never changes a result, so it travels as
    resources (not a rerun trigger) instead of params; "" stands for null. Workers: `threads`.
    """
    opt = config.get("optimisation", {})
    dask = opt.get("dask") or {}
    return {
        "opt_backend": opt.get("backend", "processes"),
        "opt_chunk_size": opt.get("chunk_size") or 0,
        "opt_dask_address": dask.get("address") or "",
        "opt_dask_timeout_s": dask.get("timeout_s", 10),
    }


def figure_options(n):
    return dict(sorted(config.get("figures", {}).get(f"figure_{n}", {}).items()))


CODE_PARETO_PLOTS = code_hash(["bogiesim.plots.pareto", "bogiesim.problem"])


def representatives_targets():
    """The representatives' reference-fidelity evaluation, for the vehicle problem only."""
    problem = config.get("optimisation", {}).get("problem", "vehicle")
    return (
        [res("evaluation", "representatives.parquet")] if problem == "vehicle" else []
    )


def pareto_targets():
    figs = [
        res("figures", f"figure_{n}.{e}") for n in (4, 5, 6, 7) for e in ("png", "pdf")
    ]
    return figs + [res("clusters", f"table3.{e}") for e in ("parquet", "csv", "md")]


def simulator_config(fidelity="reference"):
    """The config sections the simulator reads (bogiesim.scenarios.CONFIG_SECTIONS), plain and sorted,
    with the scenario lengths of ``fidelity`` only (a changed search length leaves a reference run valid)
    and only the pairs and profiles the scenarios drive on (a figure-only profile reruns no simulation).
    """
    out = {s: config[s] for s in sorted(CONFIG_SECTIONS) if s in config}
    if "scenarios" in out:
        out["scenarios"] = resolve_fidelity(out["scenarios"], fidelity)
    return simulated_pairs_only(out)


# --- cluster sizing of the heavy rules (resources: what a scheduler allocates, never a rerun trigger) ---
# Measured on a 2-core development machine: one design costs about 1.1 s of CPU at the search fidelity
# (the paper's 1500 x 12 designs: 2.7 h on 2 processes) and about 12 s at the reference fidelity; each
# worker process peaks at about 0.5 GB (a 160 km reference run). runtime is in minutes, twice the
# estimate plus 15 min, so that a slower node still finishes; a killed optimisation resumes anyway.
CPU_S_PER_DESIGN = {"search": 1.1, "reference": 12.0}
MB_PER_WORKER = 700
MB_BASE = 1500  # the main process: contact tables, the 60 MB creep table, the records


def _runtime_min(n_designs, fidelity, threads):
    seconds = n_designs * CPU_S_PER_DESIGN[fidelity] / max(threads, 1)
    return int(2 * seconds / 60) + 15


def _mem_mb(threads):
    return MB_BASE + MB_PER_WORKER * threads


def available_cores():
    """--cores (on a cluster the profile's ``cores``: Snakemake caps every job's threads at it); 1 when a
    command that runs no job (--list-changes, --summary) gives none."""
    try:
        return workflow.cores
    except WorkflowError:
        return 1


def optimisation_threads():
    """Worker processes of the optimisation: optimisation.n_workers, else every core Snakemake has
    (--cores; on a cluster set it with --set-threads optimise=N or the profile)."""
    return config.get("optimisation", {}).get("n_workers") or available_cores()


def optimisation_runtime_min(wildcards, threads):
    opt = config.get("optimisation", {})
    n = opt.get("population", OptimisationSettings.population) * opt.get(
        "generations", OptimisationSettings.generations
    )
    return _runtime_min(n, opt.get("fidelity", "search"), threads)


def evaluation_threads(n_designs):
    """One worker process per design at most (the batch runs designs in parallel)."""
    return max(1, min(available_cores(), n_designs))


def evaluation_mem_mb(wildcards, threads):
    return _mem_mb(threads)


def reference_evaluation_runtime_min(wildcards, threads):
    return _runtime_min(len(config.get("reference_designs", {})), "reference", threads)


def representatives_runtime_min(wildcards, threads):
    return _runtime_min(len(LABELS), "reference", threads)


CODE_STABILITY = code_hash(
    ["bogiesim.stability.root_locus", "bogiesim.stability.designs"]
)
CODE_STABILITY_PLOTS = code_hash(["bogiesim.plots.stability"])
CODE_RIDE = code_hash(["bogiesim.stability.ride", "bogiesim.stability.designs"])
# the linear critical speed is searched over the simulator's speed range (bogiesim.stability.linear)
LINEAR_SPEED_RANGE_KMH = [v / KMH for v in LINEAR_SPEED_RANGE]


def stability_representatives():
    """Whether the stability rules also run for the representatives of our own front (rep_A ... rep_D):
    only the vehicle problem has a front of vehicle designs."""
    return config.get("optimisation", {}).get("problem", "vehicle") == "vehicle"


def stability_designs():
    """Names of the designs of the stability rules, fixed before the clustering runs: the config's Table 3
    designs (sorted), then the representatives of our own front (bogiesim.stability.designs).
    """
    return list(
        design_names(config.get("reference_designs"), stability_representatives())
    )


def stability_design_input(wildcards):
    """A representative's job reads its design from the clustering's Table 3; a Table 3 design's job
    depends on no part of the optimisation."""
    if is_representative(wildcards.design):
        return {"table3": res("clusters", "table3.parquet")}
    return {}


def stability_design_params(wildcards):
    """A Table 3 design's config values (its rerun trigger); {} for a representative (its values come in
    with the Table 3 input). WorkflowError for a name that is no stability design."""
    name = wildcards.design
    if name not in stability_designs():
        raise WorkflowError(
            f"design {name!r} is not one of the stability designs {stability_designs()}"
        )
    return dict(sorted(config.get("reference_designs", {}).get(name, {}).items()))


def figure_10_options():
    """figures.figure_10 (sorted); WorkflowError for a pair that is not in pairs."""
    opts = figure_options(10)
    unknown = [p for p in opts.get("pairs", []) if p not in config["pairs"]]
    if unknown:
        raise WorkflowError(
            f"figures.figure_10.pairs: {unknown} are not in pairs ({sorted(config['pairs'])})"
        )
    return opts


def figure_10_pair_sections(wildcards):
    """What Figure 10's run on one pair depends on: the vehicle, the simulation step, the irregularity
    seed and spectrum, and that pair with its profiles (another pair's or a figure-only profile's change
    reruns nothing; neither does a scenario length)."""
    sc = config.get("scenarios", {})
    pair = config["pairs"][wildcards.pair]
    out = {
        s: config[s]
        for s in ("vehicle", "simulation", "track", "contact_table")
        if s in config
    }
    out["scenarios"] = {k: sc[k] for k in ("seed", "irregularity") if k in sc}
    out["pairs"] = {wildcards.pair: pair}
    out["profiles"] = {
        n: config["profiles"][n] for n in sorted({pair["wheel"], pair["rail"]})
    }
    return dict(sorted(out.items()))


def figure_10_inputs(wildcards):
    return expand(
        res("stability", "lateral_{design}_{pair}.parquet"),
        design=stability_designs(),
        pair=figure_10_options()["pairs"],
    )


CODE_BIFURCATION = code_hash(["bogiesim.stability.bifurcation"])
CODE_BIFURCATION_PLOTS = code_hash(["bogiesim.plots.bifurcation"])
CODE_PERIODIC = code_hash(["bogiesim.stability.periodic", "bogiesim.stability.designs"])
CODE_ELASTIC = code_hash(["bogiesim.contact.elastic", "bogiesim.contact.geometry"])


def elastic_config():
    """What the elastic contact model depends on: the vehicle config (static wheel load, material) and
    contact_table.epsilon (bogiesim.scenarios.build.elastic_model)."""
    return {
        "vehicle": dict(sorted(config.get("vehicle", {}).items())),
        "contact_table": dict(sorted(config.get("contact_table", {}).items())),
    }


# the stability: keys of the shooting (bogiesim.stability.periodic); the bifurcation jobs do not read them
PERIODIC_KEYS = ("periodic_max_points", "periodic_max_wall_s", "periodic_step_ms")


def stability_config():
    """The stability: section with the schema's defaults filled in (bogiesim.stability.bifurcation)."""
    from bogiesim.config import deep_merge, schema_defaults

    return deep_merge(schema_defaults("stability"), config.get("stability", {}))


def stability_job_config():
    """What one bifurcation job depends on: the stability: section without its list of pairs and the
    shooting's keys (sorted)."""
    return {
        k: v
        for k, v in sorted(stability_config().items())
        if k != "pairs" and k not in PERIODIC_KEYS
    }


def periodic_job_config():
    """What one periodic job depends on besides its bifurcation table: the shooting's keys, the speed
    range and the stationary amplitude (sorted)."""
    keep = (*PERIODIC_KEYS, "speed_min_kmh", "speed_max_kmh", "stationary_amplitude_mm")
    return {k: v for k, v in sorted(stability_config().items()) if k in keep}


def stability_pairs():
    return list(stability_config()["pairs"])


def bifurcation_tables():
    return [
        res("stability", f"bifurcation_{d}_{p}.parquet")
        for p in stability_pairs()
        for d in stability_designs()
    ]


def periodic_tables():
    return [
        res("stability", f"periodic_{d}_{p}.parquet")
        for p in stability_pairs()
        for d in stability_designs()
    ]


def stability_targets():
    figs = ("figure_8", "figure_9", "figure_10", "linear_critical_speed")
    tables = ("linear_critical_speed", "figure_10", "critical_speeds")
    return [res("figures", f"{f}.{ext}") for f in figs for ext in ("png", "pdf")] + [
        res("stability", f"{t}.parquet") for t in tables
    ]


# --- sensitivity study (bogiesim.scenarios.sensitivity) ---
import re

from bogiesim.scenarios.sensitivity import VARIANT_NAMES as SENSITIVITY_VARIANTS

CODE_SENSITIVITY = code_hash(["bogiesim.scenarios.sensitivity", "bogiesim.artefacts"])


def sensitivity_runtime_min(wildcards, threads):
    # three tangent-track runs per design, about the reference cost of a design
    return _runtime_min(len(config.get("reference_designs", {})), "reference", threads)


# --- wear (wear.smk) ---
from bogiesim.wear.campaign import CODE_MODULES as WEAR_CODE_MODULES
from bogiesim.wear.campaign import campaign_config

CODE_WEAR = code_hash(list(WEAR_CODE_MODULES) + ["bogiesim.artefacts"])
CODE_WEAR_PLOTS = code_hash(["bogiesim.plots.wear"])
# measured on the 2-core development machine: about 2.1 s of CPU per step (README, "Wheel wear"); the
# runtime asked of a scheduler is twice 5 s per step plus 15 min (a first run compiles the kernels)
WEAR_CPU_S_PER_STEP = 5.0


def wear_designs():
    """The designs whose wheel wear the campaign follows (the stability rules' designs)."""
    return stability_designs()


def wear_config():
    """Every config value a campaign's numbers depend on (bogiesim.wear.campaign.campaign_config)."""
    return campaign_config(config)


def wear_runtime_min(wildcards, threads):
    camp = wear_config()["wear"]["campaign"]
    steps = camp["until_km"] / camp["step_km"]
    return int(2 * steps * WEAR_CPU_S_PER_STEP / 60) + 15


def wear_targets():
    names = ("figure_11", "figure_12", "figure_13", "wear_stability")
    return [res("figures", f"{n}.{e}") for n in names for e in ("png", "pdf")]
