"""Figures 8 and 10 of the paper (§5.3.1: root loci over equivalent conicity, lateral dynamic performance)
and the linear critical speed against conicity, from the stability artefacts only.

* :func:`figure_8`: one panel per design (the paper's a-d: Table 3's clusters A-D), damping ratio ζ
  (ζ > 0 unstable) against damped frequency f of every oscillatory mode at every conicity, open circles
  growing with the conicity (the paper's convention), the least-damped hunting mode per conicity red.
* :func:`critical_speed_figure`: the linear critical speed (km/h) against conicity per design; a design
  stable over the whole speed range at a conicity is drawn as an open triangle at the range's top.
* :func:`figure_10`: lateral ride comfort W and bogie-frame lateral acceleration at one speed on the three
  wheel-rail pairs (bogiesim.stability.ride tables), with their limits.
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..errors import ConfigError  # noqa: E402
from ..units import KMH  # noqa: E402


def _sizes(lam, lo, hi):
    return 8.0 + 70.0 * (np.asarray(lam) - lo) / max(hi - lo, 1e-12)


def figure_8(locus, designs=None, f_max_hz: float = 12.0, zeta_min: float = -0.6):
    """Root loci (module docstring) of ``designs`` (default: every design in the table, in order) from a
    root-locus table; modes above ``f_max_hz`` or below ``zeta_min`` lie outside the axes (their count is
    in each panel's title). ConfigError for a design without rows: no empty panel."""
    designs = list(dict.fromkeys(locus["design"])) if designs is None else list(designs)
    if not designs:
        raise ConfigError("figure 8: the root-locus table has no designs")
    n = len(designs)
    cols = 2 if n > 1 else 1
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 4.0 * rows), squeeze=False)
    lo, hi = float(locus["conicity"].min()), float(locus["conicity"].max())
    for k, (ax, design) in enumerate(zip(axes.flat, designs, strict=False)):
        d = locus[locus["design"] == design]
        if d.empty:
            raise ConfigError(f"figure 8: no root-locus rows for design {design!r}")
        crit = d[d["critical"]]
        ax.scatter(d["frequency_hz"], d["zeta"], s=_sizes(d["conicity"], lo, hi), facecolors="none",
                   edgecolors="0.45", linewidths=0.7, label="modes")  # fmt: skip
        ax.scatter(crit["frequency_hz"], crit["zeta"], s=_sizes(crit["conicity"], lo, hi), facecolors="none",
                   edgecolors="red", linewidths=1.3, label="least-damped hunting mode")  # fmt: skip
        ax.axhline(0.0, color="k", lw=0.8, ls="--")
        ax.set_xlim(0.0, f_max_hz)
        ax.set_ylim(zeta_min, max(0.1, float(crit["zeta"].max()) + 0.05))
        outside = int(((d["frequency_hz"] > f_max_hz) | (d["zeta"] < zeta_min)).sum())
        ax.set_title(f"({chr(ord('a') + k)}) {design}   [{outside} modes off the axes]", fontsize=10)
        ax.set_xlabel("damped frequency f [Hz]")
        ax.set_ylabel(r"damping ratio $\zeta$ [-] ($\zeta$ > 0 unstable)")
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    axes.flat[0].legend(loc="lower right", fontsize=8)
    speed = float(locus["speed_m_per_s"].iloc[0]) / KMH
    fig.suptitle(f"Root loci at {speed:.0f} km/h, conicity {lo:g}-{hi:g} (larger symbol = higher conicity)")
    fig.tight_layout()
    return fig


def critical_speed_figure(table, speed_max_m_per_s: float):
    """Linear critical speed (km/h) against conicity for each design of a
    bogiesim.stability.root_locus.critical_speed_vs_conicity table; ``speed_max_m_per_s`` is the top of
    the speed range searched (where a stable design is drawn)."""
    if len(table) == 0:
        raise ConfigError("critical-speed figure: the table is empty")
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for design, d in table.groupby("design", sort=False):
        d = d.sort_values("conicity")
        v = d["critical_speed_m_per_s"].to_numpy() / KMH
        fin = np.isfinite(v)
        # NaN where stable over the range: the line breaks there instead of joining across the gap
        (line,) = ax.plot(d["conicity"], np.where(fin, v, np.nan), "o-", ms=3,
                          label=str(design) if fin.any() else None)  # fmt: skip
        if (~fin).any():
            ax.plot(d["conicity"][~fin], np.full((~fin).sum(), speed_max_m_per_s / KMH), "^", mfc="none",
                    color=line.get_color(), label=None if fin.any() else str(design))  # fmt: skip
    ax.set_xlabel("equivalent conicity [-]")
    ax.set_ylabel("linear critical speed [km/h]")
    ax.set_title(f"Linear critical speed (open triangle: stable up to {speed_max_m_per_s / KMH:.0f} km/h)")
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:  # no legend for a table without designs
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def figure_10(table, pairs=None, designs=None):
    """Figure 10 of the paper (§5.3.1): (a) lateral ride comfort W, (b) bogie-frame lateral acceleration,
    grouped bars per wheel-rail pair (``pairs``, default the table's order) and design (``designs``), each
    panel with its limit line (the table's W_limit and frame_acc_limit_m_per_s2) from a
    bogiesim.stability.ride table. A run that failed (status not ok) is drawn as a hatched bar up to the
    limit, labelled with its status: no silent gap. ConfigError for an empty table or a missing
    (design, pair)."""
    if len(table) == 0:
        raise ConfigError("figure 10: the table is empty")
    pairs = list(dict.fromkeys(table["pair"])) if pairs is None else list(pairs)
    designs = list(dict.fromkeys(table["design"])) if designs is None else list(designs)
    fig, axes = plt.subplots(1, 2, figsize=(12.0, 4.4))
    width = 0.8 / max(len(designs), 1)
    cmap = plt.get_cmap("tab10")
    panels = (("W", "W_limit", "lateral ride comfort W [-]", "(a) lateral ride comfort"),
              ("frame_acc_m_per_s2", "frame_acc_limit_m_per_s2", "bogie frame lateral acceleration [m/s²]",
               "(b) bogie frame acceleration (EN 14363)"))  # fmt: skip
    for ax, (col, lim_col, ylabel, title) in zip(axes, panels, strict=True):
        limit = float(table[lim_col].iloc[0])
        for k, design in enumerate(designs):
            for i, pair in enumerate(pairs):
                r = table[(table["design"] == design) & (table["pair"] == pair)]
                if len(r) != 1:
                    raise ConfigError(f"figure 10: {len(r)} rows for design {design!r} on pair {pair!r}")
                r = r.iloc[0]
                xpos = i - 0.4 + (k + 0.5) * width
                ok = r["status"] == "ok" and np.isfinite(r[col])
                ax.bar(xpos, r[col] if ok else limit, width * 0.9, color=cmap(k % 10),
                       hatch=None if ok else "//", alpha=1.0 if ok else 0.4,
                       label=str(design) if i == 0 else None)  # fmt: skip
                if not ok:
                    ax.text(xpos, limit, str(r["status"]), rotation=90, ha="center", va="bottom", fontsize=7)
        ax.axhline(limit, color="red", ls="--", lw=1.0, label=f"limit {limit:.2f}")
        ax.set_xticks(range(len(pairs)), pairs)
        ax.set_ylabel(ylabel)
        ax.set_title(title, fontsize=10)
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend(fontsize=7, ncol=2)
    speed = float(table["speed_kmh"].iloc[0])
    mass = float(table["bogie_mass_kg"].iloc[0]) / 1000.0
    fig.suptitle(f"Lateral dynamic performance at {speed:.0f} km/h (frame-acceleration limit for a "
                 f"{mass:.2f} t bogie)")  # fmt: skip
    fig.tight_layout()
    return fig
