"""``bogiesim critical-speed``: linear and nonlinear critical speeds of one design on one wheel-rail pair.

Example: ``bogiesim critical-speed --Kpx 55.6 --Kpy 9.2 --Csx 320 --Kncsx 11.7 --Csy 20.1 --pair WW-SR
[--speed-range 300 700] [--config FILE] [--json]`` (K in kN/mm, C in kN*s/m, speeds in km/h; options left
out take the config's vehicle values). Builds the pair's contact tables from the config (the rigid one for
the EN 15302 conicity, the sweeps on ``stability.contact_model``'s, elastic by default), runs the
brute-force branches from a small and a large kick, bisects the fold and ramps through it
(bogiesim.stability.bifurcation, settings from the config's ``stability:`` section; ``--speed-range``
narrows its speed range), and prints the linear critical speed (on the pair's equivalent conicity), the
nonlinear critical speed (the fold) with its bracket, the small kick's loss of stability with its bracket,
the ramp's estimate and lag, the bifurcation type from the two sweeps with its reason, and the limit-cycle
amplitude at the top speed. A full default-config run takes from 10 s to 4 min of CPU (the workflow's
bifurcation jobs on the Table 3 designs: 7-220 s; slow ramps and the speed-step refinement cost most).
"""

from __future__ import annotations

from ._design_args import add_design_options, design_from_args


def register(sub):
    p = sub.add_parser("critical-speed", help="linear and nonlinear critical speeds of one design on a pair",
                       description=__doc__)  # fmt: skip
    add_design_options(p, required=False)
    p.add_argument("--pair", required=True, help="wheel-rail pair (one of the config's stability.pairs)")
    p.add_argument("--speed-range", type=float, nargs=2, metavar=("LOW", "HIGH"), default=None,
                   help="speed range [km/h] inside the config's stability range (default: it)")  # fmt: skip
    p.add_argument("--config", default=None, help="config file (default: config/config.yaml found from here)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=run)


def _kmh(v):
    import math

    from ..units import KMH

    return v / KMH if math.isfinite(v) else v


def _marked(v):
    """km/h, or None for the -1 "none" marker."""
    return _kmh(v) if v >= 0 else None


def run(args):
    from ..contact.conicity import equivalent_conicity
    from ..problem import DESIGN
    from ..scenarios.build import elastic_model, pair_from_config
    from ..stability import bifurcation as bf
    from ..units import KMH, MM
    from ..vehicle import params as vp
    from ..vehicle.run import table_arrays
    from . import _json
    from ._config import config_line, load_cli_config

    cfg, cfg_path, how = load_cli_config(args.config)
    settings = bf.settings_from_config(cfg)
    pair = settings.check_pair(args.pair)
    if args.speed_range is not None:
        lo, hi = (bf.check_speed_kmh(v, settings, "--speed-range [km/h]") for v in args.speed_range)
        settings = settings.with_speed_range(lo, hi)
    x = design_from_args(args, cfg)
    params = vp.VehicleParams.from_config(cfg.get("vehicle")).with_design(DESIGN.named(x))
    profiles = pair_from_config(cfg, pair)
    rigid, table = bf.stability_tables(profiles, settings.contact_model, elastic_model(cfg))
    lam = equivalent_conicity(rigid, settings.conicity_amplitude, r0=profiles.track.r0)
    _, s = bf.bifurcation(params, table_arrays(table, params, pair), settings, lam, pair=pair)
    out = {
        "config": str(cfg_path),
        "config_source": how,
        "design": {v.key: float(e) for v, e in zip(DESIGN, DESIGN.to_engineering(x), strict=True)},
        "pair": pair,
        "equivalent_conicity": s["conicity"],
        "conicity_amplitude_mm": settings.conicity_amplitude / MM,
        "speed_range_kmh": [settings.speed_min / KMH, settings.speed_max / KMH],
        "linear_critical_speed_kmh": _kmh(s["linear_critical_speed_m_per_s"]),
        "linear_model": "equivalent cone (EN 15302 conicity of the pair)",
        "contact_model": settings.contact_model,
        "linear_status": s["linear_status"],
        "linear_frequency_hz": s["linear_frequency_hz"],
        "linear_mode": s["linear_label"],
        "nonlinear_critical_speed_kmh": _kmh(s["nonlinear_critical_speed_m_per_s"]),
        "fold_bracket_kmh": [_kmh(s["fold_lo_m_per_s"]), _kmh(s["fold_hi_m_per_s"])],
        "fold_status": s["fold_status"],
        "fold_bracket_width_kmh": _marked(s["fold_bracket_width_m_per_s"]),
        "fold_change_on_halving_kmh": _marked(s["fold_change_on_halving_m_per_s"]),
        "fold_change_on_step_halving_kmh": _marked(s["fold_change_on_step_halving_m_per_s"]),
        "fold_step_kmh": s["fold_step_m_per_s"] / KMH,
        "fold_step_converged": bool(s["fold_step_converged"]),
        "fold_grid_bracket_kmh": [_kmh(s["fold_grid_lo_m_per_s"]), _kmh(s["fold_grid_hi_m_per_s"])],
        "fold_amplitude_mm": s["fold_amplitude_m"] / MM,
        "small_kick_instability_kmh": [
            _kmh(s["small_kick_instability_lo_m_per_s"]),
            _kmh(s["small_kick_instability_hi_m_per_s"]),
        ],
        "ramp_fold_kmh": _kmh(s["ramp_fold_m_per_s"]),
        "ramp_fold_change_on_halving_kmh": _kmh(s["ramp_fold_change_m_per_s"])
        if s["ramp_fold_change_m_per_s"] >= 0
        else None,
        "ramp_status": s["ramp_status"],
        "ramp_rate_kmh_per_s": s["ramp_rate_m_per_s2"] / KMH,
        "ramp_lag_kmh": _kmh(s["ramp_lag_m_per_s"]),
        "small_kick_onset_kmh": _kmh(s["small_branch_onset_m_per_s"]),
        "bifurcation_type": s["bifurcation_type"],
        "type_reason": s["type_reason"],
        "hysteresis_kmh": s["hysteresis_m_per_s"] / KMH,
        "large_cycle_type": s["large_cycle_type"],
        "large_cycle_amplitude_mm": s["large_cycle_amplitude_m"] / MM,
        "large_cycle_survives_to_kmh": _kmh(s["large_cycle_survives_to_m_per_s"]),
        "small_kick_reaches_large_kmh": _kmh(s["small_kick_reaches_large_m_per_s"]),
        "top_speed_kmh": _kmh(s["top_speed_m_per_s"]),
        "limit_cycle_amplitude_at_top_speed_mm": s["top_amplitude_m"] / MM,
        "top_speed_status": s["top_status"],
        "unsettled_speeds_kmh": [float(v) for v in s["unsettled_kmh"].split(",") if v],
    }
    if args.json:
        print(_json.dumps(out))
        return 0
    print(config_line(cfg_path, how))
    print(f"pair {pair}: equivalent conicity {lam:.4f} at {out['conicity_amplitude_mm']:g} mm; sweeps on the "
          f"{settings.contact_model} contact table")  # fmt: skip
    lin = out["linear_critical_speed_kmh"]
    print(f"  linear critical speed:    {lin:.1f} km/h ({s['linear_status']}, {s['linear_label']}, "
          f"{s['linear_frequency_hz']:.2f} Hz)")  # fmt: skip
    lo, hi = out["fold_bracket_kmh"]
    print(f"  nonlinear critical speed: {out['nonlinear_critical_speed_kmh']:.1f} km/h ({s['fold_status']}; "
          f"bracket {lo:.2f}-{hi:.2f} km/h)")  # fmt: skip
    moved = out["fold_change_on_step_halving_kmh"]
    if moved is not None:
        step = out["fold_step_kmh"]
        verdict = "converged" if out["fold_step_converged"] else "NOT converged"
        glo, ghi = out["fold_grid_bracket_kmh"]
        where = "" if ghi == hi else f"; grid step's fold {glo:.2f}-{ghi:.2f} km/h"
        print(f"  speed-step check:         fold at step {step:g} km/h, moves {moved:.2f} km/h on the last "
              f"halving ({verdict}{where})")  # fmt: skip
    slo, shi = out["small_kick_instability_kmh"]
    grows = f"{slo:.2f}-{shi:.2f} km/h" if shi < float("inf") else "nowhere in the range"
    print(f"  small kick grows from:    {grows}")
    if out["ramp_fold_change_on_halving_kmh"] is None:
        print(f"  ramp:                     {s['ramp_status']}")
    else:
        change = out["ramp_fold_change_on_halving_kmh"]
        rate = out["ramp_rate_kmh_per_s"]
        print(f"  ramp estimate:            {out['ramp_fold_kmh']:.1f} km/h at {rate:.4g} km/h/s "
              f"(changes {change:.1f} km/h on halving the rate)")  # fmt: skip
    print(f"  bifurcation type:         {s['bifurcation_type']} ({s['type_reason']})")
    print(f"  amplitude at {out['top_speed_kmh']:g} km/h:     "
          f"{out['limit_cycle_amplitude_at_top_speed_mm']:.2f} mm ({s['top_status']})")  # fmt: skip
    if out["unsettled_speeds_kmh"]:
        print(f"  unsettled at: {out['unsettled_speeds_kmh']} km/h")
    return 0
