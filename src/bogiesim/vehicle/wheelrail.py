"""Wheel-rail forces of one wheelset, njit: table lookup -> normal loads -> load sharing between the two
contact points of each wheel -> Hertz -> creepages -> creep law -> forces in the track frame. The one place
where contact kernels are called.

Kinematics (linear, frames and signs docs/physics.md §0), per contact point with radius r, angle d, lateral
position y_c (left +b0 + s_w, right -(b0 + s_w)), wheelset spin rate omega about its axle:
  absolute yaw rate  Omega = V kappa + psi_dot
  longitudinal creepage  xi  = 1 - r omega / V - y_c Omega / V
  lateral creepage   eta = (y_dot + r phi_dot - V psi) / (V cos d)      (contact plane, +y oriented)
  spin               left (Omega cos d - omega sin d) / V,  right (Omega cos d + omega sin d) / V
(e.g. Iwnicki, *Handbook of Railway Vehicle Dynamics*, 2006, ch. 7; Wickens 2003, ch. 2). Each point's
contact frame (x, t, n) is right-handed with n pointing into the wheel: left t = (0, cos d, sin d),
n = (0, -sin d, cos d); right t = (0, cos d, -sin d), n = (0, sin d, cos d). The creep law returns
(Fx, Fy, Mz) on the wheel in that frame, opposing the creepages.

Free spin (docs/physics.md §4): no traction or braking torque acts on an axle, so its spin follows from
zero net longitudinal creep moment about it, R(omega) = sum_i r_i Fx_i(omega) = 0 over the loaded points.
The spin's own time constant I_y V / sum(r_i^2 k_i) is about 1.5 ms at 300 km/h (k_i = G a b C11, Kalker's
linear longitudinal stiffness), far below every other time scale here, so the spin is quasi-static (the
rolling-radius-difference mechanism of Wickens 2003, ch. 2, and Iwnicki 2006, ch. 7, where the free axle
balances the two wheels' longitudinal creep forces). R is increasing in omega (xi falls as omega rises and
each Fx opposes xi). The solve: start at the root of the linear theory,
omega = V sum r k (1 - y_c Omega / V) / sum r^2 k (exact for a linear law), with k_i from each point's
Hertz ellipse at the creep-free loads; one creep-law evaluation there (the model's only one per point, as
with a fixed spin); then, with the forces scaled to the final normal loads, one Newton step whose slope is
each point's tangent stiffness dFx/dxi estimated from its saturation ratio |F| / |F_lin| (exact for the
saturation law of Shen, Hedrick & Elkins 1983, an estimate for FASTSIM), applied to Fx and the creepages
linearly, which closes sum r_i Fx_i = 0 exactly for
the recorded forces. Against the root of the creep law itself (re-evaluated at the final state), the
solved spin is off by at most 2 % of the largest creepage on the tread and 4 % in flange contact, where
the law saturates most (tests/test_free_spin.py). The evaluation count
is fixed, so the right-hand side stays a smooth function of the state (finite-difference Jacobians and
shooting need that). The same omega enters the spin creepages and the gyroscopic couples (bogiesim.vehicle
.model), and is recorded (channel omega_ws<w>). ``VehicleParams.wheelset_spin = SPIN_FIXED`` keeps the old
omega = V / r0, for comparison only: with it, a wheelset whose mean rolling radius differs from r0 carries
a spurious longitudinal creepage on both wheels.

Two contact points per wheel (point a and b, layout.T_* / T2_*, relabelled from the table's main and second
point by run.table_arrays so that each follows one branch of the profiles). Their normal loads share the
wheel's normal load N = N_a + N_b by an elastic rule of the kind used with multi-point contact lookup
(each point's normal force follows from its own penetration: Pombo & Ambrosio, Multibody System Dynamics
19, 2008, on flange contact in small-radius curves; Shackleton & Iwnicki, Vehicle System Dynamics 46,
2008, the Manchester contact benchmark, on multi-point table codes); the precise rule is ours: the wheel's
normal approach delta is common, each point's approach is reduced by its rigid-table clearance g (0 at the
main point, gap2 at the second), and each point is Hertzian, delta_H = c N^(2/3) with c from
bogiesim.contact.hertz at unit load and the point's own curvatures:
  delta - g_i = c_i N_i^(2/3),   i = a, b,   N_a + N_b = N,   N_i >= 0.
The difference of the two equations is monotone in N_a, so the split has a unique root (safeguarded Newton,
:func:`split_load`); a point whose clearance exceeds the approach carries nothing, and its load rises from
zero as (approach - clearance)^(3/2) when it comes into contact (continuous and C1: no jump when the second
point appears). The two normals differ by d_b - d_a; approaches are compared along each own normal (the
rigid table's normal clearance), a first-order simplification of the lookup methods above.

Normal loads from equilibrium: the wheelset's vertical position and roll follow the rails (contact table
plus track irregularity), so N_left, N_right are the constraint forces that satisfy its vertical and roll
equations m_w (z_dd + g_eff) = sum F_z and I_x phi_dd = sum M_x, with each wheel's force the split-weighted
sum of its two points. The split is computed at the loads of a first creep-free solve and held in the
second; creep forces are evaluated at the split loads, then taken as proportional to N in the final 2x2
solve (exact at full sliding, first-order otherwise), and evaluated again at the final loads by the spin
solve's second evaluation (with the spin held fixed: rescaled to them, the earlier model). Gravitational
stiffness follows from the -N sin(delta) lateral components.

Flange: the rail's lateral flexibility k_flange is built into the table (run._flexible_rail): each wheel's
rows are looked up at the wheel-rail shift of a rail displaced by its static lateral force, which spreads
the rigid table's jumps onto the flange (main-point sweep over the flank, tread-to-flange swap) to a
lateral stiffness below k_flange.

Hertz: a, b = a1(y) N^(1/3), b1(y) N^(1/3) with a1, b1 tabulated over the shift at unit load by
bogiesim.contact.hertz (exact Hertz scaling with load for fixed curvatures). A loaded point whose lateral
curvature sum B = kw + kr is <= 0 (conformal, non-Hertzian: hertz_status_nb) is given the ellipse of
B = max(B, HERTZ_B_FLOOR) in the table and counted.

Outputs per wheel (aux): sums over its points of N, creep forces and track-frame forces; creepages
weighted by the points' load shares; contact position and semi-axis of the more loaded point. The wear
channel -(Fx xi + Fy eta) built from them is exact with one loaded point and a load-weighted approximation
with two. LAW_LINEAR_CONST (validation law, load-independent) shares its forces by the load fractions.
Outputs per contact point (only into a wide aux, when the per-point channels are recorded): its final
normal load, unit-load semi-axes, creepages, contact positions on the wheel and on the rail, creep forces
(contact frame, scaled to the final loads as the per-wheel sums are): what Archard wear on the flange needs.

Event counters (``inp.counts``, layout.K_*): creep-law calls and tabulated-FASTSIM fallbacks
(bogiesim.contact.creep.creep_forces_counted), loaded Hertz points and non-Hertzian ones, two-point
wheel evaluations.
"""

from __future__ import annotations

import math

from numba import njit

from ..contact.creep import creep_forces_counted
from ..contact.creep.kalker import kalker_c123_nb
from ..contact.hertz import HERTZ_INVALID, hertz_status_nb
from .layout import (
    A_A,
    A_ETA,
    A_FX,
    A_FY,
    A_MZ,
    A_N,
    A_OM,
    A_Q,
    A_SPIN,
    A_SW,
    A_XI,
    A_Y,
    A_YREL,
    K_HERTZ,
    K_NONHERTZ,
    K_TWO_POINT,
    N_AUX,
    N_PT_AUX,
    PA_A1,
    PA_B1,
    PA_ETA,
    PA_FX,
    PA_FY,
    PA_MZ,
    PA_N,
    PA_SPIN,
    PA_SR,
    PA_SW,
    PA_XI,
    T2,
    T_A1,
    T_B1,
    T_BSUM,
    T_C1,
    T_DELTA,
    T_G,
    T_R,
    T_SW,
)
from .params import LAW_LINEAR_CONST, SPIN_FIXED, Par

WR_SCRATCH = 62  # floats of scratch wheelset_forces needs
N_GEO = 4  # scratch floats per contact point: sin d, cos d, y_c, r
N_RES = 7  # per contact point: n, fx, fy, mz, xi, eta, spin
SPIN_MAX_STEP = 0.01  # largest change of r0 omega / V per step of the spin solve


@njit(cache=True, error_model="numpy", inline="always")
def creep_law(law, cdata, ctab, cgrid, a, b, xi, eta, spin, fn, mu, G, nu, cnt):
    """(Fx, Fy, Mz) on the wheel in its contact frame. ``law`` LAW_LINEAR_CONST (-1) is the validation law
    with the constant Kalker coefficients cdata[0:4] = [f11, f22, f23, f33] (Kalker's linear theory with
    f_ij given directly: Fx = -f11 xi, Fy = -f22 eta - f23 phi, Mz = f23 eta - f33 phi); codes >= 0 go to
    bogiesim.contact.creep.creep_forces_counted (law params cdata[4:], creep table ``ctab``, ``cgrid``;
    counters cnt[K_CREEP], cnt[K_FALLBACK])."""
    if law == LAW_LINEAR_CONST:
        fx = -cdata[0] * xi
        fy = -cdata[1] * eta - cdata[2] * spin
        mz = cdata[2] * eta - cdata[3] * spin
        return fx, fy, mz
    return creep_forces_counted(law, a, b, xi, eta, spin, fn, mu, G, nu, ctab, cgrid, cdata[4:], cnt)


HERTZ_B_FLOOR = 0.05  # 1/m, lateral curvature sum given to a non-Hertzian (B <= 0) point's ellipse


@njit(cache=True, error_model="numpy", inline="always")
def split_load(N, ca, cb, ga, gb):
    """Normal load N_a (N) of point a when the wheel carries N = N_a + N_b (module docstring): the root of
    h(x) = ca x^(2/3) - cb (N - x)^(2/3) - (gb - ga)  on [0, N] (ca, cb: Hertz approaches at unit load,
    m/N^(2/3); ga, gb: clearances, m). h is increasing, so the root is unique; safeguarded Newton
    (bisection when a step leaves the bracket) to |h| < 1e-14 of the approach scale (ca + cb) N^(2/3)."""
    if N <= 0.0:
        return N
    dg = gb - ga
    # c N^(2/3) <= |dg|  <=>  c^3 N^2 <= |dg|^3: the one-point cases without a power
    if dg >= 0.0 and ca * ca * ca * N * N <= dg * dg * dg:
        return N  # point b does not reach its rail
    if dg <= 0.0 and cb * cb * cb * N * N <= -dg * dg * dg:
        return 0.0  # point a does not reach its rail
    n23 = N ** (2.0 / 3.0)
    lo = 0.0
    hi = N
    x = N * (cb * n23 + dg) / ((ca + cb) * n23)  # chord of h between 0 and N: a close start
    if not (0.0 < x < N):
        x = 0.5 * N
    tol = 1e-14 * (ca + cb) * n23
    for _ in range(60):
        xa = x ** (1.0 / 3.0)
        xb = (N - x) ** (1.0 / 3.0)
        h = ca * xa * xa - cb * xb * xb - dg
        if abs(h) < tol:
            break
        if h > 0.0:
            hi = x
        else:
            lo = x
        dh = (2.0 / 3.0) * (ca / max(xa, 1e-300) + cb / max(xb, 1e-300))
        xn = x - h / dh
        if not (lo < xn < hi):
            xn = 0.5 * (lo + hi)
        if hi - lo < 1e-14 * N:
            x = xn
            break
        x = xn
    return x


@njit(cache=True, error_model="numpy", inline="always")
def _point_creep(law, cdata, ctab, cgrid, g, o, n, xi, eta, spin, mu, G, nu, estar_ok, A, cnt):
    """Creep forces at one loaded point (table rows g[o:o + N_PT_ROWS], normal load n > 0), counting Hertz
    and non-Hertzian points (A = cos d / r: the rolling-direction curvature sum)."""
    if n <= 0.0:
        return 0.0, 0.0, 0.0
    cnt[K_HERTZ] += 1
    if hertz_status_nb(n, A, g[o + T_BSUM], estar_ok) == HERTZ_INVALID:
        cnt[K_NONHERTZ] += 1
    c13 = n ** (1.0 / 3.0)
    return creep_law(
        law, cdata, ctab, cgrid, g[o + T_A1] * c13, g[o + T_B1] * c13, xi, eta, spin, n, mu, G, nu, cnt
    )


@njit(cache=True, error_model="numpy", inline="always")
def _wheel_coeffs(geo, o, wa, sgn, qa, qb, out):
    """Per unit wheel normal load N: vertical force, lateral force and roll moment about the axle
    (out[0:3]) of a wheel whose points a, b (geo[o + N_GEO k :][:N_GEO] = sin d, cos d, y_c, r) carry
    fractions wa, 1 - wa of N, with per-unit-load lateral creep forces qa, qb (contact frame); sgn = +1
    left, -1 right."""
    z = 0.0
    yf = 0.0
    m = 0.0
    for k in range(2):
        w = wa if k == 0 else 1.0 - wa
        if w == 0.0:
            continue
        q = qa if k == 0 else qb
        pg = o + N_GEO * k
        sd = geo[pg]
        cd = geo[pg + 1]
        fz = cd + sgn * q * sd
        fy = q * cd - sgn * sd
        z += w * fz
        yf += w * fy
        m += w * (geo[pg + 2] * fz + geo[pg + 3] * fy)
    out[0] = z
    out[1] = yf
    out[2] = m


@njit(cache=True, error_model="numpy", inline="always")
def _split(g, n):
    """Fraction of the wheel's normal load n carried by point a."""
    if n <= 0.0:
        return 1.0
    na = split_load(n, g[T_C1], g[T2 + T_C1], g[T_G], g[T2 + T_G])
    return min(max(na / n, 0.0), 1.0)


@njit(cache=True, error_model="numpy", inline="always")
def _evaluate(inp, law, geo, gl, gr, nl, nr, wal, war, omega, V, Om, ydot, phidot, psi, estar, kx, kl, res,
              ksat):  # fmt: skip
    """Creepages and creep forces of every point at spin omega and wheel loads nl, nr (split wal, war) into
    res, and each point's estimated tangent stiffness dFx/dxi into ksat (the spin solve's slope)."""
    P = inp.P
    cdata = inp.cdata
    for side in range(2):
        g = gl if side == 0 else gr
        sgn = 1.0 if side == 0 else -1.0
        n = nl if side == 0 else nr
        wa = wal if side == 0 else war
        for k in range(2):
            pk = 2 * side + k
            pg = N_GEO * pk
            pr = N_RES * pk
            o = 0 if k == 0 else T2
            w = wa if k == 0 else 1.0 - wa
            sd = geo[pg]
            cd = geo[pg + 1]
            yc = geo[pg + 2]
            r = geo[pg + 3]
            xi = 1.0 - r * omega / V - yc * Om / V
            eta = (ydot + r * phidot - V * psi) / (V * cd)
            spin = (Om * cd - sgn * omega * sd) / V
            ni = w * n
            if w == 0.0 or ni <= 0.0:
                for j in range(7):
                    res[pr + j] = 0.0
                ksat[pk] = 0.0
                continue
            if law == LAW_LINEAR_CONST:
                # load-independent validation law, shared between the points by their load fractions
                fx = -cdata[0] * xi * w
                fy = (-cdata[1] * eta - cdata[2] * spin) * w
                mz = (cdata[2] * eta - cdata[3] * spin) * w
            else:
                fx, fy, mz = _point_creep(law, cdata, inp.ctab, inp.cgrid, g, o, ni, xi, eta, spin, P[Par.mu],
                                          P[Par.G], P[Par.nu], estar, cd / r, inp.counts)  # fmt: skip
            res[pr] = ni
            res[pr + 1] = fx
            res[pr + 2] = fy
            res[pr + 3] = mz
            res[pr + 4] = xi
            res[pr + 5] = eta
            res[pr + 6] = spin
            # tangent stiffness dFx/dxi of a saturating law F = g(|u|) u / |u| on the linear force u, from
            # the point's saturation ratio s = |F| / |u|: along u the slope is g' and across it g / |u| = s;
            # with g of Shen, Hedrick & Elkins (1983), g / (mu N) = 1 - t^3, t = 1 - |u| / (3 mu N) >= 0,
            # s = (1 + t + t^2) / 3 gives t, and g' = t^2 (exact for that law, an estimate for FASTSIM)
            fl2 = (kx[pk] * xi) ** 2 + (kl[pk] * eta) ** 2
            if fl2 > 0.0:
                sat = min(math.sqrt((fx * fx + fy * fy) / fl2), 1.0)
                t = 0.5 * (math.sqrt(12.0 * sat - 3.0) - 1.0) if sat > 1.0 / 3.0 else 0.0
                c2 = (kx[pk] * xi) ** 2 / fl2
                ksat[pk] = kx[pk] * (t * t * c2 + sat * (1.0 - c2))
            else:
                ksat[pk] = kx[pk]


@njit(cache=True, error_model="numpy", inline="always")
def wheelset_forces(
    inp,
    V,
    gl,
    gr,
    rail_s,
    y_rel_l,
    y_rel_r,
    ydot,
    psi,
    psidot,
    phidot,
    kappa,
    fz_ext,
    mx_ext,
    gyro,
    phidd,
    aux,
    k0,
    scr,
):
    """Contact forces on one wheelset at speed V (m/s).

    inp: the kernel inputs (bogiesim.vehicle.inputs.KernelInputs: parameters, creep law, event counters).
    gl, gr: table rows (layout.T_*, two points per side) looked up at the left / right rail-relative shifts
    y_rel_l, y_rel_r (m). ydot, psi, psidot: wheelset lateral velocity (m/s), yaw (rad) and yaw rate
    relative to the track frame; phidot: wheelset roll rate; kappa: track curvature (1/m).
    fz_ext: m_w (z_dd + g_eff) minus the primary vertical forces on the wheelset (N), i.e. the vertical
    contact force needed; mx_ext: I_x phi_dd minus the primary roll moment (N*m), the roll moment needed.
    Writes per-wheel quantities (sums over its two points; creepages load-weighted; contact position and
    semi-axis of the more loaded point) to aux[k0] (left) and aux[k0 + 1] (right); when aux is wide
    (layout.N_AUX_POINTS columns) also each point's quantities (layout.PA_*, contact positions on the rail
    from rail_s = the layout.T_SRAIL rows at the shifts). Increments the event counters inp.counts
    (layout.K_*), uses scr (>= WR_SCRATCH floats) as scratch, and returns (F_y, M_z) on the wheelset in
    the track frame and the smaller normal load (N, < 0 means wheel lift).
    """
    P = inp.P
    cdata = inp.cdata
    cnt = inp.counts
    r0 = P[Par.r0]
    b0 = P[Par.b0]
    Om = V * kappa + psidot
    law = int(P[Par.creep_law])
    G = P[Par.G]
    nu = P[Par.nu]
    estar = P[Par.E] / (1.0 - nu * nu)  # only its sign matters here (hertz_status_nb)

    cl = scr[0:3]
    cr = scr[3:6]
    # flat scratch views (an array reshape costs a runtime call in numba), indexed by pk = 2 side + point:
    # geo[N_GEO pk + j], res[N_RES pk + j], kx[pk], kl[pk], ksat[pk]
    geo = scr[34:50]  # (sin d, cos d, y_c, r) per point
    for side in range(2):
        g = gl if side == 0 else gr
        sgn = 1.0 if side == 0 else -1.0
        for k in range(2):
            pk = 2 * side + k
            pg = N_GEO * pk
            o = 0 if k == 0 else T2
            d = g[o + T_DELTA]
            geo[pg] = math.sin(d)
            geo[pg + 1] = math.cos(d)
            geo[pg + 2] = sgn * (b0 + g[o + T_SW])
            geo[pg + 3] = g[o + T_R]

    # creep-free loads: split first at half the vertical load needed (a smooth start), then at the loads
    # of the creep-free solve with that split
    mx0 = mx_ext - gyro * V / r0  # the gyroscopic roll couple at the nominal spin (first loads only)
    n_init = max(0.5 * fz_ext, 1.0)
    wal = _split(gl, n_init)
    war = _split(gr, n_init)
    nl = 1.0
    nr = 1.0
    for _ in range(1):
        _wheel_coeffs(geo, 0, wal, 1.0, 0.0, 0.0, cl)
        _wheel_coeffs(geo, 2 * N_GEO, war, -1.0, 0.0, 0.0, cr)
        det = cl[0] * cr[2] - cr[0] * cl[2]
        nl = max((fz_ext * cr[2] - cr[0] * mx0) / det, 1.0)
        nr = max((cl[0] * mx0 - cl[2] * fz_ext) / det, 1.0)
        wal = _split(gl, nl)
        war = _split(gr, nr)
    if wal < 1.0 and wal > 0.0:
        cnt[K_TWO_POINT] += 1
    if war < 1.0 and war > 0.0:
        cnt[K_TWO_POINT] += 1

    res = scr[6:34]  # (n, fx, fy, mz, xi, eta, spin) per point
    ksat = scr[58:62]  # saturated longitudinal stiffness of the last evaluation
    # linear-theory longitudinal stiffness of each loaded point (Kalker: G a b C11; the validation law:
    # f11 times the load fraction): the start of the spin solve and its slope
    kx = scr[50:54]
    kl = scr[54:58]  # linear-theory lateral force scale, for the saturation ratio
    sum_rk = 0.0
    sum_r2k = 0.0
    for side in range(2):
        g = gl if side == 0 else gr
        n = nl if side == 0 else nr
        wa = wal if side == 0 else war
        for k in range(2):
            pk = 2 * side + k
            pg = N_GEO * pk
            o = 0 if k == 0 else T2
            w = wa if k == 0 else 1.0 - wa
            kx[pk] = 0.0
            kl[pk] = 0.0
            if w == 0.0 or n <= 0.0:
                continue
            if law == LAW_LINEAR_CONST:
                kx[pk] = cdata[0] * w
                kl[pk] = cdata[1] * w
            else:
                c13 = (w * n) ** (1.0 / 3.0)
                a = g[o + T_A1] * c13
                b = g[o + T_B1] * c13
                if a > 0.0 and b > 0.0:
                    c11, c22, c23 = kalker_c123_nb(a / b, nu)
                    kx[pk] = G * a * b * c11
                    kl[pk] = G * a * b * c22
            r = geo[pg + 3]
            sum_rk += r * kx[pk] * (1.0 - geo[pg + 2] * Om / V)
            sum_r2k += r * r * kx[pk]
    fixed = P[Par.wheelset_spin] == SPIN_FIXED or sum_r2k <= 0.0
    # free spin (module docstring): the linear-theory root, one creep-law evaluation there, the final loads,
    # and a Newton step with the saturated slope, applied linearly, that closes sum r_i Fx_i = 0
    omega = V / r0 if fixed else V * sum_rk / sum_r2k
    lim = SPIN_MAX_STEP * V / r0
    _evaluate(inp, law, geo, gl, gr, nl, nr, wal, war, omega, V, Om, ydot, phidot, psi, estar,
                     kx, kl, res, ksat)  # fmt: skip

    # final loads with creep forces proportional to N (per-unit-load lateral creep forces q of the first
    # evaluation); the gyroscopic roll couple at the spin so far
    mx_ext = mx_ext - gyro * omega
    if law == LAW_LINEAR_CONST:
        # additive constants: vertical / roll contributions of the creep forces at each point
        fz_c = 0.0
        mx_c = 0.0
        for side in range(2):
            g = gl if side == 0 else gr
            sgn = 1.0 if side == 0 else -1.0
            for k in range(2):
                pk = 2 * side + k
                pg = N_GEO * pk
                pr = N_RES * pk
                fy = res[pr + 2]
                fz = sgn * fy * geo[pg]
                fz_c += fz
                mx_c += geo[pg + 2] * fz + geo[pg + 3] * fy * geo[pg + 1]
        _wheel_coeffs(geo, 0, wal, 1.0, 0.0, 0.0, cl)
        _wheel_coeffs(geo, 2 * N_GEO, war, -1.0, 0.0, 0.0, cr)
        rz = fz_ext - fz_c
        rx = mx_ext - mx_c
        det = cl[0] * cr[2] - cr[0] * cl[2]
        Nl = (rz * cr[2] - cr[0] * rx) / det
        Nr = (cl[0] * rx - cl[2] * rz) / det
    else:
        qla = res[2] / res[0] if res[0] > 0.0 else 0.0
        qlb = res[N_RES + 2] / res[N_RES] if res[N_RES] > 0.0 else 0.0
        qra = res[2 * N_RES + 2] / res[2 * N_RES] if res[2 * N_RES] > 0.0 else 0.0
        qrb = res[3 * N_RES + 2] / res[3 * N_RES] if res[3 * N_RES] > 0.0 else 0.0
        _wheel_coeffs(geo, 0, wal, 1.0, qla, qlb, cl)
        _wheel_coeffs(geo, 2 * N_GEO, war, -1.0, qra, qrb, cr)
        det = cl[0] * cr[2] - cr[0] * cl[2]
        Nl = (fz_ext * cr[2] - cr[0] * mx_ext) / det
        Nr = (cl[0] * mx_ext - cl[2] * fz_ext) / det
    # the forces scaled to the final loads (the split between a wheel's points held)
    sl = max(Nl, 0.0) / nl if law != LAW_LINEAR_CONST else 1.0
    sr = max(Nr, 0.0) / nr if law != LAW_LINEAR_CONST else 1.0
    if not fixed:
        # closing linear step at the final loads (forces scale with s per wheel): sum r s Fx = 0 exactly
        Rf = 0.0
        Sf = 0.0
        for side in range(2):
            s_ = sl if side == 0 else sr
            for k in range(2):
                pk = 2 * side + k
                pg = N_GEO * pk
                pr = N_RES * pk
                r = geo[pg + 3]
                Rf += r * s_ * res[pr + 1]
                Sf += r * r * s_ * ksat[pk] / V
        if Sf > 0.0:
            dom = min(max(-Rf / Sf, -lim), lim)
            omega += dom
            for side in range(2):
                for k in range(2):
                    pk = 2 * side + k
                    pg = N_GEO * pk
                    pr = N_RES * pk
                    if res[pr] > 0.0:
                        r = geo[pg + 3]
                        res[pr + 1] += ksat[pk] * r * dom / V
                        res[pr + 4] -= r * dom / V
                        res[pr + 6] -= (1.0 if side == 0 else -1.0) * dom * geo[pg] / V

    # track-frame forces on the wheelset, per wheel summed over its points
    points = aux.shape[1] > N_AUX
    Fy = 0.0
    Mz = 0.0
    for side in range(2):
        g = gl if side == 0 else gr
        sgn = 1.0 if side == 0 else -1.0
        Nw = Nl if side == 0 else Nr
        s = sl if side == 0 else sr
        wa = wal if side == 0 else war
        fxs = 0.0
        fys = 0.0
        mzs = 0.0
        fzw = 0.0
        fyw = 0.0
        xis = 0.0
        etas = 0.0
        spins = 0.0
        mzw = 0.0
        for k in range(2):
            pk = 2 * side + k
            pg = N_GEO * pk
            pr = N_RES * pk
            o = 0 if k == 0 else T2
            w = wa if k == 0 else 1.0 - wa
            fx = res[pr + 1] * s
            fy = res[pr + 2] * s
            mz = res[pr + 3] * s
            ni = w * Nw
            sd = geo[pg]
            cd = geo[pg + 1]
            yc = geo[pg + 2]
            fyw += fy * cd - sgn * ni * sd
            fzw += sgn * fy * sd + ni * cd
            mzw += -yc * fx + mz * cd
            if points:
                pa = aux[k0 + side, N_AUX + N_PT_AUX * k : N_AUX + N_PT_AUX * (k + 1)]
                pa[PA_N] = ni
                pa[PA_A1] = g[o + T_A1]
                pa[PA_B1] = g[o + T_B1]
                pa[PA_XI] = res[pr + 4]
                pa[PA_ETA] = res[pr + 5]
                pa[PA_SPIN] = res[pr + 6]
                pa[PA_SW] = g[o + T_SW]
                pa[PA_SR] = rail_s[2 * side + k]
                pa[PA_FX] = fx
                pa[PA_FY] = fy
                pa[PA_MZ] = mz
            fxs += fx
            fys += fy
            mzs += mz
            xis += w * res[pr + 4]
            etas += w * res[pr + 5]
            spins += w * res[pr + 6]
        # per-side sums, then added: the two sides enter symmetrically (mirror-exact arithmetic)
        Fy += fyw
        Mz += mzw
        om = 0 if wa >= 0.5 else T2
        k = k0 + side
        aux[k, A_N] = Nw
        aux[k, A_FX] = fxs
        aux[k, A_FY] = fys
        aux[k, A_MZ] = mzs
        aux[k, A_XI] = xis
        aux[k, A_ETA] = etas
        aux[k, A_SPIN] = spins
        aux[k, A_SW] = g[om + T_SW]
        aux[k, A_Q] = fzw
        aux[k, A_Y] = -sgn * fyw
        aux[k, A_YREL] = y_rel_l if side == 0 else y_rel_r
        aux[k, A_A] = g[om + T_A1] * (max(Nw, 0.0) * (wa if om == 0 else 1.0 - wa)) ** (1.0 / 3.0)
        aux[k, A_OM] = omega
    return Fy, Mz, min(Nl, Nr), omega
