"""The kernels' inputs as one bundle (:class:`KernelInputs`, a named tuple of arrays that numba passes as
one argument) and the speed along a run.

A design is packed once per scenario setup, by :func:`build_inputs`; the same bundle serves the step choice
(bogiesim.vehicle.stepchoice), the linearisation (bogiesim.vehicle.linearise) and the run
(bogiesim.vehicle.run.simulate_inputs). The creep table is an explicit argument of the setup.

Speed (docs/physics.md §4): the vehicle runs at a prescribed speed V(t), no longitudinal dynamics. The
speed table has one row per constant-acceleration segment (layout.SP_*: start time, start distance, start
speed, acceleration); within a segment V = v0 + a tau and the distance of the vehicle centre is
s = s0 + v0 tau + a tau^2 / 2 (tau = t - t0), exact. A constant speed is one segment with a = 0, so that
s = x_start + V t to the bit. A speed given over distance, (x_k, v_k), is taken as constant acceleration
between the knots (V^2 linear in distance: a = (v1^2 - v0^2) / (2 (x1 - x0)), duration 2 (x1 - x0) /
(v0 + v1)), constant after the last knot. The quasi-static moving-frame loads use V(t); the longitudinal
inertia of a speed change (traction, braking) is not modelled.
"""

from __future__ import annotations

from collections import namedtuple

import numpy as np

from ..errors import ConfigError, check_range
from .layout import N_COUNTERS, N_SP, N_TRK, SP_ACC, SP_S, SP_T, SP_V, TRK_DX, TRK_RAIL, TRK_X0
from .params import LAW_LINEAR_CONST, MAX_SPEED, VehicleParams, make_law_vector, pack

#: Everything the right-hand side reads. P: parameter vector (params.Par); cdata: creep-law data
#: (params.make_law_vector); ctab, cgrid: tabulated FASTSIM (bogiesim.contact.creep.table); T, tmeta:
#: wheel-rail table transposed to (shift, row layout.T_*) (kernel_table), and [y0, dy, n, y_max];
#: IRR: irregularity rows (layout.I_*); trk: layout.TRK_*; LXB, LKB, LHB: track layout break points
#: (bogiesim.track.layout); speed: speed table (layout.SP_*); counts: event counters (layout.K_*, float64,
#: incremented by the kernels).
KernelInputs = namedtuple("KernelInputs", "P cdata ctab cgrid T tmeta IRR trk LXB LKB LHB speed counts")


def _check_speed(name: str, v: float) -> float:
    return check_range(name, v, 0.0, MAX_SPEED, lo_open=True)


def speed_table(speed, x_start: float = 0.0) -> np.ndarray:
    """The kernel's speed table (rows layout.SP_*) for ``speed``: a constant (m/s), or knots over distance
    ``(x, v)`` (two sequences: vehicle-centre distance in m, strictly increasing, starting at or before
    ``x_start``; speeds in m/s), constant acceleration between knots (module docstring). Every speed must
    lie in (0, params.MAX_SPEED] m/s."""
    if np.ndim(speed) == 0:
        row = np.zeros((1, N_SP))
        row[0, SP_S] = float(x_start)
        row[0, SP_V] = _check_speed("speed (m/s)", float(speed))
        return row
    try:
        xk, vk = (np.asarray(a, dtype=float) for a in speed)
    except (TypeError, ValueError):
        msg = f"speed must be a number (m/s) or knots (x, v) over distance, got {speed!r}"
        raise ConfigError(msg) from None
    if xk.ndim != 1 or xk.shape != vk.shape or xk.size < 1:
        raise ConfigError(f"speed knots: x and v must be 1-d of one length >= 1, got {xk.shape}, {vk.shape}")
    if np.any(np.diff(xk) <= 0) or not np.all(np.isfinite(xk)):
        raise ConfigError(f"speed knots: distances x = {xk.tolist()} m must be finite and increasing")
    for i, v in enumerate(vk):
        _check_speed(f"speed knot {i} (m/s)", v)
    if xk[0] > x_start:
        raise ConfigError(f"speed knots start at x = {xk[0]:g} m, after the run's start at {x_start:g} m")
    # the segment that contains x_start starts there, at the speed of V^2 linear in distance
    i0 = int(np.searchsorted(xk, x_start, side="right"))
    v_start = vk[-1]
    if i0 < xk.size:
        x0, x1 = xk[i0 - 1], xk[i0]
        v_start = np.sqrt(vk[i0 - 1] ** 2 + (vk[i0] ** 2 - vk[i0 - 1] ** 2) * (x_start - x0) / (x1 - x0))
    xs = np.concatenate(([x_start], xk[i0:]))
    v = np.concatenate(([v_start], vk[i0:]))
    rows = np.zeros((xs.size, N_SP))
    t = 0.0
    for k in range(xs.size):
        rows[k, SP_T] = t
        rows[k, SP_S] = xs[k]
        rows[k, SP_V] = v[k]
        if k + 1 < xs.size:
            dx = xs[k + 1] - xs[k]
            rows[k, SP_ACC] = (v[k + 1] ** 2 - v[k] ** 2) / (2.0 * dx)
            t += 2.0 * dx / (v[k] + v[k + 1])
    return rows


def creep_table_for(params: VehicleParams):
    """The creep table ``params.creep_law`` needs: the tabulated FASTSIM for the default law (code 0, per
    Poisson ratio), an empty table for the others (which do not read it)."""
    from ..contact.creep import LAW_CODES
    from ..contact.creep.table import empty_table, get_creep_table

    if params.creep_law not in (LAW_LINEAR_CONST, *LAW_CODES.values()):
        raise ConfigError(f"vehicle.creep_law = {params.creep_law} is not a known creep-law code")
    if params.creep_law == 0:
        return get_creep_table(nu=params.nu)
    return empty_table()


def kernel_table(T) -> np.ndarray:
    """The wheel-rail table (rows layout.T_*, one column per shift) as the kernels read it: transposed to
    (shift, row), C-contiguous, so that model._lookup reads two adjacent stretches of memory."""
    return np.ascontiguousarray(np.asarray(T, dtype=np.float64).T)


def build_inputs(params: VehicleParams, speed, wr, track, creep_table, x_start: float = 0.0) -> KernelInputs:
    """The bundle for vehicle ``params`` at ``speed`` (m/s, or knots over distance: :func:`speed_table`) on
    wheel-rail arrays ``wr`` (run.table_arrays) and track ``track`` (run.track_input), the vehicle centre
    starting at track distance ``x_start`` (m). ``creep_table``: a bogiesim.contact.creep.table.CreepTable
    (:func:`creep_table_for` gives the one the creep law needs)."""
    from ..contact.creep import LAW_CODES

    if params.creep_law not in (LAW_LINEAR_CONST, *LAW_CODES.values()):
        raise ConfigError(f"vehicle.creep_law = {params.creep_law} is not a known creep-law code")
    if creep_table is None:
        raise ConfigError("build_inputs: creep_table is required (inputs.creep_table_for(params) gives it)")
    trk = np.zeros(N_TRK)
    trk[TRK_X0] = track.x0
    trk[TRK_DX] = track.dx
    trk[TRK_RAIL] = track.rail_distance
    return KernelInputs(
        pack(params),
        make_law_vector(params),
        creep_table.data,
        creep_table.grid,
        kernel_table(wr.T),
        wr.meta,
        track.IRR,
        trk,
        track.LXB,
        track.LKB,
        track.LHB,
        speed_table(speed, x_start),
        np.zeros(N_COUNTERS),
    )


def with_speed(inputs: KernelInputs, speed, x_start: float = 0.0) -> KernelInputs:
    """The same bundle at another speed (or speed profile) and start distance; fresh counters."""
    return inputs._replace(speed=speed_table(speed, x_start), counts=np.zeros(N_COUNTERS))
