"""Figures 11-13 of the paper (§5.3.2, wheel wear evolution) and the worn wheel's stability, from the wear
campaign's artefacts only (bogiesim.wear.campaign tables, SI columns; plotted in mm, km, km/h).

* :func:`figure_11`: per design, the wear number of every kept sample against its contact position on the
  wheel tread (points) and the contact-position distribution (histogram, right axis), on the new wheel's
  tangent run (300 km/h on NW-SR: the route's tangent segment in the first step).
* :func:`figure_12`: wear depth across the tread at the given mileages (the nearest finished step), one
  panel per mileage, the designs overlaid.
* :func:`figure_13`: (a) maximum wear depth and (b) wear width against the distance run.
* :func:`figure_wear_stability`: (a) the worn wheel's EN 15302 equivalent conicity and (b) the design's
  linear critical speed at that conicity against the distance run (a design stable over the whole speed
  range is drawn at the range's top with an open marker).
"""

from __future__ import annotations

import math
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..errors import ConfigError  # noqa: E402
from ..units import KMH, MM  # noqa: E402

KM = 1000.0
BIN_MM = 0.5  # contact-position histogram bins (indices.csi's default band width)


def _designs(df, designs):
    designs = list(dict.fromkeys(df["design"])) if designs is None else list(designs)
    if not designs:
        raise ConfigError("wear figure: the table has no designs")
    return designs


def _distance_axis(distance_m):
    """(divisor in m, axis label) for distances: 10^4 km as the paper, plain km below 10^4 km."""
    top = float(np.max(distance_m)) if np.size(distance_m) else 0.0
    return (1e7, "distance [10^4 km]") if top >= 1e7 else (KM, "distance [km]")


def _mileage(km: float) -> str:
    return f"{km / 1e4:g} x 10^4 km" if km >= 1e4 else f"{km:g} km"


def _grid(n):
    cols = 2 if n > 1 else 1
    return math.ceil(n / cols), cols


def figure_11(dist, designs=None, step: int = 1):
    """Wear number against contact position and the contact-position distribution per design (module
    docstring) from a distribution table (design, step, contact_position_m, wear_number_N) at ``step``."""
    designs = _designs(dist, designs)
    rows, cols = _grid(len(designs))
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 3.8 * rows), squeeze=False)
    for ax, name in zip(axes.flat, designs, strict=False):
        d = dist[(dist["design"] == name) & (dist["step"] == step)]
        if d.empty:
            raise ConfigError(f"figure 11: no samples of design {name!r} at step {step}")
        s = d["contact_position_m"].to_numpy() / MM
        ax.plot(s, d["wear_number_N"].to_numpy(), ".", ms=2, color="tab:red", alpha=0.5)
        ax.set_xlabel("contact position on the wheel s [mm] (field side +)")
        ax.set_ylabel("wear number [N]", color="tab:red")
        ax2 = ax.twinx()
        edges = np.arange(np.floor(s.min() / BIN_MM) * BIN_MM, s.max() + BIN_MM, BIN_MM)
        if edges.size < 2:
            edges = np.array([s.min() - BIN_MM / 2, s.min() + BIN_MM / 2])
        ax2.hist(s, bins=edges, weights=np.full(s.size, 1.0 / s.size), color="tab:blue", alpha=0.35)
        ax2.set_ylabel(f"probability per {BIN_MM:g} mm", color="tab:blue")
        ax.set_title(f"({chr(97 + designs.index(name))}) design {name}")
    for ax in list(axes.flat)[len(designs) :]:
        ax.set_visible(False)
    fig.tight_layout()
    return fig


def _nearest_steps(depth, distances_km):
    """{requested km: (step, its distance m)} of the finished step nearest to each requested mileage."""
    steps = depth[["step", "distance_m"]].drop_duplicates().sort_values("step")
    out = {}
    for km in distances_km:
        i = int(np.argmin(np.abs(steps["distance_m"].to_numpy() - km * KM)))
        out[km] = (int(steps["step"].iloc[i]), float(steps["distance_m"].iloc[i]))
    return out


def figure_12(depth, distances_km, designs=None):
    """Wear depth across the tread at ``distances_km`` (one panel each, designs overlaid) from a depth
    table (design, step, distance_m, s_m, depth_m); the nearest finished step of each design is shown and
    its mileage is in the legend when it differs from the panel's."""
    designs = _designs(depth, designs)
    rows, cols = _grid(len(distances_km))
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 3.6 * rows), squeeze=False)
    for j, (ax, km) in enumerate(zip(axes.flat, distances_km, strict=False)):
        for name in designs:
            d = depth[depth["design"] == name]
            step, dist = _nearest_steps(d, [km])[km]
            r = d[d["step"] == step]
            lab = name if abs(dist - km * KM) < 1.0 else f"{name} ({dist / KM:g} km)"
            ax.plot(r["s_m"].to_numpy() / MM, r["depth_m"].to_numpy() / MM, label=lab)
        ax.set_xlabel("lateral position on the wheel s [mm] (field side +)")
        ax.set_ylabel("wear depth [mm]")
        ax.set_title(f"({chr(97 + j)}) {_mileage(km)}")
        ax.legend(fontsize=8)
    for ax in list(axes.flat)[len(distances_km) :]:
        ax.set_visible(False)
    fig.tight_layout()
    return fig


def figure_13(summary, designs=None):
    """(a) maximum wear depth and (b) wear width against the distance run, per design, from a summary table
    (design, distance_m, max_depth_m, width_m)."""
    designs = _designs(summary, designs)
    fig, (a, b) = plt.subplots(1, 2, figsize=(10.4, 3.8))
    unit, xlabel = _distance_axis(summary["distance_m"])
    for name in designs:
        d = summary[summary["design"] == name].sort_values("distance_m")
        x = d["distance_m"].to_numpy() / unit
        a.plot(x, d["max_depth_m"].to_numpy() / MM, "o-", ms=3, label=name)
        b.plot(x, d["width_m"].to_numpy() / MM, "o-", ms=3, label=name)
    return _finish(fig, xlabel, ((a, "(a) wear depth", "maximum wear depth [mm]"),
                                 (b, "(b) wear width", "wear width [mm]")))  # fmt: skip


def _amplitude_columns(summary, main_mm: float) -> list:
    """[(amplitude mm, conicity column, critical-speed column)] of the summary's conicity function, without
    the main amplitude (campaign.summary_frame's ``conicity_<A>mm``)."""
    out = []
    for c in summary.columns:
        m = re.fullmatch(r"conicity_([0-9p]+)mm", c)
        if m:
            a = float(m.group(1).replace("p", "."))
            cs = f"critical_speed_{m.group(1)}mm_m_per_s"
            if abs(a - main_mm) > 1e-9 and cs in summary:
                out.append((a, c, cs))
    return sorted(out)


def figure_wear_stability(summary, designs=None, speed_max_m_per_s: float | None = None,
                          main_amplitude_mm: float = 3.0):  # fmt: skip
    """(a) the worn wheel's equivalent conicity and (b) the linear critical speed at it (km/h) against the
    distance run, per design, from a summary table (design, distance_m, conicity, critical_speed_m_per_s;
    the conicity at ``main_amplitude_mm``, solid). The summary's other amplitudes (``conicity_<A>mm``,
    ``critical_speed_<A>mm_m_per_s``) are drawn thin in the design's colour, dashed, dotted, dash-dotted in
    increasing amplitude: a hollow tread's conicity function has a cliff that moves through the main
    amplitude, and these show it. A speed of +inf (stable over the searched range) is drawn at
    ``speed_max_m_per_s`` (default: the top of bogiesim.stability.linear's speed range, 900 km/h) with an
    open marker, not joined by a line."""
    from ..stability.linear import SPEED_RANGE

    designs = _designs(summary, designs)
    fig, (a, b) = plt.subplots(1, 2, figsize=(10.4, 3.8))
    top = speed_max_m_per_s or SPEED_RANGE[1]
    unit, xlabel = _distance_axis(summary["distance_m"])
    extra = _amplitude_columns(summary, main_amplitude_mm)
    styles = ("--", ":", "-.")
    for name in designs:
        d = summary[summary["design"] == name].sort_values("distance_m")
        x = d["distance_m"].to_numpy() / unit
        (line,) = a.plot(x, d["conicity"].to_numpy(), "o-", ms=3, label=name)
        vc = d["critical_speed_m_per_s"].to_numpy(dtype=float)
        inf = ~np.isfinite(vc)
        # the line breaks where the design is stable over the searched range (no finite speed to join)
        b.plot(x, np.where(inf, np.nan, vc) / KMH, "-", color=line.get_color(), label=name)
        b.plot(x[~inf], vc[~inf] / KMH, "o", ms=3, color=line.get_color())
        if inf.any():
            b.plot(x[inf], np.full(inf.sum(), top / KMH), "^", mfc="none", color=line.get_color())
        for k, (_, cc, cs) in enumerate(extra):
            ls = styles[k % len(styles)]
            a.plot(x, d[cc].to_numpy(), ls, lw=0.8, color=line.get_color())
            v = d[cs].to_numpy(dtype=float)
            b.plot(x, np.where(np.isfinite(v), v, np.nan) / KMH, ls, lw=0.8, color=line.get_color())
    for k, (amp, _, _) in enumerate(extra):  # legend entries for the line styles (grey)
        a.plot([], [], styles[k % len(styles)], lw=0.8, color="0.4", label=f"at {amp:g} mm")
    if extra:
        a.plot([], [], "-", color="0.4", label=f"at {main_amplitude_mm:g} mm")
    panels = ((a, "(a) worn wheel's conicity", "equivalent conicity (EN 15302) [-]"),
              (b, "(b) linear critical speed", "linear critical speed [km/h]"))  # fmt: skip
    return _finish(fig, xlabel, panels)


def _finish(fig, xlabel: str, panels):
    """Labels, title and legend of each (axes, title, y label) of a distance figure; the figure, laid out."""
    for ax, title, ylabel in panels:
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig
