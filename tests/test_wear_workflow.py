"""The wear stage of the workflow: one campaign job per Table 3 design and one figure job, planned from the
quick config; each job's params carry its own design only (a changed design reruns only its campaign)."""

import pytest
import yaml
from conftest import ROOT
from test_workflow import _job_counts, quick_config, run, snakemake_args

pytestmark = pytest.mark.xdist_group("snakemake_checkout")  # Snakemake from the checkout, as test_workflow


def test_dry_run_plans_one_wear_campaign_per_design(tmp_path):
    cfg = quick_config(tmp_path)
    out = run(snakemake_args(cfg, "-n", "-c2", "--quiet", "rules", "all"))
    jobs = _job_counts(out.stdout + out.stderr)
    designs = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["reference_designs"]
    # one campaign per Table 3 design and per representative of the front (rep_A-rep_D)
    assert jobs.get("wear_campaign") == len(designs) + 4 and jobs.get("wear_figures") == 1, jobs


def test_wear_params_carry_their_own_design_and_the_campaign_config():
    """wear.smk's params: the design (per job) and campaign_config(config), which leaves out what a campaign
    does not depend on."""
    from bogiesim.config import load_config
    from bogiesim.wear.campaign import campaign_config

    cfg = load_config(ROOT / "config" / "quick.yaml")
    base = campaign_config(cfg)
    edited = yaml.safe_load(yaml.safe_dump(cfg))
    edited["reference_designs"]["A"]["K_px_kN_per_mm"] = 40.0  # a design is not part of the shared params
    edited["figures"]["figure_12"] = {"distances_km": [100.0]}  # nor a figure option
    edited["scenarios"]["W_low"]["length_m"] = 700.0  # nor another scenario's length
    assert campaign_config(edited) == base
    edited["wear"]["campaign"]["smoothing_mm"] = 3.0
    assert campaign_config(edited) != base
