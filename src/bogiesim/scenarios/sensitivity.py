"""Sensitivity of the Table 3 ranking (issue 10, part 3): the four objectives, their ranks among the
config's ``reference_designs`` and the mechanism diagnostics (bogiesim.scenarios.diagnostics), under the
default model and under one change at a time (:data:`VARIANT_NAMES`, built by :func:`variants`):

* ``default``: the config as it is;
* ``cone``: every pair a tangent-track scenario drives on replaced by an ideal cone
  (bogiesim.stability.cone.cone_table) of that pair's EN 15302 equivalent conicity at
  :data:`CONE_AMPLITUDE_M` = 3 mm (the amplitude at which the paper quotes its pairs' conicities,
  paper §3.1), computed from the config's own contact table (NW-MR ~0.06, NW-SR ~0.19, WW-SR ~0.38);
  the cone has no flange (bogiesim.stability.cone);
* ``gauge_1433``, ``gauge_1437``: ``track.gauge_mm`` of every such pair (``pairs.<pair>.track``), the
  nominal 1435 mm gauge -2 / +2 mm (the range issue 10 asks for; a track-maintenance tolerance of the
  order of a few mm, not a sourced limit here);
* ``n_ld_2``: two secondary lateral dampers per bogie, each with Table 1's C_sy (paper Table 1 names
  C_sy "damping of the lateral secondary damper", singular: a per-damper value); ``n_ld_2_half``: two
  dampers each with C_sy / 2 (the same bogie total, the reading if C_sy were per bogie). Each damper
  keeps its series stiffness, blow-off force and post-blow-off damping (paper §4.1: the blow-off force is
  held while the damping varies);
* ``track_german_low``: the German high-speed low-interference spectrum
  (bogiesim.track.irregularity, ``spectrum: german_low``) instead of TB/T 3352, same seeds;
  ``track_x1.5``: TB/T 3352 with every amplitude scaled by 1.5;
* ``inertias``: frame yaw inertia Iz_f = Ix_f + Iy_f (the perpendicular-axis theorem for the flat,
  H-shaped frame, from the config's own roll and pitch inertias: the config's Iz_f equals the frame mass
  numerically, a placeholder) and the wheelset spin inertia Iy_w = :data:`SOURCED_IY_W`, the published
  wheelset pitch (spin) inertia of the CRH6 EMU, 0.15 t m^2 for a 1935 kg wheelset with 860 mm wheels
  ("Basic parameters of CRH6 intercity EMU train", Table 1 of "Performance analysis of prefabricated
  steel-spring floating-slab track ...", Advances in Civil Engineering 2020, article 4515319); the config's
  76 kg m^2 is about what two bare 860 mm wheels alone give, low for a disc-braked wheelset;
* ``contact_elastic``: every pair's contact table smoothed over its Kik-Piotrowski virtual-penetration
  region at the static wheel load (``contact_table.model: elastic``, bogiesim.contact.elastic), which
  removes the centre jump of S1002CN on CHN60 that the rigid tables have.

Each variant changes only those values (tests/test_sensitivity.py checks it); the scenarios are the three
tangent-track runs that give the objectives (the curve only gives constraints), at the reference fidelity.
All SI inside; the table columns carry their units.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from ..config import deep_merge
from ..errors import ConfigError
from ..problem import DESIGN, OBJECTIVE_NAMES
from .build import ScenarioSetup, build_setup, pair_from_config
from .diagnostics import DIAGNOSTIC_NAMES
from .evaluate import DIAGNOSED_SCENARIOS, simulate_batch
from .spec import irregularity_spec, reference_designs, scenario_specs, scenarios_config, simulation_spec

STUDY_SCENARIOS = ("W_low", "A_high", "wear")  # the objectives' runs (DIAGNOSED_SCENARIOS)
VARIANT_NAMES = (
    "default",
    "cone",
    "gauge_1433",
    "gauge_1437",
    "n_ld_2",
    "n_ld_2_half",
    "track_german_low",
    "track_x1.5",
    "inertias",
    "contact_elastic",
)
# the objectives each study scenario gives (bogiesim.scenarios.evaluate.SCENARIO_INDICES)
SCENARIO_OBJECTIVES = {"W_low": ("W_low",), "A_high": ("A_high",), "wear": ("CSI", "WNI")}
CONE_AMPLITUDE_M = 3e-3
SOURCED_IY_W = 150.0  # kg m^2 (module docstring)
assert set(STUDY_SCENARIOS) == set(DIAGNOSED_SCENARIOS) == set(SCENARIO_OBJECTIVES)


@dataclass(frozen=True)
class Variant:
    """One change: ``overrides`` deep-merged into the config, ``design_factors`` {design variable: factor}
    applied to every design (SI), ``cone``: the pairs replaced by ideal cones (module docstring)."""

    name: str
    change: str
    overrides: dict = field(default_factory=dict)
    design_factors: dict = field(default_factory=dict)
    cone: bool = False


def _study_pairs(cfg: dict) -> list:
    specs = scenario_specs(cfg.get("scenarios"), STUDY_SCENARIOS)
    return sorted({s.pair for s in specs.values()})


def variants(cfg: dict) -> dict:
    """{name: Variant} for :data:`VARIANT_NAMES` of config ``cfg`` (module docstring)."""
    pairs = _study_pairs(cfg)
    veh = cfg.get("vehicle") or {}
    missing = [k for k in ("Ix_f_kgm2", "Iy_f_kgm2") if k not in veh]
    if missing:
        raise ConfigError(f"sensitivity: the inertias variant needs vehicle.{missing[0]} in the config")
    iz_f = float(veh["Ix_f_kgm2"]) + float(veh["Iy_f_kgm2"])

    def gauge(mm):
        return {"pairs": {p: {"track": {"gauge_mm": mm}} for p in pairs}}

    out = [
        Variant("default", "the config as it is"),
        Variant(
            "cone",
            f"ideal cones at each pair's EN 15302 conicity at {CONE_AMPLITUDE_M * 1e3:g} mm",
            cone=True,
        ),
        Variant("gauge_1433", "track gauge 1433 mm", gauge(1433.0)),
        Variant("gauge_1437", "track gauge 1437 mm", gauge(1437.0)),
        Variant("n_ld_2", "2 lateral dampers per bogie, C_sy each", {"vehicle": {"n_ld": 2}}),
        Variant(
            "n_ld_2_half",
            "2 lateral dampers per bogie, C_sy/2 each",
            {"vehicle": {"n_ld": 2}},
            {"C_sy": 0.5},
        ),
        Variant(
            "track_german_low",
            "German low-interference spectrum",
            {"scenarios": {"irregularity": {"spectrum": "german_low"}}},
        ),
        Variant("track_x1.5", "TB/T 3352 x 1.5", {"scenarios": {"irregularity": {"scale": 1.5}}}),
        Variant(
            "inertias",
            f"Iz_f = Ix_f + Iy_f = {iz_f:g}, Iy_w = {SOURCED_IY_W:g} kg m^2",
            {"vehicle": {"Iz_f_kgm2": iz_f, "Iy_w_kgm2": SOURCED_IY_W}},
        ),
        Variant(
            "contact_elastic",
            "elastic contact tables (Kik-Piotrowski region at the static load, docs/physics.md §2.1a)",
            {"contact_table": {"model": "elastic"}},
        ),
    ]
    assert tuple(v.name for v in out) == VARIANT_NAMES
    return {v.name: v for v in out}


def variant(cfg: dict, name: str) -> Variant:
    """The variant ``name`` of :func:`variants`, or ConfigError naming the allowed ones."""
    if name not in VARIANT_NAMES:
        raise ConfigError(f"sensitivity variant = {name!r} is not one of {list(VARIANT_NAMES)}")
    return variants(cfg)[name]


def variant_config(cfg: dict, v: Variant) -> dict:
    """``cfg`` with the variant's overrides (a new dict; ``cfg`` is not changed)."""
    return deep_merge(cfg, v.overrides)


def variant_designs(designs: dict, v: Variant) -> dict:
    """``designs`` ({name: SI vector}) with the variant's design factors applied."""
    fac = np.ones(len(DESIGN))
    for k, f in v.design_factors.items():
        fac[DESIGN.names.index(k)] = f
    return {n: np.asarray(x, float) * fac for n, x in designs.items()}


def cone_conicities(cfg: dict) -> dict:
    """{pair: EN 15302 conicity at CONE_AMPLITUDE_M} of the pairs the study's scenarios drive on."""
    from ..contact.conicity import equivalent_conicity

    return {
        p: equivalent_conicity(pair_from_config(cfg, p).table(), CONE_AMPLITUDE_M) for p in _study_pairs(cfg)
    }


def variant_setup(cfg: dict, v: Variant, fidelity: str = "reference") -> ScenarioSetup:
    """The ScenarioSetup of the study's scenarios under variant ``v``."""
    from ..indices.csi import csi_settings
    from ..stability.cone import cone_table
    from ..vehicle.params import VehicleParams

    c = variant_config(cfg, v)
    if not v.cone:
        return ScenarioSetup.from_config(c, scenarios=STUDY_SCENARIOS, fidelity=fidelity)
    vehicle = VehicleParams.from_config(c.get("vehicle"))
    specs = scenario_specs(c.get("scenarios"), STUDY_SCENARIOS, fidelity)
    irr = irregularity_spec(scenarios_config(c.get("scenarios")))
    sim = simulation_spec(c.get("simulation"))
    tables = {p: cone_table(lam, r0=vehicle.r0, b0=vehicle.b0) for p, lam in cone_conicities(c).items()}
    return build_setup(vehicle, specs, irr, sim, tables, fidelity=fidelity, csi=csi_settings(c))


def diagnostic_columns() -> list:
    return [f"{s}_{d}" for s in STUDY_SCENARIOS for d in DIAGNOSTIC_NAMES]


def evaluate_variant(cfg: dict, name: str, n_workers: int = 1, fidelity: str = "reference", progress=None):
    """One row per reference design under variant ``name``: variant, change, design, status, reason, the
    objectives (SI), the diagnostics ``<scenario>_<name>`` (bogiesim.scenarios.diagnostics) and the wall
    time (s); ranks come from :func:`add_ranks` once all variants are in. ``progress``: a
    bogiesim.parallel.Progress over len(designs) * len(STUDY_SCENARIOS) runs, True for one that logs, or
    None."""
    import pandas as pd

    from ..parallel import Progress

    v = variant(cfg, name)
    designs = reference_designs(cfg)
    if not designs:
        raise ConfigError("sensitivity: the config lists no reference_designs")
    change = v.change
    if v.cone:
        change += " (" + ", ".join(f"{p} {lam:.3f}" for p, lam in cone_conicities(cfg).items()) + ")"
    if progress is True:
        n_runs = len(designs) * len(STUDY_SCENARIOS)
        progress = Progress(n_runs, desc=f"sensitivity {name}", unit="run", every_s=10.0)
    setup = variant_setup(cfg, v, fidelity)
    X = np.array(list(variant_designs(designs, v).values()))
    rows = [
        {"variant": name, "change": change, "design": d, "status": "ok", "reason": "", "wall_time_s": 0.0}
        for d in designs
    ]
    # one scenario at a time, so that a run that fails (e.g. leaves a flangeless cone) costs only its own
    # objectives: evaluate_design stops at a design's first failed scenario
    for s in STUDY_SCENARIOS:
        sub = replace(setup, scenarios={s: setup.scenarios[s]})
        results = simulate_batch(X, sub, n_workers=n_workers, progress=progress, diagnostics=True)
        for row, r in zip(rows, results, strict=True):
            vals = dict(zip(OBJECTIVE_NAMES, map(float, r.objectives), strict=True))
            row.update({q: vals[q] for q in SCENARIO_OBJECTIVES[s]})
            if r.status != "ok":
                row["status"] = "failed"
                row["reason"] = "; ".join(filter(None, (row["reason"], r.reason)))
            diag = (r.details.get(s) or {}).get("diagnostics") or {}
            for d in DIAGNOSTIC_NAMES:
                row[f"{s}_{d}"] = diag.get(d, False if d == "limit_cycle" else math.nan)
            row["wall_time_s"] += r.wall_time
    for row in rows:
        row["fidelity"] = fidelity
    cols = ["variant", "change", "design", "status", "reason", *OBJECTIVE_NAMES, *diagnostic_columns()]
    return pd.DataFrame(rows)[[*cols, "wall_time_s", "fidelity"]]


def add_ranks(df):
    """``df`` with ``rank_<objective>``: each design's rank among the designs of its variant, 1 = the
    lowest (every objective is minimised, bogiesim.problem.OBJECTIVES); a failed design (+inf) ranks last,
    ties share the lower rank."""
    out = df.copy()
    for q in OBJECTIVE_NAMES:
        out[f"rank_{q}"] = out.groupby("variant")[q].rank(method="min").astype(int)
    return out


def orders(df) -> dict:
    """{variant: {objective: "A < C < D < B"}} (best first) from a ranked table."""
    out = {}
    for name, g in df.groupby("variant", sort=False):
        out[name] = {}
        for q in OBJECTIVE_NAMES:
            s = g.sort_values([q, "design"])
            marks = [d + ("✗" if not np.isfinite(v) else "") for d, v in zip(s["design"], s[q], strict=True)]
            out[name][q] = " < ".join(marks)
    return out


def leverage(df):
    """Per variant and objective the mean and the largest |relative change| (%) over the designs against
    the ``default`` variant (columns ``<objective>_mean_pct``, ``<objective>_max_pct``), over the designs
    whose run succeeded in both (NaN if none did)."""
    import pandas as pd

    base = df[df["variant"] == "default"].set_index("design")
    if base.empty:
        raise ConfigError("sensitivity: the table has no default variant to compare with")
    rows = []
    for name, g in df.groupby("variant", sort=False):
        g = g.set_index("design")
        row = {"variant": name}
        for q in OBJECTIVE_NAMES:
            rel = (100.0 * np.abs(g[q] / base.loc[g.index, q] - 1.0)).to_numpy(dtype=float)
            rel = rel[np.isfinite(rel)]
            row[f"{q}_mean_pct"] = float(rel.mean()) if rel.size else math.nan
            row[f"{q}_max_pct"] = float(rel.max()) if rel.size else math.nan
        rows.append(row)
    return pd.DataFrame(rows)


def _fmt(v, spec):
    return "n/a" if not np.isfinite(v) else format(v, spec)


def markdown_tables(df) -> str:
    """The README's sensitivity tables from a ranked artefact (:func:`add_ranks`): per variant the order of
    the designs for each objective (best first; ✗ a failed run, ranked last; **≠** an order other than the
    default's) with the mean / largest change against the default (%), then every design's values and
    diagnostics."""
    lev = leverage(df).set_index("variant")
    ords = orders(df)
    lines = [
        "| variant | change | " + " | ".join(f"{q} order (mean / max Δ %)" for q in OBJECTIVE_NAMES) + " |",
        "|---|---|" + "---|" * len(OBJECTIVE_NAMES),
    ]
    for name, g in df.groupby("variant", sort=False):
        cells = []
        for q in OBJECTIVE_NAMES:
            mark = "" if ords[name][q] == ords.get("default", ords[name])[q] else " **≠**"
            mean, mx = lev.loc[name, f"{q}_mean_pct"], lev.loc[name, f"{q}_max_pct"]
            cells.append(f"{ords[name][q]}{mark} ({_fmt(mean, '.1f')} / {_fmt(mx, '.1f')})")
        lines.append(f"| {name} | {g['change'].iloc[0]} | " + " | ".join(cells) + " |")
    lines += [
        "",
        "| variant | design | status | W_low | A_high (m/s²) | CSI (1/m) | WNI (N·s/km) | ranks W/A/C/N "
        "| y_ws RMS W_low / wear (mm) | f_ws / f_cb W_low (Hz) | f_ws / f_cb wear (Hz) "
        "| limit cycle W_low / A_high / wear |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in df.itertuples(index=False):
        d = r._asdict()
        ranks = "/".join(str(d[f"rank_{q}"]) for q in OBJECTIVE_NAMES)
        lc = " / ".join("yes" if d[f"{s}_limit_cycle"] else "no" for s in STUDY_SCENARIOS)
        lines.append(
            f"| {r.variant} | {r.design} | {r.status} | {_fmt(r.W_low, '.3f')} | {_fmt(r.A_high, '.3f')} "
            f"| {_fmt(r.CSI, '.1f')} | {_fmt(r.WNI, '.0f')} | {ranks} "
            f"| {_fmt(d['W_low_ws_rms_mm'], '.2f')} / {_fmt(d['wear_ws_rms_mm'], '.2f')} "
            f"| {_fmt(d['W_low_f_ws_hz'], '.2f')} / {_fmt(d['W_low_f_cb_hz'], '.2f')} "
            f"| {_fmt(d['wear_f_ws_hz'], '.2f')} / {_fmt(d['wear_f_cb_hz'], '.2f')} | {lc} |"
        )
    return "\n".join(lines) + "\n"
