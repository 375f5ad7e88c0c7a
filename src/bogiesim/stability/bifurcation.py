"""Nonlinear critical speed: brute-force speed steps and a slow speed ramp of the nonlinear model on ideal
straight track (paper §5.3.1, Figure 9; docs/physics.md, "Nonlinear critical speed"). True, "On the theory
of nonlinear dynamics and its applications in vehicle systems dynamics", Vehicle System Dynamics 31, 1999,
on why two initial conditions are needed: below the linear critical speed a large limit cycle may coexist
with the stable stationary motion, and the nonlinear critical speed is where that cycle dies as the speed
falls (the fold of the periodic branch).

Kick (documented initial condition, :func:`kick_state`): every wheelset displaced laterally by the kick
amplitude, at rest, everything else centred and at rest, the Maxwell damper states at zero.
``kick_small`` (0.5 mm) probes the stationary solution (it grows only where that is unstable);
``kick_large`` (8 mm, about the flange clearance) lands on a large limit cycle where one exists.

Branches (method column of the table):

* ``brute_force_small``: at each speed of the grid, a run from the small kick (independent runs). The
  lowest grid speed where it loses stability (:func:`_lost`: it settles on a cycle, fails, or ends
  unsettled above its kick) and the grid speed below bracket the small kick's loss of stability, bisected
  like the fold (each midpoint a run from the small kick) to at most ``fold_bracket``.
* ``brute_force_large``: from the large kick at the top speed, then downward in speed, each speed starting
  from the settled end state of the speed above (``continue_large``; the full state with the damper states,
  SimResult.x_end) while that is a cycle, so the branch follows the cycle down to where it dies; after a
  point that fell to the stationary solution, or a run that ended derailed, off the table or diverged, the
  next speed starts from the large kick again (on ideal track a run continued from the centred state stays
  centred even where that is unstable, so it could not find a cycle region lower down). Without
  ``continue_large`` every speed starts from the large kick. The lowest step where the branch falls from a
  cycle to the stationary solution brackets the fold; the bracket is then halved (a run at the midpoint
  from the cycle state at its upper end) until it is at most ``fold_bracket`` wide, and halved once more
  as the check: the change of its midpoint in that last halving is reported with the bracket's width.
* ``large_half_step`` (the check of the speed step, :func:`step_check`): from the large branch's cycle one
  grid step above the fold's lowest cycle, downward at half the speed step until the cycle dies, bisected
  to the same width; how far its midpoint lies from the fold's is reported (a path-dependent fold, e.g. a
  flange cycle that survives lower when approached in finer steps, shows here).
* ``ramp``: from the settled cycle of the large branch ``ramp_margin`` above the fold bracket (inside the
  run of cycles directly above it), the speed falls at the constant rate ``ramp_rate`` (a speed table over
  distance, bogiesim.vehicle.inputs) to ``ramp_margin`` below it (below speed_min if need be), and again at
  half the rate; while the slowest ramp still lags the bisected fold by more than RAMP_LAG_TARGET (2 km/h,
  or fold_bracket where that is coarser) or does not pass it, at half that rate again, at most
  MAX_RAMP_HALVINGS more times. Amplitude along the ramp: half the peak-to-peak range of y over a centred
  sliding window of ``window`` s, at the speed of the window centre. The ramp's fold estimate is the speed
  at which that amplitude first falls below ``stationary_amplitude``; it lags the true fold by the decay
  time of the dying cycle times the rate, so it converges as the rate falls: the table gives the slowest
  rate's estimate, its lag below the bisected fold and its change from the rate twice as fast (a
  cross-check of the bisection).

Amplitude and settling criterion (:func:`settled_amplitude`): the wheelset-0 lateral displacement y of a run;
its amplitude A = half the peak-to-peak range over the last ``window`` seconds. The run is *settled* when
the amplitude over the window before, A_prev, agrees, |A - A_prev| <= SETTLE_RTOL max(A, A_prev), or both
are below ``stationary_amplitude`` (the stationary solution). A run is done in blocks of ``duration``
seconds, each continued from the last one's end state, until it settles or ``max_duration`` is reached
(then it is marked unsettled). A settled point with A >= ``stationary_amplitude`` is a limit cycle; a run
that leaves the contact table, derails or diverges is marked by its status, and an unsettled one is marked
unsettled: never a silent NaN (such a point's amplitude is the largest |y| it reached).

Type of bifurcation (:func:`bifurcation_type`), from the real-profile sweeps themselves: the small kick's
loss of stability against the large branch's fold. Subcritical when the fold lies below the loss of
stability by more than ``fold_bracket`` beyond both brackets (hysteresis); supercritical when the two agree
to within that and the cycle appears small (at most CONTINUOUS_AMPLITUDE: it grows from small amplitude);
"no limit cycle" when neither branch holds a cycle in the range; otherwise "undetermined", with the reason.
The linear critical speed (the Hopf point of the linearised model on the equivalent-conicity contact of the
pair's conicity, bogiesim.stability.linear) is reported beside it, not used for the type: the two models
differ in their contact, and the real tables' kink at the centre makes a Hopf point of the real-profile
model ill-defined (docs/physics.md §10).

Everything SI (m, s, m/s); :func:`settings_from_config` is the config boundary (km/h, mm, km/h/s).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from ..errors import ConfigError, check_range
from ..units import KMH, MM
from . import _vehicle
from .linear import SPEED_RANGE, check_speed

KICK_SMALL = 0.5e-3  # m
KICK_LARGE = 8e-3  # m
STATIONARY_AMPLITUDE = 5e-5  # m (0.05 mm): below this the motion is the stationary solution
SETTLE_RTOL = 0.05
METHODS = ("brute_force_small", "brute_force_large", "ramp", "large_half_step")
BRANCH_COLUMNS = ("design", "pair", "method", "speed_m_per_s", "speed_kmh", "amplitude_m", "stable",
                  "settled", "status", "kick_m", "t_end_s", "ramp_rate_m_per_s2")  # fmt: skip
CHANNEL = "y_ws0"


@dataclass(frozen=True)
class BifurcationSettings:
    """SI settings of a bifurcation study (module docstring): speed grid from ``speed_min`` to ``speed_max``
    at ``speed_step`` (m/s); runs in blocks of ``duration`` up to ``max_duration`` (s), settling over
    ``window`` (s); kicks (m); ``continue_large``; ``ramp_rate`` (m/s^2, > 0 falling; 0 = no ramp),
    ``ramp_margin`` (m/s); ``fold_bracket`` (m/s); ``stationary_amplitude`` (m); ``conicity_amplitude``
    (m, the EN 15302 amplitude of the pair's equivalent conicity for the linear critical speed); step
    bounds ``h_max`` (s), ``h_lambda``; output interval ``out_dt`` (s); ``pairs`` (names); ``contact_model``
    of the runs' tables (rigid or elastic: :func:`stability_tables`)."""

    speed_min: float = 100.0 * KMH
    speed_max: float = 900.0 * KMH
    speed_step: float = 20.0 * KMH
    duration: float = 10.0
    max_duration: float = 40.0
    window: float = 2.0
    kick_small: float = KICK_SMALL
    kick_large: float = KICK_LARGE
    continue_large: bool = True
    ramp_rate: float = 1.0 * KMH
    ramp_margin: float = 20.0 * KMH
    fold_bracket: float = 2.0 * KMH
    stationary_amplitude: float = STATIONARY_AMPLITUDE
    conicity_amplitude: float = 3e-3
    h_max: float = 5e-3
    h_lambda: float = 2.7
    out_dt: float = 5e-3
    contact_model: str = "elastic"
    pairs: tuple = ("NW-MR", "NW-SR", "WW-SR")

    def __post_init__(self):
        lo, hi = SPEED_RANGE
        check_range("stability.speed_min [m/s]", self.speed_min, lo, hi)
        check_range("stability.speed_max [m/s]", self.speed_max, self.speed_min, hi, lo_open=True)
        span = (self.speed_max - self.speed_min) * (1 + 1e-12)  # a step of the whole range, in km/h, passes
        check_range("stability.speed_step [m/s]", self.speed_step, 0.0, span, lo_open=True)
        check_range("stability.window [s]", self.window, 0.0, 60.0, lo_open=True)
        check_range("stability.duration [s]", self.duration, 2 * self.window, 600.0)
        check_range("stability.max_duration [s]", self.max_duration, self.duration, 3600.0)
        for k in ("kick_small", "kick_large"):
            check_range(f"stability.{k} [m]", getattr(self, k), 0.0, 0.015, lo_open=True)
        check_range("stability.ramp_rate [m/s^2]", self.ramp_rate, 0.0, 10.0)
        check_range("stability.fold_bracket [m/s]", self.fold_bracket, 0.0, self.speed_step, lo_open=True)
        check_range("stability.stationary_amplitude [m]", self.stationary_amplitude, 0.0, 1e-3, lo_open=True)

    @property
    def speeds(self) -> np.ndarray:
        """The speed grid (m/s), ascending, from speed_min to speed_max (included)."""
        n = int(math.floor((self.speed_max - self.speed_min) / self.speed_step + 1e-9))
        v = np.minimum(self.speed_min + self.speed_step * np.arange(n + 1), self.speed_max)
        if math.isclose(v[-1], self.speed_max, rel_tol=1e-9):
            v[-1] = self.speed_max
            return v
        return np.append(v, self.speed_max)

    def check_speed(self, speed, key: str = "speed [km/h]") -> float:
        """``speed`` (m/s) in [speed_min, speed_max], or ConfigError naming ``key``, value and range."""
        check_range(key, float(speed) / KMH, self.speed_min / KMH, self.speed_max / KMH)
        return float(speed)

    def check_pair(self, pair: str) -> str:
        if pair not in self.pairs:
            raise ConfigError(
                f"stability.pairs: pair {pair!r} is not in the configured pairs {list(self.pairs)}"
            )
        return pair

    def with_speed_range(self, lo: float, hi: float) -> BifurcationSettings:
        """The same settings over [lo, hi] (m/s), which must lie inside the configured range."""
        lo, hi = (
            self.check_speed(lo, "speed range low [km/h]"),
            self.check_speed(hi, "speed range high [km/h]"),
        )
        if not lo < hi:
            raise ConfigError(
                f"speed range [{lo / KMH:g}, {hi / KMH:g}] km/h: the low end must be below the high"
            )
        return replace(self, speed_min=lo, speed_max=hi, speed_step=min(self.speed_step, hi - lo),
                       fold_bracket=min(self.fold_bracket, hi - lo))  # fmt: skip


def settings_from_config(cfg: dict) -> BifurcationSettings:
    """The ``stability:`` section (schema-checked, defaults filled from the schema) and ``simulation:``'s
    step bounds and output rate as SI :class:`BifurcationSettings`; every pair must be in ``pairs:``."""
    from ..config import deep_merge, schema_defaults, validate_section
    from ..scenarios.spec import simulation_spec

    given = cfg.get("stability") or {}
    validate_section("stability", given)
    s = deep_merge(schema_defaults("stability"), given)
    sim = simulation_spec(cfg.get("simulation"))
    known = cfg.get("pairs") or {}
    for i, p in enumerate(s["pairs"]):
        if p not in known:
            raise ConfigError(f"config: key stability.pairs[{i}] = {p!r} is not in pairs: ({sorted(known)})")
    if s["speed_max_kmh"] <= s["speed_min_kmh"]:
        raise ConfigError(f"config: key stability.speed_max_kmh = {s['speed_max_kmh']!r} must exceed "
                          f"stability.speed_min_kmh = {s['speed_min_kmh']!r}")  # fmt: skip
    return BifurcationSettings(
        speed_min=s["speed_min_kmh"] * KMH,
        speed_max=s["speed_max_kmh"] * KMH,
        speed_step=s["speed_step_kmh"] * KMH,
        duration=float(s["settle_block_s"]),
        max_duration=float(s["settle_max_s"]),
        window=float(s["settle_window_s"]),
        kick_small=s["kick_small_mm"] * MM,
        kick_large=s["kick_large_mm"] * MM,
        continue_large=bool(s["continue_large"]),
        ramp_rate=s["ramp_rate_kmh_per_s"] * KMH,
        ramp_margin=s["ramp_margin_kmh"] * KMH,
        fold_bracket=s["fold_bracket_kmh"] * KMH,
        stationary_amplitude=s["stationary_amplitude_mm"] * MM,
        conicity_amplitude=s["conicity_amplitude_mm"] * MM,
        h_max=sim.h,
        h_lambda=sim.h_lambda,
        out_dt=sim.out_dt,
        pairs=tuple(s["pairs"]),
        contact_model=str(s["contact_model"]),
    )


def stability_tables(profiles, model: str, elastic=None):
    """(rigid, run): the pair's rigid contact table (its EN 15302 conicity is the linear model's) and the
    table the sweeps and the shooting run on, the rigid one or, for ``model`` "elastic", the elastic one
    built from it (``elastic`` a bogiesim.contact.elastic.ElasticContact). ``profiles``: a
    bogiesim.scenarios.build.PairProfiles (its own contact model is ignored)."""
    from dataclasses import replace

    if model not in ("rigid", "elastic"):
        raise ConfigError(f"stability.contact_model = {model!r} is not allowed: rigid or elastic")
    if model == "elastic" and elastic is None:
        raise ConfigError("stability.contact_model = 'elastic' needs the elastic contact model's settings")
    return replace(profiles, elastic=elastic if model == "elastic" else None).tables()


def kick_state(amplitude: float) -> np.ndarray:
    """Body state (46) with every wheelset displaced laterally by ``amplitude`` (m), all else at rest."""
    check_range("kick amplitude [m]", amplitude, 0.0, 0.015, lo_open=True)
    x = np.zeros(_vehicle.N_BODY)
    names = _vehicle.state_names("held")
    for w in range(4):
        x[names.index(f"ws{w}.y")] = amplitude
    return x


def settled_amplitude(t, y, window: float, stationary_amplitude: float = STATIONARY_AMPLITUDE) -> dict:
    """Amplitudes over the last window and the one before (module docstring) and the settling verdict."""
    t, y = np.asarray(t), np.asarray(y)
    if t.size < 4 or t[-1] - t[0] < 2 * window:
        raise ConfigError(f"settling needs two windows of {window:g} s; the run covers {t[-1] - t[0]:.3g} s")
    last = t > t[-1] - window
    prev = (t > t[-1] - 2 * window) & ~last
    a, a_prev = (0.5 * float(np.ptp(y[m])) for m in (last, prev))
    stationary = max(a, a_prev) < stationary_amplitude
    settled = stationary or abs(a - a_prev) <= SETTLE_RTOL * max(a, a_prev)
    return {"amplitude_m": a, "amplitude_prev_m": a_prev, "settled": bool(settled),
            "stationary": bool(stationary)}  # fmt: skip


class _Runner:
    """Runs of one design on one contact at a fixed step (the one chosen at the lowest speed, where the
    creep damping f/V is stiffest), recording wheelset 0's lateral displacement."""

    def __init__(self, params, wr, settings: BifurcationSettings, creep_table=None, h=None):
        from ..vehicle.inputs import creep_table_for

        self.params, self.wr, self.s = params, wr, settings
        self.track = _vehicle.track_input()
        self.creep = creep_table_for(params) if creep_table is None else creep_table
        if h is None:
            h = _vehicle.step(params, settings.speed_min, wr, self.track, settings.h_max, settings.h_lambda,
                              self.creep)  # fmt: skip
        self.h = float(h)

    def run(self, speed, duration, x0, x_start=0.0):
        return _vehicle.simulate(self.params, speed, self.wr, self.track, duration, h=self.h,
                                 out_dt=self.s.out_dt, x0=x0, x_start=x_start, creep_table=self.creep,
                                 channels=[CHANNEL])  # fmt: skip

    def point(self, speed: float, x0) -> tuple[dict, np.ndarray | None]:
        """One settled point at ``speed`` from state ``x0``: (row, end state or None when the run failed)."""
        s = self.s
        t_total, x, x_start = 0.0, x0, 0.0
        while True:
            r = self.run(speed, s.duration, x, x_start)
            t_total += r.t_end
            y = r.channel(CHANNEL)
            if r.status != "ok":
                amp = float(np.max(np.abs(y))) if y.size else 0.0
                row = {"amplitude_m": amp, "settled": False, "stationary": False, "status": r.status}
                return {**row, "t_end_s": t_total, "speed_m_per_s": float(speed)}, None
            a = settled_amplitude(r.channel("t"), y, s.window, s.stationary_amplitude)
            x, x_start = r.x_end, r.s_end
            if a["settled"] or t_total + s.duration > s.max_duration + 1e-9:
                status = "ok" if a["settled"] else "unsettled"
                row = {"amplitude_m": a["amplitude_m"], "settled": a["settled"],
                       "stationary": a["stationary"], "status": status, "t_end_s": t_total,
                       "speed_m_per_s": float(speed)}  # fmt: skip
                return row, x

    def ramp(self, v0: float, v1: float, rate: float, x0) -> pd.DataFrame:
        """A run whose speed falls from v0 to v1 (m/s) at ``rate`` (m/s^2) from state x0, then holds v1 for
        two windows: speed_m_per_s (at the centre of each sliding window), amplitude_m, status."""
        s = self.s
        dist = (v0**2 - v1**2) / (2 * rate)
        duration = (v0 - v1) / rate + 2 * s.window
        r = self.run((np.array([0.0, dist]), np.array([v0, v1])), duration, x0)
        t, y = r.channel("t"), r.channel(CHANNEL)
        n = max(int(round(s.window / s.out_dt)), 1)
        if y.size < n + 1:
            return pd.DataFrame({"speed_m_per_s": [v0], "amplitude_m": [0.0], "status": [r.status]})
        ser = pd.Series(y)
        amp = 0.5 * (ser.rolling(n, center=True).max() - ser.rolling(n, center=True).min()).to_numpy()
        ok = np.isfinite(amp)
        tc = t[ok]
        v = np.maximum(v0 - rate * tc, v1)
        return pd.DataFrame({"speed_m_per_s": v, "amplitude_m": amp[ok], "status": r.status})


def _alive(row: dict) -> bool:
    """A large-branch row that is not the stationary solution: a limit cycle, an unsettled motion or a
    failed run (derailed, left the table, diverged)."""
    return not row["_stationary"]


def _branch_row(row, method, kick, design, pair, rate=0.0) -> dict:
    v = row["speed_m_per_s"]
    return {"design": design, "pair": pair, "method": method, "speed_m_per_s": v, "speed_kmh": v / KMH,
            "amplitude_m": float(row["amplitude_m"]),
            "stable": bool(row["settled"] and row["status"] == "ok"),
            "settled": bool(row["settled"]), "status": row["status"], "kick_m": float(kick),
            "t_end_s": float(row.get("t_end_s", 0.0)), "ramp_rate_m_per_s2": float(rate)}  # fmt: skip


class _Store:
    """Finished points by (batch, index) in an optional bogiesim.state.Checkpoint: a point is taken from it
    only when its item (method, speed, start state) is bit for bit the one asked for."""

    def __init__(self, checkpoint, progress):
        self.ck, self.progress = checkpoint, progress
        self.cache = {}

    def get(self, batch, index, item, fn):
        if self.ck is not None:
            if batch not in self.cache:
                self.cache[batch] = self.ck.stored(batch)
            got = self.cache[batch].get(index)
            if got is not None and _same(got[0], item):
                if self.progress is not None:
                    self.progress.restored(1)
                return got[1]
        out = fn()
        if self.ck is not None:
            self.ck.store(batch, index, item, out)
        if self.progress is not None:
            self.progress.update(1)
        return out


def _same(a, b) -> bool:
    import pickle

    return pickle.dumps(a, protocol=pickle.HIGHEST_PROTOCOL) == pickle.dumps(
        b, protocol=pickle.HIGHEST_PROTOCOL
    )


def _key(x) -> bytes:
    return np.ascontiguousarray(x, dtype=float).tobytes()


def _lost(row: dict, s: BifurcationSettings) -> bool:
    """Whether a small-kick run shows the stationary solution unstable: it settled on a cycle (amplitude >=
    stationary_amplitude), it failed (derailed, left the table, diverged), or it did not settle and ends
    above the kick it started from (still growing). An unsettled run below its kick is still decaying."""
    if row["status"] == "unsettled":
        return float(row["amplitude_m"]) > float(row["kick_m"])
    if row["status"] != "ok":
        return True
    return float(row["amplitude_m"]) >= s.stationary_amplitude


def small_branch(runner: _Runner, store: _Store, design="", pair="", states: list | None = None) -> list:
    """The small-kick run at every speed of the grid (rows ascending in speed); ``states``, when given, is
    filled with each run's end state (None after a failed run)."""
    s = runner.s
    x0 = kick_state(s.kick_small)
    rows = []
    for i, v in enumerate(s.speeds):
        row, x = store.get("small", i, ("small", float(v), _key(x0)), lambda v=v: runner.point(v, x0))
        rows.append(_branch_row(row, "brute_force_small", s.kick_small, design, pair))
        if states is not None:
            states.append(x)
    return rows


def large_branch(runner: _Runner, store: _Store, design="", pair=""):
    """The large branch downward in speed, and per speed the end state (None after a failed run). A speed
    starts from the end state of the speed above while that is a cycle (or an unsettled motion), otherwise
    (the top speed, after a point that fell to the stationary solution or failed) from the large kick: on
    ideal track a run continued from the centred state stays centred even where that state is unstable,
    so it could not find a cycle region lower down."""
    s = runner.s
    kick = kick_state(s.kick_large)
    rows, states, x, alive = [], [], kick, False
    for i, v in enumerate(s.speeds[::-1]):
        start = x if (s.continue_large and x is not None and alive) else kick
        row, x = store.get(
            "large", i, ("large", float(v), _key(start)), lambda v=v, st=start: runner.point(v, st)
        )
        r = _branch_row(row, "brute_force_large", s.kick_large, design, pair)
        rows.append(r)
        states.append(x)
        alive = not _is_stationary(r, s)
    return rows, states


def _fold_bracket(rows):
    """(index of the last alive point, index of the stationary point below it) at the lowest speed where
    the large branch (rows from the top speed down) falls from a cycle to the stationary solution; None
    when it never does (no cycle at all, or a cycle down to the lowest speed)."""
    if not rows or _alive(rows[-1]):
        return None
    for i in range(len(rows) - 1, 0, -1):
        if not _alive(rows[i]) and _alive(rows[i - 1]):
            return i - 1, i
    return None


def refine_fold(runner: _Runner, store: _Store, v_hi, x_hi, v_lo, design="", pair="", width=None,
                batch="refine"):  # fmt: skip
    """Bisection of the fold bracket (v_lo stationary, v_hi a cycle with end state x_hi), each midpoint run
    from the cycle state at the upper end, until the bracket is at most ``width`` (default fold_bracket)
    wide. Returns (v_lo, v_hi, x_hi, rows)."""
    width = runner.s.fold_bracket if width is None else width
    rows, k = [], 0
    while v_hi - v_lo > width * (1 + 1e-9) and x_hi is not None:
        vm = 0.5 * (v_hi + v_lo)
        item = (batch, float(vm), _key(x_hi))
        row, x = store.get(batch, k, item, lambda vm=vm, xs=x_hi: runner.point(vm, xs))
        k += 1
        r = _branch_row(row, "brute_force_large", runner.s.kick_large, design, pair)
        r["_stationary"] = _is_stationary(r, runner.s)
        rows.append(r)
        if r["_stationary"]:
            v_lo = vm
        elif x is not None:  # a cycle (or an unsettled motion): continue from it
            v_hi, x_hi = vm, x
        else:  # a failed run inside the bracket: nothing to continue from
            break
    return v_lo, v_hi, x_hi, rows


FOLD_TOLERANCE = 2.0 * KMH  # m/s: two paths whose folds agree this closely (or within fold_bracket, if
#                            coarser) show the fold converged in the speed step
MAX_STEP_HALVINGS = 3  # the path's step is halved at most this many times (to speed_step / 8)


def step_check(runner: _Runner, store: _Store, rows_large, states, fold: dict, design="", pair="",
               halvings: int = 1):  # fmt: skip
    """The fold again along a path at a finer speed step (the check of the speed step): from the large
    branch's cycle one grid step above the lowest cycle of the fold (or that cycle itself), downward at
    speed_step / 2**halvings, each speed from the state of the one above, until the branch falls to the
    stationary solution (or below speed_min), that bracket bisected like the fold to the fold's final width.
    Returns (lo, hi, rows): the path's fold bracket (None, None when the path never falls or its start is not
    a settled cycle) and its rows (method "large_half_step")."""
    s = runner.s
    i = fold["i_hi"]
    if i > 0 and _alive(rows_large[i - 1]) and states[i - 1] is not None:
        i -= 1
    v, x = rows_large[i]["speed_m_per_s"], states[i]
    if x is None or rows_large[i]["status"] != "ok":
        return None, None, []
    dv, width = s.speed_step / 2**halvings, fold["hi"] - fold["lo"]
    tag = "half_step" if halvings == 1 else f"step_{2**halvings}"
    rows, k, lo = [], 0, None
    while v - dv >= s.speed_min - 1e-9:
        vn = v - dv
        row, xn = store.get(tag, k, (tag, float(vn), _key(x)),
                            lambda vn=vn, xs=x: runner.point(vn, xs))  # fmt: skip
        k += 1
        r = _branch_row(row, "large_half_step", s.kick_large, design, pair)
        rows.append(r)
        if _is_stationary(r, s):
            lo = vn
            break
        if xn is None:
            return None, None, rows
        v, x = vn, xn
    if lo is None:
        return None, None, rows
    lo, hi, _, more = refine_fold(runner, store, v, x, lo, design, pair, width=width,
                                  batch=f"{tag}_refine")  # fmt: skip
    for r in more:
        r["method"] = "large_half_step"
    return lo, hi, rows + [_public(r) for r in more]


def step_refinement(runner: _Runner, store: _Store, rows_large, states, fold: dict, design="", pair=""):
    """The fold's convergence in the speed step: :func:`step_check` at half the step, and while a path's fold
    moves by more than the tolerance (FOLD_TOLERANCE, or fold_bracket if coarser) from the previous one's
    (the grid's first), again at half that path's step, at most MAX_STEP_HALVINGS times. A fold that moves
    is path dependent (a cycle that survives lower when approached in finer steps: the continuation's
    jump in speed throws a cycle near its fold out of its shrinking basin); the finest path is nearest the
    quasi-static fold, which the slow ramps approach from the other side.

    Returns (info, rows): info {"levels": [(halvings, lo, hi), ...], "converged": bool, "change": m/s moved
    in the last halving or -1}, rows every path's rows."""
    tol = max(FOLD_TOLERANCE, runner.s.fold_bracket)
    prev = 0.5 * (fold["lo"] + fold["hi"])
    levels, rows, change, converged = [], [], -1.0, False
    for j in range(1, MAX_STEP_HALVINGS + 1):
        lo, hi, more = step_check(runner, store, rows_large, states, fold, design, pair, halvings=j)
        rows += more
        if lo is None:
            break
        levels.append((j, lo, hi))
        mid = 0.5 * (lo + hi)
        change, prev = abs(mid - prev), mid
        if change <= tol:
            converged = True
            break
    return {"levels": levels, "converged": converged, "change": change}, rows


def _onset_bracket(rows_small, s):
    """(v_lo, v_hi): v_hi the lowest grid speed whose small-kick run lost stability (:func:`_lost`), v_lo the
    grid speed below it (0.0 when v_hi is the lowest speed: the loss lies at or below the range); None
    when the small kick never grows."""
    for i, r in enumerate(rows_small):
        if _lost(r, s):
            return (rows_small[i - 1]["speed_m_per_s"] if i > 0 else 0.0), r["speed_m_per_s"]
    return None


def refine_onset(runner: _Runner, store: _Store, v_lo, v_hi, design="", pair=""):
    """Bisection of the small branch's loss of stability (v_lo: the small kick decays, v_hi: it grows), each
    midpoint a run from the small kick, until the bracket is at most fold_bracket wide (none when v_lo is
    0, below the range). Returns (v_lo, v_hi, rows)."""
    s = runner.s
    x0 = kick_state(s.kick_small)
    rows, k = [], 0
    while v_lo > 0.0 and v_hi - v_lo > s.fold_bracket * (1 + 1e-9):
        vm = 0.5 * (v_hi + v_lo)
        row, _ = store.get("onset", k, ("onset", float(vm), _key(x0)), lambda vm=vm: runner.point(vm, x0))
        k += 1
        r = _branch_row(row, "brute_force_small", s.kick_small, design, pair)
        rows.append(r)
        if _lost(r, s):
            v_hi = vm
        else:
            v_lo = vm
    return v_lo, v_hi, rows


def ramp_fold(ramp: pd.DataFrame, stationary_amplitude: float) -> float:
    """Speed (m/s) where the ramp's sliding amplitude first falls below ``stationary_amplitude``; 0.0 when it
    never does (the cycle survives the whole ramp), +inf when it starts below it (no cycle to follow)."""
    a = ramp["amplitude_m"].to_numpy()
    below = np.flatnonzero(a < stationary_amplitude)
    if below.size == 0:
        return 0.0
    if below[0] == 0:
        return math.inf
    return float(ramp["speed_m_per_s"].iloc[below[0]])


def locate_fold(runner: _Runner, store: _Store, rows_large, states, design="", pair=""):
    """The fold of the large branch (rows from the top speed down, each with ``_stationary``; ``states``
    their end states): the grid bracket where the cycle falls to the stationary solution, bisected
    (:func:`refine_fold`) and halved once more as the check, then its convergence in the speed step
    (:func:`step_refinement`: where a finer path moves it, the finest path's fold). Returns (fold,
    refine_rows, step_rows): fold {"status", "lo", "hi", "x_hi", "i_hi", "coarse", "grid", "amplitude",
    "half_step", "step"} as far as they exist ("no limit cycle", "cycle down to the lowest speed" or
    "fold")."""
    s = runner.s
    bracket = _fold_bracket(rows_large)
    refine_rows, half_rows = [], []
    fold = {"status": "no limit cycle", "lo": math.inf, "hi": math.inf, "x_hi": None}
    if not any(_alive(r) for r in rows_large):
        return fold, refine_rows, half_rows  # the large kick decays at every speed
    if bracket is None:
        fold = {"status": "cycle down to the lowest speed", "lo": 0.0, "hi": float(s.speeds[0]), "x_hi": None,
                "amplitude": float(rows_large[-1]["amplitude_m"]), "i_hi": len(rows_large) - 1}  # fmt: skip
        return fold, refine_rows, half_rows
    i_hi, i_lo = bracket
    v_hi, v_lo = rows_large[i_hi]["speed_m_per_s"], rows_large[i_lo]["speed_m_per_s"]
    v_lo, v_hi, x_hi, refine_rows = refine_fold(runner, store, v_hi, states[i_hi], v_lo, design, pair)
    coarse = (v_lo, v_hi)
    # the check: one more halving of the final bracket; its midpoint's change is the fold's accuracy
    half = 0.5 * (v_hi - v_lo)
    v_lo, v_hi, x_hi, check_rows = refine_fold(
        runner, store, v_hi, x_hi, v_lo, design, pair, width=half, batch="refine_check"
    )
    refine_rows += check_rows
    amp = {r["speed_m_per_s"]: r["amplitude_m"] for r in rows_large + refine_rows}
    a_hi = float(amp.get(v_hi, rows_large[i_hi]["amplitude_m"]))
    fold = {"status": "fold", "lo": v_lo, "hi": v_hi, "x_hi": x_hi, "i_hi": i_hi, "coarse": coarse,
            "grid": (v_lo, v_hi), "amplitude": a_hi}  # fmt: skip
    fold["step"], half_rows = step_refinement(runner, store, rows_large, states, fold, design, pair)
    levels = fold["step"]["levels"]
    if levels:
        fold["half_step"] = levels[0][1:]
    if len(levels) > 1:  # the grid's fold moved: the finest path's fold is the nonlinear critical speed
        _, lo_f, hi_f = levels[-1]
        amp_f = {r["speed_m_per_s"]: r["amplitude_m"] for r in half_rows}
        fold.update(lo=lo_f, hi=hi_f, amplitude=float(amp_f.get(hi_f, a_hi)))
    return fold, refine_rows, half_rows


def bifurcation(params, wr, settings: BifurcationSettings, conicity: float, design: str = "", pair: str = "",
                checkpoint=None, progress=None, h=None, creep_table=None):  # fmt: skip
    """Both brute-force branches, the fold and loss-of-stability bisections and the ramps of vehicle
    ``params`` on contact ``wr`` (run.WheelRailArrays of the pair), and the critical speeds (module
    docstring). ``conicity``: the pair's equivalent conicity for the linear critical speed on the cone.
    ``checkpoint``: a bogiesim.state.Checkpoint that keeps every finished point (a rerun resumes);
    ``progress``: a bogiesim.parallel.Progress counting runs.

    Returns (branches, summary): the branch table (BRANCH_COLUMNS; ramp rows every sample of the sliding
    amplitude, thinned to one per 0.5 km/h) and :func:`summary`'s dict. ``branches.attrs["cycle_starts"]``:
    the brute-force cycles a periodic branch can start from (:func:`cycle_starts`)."""
    from .linear import linear_critical_speed

    s = settings
    runner = _Runner(params, wr, s, creep_table=creep_table, h=h)
    store = _Store(checkpoint, progress)
    small_states = []
    small = small_branch(runner, store, design, pair, states=small_states)
    large, states = large_branch(runner, store, design, pair)
    rows_large = [dict(r, _stationary=_is_stationary(r, s)) for r in large]
    fold, refine_rows, half_rows = locate_fold(runner, store, rows_large, states, design, pair)
    ramps, ramp_info = [], {}
    if fold["status"] == "fold" and s.ramp_rate > 0:
        ramps, ramp_info = _ramps(runner, store, rows_large, states, fold, design, pair)
    onset_rows, onset = [], None
    ob = _onset_bracket(small, s)
    if ob is not None:
        o_lo, o_hi, onset_rows = refine_onset(runner, store, ob[0], ob[1], design, pair)
        onset = (o_lo, o_hi)
    lin = linear_critical_speed(params, lam=conicity, speed_range=SPEED_RANGE)
    rows = small + onset_rows + [_public(r) for r in rows_large + refine_rows] + half_rows + ramps
    branches = pd.DataFrame(rows, columns=list(BRANCH_COLUMNS))
    branches = branches.sort_values(["method", "speed_m_per_s"], kind="stable").reset_index(drop=True)
    summ = summary(branches, s, lin, fold, conicity, design, pair, onset=onset, ramp_info=ramp_info)
    summ["h_s"] = runner.h
    branches.attrs["cycle_starts"] = cycle_starts(s, rows_large, states, fold, small, small_states, onset)
    return branches, summ


def cycle_starts(s, rows_large, states, fold, small, small_states, onset) -> dict:
    """The settled brute-force cycles a periodic branch (bogiesim.stability.periodic) can start from, as
    {"large": ..., "small": ...}, each {"speed_m_per_s", "amplitude_m", "x"} (x the full end state as a
    list) or absent: "large", the large branch's cycle at the lowest grid speed of the run of cycles above
    the fold (the grid speed above it when that lies within half a speed step of the fold, where Newton at
    fixed speed is near singular); "small", the small branch's settled cycle at the lowest grid speed at
    least half a step above its loss of stability."""
    out = {}

    def entry(r, x):
        return {"speed_m_per_s": float(r["speed_m_per_s"]), "amplitude_m": float(r["amplitude_m"]),
                "x": [float(v) for v in x]}  # fmt: skip

    if fold.get("i_hi") is not None:
        i = fold["i_hi"]
        near = rows_large[i]["speed_m_per_s"] - fold["lo"] < 0.5 * s.speed_step
        if i > 0 and _alive(rows_large[i - 1]) and near:
            i -= 1
        r = rows_large[i]
        if states[i] is not None and r["status"] == "ok" and r["settled"]:
            out["large"] = entry(r, states[i])
    if onset is not None:
        for r, x in zip(small, small_states, strict=True):
            above = r["speed_m_per_s"] >= onset[1] + 0.5 * s.speed_step - 1e-9
            cycle = r["status"] == "ok" and r["settled"] and r["amplitude_m"] >= s.stationary_amplitude
            if above and cycle and x is not None:
                out["small"] = entry(r, x)
                break
    return out


def _is_stationary(row, s) -> bool:
    return row["status"] == "ok" and row["settled"] and row["amplitude_m"] < s.stationary_amplitude


def _public(r):
    return {k: v for k, v in r.items() if not k.startswith("_")}


RAMP_LAG_TARGET = 2.0 * KMH  # m/s: the ramp is slowed down while it lags the bisected fold by more (or by
#                              more than fold_bracket where that is coarser: it cross-checks the bisection)
MAX_RAMP_HALVINGS = 4  # ... at most this many times beyond the configured rate and its half


def _ramps(runner, store, rows_large, states, fold, design, pair):
    """The ramp at ramp_rate and at half of it, then at half the slowest again while the slowest one lags
    the bisected fold (midpoint) by more than RAMP_LAG_TARGET (or fold_bracket, if coarser) or did not
    pass it, at most
    MAX_RAMP_HALVINGS more times. Each starts from the settled cycle of the large branch at the lowest grid
    speed >= fold hi + ramp_margin inside the run of cycles directly above the fold (else that run's top,
    else the fold's upper end) and ends ramp_margin below the fold. Returns (rows, info): info the rates and
    estimates in order."""
    s = runner.s
    start = None
    i = fold["i_hi"]
    while i >= 0 and not rows_large[i]["_stationary"] and states[i] is not None:
        start = (rows_large[i]["speed_m_per_s"], states[i])
        if rows_large[i]["speed_m_per_s"] >= fold["hi"] + s.ramp_margin - 1e-9:
            break
        i -= 1
    if start is None:
        start = (fold["hi"], fold["x_hi"])
    v0, x0 = start
    if x0 is None:
        return [], {}
    v1 = max(fold["lo"] - s.ramp_margin, SPEED_RANGE[0])  # may go below speed_min: the fold must be passed
    mid = 0.5 * (fold["lo"] + fold["hi"])
    target = max(RAMP_LAG_TARGET, s.fold_bracket)
    out, rates, ests = [], [], []
    rate, k = s.ramp_rate, 0
    while True:
        df = store.get("ramp", k, ("ramp", float(v0), float(v1), float(rate), _key(x0)),
                       lambda rate=rate: runner.ramp(v0, v1, rate, x0))  # fmt: skip
        df = _thin(df, 0.5 * KMH)
        est = ramp_fold(df, s.stationary_amplitude)
        rates.append(rate)
        ests.append(est)
        for rr in df.itertuples():
            out.append({"design": design, "pair": pair, "method": "ramp", "speed_m_per_s": rr.speed_m_per_s,
                        "speed_kmh": rr.speed_m_per_s / KMH, "amplitude_m": rr.amplitude_m,
                        "stable": rr.amplitude_m >= s.stationary_amplitude, "settled": False,
                        "status": rr.status, "kick_m": s.kick_large, "t_end_s": 0.0,
                        "ramp_rate_m_per_s2": rate})  # fmt: skip
        k += 1
        if est == math.inf or k >= 2 + MAX_RAMP_HALVINGS:
            break
        if k >= 2 and 0.0 < est and mid - est <= target:
            break
        rate *= 0.5
    return out, {"rates": rates, "estimates": ests, "start_m_per_s": v0, "end_m_per_s": v1}


def _thin(df: pd.DataFrame, dv: float) -> pd.DataFrame:
    """One row per ``dv`` of speed (the first of each bin), keeping the first row below the threshold exact:
    the fold estimate is computed on the thinned rows, so the bin width is part of its resolution."""
    b = np.floor(df["speed_m_per_s"].to_numpy() / dv)
    keep = np.r_[True, b[1:] != b[:-1]]
    return df[keep].reset_index(drop=True)


CONTINUOUS_AMPLITUDE = 1e-3  # m: a cycle appearing at most this large, with no hysteresis, grows from zero


def bifurcation_type(fold: dict, onset, speed_min: float, speed_max: float,
                     tol: float) -> tuple[str, str, float]:  # fmt: skip
    """The type of the bifurcation from the real-profile sweeps (docs/physics.md §10): ``fold`` the large
    branch's fold (status, lo, hi, amplitude: the cycle's amplitude at hi), ``onset`` (lo, hi) the small
    kick's loss-of-stability bracket or None, ``tol`` (m/s) the separation that counts as clear (the
    configured fold_bracket). Returns (type, reason, hysteresis in m/s: onset midpoint minus fold
    midpoint, NaN-free: 0.0 where there is none, a lower bound where one end lies outside the range).

    * "no limit cycle": neither branch holds a cycle in the speed range;
    * "subcritical": hysteresis, the large cycle survives below the small kick's loss of stability beyond
      both brackets (onset lo - fold hi > tol), or the small kick never grows while a large cycle exists,
      or the large cycle survives the lowest speed while the small kick loses stability above it;
    * "supercritical": the brackets overlap or lie within tol of each other (no hysteresis resolved) and
      the cycle at the fold's upper end is at most CONTINUOUS_AMPLITUDE (it grows from small amplitude,
      not a jump onto a large cycle);
    * "undetermined": no hysteresis resolved but the amplitude jumps to a large cycle, the small kick
      loses stability below the large branch's fold by more than tol, or only the small kick finds a
      cycle."""
    st = fold["status"]
    k = 1.0 / KMH
    if st == "no limit cycle":
        if onset is None:
            return "no limit cycle", "neither branch holds a cycle in the speed range", 0.0
        return "undetermined", "only the small kick finds a cycle (the large kick decays at every speed)", 0.0
    if onset is None:
        why = f"the large cycle survives down to {fold['hi'] * k:.1f} km/h, the small kick decays everywhere"
        return "subcritical", why, max(speed_max - fold["hi"], 0.0)
    o_lo, o_hi = onset
    grows = f"the small kick grows from {o_lo * k:.1f}-{o_hi * k:.1f} km/h"
    if st == "cycle down to the lowest speed":
        if o_lo >= speed_min:
            return "subcritical", f"the large cycle survives the lowest speed, {grows}", o_lo - speed_min
        return "undetermined", "the fold and the loss of stability both lie at or below the lowest speed", 0.0
    f_lo, f_hi = fold["lo"], fold["hi"]
    dies = f"the large cycle dies at {f_lo * k:.1f}-{f_hi * k:.1f} km/h"
    hyst = 0.5 * (o_lo + o_hi) - 0.5 * (f_lo + f_hi)
    if o_lo - f_hi > tol:
        return "subcritical", f"hysteresis: {dies}, {grows}", hyst
    if f_lo - o_hi > tol:
        return "undetermined", f"{grows}, below the fold: {dies}", hyst
    a = float(fold.get("amplitude", math.inf))
    agree = f"{dies}, {grows}: they agree within {tol * k:g} km/h"
    if a <= CONTINUOUS_AMPLITUDE:
        return "supercritical", f"no hysteresis ({agree}), the cycle appears at {a * 1e3:.2f} mm", hyst
    big = f"the cycle appears at {a * 1e3:.2f} mm, more than {CONTINUOUS_AMPLITUDE * 1e3:g} mm"
    return "undetermined", f"no hysteresis resolved ({agree}), but {big}", hyst


LARGE_CYCLE_FRACTION = 0.5  # a "large" cycle: at least this fraction of the top speed's cycle amplitude ...
LARGE_CYCLE_MIN = CONTINUOUS_AMPLITUDE  # ... and at least 1 mm (a flange-contact cycle, not a tread one)


def large_cycle_hysteresis(big: pd.DataFrame, small: pd.DataFrame, s: BifurcationSettings) -> dict:
    """The hysteresis of the large (flange-contact) cycle itself, which the type taken at the lowest fold
    does not describe: followed down from the top speed, the large branch keeps a cycle of at least
    LARGE_CYCLE_FRACTION of its top amplitude (and >= LARGE_CYCLE_MIN) down to ``survives_to``, below which
    it drops to a smaller cycle that is not the stationary solution (``drop_to`` its amplitude); the small
    kick settles on such a large cycle first at ``reached_from``. A large cycle that survives more than one
    speed step below where the small kick reaches it coexists with a small cycle: a subcritical jump of its
    own. Grid resolution (no bisection). Returns the summary's ``large_cycle_*`` values (m, m/s; +inf and
    0.0 where there is none)."""
    out = {"large_cycle_amplitude_m": 0.0, "large_cycle_survives_to_m_per_s": math.inf,
           "large_cycle_drop_to_m": 0.0, "small_kick_reaches_large_m_per_s": math.inf,
           "large_cycle_hysteresis_m_per_s": 0.0, "large_cycle_type": "none"}  # fmt: skip
    ok = big[(big["status"] == "ok") & big["settled"]].sort_values("speed_m_per_s", ascending=False)
    if ok.empty:
        return out
    top = float(ok["amplitude_m"].iloc[0])
    thr = max(LARGE_CYCLE_FRACTION * top, LARGE_CYCLE_MIN)
    if top < thr:
        return out
    keep, drop = None, None
    for r in ok.itertuples():
        if r.amplitude_m >= thr:
            keep = r
        else:
            drop = r
            break
    if drop is None or drop.amplitude_m < s.stationary_amplitude:
        return out  # the large cycle runs down to the lowest speed, or falls straight to the stationary one
    out.update(large_cycle_amplitude_m=float(keep.amplitude_m), large_cycle_survives_to_m_per_s=float(
        keep.speed_m_per_s), large_cycle_drop_to_m=float(drop.amplitude_m))  # fmt: skip
    sm = small[(small["status"] == "ok") & small["settled"] & (small["amplitude_m"] >= thr)]
    if len(sm):
        reach = float(sm["speed_m_per_s"].min())
        out["small_kick_reaches_large_m_per_s"] = reach
        hyst = reach - float(keep.speed_m_per_s)
        out["large_cycle_hysteresis_m_per_s"] = max(hyst, 0.0)
        if hyst > s.speed_step * (1 + 1e-9):
            out["large_cycle_type"] = "subcritical"
    return out


def summary(branches: pd.DataFrame, s: BifurcationSettings, lin, fold: dict, conicity: float, design="",
            pair="", onset=None, ramp_info=None) -> dict:  # fmt: skip
    """One row of the critical-speed table (every speed in m/s; :func:`critical_speed_table` adds km/h):

    * the linear critical speed on the equivalent cone (the Hopf point of the linearised model on the
      pair's EN 15302 conicity; +inf when stable in the range), its status, frequency and mode;
    * the fold of the large branch (``fold_lo``/``fold_hi``: stationary at lo, a cycle at hi; +inf both
      when there is no cycle, lo 0 when the cycle survives the lowest speed), its midpoint
      ``nonlinear_critical_speed``, the bracket's width, the change of the midpoint when the bracket was
      halved once more (``fold_change_on_halving``; -1 without a fold) and the amplitude of the cycle at hi;
      the fold found again along a path at half the speed step (``fold_half_step_lo``/``_hi``, +inf when
      that path did not fall; :func:`step_check`), and the step convergence (:func:`step_refinement`):
      where the half-step fold moved by more than the tolerance the step is halved again and the finest
      path's fold is the nonlinear critical speed, fold_lo/hi (the grid's bisected fold stays as
      ``fold_grid_lo``/``_hi``); ``fold_step`` the step of the path the fold comes from,
      ``fold_change_on_step_halving`` its move in the last halving (-1 when there is none) and
      ``fold_step_converged`` whether that move is within the tolerance;
    * the small kick's loss of stability (``small_kick_instability_lo``/``_hi``, bisected like the fold;
      +inf both when the small kick never grows, lo 0 when it grows at the lowest speed) and its first
      unstable grid speed ``small_branch_onset``;
    * the bifurcation type from those two (:func:`bifurcation_type`), its reason and the hysteresis;
    * the ramps: the estimate at the slowest rate, that rate, its lag below the bisected fold and the
      change from the rate twice as fast (-1 unless both passed the fold: ``ramp_status``);
    * the large branch's amplitude and status at the top speed; the speeds whose runs did not settle;
    * the large (flange-contact) cycle's own hysteresis, :func:`large_cycle_hysteresis` (``large_cycle_*``,
      ``small_kick_reaches_large``), named in the type's reason where it is subcritical."""
    big = branches[branches["method"] == "brute_force_large"]
    small = branches[branches["method"] == "brute_force_small"]
    top = big.loc[big["speed_m_per_s"].idxmax()] if len(big) else None
    lost = [_lost(r, s) for r in small.to_dict("records")]
    onset_grid = float(small.loc[lost, "speed_m_per_s"].min()) if any(lost) else math.inf
    if onset is None and any(lost):
        rows = small.sort_values("speed_m_per_s").to_dict("records")
        onset = _onset_bracket(rows, s)
    ramp_info = ramp_info or {}
    ests, rates = ramp_info.get("estimates", []), ramp_info.get("rates", [])
    ramp_status, ramp_change, ramp_lag = "no ramp", -1.0, math.inf
    ramp_fold_v = math.inf if fold["status"] == "no limit cycle" else 0.0
    slowest = 0.0
    if ests:
        ramp_fold_v, slowest = ests[-1], rates[-1]
        if 0.0 < ests[-1] < math.inf and len(ests) >= 2 and 0.0 < ests[-2] < math.inf:
            ramp_status, ramp_change = "fold passed", abs(ests[-1] - ests[-2])
        elif any(e == 0.0 for e in ests):
            ramp_status = "cycle survived a ramp"
        elif all(e == math.inf for e in ests):
            ramp_status = "no cycle at the ramp start"
        else:
            ramp_status = "fold passed"
        if 0.0 < ests[-1] < math.inf and fold["status"] == "fold":
            ramp_lag = 0.5 * (fold["lo"] + fold["hi"]) - ests[-1]
    kind, reason, hyst = bifurcation_type(fold, onset, s.speed_min, s.speed_max, s.fold_bracket)
    large = large_cycle_hysteresis(big, small, s)
    if large["large_cycle_type"] == "subcritical":
        k = 1.0 / KMH
        a_mm, drop_mm = large["large_cycle_amplitude_m"] * 1e3, large["large_cycle_drop_to_m"] * 1e3
        reason += (f"; the {a_mm:.1f} mm cycle has a hysteresis of its own: it survives down to "
                   f"{large['large_cycle_survives_to_m_per_s'] * k:.0f} km/h (then {drop_mm:.2f} mm), "
                   f"the small kick reaches it from "
                   f"{large['small_kick_reaches_large_m_per_s'] * k:.0f} km/h")  # fmt: skip
    nl = 0.5 * (fold["lo"] + fold["hi"]) if fold["status"] == "fold" else fold["hi"]
    width, change, step_change = -1.0, -1.0, -1.0
    half_lo = half_hi = math.inf
    grid_lo, grid_hi, fold_step, step_ok = fold["lo"], fold["hi"], s.speed_step, False
    if fold["status"] == "fold":
        width = fold["hi"] - fold["lo"]
        grid_lo, grid_hi = fold.get("grid", (fold["lo"], fold["hi"]))
        c = fold.get("coarse")
        change = abs(0.5 * (grid_lo + grid_hi) - 0.5 * (c[0] + c[1])) if c is not None else -1.0
        hs = fold.get("half_step")
        if hs is not None and hs[0] is not None:
            half_lo, half_hi = hs
        st = fold.get("step")
        if st is not None:
            step_change, step_ok = float(st["change"]), bool(st["converged"])
            if len(st["levels"]) > 1:
                fold_step = s.speed_step / 2 ** st["levels"][-1][0]
        elif half_lo < math.inf:
            step_change = abs(0.5 * (half_lo + half_hi) - nl)
            step_ok = step_change <= max(FOLD_TOLERANCE, s.fold_bracket)
    unsettled = branches.loc[
        (branches["method"] != "ramp") & (branches["status"] == "unsettled"), "speed_kmh"
    ]
    return {
        "design": design,
        "pair": pair,
        "conicity": float(conicity),
        "linear_critical_speed_m_per_s": float(lin.speed),
        "linear_status": lin.status,
        "linear_frequency_hz": float(lin.frequency_hz),
        "linear_label": lin.label,
        "nonlinear_critical_speed_m_per_s": float(nl),
        "fold_lo_m_per_s": float(fold["lo"]),
        "fold_hi_m_per_s": float(fold["hi"]),
        "fold_status": fold["status"],
        "fold_bracket_width_m_per_s": float(width),
        "fold_change_on_halving_m_per_s": float(change),
        "fold_amplitude_m": float(fold.get("amplitude", 0.0)),
        "fold_half_step_lo_m_per_s": float(half_lo),
        "fold_half_step_hi_m_per_s": float(half_hi),
        "fold_change_on_step_halving_m_per_s": float(step_change),
        "fold_step_converged": step_ok,
        "fold_step_m_per_s": float(fold_step),
        "fold_grid_lo_m_per_s": float(grid_lo),
        "fold_grid_hi_m_per_s": float(grid_hi),
        "small_kick_instability_lo_m_per_s": float(onset[0]) if onset else math.inf,
        "small_kick_instability_hi_m_per_s": float(onset[1]) if onset else math.inf,
        "small_branch_onset_m_per_s": onset_grid,
        "bifurcation_type": kind,
        "type_reason": reason,
        "hysteresis_m_per_s": float(hyst),
        "ramp_fold_m_per_s": float(ramp_fold_v),
        "ramp_rate_m_per_s2": float(slowest),
        "ramp_lag_m_per_s": float(ramp_lag),
        "ramp_fold_change_m_per_s": float(ramp_change),
        "ramp_status": ramp_status,
        "top_speed_m_per_s": float(top["speed_m_per_s"]) if top is not None else s.speed_max,
        "top_amplitude_m": float(top["amplitude_m"]) if top is not None else 0.0,
        "top_status": str(top["status"]) if top is not None else "none",
        "n_unsettled": int(len(unsettled)),
        "unsettled_kmh": ",".join(f"{v:g}" for v in sorted(unsettled)),
        **large,
    }


def check_branches(df: pd.DataFrame) -> pd.DataFrame:
    """``df`` unchanged if it is a branch table (BRANCH_COLUMNS, known methods, no NaN amplitude), else
    ConfigError naming what is wrong."""
    missing = [c for c in BRANCH_COLUMNS if c not in df.columns]
    if missing:
        raise ConfigError(f"branch table: missing columns {missing}")
    bad = sorted(set(df["method"]) - set(METHODS) - {"shooting"})
    if bad:
        raise ConfigError(f"branch table: unknown methods {bad} (known: {list(METHODS)} and 'shooting')")
    if df["amplitude_m"].isna().any():
        raise ConfigError("branch table: NaN amplitudes (a failed point must carry its status instead)")
    return df


def check_speed_kmh(v_kmh, settings: BifurcationSettings, key="speed [km/h]") -> float:
    """A speed in km/h inside the configured range, as m/s (ConfigError naming key, value and range)."""
    check_range(key, v_kmh, settings.speed_min / KMH, settings.speed_max / KMH)
    return check_speed(float(v_kmh) * KMH)


def run_count(settings: BifurcationSettings) -> int:
    """Runs a study makes at most (for progress lines): both branches, the fold bisection and its check
    halving, the loss-of-stability bisection, the half-step check (its path a few runs), the ramps."""
    n = len(settings.speeds)
    bisect = max(0, math.ceil(math.log2(settings.speed_step / settings.fold_bracket - 1e-9)))
    ramps = 2 + MAX_RAMP_HALVINGS if settings.ramp_rate > 0 else 0
    return 2 * n + 3 * bisect + 1 + 4 + ramps  # the half-step path: ~4 runs and a bisection


MARKED_COLUMNS = ("ramp_fold_change_m_per_s", "fold_bracket_width_m_per_s", "fold_change_on_halving_m_per_s",
                  "fold_change_on_step_halving_m_per_s")  # fmt: skip


def critical_speed_table(summaries: pd.DataFrame) -> pd.DataFrame:
    """The critical-speed table from :func:`summary` rows: every ``*_m_per_s`` column also in km/h
    (``*_kmh``; the -1 "none" marker of MARKED_COLUMNS stays -1), the ramp rate in km/h/s, the amplitudes
    also in mm."""
    out = summaries.copy()
    for c in list(out.columns):
        if c.endswith("_m_per_s"):
            v = out[c].astype(float)
            kmh = v / KMH
            if c in MARKED_COLUMNS:
                kmh = kmh.where(v >= 0, -1.0)
            out[c[: -len("_m_per_s")] + "_kmh"] = kmh
    if "ramp_rate_m_per_s2" in out:
        out["ramp_rate_kmh_per_s"] = out["ramp_rate_m_per_s2"] / KMH
    for c in ("top_amplitude_m", "fold_amplitude_m", "large_cycle_amplitude_m", "large_cycle_drop_to_m"):
        if c in out:
            out[c[:-2] + "_mm"] = out[c] / MM
    return out.sort_values(["pair", "design"]).reset_index(drop=True)
