"""Prepared scenarios: tracks, contact tables and the creep table every design shares (``ScenarioSetup``).

:func:`build_setup` takes the vehicle, the scenario specs (:mod:`.spec`) and, per wheel-rail pair, either a
finished contact table or the profiles to build one from (:class:`PairProfiles`): the wear campaign
rebuilds the tables from worn ``Profile`` objects and calls it again. :meth:`ScenarioSetup.from_config` is
the thin adapter from a config dict.

Each scenario has one seeded irregularity realisation (TB/T 3352 unless ``scenarios.irregularity`` names
another ``spectrum`` or a ``scale``) shared by every design (common random numbers): the first ``length`` m
of a :data:`~.spec.REALISATION_M` realisation, so that lengths nest. The track is ideal over the first
``ramp`` metres and the irregularities fade in over the next ``ramp``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..errors import ConfigError
from ..indices.csi import csi_settings
from ..units import MM
from ..vehicle.params import VehicleParams
from ..vehicle.run import TrackInput, WheelRailArrays, table_arrays, track_input
from ..vehicle.stepchoice import DEFAULT_H_LAMBDA
from .spec import (
    MIN_CURVE_WINDOW_M,
    REALISATION_M,
    SCENARIO_NAMES,
    CurveSpec,
    IrregularitySpec,
    SimulationSpec,
    StraightSpec,
    irregularity_spec,
    scenario_specs,
    scenarios_config,
    simulation_spec,
)

TAIL_M = 10.0  # m of fade to zero appended past the end of each cut track


@dataclass(frozen=True)
class PairProfiles:
    """What a contact table is built from: wheel and rail ``Profile``, ``TrackGeometry``, grid (m), and the
    contact model: ``elastic`` None for the rigid table, or a bogiesim.contact.elastic.ElasticContact."""

    wheel: object
    rail: object
    track: object
    y_max: float
    dy: float
    elastic: object = None

    def tables(self):
        """(rigid, table): the rigid contact table (EN 15302's geometry) and the one of this contact model
        (the same object when rigid; the elastic one is built from the rigid one)."""
        from ..contact.geometry import build_contact_table

        rigid = build_contact_table(self.wheel, self.rail, self.track, y_max=self.y_max, dy=self.dy)
        if self.elastic is None:
            return rigid, rigid
        return rigid, self.elastic.table(self.wheel, self.rail, self.track, rigid)

    def table(self):
        """The contact table of this contact model (:meth:`tables`)."""
        return self.tables()[1]


@dataclass(frozen=True)
class Scenario:
    """One prepared run: everything but the design (plain arrays, picklable)."""

    name: str
    pair: str
    speed: float  # m/s
    wr: WheelRailArrays
    track: TrackInput
    duration: float  # s
    t_measure: tuple  # (t0, t1) s of the evaluated window
    x_start: float = 0.0
    section_m: float = 0.0  # A_high: EN 14363 section length (0 = maximum over the whole window)

    @property
    def measured_m(self) -> float:
        """Length of track (m) the evaluated window covers."""
        return (self.t_measure[1] - self.t_measure[0]) * self.speed


@dataclass(frozen=True)
class ScenarioSetup:
    """What every design shares: the base vehicle, the prepared scenarios, the creep table, the step."""

    vehicle: VehicleParams
    scenarios: dict
    creep_data: np.ndarray
    creep_grid: np.ndarray
    h: float  # the largest step (s); each design and scenario runs at the largest stable h / (1 + j/8)
    out_dt: float
    lift_time: float
    h_lambda: float = DEFAULT_H_LAMBDA  # |h lambda| bound inside RK4's stability region
    fidelity: str = "reference"  # which measured lengths (spec.FIDELITIES)
    csi: dict | None = None  # CSI estimator settings (bogiesim.indices.csi.csi_settings; None: its defaults)

    @classmethod
    def from_config(
        cls, cfg: dict, scenarios: tuple = SCENARIO_NAMES, fidelity: str = "reference"
    ) -> ScenarioSetup:
        """Contact tables, layouts and seeded irregularities from a config dict; ``fidelity`` picks the
        measured lengths (``length_m`` or ``search_length_m``)."""
        vehicle = VehicleParams.from_config(cfg.get("vehicle"))
        specs = scenario_specs(cfg.get("scenarios"), scenarios, fidelity)
        irr = irregularity_spec(scenarios_config(cfg.get("scenarios")))
        sim = simulation_spec(cfg.get("simulation"))
        pairs = {s.pair: pair_from_config(cfg, s.pair) for s in specs.values()}
        return build_setup(vehicle, specs, irr, sim, pairs, fidelity=fidelity, csi=csi_settings(cfg))


def elastic_model(cfg: dict):
    """The elastic contact model of a config (bogiesim.contact.elastic.ElasticContact): the vehicle's static
    wheel load and material, ``contact_table.epsilon``."""
    from ..config import schema_defaults
    from ..contact.elastic import ElasticContact

    ct = {**schema_defaults("contact_table"), **(cfg.get("contact_table") or {})}
    vehicle = VehicleParams.from_config(cfg.get("vehicle"))
    return ElasticContact(vehicle.static_wheel_load, vehicle.E, vehicle.nu, float(ct["epsilon"]))


def pair_from_config(cfg: dict, pair: str) -> PairProfiles:
    """The profiles, track geometry, table grid and contact model (``contact_table.model``: rigid, or
    elastic at the vehicle's static wheel load) of ``pairs.<pair>`` in a config."""
    from ..config import schema_defaults
    from ..contact.geometry import TrackGeometry
    from ..profiles import build_profile

    pairs = cfg.get("pairs") or {}
    if pair not in pairs:
        raise ConfigError(f"scenarios: pair {pair!r} is not in pairs: ({sorted(pairs)})")
    spec = pairs[pair]
    wname, rname = (spec["wheel"], spec["rail"]) if isinstance(spec, dict) else spec
    profiles = cfg["profiles"]
    track_cfg = {**cfg["track"], **(spec.get("track", {}) if isinstance(spec, dict) else {})}
    ct = {**schema_defaults("contact_table"), **cfg["contact_table"]}
    if ct["model"] not in ("rigid", "elastic"):
        raise ConfigError(f"contact_table.model = {ct['model']!r} is not allowed: rigid or elastic")
    elastic = elastic_model(cfg) if ct["model"] == "elastic" else None
    return PairProfiles(
        build_profile(wname, profiles[wname]),
        build_profile(rname, profiles[rname]),
        TrackGeometry.from_config(track_cfg),
        y_max=ct["y_max_mm"] * MM,
        dy=ct["dy_mm"] * MM,
        elastic=elastic,
    )


def _straight_run(spec: StraightSpec, x_start: float, vehicle_len: float):
    """(speed, layout, m0, m1) of a tangent-track scenario: measured from m0 to m1 (m)."""
    m0 = spec.lead_in
    return spec.speed, None, m0, m0 + spec.length


def _curve_run(spec: CurveSpec, x_start: float, vehicle_len: float):
    """(speed, layout, m0, m1) of the curve: measured on the circular part after it settles."""
    from ..track import TrackLayout, speed_for_cant_deficiency

    speed = speed_for_cant_deficiency(spec.radius, spec.cant, spec.cant_deficiency)
    layout = TrackLayout.from_config(
        {
            "tangent_m": spec.tangent + x_start,
            "transition_m": spec.transition,
            "circular_m": spec.circular,
            "radius_m": spec.radius,
            "cant_mm": spec.cant / MM,
            "tangent_after_m": 50.0,
        }
    )
    m0 = spec.tangent + spec.transition + spec.settle
    m1 = spec.tangent + spec.transition + spec.circular - vehicle_len
    if m1 - m0 < MIN_CURVE_WINDOW_M:
        raise ConfigError(
            f"scenarios.curve: circular_m - settle_m leaves < {MIN_CURVE_WINDOW_M:g} m to evaluate"
        )
    return speed, layout, m0, m1


RUN_GEOMETRY = {StraightSpec: _straight_run, CurveSpec: _curve_run}


def _run_geometry(spec, x_start: float, vehicle_len: float):
    """(speed, layout, m0, m1) of a spec: the builders above for the paper's scenarios; a spec of another
    kind (e.g. a wear route segment, bogiesim.wear.route) lays out its own run with ``run_geometry``."""
    if type(spec) in RUN_GEOMETRY:
        return RUN_GEOMETRY[type(spec)](spec, x_start, vehicle_len)
    return spec.run_geometry(x_start, vehicle_len)


def _seed_index(name: str, spec) -> int:
    """Place of the scenario whose irregularity realisation ``spec`` drives on: its own name's in
    SCENARIO_NAMES, or ``spec.seed_scenario``'s (a wear route segment runs on the wear scenario's track);
    any other name (Figure 10's runs, bogiesim.stability.ride) the next place, one realisation for all."""
    name = getattr(spec, "seed_scenario", name)
    return SCENARIO_NAMES.index(name) if name in SCENARIO_NAMES else len(SCENARIO_NAMES)


def build_setup(
    vehicle: VehicleParams,
    specs: dict,
    irregularity: IrregularitySpec,
    simulation: SimulationSpec,
    pairs: dict,
    creep_table=None,
    fidelity: str = "reference",
    csi: dict | None = None,
) -> ScenarioSetup:
    """The shared setup of the scenarios ``specs`` ({name: StraightSpec | CurveSpec}).

    ``pairs``: {pair name: a ``ContactTable`` or :class:`PairProfiles`} for every pair the specs use;
    ``creep_table``: a ``CreepTable`` (default: the tabulated FASTSIM of the vehicle's Poisson ratio);
    ``csi``: the CSI estimator's settings (bogiesim.indices.csi.csi_settings; None: its defaults)."""
    from ..contact.creep.table import get_creep_table
    from ..track import TrackIrregularities

    missing = sorted({s.pair for s in specs.values()} - set(pairs))
    if missing:
        raise ConfigError(f"build_setup: no contact table or profiles for pair(s) {missing}")
    tables = {}
    vehicle_len = 2 * (vehicle.bogie_half_spacing + vehicle.half_wheelbase)
    x_start = vehicle_len  # the rear wheelset starts at x >= 0
    ramp = irregularity.ramp
    out = {}
    realisations = {}  # scenarios on the same realisation (wear route segments) generate it once
    for name, spec in specs.items():
        if spec.pair not in tables:
            src = pairs[spec.pair]
            tab = src.table() if isinstance(src, PairProfiles) else src
            tables[spec.pair] = table_arrays(tab, vehicle, spec.pair)
        speed, layout, m0, m1 = _run_geometry(spec, x_start, vehicle_len)
        length = m1 + x_start + 2 * ramp + TAIL_M
        # the seed offset follows the scenario's place in SCENARIO_NAMES, not in ``specs``: a setup of some
        # scenarios (bogiesim simulate --scenario X) drives each on the same track as the full one (a wear
        # route segment on the wear scenario's: spec.seed_scenario); any other tangent-track run (Figure 10's,
        # bogiesim.stability.ride) drives on the next realisation, one for all
        k = _seed_index(name, spec)
        irr = _nested_irregularities(
            TrackIrregularities,
            length,
            irregularity.dx,
            irregularity.seed + 101 * (k + 1),
            irregularity.band,
            spectrum=irregularity.spectrum,
            scale=irregularity.scale,
            cache=realisations,
        )
        track = track_input(irr, layout, ramp=(x_start + ramp, x_start + 2 * ramp))
        out[name] = Scenario(
            name,
            spec.pair,
            float(speed),
            tables[spec.pair],
            track,
            duration=m1 / speed,
            t_measure=(m0 / speed, m1 / speed),
            x_start=x_start,
            section_m=getattr(spec, "section_m", 0.0),
        )
    ct = creep_table if creep_table is not None else get_creep_table(nu=vehicle.nu)
    return ScenarioSetup(
        vehicle,
        out,
        ct.data,
        ct.grid,
        simulation.h,
        simulation.out_dt,
        simulation.lift_time,
        simulation.h_lambda,
        fidelity,
        csi,
    )


def _nested_irregularities(
    cls,
    length: float,
    dx: float,
    seed: int,
    band,
    tail: float = TAIL_M,
    spectrum="tbt3352",
    scale=1.0,
    cache: dict | None = None,
) -> object:
    """The first ``length`` m of one seeded realisation of REALISATION_M metres (or of ``length`` if that is
    longer), so that a longer scenario measures further along the same track instead of on a new one.
    ``spectrum`` and ``scale``: the spectrum (bogiesim.track.irregularity.SPECTRA) and amplitude factor; the
    random phases depend on the seed only, so a scaled or other spectrum keeps the same phases.

    A cosine fade to zero over ``tail`` metres is appended past ``length`` (never reached by a wheelset): the
    cut piece is not periodic, and the kernel's periodic differences at x = 0 would otherwise see the cut
    end (a length-dependent kick to the rear wheelset at the start). ``cache``: {key: realisation} shared
    by the scenarios of one setup, so that scenarios on the same realisation generate it once."""
    key = (max(REALISATION_M, length + tail), dx, seed, tuple(band), spectrum, scale)
    full = None if cache is None else cache.get(key)
    if full is None:
        full = cls.generate(key[0], dx, seed, wavelength_range=band, scale=scale, spectrum=spectrum)
        if cache is not None:
            cache[key] = full
    n_tail = max(int(np.ceil(tail / dx)), 2)
    n = min(int(np.ceil(length / dx)) + 1 + n_tail, full.n)
    fade = np.ones(n)
    fade[n - n_tail :] = 0.5 + 0.5 * np.cos(np.pi * np.arange(1, n_tail + 1) / n_tail)
    return replace(
        full,
        vertical=full.vertical[:n] * fade,
        alignment=full.alignment[:n] * fade,
        cross_level=full.cross_level[:n] * fade,
        gauge=full.gauge[:n] * fade,
    )
