"""The elastic contact table (bogiesim.contact.elastic): Kik-Piotrowski's normal problem against Hertz's
closed form, its strip integral against quadrature, and the smoothed table of the configured pairs against the
rigid one (the centre jump of S1002CN on CHN60 removed, the EN 15302 conicity kept)."""

import numpy as np
import pytest
from scipy import integrate

from bogiesim.contact import elastic as el
from bogiesim.contact.conicity import equivalent_conicity
from bogiesim.contact.hertz import effective_modulus, hertz_ellipse

E, NU = 2.1e11, 0.28
R_WHEEL = 0.46
DS = 2e-5


def _quadratic_gap(lateral_radius):
    s = np.arange(-0.05, 0.05, DS)
    return s, s**2 / (2 * lateral_radius), np.zeros_like(s)


@pytest.mark.parametrize("lateral_radius", [0.1, 0.3, 0.46, 1.0, 5.0])
@pytest.mark.parametrize("load", [3e4, 1e5])
def test_kp_normal_problem_is_hertz_at_half_penetration(lateral_radius, load):
    """With the region at half the penetration (ε = 0.5) the KP pressure is Hertz's on a circular patch, so
    the approach is Hertz's closed form; on ellipses (lateral radius ≠ rolling radius) it stays within 2 %
    up to a 10:1 curvature ratio (Piotrowski & Kik 2008 report the same order)."""
    s, g, F = _quadratic_gap(lateral_radius)
    km = int(np.argmin(g))
    es = effective_modulus(E, NU)
    delta = el.kp_penetration(g, km, F, s[0], DS, R_WHEEL, load, 0.5, es, 10, el._GU, el._GW)
    hertz = hertz_ellipse(load, 1 / R_WHEEL, 1 / lateral_radius, E, NU).approach
    tol = 2e-3 if lateral_radius == R_WHEEL else 2e-2
    assert delta == pytest.approx(hertz, rel=tol)


def test_kp_penetration_at_epsilon_055_close_to_hertz():
    """The model's ε = 0.55 gives an approach within 4 % of Hertz's on these quadratic gaps."""
    es = effective_modulus(E, NU)
    for rad in (0.1, 0.46, 5.0):
        s, g, F = _quadratic_gap(rad)
        km = int(np.argmin(g))
        delta = el.kp_penetration(g, km, F, s[0], DS, R_WHEEL, 7e4, el.EPSILON, es, 10, el._GU, el._GW)
        assert delta == pytest.approx(hertz_ellipse(7e4, 1 / R_WHEEL, 1 / rad, E, NU).approach, rel=0.04)


@pytest.mark.parametrize("y1,y2", [(0.5e-3, 0.7e-3), (-0.1e-3, 0.1e-3), (-2e-3, -1.8e-3)])
def test_strip_integral_against_quadrature(y1, y2):
    """Adaptive quadrature in x of the y integral's closed form (the log singularity at x = 0, when the
    strip holds y = 0, given to quad as a break point) against the kernel's Gauss rule."""
    xf = 4e-3

    def f(x):
        ax = max(abs(x), 1e-300)
        return np.sqrt(max(xf * xf - x * x, 0.0)) * (np.arcsinh(y2 / ax) - np.arcsinh(y1 / ax))

    ref, _ = integrate.quad(f, -xf, xf, points=[0.0], epsabs=1e-16, epsrel=1e-10, limit=200)
    got = el.strip_kernel_integral(xf, y1, y2, el._GU, el._GW)
    assert got == pytest.approx(ref, rel=5e-3)


@pytest.fixture(scope="module")
def elastic_pairs(pairs, repo_root):
    from bogiesim.config import load_config
    from bogiesim.vehicle.params import VehicleParams

    vp = VehicleParams.from_config(load_config(repo_root / "config" / "config.yaml")["vehicle"])
    out = {}
    for name in ("NW-SR", "WW-SR"):
        wheel, rail, track, rigid = pairs[name]
        out[name] = (rigid, *el.elastic_contact_table(wheel, rail, track, wheel_load=vp.static_wheel_load,
                                                      E=vp.E, nu=vp.nu, rigid=rigid))  # fmt: skip
    return out


def test_centre_jump_of_s1002cn_on_chn60_is_smoothed(elastic_pairs):
    """NW-SR: the rigid Δr steps by more than 0.3 mm within one 0.05 mm shift next to the centre; the
    elastic one changes by less than 0.05 mm per shift over the tread range (|y| ≤ 4 mm; near 5 mm both
    jump where the flange root comes in), and its EN 15302 conicity at 3 mm stays within 5 % of the rigid
    one."""
    rigid, elastic, pen = elastic_pairs["NW-SR"]
    tread = np.abs(rigid.y) <= 4e-3
    assert np.max(np.abs(np.diff(rigid.delta_r[tread]))) > 3e-4
    assert np.max(np.abs(np.diff(elastic.delta_r[tread]))) < 5e-5
    lam_r, lam_e = equivalent_conicity(rigid, 0.003), equivalent_conicity(elastic, 0.003)
    assert lam_e == pytest.approx(lam_r, rel=0.05)
    # penetrations of a 65 kN wheel: tens of micrometres
    assert np.all((pen[:, tread] > 2e-5) & (pen[:, tread] < 2e-4))


def test_hertzian_regions_keep_the_rigid_point(elastic_pairs):
    """WW-SR away from the centre: single Hertzian contacts; the equivalent point sits within 0.5 mm of the
    rigid one and keeps about its curvature sum (B = max(local, region) takes the local one); the centred
    wheelset keeps its two-point contact."""
    rigid, elastic, _ = elastic_pairs["WW-SR"]
    sel = (np.abs(rigid.y) >= 1e-3) & (np.abs(rigid.y) <= 3e-3)
    assert np.max(np.abs(elastic.s_wheel_left[sel] - rigid.s_wheel_left[sel])) < 5e-4
    assert np.max(np.abs(elastic.delta_left[sel] - rigid.delta_left[sel])) < 5e-3
    b_r = rigid.kw_left[sel] + rigid.kr_left[sel]
    b_e = elastic.kw_left[sel] + elastic.kr_left[sel]
    assert np.allclose(b_e, b_r, rtol=0.06)  # the local sum, at a centroid a few hundredths of a mm away
    i0 = int(np.argmin(np.abs(rigid.y)))
    assert elastic.n_contacts_left[i0] == rigid.n_contacts_left[i0] == 2


def test_config_selects_the_contact_model(repo_root):
    from bogiesim.config import load_config
    from bogiesim.contact.elastic import ElasticContact
    from bogiesim.errors import ConfigError
    from bogiesim.scenarios import pair_from_config

    cfg = load_config(repo_root / "config" / "config.yaml")
    assert pair_from_config(cfg, "NW-SR").elastic is None  # the default: rigid
    cfg["contact_table"]["model"] = "elastic"
    pp = pair_from_config(cfg, "NW-SR")
    assert isinstance(pp.elastic, ElasticContact) and pp.elastic.epsilon == 0.55
    assert 6e4 < pp.elastic.wheel_load < 7e4
    cfg["contact_table"]["model"] = "soft"
    with pytest.raises(ConfigError, match="contact_table.model"):
        pair_from_config(cfg, "NW-SR")


def test_bad_input_names_the_value(pairs):
    from bogiesim.errors import GeometryError

    wheel, rail, track, rigid = pairs["NW-SR"]
    with pytest.raises(GeometryError, match="wheel_load"):
        el.elastic_contact_table(wheel, rail, track, wheel_load=-1.0, rigid=rigid)
    with pytest.raises(GeometryError, match="epsilon"):
        el.elastic_contact_table(wheel, rail, track, wheel_load=6.5e4, epsilon=2.0, rigid=rigid)
