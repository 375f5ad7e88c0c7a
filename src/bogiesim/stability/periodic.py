"""Periodic orbits (limit cycles) by shooting, their Floquet multipliers, and their continuation in a
parameter (the speed): the stable and the unstable periodic branch and the fold between them exactly, where
brute-force runs only bracket the fold (docs/physics.md §10, §11).

Shooting (Seydel, *Practical Bifurcation and Stability Analysis*, 3rd ed., 2010, §7.3; Kuznetsov,
*Elements of Applied Bifurcation Theory*, 3rd ed., 2004, §10.3). A T-periodic orbit of the autonomous
system x' = f(x, p) through x0 solves Φ(x0, T, p) - x0 = 0, Φ the flow over time T. The system is
autonomous, so every point of the orbit solves it: one phase condition makes Newton's system square. Here
it is a Poincaré section, x0[k] = 0 for a chosen state k (for the vehicle the wheelset-0 lateral velocity:
the orbit starts at a turning point of the leading wheelset's lateral motion). Unknowns (x0, T), n + 1
equations

    G(x0, T) = [ (Φ(x0, T) - x0) / s ;  x0[k] / s[k] ] = 0,

scaled componentwise by the state scale s (so the residual is dimensionless; convergence when
max |G| <= ``tol``).

Flow: a fixed-step integrator with a number of steps n fixed during each Newton solve (h = T / n moves with
T, so Φ is a smooth function of T); n = ceil(T / h_max) is chosen again at each continuation point. The
flow is any callable ``flow(x, T, p, n) -> x(T)`` (the vehicle's: :class:`VehicleFlow`, the project's
numba RK4 kernel; the tests': RK4 on a normal form), raising :class:`FlowError` when the integration leaves
its domain.

Sensitivities: the monodromy matrix M = ∂Φ/∂x0 and ∂Φ/∂T, ∂Φ/∂p by central differences of the flow, column
j with the step ``eps`` s[j] (2 (n + 2) flows per Jacobian; second-order accurate, truncation ~ eps² and
round-off ~ 1e-16 / eps relative, balanced near eps ~ 1e-5 of the scale). Newton: full steps while they
reduce max |G|, otherwise halved (backtracking, at most MAX_HALVINGS); within a continuation step the
Jacobian of the previous point is reused (chord Newton, one flow per iteration) until the residual falls
by less than a factor CHORD_RATE per iteration, when it is recomputed. Failure (the integration leaves its
domain, the iteration cap, or no decrease after the halvings: a stagnating residual) returns the last
iterate with ``converged=False`` and the reason, never a silent NaN.

Floquet multipliers: the eigenvalues of M at the converged orbit. One of them is the trivial multiplier 1
(the flow's own direction f(x0) is carried into itself: it is identified as the multiplier whose
eigenvector is most nearly parallel to f(x0) = ∂Φ/∂T, not the one nearest 1, which can be a slowly
decaying mode); with a fixed-step integrator it is 1 only up to
the integrator's and the differences' errors, so |μ_trivial - 1| is the accuracy check of each point (and
a solution whose flow direction ∂Φ/∂T vanishes is not an orbit but an equilibrium, which solves G = 0 for
any T: marked not converged; an orbit without a multiplier within TRIVIAL_TOL of 1 is kept, its reason
saying that its monodromy matrix is unreliable, and its stability is unresolved). The
orbit is stable (orbitally, asymptotically) when every other multiplier has |μ| < 1 (Kuznetsov 2004, §1.5).
Where the flow is not smooth (flange contact, contact-point jumps) the differences no longer estimate a
derivative and the multipliers depend on the step: the monodromy matrix is computed a second time with a
step CHECK_EPS_FACTOR times larger, and the verdict counts as resolved (``stability_resolved``) only when
the largest non-trivial |μ| agrees within RESOLVED_SPREAD, the trivial multiplier is within
RESOLVED_TRIVIAL of 1 and |μ| - 1 exceeds both errors (the second matrix costs another 2 (n + 2) flows).

Start (vehicle, :func:`section_start`): a settled brute-force state is integrated to a maximum of the
leading wheelset's lateral displacement and then put exactly on the section by one RK4 step of bisected
length (:func:`_onto_section`), so that Newton starts from a point of the orbit and needs no phase shift:
on the non-smooth flow of the real contact tables a finite-difference Jacobian cannot even carry out that
shift (started a step off the section, Newton stagnated at 1e-3-1e-1 on most cycles, flange cycles
included; from the section it converges on many of them).

Continuation: pseudo-arclength (Keller; Seydel 2010, §4.5) in the scaled unknowns ξ = (x0 / s, T / T_s,
p / p_s): predictor ξ + ds t along the unit tangent t (the null vector of the (n + 1) x (n + 2) Jacobian
of G in ξ, its sign kept along the branch), corrector Newton on G with the extra equation
t · (ξ - ξ_pred) = 0, so the branch turns around a fold (where ∂p/∂ξ changes sign) without a singular
system. Step ds grows by STEP_GROW after an easy step and halves after a failed one, or after one whose
corrector moved farther than MAX_CORRECTION ds from its predictor or whose tangent turned by more than
arccos(MIN_TANGENT_COS) (so that a step cannot jump across the fold onto the other branch), down to
``ds_min``. A ``deadline`` (wall clock) ends a branch before its next corrector.

The workflow's job (:func:`periodic_job`, :class:`PeriodicSettings`): from the brute-force cycles of one
design on one pair (bogiesim.stability.bifurcation.cycle_starts) a branch toward lower and one toward
higher speed, with a point budget per branch and a wall-time cap per job, every point's Floquet verdict and
a converged/reason column.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from ..errors import ConfigError, check_range
from . import _vehicle

MAX_HALVINGS = 6  # backtracking halvings of a Newton step before the residual counts as stagnating
CHORD_RATE = 0.3  # a reused (chord) Jacobian is recomputed when the residual falls by less than this
STEP_GROW = 1.4  # continuation step growth after a corrector that converged in <= EASY_ITERATIONS
EASY_ITERATIONS = 4
FD_EPS = 1e-5  # central-difference step as a fraction of each unknown's scale (module docstring)
TOL = 1e-7  # max |G| (scaled residual) for convergence
MAX_ITER = 20
CHECK_EPS_FACTOR = 10.0  # the monodromy matrix is computed again with this times FD_EPS (stability check)
RESOLVED_TRIVIAL = 0.1  # a stability verdict counts as resolved when |mu_trivial - 1| <= this, ...
RESOLVED_SPREAD = 0.05  # ... the largest |mu| moves by at most this between the two steps, and |mu| - 1
#                         is farther from 0 than both
TRIVIAL_TOL = 0.2  # |mu_trivial - 1| above this: the monodromy matrix is unreliable (reason says so)
EQUILIBRIUM_FLOW = 1e-3  # a solution whose scaled flow direction dPhi/dT T_s / s is below this everywhere is
#                          an equilibrium (it solves G = 0 for any T), not an orbit: not converged
MAX_CORRECTION = 0.5  # a corrector that moves farther than this times the step from its predictor ...
MIN_TANGENT_COS = 0.95  # ... or a tangent that turns by more than ~18 degrees: the step is halved


class StartError(ConfigError):
    """The start orbit of a periodic branch did not converge: the message names the speed and says that the
    brute-force bracket is the answer; ``short`` is Newton's reason and residual alone."""

    def __init__(self, message: str, short: str):
        super().__init__(message)
        self.short = short


class FlowError(RuntimeError):
    """The integration of one period left its domain (a status other than ok); carries the status."""

    def __init__(self, status: str):
        self.status = status
        super().__init__(f"the flow over one period ended with status {status!r}")


@dataclass
class Orbit:
    """One shooting solution (or the last iterate of a failed one): start state ``x0`` on the section,
    period ``period`` (s), parameter ``param``, Newton ``iterations``, scaled residual max |G|, Floquet
    ``multipliers`` (the monodromy matrix's eigenvalues; empty when not converged), ``converged`` and, when
    not, ``reason``."""

    x0: np.ndarray
    period: float
    param: float
    converged: bool
    iterations: int
    residual: float
    multipliers: np.ndarray = field(default_factory=lambda: np.zeros(0, complex))
    reason: str = ""
    jac: np.ndarray | None = field(default=None, repr=False)  # scaled Jacobian of G at x0 (n+1 x n+2)
    trivial_index: int = -1  # which multiplier is the trivial one (:meth:`Shooting._finish`)
    n_steps: int = 0  # the integrator steps per period the orbit was solved with
    floquet_spread: float = math.inf  # |change of the largest non-trivial |mu|| with a 10x larger FD step

    @property
    def trivial_multiplier_error(self) -> float:
        """|μ_trivial - 1|: the accuracy check (module docstring); inf when there are no multipliers."""
        return (
            float(np.abs(self.multipliers[self.trivial_index] - 1.0)) if self.multipliers.size else math.inf
        )

    @property
    def floquet_max_abs(self) -> float:
        """Largest |μ| over the non-trivial multipliers (inf when there are none)."""
        if self.multipliers.size < 2:
            return math.inf
        return float(np.max(np.abs(np.delete(self.multipliers, self.trivial_index))))

    @property
    def stable(self) -> bool:
        return bool(self.converged and self.floquet_max_abs < 1.0)

    @property
    def stability_resolved(self) -> bool:
        """Whether :attr:`stable` can be trusted (module docstring): the trivial multiplier within
        RESOLVED_TRIVIAL of 1, the largest non-trivial |μ| the same within RESOLVED_SPREAD with a step
        CHECK_EPS_FACTOR times larger, and |μ| - 1 farther from 0 than both errors."""
        err = max(self.trivial_multiplier_error, self.floquet_spread)
        return bool(
            self.converged
            and self.trivial_multiplier_error <= RESOLVED_TRIVIAL
            and self.floquet_spread <= RESOLVED_SPREAD
            and abs(self.floquet_max_abs - 1.0) > err
        )


class Shooting:
    """Shooting for the periodic orbits of ``flow`` (module docstring): ``flow(x, T, p, n)`` the state
    after time T at parameter p in n fixed steps; ``phase_index`` the state held at zero on the section;
    ``scale`` the state scale s (same units as x); ``period_scale``, ``param_scale`` T_s, p_s of the
    arclength; ``h_max`` the largest step (n = ceil(T / h_max))."""

    def __init__(self, flow, phase_index: int, scale, h_max: float, period_scale: float = 1.0,
                 param_scale: float = 1.0, eps: float = FD_EPS, tol: float = TOL,
                 max_iter: int = MAX_ITER):  # fmt: skip
        self.flow = flow
        self.k = int(phase_index)
        self.s = np.asarray(scale, float)
        if not np.all(self.s > 0):
            raise ConfigError("shooting: every state scale must be > 0")
        self.n = self.s.size
        self.h_max = check_range("shooting step h_max [s]", h_max, 0.0, 0.01, lo_open=True)
        self.Ts = float(period_scale)
        self.ps = float(param_scale)
        self.eps = float(eps)
        self.tol = float(tol)
        self.max_iter = int(max_iter)
        self.n_flows = 0  # flows integrated so far (cost accounting)
        self.end = ""  # why the last continuation ended (:meth:`continuation`)

    # ---- the scaled system
    def steps(self, T: float) -> int:
        return max(int(math.ceil(T / self.h_max - 1e-9)), 8)

    def _phi(self, x, T, p, nst):
        self.n_flows += 1
        return self.flow(x, T, p, nst)

    def residual(self, x, T, p, nst) -> np.ndarray:
        """G(x0, T) at parameter p (module docstring), length n + 1."""
        g = np.empty(self.n + 1)
        g[: self.n] = (self._phi(x, T, p, nst) - x) / self.s
        g[self.n] = x[self.k] / self.s[self.k]
        return g

    def jacobian(self, x, T, p, nst) -> tuple[np.ndarray, np.ndarray]:
        """(Jξ, M): the Jacobian of G with respect to ξ = (x / s, T / T_s, p / p_s), n + 1 by n + 2, by
        central differences, and the monodromy matrix M = ∂Φ/∂x0 (unscaled)."""
        n = self.n
        J = np.zeros((n + 1, n + 2))
        M = np.empty((n, n))
        for j in range(n + 2):
            if j < n:
                d = self.eps * self.s[j]
                xp, xm = x.copy(), x.copy()
                xp[j] += d
                xm[j] -= d
                col = (self._phi(xp, T, p, nst) - self._phi(xm, T, p, nst)) / (2 * d)
                M[:, j] = col
                J[:n, j] = (col - (np.arange(n) == j)) * self.s[j] / self.s
                J[n, j] = self.s[j] / self.s[self.k] if j == self.k else 0.0
            elif j == n:
                d = self.eps * T
                col = (self._phi(x, T + d, p, nst) - self._phi(x, T - d, p, nst)) / (2 * d)
                J[:n, j] = col * self.Ts / self.s
            else:
                d = self.eps * max(abs(p), self.ps)
                col = (self._phi(x, T, p + d, nst) - self._phi(x, T, p - d, nst)) / (2 * d)
                J[:n, j] = col * self.ps / self.s
        return J, M

    # ---- Newton
    def _newton(self, x, T, p, nst, J, tangent=None, xi_pred=None):
        """Newton on G (tangent None: p fixed, unknowns (x, T)) or on (G, t·(ξ - ξ_pred)) (unknowns
        (x, T, p)); ``J`` a Jacobian to start from (chord) or None. Returns (x, T, p, converged,
        iterations, residual, reason)."""
        n = self.n

        def full_res(x, T, p):
            g = self.residual(x, T, p, nst)
            if tangent is None:
                return g
            xi = np.concatenate((x / self.s, [T / self.Ts, p / self.ps]))
            return np.concatenate((g, [tangent @ (xi - xi_pred)]))

        def system(J):
            if tangent is None:
                return J[:, : n + 1]
            return np.vstack((J, tangent))

        try:
            r = full_res(x, T, p)
        except FlowError as e:
            return x, T, p, False, 0, math.inf, f"flow: {e.status}"
        rn = float(np.max(np.abs(r)))
        fresh = J is None
        for it in range(1, self.max_iter + 1):
            if rn <= self.tol:
                return x, T, p, True, it - 1, rn, ""
            if J is None:
                try:
                    J, _ = self.jacobian(x, T, p, nst)
                except FlowError as e:
                    return x, T, p, False, it, rn, f"flow: {e.status}"
                fresh = True
            A = system(J)
            try:
                dz = np.linalg.solve(A, -r)
            except np.linalg.LinAlgError:
                return x, T, p, False, it, rn, "singular Newton system"
            lam, accepted = 1.0, False
            for _ in range(MAX_HALVINGS + 1):
                xn = x + lam * dz[:n] * self.s
                Tn = T + lam * dz[n] * self.Ts
                pn = p + (lam * dz[n + 1] * self.ps if tangent is not None else 0.0)
                if Tn > 0:
                    try:
                        rnew = full_res(xn, Tn, pn)
                        rnn = float(np.max(np.abs(rnew)))
                        if rnn < rn:
                            accepted = True
                            break
                    except FlowError:
                        pass
                lam *= 0.5
            if not accepted:
                if not fresh:  # a stale chord Jacobian: retry with a fresh one
                    J = None
                    continue
                return x, T, p, False, it, rn, "residual stagnates"
            if rnn > CHORD_RATE * rn and not fresh:
                J = None  # slow chord convergence: recompute at the new point
            else:
                fresh = False
            x, T, p, r, rn = xn, Tn, pn, rnew, rnn
        if rn <= self.tol:
            return x, T, p, True, self.max_iter, rn, ""
        return x, T, p, False, self.max_iter, rn, f"iteration cap ({self.max_iter})"

    def _finish(self, x, T, p, ok, it, rn, reason, nst) -> Orbit:
        """The Orbit, with the monodromy matrix and the scaled Jacobian at the converged point (with the
        same ``nst`` steps per period as its Newton solve)."""
        if not ok:
            return Orbit(x, T, p, False, it, rn, reason=reason, n_steps=nst)
        try:
            J, M = self.jacobian(x, T, p, nst)
        except FlowError as e:
            return Orbit(x, T, p, False, it, rn, reason=f"flow: {e.status} (monodromy)", n_steps=nst)
        if not np.all(np.isfinite(M)):
            return Orbit(x, T, p, False, it, rn, reason="non-finite monodromy matrix", n_steps=nst)
        mu, ti = self._multipliers(J, M)
        o = Orbit(x, T, p, True, it, rn, mu, jac=J, trivial_index=ti, n_steps=nst)
        eps, self.eps = self.eps, self.eps * CHECK_EPS_FACTOR
        try:
            J2, M2 = self.jacobian(x, T, p, nst)
            if np.all(np.isfinite(M2)):
                mu2, ti2 = self._multipliers(J2, M2)
                o2 = Orbit(x, T, p, True, it, rn, mu2, trivial_index=ti2)
                o.floquet_spread = abs(o2.floquet_max_abs - o.floquet_max_abs)
        except FlowError:
            pass  # floquet_spread stays inf: the verdict is not resolved
        finally:
            self.eps = eps
        if float(np.max(np.abs(J[: self.n, self.n]))) < EQUILIBRIUM_FLOW:
            o.converged = False
            o.reason = (
                f"no trivial multiplier (|mu - 1| >= {o.trivial_multiplier_error:.3g}): collapsed onto an "
                "equilibrium (the flow does not move the solution)"
            )
        elif o.trivial_multiplier_error > TRIVIAL_TOL:
            o.reason = (
                f"no trivial multiplier (|mu - 1| >= {o.trivial_multiplier_error:.3g}): an orbit whose "
                "monodromy matrix is unreliable (non-smooth flow), stability unresolved"
            )
        return o

    def _multipliers(self, J, M):
        """(multipliers, index of the trivial one): the trivial multiplier is the one whose eigenvector is
        the flow direction f(x0), which is the column dPhi/dT of J (f(Phi(x0)) = f(x0) on the orbit); angles
        in the scaled norm. The multiplier nearest 1 can instead be a slowly decaying mode (|mu| ~ 0.97)."""
        mu, vec = np.linalg.eig(M)
        fdir = J[: self.n, self.n] / self.Ts
        vs = vec / self.s[:, None]
        cos = np.abs(fdir @ vs) / (np.linalg.norm(vs, axis=0) * max(np.linalg.norm(fdir), 1e-300))
        return mu, int(np.argmax(cos))

    def solve(self, x0, T0, p) -> Orbit:
        """The periodic orbit at fixed parameter ``p`` from the guess (x0, T0) (x0 near the section)."""
        x0 = np.asarray(x0, float).copy()
        nst = self.steps(T0)
        return self._finish(*self._newton(x0, float(T0), float(p), nst, None), nst)

    # ---- continuation
    def tangent(self, orbit: Orbit, previous=None) -> np.ndarray:
        """Unit tangent of the branch at a converged ``orbit`` in ξ (its Jacobian's null vector), oriented
        along ``previous`` (a tangent) when given, else toward decreasing parameter."""
        _, _, vt = np.linalg.svd(orbit.jac)
        t = vt[-1]
        t = t / np.linalg.norm(t)
        if previous is not None:
            return t if t @ previous >= 0 else -t
        return t if t[-1] <= 0 else -t

    def xi(self, o: Orbit) -> np.ndarray:
        return np.concatenate((o.x0 / self.s, [o.period / self.Ts, o.param / self.ps]))

    def from_xi(self, xi):
        return xi[: self.n] * self.s, xi[self.n] * self.Ts, xi[self.n + 1] * self.ps

    def continuation(self, start: Orbit, p_range, ds: float = 2.0, ds_min: float = 0.05, ds_max: float = 10.0,
                     max_points: int = 60, stop=None, direction=None, progress=None,
                     deadline=None):  # fmt: skip
        """Pseudo-arclength continuation from the converged orbit ``start`` (module docstring), first
        toward decreasing p (or along ``direction``, a tangent), until p leaves ``p_range`` (that orbit is
        not kept), ``stop(orbit)`` is true, ``max_points`` orbits are found, or the step falls below
        ``ds_min`` (the last failed corrector is then returned as a point with converged False).
        ``progress(i, orbit, ds)`` is called after each point; ``deadline`` (a time.perf_counter() value)
        ends the branch before the next corrector once passed. Returns the list of orbits, ``start`` first;
        ``self.end`` says why the branch ended ("point budget", "speed range", "stop", "Newton failed",
        "wall-time cap")."""
        if not start.converged:
            raise ConfigError(f"continuation needs a converged start orbit ({start.reason})")
        lo, hi = p_range
        pts = [start]
        t = self.tangent(start, direction)
        J = start.jac
        self.end = "point budget"
        while len(pts) < max_points:
            if deadline is not None and time.perf_counter() > deadline:
                self.end = "wall-time cap"
                break
            cur = pts[-1]
            xi0 = self.xi(cur)
            xi_pred = xi0 + ds * t
            x, T, p = self.from_xi(xi_pred)
            nst = self.steps(cur.period)
            res = self._newton(x, T, p, nst, J, t, xi_pred)
            ok, it = res[3], res[4]
            o = self._finish(*res, nst) if ok else None
            if o is None or not o.converged:
                if ds / 2 >= ds_min:
                    ds /= 2
                    continue
                if o is None:
                    o = Orbit(res[0], res[1], res[2], False, it, res[5], reason=res[6], n_steps=nst)
                failed = o
                pts.append(failed)
                self.end = "Newton failed"
                if progress:
                    progress(len(pts) - 1, failed, ds)
                break
            t_new = self.tangent(o, t)
            # step control: the corrector must stay near its predictor and the tangent turn little, or
            # the step is halved (so that it cannot jump across a fold onto the other branch)
            jump = np.linalg.norm(self.xi(o) - xi_pred) > MAX_CORRECTION * ds or t_new @ t < MIN_TANGENT_COS
            if jump and ds / 2 >= ds_min:
                ds /= 2
                continue
            if not (lo <= o.param <= hi):
                self.end = "speed range"
                break
            t = t_new
            J = o.jac
            pts.append(o)
            if progress:
                progress(len(pts) - 1, o, ds)
            if it <= EASY_ITERATIONS:
                ds = min(ds * STEP_GROW, ds_max)
            if stop is not None and stop(o):
                self.end = "stop"
                break
        return pts


def fold_speed(branch: pd.DataFrame) -> dict:
    """The fold of a periodic branch (:func:`periodic_branch`): the lowest speed of its converged points,
    refined by a parabola V(A) through that point and its neighbours along the branch (V is quadratic in
    the amplitude A at a fold). Returns ``speed_m_per_s``, ``speed_kmh``, ``amplitude_m`` and
    ``turned`` (whether the branch turned there: points on both sides with larger speed; False means the
    lowest speed is an end of the branch, not a fold), or None values when no point converged."""
    d = branch[branch["converged"]].reset_index(drop=True)
    if d.empty:
        return {"speed_m_per_s": None, "speed_kmh": None, "amplitude_m": None, "turned": False}
    i = int(d["speed_m_per_s"].idxmin())
    v, a = d["speed_m_per_s"].to_numpy(), d["amplitude_m"].to_numpy()
    turned = 0 < i < len(d) - 1
    vf, af = float(v[i]), float(a[i])
    if turned:
        c = np.polyfit(a[i - 1 : i + 2], v[i - 1 : i + 2], 2)
        if c[0] > 0:
            a_star = -c[1] / (2 * c[0])
            if min(a[i - 1 : i + 2]) <= a_star <= max(a[i - 1 : i + 2]):
                vf, af = float(np.polyval(c, a_star)), float(a_star)
    return {"speed_m_per_s": vf, "speed_kmh": vf * 3.6, "amplitude_m": af, "turned": bool(turned)}


# ---- the vehicle


def _index(name: str) -> int:
    return _vehicle.state_names("states").index(name)


PHASE_STATE = "ws0.y_dot"  # the section: the leading wheelset's lateral velocity is zero (a turning point)
AMPLITUDE_STATE = "ws0.y"
POSITION_SCALE = 1e-3  # m or rad: the state scale of positions and damper displacements
SETTLE_DURATION = 30.0  # s, default brute-force settling run of :func:`branch_for_design`
PROBE_DURATION = 4.0  # s, run from a settled state to find its period and a turning point
BRANCH_COLUMNS = ("speed_m_per_s", "speed_kmh", "amplitude_m", "period_s", "frequency_hz", "floquet_max_abs",
                  "trivial_multiplier_error", "stable", "converged", "floquet_spread", "stability_resolved",
                  "iterations", "residual", "reason", "method")  # fmt: skip


class VehicleFlow:
    """The vehicle's flow on ideal straight track at constant speed: the project's numba RK4 kernel
    (bogiesim.vehicle.run.simulate_inputs, Maxwell damper states integrated exactly inside each step) over
    n steps of T / n from the full state x (N_BODY + N_DAMP). Why this integrator and not scipy's solve_ivp
    on rhs_plain: it is the integrator of the brute-force runs the orbits are compared with (same
    discretisation, so the shooting finds the orbits of the runs themselves), it runs one period of ~100-500
    steps in a few ms inside numba without a Python call per right-hand side, and its damper update is
    A-stable (docs/physics.md §4.2), while an explicit adaptive solver on rhs_plain is limited by the
    dampers' time constants and pays a Python call per evaluation. ``call(x, T, p, n)``: p the speed (m/s)."""

    def __init__(self, params, wr, creep_table=None):
        from ..vehicle.inputs import build_inputs

        self.base = build_inputs(
            params, 50.0, wr, _vehicle.track_input(), _vehicle._creep(params, creep_table)
        )
        self._v = None
        self._inp = None

    def inputs(self, speed: float):
        from ..vehicle.inputs import with_speed

        if speed != self._v:
            self._inp, self._v = with_speed(self.base, float(speed)), speed
        return self._inp

    def run(self, x, T, speed, n, channels=("y_ws0",)):
        from ..vehicle.run import simulate_inputs

        h = T / n
        return simulate_inputs(self.inputs(speed), n * h, h=h, out_dt=h, x0=x, channels=list(channels))

    def __call__(self, x, T, speed, n):
        from ..vehicle.run import simulate_inputs

        if not (0 < T / n <= 0.01):
            raise FlowError("step outside (0, 10 ms]")
        h = T / n
        r = simulate_inputs(self.inputs(speed), n * h, h=h, out_dt=n * h, x0=x, channels=["y_ws0"])
        if r.status != "ok" or not np.all(np.isfinite(r.x_end)):
            raise FlowError(r.status)
        return r.x_end

    def amplitude(self, x, T, speed, n) -> float:
        """Wheelset-0 lateral amplitude (half peak-to-peak, m) over one period from x."""
        r = self.run(x, T, speed, n)
        return 0.5 * float(np.ptp(r.channel("y_ws0")))


def vehicle_scale(period: float) -> np.ndarray:
    """State scale s of the vehicle (module docstring): POSITION_SCALE on positions and damper
    displacements, POSITION_SCALE 2π / period on velocities (the velocity of a motion of that size)."""
    s = np.full(_vehicle.N_BODY + _vehicle.N_DAMP, POSITION_SCALE)
    s[_vehicle.N_DOF : _vehicle.N_BODY] *= 2 * np.pi / period
    return s


def section_start(flow: VehicleFlow, x_settled, speed: float, h_max: float,
                  duration: float = PROBE_DURATION) -> tuple[np.ndarray, float]:  # fmt: skip
    """(x0, T0): a state near the section (a maximum of the wheelset-0 lateral displacement) and the
    period estimate, from a settled state ``x_settled`` (full state) at ``speed``: a run of ``duration``
    from it recording y_ws0 every step; T0 the mean spacing of its last maxima; x0 the state at the step of
    the first maximum after the first half period. ConfigError when the run shows no oscillation."""
    n = int(round(duration / h_max))
    r = flow.run(np.asarray(x_settled, float), n * h_max, speed, n)
    if r.status != "ok":
        raise ConfigError(f"settled state at {speed:g} m/s: the probe run ended {r.status!r}")
    t, y = r.channel("t"), r.channel("y_ws0")
    pk = np.flatnonzero((y[1:-1] > y[:-2]) & (y[1:-1] >= y[2:])) + 1
    if pk.size < 3 or 0.5 * np.ptp(y) < 1e-6:
        raise ConfigError(
            f"settled state at {speed:g} m/s: no oscillation of the leading wheelset over {duration:g} s "
            f"(amplitude {0.5 * np.ptp(y) * 1e3:.3g} mm): no limit cycle to start a periodic branch from"
        )
    # refine each peak by a parabola through the three samples
    ym, y0, yp = y[pk - 1], y[pk], y[pk + 1]
    den = ym - 2 * y0 + yp
    tp = t[pk] + np.where(den != 0, 0.5 * (ym - yp) / np.where(den != 0, den, 1.0), 0.0) * h_max
    big = y[pk] > 0.5 * (y.max() + np.median(y))  # the main maxima, not secondary wiggles
    tb = tp[big]
    if tb.size < 3:
        raise ConfigError(f"settled state at {speed:g} m/s: fewer than three cycles in {duration:g} s")
    T0 = float(np.mean(np.diff(tb[-4:])))
    i0 = int(pk[big][np.searchsorted(tb, 0.5 * T0)])
    i0 = max(i0 - 1, 1)
    x_before = flow.run(np.asarray(x_settled, float), i0 * h_max, speed, i0).x_end
    return _onto_section(flow, np.asarray(x_before, float), speed, 2 * h_max), T0


def _onto_section(flow: VehicleFlow, x, speed: float, span: float) -> np.ndarray:
    """The state on the section (wheelset-0 lateral velocity zero, falling through it: a maximum) reached
    from ``x`` by one RK4 step of length tau in (0, span], tau by bisection on the sign of the velocity
    (40 halvings); ``x`` itself when the velocity does not change sign within ``span``."""
    k = _index(PHASE_STATE)

    def vel(tau):
        return flow(x, tau, speed, 1)[k]

    a, b = 1e-9 * span, span
    va, vb = vel(a), vel(b)
    if not (va > 0 >= vb):
        return x
    for _ in range(40):
        m = 0.5 * (a + b)
        if vel(m) > 0:
            a = m
        else:
            b = m
    return flow(x, 0.5 * (a + b), speed, 1)


def periodic_branch(params, wr, x_cycle, speed_start: float, speed_range, creep_table=None,
                    h_max: float = 2e-3, ds: float = 2.0, max_points: int = 60, min_amplitude: float = 2e-4,
                    tol: float = TOL, progress=None, direction: str = "down",
                    deadline=None) -> pd.DataFrame:  # fmt: skip
    """The periodic branch of vehicle ``params`` on contact ``wr`` (run.WheelRailArrays) on ideal straight
    track, continued in speed from a limit cycle through the full state ``x_cycle`` (N_BODY + N_DAMP, e.g.
    a settled brute-force run's SimResult.x_end) at ``speed_start`` (m/s), first toward lower speed
    (``direction`` "down": down the stable branch, around the fold, and back up the unstable branch toward
    the Hopf point) or higher ("up"), until the speed leaves ``speed_range`` (m/s), the amplitude falls
    below ``min_amplitude`` (m: the orbit is shrinking onto the stationary solution), ``max_points``
    points, or ``deadline`` (a time.perf_counter() value) has passed. RK4 step at most ``h_max`` (s).

    One row per point: speed_m_per_s, speed_kmh, amplitude_m (wheelset-0 lateral half peak-to-peak over
    the orbit), period_s, frequency_hz, floquet_max_abs (largest non-trivial |μ|),
    trivial_multiplier_error (|μ_trivial - 1|), stable (every non-trivial |μ| < 1), converged,
    floquet_spread (change of the largest |μ| with a 10x larger difference step), stability_resolved
    (whether ``stable`` can be trusted: module docstring; a figure should draw the stability of resolved
    rows only), iterations, residual (scaled max |G|), reason (why not converged), method "shooting". A
    point where Newton failed is a row with converged False (its amplitude from the last iterate, its
    multipliers unknown: floquet_max_abs inf) and ends the branch. ``frame.attrs``: n_flows, wall_s and
    ``end``, why the branch ended ("point budget", "speed range", "amplitude below min_amplitude",
    "Newton failed", "wall-time cap"). ConfigError when the start is not a limit cycle or the start orbit
    does not converge (the reason named)."""
    lo, hi = (check_range(f"speed range [{i}] (m/s)", v, *_vehicle_speed_bounds()) for i, v in
              enumerate(speed_range))  # fmt: skip
    if not lo < hi:
        raise ConfigError(f"speed range {speed_range} m/s: the lower bound must be below the upper")
    check_range("speed_start (m/s)", speed_start, lo, hi)
    if direction not in ("down", "up"):
        raise ConfigError(f"direction = {direction!r}: choose 'down' or 'up'")
    t0 = time.perf_counter()
    flow = VehicleFlow(params, wr, creep_table)
    x0, T0 = section_start(flow, x_cycle, speed_start, h_max)
    sh = Shooting(flow, _index(PHASE_STATE), vehicle_scale(T0), h_max, period_scale=T0, param_scale=1.0,
                  tol=tol)  # fmt: skip
    start = sh.solve(x0, T0, speed_start)
    if not start.converged:
        short = f"{start.reason}, residual {start.residual:.3g}"
        raise StartError(
            f"the limit cycle at {speed_start:g} m/s did not converge ({short}): the brute-force bracket is "
            "the answer for this case",
            short,
        )
    amp = {}

    def amplitude(o: Orbit):
        key = id(o)
        if key not in amp:
            amp[key] = flow.amplitude(o.x0, o.period, o.param, o.n_steps or sh.steps(o.period))
        return amp[key]

    def stop(o):
        return amplitude(o) < min_amplitude

    way = None if direction == "down" else np.r_[np.zeros(sh.n + 1), 1.0]
    pts = sh.continuation(start, (lo, hi), ds=ds, max_points=max_points, stop=stop, progress=progress,
                          direction=way, deadline=deadline)  # fmt: skip
    rows = []
    for o in pts:
        a = amplitude(o)  # of a failed point: its last iterate's (the run stops where it fails)
        rows.append({"speed_m_per_s": o.param, "speed_kmh": o.param * 3.6, "amplitude_m": a,
                     "period_s": o.period, "frequency_hz": 1.0 / o.period,
                     "floquet_max_abs": o.floquet_max_abs,
                     "trivial_multiplier_error": o.trivial_multiplier_error, "stable": o.stable,
                     "converged": o.converged, "floquet_spread": o.floquet_spread,
                     "stability_resolved": o.stability_resolved,
                     "iterations": o.iterations, "residual": o.residual,
                     "reason": o.reason, "method": "shooting"})  # fmt: skip
    out = pd.DataFrame(rows, columns=list(BRANCH_COLUMNS))
    end = {"stop": "amplitude below min_amplitude"}.get(sh.end, sh.end)
    out.attrs.update(n_flows=sh.n_flows, wall_s=time.perf_counter() - t0, end=end)
    return out


def _vehicle_speed_bounds():
    from .linear import SPEED_RANGE

    return SPEED_RANGE


def branch_for_design(params, wr, speed_range, x_settled=None, creep_table=None, h_max: float = 2e-3,
                      settle_duration: float = SETTLE_DURATION, **kw) -> pd.DataFrame:  # fmt: skip
    """The workflow's one call: the periodic branch (:func:`periodic_branch`) of a design's ``params`` on
    a pair's contact ``wr`` over the config's ``speed_range`` (m/s), started at its top speed from
    ``x_settled`` (the full end state of a large-kick brute-force run there; None: such a run of
    ``settle_duration`` s from .bifurcation.kick_state(KICK_LARGE) is made here). A top
    speed without a limit cycle (the run settles on the stationary solution or leaves the table) or a start
    orbit that does not converge gives a table with no rows and ``attrs["reason"]`` saying why.
    ``progress(i, orbit, ds)``: called after each point (for the job's log: done/``max_points``, rate).

    Cost (benchmarks/periodic.py, design D on WW-SR, 2 cores shared by ~10 processes): one period 3-5 ms
    (56 RK4 steps), one monodromy matrix 0.4-0.65 s (108 flows), a branch of 40 points (120 down to 95
    m/s, continuation steps of ~0.5-2 m/s) 96 s with 23 900 flows, ~2.4 s per point (each point's two
    monodromy matrices are 216 of its ~600 flows), against 17 s for a brute-force sweep of 14 runs of
    30 s (ratio 5.6); the cost grows with the number of points (``max_points``), i.e. with the speed
    range."""
    from .bifurcation import KICK_LARGE, kick_state

    v_top = float(speed_range[1])
    t0 = time.perf_counter()
    if x_settled is None:
        r = _vehicle.simulate(params, v_top, wr, _vehicle.track_input(), settle_duration, h=h_max,
                              out_dt=0.05, x0=kick_state(KICK_LARGE), creep_table=creep_table,
                              channels=["y_ws0"])  # fmt: skip
        if r.status != "ok":
            return _empty(f"large-kick run at {v_top:g} m/s ended {r.status!r}")
        x_settled = r.x_end
    try:
        out = periodic_branch(params, wr, x_settled, v_top, speed_range, creep_table=creep_table, h_max=h_max,
                              **kw)  # fmt: skip
    except ConfigError as e:
        return _empty(str(e))
    out.attrs["wall_s"] = time.perf_counter() - t0
    out.attrs["reason"] = ""
    return out


def _empty(reason: str) -> pd.DataFrame:
    out = pd.DataFrame({c: pd.Series(dtype=object) for c in BRANCH_COLUMNS})
    out.attrs["reason"] = reason
    return out


# ---- the workflow's job: the periodic branches of one design on one pair


@dataclass(frozen=True)
class PeriodicSettings:
    """The workflow's shooting budget (config ``stability:``, keys ``periodic_*``; SI here): at most
    ``max_points`` orbits per branch (0: no shooting), at most ``max_wall_s`` seconds of wall time per
    (design, pair) job (checked before each corrector, so a job ends at most one corrector later), the RK4
    step ``h_max`` (s), ``min_amplitude`` (m: a branch shrinking below it is ending at a Hopf point) and
    the speed range (m/s) of the continuation."""

    max_points: int = 20
    max_wall_s: float = 60.0
    h_max: float = 2e-3
    min_amplitude: float = 5e-5
    speed_min: float = 100.0 / 3.6
    speed_max: float = 900.0 / 3.6

    def __post_init__(self):
        mp = self.max_points
        if isinstance(mp, bool) or not isinstance(mp, (int, np.integer)) or not 0 <= mp <= 500:
            raise ConfigError(
                f"config: key stability.periodic_max_points = {mp!r}: a whole number of orbits per branch "
                "from 0 (no shooting) to 500"
            )
        check_range("stability.periodic_max_wall_s [s]", self.max_wall_s, 0.0, 3600.0, lo_open=True)
        check_range("stability.periodic_step_ms [s]", self.h_max, 0.0, 5e-3, lo_open=True)
        check_range("periodic min_amplitude [m]", self.min_amplitude, 0.0, 1e-3, lo_open=True)
        lo, hi = _vehicle_speed_bounds()
        check_range("periodic speed_min [m/s]", self.speed_min, lo, hi)
        check_range("periodic speed_max [m/s]", self.speed_max, self.speed_min, hi, lo_open=True)


def periodic_settings_from_config(cfg: dict) -> PeriodicSettings:
    """The ``stability:`` section's periodic_* keys (schema-checked, schema defaults filled in), its speed
    range and stationary amplitude (the branch's min_amplitude) as SI :class:`PeriodicSettings`."""
    from ..config import deep_merge, schema_defaults, validate_section

    given = cfg.get("stability") or {}
    validate_section("stability", given)
    s = deep_merge(schema_defaults("stability"), given)
    return PeriodicSettings(
        max_points=s["periodic_max_points"],
        max_wall_s=float(s["periodic_max_wall_s"]),
        h_max=float(s["periodic_step_ms"]) * 1e-3,
        min_amplitude=float(s["stationary_amplitude_mm"]) * 1e-3,
        speed_min=float(s["speed_min_kmh"]) / 3.6,
        speed_max=float(s["speed_max_kmh"]) / 3.6,
    )


JOB_COLUMNS = ("design", "pair", "start", "direction", "speed_start_m_per_s", *BRANCH_COLUMNS)
SAME_CYCLE_RTOL = 0.05  # two starts at one speed whose amplitudes agree this well are one cycle


def periodic_job(params, wr, starts: dict, settings: PeriodicSettings, design: str = "", pair: str = "",
                 creep_table=None, log=None) -> tuple[pd.DataFrame, list]:  # fmt: skip
    """The workflow's periodic branches of one design on one pair from the brute-force cycles ``starts``
    (bogiesim.stability.bifurcation.cycle_starts: {"large"|"small": {"speed_m_per_s", "amplitude_m",
    "x"}}): from each distinct start (the small-kick cycle is skipped when it is the large branch's cycle
    at the same speed) a branch toward lower speed (to the fold and up the unstable branch, or down to a
    Hopf point), then from each a branch toward higher speed (to where the cycle turns onto an unstable
    branch toward a larger one), each at most ``settings.max_points`` orbits, all within
    ``settings.max_wall_s``.

    Returns (table, info): the table's rows JOB_COLUMNS (start, direction and its speed, then
    :func:`periodic_branch`'s columns), never NaN; ``info`` one dict per attempted branch: start,
    direction, speed_start_m_per_s, status ("converged" when every point converged, "failed" when Newton
    stopped the branch, "start failed", "skipped"), end (why it ended), reason (Newton's, when it failed),
    n_points, n_converged, n_unstable (converged, resolved and unstable), fold (the branch's turning point
    in speed, :func:`fold_speed`, or None), wall_s, n_flows."""
    t0 = time.perf_counter()
    deadline = t0 + settings.max_wall_s
    kept = []
    for kind in ("large", "small"):
        st = starts.get(kind)
        if st is None:
            continue
        same = [
            k
            for k in kept
            if math.isclose(k[1]["speed_m_per_s"], st["speed_m_per_s"], rel_tol=1e-9)
            and math.isclose(k[1]["amplitude_m"], st["amplitude_m"], rel_tol=SAME_CYCLE_RTOL)
        ]
        if not same:
            kept.append((kind, st))
    frames, info, start_failed = [], [], {}
    for direction in ("down", "up"):
        for kind, st in kept:
            v0 = float(st["speed_m_per_s"])
            rec = {"start": kind, "direction": direction, "speed_start_m_per_s": v0, "status": "skipped",
                   "end": "", "reason": "", "n_points": 0, "n_converged": 0, "n_unstable": 0, "fold": None,
                   "wall_s": 0.0, "n_flows": 0}  # fmt: skip
            info.append(rec)
            if settings.max_points == 0:
                rec["end"] = "no shooting (periodic_max_points = 0)"
                continue
            if time.perf_counter() > deadline:
                rec["end"] = "wall-time cap"
                continue
            if kind in start_failed:
                rec.update(status="start failed", end="start orbit", reason=start_failed[kind])
                continue
            t1 = time.perf_counter()
            try:
                b = periodic_branch(params, wr, np.asarray(st["x"], float), v0,
                                    (settings.speed_min, settings.speed_max), creep_table=creep_table,
                                    h_max=settings.h_max, max_points=settings.max_points,
                                    min_amplitude=settings.min_amplitude, direction=direction,
                                    deadline=deadline)  # fmt: skip
            except ConfigError as e:
                start_failed[kind] = getattr(e, "short", str(e))
                rec.update(status="start failed", end="start orbit", reason=start_failed[kind],
                           wall_s=time.perf_counter() - t1)  # fmt: skip
                if log is not None:
                    log(f"{design} {pair} {kind} {direction} from {v0 * 3.6:.1f} km/h: {e}")
                continue
            if direction == "up":
                b = b.iloc[1:]  # the start orbit is the first row of the "down" branch already
            conv = b[b["converged"]]
            failed = b[~b["converged"]]
            fold = fold_speed(b) if len(b) else {"turned": False}
            rec.update(status="failed" if len(failed) else "converged", end=b.attrs["end"],
                       reason=str(failed["reason"].iloc[-1]) if len(failed) else "", n_points=len(b),
                       n_converged=len(conv),
                       n_unstable=int((conv["stability_resolved"] & ~conv["stable"].astype(bool)).sum()),
                       fold=fold["speed_m_per_s"] if fold["turned"] else None,
                       wall_s=time.perf_counter() - t1, n_flows=int(b.attrs["n_flows"]))  # fmt: skip
            if len(b):
                frames.append(b.assign(design=design, pair=pair, start=kind, direction=direction,
                                       speed_start_m_per_s=v0))  # fmt: skip
            if log is not None:
                log(f"{design} {pair} {kind} {direction} from {v0 * 3.6:.1f} km/h: {rec['n_converged']}/"
                    f"{rec['n_points']} converged, {rec['n_unstable']} unstable, ended: {rec['end']} "
                    f"{rec['reason']} ({rec['wall_s']:.1f} s)")  # fmt: skip
    if frames:
        table = pd.concat(frames, ignore_index=True)[list(JOB_COLUMNS)]
    else:
        table = pd.DataFrame({c: pd.Series(dtype=object) for c in JOB_COLUMNS})
    if len(table):
        table = table.astype({"residual": float, "floquet_max_abs": float, "floquet_spread": float})
    return table, info


def shooting_summary(orbits: pd.DataFrame, info: list) -> dict:
    """The critical-speed table's shooting columns of one design and pair from :func:`periodic_job`'s
    (table, info): the converged orbits, how many of them are resolved unstable, resolved stable and
    unresolved; the fold of a branch that turned in speed (``shooting_fold_m_per_s``, +inf when none
    turned) and the lowest converged speed (+inf when none converged); ``shooting_status`` one clause per
    branch (start and direction, converged/points, why it ended, Newton's reason), or why none ran."""
    conv = orbits[orbits["converged"].astype(bool)] if len(orbits) else orbits
    res = conv["stability_resolved"].astype(bool) if len(conv) else pd.Series(dtype=bool)
    stable = conv["stable"].astype(bool) if len(conv) else pd.Series(dtype=bool)
    folds = [r["fold"] for r in info if r.get("fold") is not None]
    parts, failed = [], set()
    for r in info:
        head = f"{r['start']} {r['direction']} from {r['speed_start_m_per_s'] * 3.6:.1f} km/h"
        if r["status"] == "start failed":
            if r["start"] not in failed:  # one clause per start: both directions share the start orbit
                failed.add(r["start"])
                v = r["speed_start_m_per_s"] * 3.6
                why = f"the start orbit did not converge ({r['reason']})"
                parts.append(f"{r['start']} from {v:.1f} km/h: {why}")
        elif r["status"] == "skipped":
            parts.append(f"{head}: skipped ({r['end']})")
        else:
            why = f", {r['reason']}" if r["reason"] else ""
            parts.append(f"{head}: {r['n_converged']}/{r['n_points']} converged, ended: {r['end']}{why}")
    return {
        "shooting_converged": int(len(conv)),
        "shooting_unstable": int((res & ~stable).sum()),
        "shooting_stable": int((res & stable).sum()),
        "shooting_unresolved": int((~res).sum()),
        "shooting_fold_m_per_s": float(min(folds)) if folds else math.inf,
        "shooting_lowest_m_per_s": float(conv["speed_m_per_s"].min()) if len(conv) else math.inf,
        "shooting_status": "; ".join(parts) if parts else "no brute-force cycle to start from",
    }
