"""Equations of motion of the full vehicle (carbody, 2 frames, 4 wheelsets), njit on flat arrays.

Model (docs/physics.md §4): carbody and frames have lateral, vertical, roll, pitch and yaw DoF; wheelsets
lateral and yaw, with vertical position and roll following the rails through the contact table and the track
irregularities (normal loads from equilibrium, see :mod:`.wheelrail`). Prescribed speed V(t) (a constant
or constant-acceleration segments, bogiesim.vehicle.inputs; docs/physics.md §4); every body's coordinates
are relative to its own local track frame at distance s_ref + x_body (s_ref the vehicle centre's distance
at t, x_start + V t at constant speed), which follows curvature kappa(s) and cant roll phi_t(s)
(bogiesim.track.layout). In that frame each body feels the inertial loads  -m (V^2 kappa cos phi_t +
g sin phi_t)  laterally,  -m (g cos phi_t - V^2 kappa sin phi_t)  vertically and  -I_z V^2 dkappa/ds  in
yaw (quasi-static moving-frame form, e.g. Iwnicki 2006 ch. 9; rotating-frame Coriolis terms of the
slowly turning track frame are neglected; so is the longitudinal inertia of a speed change).

Connections between a body A and a body B at a distance d = x_B - x_A along the track express B in A's
track frame: y += kbar d^2 / 2, psi += kbar d, phi += phi_t(B) - phi_t(A) (kbar = mean curvature of the
two points): in a circular curve this is the exact chord offset (small angles), and it gives the wheelsets
their radial yaw reference psi_w = 0 relative to the local track tangent.

Force elements (small-angle kinematics, point displacement u = t + omega x d):
  primary: per axle box (semi-span d_p, at axle height) K_px, K_py, K_pz and vertical damper C_pz;
  secondary: per side (semi-span d_s, height h_as) K_sx, K_sy, K_sz, vertical damper C_sz; anti-roll bar
  K_arb on the carbody-frame relative roll; yaw dampers (semi-span d_yd, height h_yd) and lateral damper
  (n_ld per bogie, height h_ld) as Maxwell elements (series spring, bilinear damper with blow-off force
  Fb, slope C below and C2 above it); lateral bump stop (height h_bs): gap then the piecewise-linear force
  table, continued with its last slope.
  Wheelsets: gyroscopic couples of the axle spin (Euler's equations, I_y V / r0 times roll / yaw rate).
  Static preloads act at their points; their lever arms turn with the body (the gravitational roll/pitch
  term -dz phi F of a preload F applied dz above/below a CG).

Maxwell elements: total elongation u (from the body states), damper displacement xd (state), force
F = K (u - xd), damper velocity v = g(F) (inverse bilinear law). xd is integrated with the trapezoidal
rule from the start of each RK4 step to each stage time, solved exactly (g is piecewise linear), so a
time constant C/K far below the step neither destabilises nor sets the step (A-stable, 2nd order).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..track.irregularity import irregularity_at
from ..track.layout import layout_at
from .layout import (
    N_AUX,
    N_DAMP,
    N_DOF,
    N_SIDE_ROWS,
    N_STATE,
    N_WHEELS,
    SP_ACC,
    SP_S,
    SP_T,
    SP_V,
    T_DROLL,
    T_DZ,
    T_LEFT,
    T_RIGHT,
    T_ROLL,
    T_SRAIL,
    T_Z,
    TRK_DX,
    TRK_RAIL,
    TRK_X0,
    _offsets,
)
from .params import N_BS, Par
from .wheelrail import WR_SCRATCH, wheelset_forces

# the right-hand side's scratch (``work``), named blocks: work[W_NMIN] receives the smallest normal load
_WORK, WORK_SIZE = _offsets(
    (
        ("NMIN", 1),
        ("Q", N_DOF),  # generalised forces
        ("LAY", 6),  # one track-layout lookup
        ("XB", 7),  # body positions along the track: carbody, frames 0/1, wheelsets 0..3
        ("KAP", 7),  # curvature, its distance derivative, cant roll and its derivative at the 7 bodies
        ("DKAP", 7),
        ("PHT", 7),
        ("DPHT", 7),
        ("IRR", 10),  # one irregularity lookup
        ("GM", 4),  # rows over the mean shift
        ("WZ", 4),  # wheelset vertical position, roll and their rates from the table and the track
        ("WZD", 4),
        ("WZDD", 4),
        ("WPH", 4),
        ("WPHD", 4),
        ("WPHDD", 4),
        ("YRL", 4),  # rail-relative shifts
        ("YRR", 4),
        ("QE", 5),  # effective coordinates and point displacements of the force elements
        ("VE", 5),
        ("UF", 3),
        ("UW", 3),
        ("VF", 3),
        ("VW", 3),
        ("FYW", 4),  # primary-suspension loads on the wheelsets
        ("FZW", 4),
        ("MXW", 4),
        ("MZW", 4),
        ("UC", 3),
        ("VC", 3),
        ("GLW", N_SIDE_ROWS),  # one wheelset's left / right table rows
        ("GRW", N_SIDE_ROWS),
        ("GL", 4 * N_SIDE_ROWS),  # every wheelset's
        ("GR", 4 * N_SIDE_ROWS),
        ("SR", 4),  # contact positions on the rails (per-point channels only)
        ("WR", WR_SCRATCH),  # wheelrail.wheelset_forces
    )
)
W_NMIN = _WORK["NMIN"][0]


def _w(name):
    o, n = _WORK[name]
    return o, o + n


W_Q = _w("Q")
W_LAY = _w("LAY")
W_XB = _w("XB")
W_KAP = _w("KAP")
W_DKAP = _w("DKAP")
W_PHT = _w("PHT")
W_DPHT = _w("DPHT")
W_IRR = _w("IRR")
W_GM = _w("GM")
W_WZ = _w("WZ")
W_WZD = _w("WZD")
W_WZDD = _w("WZDD")
W_WPH = _w("WPH")
W_WPHD = _w("WPHD")
W_WPHDD = _w("WPHDD")
W_YRL = _w("YRL")
W_YRR = _w("YRR")
W_QE = _w("QE")
W_VE = _w("VE")
W_UF = _w("UF")
W_UW = _w("UW")
W_VF = _w("VF")
W_VW = _w("VW")
W_FYW = _w("FYW")
W_FZW = _w("FZW")
W_MXW = _w("MXW")
W_MZW = _w("MZW")
W_UC = _w("UC")
W_VC = _w("VC")
W_GLW = _w("GLW")
W_GRW = _w("GRW")
W_GL = _w("GL")
W_GR = _w("GR")
W_SR = _w("SR")
W_WR = _w("WR")


@njit(cache=True, error_model="numpy", inline="always")
def speed_at(SPD, t):
    """(distance of the vehicle centre (m), speed (m/s)) at time t from the speed table SPD (rows
    layout.SP_*, bogiesim.vehicle.inputs): the last segment starting at or before t."""
    k = 0
    while k + 1 < SPD.shape[0] and SPD[k + 1, SP_T] <= t:
        k += 1
    tau = t - SPD[k, SP_T]
    acc = SPD[k, SP_ACC]
    return SPD[k, SP_S] + SPD[k, SP_V] * tau + 0.5 * acc * tau * tau, SPD[k, SP_V] + acc * tau


@njit(cache=True, error_model="numpy", inline="always")
def maxwell_velocity(F, C, Fb, C2):
    """Damper velocity (m/s) for force F (N): bilinear law, slope C up to |F| = Fb, then C2."""
    aF = abs(F)
    if aF <= Fb:
        return F / C
    v = Fb / C + (aF - Fb) / C2
    return v if F > 0 else -v


@njit(cache=True, error_model="numpy", inline="always")
def maxwell_force(u, xd0, g0, hc, K, C, Fb, C2):
    """Force of a Maxwell element at elongation u after time hc from (xd0, g0 = damper velocity there):
    solves F/K + (hc/2) g(F) = u - xd0 - (hc/2) g0 exactly (trapezoidal rule for xd)."""
    a = 0.5 * hc
    r = u - xd0 - a * g0
    lin = 1.0 / K + a / C
    if abs(r) <= Fb * lin:
        return r / lin
    F = (abs(r) - a * Fb * (1.0 / C - 1.0 / C2)) / (1.0 / K + a / C2)
    return F if r > 0 else -F


@njit(cache=True, error_model="numpy", inline="always")
def bump_force(d, P):
    """Bump-stop force (N, same sign as the deflection d) from the gap and the force table."""
    ad = abs(d)
    if ad <= P[Par.bs_gap]:
        return 0.0
    x = P[Par.bs_x : Par.bs_x + N_BS]
    f = P[Par.bs_F : Par.bs_F + N_BS]
    n = N_BS
    if ad >= x[n - 1]:
        F = f[n - 1] + (ad - x[n - 1]) * (f[n - 1] - f[n - 2]) / (x[n - 1] - x[n - 2])
    elif ad <= x[0]:
        F = f[0] * (ad - P[Par.bs_gap]) / max(x[0] - P[Par.bs_gap], 1e-12)
    else:
        i = 0
        while x[i + 1] < ad:
            i += 1
        F = f[i] + (ad - x[i]) * (f[i + 1] - f[i]) / (x[i + 1] - x[i])
    return F if d > 0 else -F


@njit(cache=True, error_model="numpy", inline="always")
def _disp(q, o, dx, dy, dz, out):
    """Displacement (ux, uy, uz) of the point (dx, dy, dz) of a body with coordinates q[o:o+5]
    = (y, z, phi, theta, psi): u = t + omega x d."""
    y = q[o]
    z = q[o + 1]
    ph = q[o + 2]
    th = q[o + 3]
    ps = q[o + 4]
    out[0] = th * dz - ps * dy
    out[1] = y + ps * dx - ph * dz
    out[2] = z + ph * dy - th * dx


@njit(cache=True, error_model="numpy", inline="always")
def _apply(Q, o, dx, dy, dz, fx, fy, fz):
    """Add force (fx, fy, fz) at body point (dx, dy, dz) to the generalised forces Q[o:o+5]."""
    Q[o] += fy
    Q[o + 1] += fz
    Q[o + 2] += dy * fz - dz * fy
    Q[o + 3] += dz * fx - dx * fz
    Q[o + 4] += dx * fy - dy * fx


@njit(cache=True, error_model="numpy", inline="always")
def _lookup(T, r0, r1, tmeta, y, out):
    """Linear interpolation of table rows r0..r1-1 at shift y (caller checks |y| <= y_max). ``T`` is the
    table transposed, (shift, row) C-contiguous (inputs.kernel_table), so that one lookup reads two
    adjacent stretches of memory."""
    u = (y - tmeta[0]) / tmeta[1]
    n = int(tmeta[2])
    i = int(math.floor(u))
    if i < 0:
        i = 0
    elif i > n - 2:
        i = n - 2
    w = u - i
    for r in range(r0, r1):
        out[r - r0] = T[i, r] * (1.0 - w) + T[i + 1, r] * w


@njit(cache=True, error_model="numpy")
def rhs(t, x, xd0, gd0, hc, inp, dxdt, xd_new, gd_new, aux, work):
    """State derivative dxdt at time t (s). Returns a status: 0 ok, 2 a wheel left the contact table.

    inp: the kernel inputs (bogiesim.vehicle.inputs.KernelInputs; its event counters are incremented).
    xd0, gd0: Maxwell damper displacements and velocities at the start of the step, hc the time since then;
    xd_new, gd_new receive their values at t (used when the step is accepted). aux: per-wheel contact
    quantities (layout.A_*; with layout.N_AUX_POINTS columns also each contact point's, layout.PA_*).
    work: scratch (>= WORK_SIZE floats; work[W_NMIN] gets the smallest normal load)."""
    P = inp.P
    T = inp.T
    tmeta = inp.tmeta
    IRR = inp.IRR
    trk = inp.trk
    LXB = inp.LXB
    LKB = inp.LKB
    LHB = inp.LHB
    s_ref, V = speed_at(inp.speed, t)
    g = P[Par.g]
    lb = P[Par.bogie_half_spacing]
    a = P[Par.half_wheelbase]
    r0 = P[Par.r0]
    hcg = P[Par.h_c]
    hf = P[Par.h_f]
    mc = P[Par.m_c]
    mf = P[Par.m_f]
    mw = P[Par.m_w]
    srail = trk[TRK_RAIL]
    points = aux.shape[1] > N_AUX

    q = x[:N_DOF]
    v = x[N_DOF:]
    Q = work[W_Q[0] : W_Q[1]]
    Q[:] = 0.0
    lay = work[W_LAY[0] : W_LAY[1]]
    # track layout at the 7 bodies: carbody, frames 0/1, wheelsets 0..3
    xb = work[W_XB[0] : W_XB[1]]
    xb[0] = 0.0
    xb[1] = lb
    xb[2] = -lb
    xb[3] = lb + a
    xb[4] = lb - a
    xb[5] = -lb + a
    xb[6] = -lb - a
    kap = work[W_KAP[0] : W_KAP[1]]
    dkap = work[W_DKAP[0] : W_DKAP[1]]
    pht = work[W_PHT[0] : W_PHT[1]]
    dpht = work[W_DPHT[0] : W_DPHT[1]]
    for i in range(7):
        layout_at(LXB, LKB, LHB, s_ref + xb[i], srail, lay)
        kap[i] = lay[0]
        dkap[i] = lay[1]
        pht[i] = lay[4]
        dpht[i] = lay[5]

    # wheelset kinematics from the contact table and the irregularities
    irr = work[W_IRR[0] : W_IRR[1]]
    gl = work[W_GLW[0] : W_GLW[1]]
    gr = work[W_GRW[0] : W_GRW[1]]
    gm = work[W_GM[0] : W_GM[1]]
    GL = work[W_GL[0] : W_GL[1]]  # (wheelset, row) at w N_SIDE_ROWS + row (flat: no reshape call)
    GR = work[W_GR[0] : W_GR[1]]
    wz = work[W_WZ[0] : W_WZ[1]]
    wzd = work[W_WZD[0] : W_WZD[1]]
    wzdd = work[W_WZDD[0] : W_WZDD[1]]
    wph = work[W_WPH[0] : W_WPH[1]]
    wphd = work[W_WPHD[0] : W_WPHD[1]]
    wphdd = work[W_WPHDD[0] : W_WPHDD[1]]
    yrl = work[W_YRL[0] : W_YRL[1]]
    yrr = work[W_YRR[0] : W_YRR[1]]
    ymax = tmeta[3]
    status = 0
    for w in range(4):
        irregularity_at(IRR, trk[TRK_X0], trk[TRK_DX], s_ref + xb[3 + w], irr)
        yw = q[15 + 2 * w]
        ywd = v[15 + 2 * w]
        yl = yw - irr[2]
        yr = yw - irr[3]
        ym = 0.5 * (yl + yr)
        if abs(yl) > ymax or abs(yr) > ymax:
            status = 2
            yl = min(max(yl, -ymax), ymax)
            yr = min(max(yr, -ymax), ymax)
            ym = 0.5 * (yl + yr)
        _lookup(T, T_LEFT, T_LEFT + N_SIDE_ROWS, tmeta, yl, gl)
        _lookup(T, T_RIGHT, T_RIGHT + N_SIDE_ROWS, tmeta, yr, gr)
        _lookup(T, T_ROLL, T_ROLL + 4, tmeta, ym, gm)
        for j in range(N_SIDE_ROWS):
            GL[w * N_SIDE_ROWS + j] = gl[j]
            GR[w * N_SIDE_ROWS + j] = gr[j]
        ymd = ywd - 0.5 * V * (irr[6] + irr[7])
        wph[w] = gm[0] + (irr[0] - irr[1]) / srail
        wphd[w] = gm[T_DROLL - T_ROLL] * ymd + V * (irr[4] - irr[5]) / srail
        wphdd[w] = V * V * (irr[8] - irr[9]) / srail
        wz[w] = gm[T_Z - T_ROLL] + 0.5 * (irr[0] + irr[1])
        wzd[w] = gm[T_DZ - T_ROLL] * ymd + 0.5 * V * (irr[4] + irr[5])
        wzdd[w] = 0.5 * V * V * (irr[8] + irr[9])
        yrl[w] = yl
        yrr[w] = yr

    # wheelset effective coordinates in their frame's track frame; primary suspension
    qe = work[W_QE[0] : W_QE[1]]
    qe[:] = 0.0
    ve = work[W_VE[0] : W_VE[1]]
    ve[:] = 0.0
    uf = work[W_UF[0] : W_UF[1]]
    uw = work[W_UW[0] : W_UW[1]]
    vf = work[W_VF[0] : W_VF[1]]
    vw = work[W_VW[0] : W_VW[1]]
    FyW = work[W_FYW[0] : W_FYW[1]]
    FyW[:] = 0.0
    FzW = work[W_FZW[0] : W_FZW[1]]
    FzW[:] = 0.0
    MxW = work[W_MXW[0] : W_MXW[1]]
    MxW[:] = 0.0
    MzW = work[W_MZW[0] : W_MZW[1]]
    MzW[:] = 0.0
    p_box = (0.125 * mc + 0.25 * mf) * g
    dzf = r0 - hf
    for w in range(4):
        f = w // 2
        of = 5 + 5 * f
        d = xb[3 + w] - xb[1 + f]
        kb = 0.5 * (kap[3 + w] + kap[1 + f])
        dkb = 0.5 * (dkap[3 + w] + dkap[1 + f])
        qe[0] = q[15 + 2 * w] + 0.5 * kb * d * d
        qe[1] = wz[w]
        qe[2] = wph[w] + pht[3 + w] - pht[1 + f]
        qe[3] = 0.0
        qe[4] = q[16 + 2 * w] + kb * d
        ve[0] = v[15 + 2 * w] + 0.5 * V * dkb * d * d
        ve[1] = wzd[w]
        ve[2] = wphd[w] + V * (dpht[3 + w] - dpht[1 + f])
        ve[3] = 0.0
        ve[4] = v[16 + 2 * w] + V * dkb * d
        for side in range(2):
            dy = P[Par.d_p] if side == 0 else -P[Par.d_p]
            _disp(q, of, d, dy, dzf, uf)
            _disp(v, of, d, dy, dzf, vf)
            _disp(qe, 0, 0.0, dy, 0.0, uw)
            _disp(ve, 0, 0.0, dy, 0.0, vw)
            fx = P[Par.K_px] * (uf[0] - uw[0])
            fy = P[Par.K_py] * (uf[1] - uw[1])
            fz = P[Par.K_pz] * (uf[2] - uw[2]) + P[Par.C_pz] * (vf[2] - vw[2])
            # on the frame: -(f) plus the preload p_box upward; lever arm of the preload turns with it
            _apply(Q, of, d, dy, dzf, -fx, -fy, -fz + p_box)
            Q[of + 2] += -dzf * q[of + 2] * p_box
            Q[of + 3] += -dzf * q[of + 3] * p_box
            # on the wheelset: +f, preload downward
            FyW[w] += fy
            FzW[w] += fz - p_box
            MxW[w] += dy * (fz - p_box)
            MzW[w] += -dy * fx

    # secondary suspension, frame f below the carbody
    uc = work[W_UC[0] : W_UC[1]]
    vc = work[W_VC[0] : W_VC[1]]
    p_as = 0.25 * mc * g
    for f in range(2):
        of = 5 + 5 * f
        d = xb[1 + f]
        kb = 0.5 * (kap[0] + kap[1 + f])
        dkb = 0.5 * (dkap[0] + dkap[1 + f])
        for j in range(5):
            qe[j] = q[of + j]
            ve[j] = v[of + j]
        qe[0] += 0.5 * kb * d * d
        qe[2] += pht[1 + f] - pht[0]
        qe[4] += kb * d
        ve[0] += 0.5 * V * dkb * d * d
        ve[2] += V * (dpht[1 + f] - dpht[0])
        ve[4] += V * dkb * d
        # air springs (frame coordinates qe are in the carbody's track frame; forces are applied to the
        # frame in its own frame, the small rotation between them being neglected)
        dzc = P[Par.h_as] - hcg
        dzb = P[Par.h_as] - hf
        for side in range(2):
            dy = P[Par.d_s] if side == 0 else -P[Par.d_s]
            _disp(q, 0, d, dy, dzc, uc)
            _disp(v, 0, d, dy, dzc, vc)
            _disp(qe, 0, 0.0, dy, dzb, uf)
            _disp(ve, 0, 0.0, dy, dzb, vf)
            fx = P[Par.K_sx] * (uc[0] - uf[0])
            fy = P[Par.K_sy] * (uc[1] - uf[1])
            fz = P[Par.K_sz] * (uc[2] - uf[2]) + P[Par.C_sz] * (vc[2] - vf[2])
            _apply(Q, of, 0.0, dy, dzb, fx, fy, fz - p_as)
            Q[of + 2] += dzb * q[of + 2] * p_as
            Q[of + 3] += dzb * q[of + 3] * p_as
            _apply(Q, 0, d, dy, dzc, -fx, -fy, -fz + p_as)
            Q[2] += -dzc * q[2] * p_as
            Q[3] += -dzc * q[3] * p_as
        # anti-roll bar
        m_arb = P[Par.K_arb] * (q[2] - qe[2])
        Q[of + 2] += m_arb
        Q[2] -= m_arb
        # yaw dampers (Maxwell), longitudinal
        dzc = P[Par.h_yd] - hcg
        dzb = P[Par.h_yd] - hf
        for side in range(2):
            dy = -P[Par.d_yd] if side == 0 else P[Par.d_yd]
            _disp(q, 0, d, dy, dzc, uc)
            _disp(qe, 0, 0.0, dy, dzb, uf)
            u = uc[0] - uf[0]
            k = 2 * f + side
            F = maxwell_force(u, xd0[k], gd0[k], hc, P[Par.K_ncsx], P[Par.C_sx], P[Par.Fb_sx], P[Par.C2_sx])
            xd_new[k] = u - F / P[Par.K_ncsx]
            gd_new[k] = maxwell_velocity(F, P[Par.C_sx], P[Par.Fb_sx], P[Par.C2_sx])
            _apply(Q, of, 0.0, dy, dzb, F, 0.0, 0.0)
            _apply(Q, 0, d, dy, dzc, -F, 0.0, 0.0)
        # lateral damper (Maxwell)
        dzc = P[Par.h_ld] - hcg
        dzb = P[Par.h_ld] - hf
        _disp(q, 0, d, 0.0, dzc, uc)
        _disp(qe, 0, 0.0, 0.0, dzb, uf)
        u = uc[1] - uf[1]
        k = 4 + f
        F = maxwell_force(u, xd0[k], gd0[k], hc, P[Par.K_sy_series], P[Par.C_sy], P[Par.Fb_sy], P[Par.C2_sy])
        xd_new[k] = u - F / P[Par.K_sy_series]
        gd_new[k] = maxwell_velocity(F, P[Par.C_sy], P[Par.Fb_sy], P[Par.C2_sy])
        F *= P[Par.n_ld]
        _apply(Q, of, 0.0, 0.0, dzb, 0.0, F, 0.0)
        _apply(Q, 0, d, 0.0, dzc, 0.0, -F, 0.0)
        # lateral bump stop
        dzc = P[Par.h_bs] - hcg
        dzb = P[Par.h_bs] - hf
        _disp(q, 0, d, 0.0, dzc, uc)
        _disp(qe, 0, 0.0, 0.0, dzb, uf)
        F = bump_force(uc[1] - uf[1], P)
        _apply(Q, of, 0.0, 0.0, dzb, 0.0, F, 0.0)
        _apply(Q, 0, d, 0.0, dzc, 0.0, -F, 0.0)

    # wheel-rail forces; the contact positions on the rails only for the per-point channels
    sr = work[W_SR[0] : W_SR[1]]
    nmin = 1e30
    for w in range(4):
        i = 3 + w
        geff = g * math.cos(pht[i]) - V * V * kap[i] * math.sin(pht[i])
        fz_need = mw * (wzdd[w] + geff) - FzW[w]
        # gyroscopic couples of the spinning axle (spin omega about +y, solved by wheelset_forces):
        # Euler's equations give M_x = I_x phi_dd - I_y omega Omega_z and M_z = I_z psi_dd + I_y omega phi_dot
        gyro = P[Par.Iy_w] * (V * kap[i] + v[16 + 2 * w])
        mx_need = P[Par.Ix_w] * wphdd[w] - MxW[w]
        for j in range(N_SIDE_ROWS):
            gl[j] = GL[w * N_SIDE_ROWS + j]
            gr[j] = GR[w * N_SIDE_ROWS + j]
        if points:
            _lookup(T, T_SRAIL, T_SRAIL + 2, tmeta, yrl[w], sr[0:2])
            _lookup(T, T_SRAIL + 2, T_SRAIL + 4, tmeta, yrr[w], sr[2:4])
        fy, mz, nm, omega = wheelset_forces(
            inp,
            V,
            gl,
            gr,
            sr,
            yrl[w],
            yrr[w],
            v[15 + 2 * w],
            q[16 + 2 * w],
            v[16 + 2 * w],
            wphd[w],
            kap[i],
            fz_need,
            mx_need,
            gyro,
            wphdd[w],
            aux,
            2 * w,
            work[W_WR[0] : W_WR[1]],
        )
        nmin = min(nmin, nm)
        Q[15 + 2 * w] = FyW[w] + fy
        Q[16 + 2 * w] = MzW[w] + mz - P[Par.Iy_w] * omega * wphd[w]

    # accelerations
    for j in range(N_DOF):
        dxdt[j] = v[j]
    for b in range(3):
        o = 5 * b
        if b == 0:
            m, ix, iy, iz = mc, P[Par.Ix_c], P[Par.Iy_c], P[Par.Iz_c]
        else:
            m, ix, iy, iz = mf, P[Par.Ix_f], P[Par.Iy_f], P[Par.Iz_f]
        cph = math.cos(pht[b])
        sph = math.sin(pht[b])
        dxdt[N_DOF + o] = Q[o] / m - (V * V * kap[b] * cph + g * sph)
        dxdt[N_DOF + o + 1] = Q[o + 1] / m - (g * cph - V * V * kap[b] * sph)
        dxdt[N_DOF + o + 2] = Q[o + 2] / ix
        dxdt[N_DOF + o + 3] = Q[o + 3] / iy
        dxdt[N_DOF + o + 4] = Q[o + 4] / iz - V * V * dkap[b]
    for w in range(4):
        i = 3 + w
        cph = math.cos(pht[i])
        sph = math.sin(pht[i])
        dxdt[N_DOF + 15 + 2 * w] = Q[15 + 2 * w] / mw - (V * V * kap[i] * cph + g * sph)
        dxdt[N_DOF + 16 + 2 * w] = Q[16 + 2 * w] / P[Par.Iz_w] - V * V * dkap[i]
    work[W_NMIN] = nmin
    return status


@njit(cache=True, error_model="numpy")
def rhs_plain(t, x, inp):
    """The same right-hand side with the Maxwell damper displacements as ordinary states (x has N_STATE +
    N_DAMP entries, layout.FULL_STATE_NAMES; their derivatives are the damper velocities of the element
    forces F = K (u - x_d)): for a general-purpose ODE solver and for the linearisation."""
    n = N_STATE
    dxdt = np.empty(n + N_DAMP)
    xd0 = x[n:].copy()
    gd0 = np.zeros(N_DAMP)
    xd_new = np.empty(N_DAMP)
    gd_new = np.empty(N_DAMP)
    aux = np.empty((N_WHEELS, N_AUX))
    work = np.zeros(WORK_SIZE)
    rhs(t, x[:n], xd0, gd0, 0.0, inp, dxdt, xd_new, gd_new, aux, work)
    for k in range(N_DAMP):
        dxdt[n + k] = gd_new[k]
    return dxdt
