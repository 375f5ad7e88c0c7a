"""Free wheelset spin (bogiesim.vehicle.wheelrail, docs/physics.md §4.3): each axle rolls free, so the net
longitudinal creep moment about it vanishes. References: the kinematics of a free axle on wheels of known
radii (omega = V / r exactly when both wheels roll on the same radius, whatever r0 is), the creep law
itself re-evaluated at the recorded contact states, and the reference radius r0 dropping out of the
results."""

from dataclasses import replace

import numpy as np
import pytest
from conftest import R0, conical_table, short_config
from scipy.optimize import brentq

from bogiesim.contact.creep import creep_forces_checked
from bogiesim.errors import GeometryError
from bogiesim.vehicle.inputs import build_inputs, creep_table_for, kernel_table
from bogiesim.vehicle.layout import (
    A_FX,
    A_OM,
    A_XI,
    N_AUX,
    N_AUX_POINTS,
    N_PT_AUX,
    PA_A1,
    PA_B1,
    PA_ETA,
    PA_FX,
    PA_N,
    PA_SPIN,
    PA_XI,
    T2,
    T_LEFT,
    T_R,
    T_RIGHT,
)
from bogiesim.vehicle.model import _lookup
from bogiesim.vehicle.params import SPIN_FIXED, VehicleParams
from bogiesim.vehicle.run import table_arrays, track_input
from bogiesim.vehicle.wheelrail import WR_SCRATCH, wheelset_forces

V = 300 / 3.6


@pytest.fixture(scope="module")
def profile_pairs(pairs):
    """Contact tables of every configured wheel-rail pair (conftest's ``pairs``)."""
    return {name: p[3] for name, p in pairs.items()}


def _rows(wr, off, y):
    from bogiesim.vehicle.layout import N_SIDE_ROWS

    g = np.zeros(N_SIDE_ROWS)
    _lookup(kernel_table(wr.T), off, off + N_SIDE_ROWS, wr.meta, y, g)
    return g


def _forces(p, wr, y, psi=0.0, ydot=0.0, kappa=0.0, table=None):
    """One wheelset's contact at shift y (m), yaw psi: (omega, wide aux)."""
    inp = build_inputs(p, V, wr, track_input(), table if table is not None else creep_table_for(p))
    aux = np.zeros((2, N_AUX_POINTS))
    fz = 2 * p.static_wheel_load
    gl, gr = _rows(wr, T_LEFT, y), _rows(wr, T_RIGHT, y)
    _, _, _, om = wheelset_forces(
        inp, V, gl, gr, np.zeros(4), y, y, ydot, psi, 0.0, 0.0, kappa, fz, 0.0, 0.0, 0.0, aux, 0,
        np.zeros(WR_SCRATCH),
    )  # fmt: skip
    return om, aux, [[g[T_R], g[T2 + T_R]] for g in (gl, gr)]  # radii of each wheel's points a, b


def _points(aux, radii):
    """(r, N, a, b, xi, eta, spin, Fx) of every loaded point, from the wide aux (per-point block)."""
    out = []
    for k in range(2):
        for p in range(2):
            pa = aux[k, N_AUX + N_PT_AUX * p : N_AUX + N_PT_AUX * (p + 1)]
            if pa[PA_N] > 0:
                c = pa[PA_N] ** (1 / 3)
                out.append((radii[k][p], pa[PA_N], pa[PA_A1] * c, pa[PA_B1] * c, pa[PA_XI], pa[PA_ETA],
                            pa[PA_SPIN], pa[PA_FX]))  # fmt: skip
    return out


def _offset_cone(dr, lam=0.05):
    """Conical wheels whose centred radius is r0 + dr on both sides (a wheel worn or turned to r0 + dr)."""
    t = conical_table(lam)
    t.r_left = t.r_left + dr
    t.r_right = t.r_right + dr
    return t


@pytest.mark.parametrize("dr", [0.24e-3, -0.72e-3])
def test_axle_on_equal_radii_rolls_at_V_over_r(dr):
    """Both wheels on radius r0 + dr (centred cone): the free axle spins at V / (r0 + dr) whatever r0 is,
    so both longitudinal creepages and forces vanish; with the spin held at V / r0 (the old model) both
    wheels carry xi = -dr / r0 and the same force, which no torque reacts."""
    p = VehicleParams(k_flange=0.0)
    wr = table_arrays(_offset_cone(dr), p, "cone")
    om, aux, _ = _forces(p, wr, 0.0)
    assert om == pytest.approx(V / (R0 + dr), rel=1e-9)
    assert abs(aux[0, A_XI]) < 1e-9 and abs(aux[1, A_XI]) < 1e-9
    assert abs(aux[0, A_FX] + aux[1, A_FX]) < 1e-3  # N
    om_f, aux_f, _ = _forces(replace(p, wheelset_spin=SPIN_FIXED), wr, 0.0)
    assert om_f == pytest.approx(V / R0, rel=1e-12)
    assert aux_f[0, A_XI] == pytest.approx(-dr / R0, rel=1e-6)
    assert abs(aux_f[0, A_FX] + aux_f[1, A_FX]) > 1e3  # kN of unreacted force per wheelset


def test_centred_wheelset_has_no_net_longitudinal_force_on_every_pair(profile_pairs):
    """Every configured pair, centred, on ideal track: the net longitudinal creep moment is zero, so sum Fx =
    0 on a one-point contact; where a wheel touches at two points of different radii (WW-SR: 0.4593 and
    0.4603 m), the points must slip against each other and sum Fx is only the lever-arm remainder
    sum (r_i - r_mean) Fx_i / r_mean (about 10 N per wheel). The old fixed spin left kN here."""
    p = VehicleParams()
    for name, tab in profile_pairs.items():
        wr = table_arrays(tab, p, name)
        om, aux, radii = _forces(p, wr, 0.0)
        pts = _points(aux, radii)
        r_mean = np.mean([f[0] for f in pts])
        fx = sum(f[7] for f in pts)
        lever = sum(abs((f[0] - r_mean) * f[7]) for f in pts) / r_mean
        assert abs(fx) <= lever + 1e-3, (name, fx, lever)  # N
        assert abs(fx) < 50.0, (name, fx)
        assert abs(aux[0, A_FX] + aux[1, A_FX] - fx) < 1e-6
        assert aux[0, A_OM] == om
        _, aux_f, _ = _forces(replace(p, wheelset_spin=SPIN_FIXED), wr, 0.0)
        if name in ("NW-SR", "WW-SR"):  # centred radius 0.24 / 0.72 mm off r0 (docs/physics.md §4.3)
            assert abs(aux_f[0, A_FX] + aux_f[1, A_FX]) > 1e3, name


@pytest.mark.parametrize(
    "y, psi, tol",
    [(0.5e-3, 0.3e-3, 0.025), (2e-3, 1e-3, 0.025), (-4.5e-3, -2e-3, 0.05), (6e-3, 0.0, 0.05)],
)
def test_spin_solve_finds_the_creep_law_root(profile_pairs, y, psi, tol):
    """Off-centre and yawed (tread two-point contact; flange contact at -4.5 and 6 mm): the recorded forces
    balance exactly (sum r_i Fx_i = 0), and the true root of the creep law, found by bracketing with the
    law re-evaluated at the recorded point states, lies within ``tol`` of the largest creepage from the
    solved spin (one evaluation and one Newton step with the estimated tangent stiffness: within 2.5 % on
    the tread, 5 % in flange contact, docs/physics.md §4.3; with the secant slope it was up to 12 %)."""
    p = VehicleParams()
    ct = creep_table_for(p)
    for name, tab in profile_pairs.items():
        wr = table_arrays(tab, p, name)
        _, aux, radii = _forces(p, wr, y, psi=psi)
        pts = _points(aux, radii)
        rec = sum(f[0] * f[7] for f in pts)
        assert abs(rec) < 1e-6 * (sum(abs(f[0] * f[7]) for f in pts) + 1.0), name

        def moment(d, pts=pts):  # the law's net moment with every creepage shifted by a spin change r d / r0
            return sum(
                r * creep_forces_checked("fastsim_table", a, b, xi - r * d / R0, eta, sp, n, p.mu, p.G, p.nu,
                                         table=ct)[0]
                for r, n, a, b, xi, eta, sp, _ in pts
            )  # fmt: skip

        shift = brentq(moment, -0.02, 0.02, xtol=1e-9)
        assert abs(shift) < tol * max(abs(f[4]) for f in pts), (name, shift)


def test_radii_far_from_r0_are_an_error_naming_the_pair():
    p = VehicleParams(k_flange=0.0)
    with pytest.raises(GeometryError, match=r"'worn-pair'.*rolling radius.*vehicle.r0_m"):
        table_arrays(_offset_cone(0.2 * R0), p, "worn-pair")


@pytest.mark.slow
def test_tangent_run_mean_longitudinal_force_and_r0(tmp_path):
    """Tangent wear run with TB/T 3352 irregularities (design D, short): the mean sum Fx of each wheelset is
    ~0 (against the old model's 2-3 kN), and moving vehicle.r0_m by 0.3 mm, a reference radius that no wheel
    rolls on, changes W_low, CSI and WNI by less than 1 % (measured: ~1e-5; with the spin held at V/r0, WNI
    moved 35-50 %). A_high moves 1.5 %: r0 is also the axle height of the primary suspension's geometry
    (bogiesim.vehicle.model), and design D runs a bogie limit cycle at 400 km/h on WW-SR, whose frame
    acceleration follows that 0.3 mm geometric change; it is held to 2 %."""
    from bogiesim.problem import DESIGN, OBJECTIVES
    from bogiesim.scenarios import ScenarioSetup, evaluate_design, run_scenario

    cfg = short_config(length=500.0)
    setup = ScenarioSetup.from_config(cfg, fidelity="reference")
    x = DESIGN.vector(setup.vehicle.design())
    r = run_scenario(x, setup, "wear")
    assert r.status == "ok"
    fx = np.array([[r.channel(f"Fx_w{w}{s}") for s in "LR"] for w in range(4)]).sum(1)
    fx_wheel = np.abs(np.array([r.channel(f"Fx_w{w}L") for w in range(4)]))
    assert np.all(np.abs(fx.mean(1)) < 0.02 * fx_wheel.mean(1) + 20.0), fx.mean(1)
    base = evaluate_design(x, setup)
    assert base.status == "ok"
    for dr in (-0.3e-3, 0.3e-3):
        s2 = replace(setup, vehicle=replace(setup.vehicle, r0=setup.vehicle.r0 + dr))
        res = evaluate_design(x, s2)
        change = np.abs(res.objectives / base.objectives - 1)
        rel = dict(zip([o.name for o in OBJECTIVES], change, strict=True))
        assert max(rel["W_low"], rel["CSI"], rel["WNI"]) < 0.01, rel
        assert rel["A_high"] < 0.02, rel
