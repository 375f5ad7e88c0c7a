"""Smoothing of the wear depth and the wheel profile update (bogiesim.wear.update): volume conservation,
the removal along the normal, the checks naming their values, and a contact table built from the result."""

import numpy as np
import pytest

from bogiesim.errors import ConfigError, ProfileError
from bogiesim.profiles import flange_thickness, load_profile
from bogiesim.wear import apply_wear, smooth_depth
from bogiesim.wear.update import check_flange

GRID = np.arange(-0.060, 0.050 + 1e-9, 1e-4)


@pytest.fixture(scope="module")
def wheel():
    return load_profile("S1002CN")


def test_smoothing_conserves_volume_and_spreads():
    rng = np.random.default_rng(3)
    d = np.zeros(GRID.size)
    d[500:530] = 1e-4  # a 3 mm band
    d[:4] = 5e-5  # mass right at the ends: reflected back, not lost
    d[-3:] = 2e-5
    d += 1e-6 * rng.random(GRID.size)
    for w in (0.5e-3, 2e-3, 10e-3):
        sm = smooth_depth(GRID, d, w)
        assert sm.sum() == pytest.approx(d.sum(), rel=1e-13)
        assert np.all(sm >= 0)
    sm = smooth_depth(GRID, d, 2e-3)  # 21 points
    assert sm.max() < d.max()
    # box filter: interior value is the window mean
    assert sm[515] == pytest.approx(d[505:526].mean(), rel=1e-12)
    # constants stay constant (the reflection at the ends)
    assert np.allclose(smooth_depth(GRID, np.full(GRID.size, 3e-5), 4e-3), 3e-5, rtol=1e-12, atol=0)
    # 2-D input: along the last axis
    two = smooth_depth(GRID, np.vstack([d, 2 * d]), 2e-3)
    assert np.allclose(two[1], 2 * sm, rtol=1e-12, atol=0)
    # a window below three grid steps leaves the depth as it is
    assert np.array_equal(smooth_depth(GRID, d, 1e-4), d)
    with pytest.raises(ConfigError, match="uniform"):
        smooth_depth(np.r_[GRID[:10], GRID[10:] + 1e-5], d, 1e-3)


def test_three_pass_smoothing_keeps_the_variance_and_has_no_step():
    """passes = 3: three boxes of window / sqrt(3): the volume and (to the grid's rounding of each box) the
    variance of one box of the window, but a spike becomes a bell without vertical edges: its largest
    jump between neighbouring points is a fraction of the single box's (whose edges jump by the whole
    height)."""
    d = np.zeros(GRID.size)
    d[500] = 1e-4  # one narrow deposit
    one = smooth_depth(GRID, d, 2e-3)
    three = smooth_depth(GRID, d, 2e-3, passes=3)
    assert three.sum() == pytest.approx(d.sum(), rel=1e-13)
    x = GRID - GRID[500]

    def var(a):
        return float(np.sum(a * x**2) / np.sum(a))

    assert var(three) == pytest.approx(var(one), rel=0.25)
    assert np.max(np.abs(np.diff(one))) == pytest.approx(one.max(), rel=1e-12)  # the box's vertical edges
    assert np.max(np.abs(np.diff(three))) < 0.25 * three.max()
    with pytest.raises(ConfigError, match="passes"):
        smooth_depth(GRID, d, 2e-3, passes=0)


def test_apply_wear_removes_the_depth(wheel):
    d = 0.5e-3 * np.exp(-0.5 * (GRID / 0.01) ** 2)
    worn = apply_wear(wheel, GRID, d, max_step_depth_m=1e-3)
    assert worn.kind == "wheel" and worn.name == wheel.name
    # on the tread (slope ~ 1/40) the radial drop is the depth to second order in the slope
    s = np.linspace(-0.02, 0.02, 81)
    drop = wheel(s) - worn(s)
    assert np.allclose(drop, np.interp(s, GRID, d), rtol=3e-3, atol=1e-7)
    # the removed volume (per unit circumference) is the depth's integral
    ss = np.linspace(-0.05, 0.04, 20001)
    assert np.trapezoid(wheel(ss) - worn(ss), ss) == pytest.approx(np.trapezoid(d, GRID), rel=2e-3)
    # zero depth: the same curve
    same = apply_wear(wheel, GRID, np.zeros(GRID.size), 1e-3)
    assert np.allclose(same(ss), wheel(ss), rtol=0, atol=1e-12)


def test_apply_wear_checks_name_the_value(wheel):
    d = 0.5e-3 * np.exp(-0.5 * (GRID / 0.01) ** 2)
    with pytest.raises(ProfileError, match=r"step depth 0\.5 mm .* exceeds max_step_depth = 0\.2 mm"):
        apply_wear(wheel, GRID, d, max_step_depth_m=0.2e-3)
    with pytest.raises(ProfileError, match="< 0"):
        apply_wear(wheel, GRID, -d, max_step_depth_m=1e-3)
    bad = d.copy()
    bad[100] = np.nan
    with pytest.raises(ProfileError, match="not finite"):
        apply_wear(wheel, GRID, bad, max_step_depth_m=1e-3)
    # a deep cut at the flange folds the normal offset: self-intersection
    s_root = -0.0349
    deep = 0.02 * np.exp(-0.5 * ((GRID - s_root) / 0.003) ** 2)
    with pytest.raises(ProfileError, match="self-intersects"):
        apply_wear(wheel, GRID, deep, max_step_depth_m=0.05)
    # flange thickness below the configured minimum (wear on the flange face thins it)
    face = np.where(GRID < -0.02, 1e-3, 0.0)
    sd_new = flange_thickness(apply_wear(wheel, GRID, smooth_depth(GRID, face, 3e-3), 2e-3))
    assert sd_new < flange_thickness(wheel)
    with pytest.raises(ProfileError, match="flange thickness Sd = .* < the allowed minimum"):
        apply_wear(
            wheel, GRID, smooth_depth(GRID, face, 3e-3), 2e-3, min_flange_thickness_m=sd_new * 1e-3 + 1e-4
        )
    with pytest.raises(ConfigError, match="shape"):
        apply_wear(wheel, GRID, d[:-1], 1e-3)


def test_flange_loss_is_reported(wheel):
    z0 = float(wheel(0.0))
    cut = wheel.with_points(wheel.s, np.minimum(wheel.z, z0 + 0.005), name="cut")
    with pytest.raises(ProfileError, match="lost its flange: flange height 5.0"):
        check_flange(cut)
    check_flange(wheel)


def test_contact_table_from_the_worn_profile(wheel):
    from bogiesim.contact.geometry import TrackGeometry, build_contact_table

    d = smooth_depth(GRID, np.where(np.abs(GRID + 0.003) < 0.008, 0.3e-3, 0.0), 2e-3)
    worn = apply_wear(wheel, GRID, d, 1e-3)
    rail = load_profile("CHN60")
    kw = dict(y_max=0.002, dy=1e-3, ds_wheel=1e-4, dh_rail=2e-5)  # a tiny, coarse table
    new = build_contact_table(wheel, rail, TrackGeometry(), **kw)
    tab = build_contact_table(worn, rail, TrackGeometry(), **kw)
    assert np.all(np.isfinite(tab.r_left)) and np.all(np.isfinite(tab.delta_left))
    # the worn (hollow) tread rolls on a smaller radius at the centred position
    i = int(np.argmin(np.abs(tab.y)))
    assert tab.r_left[i] < new.r_left[i] - 0.2e-3
