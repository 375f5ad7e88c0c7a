"""Elastic contact table: the rigid contact geometry smoothed over the virtual interpenetration region of
Kik and Piotrowski (docs/physics.md §2.5).

A rigid contact search (bogiesim.contact.geometry) puts each contact at the minimum of the vertical gap
g(s) between the wheel and the rail. Where the two profiles are nearly conformal, as new S1002CN on
CHN60 at 1:40 over about 15 mm of tread, that minimum jumps by 10 mm or more for a lateral shift of a
fraction of a millimetre, and the rolling radius with it (0.47 mm at y = ±0.25 mm): the rigid table's
Δr(y) has a step at the centre. The real patch is one wide patch over the whole nearly-conformal region,
and its load-weighted rolling radius moves smoothly with y.

The smoothing follows the normal problem of Piotrowski and Kik (2008, Vehicle System Dynamics 46,
27-48), for the table's static wheel load:

- the contact region is where the profiles would interpenetrate at the virtual penetration
  δ0 = ε δ (ε = 0.55, their value): h(s) = δ0 - (g(s) - g_min) > 0, one region per connected run;
- the pressure is semi-elliptic along the rolling direction in each lateral strip, over the half-length
  x_f(s) = sqrt(2 R h(s)) (R the wheel's rolling radius, straight rail), with its maximum proportional to
  x_f, so the load per unit width is proportional to R h(s);
- the penetration δ follows from the normal load by their condition at the point of first contact:
  N = (π E δ / (2 (1 - ν²))) I2 / I1, I2 = ∫∫ sqrt(x_f² - x²) dx dy, I1 = ∫∫ sqrt(x_f² - x²) / sqrt(x² + y²)
  dx dy, y measured from the point of minimum gap (identical materials).

Each region becomes one equivalent contact point of the table: its load-weighted mean rolling radius and
contact angle (the mean longitudinal creepage and the direction of the resultant normal force of the
region), the load-weighted centroid as the contact position (on wheel and rail), the rail's curvature
there, and the wheel's curvature at the centroid, raised where needed so that the Hertz ellipse the
simulator builds from the curvature sums (A = cos δ / r, B = kw + kr) is no wider than the region at the
table's load: B = max(B_local, B_region), B_region the sum whose ellipse has the region's half-width. On a
nearly-conformal region the local sum at any one point is close to zero or negative, and its Hertz
ellipse would be far wider (or undefined) than the region that carries the load; on a Hertzian region
the local sum is kept (the region at ε = 0.55 is a little wider than Hertz's ellipse). The roll and the
axle height are the rigid table's. A second, separate region (flange or a
second tread band) is the table's second point, with the rigid clearance between the two regions' minima
as its gap, as in the rigid table. On a Hertzian (elliptic) gap the region is symmetric about the
minimum and the equivalent point is the rigid one; the normal condition reproduces Hertz's approach
(tests/test_contact_elastic.py).

Approximation: the table is built for one load (the static wheel load); the region's extent depends on
the load only through δ0, which grows as N^(2/3).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from ..errors import GeometryError
from . import _search
from .geometry import (
    DH_RAIL,
    DS_WHEEL,
    ContactTable,
    TrackGeometry,
    _rail_envelope,
    _wheel_arrays,
    build_contact_table,
)
from .hertz import hertz_nb

EPSILON = 0.55  # Piotrowski & Kik (2008): virtual penetration δ0 = ε δ
STRIP_STRIDE = 10  # wheel points per strip in the normal problem (DS_WHEEL * 10 = 0.2 mm)
_NQ = 16  # Gauss-Legendre nodes of the strip integral


def _gauss(n):
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (x + 1.0), 0.5 * w  # on (0, 1)


_GU, _GW = _gauss(_NQ)


@njit(cache=True)
def strip_kernel_integral(xf, y1, y2, gu, gw):
    """∫_{y1}^{y2} ∫_{-xf}^{xf} sqrt(xf² - x²) / sqrt(x² + y²) dx dy (m²): the y integral in closed form
    (asinh), the x integral over x = xf sin θ with θ = (π/2) u² (which removes the log singularity at
    x = 0 when the strip contains y = 0), Gauss-Legendre in u."""
    if xf <= 0.0 or y2 <= y1:
        return 0.0
    s = 0.0
    for q in range(gu.shape[0]):
        u = gu[q]
        th = 0.5 * math.pi * u * u
        st = math.sin(th)
        ct = math.cos(th)
        if st <= 0.0:
            continue
        xa = xf * st
        s += gw[q] * ct * ct * (math.asinh(y2 / xa) - math.asinh(y1 / xa)) * math.pi * u
    return 2.0 * xf * xf * s


@njit(cache=True)
def _region(g, km, level):
    """Index bounds [lo, hi] of the connected run around km where g - g[km] < level."""
    n = g.shape[0]
    g0 = g[km]
    lo = km
    while lo > 0 and g[lo - 1] - g0 < level:
        lo -= 1
    hi = km
    while hi < n - 1 and g[hi + 1] - g0 < level:
        hi += 1
    return lo, hi


@njit(cache=True)
def kp_normal_load(g, km, F, s0, ds, r0, delta, eps, estar, stride, gu, gw):
    """Normal load (N) of the Kik-Piotrowski region of the gap ``g`` (m, over the wheel points) around its
    minimum ``km`` at penetration ``delta`` (m): (π E δ / (2 (1 - ν²))) I2 / I1 with E / (1 - ν²) = 2 E*
    (identical materials; module docstring); strips of ``stride`` wheel points."""
    d0 = eps * delta
    lo, hi = _region(g, km, d0)
    g0 = g[km]
    yc = s0 + km * ds
    w = stride * ds
    i1 = 0.0
    i2 = 0.0
    k = km - stride * ((km - lo) // stride)
    while k <= hi:
        h = d0 - (g[k] - g0)
        if h > 0.0:
            R = r0 + F[k]
            xf = math.sqrt(2.0 * R * h)
            y = s0 + k * ds - yc
            i2 += 0.5 * math.pi * xf * xf * w
            i1 += strip_kernel_integral(xf, y - 0.5 * w, y + 0.5 * w, gu, gw)
        k += stride
    if i1 <= 0.0:
        return 0.0
    return math.pi * estar * delta * i2 / i1


@njit(cache=True)
def kp_penetration(g, km, F, s0, ds, r0, load, eps, estar, stride, gu, gw):
    """Penetration δ (m) at which the Kik-Piotrowski region around ``km`` carries ``load`` (N): fixed point
    δ <- δ (load / N(δ))^(2/3) (N grows about as δ^(3/2)), then bisection if it does not settle."""
    delta = 5e-5
    for _ in range(60):
        n = kp_normal_load(g, km, F, s0, ds, r0, delta, eps, estar, stride, gu, gw)
        if n <= 0.0:
            delta *= 2.0
            continue
        nxt = delta * (load / n) ** (2.0 / 3.0)
        if abs(nxt - delta) < 1e-6 * delta:
            return nxt
        delta = nxt
    lo = 1e-8
    hi = 5e-3
    for _ in range(80):
        mid = math.sqrt(lo * hi)
        if kp_normal_load(g, km, F, s0, ds, r0, mid, eps, estar, stride, gu, gw) < load:
            lo = mid
        else:
            hi = mid
    return math.sqrt(lo * hi)


@njit(cache=True)
def _point_at(F, F1, F2, s0, ds, L, r0, eta0, hr, S, K, u, a, kf):
    """(s_wheel, s_rail, kw, kr) of the wheel point at fractional index kf and the rail point under it."""
    k = int(math.floor(kf))
    k = min(max(k, 0), F.shape[0] - 2)
    t = kf - k
    f = F[k] + t * (F[k + 1] - F[k])
    f1 = F1[k] + t * (F1[k + 1] - F1[k])
    f2 = F2[k] + t * (F2[k + 1] - F2[k])
    s = s0 + kf * ds
    ca = math.cos(a)
    sa = math.sin(a)
    ew = L + s
    zw = -(r0 + f)
    x = (u + ca * ew - sa * zw - eta0) / hr
    i = int(math.floor(x))
    i = min(max(i, 0), S.shape[0] - 2)
    tt = x - i
    srail = S[i] + tt * (S[i + 1] - S[i])
    krail = K[i] + tt * (K[i + 1] - K[i])
    kw = -f2 / (1.0 + f1 * f1) ** 1.5
    return s, srail, kw, krail


@njit(cache=True)
def _equivalent(g, lo, hi, level, F, F1, a, r0):
    """Load-weighted means over the region [lo, hi] (weights (r0 + F) (level - g + g_min)):
    (rolling radius, contact angle, fractional index of the centroid)."""
    g0 = np.inf
    for k in range(lo, hi + 1):
        g0 = min(g0, g[k])
    sw = 0.0
    sr = 0.0
    sd = 0.0
    sk = 0.0
    for k in range(lo, hi + 1):
        h = level - (g[k] - g0)
        if h <= 0.0:
            continue
        R = r0 + F[k]
        w = R * h
        sw += w
        sr += w * R
        sd += w * (math.atan(-F1[k]) + a)
        sk += w * k
    return sr / sw, sd / sw, sk / sw


@njit(cache=True)
def equivalent_curvature(fn, A, b_target, estar):
    """Lateral curvature sum B (1/m) whose Hertz ellipse at load fn (N) with the rolling-direction sum A
    (1/m) has the lateral semi-axis b_target (m); bisection in log B (b falls as B grows)."""
    lo = 1e-3
    hi = 1e4
    for _ in range(70):
        mid = math.sqrt(lo * hi)
        b = hertz_nb(fn, A, mid, estar)[1]
        if b > b_target:
            lo = mid
        else:
            hi = mid
    return math.sqrt(lo * hi)


@njit(cache=True)
def elastic_side(F, F1, F2, s0, ds, L, r0, eta0, hr, Z, S, K, u, a, g, load, eps, estar, tol, out, col, row0,
                 stride, gu, gw):  # fmt: skip
    """Fill the rigid table's SIDE_ROWS of one side at column ``col`` with the equivalent points of the
    Kik-Piotrowski regions (module docstring); ``g`` the gap over the wheel points at the table's roll
    (bogiesim.contact._search._gap_scan). Returns the main region's penetration δ (m)."""
    km, st = _search._main_min(g)
    d_c = math.atan(-F1[km]) + a
    fn = load / max(math.cos(d_c), 0.1)  # the normal load of the vertical wheel load at the first contact
    delta = kp_penetration(g, km, F, s0, ds, r0, fn, eps, estar, stride, gu, gw)
    d0 = eps * delta
    lo, hi = _region(g, km, d0)
    # the lowest other local minimum outside the main region, separated from it by a bump (as the rigid
    # search's PROMINENCE)
    n = g.shape[0]
    best = -1
    bestg = np.inf
    for k in range(1, n - 1):
        gk = g[k]
        if lo - 1 <= k <= hi + 1 or gk == np.inf or gk >= bestg or g[k - 1] == np.inf or g[k + 1] == np.inf:
            continue
        if gk <= g[k - 1] and gk < g[k + 1]:
            best = k
            bestg = gk
    regions = np.empty((2, 2), np.int64)
    regions[0, 0] = lo
    regions[0, 1] = hi
    if best >= 0:
        lo2, hi2 = _region(g, best, d0)
        if best > hi:
            lo2 = max(lo2, hi + 1)
        else:
            hi2 = min(hi2, lo - 1)
        regions[1, 0] = lo2
        regions[1, 1] = hi2
    else:
        regions[1, 0] = lo
        regions[1, 1] = hi
    for p in range(2):
        r, d, kf = _equivalent(g, regions[p, 0], regions[p, 1], d0, F, F1, a, r0)
        s, srail, kw, krail = _point_at(F, F1, F2, s0, ds, L, r0, eta0, hr, S, K, u, a, kf)
        half = 0.5 * (regions[p, 1] - regions[p, 0] + 1) * ds * math.cos(d)
        if half > 0.0:
            kw = max(kw + krail, equivalent_curvature(fn, math.cos(d) / r, half, estar)) - krail
        base = row0 + 7 * p
        _search.write_point(out, base, col, r, d, s, srail, kw, krail)
        if p == 1:
            if best >= 0:
                gap2 = max(bestg - g[km], 0.0) * math.cos(d)
                out[base + 6, col] = gap2
                out[row0 + 6, col] = 2.0 if gap2 <= tol else 1.0
            else:
                out[base + 6, col] = 1.0
                out[row0 + 6, col] = 1.0
    return delta


@njit(cache=True)
def _elastic_sweep(ys, roll, FL, F1L, F2L, s0L, r0L, FR, F1R, F2R, s0R, r0R, ds, L, eta0, hr, Z, S, K, load,
                   eps, estar, tol, out, pen, stride, gu, gw):  # fmt: skip
    gL = np.empty(FL.shape[0])
    gR = np.empty(FR.shape[0])
    for j in range(ys.shape[0]):
        y = ys[j]
        a = roll[j]
        _search._gap_scan(FL, s0L, ds, L, r0L, eta0, hr, Z, y, a, gL)
        _search._gap_scan(FR, s0R, ds, L, r0R, eta0, hr, Z, -y, -a, gR)
        pen[0, j] = elastic_side(FL, F1L, F2L, s0L, ds, L, r0L, eta0, hr, Z, S, K, y, a, gL, load, eps,
                                 estar, tol, out, j, 0, stride, gu, gw)  # fmt: skip
        pen[1, j] = elastic_side(FR, F1R, F2R, s0R, ds, L, r0R, eta0, hr, Z, S, K, -y, -a, gR, load, eps,
                                 estar, tol, out, j, 7 * 2, stride, gu, gw)  # fmt: skip


def elastic_contact_table(
    wheel,
    rail,
    track: TrackGeometry | None = None,
    *,
    wheel_load: float,
    E: float = 2.1e11,
    nu: float = 0.28,
    epsilon: float = EPSILON,
    rigid: ContactTable | None = None,
    **rigid_kw,
) -> tuple[ContactTable, np.ndarray]:
    """The contact table of ``wheel`` on ``rail`` smoothed over the Kik-Piotrowski regions at the vertical
    wheel load ``wheel_load`` (N; module docstring), and the main regions' penetration δ [2 sides, n_y] (m).

    ``rigid``: the rigid table of the same pair and grid (built here with ``rigid_kw`` when not given: its
    roll and axle height are used, and its construction checks the pair); E, nu the elastic constants
    (identical materials), epsilon the virtual-penetration ratio."""
    from .hertz import effective_modulus

    track = track or TrackGeometry()
    if not (math.isfinite(wheel_load) and 1e3 <= wheel_load <= 5e5):
        raise GeometryError(f"elastic contact table: wheel_load = {wheel_load!r} N is outside [1e3, 5e5] N")
    if not (0.3 <= epsilon <= 1.0):
        raise GeometryError(f"elastic contact table: epsilon = {epsilon!r} is outside [0.3, 1.0]")
    if rigid is None:
        rigid = build_contact_table(wheel, rail, track, **rigid_kw)
    right = wheel if not rigid_kw.get("right_wheel") else rigid_kw["right_wheel"]
    eta0, Z, S, K = _rail_envelope(rail, track, DH_RAIL)
    s0L, FL, F1L, F2L = _wheel_arrays(wheel, DS_WHEEL)
    s0R, FR, F1R, F2R = _wheel_arrays(right, DS_WHEEL)
    n = rigid.y.size
    out = np.zeros((2 * _search.N_SIDE, n))
    pen = np.zeros((2, n))
    _elastic_sweep(
        np.ascontiguousarray(rigid.y), np.ascontiguousarray(rigid.roll), FL, F1L, F2L, s0L, rigid.r0_left,
        FR, F1R, F2R, s0R, rigid.r0_right, DS_WHEEL, track.rolling_circle_half_spacing, eta0, DH_RAIL, Z, S,
        K, float(wheel_load), float(epsilon), effective_modulus(E, nu), float(rigid.two_point_tol), out, pen,
        STRIP_STRIDE, _GU, _GW,
    )  # fmt: skip
    names = [f"{q}_{side}" for side in ("left", "right") for q in _search.SIDE_ROWS]
    rows = {name: out[i].copy() for i, name in enumerate(names)}
    fields = {k: v for k, v in rigid.__dict__.items() if k not in rows}
    return ContactTable(**{**fields, **rows}), pen


@dataclass(frozen=True)
class ElasticContact:
    """The elastic contact model's settings (SI): vertical static wheel load (N), Young's modulus (Pa),
    Poisson ratio, virtual-penetration ratio ε; :meth:`table` smooths a rigid table with them."""

    wheel_load: float
    E: float = 2.1e11
    nu: float = 0.28
    epsilon: float = EPSILON

    def table(self, wheel, rail, track, rigid: ContactTable) -> ContactTable:
        return elastic_contact_table(
            wheel, rail, track, wheel_load=self.wheel_load, E=self.E, nu=self.nu, epsilon=self.epsilon,
            rigid=rigid,
        )[0]  # fmt: skip
