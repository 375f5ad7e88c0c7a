"""Figure 9 of the paper (§5.3.1): bifurcation diagrams, the wheelset-0 lateral limit-cycle amplitude
against speed, one panel per wheel-rail pair (the paper's a-c: NW-MR, NW-SR, WW-SR), designs overlaid, from
the branch tables of bogiesim.stability.bifurcation only.

Per design (one colour): the stationary solution (settled points below the stationary amplitude) as a line
at zero; stable limit cycles as markers joined by lines, filled circles from the small kick, open squares
from the large kick continued downward in speed; the slow ramp (its slowest rate) as a thin line; points
that did not settle as crosses, runs that derailed, left the contact table or diverged as triangles at
their largest |y| (at the top edge of the axis, which ends 10 % above the largest amplitude of the other
runs, where that lies beyond it); and the periodic orbits found by shooting (bogiesim.stability.periodic:
rows of the periodic table, or rows of method "shooting" in the branch table) along each continued branch:
a thin solid line where the Floquet verdict is resolved and stable, dashed where it is resolved and
unstable (the unstable periodic branch), dotted where the orbit converged but its multipliers are not
resolved (the non-smooth contact). Where Newton did not converge there is no line: the fold bracket of the
critical-speed table, when given, is shaded, and the table says why.
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..errors import ConfigError  # noqa: E402
from ..units import KMH  # noqa: E402

FAILED = ("derailed", "left_table", "diverged")
MARKERS = {"brute_force_small": ("o", "full"), "brute_force_large": ("s", "none")}


def _panel(ax, d, colour, label, stationary_amplitude, y_top=None):
    for method, (marker, fill) in MARKERS.items():
        m = d[d["method"] == method].sort_values("speed_m_per_s")
        if m.empty:
            continue
        ok = m[m["stable"]]
        cyc = ok[ok["amplitude_m"] >= stationary_amplitude]
        stat = ok[ok["amplitude_m"] < stationary_amplitude]
        if len(stat):
            ax.plot(stat["speed_kmh"], np.zeros(len(stat)), "-", color=colour, lw=2.0, alpha=0.5)
        if len(cyc):
            ax.plot(cyc["speed_kmh"], cyc["amplitude_m"] * 1e3, marker=marker, fillstyle=fill, ms=4, ls="-",
                    lw=0.8, color=colour)  # fmt: skip
        uns = m[m["status"] == "unsettled"]
        if len(uns):
            ax.plot(uns["speed_kmh"], uns["amplitude_m"] * 1e3, "x", color=colour, ms=5)
        bad = m[m["status"].isin(FAILED)]
        if len(bad):  # at their largest |y|, or at the top edge where that lies beyond the axis
            top = ax.get_ylim()[1] if y_top is None else y_top
            ax.plot(bad["speed_kmh"], np.minimum(bad["amplitude_m"] * 1e3, top), "^", color=colour, ms=6,
                    clip_on=False)  # fmt: skip
    ramp = d[d["method"] == "ramp"]
    if len(ramp):
        slow = ramp[ramp["ramp_rate_m_per_s2"] == ramp["ramp_rate_m_per_s2"].min()]
        slow = slow.sort_values("speed_m_per_s")
        ax.plot(slow["speed_kmh"], slow["amplitude_m"] * 1e3, "-", color=colour, lw=0.6, alpha=0.8)
    sh = d[(d["method"] == "shooting") & ~d["stable"].astype(bool)].sort_values("speed_m_per_s")
    if len(sh):
        ax.plot(sh["speed_kmh"], sh["amplitude_m"] * 1e3, "--", color=colour, lw=1.0)


SHOOTING_STYLES = {"stable": ("-", 1.0), "unstable": ("--", 1.2), "unresolved": (":", 1.0)}


def _shooting_category(r) -> str:
    if not bool(r["stability_resolved"]):
        return "unresolved"
    return "stable" if bool(r["stable"]) else "unstable"


def _periodic(ax, p, colour):
    """The converged orbits of each continued branch (start, direction) in continuation order, one line per
    run of equal verdict (each run joined to the next by its first point)."""
    keys = ["start", "direction"] if {"start", "direction"} <= set(p.columns) else []
    groups = p.groupby(keys, sort=False) if keys else [((), p)]
    for _, g in groups:
        g = g[g["converged"].astype(bool)]
        if g.empty:
            continue
        cats = [_shooting_category(r) for r in g.to_dict("records")]
        v, a = g["speed_kmh"].to_numpy(), g["amplitude_m"].to_numpy() * 1e3
        i = 0
        while i < len(cats):
            j = i
            while j + 1 < len(cats) and cats[j + 1] == cats[i]:
                j += 1
            ls, lw = SHOOTING_STYLES[cats[i]]
            end = min(j + 2, len(cats))
            ax.plot(v[i:end], a[i:end], ls=ls, lw=lw, color=colour, alpha=0.9)
            i = j + 1


def _y_top(dp) -> float:
    """Top of a panel's amplitude axis (mm): 10 % above the largest amplitude of the runs that did not fail
    (a derailed run's largest |y| can be tens of mm), at least 1 mm."""
    ok = dp[~dp["status"].isin(FAILED)]
    a = float(ok["amplitude_m"].max()) * 1e3 if len(ok) else 0.0
    return max(1.1 * a, 1.0)


def figure_9(branches, pairs=None, designs=None, critical=None, stationary_amplitude: float = 5e-5,
             periodic=None):  # fmt: skip
    """Bifurcation diagrams (module docstring) of ``pairs`` (default: every pair in the table, in order)
    and ``designs`` (default all) from a branch table; ``critical``: the critical-speed table (its fold
    brackets are shaded); ``periodic``: the periodic-orbit table (bogiesim.stability.periodic.JOB_COLUMNS,
    every design and pair) or None. ConfigError for a pair without rows: no empty panel."""
    pairs = list(dict.fromkeys(branches["pair"])) if pairs is None else list(pairs)
    designs = list(dict.fromkeys(branches["design"])) if designs is None else list(designs)
    if not pairs or not designs:
        raise ConfigError("figure 9: the branch table has no pairs or no designs")
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, axes = plt.subplots(1, len(pairs), figsize=(5.0 * len(pairs), 4.2), squeeze=False)
    for k, (ax, pair) in enumerate(zip(axes[0], pairs, strict=True)):
        dp = branches[branches["pair"] == pair]
        if dp.empty:
            raise ConfigError(f"figure 9: no branch rows for pair {pair!r}")
        y_top = _y_top(dp)
        ax.set_ylim(-0.2, y_top)
        for j, design in enumerate(designs):
            d = dp[dp["design"] == design]
            if d.empty:
                raise ConfigError(f"figure 9: no branch rows for design {design!r} on pair {pair!r}")
            colour = colours[j % len(colours)]
            _panel(ax, d, colour, design, stationary_amplitude, y_top)
            if periodic is not None and len(periodic):
                _periodic(ax, periodic[(periodic["pair"] == pair) & (periodic["design"] == design)], colour)
            if critical is not None:
                c = critical[(critical["pair"] == pair) & (critical["design"] == design)]
                for r in c.itertuples():
                    if r.fold_status == "fold" and math.isfinite(r.fold_hi_m_per_s):
                        ax.axvspan(r.fold_lo_m_per_s / KMH, r.fold_hi_m_per_s / KMH, color=colour, alpha=0.25)
        ax.set_title(f"({chr(ord('a') + k)}) {pair}")
        ax.set_xlabel("speed [km/h]")
        ax.set_ylabel("wheelset lateral amplitude [mm]")
        ax.grid(alpha=0.3)
        ax.set_xlim(branches["speed_kmh"].min() - 10, branches["speed_kmh"].max() + 10)
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=colours[j % len(colours)], lw=2, label=d) for j, d in enumerate(designs)]
    handles += [
        Line2D([], [], color="k", marker="o", ls="-", lw=0.8, ms=4, label="small kick"),
        Line2D(
            [],
            [],
            color="k",
            marker="s",
            fillstyle="none",
            ls="-",
            lw=0.8,
            ms=4,
            label="large kick, continued",
        ),
        Line2D([], [], color="k", lw=0.6, label="ramp (slowest rate)"),
        Line2D([], [], color="k", lw=2.0, alpha=0.5, label="stationary"),
        Line2D([], [], color="k", marker="x", ls="none", label="unsettled"),
        Line2D([], [], color="k", marker="^", ls="none", label="derailed / left table (at the top edge)"),
    ]
    shooting = (branches["method"] == "shooting").any()
    if periodic is not None and len(periodic) and periodic["converged"].astype(bool).any():
        shooting = True
        handles += [
            Line2D([], [], color="k", ls="-", lw=1.0, label="stable periodic (shooting)"),
            Line2D([], [], color="k", ls=":", lw=1.0, label="periodic, stability unresolved (shooting)"),
        ]
    if shooting:
        handles.append(Line2D([], [], color="k", ls="--", lw=1.2, label="unstable periodic (shooting)"))
    axes[0][0].legend(handles=handles, fontsize=6, loc="upper left")
    fig.tight_layout()
    return fig
