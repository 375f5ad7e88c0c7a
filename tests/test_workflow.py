"""The workflow itself: lint, formatting, dry run, a real run on the quick config, and rerun triggers.

The real run writes into a temporary results folder (config key ``results``), so the checkout is untouched.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]


def run(args, cwd=ROOT, check=True, timeout=1800):
    env = {**os.environ, "PYTHONHASHSEED": "0"}
    res = subprocess.run(args, cwd=cwd, capture_output=True, text=True, env=env, timeout=timeout)
    if check and res.returncode != 0:
        raise AssertionError(
            f"{' '.join(map(str, args))} failed ({res.returncode}):\n{res.stdout}\n{res.stderr}"
        )
    return res


def quick_config(tmp_path, **overrides):
    """A config file extending config/quick.yaml with results in tmp_path and optional overrides."""
    cfg = {"extends": str(ROOT / "config" / "quick.yaml"), "results": str(tmp_path / "results")}
    cfg.update(overrides)
    path = tmp_path / "cfg.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


def snakemake_args(cfgfile, *extra):
    return [*SNAKEMAKE, "--configfile", str(ROOT / "config" / "quick.yaml"), str(cfgfile), *extra]


def test_snakemake_lint():
    res = run([*SNAKEMAKE, "--lint"], check=False)
    assert res.returncode == 0, res.stdout + res.stderr


def test_snakefmt_check():
    exe = shutil.which("snakefmt") or str(Path(sys.executable).parent / "snakefmt")
    files = ["Snakefile", *map(str, sorted((ROOT / "workflow" / "rules").glob("*.smk")))]
    res = run([exe, "--check", *files], check=False)
    assert res.returncode == 0, res.stdout + res.stderr


def test_dry_run_default_config():
    res = run([*SNAKEMAKE, "-n", "-c2", "--quiet", "rules"])
    assert "contact_table" in res.stdout + res.stderr


def test_bad_config_is_refused_before_any_job(tmp_path):
    cfg = quick_config(tmp_path, track={"gauge_mm": 14.35})
    res = run(snakemake_args(cfg, "-n", "-c1"), check=False)
    assert res.returncode != 0
    assert "track.gauge_mm = 14.35" in res.stdout + res.stderr


@pytest.mark.slow
def test_real_run_then_only_dependants_rerun(tmp_path):
    cfg = quick_config(tmp_path)
    run(snakemake_args(cfg, "-c2", "all"))
    results = tmp_path / "results"
    for n in (2, 3):
        for ext in ("png", "pdf"):
            f = results / "figures" / f"figure_{n}.{ext}"
            assert f.exists() and f.stat().st_size > 1000, f
    assert not list(results.rglob("*.part*")), "temporary files left behind"
    # the representatives re-evaluated at the reference fidelity; the quick config's search and reference
    # lengths are equal, so the optimisation's values come back exactly (same track, same code)
    from bogiesim.artefacts import read_table

    reps, _ = read_table(results / "evaluation" / "representatives.parquet")
    assert sorted(reps.design) == ["A", "B", "C", "D"] and set(reps.fidelity) == {"reference"}
    for q in ("W_low", "A_high", "CSI", "WNI"):
        assert reps[f"{q}_search"].to_numpy() == pytest.approx(reps[q].to_numpy(), rel=1e-12), q
    # nothing to do on a second run
    res = run(snakemake_args(cfg, "-n", "-c2"))
    assert "Nothing to be done" in res.stdout + res.stderr
    # change one profile parameter: only what depends on WW reruns
    full = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    ww = full["profiles"]["WW"]
    ww["hollow_wear"]["depth_mm"] = ww["hollow_wear"]["depth_mm"] + 0.05
    cfg2 = quick_config(tmp_path, profiles={"WW": ww})
    res = run(snakemake_args(cfg2, "-n", "-c2", "--rerun-triggers", "params", "mtime"))
    out = res.stdout + res.stderr
    jobs = _job_counts(out)
    assert jobs.get("profile") == 1, out
    assert jobs.get("contact_table") == 1 and jobs.get("conicity") == 1, out
    assert {"figure_2", "figure_3"} <= set(jobs), out
    # a reference length reruns the reference evaluations only; a search length reruns the optimisation
    # (and what depends on it) but not the reference designs
    cfg3 = quick_config(tmp_path, scenarios={"A_high": {"length_m": 1000.0}})
    res = run(snakemake_args(cfg3, "-n", "-c2", "--rerun-triggers", "params", "mtime"))
    out = res.stdout + res.stderr
    jobs = _job_counts(out)
    assert {"evaluate_reference_designs", "evaluate_representatives"} <= set(jobs), out
    assert "optimise" not in jobs, out
    cfg4 = quick_config(tmp_path, scenarios={"W_low": {"search_length_m": 250.0}})
    res = run(snakemake_args(cfg4, "-n", "-c2", "--rerun-triggers", "params", "mtime"))
    out = res.stdout + res.stderr
    jobs = _job_counts(out)
    assert {"optimise", "cluster", "evaluate_representatives"} <= set(jobs), out
    assert "evaluate_reference_designs" not in jobs, out


def _job_counts(text):
    """Parse Snakemake's 'Job stats' table into {rule: count}."""
    counts, on = {}, False
    for line in text.splitlines():
        parts = line.split()
        if parts[:2] == ["job", "count"]:
            on = True
            continue
        if on:
            if len(parts) == 2 and parts[1].isdigit():
                if parts[0] != "total":
                    counts[parts[0]] = int(parts[1])
            elif parts and not set(line.replace(" ", "")) <= {"-"}:
                break
    return counts
