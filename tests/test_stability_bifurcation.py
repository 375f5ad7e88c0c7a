"""Nonlinear critical speeds (bogiesim.stability.bifurcation): the settling criterion on signals with a known
answer; the branch, fold-bisection and type logic on a synthetic system with a known fold and Hopf point;
a short sweep of the real model on the equivalent-conicity cone either side of its linear critical speed;
the ramp's fold estimate converging as the rate halves; the config boundary."""

import math
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
from conftest import ROOT

from bogiesim.errors import ConfigError
from bogiesim.stability import _vehicle
from bogiesim.stability import bifurcation as bf
from bogiesim.stability.bifurcation import (
    STATIONARY_AMPLITUDE,
    BifurcationSettings,
    kick_state,
    settled_amplitude,
)
from bogiesim.stability.cone import cone_table
from bogiesim.units import KMH
from bogiesim.vehicle.params import SPIN_FIXED, VehicleParams


def test_settling_criterion_on_known_signals():
    t = np.arange(0, 10, 1e-3)
    cyc = settled_amplitude(t, 2e-3 * np.sin(2 * np.pi * 3 * t), 2.0)
    assert cyc["settled"] and not cyc["stationary"] and cyc["amplitude_m"] == pytest.approx(2e-3, rel=1e-4)
    dec = settled_amplitude(t, 2e-3 * np.exp(-0.3 * t) * np.sin(2 * np.pi * 3 * t), 2.0)
    assert not dec["settled"]  # 45 % lower per 2 s window: still decaying
    slow = settled_amplitude(t, 2e-3 * np.exp(-0.02 * t) * np.sin(2 * np.pi * 3 * t), 2.0)
    assert slow["settled"]  # 4 % per window: inside SETTLE_RTOL
    quiet = settled_amplitude(t, 1e-6 * np.sin(t), 2.0)
    assert quiet["settled"] and quiet["stationary"] and quiet["amplitude_m"] < STATIONARY_AMPLITUDE
    assert not settled_amplitude(t, 1e-6 * np.sin(t), 2.0, stationary_amplitude=1e-7)["stationary"]
    with pytest.raises(ConfigError, match="two windows"):
        settled_amplitude(t[:1000], t[:1000], 2.0)


def test_kick_state():
    x = kick_state(8e-3)
    names = _vehicle.state_names("held")
    assert [x[names.index(f"ws{w}.y")] for w in range(4)] == [8e-3] * 4 and np.count_nonzero(x) == 4
    with pytest.raises(ConfigError, match="kick amplitude"):
        kick_state(0.02)


def _toy_row(v, amp) -> dict:
    """A toy runner's settled result at speed v with cycle amplitude amp (0: the stationary solution)."""
    return {"amplitude_m": amp, "settled": True, "stationary": amp == 0.0, "status": "ok", "t_end_s": 10.0,
            "speed_m_per_s": float(v)}  # fmt: skip


class _Toy:
    """A system with a known subcritical Hopf bifurcation: the stationary solution is stable below V_HOPF,
    a large cycle of amplitude 4 mm + (v - V_FOLD) * 1e-5 s exists above V_FOLD; a run from a state on the
    cycle (amplitude >= 1 mm) stays on it where it exists, otherwise it falls to the stationary solution
    (below V_HOPF) or grows onto the cycle (above)."""

    V_FOLD, V_HOPF = 123.4, 180.0

    def __init__(self, s):
        self.s, self.h, self.calls = s, 5e-3, []

    def point(self, v, x0):
        self.calls.append(float(v))
        on_cycle = float(np.max(x0)) >= 1e-3
        amp = (
            4e-3 + (v - self.V_FOLD) * 1e-5 if (v >= self.V_HOPF or (on_cycle and v >= self.V_FOLD)) else 0.0
        )
        return _toy_row(v, amp), np.full(3, amp)


def _toy_branches(s, more=False):
    """Both branches of _Toy and the fold's bisection; with ``more`` also (store, states, x_hi, i_hi)."""
    toy = _Toy(s)
    store = bf._Store(None, None)
    small = bf.small_branch(toy, store)
    large, states = bf.large_branch(toy, store)
    rows = [dict(r, _stationary=bf._is_stationary(r, s)) for r in large]
    i_hi, i_lo = bf._fold_bracket(rows)
    lo, hi, x_hi, refine = bf.refine_fold(toy, store, rows[i_hi]["speed_m_per_s"], states[i_hi],
                                          rows[i_lo]["speed_m_per_s"])  # fmt: skip
    if more:
        return toy, small, rows, (lo, hi), refine, (store, states, x_hi, i_hi)
    return toy, small, rows, (lo, hi), refine


@pytest.mark.parametrize("bracket", [2.0, 1.0])
def test_fold_and_hysteresis_on_a_system_with_a_known_fold(bracket):
    s = BifurcationSettings(speed_min=100.0, speed_max=240.0, speed_step=20.0, fold_bracket=bracket)
    toy, small, rows, (lo, hi), refine = _toy_branches(s)
    # the small kick sees the Hopf point, the continued large branch the fold: both branches, the hysteresis
    assert [r["speed_m_per_s"] for r in small if r["amplitude_m"] > 0] == [180.0, 200.0, 220.0, 240.0]
    assert [r["speed_m_per_s"] for r in rows if r["amplitude_m"] > 0] == [240.0, 220.0, 200.0, 180.0, 160.0,
                                                                          140.0]  # fmt: skip
    assert lo < toy.V_FOLD <= hi and hi - lo <= bracket + 1e-9
    assert len(refine) == math.ceil(math.log2(20.0 / bracket))
    # halving the bracket: the fold's midpoint moves by less than the old half-width
    branches = pd.DataFrame(small + [bf._public(r) for r in rows + refine], columns=list(bf.BRANCH_COLUMNS))
    lin = type(
        "L", (), {"speed": toy.V_HOPF, "status": "hopf", "frequency_hz": 2.0, "label": "bogie hunting"}
    )
    fold = {"status": "fold", "lo": lo, "hi": hi, "x_hi": None, "amplitude": 4e-3 + (hi - toy.V_FOLD) * 1e-5}
    summ = bf.summary(branches, s, lin, fold, 0.2)
    assert summ["bifurcation_type"] == "subcritical" and "hysteresis" in summ["type_reason"]
    assert summ["nonlinear_critical_speed_m_per_s"] == pytest.approx(toy.V_FOLD, abs=bracket / 2)
    assert summ["small_branch_onset_m_per_s"] == 180.0
    # without a bisection of its own the small kick's loss of stability is bracketed by the grid
    lost = (summ["small_kick_instability_lo_m_per_s"], summ["small_kick_instability_hi_m_per_s"])
    assert lost == (160.0, 180.0)
    assert summ["hysteresis_m_per_s"] == pytest.approx(170.0 - 0.5 * (lo + hi))
    assert summ["top_amplitude_m"] == pytest.approx(4e-3 + (240.0 - toy.V_FOLD) * 1e-5)
    # the type comes from the two sweeps, not from the linear model: a Hopf speed on the cone below the
    # fold (the old rule's "supercritical") leaves it subcritical, and the cone's speed is still reported
    lin.speed = 100.0
    summ = bf.summary(branches, s, lin, fold, 0.2)
    assert summ["bifurcation_type"] == "subcritical" and summ["linear_critical_speed_m_per_s"] == 100.0


class _SuperToy(_Toy):
    """A supercritical Hopf bifurcation at V_HOPF: from any start the run settles on the cycle of amplitude
    A0 sqrt((v - V_HOPF) / 1 m/s) above V_HOPF and on the stationary solution below; no hysteresis."""

    V_HOPF, A0 = 151.3, 1e-4

    def point(self, v, x0):
        self.calls.append(float(v))
        amp = self.A0 * math.sqrt(v - self.V_HOPF) if v > self.V_HOPF else 0.0
        row = {"amplitude_m": amp, "settled": True, "stationary": amp < STATIONARY_AMPLITUDE, "status": "ok",
               "t_end_s": 10.0, "speed_m_per_s": float(v)}  # fmt: skip
        return row, np.full(3, amp)


def _study(toy, s):
    """The bifurcation() pipeline on a toy: both branches, the fold (bf.locate_fold: its bisection, the
    check halving and the speed-step refinement), the small kick's bisection, the summary (without ramps and
    without the linear model)."""
    store = bf._Store(None, None)
    small = bf.small_branch(toy, store)
    large, states = bf.large_branch(toy, store)
    rows = [dict(r, _stationary=bf._is_stationary(r, s)) for r in large]
    fold, refine, steps = bf.locate_fold(toy, store, rows, states)
    onset, onset_rows = None, []
    ob = bf._onset_bracket(small, s)
    if ob is not None:
        o_lo, o_hi, onset_rows = bf.refine_onset(toy, store, *ob)
        onset = (o_lo, o_hi)
    branches = pd.DataFrame(small + onset_rows + [bf._public(r) for r in rows + refine] + steps,
                            columns=list(bf.BRANCH_COLUMNS))  # fmt: skip
    lin = type("L", (), {"speed": math.inf, "status": "stable in range", "frequency_hz": 0.5, "label": "x"})
    return bf.summary(branches, s, lin, fold, 0.2, onset=onset), refine, onset_rows


def test_bifurcation_type_from_the_sweeps_on_synthetic_branches():
    """Sub-, supercritical and no cycle from the two brute-force sweeps of systems with a known answer: the
    subcritical toy (fold 123.4, stationary solution unstable from 180) has hysteresis beyond both
    bisected brackets; the supercritical one (Hopf at 151.3, the cycle growing from zero) has the fold of its
    large branch and the small kick's loss of stability in the same 1.25 m/s, and the bisection's check
    halving changes the fold by a quarter of the bracket; a system without a cycle has neither."""
    s = BifurcationSettings(speed_min=100.0, speed_max=240.0, speed_step=20.0, fold_bracket=2.0)
    sub, _, onset_rows = _study(_Toy(s), s)
    assert sub["bifurcation_type"] == "subcritical" and sub["fold_status"] == "fold"
    assert sub["fold_lo_m_per_s"] < _Toy.V_FOLD <= sub["fold_hi_m_per_s"]
    assert sub["small_kick_instability_lo_m_per_s"] < _Toy.V_HOPF <= sub["small_kick_instability_hi_m_per_s"]
    assert sub["small_kick_instability_hi_m_per_s"] - sub["small_kick_instability_lo_m_per_s"] <= 2.0
    assert len(onset_rows) == 4 and {r["method"] for r in onset_rows} == {"brute_force_small"}
    assert sub["fold_bracket_width_m_per_s"] <= 1.0 + 1e-9  # bisected to <= 2, then halved once more
    assert sub["fold_change_on_halving_m_per_s"] == pytest.approx(0.25 * 1.25)
    assert sub["hysteresis_m_per_s"] == pytest.approx(_Toy.V_HOPF - _Toy.V_FOLD, abs=2.0)

    sup, _, _ = _study(_SuperToy(s), s)
    assert sup["bifurcation_type"] == "supercritical", sup["type_reason"]
    assert sup["fold_lo_m_per_s"] < _SuperToy.V_HOPF <= sup["fold_hi_m_per_s"]
    lo, hi = sup["small_kick_instability_lo_m_per_s"], sup["small_kick_instability_hi_m_per_s"]
    assert lo < _SuperToy.V_HOPF <= hi
    assert sup["fold_amplitude_m"] < bf.CONTINUOUS_AMPLITUDE and abs(sup["hysteresis_m_per_s"]) < 2.0

    class _Quiet(_Toy):
        def point(self, v, x0):
            self.calls.append(float(v))
            return {"amplitude_m": 0.0, "settled": True, "stationary": True, "status": "ok", "t_end_s": 10.0,
                    "speed_m_per_s": float(v)}, np.zeros(3)  # fmt: skip

    none, _, _ = _study(_Quiet(s), s)
    assert none["bifurcation_type"] == "no limit cycle" and none["fold_status"] == "no limit cycle"
    assert none["small_kick_instability_hi_m_per_s"] == math.inf
    assert none["fold_change_on_halving_m_per_s"] == -1


def test_step_check_finds_the_fold_again_at_half_the_step():
    """The half-step check on the subcritical toy: from the cycle one grid step above the fold's lowest
    cycle (160 m/s) down at 10 m/s until it dies (120), bisected to the fold's width: the same fold (123.4)
    within that width; the summary reports the distance of the two midpoints (-1 without a check)."""
    s = BifurcationSettings(speed_min=100.0, speed_max=240.0, speed_step=20.0, fold_bracket=2.0)
    toy, _, rows, (lo, hi), _, (store, states, x_hi, i_hi) = _toy_branches(s, more=True)
    fold = {"status": "fold", "lo": lo, "hi": hi, "x_hi": x_hi, "i_hi": i_hi, "amplitude": 4e-3}
    h_lo, h_hi, half = bf.step_check(toy, store, rows, states, fold)
    assert [r["speed_m_per_s"] for r in half[:4]] == [150.0, 140.0, 130.0, 120.0]
    assert {r["method"] for r in half} == {"large_half_step"} and h_lo < _Toy.V_FOLD <= h_hi
    assert h_hi - h_lo <= hi - lo + 1e-9
    branches = pd.DataFrame([bf._public(r) for r in rows] + half, columns=list(bf.BRANCH_COLUMNS))
    bf.check_branches(branches)
    lin = type("L", (), {"speed": math.inf, "status": "stable in range", "frequency_hz": 0.5, "label": "x"})
    summ = bf.summary(branches, s, lin, dict(fold, half_step=(h_lo, h_hi)), 0.2)
    assert summ["fold_change_on_step_halving_m_per_s"] == pytest.approx(abs(0.5 * (h_lo + h_hi - lo - hi)))
    assert summ["fold_change_on_step_halving_m_per_s"] <= 2.0
    assert bf.summary(branches, s, lin, fold, 0.2)["fold_change_on_step_halving_m_per_s"] == -1.0


class _PathToy(_Toy):
    """A fold whose location depends on the continuation's speed step, like a flange cycle near its fold: a
    run from a cycle state at speed v0 stays on the cycle at v only if v >= V_FOLD and the jump v0 - v is at
    most (v - V_FOLD) (the cycle's basin shrinks towards the fold). The state carries (amplitude, speed)."""

    def point(self, v, x0):
        self.calls.append(float(v))
        amp0, v0 = float(x0[0]), float(x0[1]) if len(x0) > 1 and x0[1] > 0 else math.inf
        stays = amp0 >= 1e-3 and v >= self.V_FOLD and (v0 - v <= v - self.V_FOLD or v0 == math.inf)
        amp = 4e-3 + (v - self.V_FOLD) * 1e-5 if (v >= self.V_HOPF or stays) else 0.0
        return _toy_row(v, amp), np.array([amp, float(v), 0.0])


def test_a_path_dependent_fold_is_refined_in_the_speed_step():
    """On _PathToy the 20 m/s grid loses the cycle at 140 (a 20 m/s jump from 160 leaves the basin), the
    10 m/s path at 130: the half-step check moves the fold by ~10, so the step is halved again until two
    paths agree within the tolerance; the finest path's fold is the nonlinear critical speed, nearer the
    true fold, and the grid's fold stays in the table."""
    s = BifurcationSettings(speed_min=100.0, speed_max=240.0, speed_step=20.0, fold_bracket=1.0)
    summ, _, _ = _study(_PathToy(s), s)
    grid = 0.5 * (summ["fold_grid_lo_m_per_s"] + summ["fold_grid_hi_m_per_s"])
    half = 0.5 * (summ["fold_half_step_lo_m_per_s"] + summ["fold_half_step_hi_m_per_s"])
    nl = summ["nonlinear_critical_speed_m_per_s"]
    assert grid == pytest.approx(140.15625) and half == pytest.approx(130.15625)
    assert summ["fold_step_converged"] and summ["fold_change_on_step_halving_m_per_s"] <= 2.0
    assert summ["fold_step_m_per_s"] < 10.0 and nl < half - 2.0
    assert _PathToy.V_FOLD <= summ["fold_hi_m_per_s"] and nl - _PathToy.V_FOLD < 2.5  # within one final step
    assert summ["fold_lo_m_per_s"] < nl < summ["fold_hi_m_per_s"]
    # a step-independent fold (_Toy): the half-step check agrees, the grid's fold is kept
    plain, _, _ = _study(_Toy(s), s)
    assert plain["fold_step_m_per_s"] == 20.0 and plain["fold_step_converged"]
    assert plain["fold_lo_m_per_s"] == plain["fold_grid_lo_m_per_s"]


class _FlangeToy(_Toy):
    """A tread cycle (0.5 mm) from the fold at V_FOLD and the Hopf point at V_HOPF up, and a flange cycle
    (6 mm) that a run from a large state keeps down to 180 m/s but a small kick reaches only from 220 m/s:
    a second hysteresis, above the first."""

    def point(self, v, x0):
        self.calls.append(float(v))
        a0 = float(np.max(x0))
        if v >= 220.0 or (v >= 180.0 and a0 >= 3e-3):
            amp = 6e-3
        elif v >= self.V_HOPF or (v >= self.V_FOLD and a0 >= 1e-4):
            amp = 0.5e-3
        else:
            amp = 0.0
        return _toy_row(v, amp), np.full(3, amp)


def test_the_large_cycle_own_hysteresis_is_reported():
    """D on NW-SR's shape: the type is taken at the lowest fold (the tread cycle), and the flange cycle's own
    hysteresis (survives down to 180, the small kick reaches it from 220 m/s) is reported beside it; a
    large cycle that falls straight to the stationary solution (_Toy) has none."""
    s = BifurcationSettings(speed_min=100.0, speed_max=240.0, speed_step=20.0, fold_bracket=1.0)
    summ, _, _ = _study(_FlangeToy(s), s)
    assert summ["large_cycle_survives_to_m_per_s"] == 180.0
    assert summ["small_kick_reaches_large_m_per_s"] == 220.0
    assert summ["large_cycle_amplitude_m"] == 6e-3 and summ["large_cycle_drop_to_m"] == 0.5e-3
    assert summ["large_cycle_hysteresis_m_per_s"] == 40.0 and summ["large_cycle_type"] == "subcritical"
    assert "hysteresis of its own" in summ["type_reason"]
    plain, _, _ = _study(_Toy(s), s)
    assert plain["large_cycle_type"] == "none" and plain["large_cycle_survives_to_m_per_s"] == math.inf
    table = bf.critical_speed_table(pd.DataFrame([summ]))
    assert table["large_cycle_amplitude_mm"].iloc[0] == pytest.approx(6.0)


def test_bifurcation_type_rule():
    """The rule itself (bifurcation_type) at its edges: separations within the tolerance count as no
    hysteresis; a large jump without hysteresis, a loss of stability below the fold and a cycle only the
    small kick finds are undetermined; a large cycle with a small kick that never grows is subcritical."""
    kmh = KMH
    fold = {"status": "fold", "lo": 200 * kmh, "hi": 201 * kmh, "amplitude": 0.2e-3}
    tol = 2 * kmh
    t = bf.bifurcation_type
    assert t(fold, (202.5 * kmh, 203.5 * kmh), 100 * kmh, 900 * kmh, tol)[0] == "supercritical"  # 1.5 apart
    assert t(fold, (203.5 * kmh, 204.5 * kmh), 100 * kmh, 900 * kmh, tol)[0] == "subcritical"  # 2.5 apart
    assert t(fold, (197.5 * kmh, 198.5 * kmh), 100 * kmh, 900 * kmh, tol)[0] == "supercritical"  # 1.5 below
    low, why, _ = t(fold, (190 * kmh, 191 * kmh), 100 * kmh, 900 * kmh, tol)
    assert low == "undetermined" and "below the fold" in why
    jump, why, _ = t(dict(fold, amplitude=6e-3), (200 * kmh, 201 * kmh), 100 * kmh, 900 * kmh, tol)
    assert jump == "undetermined" and "6.00 mm" in why
    assert t(fold, None, 100 * kmh, 900 * kmh, tol)[0] == "subcritical"
    none = {"status": "no limit cycle", "lo": math.inf, "hi": math.inf}
    assert t(none, None, 100 * kmh, 900 * kmh, tol)[0] == "no limit cycle"
    assert t(none, (300 * kmh, 301 * kmh), 100 * kmh, 900 * kmh, tol)[0] == "undetermined"
    low_end = {"status": "cycle down to the lowest speed", "lo": 0.0, "hi": 100 * kmh, "amplitude": 6e-3}
    assert t(low_end, (300 * kmh, 301 * kmh), 100 * kmh, 900 * kmh, tol)[0] == "subcritical"
    assert t(low_end, (0.0, 100 * kmh), 100 * kmh, 900 * kmh, tol)[0] == "undetermined"


def test_ramps_are_slowed_down_while_they_lag_the_fold():
    """_ramps on a runner whose ramp loses the cycle a lag of (20 s x rate) below the fold at 123.4 m/s:
    the configured rate and its half, then halved again until the lag is at most 2 km/h (rate 0.0625 m/s2:
    lag 1.25 m/s = 4.5 km/h, 0.03125: 2.25 km/h, 0.015625: 1.1 km/h), and never beyond MAX_RAMP_HALVINGS."""
    s = BifurcationSettings(speed_min=100.0, speed_max=240.0, speed_step=20.0, ramp_rate=0.25,
                            ramp_margin=20.0)  # fmt: skip

    class _RampToy(_Toy):
        def ramp(self, v0, v1, rate, x0):
            self.calls.append(("ramp", rate))
            v = np.linspace(v0, v1, 2001)
            amp = np.where(v > 123.4 - 20 * rate, 4e-3, 0.0)
            return pd.DataFrame({"speed_m_per_s": v, "amplitude_m": amp, "status": "ok"})

    toy = _RampToy(s)
    store = bf._Store(None, None)
    large, states = bf.large_branch(toy, store)
    rows = [dict(r, _stationary=bf._is_stationary(r, s)) for r in large]
    fold = {"status": "fold", "lo": 123.0, "hi": 123.8, "x_hi": states[5], "i_hi": 5}
    out, info = bf._ramps(toy, store, rows, states, fold, "T", "P")
    assert info["rates"] == [0.25, 0.125, 0.0625, 0.03125, 0.015625]
    assert 0.5 * (123.0 + 123.8) - info["estimates"][-1] <= bf.RAMP_LAG_TARGET
    assert info["start_m_per_s"] == 160.0 and info["end_m_per_s"] == pytest.approx(103.0)  # 20 above / below
    assert {r["ramp_rate_m_per_s2"] for r in out} == set(info["rates"])
    far = dict(fold, lo=150.0, hi=150.8)  # the cycle survives every ramp: capped at 2 + MAX_RAMP_HALVINGS
    _, info = bf._ramps(_RampToy(s), bf._Store(None, None), rows, states, far, "T", "P")
    assert len(info["rates"]) == 2 + bf.MAX_RAMP_HALVINGS


def test_ramp_fold_estimate_from_a_known_amplitude_history():
    v = np.linspace(140.0, 100.0, 401)
    amp = np.where(v > 121.3, 4e-3, 1e-6)
    assert bf.ramp_fold(pd.DataFrame({"speed_m_per_s": v, "amplitude_m": amp}), STATIONARY_AMPLITUDE) == \
        pytest.approx(121.3, abs=0.1)  # fmt: skip
    assert (
        bf.ramp_fold(pd.DataFrame({"speed_m_per_s": v, "amplitude_m": amp + 1e-3}), STATIONARY_AMPLITUDE)
        == 0.0
    )
    assert (
        bf.ramp_fold(pd.DataFrame({"speed_m_per_s": v, "amplitude_m": 0 * amp}), STATIONARY_AMPLITUDE)
        == math.inf
    )


def test_sweep_on_the_cone_either_side_of_the_hopf_point():
    """Design D on the λ = 0.2 cone with the model's FASTSIM creep: the small kick decays to the stationary
    solution at 40 m/s and does not at 160 m/s (above the linear critical speed of the same model)."""
    p = VehicleParams()
    wr = _vehicle.table_arrays(cone_table(0.2), p)
    s = BifurcationSettings(speed_min=40.0, speed_max=160.0, speed_step=120.0, duration=10.0,
                            max_duration=10.0, window=2.0, kick_small=5e-4)  # fmt: skip
    rows = bf.small_branch(bf._Runner(p, wr, s), bf._Store(None, None))
    low, high = rows
    assert [low["speed_m_per_s"], high["speed_m_per_s"]] == [40.0, 160.0]
    assert low["status"] == "ok" and low["amplitude_m"] < STATIONARY_AMPLITUDE and low["stable"]
    assert high["amplitude_m"] > 5e-4 and np.isfinite(high["amplitude_m"])


def test_settings_from_config_and_bad_input():
    cfg = {
        "pairs": {"NW-SR": {}, "WW-SR": {}},
        "stability": {"pairs": ["NW-SR", "WW-SR"], "speed_step_kmh": 50},
    }
    s = bf.settings_from_config(cfg)
    assert s.speed_min == pytest.approx(100 * KMH) and s.speed_max == pytest.approx(900 * KMH)
    assert s.speed_step == pytest.approx(50 * KMH) and s.kick_large == pytest.approx(8e-3)
    assert s.speeds[0] == s.speed_min and s.speeds[-1] == s.speed_max and len(s.speeds) == 17
    with pytest.raises(ConfigError, match=r"stability\.pairs\[0\] = 'NW-MR'"):
        bf.settings_from_config({"pairs": {"NW-SR": {}}, "stability": {"pairs": ["NW-MR"]}})
    with pytest.raises(ConfigError, match="speed_max_kmh"):
        bf.settings_from_config({**cfg, "stability": {"pairs": ["NW-SR"], "speed_max_kmh": 950}})
    with pytest.raises(ConfigError, match=r"'XX-SR' is not in the configured pairs"):
        s.check_pair("XX-SR")
    with pytest.raises(
        ConfigError, match=r"--speed-range \[km/h\] = 950.0 is outside the allowed range \[100"
    ):
        bf.check_speed_kmh(950.0, s, "--speed-range [km/h]")
    assert s.with_speed_range(300 * KMH, 400 * KMH).speeds[-1] == pytest.approx(400 * KMH)


def test_critical_speed_table_units():
    row = {
        "design": "D",
        "pair": "NW-SR",
        "linear_critical_speed_m_per_s": math.inf,
        "nonlinear_critical_speed_m_per_s": 100.0,
        "ramp_fold_change_m_per_s": -1.0,
        "top_amplitude_m": 6e-3,
    }
    t = bf.critical_speed_table(pd.DataFrame([row]))
    assert t["nonlinear_critical_speed_kmh"].iloc[0] == pytest.approx(360.0)
    more = {"fold_bracket_width_m_per_s": -1.0, "fold_change_on_halving_m_per_s": 0.25,
            "fold_amplitude_m": 2e-4, "ramp_rate_m_per_s2": 0.25 / 3.6}  # fmt: skip
    full = bf.critical_speed_table(pd.DataFrame([{**row, **more}])).iloc[0]
    assert full["fold_bracket_width_kmh"] == -1.0 and full["fold_change_on_halving_kmh"] == pytest.approx(0.9)
    assert full["ramp_rate_kmh_per_s"] == pytest.approx(0.25)
    assert full["fold_amplitude_mm"] == pytest.approx(0.2)
    assert t["linear_critical_speed_kmh"].iloc[0] == math.inf and t["ramp_fold_change_kmh"].iloc[0] == -1.0
    assert t["top_amplitude_mm"].iloc[0] == pytest.approx(6.0)


def _toy_table():
    s = BifurcationSettings(speed_min=100.0, speed_max=240.0, speed_step=20.0)
    _, small, rows, _, refine = _toy_branches(s)
    df = pd.DataFrame(small + [bf._public(r) for r in rows + refine], columns=list(bf.BRANCH_COLUMNS))
    return bf.check_branches(df.assign(design="D", pair="NW-SR"))


def test_figure_9_from_branch_tables():
    from bogiesim.plots.bifurcation import figure_9

    df = _toy_table()
    shoot = df[df["method"] == "brute_force_large"].head(3).assign(method="shooting", stable=False)
    fig = figure_9(pd.concat([df, shoot], ignore_index=True))
    assert len(fig.axes) == 1 and fig.axes[0].get_title() == "(a) NW-SR"
    with pytest.raises(ConfigError, match="no branch rows for pair 'WW-SR'"):
        figure_9(df, pairs=["NW-SR", "WW-SR"])
    with pytest.raises(ConfigError, match="NaN amplitudes"):
        bf.check_branches(df.assign(amplitude_m=np.nan))


QUICK = str(__import__("pathlib").Path(__file__).resolve().parents[1] / "config" / "quick.yaml")


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--pair", "XX-SR"], "pair 'XX-SR' is not in the configured pairs"),
        (
            ["--pair", "NW-SR", "--speed-range", "50", "600"],
            "--speed-range [km/h] = 50.0 is outside the allowed",
        ),
    ],
)
def test_cli_critical_speed_bad_input(capsys, args, message):
    from bogiesim.cli import main

    assert main(["critical-speed", *args, "--config", QUICK]) == 2
    assert message in capsys.readouterr().err


@pytest.mark.slow
def test_cli_critical_speed_json(capsys):
    """The quick config's coarse sweep of design D on NW-SR: every key present, named with its unit."""
    import json

    from bogiesim.cli import main

    rc = main(["critical-speed", "--Kpx", "55.6", "--Kpy", "9.2", "--Csx", "320", "--Kncsx", "11.7", "--Csy",
               "20.1", "--pair", "NW-SR", "--config", QUICK, "--json"])  # fmt: skip
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    for k in (
        "linear_critical_speed_kmh",
        "nonlinear_critical_speed_kmh",
        "fold_bracket_kmh",
        "bifurcation_type",
        "limit_cycle_amplitude_at_top_speed_mm",
        "equivalent_conicity",
    ):
        assert k in out, k
    assert out["bifurcation_type"] in ("subcritical", "supercritical", "no limit cycle", "undetermined")
    assert out["type_reason"] and len(out["small_kick_instability_kmh"]) == 2
    assert out["speed_range_kmh"] == [300.0, 700.0] and 0.1 < out["equivalent_conicity"] < 0.3
    assert out["linear_critical_speed_kmh"] is None or out["linear_critical_speed_kmh"] > 0


@pytest.mark.slow
def test_ramp_fold_estimate_converges_as_the_rate_halves():
    """Design A on NW-SR (the shipped S1002CN / CHN60 profiles), on the large cycle reached from an 8 mm kick
    at 900 km/h and followed down to 740 km/h (the kick at 740 km/h itself decays): the cycle dies
    near 716-720 km/h as the speed falls (measured: bisection 718.75-720, ramp 714.5 / 715.5 km/h at 1 and
    0.5 km/h/s). Ramping down from that cycle at 1 and at 0.5 km/h/s locates the fold to +-2 km/h: the two
    estimates differ by less than 2 km/h, the slower one the higher (a smaller lag). The case was measured
    with the spin held at V/r0 (``wheelset_spin: fixed``) and runs so: it validates the ramp method on a
    known fold; with the free spin this design has no large cycle at 740 km/h (0.17 mm)."""
    from bogiesim.config import load_config
    from bogiesim.problem import DESIGN
    from bogiesim.scenarios import reference_designs
    from bogiesim.scenarios.build import pair_from_config

    cfg = load_config(QUICK)
    x = reference_designs(cfg)["A"]
    p = VehicleParams.from_config(cfg["vehicle"]).with_design(DESIGN.named(x))
    p = replace(p, wheelset_spin=SPIN_FIXED)
    wr = _vehicle.table_arrays(pair_from_config(cfg, "NW-SR").table(), p, "NW-SR")
    s = BifurcationSettings(speed_min=690 * KMH, speed_max=900 * KMH, speed_step=50 * KMH)
    assert s.speeds[-1] == s.speed_max and len(s.speeds) == 6
    runner = bf._Runner(p, wr, s)
    _, x_top = runner.point(900 * KMH, kick_state(8e-3))  # the large cycle, then followed down to 740 km/h
    row, x_cycle = runner.point(740 * KMH, x_top)
    assert row["settled"] and row["amplitude_m"] > 3e-3, row
    est = [bf.ramp_fold(runner.ramp(740 * KMH, 690 * KMH, r * KMH, x_cycle), s.stationary_amplitude) / KMH
           for r in (1.0, 0.5)]  # fmt: skip
    assert 700 < est[0] <= est[1] < 730, est
    assert est[1] - est[0] < 2.0, est


def test_points_resume_from_a_checkpoint(tmp_path):
    """Every finished point is kept; a second study with the same settings runs nothing and returns the
    same rows; a changed start state (another kick) is run afresh, and the points after it are taken from
    the store only because they start from bit for bit the same state (the toy's cycle does not remember
    the kick), down to the fold; below it the branch restarts from the (changed) kick, run afresh."""
    from bogiesim.parallel import Progress
    from bogiesim.state import Checkpoint

    s = BifurcationSettings(speed_min=100.0, speed_max=240.0, speed_step=20.0)
    ck = Checkpoint(tmp_path, "key")
    first, second = _Toy(s), _Toy(s)
    rows1, _ = bf.large_branch(first, bf._Store(ck, Progress(8)))
    prog = Progress(8)
    rows2, _ = bf.large_branch(second, bf._Store(ck, prog))
    assert rows1 == rows2 and len(first.calls) == 8 and second.calls == [] and prog.done == 8
    third = _Toy(BifurcationSettings(speed_min=100.0, speed_max=240.0, speed_step=20.0, kick_large=9e-3))
    bf.large_branch(third, bf._Store(ck, None))
    assert third.calls == [240.0, 100.0]  # 120 continues from the cycle at 140, 100 restarts from the kick


def test_stability_tables_conicity_from_rigid_runs_on_the_chosen_model():
    """stability.contact_model: the sweeps' table is the elastic one (default) or the rigid one; the
    linear model's conicity comes from the rigid table either way (EN 15302: 0.1869 for NW-SR at 3 mm);
    a model that is neither is refused naming the key."""
    from bogiesim.config import load_config
    from bogiesim.contact.conicity import equivalent_conicity
    from bogiesim.scenarios.build import elastic_model, pair_from_config

    cfg = load_config(ROOT / "config" / "config.yaml")
    assert bf.settings_from_config(cfg).contact_model == "elastic"
    profiles = pair_from_config(cfg, "NW-SR")
    rigid, run = bf.stability_tables(profiles, "elastic", elastic_model(cfg))
    assert run is not rigid
    assert equivalent_conicity(rigid, 3e-3, r0=profiles.track.r0) == pytest.approx(0.1869, abs=5e-4)
    r2, run2 = bf.stability_tables(profiles, "rigid")
    assert run2 is r2 and np.array_equal(r2.y, rigid.y)
    with pytest.raises(ConfigError, match="stability.contact_model"):
        bf.stability_tables(profiles, "hertz")
