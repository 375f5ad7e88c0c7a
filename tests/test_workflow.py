"""The workflow itself: lint, formatting, dry run, a real run on the quick config, and rerun triggers.

The real run writes into a temporary results folder (config key ``results``), so the checkout is untouched.
"""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
# Snakemake runs from the checkout (its .snakemake/ lock and metadata): one xdist worker runs them all
pytestmark = pytest.mark.xdist_group("snakemake_checkout")


def read_table_(path):
    from bogiesim.artefacts import read_table

    return read_table(path)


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
    out = res.stdout + res.stderr
    assert "contact_table" in out
    assert "wear_campaign" in out and "wear_figures" in out
    # the stability rules: one job per design (Table 3's A-D and the front's rep_A-rep_D) and per
    # design and Figure 10 pair, all in `all`
    jobs = _job_counts(out)
    assert jobs["root_locus"] == 8 and jobs["linear_critical_speed"] == 8, out
    assert jobs["lateral_performance"] == 8 * 3, out
    assert {"figure_8", "figure_10", "linear_critical_speed_figure"} <= set(jobs), out


def test_dry_run_stability_designs(tmp_path):
    """A Table 3 design's stability jobs need no optimisation; a representative's read the clustering's
    Table 3 (and so wait for it); an unknown design name is refused naming the known ones."""
    cfg = quick_config(tmp_path)
    results = tmp_path / "results" / "stability"
    table3 = [str(results / f) for f in ("root_locus_A.parquet", "lateral_B_WW-SR.parquet")]
    jobs = _job_counts(run(snakemake_args(cfg, "-n", "-c1", *table3)).stdout)
    assert set(jobs) == {"root_locus", "lateral_performance"}, jobs
    reps = [str(results / f) for f in ("linear_critical_speed_rep_C.parquet", "lateral_rep_A_NW-MR.parquet")]
    jobs = _job_counts(run(snakemake_args(cfg, "-n", "-c1", *reps)).stdout)
    assert {"optimise", "cluster", "linear_critical_speed", "lateral_performance"} <= set(jobs), jobs
    res = run(snakemake_args(cfg, "-n", "-c1", str(results / "root_locus_E.parquet")), check=False)
    assert res.returncode != 0
    msg = "design 'E' is not one of the stability designs ['A', 'B', 'C', 'D', 'rep_A'"
    assert msg in res.stdout + res.stderr


def test_dry_run_includes_the_stability_targets(tmp_path):
    """rule all builds one bifurcation and one periodic-orbit job per (design, stability pair): Table 3's four
    and the front's four representatives on three pairs; the critical-speed table and Figure 9; a changed
    stability setting reruns those, nothing upstream of them; a bad shooting budget is refused before any
    job."""
    res = run(snakemake_args(quick_config(tmp_path), "-n", "-c2", "all"))
    jobs = _job_counts(res.stdout + res.stderr)
    assert jobs.get("bifurcation") == 24 and jobs.get("critical_speeds") == 1 and jobs.get("figure_9") == 1
    assert jobs.get("periodic") == 24
    cfg = quick_config(tmp_path, stability={"pairs": ["NW-SR"], "speed_step_kmh": 100.0})
    res = run(snakemake_args(cfg, "-n", "-c2", str(tmp_path / "results" / "figures" / "figure_9.png")))
    jobs = _job_counts(res.stdout + res.stderr)
    assert jobs.get("bifurcation") == 8 and jobs.get("periodic") == 8 and "root_locus" not in jobs, res.stdout
    bad = quick_config(tmp_path, stability={"pairs": ["XX-SR"]})
    res = run(snakemake_args(bad, "-n", "-c1"), check=False)
    assert res.returncode != 0 and "stability.pairs[0] = 'XX-SR'" in res.stdout + res.stderr
    bad = quick_config(tmp_path, stability={"periodic_max_points": -3})
    res = run(snakemake_args(bad, "-n", "-c1"), check=False)
    assert res.returncode != 0 and "stability.periodic_max_points" in res.stdout + res.stderr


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
    for name in ("figure_11", "figure_12", "figure_13", "wear_stability"):  # the quick wear campaign
        assert (results / "figures" / f"{name}.png").stat().st_size > 1000, name
    assert len(list((results / "wear" / "D" / "profiles").glob("*.prw"))) == 3  # new wheel + 2 steps
    for ext in ("png", "pdf"):
        f = results / "figures" / f"figure_9.{ext}"
        assert f.exists() and f.stat().st_size > 1000, f
    crit, _ = read_table_(results / "stability" / "critical_speeds.parquet")
    assert len(crit) == 24 and not crit[["linear_critical_speed_kmh", "nonlinear_critical_speed_kmh",
                                           "top_amplitude_mm"]].isna().any().any()  # fmt: skip
    assert set(crit["bifurcation_type"]) <= {"subcritical", "supercritical", "no limit cycle", "undetermined"}
    assert crit["type_reason"].str.len().min() > 0 and crit["shooting_status"].str.len().min() > 0
    periodic = list((results / "stability").glob("periodic_*.parquet"))
    assert len(periodic) == 24
    assert not (results / ".state" / "stability").exists() or not any(
        (results / ".state" / "stability").rglob("*.pkl")
    )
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
    # a changed shooting budget reruns the periodic jobs, the critical-speed table and Figure 9 only
    cfg7 = quick_config(tmp_path, stability={"periodic_max_points": 1})
    res = run(snakemake_args(cfg7, "-n", "-c2", "--rerun-triggers", "params", "mtime"))
    jobs = _job_counts(res.stdout + res.stderr)
    assert jobs.get("periodic") == 24, jobs
    assert set(jobs) == {"periodic", "critical_speeds", "figure_9", "all"}, jobs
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
    # a profile and a pair used only by Figure 3: Figure 3 and its geometry rerun, no simulation does
    s1002 = {
        **full["profiles"]["S1002"],
        "hollow_wear": {"depth_mm": 0.3, "width_mm": 40.0, "centre_mm": 0.0},
    }
    s1002_sr = {**full["pairs"]["S1002-SR"], "track": {"flange_back_mm": 1359.0}}
    cfg5 = quick_config(tmp_path, profiles={"S1002": s1002}, pairs={"S1002-SR": s1002_sr})
    res = run(snakemake_args(cfg5, "-n", "-c2", "--rerun-triggers", "params", "mtime"))
    out = res.stdout + res.stderr
    jobs = _job_counts(out)
    assert jobs.get("profile") == 1 and jobs.get("contact_table") == 1 and jobs.get("conicity") == 1, out
    assert "figure_3" in jobs, out
    assert set(jobs) <= {"profile", "contact_table", "conicity", "figure_3", "all"}, out
    # the same from the summary, per file (Snakemake 9.27's --list-changes params lists every output)
    res = run(snakemake_args(cfg5, "--summary"))
    rows = [line.split("\t") for line in res.stdout.splitlines()[1:] if line.count("\t") >= 5]
    pending = {Path(r[0]).name for r in rows if r[5] != "no update"}
    assert pending == {
        "profile_S1002.parquet",
        "contact_S1002-SR.parquet",
        "conicity_S1002-SR.parquet",
        "figure_3.png",
        "figure_3.pdf",
    }, res.stdout
    assert {Path(r[0]).name: r[4] for r in rows}["profile_S1002.parquet"] == "params changed", res.stdout
    # a reference length reruns the reference evaluations only; a search length reruns the optimisation
    # (and what depends on it) but not the reference designs
    cfg3 = quick_config(tmp_path, scenarios={"A_high": {"length_m": 1000.0}})
    res = run(snakemake_args(cfg3, "-n", "-c2", "--rerun-triggers", "params", "mtime"))
    out = res.stdout + res.stderr
    jobs = _job_counts(out)
    assert {"evaluate_reference_designs", "evaluate_representatives"} <= set(jobs), out
    assert "optimise" not in jobs, out
    # a changed design reruns its own wear campaign, not the others'
    designs = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["reference_designs"]
    cfg6 = quick_config(tmp_path, reference_designs={"A": {**designs["A"], "K_px_kN_per_mm": 45.0}})
    res = run(snakemake_args(cfg6, "-n", "-c2", "--rerun-triggers", "params", "mtime"))
    jobs = _job_counts(res.stdout + res.stderr)
    assert jobs.get("wear_campaign") == 1 and jobs.get("wear_figures") == 1, res.stdout
    cfg4 = quick_config(tmp_path, scenarios={"W_low": {"search_length_m": 250.0}})
    res = run(snakemake_args(cfg4, "-n", "-c2", "--rerun-triggers", "params", "mtime"))
    out = res.stdout + res.stderr
    jobs = _job_counts(out)
    assert {"optimise", "cluster", "evaluate_representatives"} <= set(jobs), out
    assert "evaluate_reference_designs" not in jobs, out


def test_figure_only_profiles_are_no_part_of_the_simulation_params():
    """The optimisation's and the evaluations' params (and the resume key) leave out the profiles and
    pairs that no running scenario drives on, and keep every one that a scenario does."""
    from bogiesim.config import load_config
    from bogiesim.optimise.evaluators import problem_config

    cfg = load_config(ROOT / "config" / "config.yaml")
    base = problem_config(cfg)
    assert sorted(base["pairs"]) == ["NW-MR", "NW-SR", "WW-SR"]
    assert sorted(base["profiles"]) == ["MR", "NW", "SR", "WW"]
    edited = yaml.safe_load(yaml.safe_dump(cfg))
    edited["profiles"]["S1002"]["hollow_wear"] = {"depth_mm": 0.3, "width_mm": 40.0, "centre_mm": 0.0}
    edited["pairs"]["S1002-SR"]["track"] = {"flange_back_mm": 1359.0}
    assert problem_config(edited) == base
    edited["profiles"]["MR"]["gauge_corner_grinding"]["depth_mm"] = 1.0  # MR: the W_low scenario's rail
    assert problem_config(edited) != base
    no_pair = yaml.safe_load(yaml.safe_dump(cfg))
    del no_pair["scenarios"]["curve"]["pair"]  # a library default: which pair is not known here
    assert sorted(problem_config(no_pair)["pairs"]) == sorted(cfg["pairs"])


def test_slurm_profile_dry_run(tmp_path):
    """The SLURM profile parses and plans every job of the paper's config, and the heavy rules ask the
    scheduler for the threads, memory and runtime their sizing gives (a dry run submits nothing)."""
    pytest.importorskip(
        "snakemake_executor_plugin_slurm",
        reason="the SLURM profile needs snakemake-executor-plugin-slurm (pip install -e '.[dev]')",
    )
    cfg = tmp_path / "cfg.yaml"
    cfg.write_text(yaml.safe_dump({"results": str(tmp_path / "results")}))
    profile = ROOT / "workflow" / "profiles" / "slurm"
    res = run([*SNAKEMAKE, "-n", "--profile", str(profile), "--configfile", str(cfg)])
    out = res.stdout + res.stderr
    jobs = _job_counts(out)
    assert {"optimise", "evaluate_reference_designs", "evaluate_representatives", "figure_3"} <= set(jobs)
    blocks = {}
    for block in out.split("rule ")[1:]:
        name, _, body = block.partition(":")
        blocks.setdefault(name.strip(), body)
    opt = blocks["optimise"]
    threads = int(re.search(r"threads: (\d+)", opt).group(1))
    assert threads == 32  # the profile's cores: the optimisation takes them all
    assert f"mem_mb={1500 + 700 * threads}," in opt
    assert "runtime=" in opt and "slurm_account=" in opt
    runtime = int(re.search(r"runtime=(\d+)", opt).group(1))
    assert runtime == int(2 * 1500 * 12 * 1.1 / threads / 60) + 15  # the paper's 1500 x 12 designs
    ref = blocks["evaluate_reference_designs"]
    assert re.search(r"threads: 4\b", ref) and f"mem_mb={1500 + 700 * 4}," in ref  # one per Table 3 design
    light = blocks["figure_3"]
    assert "mem_mb=2000," in light and "runtime=30" in light and "threads:" not in light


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
