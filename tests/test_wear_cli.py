"""``bogiesim wear``: a one-step campaign on a tiny route (JSON with units, files written, resume), bad
mileages refused naming the option."""

import json

import pytest
import yaml
from test_wear_campaign import tiny_config

from bogiesim.cli import main


def _config_file(tmp_path):
    path = tmp_path / "cfg.yaml"
    path.write_text(yaml.safe_dump(tiny_config()))  # whole: an `extends` would merge the route's segments
    return path


DESIGN_D = ["--Kpx", "55.6", "--Kpy", "9.2", "--Csx", "320", "--Kncsx", "11.7", "--Csy", "20.1"]


@pytest.mark.slow
def test_wear_cli_one_step_json_files_and_resume(tmp_path, capsys):
    cfg = _config_file(tmp_path)
    out = tmp_path / "out"
    args = [
        "wear",
        *DESIGN_D,
        "--config",
        str(cfg),
        "--until-km",
        "200",
        "--step-km",
        "200",
        "--out",
        str(out),
    ]
    assert main([*args, "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert [s["step"] for s in res["steps"]] == [0, 1]
    s1 = res["steps"][1]
    assert s1["distance_km"] == 200 and s1["max_depth_mm"] > 0 and s1["width_mm"] > 0
    assert 0 < s1["conicity"] < 1 and res["design"]["K_px_kN_per_mm"] == 55.6
    assert res["route"]["R5000"] == pytest.approx(298.27, abs=0.01) and res["restored_steps"] == 0
    for name in ("summary", "depth", "profiles", "distributions"):
        assert (out / f"{name}.parquet").is_file()
    assert {p.suffix for p in (out / "profiles").iterdir()} == {".csv", ".prw"}
    # resumed: nothing to compute, the same numbers; the text report names the units
    assert main([*args, "--resume", "--no-progress"]) == 0
    text = capsys.readouterr().out
    assert "1 restored" in text and "max depth [mm]" in text and f"{s1['max_depth_mm']:15.4f}" in text


def test_wear_cli_refuses_a_mileage_that_is_not_whole_steps(tmp_path, capsys):
    cfg = _config_file(tmp_path)
    code = main(["wear", *DESIGN_D, "--config", str(cfg), "--until-km", "300", "--step-km", "200"])
    err = capsys.readouterr().err
    assert code == 2 and "--until-km = 300 km is not a whole number" in err and "--step-km = 200 km" in err


@pytest.mark.slow
def test_wear_cli_stop_keeps_the_finished_steps(tmp_path, capsys):
    """A step deeper than max_step_depth stops the campaign with the error naming the step, and nothing is
    lost: the tables hold the steps before it (here only the new wheel) with the reason in their
    metadata, and the last good profile is written."""
    from bogiesim.artefacts import read_table

    cfg = tiny_config(max_step_depth_mm=1e-4)
    path = tmp_path / "cfg.yaml"
    path.write_text(yaml.safe_dump(cfg))
    out = tmp_path / "out"
    code = main(["wear", *DESIGN_D, "--config", str(path), "--until-km", "400", "--step-km", "200",
                 "--out", str(out), "--no-progress"])  # fmt: skip
    err = capsys.readouterr().err
    assert code != 0 and "step 1" in err and "max_step_depth" in err
    summary, meta = read_table(out / "summary.parquet")
    assert list(summary["step"]) == [0] and "max_step_depth" in meta["stopped"]
    assert (out / "profiles" / "last_good_0000000km.csv").is_file()
