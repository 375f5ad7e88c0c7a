"""numba kernels of the rigid wheel/rail contact search (see :mod:`bogiesim.contact.geometry`).

Each side is handled in its own mirrored "side frame": η lateral, positive toward that side's field side,
ζ up. In it the left side sees the wheelset shift u = +y and roll a = +φ, the right side u = -y, a = -φ.
A wheel point of profile coordinate s sits at (η_ws, ζ_ws) = (L + s, -(r0 + F(s))) in the wheelset frame
(L = distance from the wheelset centre to the nominal rolling circle) and at

    η = u + cos a η_ws - sin a ζ_ws,   ζ = z_w + sin a η_ws + cos a ζ_ws

on the track. The rail is its visible upper envelope ζ_r(η) tabulated on a uniform grid (step hr).
The rigid contact is the minimum of the vertical gap g(s) = ζ(s) - ζ_r(η(s)) over the wheel points
(the first touch of a body lowered vertically; the tangents are parallel there), refined by a quadratic
through the discrete minimum and its neighbours.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

# output rows of the kernel, per side appended with _left / _right (order fixed here)
SIDE_ROWS = (
    "r",
    "delta",
    "s_wheel",
    "s_rail",
    "kw",
    "kr",
    "n_contacts",
    "r2",
    "delta2",
    "s_wheel2",
    "s_rail2",
    "kw2",
    "kr2",
    "gap2",
)
N_SIDE = len(SIDE_ROWS)
# kernel status codes
OK = 0
NO_OVERLAP = 1
EDGE = 2
NO_CONVERGENCE = 3

PROMINENCE = 1e-6  # m: a second local minimum must be separated from the main one by a bump this high
STRIDE = 10  # coarse scan stride (wheel points) during the roll iteration


@njit(cache=True)
def envelope(eta_d, zeta_d, s_d, k_d, eta0, hr, m, Z, S, K):
    """Rasterise the dense canted rail polyline (eta_d, zeta_d) onto the uniform grid eta0 + i*hr keeping
    the highest point (the surface a wheel lowered from above can touch); S, K carry rail s and curvature."""
    for i in range(m):
        Z[i] = -np.inf
    for j in range(eta_d.shape[0] - 1):
        e1 = eta_d[j]
        e2 = eta_d[j + 1]
        lo = min(e1, e2)
        hi = max(e1, e2)
        i0 = int(math.ceil((lo - eta0) / hr - 1e-9))
        i1 = int(math.floor((hi - eta0) / hr + 1e-9))
        if i0 < 0:
            i0 = 0
        if i1 > m - 1:
            i1 = m - 1
        for i in range(i0, i1 + 1):
            e = eta0 + i * hr
            t = 0.0 if hi == lo else (e - e1) / (e2 - e1)
            t = min(max(t, 0.0), 1.0)
            z = zeta_d[j] + t * (zeta_d[j + 1] - zeta_d[j])
            if z > Z[i]:
                Z[i] = z
                S[i] = s_d[j] + t * (s_d[j + 1] - s_d[j])
                K[i] = k_d[j] + t * (k_d[j + 1] - k_d[j])


@njit(cache=True)
def _window(F, s0, ds, L, r0, eta0, hr, m, u, ca, sa):
    """Index range of the wheel points that can lie over the rail grid (η(s) is monotone up to the
    bounded term sin(a) (r0 + F))."""
    n = F.shape[0]
    t1 = sa * (r0 + F.min())
    t2 = sa * (r0 + F.max())
    s_lo = (eta0 - u - max(t1, t2)) / ca - L
    s_hi = (eta0 + (m - 1) * hr - u - min(t1, t2)) / ca - L
    k_lo = max(int(math.floor((s_lo - s0) / ds)) - 2, 0)
    k_hi = min(int(math.ceil((s_hi - s0) / ds)) + 2, n - 1)
    return k_lo, k_hi


@njit(cache=True)
def _gap_at(F, s0, ds, L, r0, eta0, hr, Z, u, ca, sa, k):
    """Vertical gap (z_w = 0) at wheel point k; +inf where no rail lies below."""
    m = Z.shape[0]
    ew = L + s0 + k * ds
    zw = -(r0 + F[k])
    x = (u + ca * ew - sa * zw - eta0) / hr
    i = int(math.floor(x))
    if i < 0 or i >= m - 1:
        return np.inf
    t = x - i
    return sa * ew + ca * zw - (Z[i] * (1.0 - t) + Z[i + 1] * t)


@njit(cache=True)
def _gap_scan(F, s0, ds, L, r0, eta0, hr, Z, u, a, g):
    """Vertical gap g[k] (z_w = 0) at every wheel point; +inf where no rail lies below."""
    ca = math.cos(a)
    sa = math.sin(a)
    n = F.shape[0]
    k_lo, k_hi = _window(F, s0, ds, L, r0, eta0, hr, Z.shape[0], u, ca, sa)
    for k in range(0, min(k_lo, n)):
        g[k] = np.inf
    for k in range(max(k_hi + 1, 0), n):
        g[k] = np.inf
    for k in range(k_lo, k_hi + 1):
        g[k] = _gap_at(F, s0, ds, L, r0, eta0, hr, Z, u, ca, sa, k)


@njit(cache=True)
def _refine(g, k):
    """Quadratic through g[k-1], g[k], g[k+1]: (offset in steps, minimum value)."""
    gm = g[k - 1]
    gp = g[k + 1]
    den = gm - 2.0 * g[k] + gp
    if den <= 0.0:
        return 0.0, g[k]
    t = 0.5 * (gm - gp) / den
    t = min(max(t, -1.0), 1.0)
    return t, g[k] - 0.25 * (gm - gp) * t


@njit(cache=True)
def _hermite(F, F1, ds, k, t):
    """Cubic Hermite value of F at k + t (t in [-1, 1]) from values and slopes."""
    if t < 0.0:
        k -= 1
        t += 1.0
    if k < 0:
        k = 0
        t = 0.0
    if k >= F.shape[0] - 1:
        k = F.shape[0] - 2
        t = 1.0
    t2 = t * t
    t3 = t2 * t
    return (
        (2 * t3 - 3 * t2 + 1) * F[k]
        + (t3 - 2 * t2 + t) * ds * F1[k]
        + (-2 * t3 + 3 * t2) * F[k + 1]
        + (t3 - t2) * ds * F1[k + 1]
    )


@njit(cache=True)
def _lerp(A, k, t):
    if t < 0.0:
        k -= 1
        t += 1.0
    if k < 0:
        return A[0]
    if k >= A.shape[0] - 1:
        return A[A.shape[0] - 1]
    return A[k] + t * (A[k + 1] - A[k])


@njit(cache=True)
def _main_min(g):
    """(index of the global minimum of the finite gaps, status)."""
    n = g.shape[0]
    km = -1
    gmin = np.inf
    for k in range(n):
        if g[k] < gmin:
            gmin = g[k]
            km = k
    if km < 0:
        return -1, NO_OVERLAP
    if km == 0 or km == n - 1 or g[km - 1] == np.inf or g[km + 1] == np.inf:
        return km, EDGE
    return km, OK


@njit(cache=True)
def _refined_gap(F, F1, s0, ds, L, r0, eta0, hr, Z, u, a, g, km):
    """Quadratic-refined gap at the discrete minimum km and its roll derivative (envelope theorem)."""
    t, gm = _refine(g, km)
    ew = L + s0 + (km + t) * ds
    zw = -(r0 + _hermite(F, F1, ds, km, t))
    ca = math.cos(a)
    sa = math.sin(a)
    eta = u + ca * ew - sa * zw
    i = int(math.floor((eta - eta0) / hr))
    i = min(max(i, 0), Z.shape[0] - 2)
    slope = (Z[i + 1] - Z[i]) / hr
    dz = ca * ew - sa * zw
    deta = -sa * ew - ca * zw
    return gm, dz - slope * deta


@njit(cache=True)
def _side_gap(F, F1, s0, ds, L, r0, eta0, hr, Z, u, a, g):
    """Refined minimum gap of one side over all wheel points (fills g) and its derivative with respect to
    the roll a. Returns (gap, dgap/da, status, k)."""
    _gap_scan(F, s0, ds, L, r0, eta0, hr, Z, u, a, g)
    km, st = _main_min(g)
    if st != OK:
        return np.inf, 0.0, st, km
    gm, dg = _refined_gap(F, F1, s0, ds, L, r0, eta0, hr, Z, u, a, g, km)
    return gm, dg, OK, km


@njit(cache=True)
def _side_gap_fast(F, F1, s0, ds, L, r0, eta0, hr, Z, u, a, g, stride):
    """As :func:`_side_gap`, but scanning every ``stride``-th wheel point and the full resolution only
    around the coarse local minima (only g near the returned minimum is valid). The caller confirms the
    converged result with a full scan."""
    ca = math.cos(a)
    sa = math.sin(a)
    n = F.shape[0]
    k_lo, k_hi = _window(F, s0, ds, L, r0, eta0, hr, Z.shape[0], u, ca, sa)
    nc = (k_hi - k_lo) // stride + 1
    if nc < 3:
        return np.inf, 0.0, EDGE, -1
    gc = np.empty(nc)
    for i in range(nc):
        gc[i] = _gap_at(F, s0, ds, L, r0, eta0, hr, Z, u, ca, sa, k_lo + i * stride)
    best_k = -1
    best_g = np.inf
    for i in range(nc):
        gi = gc[i]
        if gi == np.inf:
            continue
        if i > 0 and gc[i - 1] < gi:
            continue
        if i < nc - 1 and gc[i + 1] < gi:
            continue
        kc = k_lo + i * stride
        for k in range(max(kc - stride, 0), min(kc + stride, n - 1) + 1):
            gk = _gap_at(F, s0, ds, L, r0, eta0, hr, Z, u, ca, sa, k)
            g[k] = gk
            if gk < best_g:
                best_g = gk
                best_k = k
    if best_k <= 0 or best_k >= n - 1:
        return np.inf, 0.0, EDGE, best_k
    g[best_k - 1] = _gap_at(F, s0, ds, L, r0, eta0, hr, Z, u, ca, sa, best_k - 1)
    g[best_k + 1] = _gap_at(F, s0, ds, L, r0, eta0, hr, Z, u, ca, sa, best_k + 1)
    if g[best_k - 1] == np.inf or g[best_k + 1] == np.inf:
        return np.inf, 0.0, EDGE, best_k
    gm, dg = _refined_gap(F, F1, s0, ds, L, r0, eta0, hr, Z, u, a, g, best_k)
    return gm, dg, OK, best_k


@njit(cache=True)
def write_point(out, base, col, r, delta, s, srail, kw, krail):
    """One contact point's six table rows from ``base`` in column ``col``: rolling radius r, contact angle,
    wheel and rail positions s, s_rail, wheel and rail curvatures (the row order of ContactTable)."""
    out[base + 0, col] = r
    out[base + 1, col] = delta
    out[base + 2, col] = s
    out[base + 3, col] = srail
    out[base + 4, col] = kw
    out[base + 5, col] = krail


@njit(cache=True)
def _side_output(F, F1, F2, s0, ds, L, r0, eta0, hr, Z, S, K, u, a, g, gap_main, out, col, row0, tol):
    """Fill the SIDE_ROWS quantities of one side at column ``col`` from the gap array ``g`` (z_w = 0)."""
    km, st = _main_min(g)
    ca = math.cos(a)
    sa = math.sin(a)
    best = -1
    bestg = np.inf
    n = g.shape[0]
    for k in range(1, n - 1):
        gk = g[k]
        if gk == np.inf or abs(k - km) <= 2 or gk >= bestg or g[k - 1] == np.inf or g[k + 1] == np.inf:
            continue
        if not (gk <= g[k - 1] and gk < g[k + 1]):
            continue
        lo = min(k, km)
        hi = max(k, km)
        peak = -np.inf
        for j in range(lo, hi + 1):
            if g[j] > peak:
                peak = g[j]
        if peak - gk > PROMINENCE:
            best = k
            bestg = gk
    first_gap = 0.0
    for p in range(2):
        if p == 0:
            k = km
        else:
            k = best if best >= 0 else km
        t, gk = _refine(g, k)
        s = s0 + (k + t) * ds
        f = _hermite(F, F1, ds, k, t)
        f1 = _lerp(F1, k, t)
        f2 = _lerp(F2, k, t)
        ew = L + s
        zw = -(r0 + f)
        eta = u + ca * ew - sa * zw
        x = (eta - eta0) / hr
        i = int(math.floor(x))
        i = min(max(i, 0), Z.shape[0] - 2)
        tt = x - i
        srail = S[i] + tt * (S[i + 1] - S[i])
        krail = K[i] + tt * (K[i + 1] - K[i])
        delta = math.atan(-f1) + a
        kw = -f2 / (1.0 + f1 * f1) ** 1.5
        base = row0 + 7 * p
        write_point(out, base, col, r0 + f, delta, s, srail, kw, krail)
        if p == 0:
            first_gap = gk
        else:
            if best >= 0:
                gap2 = max(gk - first_gap, 0.0) * math.cos(delta)
                out[base + 6, col] = gap2
                out[row0 + 6, col] = 2.0 if gap2 <= tol else 1.0
            else:
                out[base + 6, col] = 1.0
                out[row0 + 6, col] = 1.0


@njit(cache=True)
def contact_sweep(
    ys, FL, F1L, F2L, s0L, dsL, r0L, FR, F1R, F2R, s0R, dsR, r0R, L, eta0, hr, Z, S, K, tol, out, extra
):
    """Solve roll and height for every shift ys[j]; fill ``out`` (2*N_SIDE rows: left then right) and
    ``extra`` (rows roll, z_axle). Returns (status, j, side) of the first failure, or (OK, -1, -1)."""
    gL = np.empty(FL.shape[0])
    gR = np.empty(FR.shape[0])
    ny = ys.shape[0]
    # march outward from the centre so that each solve starts from its neighbour's roll
    j0 = int(np.argmin(np.abs(ys)))
    order = np.empty(ny, np.int64)
    order[0] = j0
    c = 1
    for d in range(1, ny):
        if j0 + d < ny:
            order[c] = j0 + d
            c += 1
        if j0 - d >= 0:
            order[c] = j0 - d
            c += 1
    phi_prev = np.zeros(ny)
    for jj in range(ny):
        j = order[jj]
        y = ys[j]
        if jj == 0:
            phi = 0.0
        else:
            nb = j - 1 if j > j0 else j + 1
            phi = phi_prev[nb]
        lo = -0.2
        hi = 0.2
        converged = False
        fast = True
        for _ in range(120):
            if fast:
                gl, dl, stl, kl = _side_gap_fast(FL, F1L, s0L, dsL, L, r0L, eta0, hr, Z, y, phi, gL, STRIDE)
                gr, dr, str_, kr = _side_gap_fast(
                    FR, F1R, s0R, dsR, L, r0R, eta0, hr, Z, -y, -phi, gR, STRIDE
                )
                if stl != OK or str_ != OK:
                    fast = False
                    continue
            else:
                gl, dl, stl, kl = _side_gap(FL, F1L, s0L, dsL, L, r0L, eta0, hr, Z, y, phi, gL)
                if stl != OK:
                    return stl, j, 0
                gr, dr, str_, kr = _side_gap(FR, F1R, s0R, dsR, L, r0R, eta0, hr, Z, -y, -phi, gR)
                if str_ != OK:
                    return str_, j, 1
            h = gl - gr
            dh = dl + dr
            done = abs(h) < 1e-12 or hi - lo < 1e-14
            if done and fast:
                # confirm with the full scans (they also fill gL, gR for the outputs)
                glf, dlf, stl, kl = _side_gap(FL, F1L, s0L, dsL, L, r0L, eta0, hr, Z, y, phi, gL)
                if stl != OK:
                    return stl, j, 0
                grf, drf, str_, kr = _side_gap(FR, F1R, s0R, dsR, L, r0R, eta0, hr, Z, -y, -phi, gR)
                if str_ != OK:
                    return str_, j, 1
                if abs(glf - gl) < 1e-13 and abs(grf - gr) < 1e-13:
                    converged = True
                    break
                fast = False  # a minimum the coarse scan missed: continue at full resolution
                gl, dl, gr, dr = glf, dlf, grf, drf
                h = gl - gr
                dh = dl + dr
                done = abs(h) < 1e-12
            if done:
                converged = True
                break
            if h > 0:
                hi = phi
            else:
                lo = phi
            step = h / dh if dh > 0 else 0.0
            nxt = phi - step
            if not (lo < nxt < hi) or dh <= 0:
                nxt = 0.5 * (lo + hi)
            phi = nxt
        if not converged:
            return NO_CONVERGENCE, j, -1
        phi_prev[j] = phi
        # gL, gR hold the gaps at the converged roll; z_w = -gl brings both to zero
        _side_output(FL, F1L, F2L, s0L, dsL, L, r0L, eta0, hr, Z, S, K, y, phi, gL, gl, out, j, 0, tol)
        _side_output(FR, F1R, F2R, s0R, dsR, L, r0R, eta0, hr, Z, S, K, -y, -phi, gR, gr, out, j, 7 * 2, tol)
        extra[0, j] = phi
        extra[1, j] = -gl
    return OK, -1, -1


@njit(cache=True)
def table_lookup(arr, y0, dy, y, out):
    """Linear interpolation of every row of ``arr`` (n_quantities x n_y, uniform grid y0 + i*dy) at shift
    ``y`` into ``out``. Clamps at the ends and raises nothing: the caller checks |y| <= y_max."""
    n = arr.shape[1]
    x = (y - y0) / dy
    i = int(math.floor(x))
    if i < 0:
        i = 0
    if i > n - 2:
        i = n - 2
    t = x - i
    if t < 0.0:
        t = 0.0
    if t > 1.0:
        t = 1.0
    for q in range(arr.shape[0]):
        out[q] = arr[q, i] + t * (arr[q, i + 1] - arr[q, i])
