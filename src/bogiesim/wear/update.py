"""Smoothing of a wear depth distribution and the update of a wheel profile by it (docs/physics.md §7).

* :func:`smooth_depth`: a moving average (box filter) of full width ``window_m`` on the uniform grid,
  written in scatter form with the weight that would leave the grid reflected back at its ends, so that it
  conserves the integral of the depth (worn volume) exactly. It removes the patch-width ripples that a short
  run leaves; the profile update needs a curvature-smooth worn profile (the contact table's Hertz
  curvatures).
* :func:`apply_wear`: the depth (radial worn depth per horizontal width, as bogiesim.wear.wear_from_run
  gives it) is removed along the profile's normal: the normal depth is t cos theta = t / sqrt(1 + F'^2)
  at a profile slope F', which moves the surface point (s, F) to (s + t F'/(1 + F'^2), F - t/(1 + F'^2));
  the worn curve is resampled at the original points. Its vertical drop is t to first order (so the
  removed volume is the depth's integral), and on a concave part (flange root) with curvature radius below
  the depth the offset curve folds: the worn profile self-intersects, which is reported. Checks, each a
  ProfileError naming the value: negative or non-finite depth, a step deeper than ``max_step_depth_m``, a
  self-intersecting worn curve, a flange lost (its height 10 mm above the rolling circle no longer
  reached, so that the flange thickness Sd is undefined, EN 15313) or thinner than
  ``min_flange_thickness_m`` (22 mm: the UIC 510-2 / EN 15313 lower limit of Sd for standard-gauge wheels).
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ConfigError, ProfileError, check_range
from ..profiles import Profile
from ..profiles.measures import flange_height, flange_thickness

MIN_FLANGE_THICKNESS_M = 0.022
SD_HEIGHT_MM = 10.0


def _uniform_step(grid):
    g = np.asarray(grid, float)
    if g.ndim != 1 or g.size < 2 or not np.all(np.isfinite(g)):
        raise ConfigError("grid_m must be a finite 1-D array of at least 2 points")
    d = np.diff(g)
    ds = float(d.mean())
    if ds <= 0 or np.max(np.abs(d - ds)) > 1e-6 * ds:
        raise ConfigError(
            f"grid_m must be uniform and increasing (steps from {d.min():.6g} to {d.max():.6g} m)"
        )
    return ds


def smooth_depth(grid_m, depth_m, window_m: float, passes: int = 1) -> np.ndarray:
    """Volume-conserving moving average of ``depth_m`` (..., len(grid)) over a full width ``window_m`` (m)
    on the uniform ``grid_m``: a box of 2h + 1 points, h = round(window / (2 ds)), weights 1/(2h + 1),
    the weight falling beyond an end reflected back onto the grid (module docstring). window < 3 ds
    returns a copy. ``passes`` > 1 applies ``passes`` boxes of width window / sqrt(passes) each: the same
    variance as one box of ``window`` (window² / 12), but a smooth kernel (three passes: the quadratic
    B-spline, continuous with a continuous slope), so that a narrow deposit (a flange contact's patch)
    does not become a rectangle with vertical edges."""
    passes = int(passes)
    if passes < 1:
        raise ConfigError(f"smooth_depth: passes = {passes!r} must be >= 1")
    if passes > 1:
        d = np.asarray(depth_m, dtype=float)
        for _ in range(passes):
            d = smooth_depth(grid_m, d, window_m / math.sqrt(passes))
        return d
    ds = _uniform_step(grid_m)
    w = check_range("smooth_depth window_m", window_m, 0.0, None)
    d = np.asarray(depth_m, dtype=float)
    n = np.asarray(grid_m).size
    if d.shape[-1] != n:
        raise ConfigError(f"smooth_depth: depth has {d.shape[-1]} points along its last axis, grid {n}")
    h = int(round(w / (2.0 * ds)))
    h = min(h, n - 1)
    if h < 1:
        return d.copy()
    ker = np.full(2 * h + 1, 1.0 / (2 * h + 1))
    flat = d.reshape(-1, n)
    out = np.empty_like(flat)
    for r in range(flat.shape[0]):
        full = np.convolve(flat[r], ker)  # length n + 2h, index h <-> grid point 0
        o = full[h : h + n].copy()
        o[:h] += full[:h][::-1]
        o[n - h :] += full[h + n :][::-1]
        out[r] = o
    return out.reshape(d.shape)


def apply_wear(
    profile: Profile,
    grid_m,
    depth_m,
    max_step_depth_m: float,
    *,
    min_flange_thickness_m: float = MIN_FLANGE_THICKNESS_M,
    name: str | None = None,
) -> Profile:
    """The wheel ``profile`` worn by ``depth_m`` (m, radial depth per horizontal width on ``grid_m``, the
    profile's coordinate; zero outside the grid), removed along the normal (module docstring). Returns a new
    Profile (same kind and smoothing; points: the profile's own and the grid points between them).
    Raises ProfileError naming the value if the depth is negative or non-finite, its
    maximum exceeds ``max_step_depth_m``, the worn curve self-intersects or the flange is lost."""
    if profile.kind != "wheel":
        raise ProfileError(f"apply_wear: profile {profile.name!r} is a {profile.kind} profile, not a wheel")
    grid = np.asarray(grid_m, dtype=float)
    depth = np.asarray(depth_m, dtype=float)
    if grid.ndim != 1 or depth.shape != grid.shape:
        raise ConfigError(f"apply_wear: depth shape {depth.shape} does not match grid shape {grid.shape}")
    if grid.size < 2 or np.any(np.diff(grid) <= 0):
        raise ConfigError("apply_wear: grid_m must be strictly increasing")
    lim = check_range("apply_wear max_step_depth_m", max_step_depth_m, 0.0, None, lo_open=True)
    bad = ~np.isfinite(depth)
    if bad.any():
        i = int(np.argmax(bad))
        raise ProfileError(f"apply_wear: depth at s = {grid[i] * 1e3:.3f} mm is {depth[i]!r} (not finite)")
    if np.min(depth) < 0.0:
        i = int(np.argmin(depth))
        raise ProfileError(
            f"apply_wear: depth at s = {grid[i] * 1e3:.3f} mm is {depth[i] * 1e3:.4g} mm < 0 "
            "(wear only removes material)"
        )
    dmax = float(np.max(depth))
    if dmax > lim:
        i = int(np.argmax(depth))
        raise ProfileError(
            f"apply_wear: step depth {dmax * 1e3:.4g} mm at s = {grid[i] * 1e3:.3f} mm exceeds "
            f"max_step_depth = {lim * 1e3:.4g} mm"
        )
    s = _worn_points(profile.s, grid)
    z = profile(s)
    f1 = profile(s, 1)
    t = np.interp(s, grid, depth, left=0.0, right=0.0)
    q = 1.0 + f1 * f1
    s_new = s + t * f1 / q
    z_new = z - t / q
    ds = np.diff(s_new)
    if np.any(ds <= 0.0):
        i = int(np.argmax(ds <= 0.0))
        raise ProfileError(
            f"apply_wear: the worn profile self-intersects (folds) at s = {s[i] * 1e3:.3f} mm (depth "
            f"{t[i] * 1e3:.4g} mm there: its normal offset is no longer single-valued in s)"
        )
    z_out = np.interp(s, s_new, z_new)
    worn = profile.with_points(s, z_out, name=name or profile.name)
    check_flange(worn, min_flange_thickness_m)
    return worn


def _worn_points(ps, grid):
    """The worn profile's points: the profile's own, plus the grid points inside its range that are more
    than a quarter grid step from any of them (so a coarse profile gets the depth's resolution, and a zero
    depth returns the same curve)."""
    g = grid[(grid > ps[0]) & (grid < ps[-1])]
    tol = 0.25 * float(np.min(np.diff(grid)))
    j = np.clip(np.searchsorted(ps, g), 1, ps.size - 1)
    gap = np.minimum(np.abs(g - ps[j - 1]), np.abs(ps[j] - g))
    return np.union1d(ps, g[gap > tol])


def check_flange(p: Profile, min_thickness_m: float = MIN_FLANGE_THICKNESS_M):
    """Raise ProfileError unless the wheel profile still has a flange: a tip more than 10 mm above the
    rolling circle (EN 15313's Sd height) and a flange thickness Sd >= ``min_thickness_m``."""
    try:
        sh = flange_height(p)
    except ProfileError as e:
        raise ProfileError(f"profile {p.name!r}: flange height cannot be measured ({e})") from None
    if not (sh > SD_HEIGHT_MM):
        raise ProfileError(
            f"profile {p.name!r} lost its flange: flange height {sh:.3f} mm <= {SD_HEIGHT_MM} mm "
            "(the flange thickness Sd is undefined)"
        )
    sd = flange_thickness(p)
    if not (math.isfinite(sd) and sd >= min_thickness_m * 1e3):
        raise ProfileError(
            f"profile {p.name!r} lost its flange: flange thickness Sd = {sd:.3f} mm < the allowed minimum "
            f"{min_thickness_m * 1e3:.3f} mm"
        )
