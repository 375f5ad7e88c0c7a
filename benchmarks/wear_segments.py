"""Where one step of a wear campaign wears the wheel: per route segment and wheel (a study, not a test).

Loads step ``--step`` of a stored campaign (the workflow's state under ``<results>/.state/wear/``, or a
``bogiesim wear --out DIR`` run's ``DIR/.state/``), simulates every route segment once on that step's worn
profile, exactly as the campaign's next step starts (bogiesim.wear.campaign: same tables, runs and wear
post-processing), and prints, at the lateral position s* where the route's mileage-weighted depth rate is
largest (or at ``--s-mm``):

* per segment: its share of the mileage, its depth rate there (mm per 10^4 km, weighted by the share),
  its part of the total, the wheel that wears most there and how often a contact point of any wheel lies
  within 1 mm of s*;
* the same totals per wheel class (the outer wheelsets 1 and 4, the inner 2 and 3).

Usage: python benchmarks/wear_segments.py --design A --step 19 [--config config/config.yaml]
       [--state-root results/.state/wear] [--s-mm -31.75]
"""

from __future__ import annotations

import argparse
import os
from dataclasses import replace
from pathlib import Path

for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
PER_1E4_KM = 1e7 * 1e3  # mm of depth per 10^4 km from a depth per metre run (m/m)
WHEELS = ("w1 left", "w1 right", "w2 left", "w2 right", "w3 left", "w3 right", "w4 left", "w4 right")


def segment_rates(setup, x, record):
    """{segment: (share, WearRate)} of every route segment run on ``record``'s worn profile."""
    from bogiesim.scenarios import run_scenario
    from bogiesim.wear import wear_from_run
    from bogiesim.wear.campaign import _window, _with_table, run_channels

    wheel = record.profile(setup.pair.wheel)
    sset = _with_table(setup, replace(setup.pair, wheel=wheel).table())
    v = setup.vehicle
    out = {}
    for seg in setup.route.segments:
        sc = sset.scenarios[seg.name]
        res = run_scenario(x, sset, seg.name, channels=run_channels())
        if res.status != "ok":
            raise SystemExit(f"segment {seg.name}: the run ended {res.status!r} at t = {res.t_end:.2f} s")
        rate = wear_from_run(_window(res, *sc.t_measure), setup.model, setup.grid, v.r0,
                             speed_m_per_s=sc.speed, mu=v.mu, G=v.G, nu=v.nu, profile=wheel)  # fmt: skip
        out[seg.name] = (seg.share, rate)
    return out


def report(rates, grid, s_star=None):
    from bogiesim.wear.route import UPDATE_WHEELS, WHEEL_CLASSES, combine_wheels

    total = sum(share * combine_wheels(r.depth_per_m, UPDATE_WHEELS) for share, r in rates.values())
    i = int(np.argmax(total)) if s_star is None else int(np.argmin(np.abs(grid - s_star)))
    j = int(np.argmax(total))
    print(f"s* = {grid[i] * 1e3:.2f} mm: route depth rate {total[i] * PER_1E4_KM:.4f} mm per 10^4 km "
          f"(largest {total[j] * PER_1E4_KM:.4f} at s = {grid[j] * 1e3:.2f} mm)")  # fmt: skip
    head = ("segment", "share %", "mm/1e4 km", "of total", "worst wheel", "contacts @s*")
    print(" ".join(f"{h:>{n}}" for h, n in zip(head, (8, 8, 10, 9, 12, 13), strict=True)))
    for name, (share, r) in rates.items():
        d = share * combine_wheels(r.depth_per_m, UPDATE_WHEELS)[i]
        w = int(np.argmax(r.depth_per_m[:, i]))
        near = np.abs(r.contact_position - grid[i]) < 1e-3
        frac = float(np.mean(np.any(near, axis=0))) if r.contact_position.size else float("nan")
        print(f"{name:>8} {100 * share:8.1f} {d * PER_1E4_KM:10.4f} {d / total[i]:9.1%} {WHEELS[w]:>12} "
              f"{frac:13.1%}")  # fmt: skip
    for c, wheels in WHEEL_CLASSES.items():
        d = sum(share * combine_wheels(r.depth_per_m, wheels)[i] for share, r in rates.values())
        print(f"class {c}: {d * PER_1E4_KM:.4f} mm per 10^4 km at s* (mean over its wheels)")


def main(argv=None):
    from bogiesim.config import load_config
    from bogiesim.scenarios import reference_designs
    from bogiesim.wear.campaign import CampaignSetup, checkpoint_for, stored_steps

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", default=str(ROOT / "config" / "config.yaml"))
    ap.add_argument("--design", default="A", help="a reference_designs name (Table 3)")
    ap.add_argument("--step", type=int, required=True, help="the stored step whose profile is run")
    ap.add_argument("--state-root", default=None, help="default <results>/.state/wear of the config")
    ap.add_argument("--s-mm", type=float, default=None, help="report at this s (mm) instead of the maximum")
    args = ap.parse_args(argv)
    cfg = load_config(args.config)
    designs = reference_designs(cfg)
    if args.design not in designs:
        raise SystemExit(f"--design {args.design!r} is not one of {sorted(designs)}")
    x = designs[args.design]
    setup = CampaignSetup.from_config(cfg)
    root = (
        Path(args.state_root) if args.state_root else ROOT / cfg.get("results", "results") / ".state" / "wear"
    )
    records = stored_steps(checkpoint_for(root, setup, x, design=args.design))
    if args.step >= len(records):
        raise SystemExit(
            f"--step {args.step}: {len(records)} steps stored under {root} for design {args.design}"
        )
    rec = records[args.step]
    print(f"design {args.design}, step {rec.step} ({rec.distance / 1e3:g} km): max depth "
          f"{rec.max_depth * 1e3:.3f} mm, conicity {rec.conicity:.3f}")  # fmt: skip
    report(segment_rates(setup, x, rec), setup.grid, None if args.s_mm is None else args.s_mm * 1e-3)


if __name__ == "__main__":
    main()
