"""The wheel-wear campaign (paper §5.3.2): the wheel profile worn step by step over the route's mileage.

One step (:func:`campaign_step`), starting from the wheel profile of the previous step:

1. **simulate** every segment type of the route (bogiesim.wear.route) once, recording the per-contact-point
   channels, on the contact table of the current wheel on the route's rail;
2. **wear** of each run over its measured window (bogiesim.wear.wear_from_run: Archard/KTH or USFD over the
   FASTSIM grid of every contact point and sample, mapped onto the wheel profile, smeared over 2 pi r0), as
   depth per metre run, combined over the wheels (left and right curves by mirror symmetry, both running
   directions: bogiesim.wear.route.combine_wheels, all eight wheels for the one profile the simulator
   carries);
3. **scale** to the step: depth = step_km x sum over segments of share x depth per metre;
4. **smooth** it (bogiesim.wear.smooth_depth: a volume-conserving moving average of ``smoothing_mm``);
5. **update** the profile (bogiesim.wear.apply_wear: removed along the normal; a self-intersecting profile,
   a lost flange or a step deeper than ``max_step_depth_mm`` stops the campaign: :class:`CampaignStopped`,
   naming the step and the value, the last good step kept in the checkpoint);
6. **rebuild** the contact table of the worn wheel (``table_dy_mm``) and measure it: EN 15302 equivalent
   conicity at ``conicity_amplitude_mm`` (bogiesim.contact.conicity) and the linear critical speed of the
   design at that conicity (bogiesim.stability.linear.linear_critical_speed on the equivalent-conicity
   cone contact).

Measures of the worn wheel (docs/physics.md §7): the depth across the tread is the radial difference of the
new and the worn profile on the lateral grid, F_0(s) - F_k(s); the maximum wear depth is its maximum; the
wear width is the lateral extent from the first to the last grid point where the depth is at least
``width_fraction`` of that maximum.

Resumable (bogiesim.state.Checkpoint): every finished step is stored atomically as one snapshot
(``step_0001`` ...) with the worn profile and all that step's results, so a kill loses at most the step in
flight; run again with the same settings and design, the campaign continues after the last stored step and
gives the same numbers. The checkpoint key hashes every config value the campaign depends on
(:func:`campaign_config`), the design and the wear, scenario and contact code, but not the mileage to run
to (``until_km``): a longer campaign continues a shorter one.

Serial within one campaign: a step's seven runs take about a second together (the wear post-processing and
the table rebuild dominate), and the workflow runs one campaign per design, two at once on two cores, so
worker processes (bogiesim.parallel.run_batch) would only add their start-up and the pickling of the setup.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field, replace

import numpy as np

from ..config import deep_merge, schema_defaults, validate_section
from ..errors import BogiesimError, ConfigError
from ..units import KMH, MM
from .route import UPDATE_WHEELS, WHEEL_CLASSES, Route, combine_wheels, route_config, route_from_config

log = logging.getLogger("bogiesim.wear")

KM = 1000.0
# library code the campaign's numbers depend on (checkpoint key, workflow params)
CODE_MODULES = (
    "bogiesim.wear",
    "bogiesim.scenarios",
    "bogiesim.contact.conicity",
    "bogiesim.stability.linear",
)
TIMING_KEYS = ("simulation_s", "wear_s", "update_s", "table_s", "stability_s")
_clock = time.process_time  # step timings: CPU seconds of this process (a shared machine's wall time is not)


class CampaignStopped(BogiesimError, RuntimeError):
    """A step could not be completed (worn profile self-intersects, flange lost, step too deep, a run
    diverged or derailed): names the step, its mileage and the value; ``last_good`` is the last finished
    :class:`StepRecord` (the new wheel's record 0 if none), kept in the checkpoint."""

    def __init__(self, message: str, step: int, last_good):
        super().__init__(message)
        self.step = step
        self.last_good = last_good


@dataclass(frozen=True)
class CampaignSettings:
    """The ``wear.campaign`` section in SI: ``step`` and ``until`` (m of running), ``smoothing`` window,
    ``max_step_depth``, lateral ``grid_step``, contact-table ``table_dy``, output interval ``out_dt`` (s) of
    the wear runs, ``conicity_amplitude`` (m), ``width_fraction``, ``distribution_samples``; the adaptive
    update's ``max_update_depth`` (m) and ``max_substeps``; ``smoothing_passes`` of the moving average;
    ``conicity_amplitudes`` (m) at which the worn wheel's conicity function is also recorded."""

    step: float
    until: float
    smoothing: float
    max_step_depth: float
    grid_step: float
    table_dy: float
    out_dt: float
    conicity_amplitude: float
    width_fraction: float
    distribution_samples: int
    max_update_depth: float = 0.05e-3
    max_substeps: int = 16
    smoothing_passes: int = 3
    conicity_amplitudes: tuple = (2e-3, 3e-3, 4e-3)

    @property
    def n_steps(self) -> int:
        return n_steps(self.until, self.step)

    @classmethod
    def from_config(cls, campaign_cfg: dict | None) -> CampaignSettings:
        c = campaign_section(campaign_cfg)
        n_steps(float(c["until_km"]) * KM, float(c["step_km"]) * KM)  # a whole number of steps
        return cls(
            step=float(c["step_km"]) * KM,
            until=float(c["until_km"]) * KM,
            smoothing=float(c["smoothing_mm"]) * MM,
            max_step_depth=float(c["max_step_depth_mm"]) * MM,
            grid_step=float(c["grid_mm"]) * MM,
            table_dy=float(c["table_dy_mm"]) * MM,
            out_dt=1.0 / float(c["output_rate_hz"]),
            conicity_amplitude=float(c["conicity_amplitude_mm"]) * MM,
            width_fraction=float(c["width_fraction"]),
            distribution_samples=int(c["distribution_samples"]),
            max_update_depth=float(c["max_update_depth_mm"]) * MM,
            max_substeps=int(c["max_substeps"]),
            smoothing_passes=int(c["smoothing_passes"]),
            conicity_amplitudes=_amplitudes(c["conicity_amplitudes_mm"]),
        )


def _amplitudes(values) -> tuple:
    """The sorted, distinct EN 15302 amplitudes (m) of ``wear.campaign.conicity_amplitudes_mm`` (each in
    0.5-10 mm: the schema checks them, naming the key)."""
    return tuple(v * MM for v in sorted({float(v) for v in values}))


def n_steps(until: float, step: float) -> int:
    """Number of steps of ``step`` m to reach ``until`` m (a whole number: ConfigError otherwise)."""
    k = until / step
    if k < 1 - 1e-9 or abs(k - round(k)) > 1e-6:
        raise ConfigError(
            f"wear.campaign: until_km = {until / KM:g} km is not a whole number (>= 1) of step_km = "
            f"{step / KM:g} km steps"
        )
    return int(round(k))


def campaign_section(campaign_cfg: dict | None) -> dict:
    """``wear.campaign`` checked against the schema, missing keys from its defaults."""
    given = dict(campaign_cfg or {})
    validate_section("wear", {"campaign": given})
    return deep_merge(schema_defaults("wear", "campaign"), given)


def wear_section(cfg: dict) -> dict:
    """The whole ``wear:`` section of a config with every default filled (plain values, sorted keys)."""
    w = dict(cfg.get("wear") or {})
    validate_section("wear", w)
    out = {
        "model": dict(w.get("model") or {}),
        "route": route_config(w.get("route")),
        "campaign": campaign_section(w.get("campaign")),
        "contact_model": w.get("contact_model", schema_defaults("wear", "contact_model")),
    }
    return _sorted(out)


def _sorted(obj):
    if isinstance(obj, dict):
        return {k: _sorted(obj[k]) for k in sorted(obj)}
    if isinstance(obj, list | tuple):
        return [_sorted(v) for v in obj]
    return obj


def campaign_config(cfg: dict, until_km: bool = True) -> dict:
    """Every config value a campaign's numbers depend on, plain and sorted: the ``wear:`` section (defaults
    filled), the vehicle, the simulation, the scenarios' seed and irregularity, the track, the contact
    table's range and the route pair with its wheel and rail profiles. ``until_km=False`` leaves out the
    mileage to run to (the checkpoint key: a longer campaign continues a shorter one)."""
    from ..scenarios import scenarios_config

    w = wear_section(cfg)
    if not until_km:
        w["campaign"] = {k: v for k, v in w["campaign"].items() if k != "until_km"}
    pair = w["route"]["pair"]
    pairs = cfg.get("pairs") or {}
    if pair not in pairs:
        raise ConfigError(f"wear.route.pair = {pair!r} is not in pairs: ({sorted(pairs)})")
    spec = pairs[pair]
    sc = scenarios_config(cfg.get("scenarios"))
    ct = cfg.get("contact_table") or {}
    out = {
        "wear": w,
        "vehicle": cfg.get("vehicle") or {},
        "simulation": cfg.get("simulation") or {},
        "scenarios": {"seed": sc["seed"], "irregularity": sc["irregularity"]},
        "track": cfg.get("track") or {},
        "contact_table": {
            "y_max_mm": ct.get("y_max_mm"),
            "epsilon": ct.get("epsilon", schema_defaults("contact_table", "epsilon")),
        },
        "pairs": {pair: spec},
        "profiles": {n: cfg["profiles"][n] for n in (spec["wheel"], spec["rail"])},
    }
    return _sorted(out)


@dataclass(frozen=True)
class CampaignSetup:
    """What every step of one campaign shares: the route, the wear model, the settings, the vehicle, the
    scenario setup of the route's runs (tracks, creep table; its contact tables are replaced every step),
    the pair's profiles and track (the wheel is the new one), the lateral grid (m)."""

    route: Route
    model: object  # bogiesim.wear.WearModel
    settings: CampaignSettings
    scenario_setup: object  # bogiesim.scenarios.ScenarioSetup
    pair: object  # bogiesim.scenarios.PairProfiles (the new wheel, table_dy)
    grid: np.ndarray
    config: dict = field(default_factory=dict)  # campaign_config(cfg): the values the numbers depend on

    @property
    def vehicle(self):
        return self.scenario_setup.vehicle

    @classmethod
    def from_config(cls, cfg: dict) -> CampaignSetup:
        from ..scenarios import (
            build_setup,
            irregularity_spec,
            pair_from_config,
            scenarios_config,
            simulation_spec,
        )
        from ..vehicle.params import VehicleParams
        from . import WearModel

        conf = campaign_config(cfg)
        w = conf["wear"]
        route = route_from_config(w["route"])
        settings = CampaignSettings.from_config(w["campaign"])
        model = WearModel.from_config(w["model"])
        ct = {
            "y_max_mm": conf["contact_table"]["y_max_mm"],
            "dy_mm": settings.table_dy / MM,
            "model": w["contact_model"],
            "epsilon": conf["contact_table"]["epsilon"],
        }
        pair = pair_from_config({**cfg, "contact_table": ct}, route.pair)
        vehicle = VehicleParams.from_config(cfg.get("vehicle"))
        sim = replace(simulation_spec(cfg.get("simulation")), out_dt=settings.out_dt)
        irr = irregularity_spec(scenarios_config(cfg.get("scenarios")))
        setup = build_setup(vehicle, route.specs(), irr, sim, {route.pair: pair.table()})
        return cls(route, model, settings, setup, pair, profile_grid(pair.wheel, settings.grid_step), conf)


def profile_grid(profile, step: float) -> np.ndarray:
    """A uniform lateral grid of ``step`` (m) inside the wheel profile's range."""
    s0, s1 = profile.s_range
    n = int(math.floor((s1 - s0) / step + 1e-9))
    c = 0.5 * (s0 + s1 - n * step)
    return c + step * np.arange(n + 1)


@dataclass
class StepRecord:
    """One finished step (SI): ``step`` (0 = the new wheel), ``distance`` run (m), the worn profile's points
    (``profile_s``, ``profile_z``), on the grid the cumulative ``depth`` F_0 - F_k, this step's smoothed
    ``step_depth`` and unsmoothed ``step_depth_raw``, the unsmoothed step depth per wheel class
    (``class_depth``: {outer, inner}); ``max_depth``, ``width``; ``conicity`` (EN 15302 at the settings'
    amplitude) and the linear ``critical_speed`` (m/s, inf when stable in range) with its ``critical_status``
    and mode ``critical_label``; per segment the status, speed and maximum combined depth per metre
    (``segments``); the Figure 11 samples of the tangent run at the start of the step
    (``contact_position`` m, ``wear_number`` N, from the profile of ``distance - step``); ``timing``: CPU
    seconds of this process per part of the step; ``substeps`` the updates the step took (adaptive update,
    :func:`campaign_step`); ``conicity_function`` {amplitude m: (conicity, critical speed m/s, status,
    mode)} at the settings' ``conicity_amplitudes`` (:func:`_stability`)."""

    step: int
    distance: float
    profile_s: np.ndarray
    profile_z: np.ndarray
    depth: np.ndarray
    step_depth: np.ndarray
    step_depth_raw: np.ndarray
    class_depth: dict
    max_depth: float
    width: float
    conicity: float
    critical_speed: float
    critical_status: str
    critical_label: str
    segments: dict = field(default_factory=dict)
    contact_position: np.ndarray = field(default_factory=lambda: np.zeros(0))
    wear_number: np.ndarray = field(default_factory=lambda: np.zeros(0))
    timing: dict = field(default_factory=dict)
    substeps: int = 1
    conicity_function: dict = field(default_factory=dict)

    def profile(self, like):
        """The worn wheel as a bogiesim.profiles.Profile (kind, smoothing and name of ``like``)."""
        src = f"{like.source} worn {self.distance / KM:g} km"
        return like.with_points(self.profile_s, self.profile_z, source=src)


def wear_measures(grid, depth, fraction: float) -> tuple[float, float]:
    """(maximum depth, wear width) of a depth distribution on ``grid`` (m): the width from the first to the
    last grid point where the depth is at least ``fraction`` of its maximum (0 for no wear)."""
    depth = np.asarray(depth, float)
    dmax = float(np.max(depth)) if depth.size else 0.0
    if not dmax > 0.0:
        return 0.0, 0.0
    idx = np.nonzero(depth >= fraction * dmax)[0]
    return dmax, float(grid[idx[-1]] - grid[idx[0]])


def _stability(setup: CampaignSetup, x, rigid):
    """The worn wheel's EN 15302 equivalent conicity on the route's rail and the design's linear
    critical speed on that cone (bogiesim.stability.linear), at the settings' conicity_amplitude and at each
    of its conicity_amplitudes. ``rigid``: the wheel's rigid contact table (PairProfiles.tables): the
    conicity is the standard's, from the rigid geometry (the same as the stability study's pairs), whatever
    contact model the wear runs use. Returns (main, function): main (lam, speed m/s, status, mode label) at
    conicity_amplitude, function {amplitude: the same}."""
    from ..contact.conicity import equivalent_conicity
    from ..problem import DESIGN
    from ..stability.linear import linear_critical_speed

    params = setup.vehicle.with_design(DESIGN.named(x))
    st = setup.settings
    out = {}
    for a in sorted({st.conicity_amplitude, *st.conicity_amplitudes}):
        lam = equivalent_conicity(rigid, a, r0=setup.vehicle.r0)
        cs = linear_critical_speed(params, lam=max(lam, 1e-3))
        out[a] = (float(lam), float(cs.speed), cs.status, cs.label)
    function = {a: v for a, v in out.items() if a in st.conicity_amplitudes}
    return out[st.conicity_amplitude], function


def _with_table(setup: CampaignSetup, table):
    """The scenario setup with every route run on ``table``."""
    from ..vehicle.run import table_arrays

    sset = setup.scenario_setup
    wr = table_arrays(table, sset.vehicle, setup.route.pair)
    return replace(sset, scenarios={n: replace(sc, wr=wr) for n, sc in sset.scenarios.items()})


def run_channels() -> tuple:
    """The channels the wear runs record: the per-contact-point ones (bogiesim.vehicle.layout)."""
    from ..vehicle.layout import POINT_CHANNEL_NAMES

    return tuple(POINT_CHANNEL_NAMES)


def _window(result, t0: float, t1: float):
    """The run's samples with t0 <= t <= t1 (the measured window)."""
    t = result.out[:, 0]
    keep = (t >= t0 - 1e-9) & (t <= t1 + 1e-9)
    return replace(result, out=result.out[keep])


def _thin(a: np.ndarray, n: int) -> np.ndarray:
    if a.size <= n:
        return a
    return a[np.linspace(0, a.size - 1, n).round().astype(int)]


def initial_record(setup: CampaignSetup, x, rigid=None) -> StepRecord:
    """Record 0: the new wheel (no wear), its conicity and the design's linear critical speed there
    (``rigid``: the new wheel's rigid contact table, when already built)."""
    t = _clock()
    w = setup.pair.wheel
    rigid = setup.pair.tables()[0] if rigid is None else rigid
    (lam, speed, status, label), function = _stability(setup, x, rigid)
    z = np.zeros_like(setup.grid)
    return StepRecord(
        0,
        0.0,
        w.s.copy(),
        w.z.copy(),
        z,
        z.copy(),
        z.copy(),
        {k: z.copy() for k in WHEEL_CLASSES},
        0.0,
        0.0,
        lam,
        speed,
        status,
        label,
        timing={"stability_s": _clock() - t},
        conicity_function=function,
    )


def _route_rate(setup: CampaignSetup, x, table, wheel, where: str, k: int, prev: StepRecord, timing: dict):
    """Every route segment simulated on ``table`` (the contact table of ``wheel``): the mileage-weighted
    depth per metre run on the grid, combined over the update wheels and per wheel class, the per-segment
    summaries and the tangent run's Figure 11 samples."""
    from ..scenarios import run_scenario
    from . import wear_from_run

    st = setup.settings
    sset = _with_table(setup, table)
    v = setup.vehicle
    per_m = np.zeros_like(setup.grid)
    per_class = {c: np.zeros_like(setup.grid) for c in WHEEL_CLASSES}
    segments, cpos, wnum = {}, np.zeros(0), np.zeros(0)
    for seg in setup.route.segments:
        sc = sset.scenarios[seg.name]
        t = _clock()
        res = run_scenario(x, sset, seg.name, channels=run_channels())
        timing["simulation_s"] += _clock() - t
        if res.status != "ok":
            raise CampaignStopped(
                f"{where}: the run on route segment {seg.name!r} ended {res.status!r} at t = "
                f"{res.t_end:.3f} s of {sc.duration:.3f} s; the last good profile is that of step "
                f"{prev.step} ({prev.distance / KM:g} km)",
                k,
                prev,
            )
        t = _clock()
        rate = wear_from_run(
            _window(res, *sc.t_measure),
            setup.model,
            setup.grid,
            v.r0,
            speed_m_per_s=sc.speed,
            mu=v.mu,
            G=v.G,
            nu=v.nu,
            profile=wheel,  # patch widths projected on s by the profile slope (flange contacts)
        )
        timing["wear_s"] += _clock() - t
        d = combine_wheels(rate.depth_per_m, UPDATE_WHEELS)
        per_m += seg.share * d
        for c, wheels in WHEEL_CLASSES.items():
            per_class[c] += seg.share * combine_wheels(rate.depth_per_m, wheels)
        segments[seg.name] = {
            "status": res.status,
            "speed_m_per_s": seg.speed,
            "measured_m": rate.distance_m,
            "max_depth_per_m": float(d.max()),
            "h_s": res.h,
        }
        if not seg.is_curve:
            pos, wn = rate.contact_position.ravel(), rate.wear_number.ravel()
            ok = np.isfinite(pos)
            cpos, wnum = _thin(pos[ok], st.distribution_samples), _thin(wn[ok], st.distribution_samples)
    return per_m, per_class, segments, cpos, wnum


def substep_length(rate_max: float, left: float, n_done: int, settings: CampaignSettings) -> float:
    """Length (m) of the next update inside a step: all that is ``left`` of the step when the smoothed
    maximum rate ``rate_max`` (m per m) wears at most ``max_update_depth`` over it, else the length that
    wears exactly that much, but never shorter than an even share of ``left`` over the sub-steps still
    allowed (``max_substeps`` per step, ``n_done`` of them done), so that the step always ends."""
    allowed = settings.max_substeps - n_done
    if allowed <= 1 or not rate_max * left > settings.max_update_depth:
        return left
    return max(settings.max_update_depth / rate_max, left / allowed)


def campaign_step(setup: CampaignSetup, x, prev: StepRecord, table=None) -> tuple[StepRecord, object]:
    """Step ``prev.step + 1`` from the worn profile of ``prev`` for design ``x`` (SI vector, DESIGN order):
    (its StepRecord, the worn wheel's contact table). ``table``: the contact table of ``prev``'s profile
    when already built. Raises :class:`CampaignStopped` on a bad step.

    Adaptive update (docs/physics.md §7.7): where the route's wear rate on the current profile would remove
    more than ``max_update_depth`` over the rest of the step, the step runs as sub-steps (each simulated on
    the profile the previous one wore, :func:`substep_length`); the record holds the whole step."""
    from ..errors import ProfileError
    from . import apply_wear, smooth_depth

    k = prev.step + 1
    st = setup.settings
    dist = prev.distance + st.step
    timing = dict.fromkeys(TIMING_KEYS, 0.0)
    where = f"wear campaign step {k} ({prev.distance / KM:g} -> {dist / KM:g} km)"
    wheel = prev.profile(setup.pair.wheel)
    t = _clock()
    if table is None:
        table = replace(setup.pair, wheel=wheel).table()
    timing["table_s"] += _clock() - t
    raw_total = np.zeros_like(setup.grid)
    smoothed_total = np.zeros_like(setup.grid)
    class_total = {c: np.zeros_like(setup.grid) for c in WHEEL_CLASSES}
    done, n_sub, cpos, wnum, segments = 0.0, 0, None, None, {}
    while done < st.step * (1.0 - 1e-12):
        per_m, per_class, segments, cp, wn = _route_rate(setup, x, table, wheel, where, k, prev, timing)
        if cpos is None:  # Figure 11: the samples at the start of the step
            cpos, wnum = cp, wn
        t = _clock()
        rate_max = float(np.max(smooth_depth(setup.grid, per_m, st.smoothing, st.smoothing_passes)))
        length = substep_length(rate_max, st.step - done, n_sub, st)
        n_sub += 1
        raw = per_m * length
        smoothed = smooth_depth(setup.grid, raw, st.smoothing, st.smoothing_passes)
        try:
            worn = apply_wear(wheel, setup.grid, smoothed, st.max_step_depth)
        except ProfileError as e:
            sub = f" (sub-step {n_sub}, {length / KM:g} km from {(prev.distance + done) / KM:g} km)"
            raise CampaignStopped(
                f"{where}{sub if n_sub > 1 or length < st.step else ''}: {e}; the last good profile is that "
                f"of step {prev.step} ({prev.distance / KM:g} km)",
                k,
                prev,
            ) from None
        raw_total += raw
        smoothed_total += smoothed
        for c in WHEEL_CLASSES:
            class_total[c] += per_class[c] * length
        done += length
        wheel = worn
        timing["update_s"] += _clock() - t
        t = _clock()
        rigid, table = replace(setup.pair, wheel=worn).tables()
        timing["table_s"] += _clock() - t
    depth = setup.pair.wheel(setup.grid) - wheel(setup.grid)
    dmax, width = wear_measures(setup.grid, depth, st.width_fraction)
    t = _clock()
    (lam, speed, status, label), function = _stability(setup, x, rigid)
    timing["stability_s"] += _clock() - t
    rec = StepRecord(
        k,
        dist,
        wheel.s.copy(),
        wheel.z.copy(),
        depth,
        smoothed_total,
        raw_total,
        class_total,
        dmax,
        width,
        lam,
        speed,
        status,
        label,
        segments,
        cpos,
        wnum,
        timing,
        n_sub,
        function,
    )
    return rec, table


def checkpoint_for(root, setup: CampaignSetup, x, design: str = ""):
    """The bogiesim.state.Checkpoint of this campaign and design under ``root``."""
    from ..state import Checkpoint

    conf = dict(setup.config)
    camp = {k: v for k, v in conf["wear"]["campaign"].items() if k != "until_km"}
    conf["wear"] = {**conf["wear"], "campaign": camp}
    return Checkpoint.for_run(root, conf, CODE_MODULES, design=[float(v) for v in np.asarray(x, float)])


def _step_name(k: int) -> str:
    return f"step_{k:04d}"


def stored_steps(checkpoint) -> list:
    """The records stored in ``checkpoint`` (0, 1, ... up to the first missing one)."""
    out = []
    while True:
        rec = checkpoint.load(_step_name(len(out)))
        if rec is None:
            return out
        out.append(rec)


@dataclass
class CampaignResult:
    """The records (0 = new wheel, then every step) and how many were restored from a checkpoint."""

    records: list
    restored: int = 0

    @property
    def last(self) -> StepRecord:
        return self.records[-1]


def _eta(left_steps: int, per_step: float) -> str:
    from ..parallel import _duration

    return _duration(left_steps * per_step)


def run_campaign(
    setup: CampaignSetup,
    x,
    *,
    until: float | None = None,
    checkpoint=None,
    resume: bool = True,
    on_step=None,
    label: str = "wear",
) -> CampaignResult:
    """The campaign for design ``x`` (SI vector in DESIGN order) up to ``until`` m (default the settings'),
    from the last step stored in ``checkpoint`` when ``resume`` (else from the new wheel, dropping what is
    stored). ``on_step(record, total_steps)`` is called after each finished step (progress bars). A progress
    line per step goes to the ``bogiesim.wear`` logger: mileage, maximum depth, time per step, ETA."""
    until = setup.settings.until if until is None else float(until)
    total = n_steps(until, setup.settings.step)
    records = []
    if checkpoint is not None:
        if resume:
            records = stored_steps(checkpoint)[: total + 1]
        else:
            checkpoint.clear()
    restored = len(records)
    if restored:
        log.info(
            "%s: %d steps restored from %s (%.0f km)",
            label,
            restored - 1,
            checkpoint.path,
            records[-1].distance / KM,
        )
    table = None
    if not records:
        rigid, table = setup.pair.tables()
        records.append(initial_record(setup, x, rigid))
        if checkpoint is not None:
            checkpoint.save(_step_name(0), records[0])
    times = []
    while records[-1].step < total:
        t = time.perf_counter()
        rec, table = campaign_step(setup, x, records[-1], table)
        records.append(rec)
        if checkpoint is not None:
            checkpoint.save(_step_name(rec.step), rec)
        times.append(time.perf_counter() - t)
        eta = _eta(total - rec.step, float(np.mean(times)))
        log.info(
            "%s: %.0f/%.0f km (step %d/%d), max depth %.4f mm, width %.1f mm, conicity %.3f, "
            "step %.1f s, ETA %s",
            label, rec.distance / KM, until / KM, rec.step, total, rec.max_depth / MM, rec.width / MM,
            rec.conicity, times[-1], eta,
        )  # fmt: skip
        if on_step is not None:
            on_step(rec, total)
    return CampaignResult(records, restored)


# --- tables of a finished campaign (artefacts; SI columns) ---------------------------------------------
def summary_frame(records, design: str = ""):
    """One row per record: design, step, distance_m, max_depth_m, width_m, conicity, critical speed (m/s),
    status and mode, the updates the step took (``substeps``) and its time breakdown (s), and per amplitude
    A of the conicity function ``conicity_<A>mm`` and ``critical_speed_<A>mm_m_per_s`` (A in mm, "." as
    "p": conicity_2p5mm)."""
    import pandas as pd

    rows = []
    for r in records:
        row = {
            "design": design,
            "step": r.step,
            "distance_m": r.distance,
            "max_depth_m": r.max_depth,
            "width_m": r.width,
            "conicity": r.conicity,
            "critical_speed_m_per_s": r.critical_speed,
            "critical_status": r.critical_status,
            "critical_label": r.critical_label,
            "max_step_depth_m": float(np.max(r.step_depth)),
            "substeps": int(getattr(r, "substeps", 1)),
        }
        for a, (lam, speed, _, _) in sorted(getattr(r, "conicity_function", {}).items()):
            mm = f"{a / MM:g}".replace(".", "p")
            row[f"conicity_{mm}mm"] = lam
            row[f"critical_speed_{mm}mm_m_per_s"] = speed
        row.update({k: float(r.timing.get(k, 0.0)) for k in TIMING_KEYS})
        rows.append(row)
    return pd.DataFrame(rows)


def depth_frame(records, grid, design: str = ""):
    """Long table: design, step, distance_m, s_m, depth_m (cumulative), step_depth_m (smoothed),
    step_depth_raw_m and the unsmoothed step depth of each wheel class (step_depth_<class>_m)."""
    import pandas as pd

    parts = []
    for r in records:
        d = {
            "design": design,
            "step": r.step,
            "distance_m": r.distance,
            "s_m": grid,
            "depth_m": r.depth,
            "step_depth_m": r.step_depth,
            "step_depth_raw_m": r.step_depth_raw,
        }
        d.update({f"step_depth_{c}_m": r.class_depth[c] for c in WHEEL_CLASSES})
        parts.append(pd.DataFrame(d))
    return pd.concat(parts, ignore_index=True)


def profile_frame(records, design: str = ""):
    """Long table of the worn profiles: design, step, distance_m, s_m, z_m (bogiesim.profiles convention)."""
    import pandas as pd

    return pd.concat(
        [
            pd.DataFrame(
                {
                    "design": design,
                    "step": r.step,
                    "distance_m": r.distance,
                    "s_m": r.profile_s,
                    "z_m": r.profile_z,
                }
            )
            for r in records
        ],
        ignore_index=True,
    )


def distribution_frame(records, design: str = ""):
    """Figure 11's samples: design, step, distance_m (the profile's mileage: the step's start),
    contact_position_m, wear_number_N (tangent run, all wheels)."""
    import pandas as pd

    parts = [
        pd.DataFrame(
            {
                "design": design,
                "step": r.step,
                "distance_m": prev.distance,
                "contact_position_m": r.contact_position,
                "wear_number_N": r.wear_number,
            }
        )
        for prev, r in zip(records[:-1], records[1:], strict=True)
    ]
    if not parts:
        return pd.DataFrame(columns=["design", "step", "distance_m", "contact_position_m", "wear_number_N"])
    return pd.concat(parts, ignore_index=True)


def speeds_kmh(route: Route) -> dict:
    return {s.name: s.speed / KMH for s in route.segments}


def write_worn_profiles(records, like, folder, stem: str = "wheel") -> list:
    """Write every record's worn wheel as a two-column mm CSV and a SIMPACK ``.prw`` into ``folder``
    (``<stem>_<km>km.csv/.prw``, atomically): files a user feeds back with ``profiles: {X: {kind: wheel,
    file: ...}}`` (with ``origin: file`` to keep the worn radius at the rolling circle; by default the reader
    refers z to s = 0) or reads in other tools. Returns the paths."""
    from pathlib import Path

    from ..profiles import write_profile, write_profile_simpack

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for r in records:
        p = r.profile(like)
        p = p.with_points(p.s, p.z, name=f"{stem}_{r.distance / KM:07.0f}km")
        base = folder / p.name
        out.append(write_profile(p, base.with_suffix(".csv")))
        out.append(write_profile_simpack(p, base.with_suffix(".prw")))
    return out


def write_campaign(records, setup: CampaignSetup, paths: dict, design: str, stopped: str = "",
                   stem: str = "wheel") -> None:  # fmt: skip
    """Write a campaign's artefacts atomically: ``paths`` {"summary", "depth", "profiles", "distributions":
    parquet files; "files": the folder of the worn profiles' CSV and .prw, :func:`write_worn_profiles`}, the
    design's name and why the campaign stopped ("" when it ran to its end) in every table's metadata."""
    from ..artefacts import write_table

    meta = {"design": design, "stopped": stopped}
    write_table(summary_frame(records, design), paths["summary"], meta)
    write_table(depth_frame(records, setup.grid, design), paths["depth"], meta)
    write_table(profile_frame(records, design), paths["profiles"], meta)
    write_table(distribution_frame(records, design), paths["distributions"], meta)
    write_worn_profiles(records, setup.pair.wheel, paths["files"], stem=stem)
