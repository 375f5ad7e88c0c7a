"""Plausibility of the wear model (issue 12 part 5) and the cost of one ``wear_from_run``.

Runs the baseline design (the config's vehicle design, Table 3's design D) on the tangent ``wear`` scenario
(NW-SR at 300 km/h, shortened) with the per-contact-point channels, maps the wear onto the wheel profile
(bogiesim.wear.wear_from_run) and prints the tread wear rate at its maximum in mm per 10^4 km, against the
0.03-0.06 mm per 10^4 km measured on Chinese EMUs on predominantly tangent lines; then the timing breakdown
(simulation, post-processing) and the post-processing's convergence in the FASTSIM wear grid and in the
sample stride.

    python benchmarks/wear_rate.py [--length 500] [--law archard_kth|usfd] [--pair WW-SR] [--config FILE]
                                   [--contact rigid|elastic] [--study]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
from numba import njit

from bogiesim.config import load_config
from bogiesim.contact.creep.fastsim import fastsim_nb
from bogiesim.scenarios import ScenarioSetup, run_scenario
from bogiesim.vehicle.layout import POINT_CHANNEL_NAMES
from bogiesim.wear import WearModel, smooth_depth, wear_from_run

ROOT = Path(__file__).resolve().parents[1]
MEASURED_MM_PER_1E4KM = (0.03, 0.06)


def setup_for(cfg, length):
    cfg["scenarios"]["wear"].update(lead_in_m=250.0, length_m=length, search_length_m=length)
    return ScenarioSetup.from_config(cfg, scenarios=("wear",))


def tread_rate(rate, grid):
    """Per wheel: maximum depth per 10^4 km (mm) over the tread (|s| <= 35 mm) and its position (mm)."""
    tread = np.abs(grid) <= 0.035
    d = rate.depth_per_m[:, tread] * 1e7 * 1e3
    i = np.argmax(d, axis=1)
    return d.max(axis=1), grid[tread][i] * 1e3


def breakdown(res, model, grid, p, kw):
    """Where one wear_from_run spends its time, against the simulator's FASTSIM force kernel (24 x 48, the
    tabulated law's fallback) on the same contact states as the baseline."""
    from bogiesim.wear.distribution import _accumulate, _time_weights, cell_edges, point_channels

    t0 = time.perf_counter()
    t, pt, f = point_channels(res)
    t_ch = time.perf_counter() - t0
    dt = _time_weights(t)
    speed = np.full(t.size, res.v_end)
    edges = cell_edges(grid)
    acc = np.zeros((8, grid.size))
    out = np.zeros(8)
    side = np.array([1.0, -1.0] * 4)
    cos = np.ones(pt.shape[:3])
    args = (model.law_code, model.packed(), model.n_strips, model.n_x, model.richardson, p.mu, p.G, p.nu)
    t0 = time.perf_counter()
    _accumulate(np.ascontiguousarray(pt), cos, speed, dt, side, edges, *args, acc, out)
    t_acc = time.perf_counter() - t0
    fs = _fastsim_all(np.ascontiguousarray(pt), p.mu, p.G, p.nu)  # compile
    t0 = time.perf_counter()
    fs = _fastsim_all(np.ascontiguousarray(pt), p.mu, p.G, p.nu)
    t_fs = time.perf_counter() - t0
    print(f"breakdown over {t.size} samples, {fs[1]} loaded contact points: channels {t_ch * 1e3:.1f} ms, "
          f"patch wear + mapping {t_acc:.3f} s ({t_acc / fs[1] * 1e6:.1f} us per point); baseline: the "
          f"FASTSIM forces (24 x 48) on the same points {t_fs:.3f} s: ratio {t_acc / t_fs:.1f}")  # fmt: skip


@njit(cache=True)
def _fastsim_all(pt, mu, G, nu):
    s = 0.0
    n = 0
    for i in range(pt.shape[0]):
        for k in range(pt.shape[1]):
            for q in range(2):
                if pt[i, k, q, 0] > 0.0:
                    fx, fy, mz = fastsim_nb(pt[i, k, q, 1], pt[i, k, q, 2], pt[i, k, q, 3], pt[i, k, q, 4],
                                            pt[i, k, q, 5], pt[i, k, q, 0], mu, G, nu, 24, 48)  # fmt: skip
                    s += fx
                    n += 1
    return s, n


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", default=str(ROOT / "config" / "config.yaml"))
    ap.add_argument("--length", type=float, default=500.0, help="measured length after a 250 m lead-in (m)")
    ap.add_argument("--law", default="archard_kth")
    ap.add_argument(
        "--pair", default=None, help="wheel-rail pair instead of the wear scenario's (e.g. WW-SR)"
    )
    ap.add_argument(
        "--contact", choices=("rigid", "elastic"), default=None,
        help="contact table model (default: the campaign's, wear.contact_model)",
    )  # fmt: skip
    ap.add_argument("--study", action="store_true", help="grid and stride convergence of the post-processing")
    a = ap.parse_args(argv)

    cfg = load_config(a.config)
    if a.pair:
        cfg["scenarios"]["wear"]["pair"] = a.pair
    contact = a.contact or cfg.get("wear", {}).get("contact_model", "elastic")
    cfg["contact_table"]["model"] = contact
    t0 = time.perf_counter()
    setup = setup_for(cfg, a.length)
    t_setup = time.perf_counter() - t0
    x = setup.vehicle.design()
    grid = np.arange(-0.060, 0.050 + 1e-9, 1e-4)
    channels = ("t", *POINT_CHANNEL_NAMES)
    run_scenario(x, setup, "wear", channels=channels)  # compile / load the kernels
    t0 = time.perf_counter()
    res = run_scenario(x, setup, "wear", channels=channels)
    t_sim = time.perf_counter() - t0
    keep = res.out[:, 0] >= res.out[-1, 0] - a.length / res.v_end  # the measured part, after the lead-in
    res_m = type(res)(**{**res.__dict__, "out": res.out[keep]})
    p = setup.vehicle
    kw = dict(mu=p.mu, G=p.G, nu=p.nu)
    model = WearModel(law=a.law)
    wear_from_run(res_m, model, grid, p.r0, **kw, stride=50)  # compile
    t0 = time.perf_counter()
    rate = wear_from_run(res_m, model, grid, p.r0, **kw)
    t_wear = time.perf_counter() - t0
    dmax, pos = tread_rate(rate, grid)
    print(
        f"status {res.status}; {rate.n_samples} samples over {rate.distance_m:.1f} m "
        f"at {res.v_end * 3.6:.0f} km/h"
    )
    print(
        f"pair {cfg['scenarios']['wear']['pair']}, {contact} contact, law {a.law}, "
        f"grid {model.n_strips} x {model.n_x}, "
        f"k_scale {model.k_scale}"
    )
    print("wheel   max depth rate (mm per 1e4 km)   at s (mm)   wear number mean (N)")
    for k in range(8):
        print(f"  {k}   {dmax[k]:10.4f}   {pos[k]:8.2f}   {np.mean(rate.wear_number[k]):8.2f}")
    sm = smooth_depth(grid, rate.depth_per_m, 2e-3)[:, np.abs(grid) <= 0.035].max(axis=1) * 1e10
    vol = rate.volume_per_m * 1e7 * 1e6  # cm^3 per 1e4 km per wheel
    spread = rate.volume_per_m / (0.070 * 2 * np.pi * p.r0) * 1e10  # over the whole +-35 mm tread
    print(f"2 mm smoothed tread maximum: mean {sm.mean():.4f}, max {sm.max():.4f} mm per 1e4 km; worn volume "
          f"{vol.mean():.1f} cm^3 per 1e4 km per wheel = {spread.mean():.4f} mm per 1e4 km if spread evenly "
          f"over the 70 mm tread")  # fmt: skip
    lo, hi = MEASURED_MM_PER_1E4KM
    print(f"tread maximum over the wheels: {dmax.max():.4f}, mean {dmax.mean():.4f} mm per 1e4 km "
          f"(measured on Chinese EMUs: {lo}-{hi})")  # fmt: skip
    k_cfg = WearModel.from_config((cfg.get("wear") or {}).get("model")).k_scale
    print(f"with the config's calibration k_scale = {k_cfg:g} (wear.model; the published law above): mean "
          f"{dmax.mean() * k_cfg:.4f} mm per 1e4 km on this tangent")  # fmt: skip
    print(f"timing: setup {t_setup:.2f} s, simulation {t_sim:.2f} s, wear_from_run {t_wear:.2f} s "
          f"({t_wear / max(rate.n_samples * 8, 1) * 1e6:.1f} us per wheel-sample; ratio wear/sim "
          f"{t_wear / t_sim:.2f})")  # fmt: skip
    breakdown(res_m, model, grid, p, kw)
    if a.study:
        study(res_m, a.law, grid, p, kw)


def study(res, law, grid, p, kw):
    """Convergence of the post-processing: FASTSIM wear grid (plain and Richardson) and sample stride,
    against a fine extrapolated grid; 2 mm smoothed tread maximum and worn volume."""
    cases = [("ref 40 x 160 richardson", dict(n_strips=40, n_x=160), 1)]
    cases += [
        (f"{ns} x {nx} plain", dict(n_strips=ns, n_x=nx, richardson=False), 1)
        for ns, nx in ((80, 80), (40, 40), (24, 48))
    ]
    cases += [
        (f"{ns} x {nx} richardson", dict(n_strips=ns, n_x=nx), 1)
        for ns, nx in ((24, 96), (16, 64), (8, 64), (16, 32))
    ]
    cases += [(f"16 x 64 richardson, stride {st}", {}, st) for st in (2, 4, 8, 16)]  # fmt: skip
    ref = None
    for label, opts, st in cases:
        t0 = time.perf_counter()
        r = wear_from_run(res, WearModel(law=law, **opts), grid, p.r0, **kw, stride=st)
        dt = time.perf_counter() - t0
        d = smooth_depth(grid, r.depth_per_m, 2e-3)[:, np.abs(grid) <= 0.035].max(axis=1).mean()
        vol = r.volume_per_m.sum()
        ref = (d, vol) if ref is None else ref
        print(f"{label:32s} smoothed max depth x{d / ref[0]:.4f}, volume x{vol / ref[1]:.4f}, {dt:.2f} s")


if __name__ == "__main__":
    main()
