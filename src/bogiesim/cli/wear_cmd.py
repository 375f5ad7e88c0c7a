"""``bogiesim wear``: the wheel-wear campaign of one design over the config's route (paper §5.3.2).

Example: ``bogiesim wear --Kpx 55.6 --Kpy 9.2 --Csx 320 --Kncsx 11.7 --Csy 20.1 [--config FILE]
[--until-km 250000] [--step-km 10000] [--resume] [--out DIR] [--json]`` (K in kN/mm, C in kN*s/m; options
left out take the config's vehicle values, mileages the config's ``wear.campaign``). Every step simulates
the route's segment types, wears the wheel by the mileage-weighted depth and rebuilds the contact table
(bogiesim.wear.campaign); a progress bar shows the mileage, the maximum wear depth and the time per step.
The state is kept per step under ``<out>/.state/`` (``--resume`` continues after the last finished step;
without it the campaign starts from the new wheel). Writes ``summary.parquet``, ``depth.parquet``,
``profiles.parquet``, ``distributions.parquet`` and the worn profiles as ``profiles/*.csv`` (two-column mm)
and ``profiles/*.prw`` (SIMPACK) into ``--out`` (default ``<results>/wear/cli``), and prints per step the
mileage (km), maximum depth (mm), wear width (mm), equivalent conicity and linear critical speed (km/h).
"""

from __future__ import annotations


def register(sub):
    p = sub.add_parser("wear", help="wheel-wear campaign of one design over the route", description=__doc__)
    from ._design_args import add_design_options

    add_design_options(p, required=False)
    p.add_argument("--config", default=None, help="config file (default: config/config.yaml found from here)")
    p.add_argument(
        "--until-km", type=float, default=None, help="mileage to run to [km] (default wear.campaign)"
    )
    p.add_argument(
        "--step-km", type=float, default=None, help="profile update step [km] (default wear.campaign)"
    )
    p.add_argument("--resume", action="store_true", help="continue after the last finished step")
    p.add_argument("--out", metavar="DIR", default=None, help="output folder (default <results>/wear/cli)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=run)


def _override(cfg: dict, args) -> dict:
    camp = dict((cfg.get("wear") or {}).get("campaign") or {})
    if args.until_km is not None:
        camp["until_km"] = args.until_km
    if args.step_km is not None:
        camp["step_km"] = args.step_km
    return {**cfg, "wear": {**(cfg.get("wear") or {}), "campaign": camp}}


def run(args):
    import logging
    from pathlib import Path

    from ..errors import ConfigError
    from ..problem import DESIGN
    from ..units import KMH, MM
    from ..wear import campaign as wc
    from . import _json
    from ._config import config_line, load_cli_config
    from ._design_args import design_from_args

    cfg, cfg_path, how = load_cli_config(args.config)
    x = design_from_args(args, cfg)
    try:
        cfg = _override(cfg, args)
        setup = wc.CampaignSetup.from_config(cfg)
    except ConfigError as e:
        msg = str(e).replace("wear.campaign: until_km", "--until-km").replace("step_km", "--step-km")
        raise ConfigError(msg) from None
    out = Path(args.out) if args.out else Path(cfg.get("results", "results")) / "wear" / "cli"
    ckpt = wc.checkpoint_for(out / ".state", setup, x)
    if not args.json:
        print(config_line(cfg_path, how))
        logging.basicConfig(level=logging.WARNING)
    bar = None
    if not (args.no_progress or args.json):
        from tqdm.auto import tqdm

        bar = tqdm(total=setup.settings.n_steps, desc="wear", unit="step")

    def on_step(rec, total):
        if bar is not None:
            if bar.n == 0 and rec.step > 1:
                bar.update(rec.step - 1)  # steps restored from the state
            step_s = sum(rec.timing.values())
            bar.set_postfix_str(f"{rec.distance / 1e3:.0f} km, max depth {rec.max_depth / MM:.4f} mm, "
                                f"{step_s:.1f} s/step")  # fmt: skip
            bar.update(1)

    paths = {"summary": out / "summary.parquet", "depth": out / "depth.parquet",
             "profiles": out / "profiles.parquet", "distributions": out / "distributions.parquet",
             "files": out / "profiles"}  # fmt: skip
    try:
        res = wc.run_campaign(setup, x, checkpoint=ckpt, resume=args.resume, on_step=on_step)
    except wc.CampaignStopped as e:
        # nothing is lost: the finished steps' tables and profiles, the reason in their metadata
        wc.write_campaign(wc.stored_steps(ckpt), setup, paths, "cli", str(e))
        wc.write_worn_profiles([e.last_good], setup.pair.wheel, out / "profiles", stem="last_good")
        raise
    finally:
        if bar is not None:
            bar.close()
    recs = res.records
    wc.write_campaign(recs, setup, paths, "cli")
    steps = [
        {"step": r.step, "distance_km": r.distance / 1e3, "max_depth_mm": r.max_depth / MM,
         "width_mm": r.width / MM, "conicity": r.conicity,
         "critical_speed_kmh": r.critical_speed / KMH, "critical_status": r.critical_status,
         "time_s": sum(r.timing.values())}
        for r in recs
    ]  # fmt: skip
    summary = {
        "config": str(cfg_path),
        "config_source": how,
        "design": {v.key: float(e) for v, e in zip(DESIGN, DESIGN.to_engineering(x), strict=True)},
        "step_km": setup.settings.step / 1e3,
        "until_km": setup.settings.until / 1e3,
        "restored_steps": max(res.restored - 1, 0),
        "route": wc.speeds_kmh(setup.route),
        "steps": steps,
        "out": str(out),
        "units": {"route": "speed per segment, km/h", "conicity": "EN 15302 tan(gamma_e), -"},
    }
    if args.json:
        print(_json.dumps(summary))
        return 0
    print(f"wear campaign, {len(recs) - 1} steps of {summary['step_km']:g} km "
          f"({summary['restored_steps']} restored) -> {out}")  # fmt: skip
    print(f"  {'km':>9} {'max depth [mm]':>15} {'width [mm]':>11} {'conicity':>9} {'v_crit [km/h]':>14}")
    for s in steps:
        v = "stable" if s["critical_status"] == "stable in range" else f"{s['critical_speed_kmh']:.1f}"
        print(f"  {s['distance_km']:9.0f} {s['max_depth_mm']:15.4f} {s['width_mm']:11.2f} "
              f"{s['conicity']:9.4f} {v:>14}")  # fmt: skip
    return 0
