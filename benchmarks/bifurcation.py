"""Nonlinear critical-speed study and timing (never a timed test): one (design, pair) job of the workflow's
``bifurcation`` rule at the config's ``stability:`` settings, its CPU time against a baseline measured in
the same run (one settling block of the nonlinear model at the top speed), and the fold's accuracy: the
ramp's estimate at the configured rate, half and a quarter of it, and the bisected fold with the speed step
halved (``--halve-step``).

Usage: python benchmarks/bifurcation.py [--config config/config.yaml] [--design D] [--pair NW-SR]
       [--halve-step]
"""

from __future__ import annotations

import argparse
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", default=str(ROOT / "config" / "config.yaml"))
    ap.add_argument("--design", default="D")
    ap.add_argument("--pair", default="NW-SR")
    ap.add_argument("--halve-step", action="store_true", help="also the study with half the speed step")
    args = ap.parse_args()

    from bogiesim.config import load_config
    from bogiesim.contact.conicity import equivalent_conicity
    from bogiesim.problem import DESIGN
    from bogiesim.scenarios import reference_designs
    from bogiesim.scenarios.build import pair_from_config
    from bogiesim.stability import bifurcation as bf
    from bogiesim.units import KMH
    from bogiesim.vehicle.params import VehicleParams
    from bogiesim.vehicle.run import table_arrays

    cfg = load_config(args.config)
    s = bf.settings_from_config(cfg)
    s.check_pair(args.pair)
    p = VehicleParams.from_config(cfg["vehicle"]).with_design(
        DESIGN.named(reference_designs(cfg)[args.design])
    )
    prof = pair_from_config(cfg, args.pair)
    table = prof.table()
    lam = equivalent_conicity(table, s.conicity_amplitude, r0=prof.track.r0)
    wr = table_arrays(table, p, args.pair)
    runner = bf._Runner(p, wr, s)
    runner.run(s.speed_max, 2 * runner.h, bf.kick_state(s.kick_large))  # compile / load the kernels
    t0 = time.process_time()
    runner.run(s.speed_max, s.duration, bf.kick_state(s.kick_large))
    base = time.process_time() - t0
    print(f"baseline: one {s.duration:g} s block at {s.speed_max / KMH:g} km/h: {base:.3f} s CPU")

    def study(settings, label):
        t0 = time.process_time()
        br, sm = bf.bifurcation(p, wr, settings, lam, args.design, args.pair, h=runner.h)
        cpu = time.process_time() - t0
        n = int((br["method"] != "ramp").sum())
        n_ramps = br.loc[br["method"] == "ramp", "ramp_rate_m_per_s2"].nunique()
        print(f"{label}: {cpu:.2f} s CPU = {cpu / base:.1f} x baseline; {n} points, {n_ramps} ramps")
        print(
            f"  linear critical speed {sm['linear_critical_speed_m_per_s'] / KMH:.1f} km/h "
            f"({sm['linear_status']})"
        )
        k = 1.0 / KMH
        fold = f"{sm['fold_lo_m_per_s'] * k:.2f}-{sm['fold_hi_m_per_s'] * k:.2f} km/h"
        moved = sm["fold_change_on_halving_m_per_s"] * k
        lo, hi = sm["small_kick_instability_lo_m_per_s"] * k, sm["small_kick_instability_hi_m_per_s"] * k
        print(f"  fold bracket {fold} ({sm['fold_status']}, moved {moved:.2f} km/h by the check halving)")
        print(f"  small kick grows from {lo:.2f}-{hi:.2f} km/h; type {sm['bifurcation_type']} "
              f"({sm['type_reason']}); top amplitude {sm['top_amplitude_m'] * 1e3:.2f} mm")  # fmt: skip
        rate = sm["ramp_rate_m_per_s2"] * k
        print(f"  ramp {sm['ramp_fold_m_per_s'] * k:.1f} km/h at {rate:.4g} km/h/s, "
              f"lag {sm['ramp_lag_m_per_s'] * k:.2f} km/h ({sm['ramp_status']})")  # fmt: skip
        return br, sm

    br, sm = study(s, f"study at step {s.speed_step / KMH:g} km/h")
    if sm["fold_status"] == "fold":
        big = br[br["method"] == "brute_force_large"].sort_values("speed_m_per_s")
        start = big[(big["speed_m_per_s"] >= sm["fold_hi_m_per_s"] + s.ramp_margin - 1e-9)
                    & (big["amplitude_m"] >= s.stationary_amplitude)]  # fmt: skip
        v0 = float(start["speed_m_per_s"].iloc[0]) if len(start) else sm["fold_hi_m_per_s"]
        _, x0 = runner.point(v0, bf.kick_state(s.kick_large))
        v1 = max(sm["fold_lo_m_per_s"] - s.ramp_margin, s.speed_min)
        prev = None
        for k in (1, 2, 4):
            rate = s.ramp_rate / k
            t0 = time.process_time()
            est = bf.ramp_fold(runner.ramp(v0, v1, rate, x0), s.stationary_amplitude) / KMH
            cpu = time.process_time() - t0
            change = "" if prev is None else f", change {est - prev:+.2f} km/h"
            print(f"  ramp {rate / KMH:.3f} km/h/s from {v0 / KMH:g} km/h: fold {est:.2f} km/h{change} "
                  f"({cpu:.2f} s CPU = {cpu / base:.1f} x baseline)")  # fmt: skip
            prev = est
    if args.halve_step:
        study(replace(s, speed_step=0.5 * s.speed_step), f"study at step {0.5 * s.speed_step / KMH:g} km/h")


if __name__ == "__main__":
    main()
