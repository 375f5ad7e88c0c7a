"""Two-point wheel-rail contact of the simulator (bogiesim.vehicle.wheelrail) on the real S1002CN/CHN60
table: Hertzian load sharing, continuity at the onset of the second point, quasi-static flange contact
balancing a known lateral force (conservation), and the run's event counts."""

import numpy as np
import pytest

from bogiesim.vehicle.inputs import build_inputs, kernel_table
from bogiesim.vehicle.layout import (
    A_N,
    K_NONHERTZ,
    K_TWO_POINT,
    N_AUX,
    N_SIDE_ROWS,
    T2,
    T_DELTA,
    T_LEFT,
    T_RIGHT,
)
from bogiesim.vehicle.model import _lookup
from bogiesim.vehicle.params import VehicleParams
from bogiesim.vehicle.run import table_arrays, track_input
from bogiesim.vehicle.wheelrail import WR_SCRATCH, _split, split_load, wheelset_forces


@pytest.fixture(scope="module")
def nw_sr():
    from bogiesim.contact.geometry import TrackGeometry, build_contact_table
    from bogiesim.profiles import load_profile

    tab = build_contact_table(load_profile("S1002CN"), load_profile("CHN60"), TrackGeometry())
    return tab, table_arrays(tab, VehicleParams(), "NW-SR")


def test_split_load_equal_approaches():
    """Hertz N = (delta / c)^(3/2) at each point with the common approach delta minus the clearance:
    equal points share equally; a clearance larger than the approach leaves the second point unloaded."""
    c = 5e-8
    N = 7e4
    assert split_load(N, c, c, 0.0, 0.0) == pytest.approx(N / 2, rel=1e-12)
    # point b 1e-5 m away: both approaches equal delta - g_i
    na = split_load(N, c, 2 * c, 0.0, 1e-5)
    nb = N - na
    assert c * na ** (2 / 3) == pytest.approx(2 * c * nb ** (2 / 3) + 1e-5, rel=1e-10)
    # closed form with b absent: delta = c N^(2/3) < g -> all on a
    assert split_load(N, c, c, 0.0, 1.01 * c * N ** (2 / 3)) == N
    assert split_load(N, c, c, 1.01 * c * N ** (2 / 3), 0.0) == 0.0


def _rows(wr, side_off, y):
    g = np.zeros(N_SIDE_ROWS)
    _lookup(kernel_table(wr.T), side_off, side_off + N_SIDE_ROWS, wr.meta, y, g)
    return g


def test_second_point_load_starts_from_zero_and_is_continuous(nw_sr):
    """Sweeping the left wheel through the onset of its flange-root point (NW-SR, 3.9-5.0 mm, across the
    table's main/second swap near 4.72 mm) in 1 um steps: the flange point's share of a fixed wheel load
    starts at exactly zero, rises to more than half the load, and never jumps (largest step < 1 % of the
    load)."""
    tab, wr = nw_sr
    N = 7e4
    ys = np.arange(3.9e-3, 5.0e-3, 1e-6)
    share = []
    for y in ys:
        g = _rows(wr, T_LEFT, y)
        wa = _split(g, N)
        flange_is_b = g[T2 + T_DELTA] > g[T_DELTA]
        share.append(1 - wa if flange_is_b else wa)
    share = np.array(share)
    assert share[0] == 0.0
    assert share[-1] > 0.5
    assert np.max(np.abs(np.diff(share))) < 0.01


def test_wheelset_force_is_continuous_across_the_second_point(nw_sr):
    """The wheelset's lateral contact force (equilibrium loads, FASTSIM table creep) has no jump over a
    1 um sweep of the lateral shift through both second-point regions of NW-SR."""
    from bogiesim.contact.creep.table import get_creep_table

    _, wr = nw_sr
    p = VehicleParams()
    inp = build_inputs(p, 80.0, wr, track_input(), get_creep_table())
    cnt = inp.counts
    aux = np.zeros((8, N_AUX))
    scr = np.zeros(WR_SCRATCH)
    rail_s = np.zeros(4)
    fz = 2 * (p.m_c / 8 + p.m_f / 4 + p.m_w / 2) * p.g
    for lo, hi in ((-0.6e-3, 0.0), (3.9e-3, 5.3e-3)):
        ys = np.arange(lo, hi, 1e-6)
        F = []
        for y in ys:
            gl = _rows(wr, T_LEFT, y)
            gr = _rows(wr, T_RIGHT, y)
            fy, _, _, _ = wheelset_forces(
                inp, 80.0, gl, gr, rail_s, y, y, 0.0, 0.0, 0.0, 0.0, 0.0, fz, 0.0, 0.0, 0.0, aux, 0, scr
            )
            F.append(fy)
            assert aux[0, A_N] > 0 and aux[1, A_N] > 0
        F = np.array(F)
        assert np.all(np.isfinite(F))
        # steps of at most a stiffness of 1e8 N/m (k_flange) times the 1 um step, with margin
        assert np.max(np.abs(np.diff(F))) < 2 * p.k_flange * 1e-6
    assert cnt[K_NONHERTZ] == 0  # no non-Hertzian point on this pair
    assert cnt[K_TWO_POINT] > 0  # two-point evaluations happened


def test_flange_contact_balances_the_unbalanced_centrifugal_force(nw_sr):
    """Quasi-static curving with a large cant deficiency (R = 1000 m, 100 mm cant, 150 mm deficiency):
    the leading wheelsets run on the outer wheel's flange root with two loaded points, and the sum of the
    wheelsets' lateral rail forces (tread and flange points) balances M a_nc within 3 % (conservation)."""
    from bogiesim.track import TrackLayout, speed_for_cant_deficiency
    from bogiesim.vehicle.run import simulate, track_input

    _, wr = nw_sr
    p = VehicleParams()
    R, cant = 1000.0, 0.100
    V = speed_for_cant_deficiency(R, cant, 0.150)
    x_start = 12.0
    layout = TrackLayout.from_config(
        {"tangent_m": x_start + 10, "transition_m": 150, "circular_m": 700, "radius_m": R, "cant_mm": 100}
    )
    r = simulate(p, V, wr, track_input(None, layout), (10.0 + 150.0 + 600.0) / V, h=2e-3, x_start=x_start)
    assert r.status == "ok"
    m = r.channel("t") > (10.0 + 150.0 + 300.0) / V
    H = sum(r.channel(f"H_ws{w}")[m].mean() for w in range(4))
    phi = np.arcsin(cant / 1.5)
    a_nc = V**2 / R * np.cos(phi) - p.g * np.sin(phi)
    M = p.m_c + 2 * p.m_f + 4 * p.m_w
    assert H == pytest.approx(M * a_nc, rel=0.03)
    # the outer (right, y < 0 toward it) wheel of the leading wheelset is on its flange root (s < -20 mm)
    assert r.channel("y_ws0")[m].mean() < -4.5e-3
    assert r.channel("s_wheel_w0R")[m].mean() < -0.020
    assert r.two_point_contacts > 0
    assert r.creep_calls > 0 and r.creep_fallbacks == 0 and r.non_hertzian == 0
    assert set(r.counts) == {
        "creep_calls",
        "creep_fallbacks",
        "hertz_contacts",
        "non_hertzian",
        "two_point_contacts",
    }
