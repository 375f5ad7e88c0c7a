"""Shooting, Floquet multipliers and pseudo-arclength continuation (bogiesim.stability.periodic).

Reference with a closed form: the Hopf normal form with a quintic term (the generic subcritical Hopf
bifurcation that turns around at a fold; Kuznetsov, *Elements of Applied Bifurcation Theory*, 3rd ed.,
2004, §3.5 and §8.3; Seydel, *Practical Bifurcation and Stability Analysis*, 2010, §2.6), in Cartesian
coordinates plus a decaying third state:

    x' = x (μ + ρ - ρ²) - ω y,   y' = y (μ + ρ - ρ²) + ω x,   z' = -c z,     ρ = x² + y².

In polar form r' = r (μ + r² - r⁴), θ' = ω: circular orbits of radius r with μ = r⁴ - r², i.e.
r² = (1 ± sqrt(1 + 4μ)) / 2, period 2π/ω, a fold at μ = -1/4 (r² = 1/2) and the Hopf point at μ = 0;
Floquet multipliers 1 (trivial), exp(T (μ + 3r² - 5r⁴)) = exp(2 T r² (1 - 2r²)) (radial: < 1 on the outer
branch r² > 1/2, > 1 on the inner one) and exp(-c T).

Then one vehicle case: design D on the WW-SR pair (the config's table) at 120 m/s, where the large-kick
run settles on a ~1 mm limit cycle: shooting converges, the trivial multiplier is 1 within
the integrator's accuracy, and the amplitude agrees with the brute-force run's.
"""

import math
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

from bogiesim.errors import ConfigError
from bogiesim.stability.periodic import FlowError, Shooting, fold_speed

OMEGA = 2 * np.pi  # period 1
C_Z = 2.0


def normal_form_flow(u, T, mu, n):
    """Classical RK4 with n steps of T / n (plain floats: a few microseconds per step)."""
    h = T / n

    def f(x, y, z):
        rho = x * x + y * y
        g = mu + rho - rho * rho
        return x * g - OMEGA * y, y * g + OMEGA * x, -C_Z * z

    x, y, z = (float(v) for v in u)
    for _ in range(n):
        a = f(x, y, z)
        b = f(x + 0.5 * h * a[0], y + 0.5 * h * a[1], z + 0.5 * h * a[2])
        c = f(x + 0.5 * h * b[0], y + 0.5 * h * b[1], z + 0.5 * h * b[2])
        d = f(x + h * c[0], y + h * c[1], z + h * c[2])
        x += h / 6 * (a[0] + 2 * b[0] + 2 * c[0] + d[0])
        y += h / 6 * (a[1] + 2 * b[1] + 2 * c[1] + d[1])
        z += h / 6 * (a[2] + 2 * b[2] + 2 * c[2] + d[2])
        if not abs(x) + abs(y) < 1e3:
            raise FlowError("diverged")
    return np.array([x, y, z])


def _shooting(**kw):
    return Shooting(normal_form_flow, 1, np.ones(3), h_max=1 / 100, param_scale=0.1, **kw)


def radial_multiplier(r2):
    return math.exp(2 * r2 * (1 - 2 * r2))  # T = 1


def test_shooting_reproduces_the_closed_form_orbit_and_multipliers():
    mu = -0.1
    r2 = (1 + math.sqrt(1 + 4 * mu)) / 2  # outer, stable
    sh = _shooting()
    o = sh.solve([1.1 * math.sqrt(r2), 0.05, 0.1], 1.05, mu)  # off the section, wrong radius and period
    assert o.converged and o.residual <= sh.tol
    assert o.period == pytest.approx(1.0, abs=1e-6)  # RK4 with h = T / 100: ~ (omega h)^4 / 120
    assert o.x0[1] == pytest.approx(0.0, abs=1e-12) and o.x0[2] == pytest.approx(0.0, abs=1e-10)
    assert o.x0[0] ** 2 == pytest.approx(r2, rel=1e-6)
    assert o.trivial_multiplier_error < 1e-6
    others = np.sort(np.delete(o.multipliers, o.trivial_index).real)
    assert others == pytest.approx(np.sort([radial_multiplier(r2), math.exp(-C_Z)]), rel=1e-5)
    assert o.stable and o.floquet_max_abs == pytest.approx(radial_multiplier(r2), rel=1e-5)
    assert o.floquet_spread < 1e-6 and o.stability_resolved  # a smooth flow: the step does not matter
    inner = sh.solve([0.9 * math.sqrt(1 - r2), 0.0, 0.0], 1.0, mu)  # the unstable inner orbit
    assert inner.converged and inner.x0[0] ** 2 == pytest.approx(1 - r2, rel=1e-5)
    assert not inner.stable and inner.floquet_max_abs == pytest.approx(radial_multiplier(1 - r2), rel=1e-5)


def test_continuation_turns_around_the_fold_onto_the_unstable_branch():
    sh = _shooting()
    start = sh.solve([1.2, 0.0, 0.0], 1.0, 0.2)
    pts = sh.continuation(start, (-1.0, 0.5), ds=0.5, stop=lambda o: o.x0[0] ** 2 < 0.02, max_points=80)
    assert all(o.converged for o in pts) and len(pts) > 10
    assert pts[-1].x0[0] ** 2 < 0.02  # stopped where the orbit shrinks onto the equilibrium (Hopf point)
    pts = pts[:-1]
    mu = np.array([o.param for o in pts])
    r2 = np.array([o.x0[0] ** 2 for o in pts])
    assert r2[0] > 0.5 and r2[-1] < 0.1 and mu.min() < -0.24  # down the outer branch, back up the inner
    exact = (1 + np.sign(r2 - 0.5) * np.sqrt(np.maximum(1 + 4 * mu, 0))) / 2
    assert r2 == pytest.approx(exact, abs=5e-5)  # RK4 at h = T / 100, amplified near the fold
    away = np.abs(r2 - 0.5) > 0.05  # the verdict needs |mu_radial - 1| above the multipliers' accuracy
    assert [o.stable for o in np.array(pts)[away]] == list(r2[away] > 0.5)
    assert all(o.stability_resolved for o in np.array(pts)[away])
    assert max(o.trivial_multiplier_error for o in pts) < 1e-6
    branch = pd.DataFrame({"speed_m_per_s": mu, "amplitude_m": np.sqrt(r2), "converged": True})
    fold = fold_speed(branch)
    assert fold["turned"] and fold["speed_m_per_s"] == pytest.approx(-0.25, abs=1e-3)
    assert fold["amplitude_m"] ** 2 == pytest.approx(0.5, abs=0.05)


def test_failures_are_reported_not_silent():
    sh = _shooting(max_iter=8)
    none = sh.solve([0.7, 0.0, 0.0], 1.0, -0.5)  # no periodic orbit below the fold: Newton finds the
    assert not none.converged and "no trivial multiplier" in none.reason  # equilibrium, which is no orbit
    assert math.isfinite(none.residual) and not none.stable
    far = _shooting(max_iter=3).solve([0.7, 0.3, 0.0], 1.3, -0.5)
    assert not far.converged and far.reason and math.isfinite(far.residual)

    def broken(u, T, mu, n):
        raise FlowError("left_table")

    bad = Shooting(broken, 1, np.ones(3), h_max=0.01).solve([1.0, 0.0, 0.0], 1.0, 0.0)
    assert not bad.converged and bad.reason == "flow: left_table"
    with pytest.raises(ConfigError, match="converged start"):
        sh.continuation(none, (-1.0, 1.0))
    empty = fold_speed(pd.DataFrame({"speed_m_per_s": [1.0], "amplitude_m": [1.0], "converged": [False]}))
    assert empty["speed_m_per_s"] is None and not empty["turned"]


@pytest.mark.slow
def test_vehicle_limit_cycle_by_shooting():
    """Design D on WW-SR at 120 m/s: the brute-force large-kick run settles on a limit cycle; shooting from
    its end state converges (scaled residual <= TOL), the trivial multiplier is 1 within 0.02 at h = 1 ms
    (its error is ~0.05 at 2 ms and falls as h²: the Maxwell damper states' second-order update), so the
    stability verdict (largest other |μ| 0.967) is resolved, and the amplitude and period agree with the
    2 ms run's within 1 %. Measured with the spin held at V/r0 (``wheelset_spin: fixed``) and run so: it
    validates the shooting on a known smooth cycle; with the free spin Newton stagnates on this case's cycle
    (residual 1e-2)."""
    from conftest import ROOT, crossing_period

    from bogiesim.config import load_config
    from bogiesim.scenarios.build import pair_from_config
    from bogiesim.stability import _vehicle
    from bogiesim.stability.bifurcation import KICK_LARGE, kick_state, settled_amplitude
    from bogiesim.stability.periodic import branch_for_design, periodic_branch
    from bogiesim.vehicle.params import SPIN_FIXED, VehicleParams

    cfg = load_config(ROOT / "config" / "config.yaml")
    p = replace(VehicleParams.from_config(cfg.get("vehicle")), wheelset_spin=SPIN_FIXED)
    wr = _vehicle.table_arrays(pair_from_config(cfg, "WW-SR").table(), p)  # the config's 0.05 mm grid
    v = 120.0
    run = _vehicle.simulate(p, v, wr, _vehicle.track_input(), 24.0, h=2e-3, out_dt=2e-3,
                            x0=kick_state(KICK_LARGE), channels=["y_ws0"])  # fmt: skip
    assert run.status == "ok"
    t, y = run.channel("t"), run.channel("y_ws0")
    brute = settled_amplitude(t, y, 4.0)
    assert brute["settled"] and not brute["stationary"]
    b = periodic_branch(p, wr, run.x_end, v, (60.0, 130.0), h_max=1e-3, max_points=2)
    first = b.iloc[0]
    assert first["converged"] and first["residual"] <= 1e-7 and first["method"] == "shooting"
    assert first["trivial_multiplier_error"] < 0.02
    assert first["amplitude_m"] == pytest.approx(brute["amplitude_m"], rel=0.01)
    assert first["period_s"] == pytest.approx(crossing_period(t[t > 16], y[t > 16]), rel=0.01)
    assert first["floquet_spread"] < 0.05 and first["stable"] and first["stability_resolved"]
    assert list(b.columns[:9]) == [
        "speed_m_per_s",
        "speed_kmh",
        "amplitude_m",
        "period_s",
        "frequency_hz",
        "floquet_max_abs",
        "trivial_multiplier_error",
        "stable",
        "converged",
    ]
    # the workflow's entry at a top speed without a limit cycle (80 m/s: the large kick decays)
    none = branch_for_design(p, wr, (60.0, 80.0), settle_duration=12.0)
    assert none.empty and "no oscillation" in none.attrs["reason"]


def test_periodic_settings_and_bad_input():
    """The workflow's shooting budget from the config (schema defaults, SI) and clear errors for bad keys."""
    from bogiesim.stability.periodic import PeriodicSettings, periodic_settings_from_config

    s = periodic_settings_from_config({"stability": {"periodic_max_points": 3, "speed_max_kmh": 600.0}})
    assert s.max_points == 3 and s.max_wall_s == pytest.approx(45.0) and s.h_max == pytest.approx(2e-3)
    assert s.speed_max == pytest.approx(600 / 3.6) and s.min_amplitude == pytest.approx(5e-5)
    with pytest.raises(ConfigError, match=r"stability\.periodic_max_points = 2\.5: a whole number"):
        PeriodicSettings(max_points=2.5)
    with pytest.raises(ConfigError, match=r"periodic_max_points = -1"):
        PeriodicSettings(max_points=-1)
    with pytest.raises(ConfigError, match=r"stability\.periodic_max_wall_s \[s\] = 0"):
        PeriodicSettings(max_wall_s=0.0)
    with pytest.raises(ConfigError, match=r"stability\.periodic_step_ms \[s\]"):
        PeriodicSettings(h_max=6e-3)
    with pytest.raises(ConfigError, match="periodic_max_points"):
        periodic_settings_from_config({"stability": {"periodic_max_points": "many"}})


def test_shooting_summary_columns():
    """The critical-speed table's shooting columns from a periodic job's table and branch records."""
    from bogiesim.stability.periodic import shooting_summary

    orbits = pd.DataFrame({"speed_m_per_s": [70.0, 65.0, 63.0, 64.0, 66.0], "converged": [True] * 4 + [False],
                           "stable": [True, True, False, False, False],
                           "stability_resolved": [True, False, True, True, False]})  # fmt: skip
    info = [
        {"start": "large", "direction": "down", "speed_start_m_per_s": 70.0, "status": "failed",
         "end": "Newton failed", "reason": "residual stagnates", "n_points": 5, "n_converged": 4,
         "n_unstable": 2, "fold": 63.1},
        {"start": "small", "direction": "down", "speed_start_m_per_s": 80.0, "status": "start failed",
         "end": "start orbit", "reason": "did not converge", "n_points": 0, "n_converged": 0, "n_unstable": 0,
         "fold": None},
    ]  # fmt: skip
    out = shooting_summary(orbits, info)
    assert (out["shooting_converged"], out["shooting_unstable"], out["shooting_stable"],
            out["shooting_unresolved"]) == (4, 2, 1, 1)  # fmt: skip
    assert out["shooting_fold_m_per_s"] == 63.1 and out["shooting_lowest_m_per_s"] == 63.0
    status = out["shooting_status"]
    assert "large down from 252.0 km/h: 4/5 converged, ended: Newton failed, residual stagnates" in status
    assert "small from 288.0 km/h: the start orbit did not converge (did not converge)" in status
    empty = shooting_summary(pd.DataFrame(), [])
    assert empty["shooting_fold_m_per_s"] == math.inf
    assert empty["shooting_status"].startswith("no brute-force")


@pytest.mark.slow
def test_free_spin_vehicle_cycle_by_shooting():
    """The free wheelset spin (the default): design D on WW-SR at 360 km/h, where the small kick settles on a
    0.7 mm tread-contact limit cycle (the sweep's small branch, 0.699 mm). Shooting from the run's end state
    converges (scaled residual <= TOL) and agrees with the brute-force run at the same 2 ms step within 2 %
    in amplitude and period; the largest non-trivial multiplier is below 1 (stable, as the run). The
    workflow's job on the same start: a branch down toward the loss of stability and one up, each within
    its point budget, every row with its verdict and converged/reason, the start orbit first."""
    from conftest import ROOT, crossing_period

    from bogiesim.config import load_config
    from bogiesim.problem import DESIGN
    from bogiesim.scenarios import reference_designs
    from bogiesim.scenarios.build import pair_from_config
    from bogiesim.stability import _vehicle
    from bogiesim.stability.bifurcation import kick_state, settled_amplitude
    from bogiesim.stability.periodic import JOB_COLUMNS, PeriodicSettings, periodic_branch, periodic_job
    from bogiesim.vehicle.params import SPIN_FREE, VehicleParams

    cfg = load_config(ROOT / "config" / "config.yaml")
    p = VehicleParams.from_config(cfg["vehicle"]).with_design(DESIGN.named(reference_designs(cfg)["D"]))
    assert p.wheelset_spin == SPIN_FREE
    wr = _vehicle.table_arrays(pair_from_config(cfg, "WW-SR").table(), p, "WW-SR")
    v = 100.0  # 360 km/h
    run = _vehicle.simulate(p, v, wr, _vehicle.track_input(), 30.0, h=2e-3, out_dt=2e-3, x0=kick_state(5e-4),
                            channels=["y_ws0"])  # fmt: skip
    assert run.status == "ok"
    t, y = run.channel("t"), run.channel("y_ws0")
    brute = settled_amplitude(t, y, 4.0)
    assert brute["settled"] and 0.5e-3 < brute["amplitude_m"] < 1e-3
    b = periodic_branch(p, wr, run.x_end, v, (90.0, 101.0), h_max=2e-3, max_points=1)
    first = b.iloc[0]
    assert first["converged"] and first["residual"] <= 1e-7
    assert first["amplitude_m"] == pytest.approx(brute["amplitude_m"], rel=0.02)
    assert first["period_s"] == pytest.approx(crossing_period(t[t > 20], y[t > 20]), rel=0.02)
    assert first["floquet_max_abs"] < 1.0 and first["stable"]
    starts = {"small": {"speed_m_per_s": v, "amplitude_m": brute["amplitude_m"], "x": list(run.x_end)}}
    rows, info = periodic_job(p, wr, starts, PeriodicSettings(max_points=3, max_wall_s=120.0), "D", "WW-SR")
    assert list(rows.columns) == list(JOB_COLUMNS) and [r["direction"] for r in info] == ["down", "up"]
    assert all(r["status"] in ("converged", "failed") and r["n_points"] <= 3 for r in info), info
    down = rows[rows["direction"] == "down"]
    assert down["speed_m_per_s"].iloc[0] == pytest.approx(v) and down["converged"].iloc[0]
    assert (down["speed_m_per_s"].iloc[1:] < v).all()
    assert (rows[rows["direction"] == "up"]["speed_m_per_s"] > v).all()
    assert not rows[["amplitude_m", "period_s", "speed_m_per_s"]].isna().any().any()
    none, info = periodic_job(p, wr, {}, PeriodicSettings(), "D", "WW-SR")
    assert none.empty and info == []
