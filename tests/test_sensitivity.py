"""The sensitivity study (bogiesim.scenarios.sensitivity, .diagnostics): each variant changes exactly the
value it names, the ranks, the limit-cycle criterion on synthetic signals, and the alternative track
spectrum selected by config. No simulation of a whole design: the study itself is a workflow rule."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from bogiesim.config import load_config
from bogiesim.errors import ConfigError
from bogiesim.problem import DESIGN
from bogiesim.scenarios import sensitivity as S
from bogiesim.scenarios.diagnostics import CREST_MAX, lateral_diagnostics, limit_cycle

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def cfg():
    return load_config(ROOT / "config" / "config.yaml")


def _flat(d, prefix=()):
    out = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(_flat(v, (*prefix, k)))
        else:
            out[(*prefix, k)] = v
    return out


def _changed(a, b):
    fa, fb = _flat(a), _flat(b)
    return {k: fb.get(k) for k in set(fa) | set(fb) if fa.get(k, "<absent>") != fb.get(k, "<absent>")}


def test_each_variant_changes_exactly_its_value(cfg):
    vs = S.variants(cfg)
    assert tuple(vs) == S.VARIANT_NAMES
    pairs = sorted({cfg["scenarios"][s]["pair"] for s in S.STUDY_SCENARIOS})
    assert pairs == ["NW-MR", "NW-SR", "WW-SR"]
    expect = {
        "default": {},
        "cone": {},
        "gauge_1433": {("pairs", p, "track", "gauge_mm"): 1433.0 for p in pairs},
        "gauge_1437": {("pairs", p, "track", "gauge_mm"): 1437.0 for p in pairs},
        "n_ld_2": {("vehicle", "n_ld"): 2},
        "n_ld_2_half": {("vehicle", "n_ld"): 2},
        "track_german_low": {("scenarios", "irregularity", "spectrum"): "german_low"},
        "track_x1.5": {("scenarios", "irregularity", "scale"): 1.5},
        "inertias": {("vehicle", "Iz_f_kgm2"): 1847.0 + 1249.0, ("vehicle", "Iy_w_kgm2"): S.SOURCED_IY_W},
        "contact_elastic": {("contact_table", "model"): "elastic"},
    }
    for name, v in vs.items():
        assert _changed(cfg, S.variant_config(cfg, v)) == expect[name], name
        assert v.cone == (name == "cone"), name
        assert v.design_factors == ({"C_sy": 0.5} if name == "n_ld_2_half" else {}), name
    # the config itself is untouched
    assert cfg["vehicle"]["n_ld"] == 1 and "track" not in cfg["pairs"]["NW-SR"]


def test_design_factors_halve_only_c_sy(cfg):
    designs = {
        "D": DESIGN.vector({"K_px": 55.6e6, "K_py": 9.2e6, "C_sx": 320e3, "K_ncsx": 11.7e6, "C_sy": 20.1e3})
    }
    half = S.variant_designs(designs, S.variant(cfg, "n_ld_2_half"))["D"]
    assert half.tolist() == [55.6e6, 9.2e6, 320e3, 11.7e6, 10.05e3]
    same = S.variant_designs(designs, S.variant(cfg, "n_ld_2"))["D"]
    assert np.array_equal(same, designs["D"])


def test_gauge_variant_reaches_the_pair_track_geometry(cfg):
    from bogiesim.scenarios import pair_from_config

    base = pair_from_config(cfg, "NW-SR").track
    var = pair_from_config(S.variant_config(cfg, S.variant(cfg, "gauge_1437")), "NW-SR").track
    assert var.gauge == pytest.approx(base.gauge + 2e-3, abs=1e-12)
    assert var.flange_back == base.flange_back and var.inclination == base.inclination


def test_unknown_variant_names_the_allowed(cfg):
    with pytest.raises(ConfigError, match="not one of .*'default'"):
        S.variant(cfg, "gauge_1500")


def _irr_setup(cfg, **irr):
    """A one-scenario setup on a cheap cone table (the track arrays are what is compared)."""
    from bogiesim.scenarios import (
        build_setup,
        irregularity_spec,
        scenario_specs,
        scenarios_config,
        simulation_spec,
    )
    from bogiesim.stability.cone import cone_table
    from bogiesim.vehicle.params import VehicleParams

    sc = {**cfg["scenarios"], "irregularity": {**cfg["scenarios"]["irregularity"], **irr}}
    sc["A_high"] = {**sc["A_high"], "length_m": 500.0, "search_length_m": 500.0, "lead_in_m": 100.0}
    specs = scenario_specs(sc, ("A_high",))
    v = VehicleParams.from_config(cfg["vehicle"])
    return build_setup(
        v,
        specs,
        irregularity_spec(scenarios_config(sc)),
        simulation_spec(cfg["simulation"]),
        {"WW-SR": cone_table(0.2, r0=v.r0, b0=v.b0)},
    ).scenarios["A_high"]


def test_irregularity_spectrum_and_scale_are_selected_by_config(cfg):
    base = _irr_setup(cfg)
    scaled = _irr_setup(cfg, scale=1.5)
    german = _irr_setup(cfg, spectrum="german_low")
    assert np.abs(base.track.IRR).max() > 0
    # the same phases (same seed): a scale multiplies every row (irregularities, slopes, the fade-in)
    assert np.allclose(scaled.track.IRR, 1.5 * base.track.IRR, rtol=0, atol=1e-15)
    assert not np.allclose(german.track.IRR, base.track.IRR)
    with pytest.raises(ConfigError, match="spectrum"):
        _irr_setup(cfg, spectrum="pink")


def test_german_low_psd_is_the_published_formula():
    """The German high-speed low-interference spectrum, in its usual form (Zhai, Vehicle-Track Coupled
    Dynamics, 2020, §2.4): S(Ω) = A Ωc² / ((Ω² + Ωr²)(Ω² + Ωc²)) for vertical profile and alignment,
    A_g Ωc² Ω² / ((Ω² + Ωr²)(Ω² + Ωc²)(Ω² + Ωs²)) for gauge, in m²/(rad/m); one-sided per (1/m) is 2π S."""
    from bogiesim.track.irregularity import irregularity_psd

    Oc, Or, Os = 0.8246, 0.0206, 0.4380
    f = np.array([1 / 150.0, 1 / 40.0, 1 / 10.0, 1 / 3.0])
    W = 2 * np.pi * f
    base = Oc**2 / ((W**2 + Or**2) * (W**2 + Oc**2))
    for direction, A in (("vertical", 4.032e-7), ("alignment", 2.119e-7)):
        assert irregularity_psd(direction, f, "german_low") == pytest.approx(2 * np.pi * A * base, rel=1e-12)
    gauge = 5.32e-8 * base * W**2 / (W**2 + Os**2)
    assert irregularity_psd("gauge", f, "german_low") == pytest.approx(2 * np.pi * gauge, rel=1e-12)
    # rougher than TB/T 3352 in the lateral alignment that drives the lateral objectives
    from bogiesim.track.irregularity import band_rms

    assert band_rms("alignment", spectrum="german_low") > 3 * band_rms("alignment")


def test_ranks_are_per_variant_lowest_first_failures_last():
    df = pd.DataFrame(
        {
            "variant": ["default"] * 3 + ["x"] * 3,
            "change": [""] * 6,
            "design": ["A", "B", "C"] * 2,
            "W_low": [2.0, 1.0, 1.5, 1.0, 1.0, np.inf],
            "A_high": [3.0, 2.0, 1.0, 1.0, 2.0, 3.0],
            "CSI": [1.0, 2.0, 3.0, 3.0, 2.0, 1.0],
            "WNI": [5.0, 5.0, 4.0, 1.0, 2.0, 3.0],
        }
    )
    r = S.add_ranks(df)
    assert r["rank_W_low"].tolist() == [3, 1, 2, 1, 1, 3]  # ties share the lower rank; +inf last
    assert r["rank_A_high"].tolist() == [3, 2, 1, 1, 2, 3]
    assert r["rank_WNI"].tolist() == [2, 2, 1, 1, 2, 3]
    o = S.orders(r)
    assert o["default"]["W_low"] == "B < C < A" and o["x"]["W_low"] == "A < B < C✗"
    lev = S.leverage(r).set_index("variant")
    assert lev.loc["x", "A_high_max_pct"] == pytest.approx(200.0)  # C: 1 -> 3
    assert lev.loc["x", "W_low_max_pct"] == pytest.approx(50.0)  # A: 2 -> 1; C's failure left out
    for c in S.diagnostic_columns():
        r[c] = False if c.endswith("limit_cycle") else 1.0
    r["status"] = "ok"
    md = S.markdown_tables(r)
    assert "| x |  | A < B < C✗ **≠** (25.0 / 50.0) |" in md  # W_low: A -50 %, B 0 %, C failed
    assert md.count("\n| x | ") == 4  # one order row, three design rows


FS = 200.0


def test_pure_sine_is_a_limit_cycle():
    t = np.arange(int(60 * FS)) / FS
    d = limit_cycle(3e-3 * np.sin(2 * np.pi * 1.25 * t) + 1e-3, FS)
    assert d["crest"] == pytest.approx(np.sqrt(2), rel=1e-3)
    assert d["line_fraction"] > 0.95
    assert d["limit_cycle"] is True


def test_filtered_noise_is_not_a_limit_cycle():
    """White noise through a lightly damped resonator (ζ = 0.05 at 1.25 Hz): so narrow-band that it passes
    the one-line test, but Gaussian, so its crest factor at the 99.9th percentile is 3.29 (Bendat and
    Piersol §3.3; ± 0.2 for the ~250 independent cycles of 2000 s), above CREST_MAX."""
    from scipy.signal import lfilter

    rng = np.random.default_rng(2)
    w0, z = 2 * np.pi * 1.25, 0.05
    r = np.exp(-z * w0 / FS)
    a = [1.0, -2 * r * np.cos(w0 * np.sqrt(1 - z * z) / FS), r * r]
    y = lfilter([1.0], a, rng.standard_normal(int(2000 * FS)))
    d = limit_cycle(y, FS)
    assert d["line_fraction"] > 0.5
    assert d["crest"] == pytest.approx(3.29, abs=0.2)
    assert d["crest"] > CREST_MAX and d["limit_cycle"] is False


def test_limit_cycle_needs_enough_signal():
    with pytest.raises(ConfigError, match="need >= 8 s"):
        limit_cycle(np.sin(np.arange(int(5 * FS)) / FS), FS)


def test_lateral_diagnostics_on_synthetic_channels():
    """Wheelset rail-relative shifts (each the mean of its two wheels' y_rel) and the carbody displacement:
    RMS over the four wheelsets, each signal's own dominant frequency."""
    t = np.arange(int(40 * FS)) / FS
    ws = 2e-3 * np.sin(2 * np.pi * 1.5 * t)
    cb = 5e-3 * np.sin(2 * np.pi * 0.6 * t)
    names = [f"y_rel_w{w}{s}" for w in range(4) for s in "LR"] + ["y_carbody"]
    cols = [ws + (1e-3 if s == "L" else -1e-3) for w in range(4) for s in "LR"] + [cb]
    w = np.column_stack(cols)

    def pick(prefix):
        return [i for i, n in enumerate(names) if n.startswith(prefix)]

    d = lateral_diagnostics(w, pick, FS)
    assert d["ws_rms_mm"] == pytest.approx(2.0 / np.sqrt(2), rel=1e-3)
    assert d["f_ws_hz"] == pytest.approx(1.5, abs=0.05)
    assert d["f_cb_hz"] == pytest.approx(0.6, abs=0.05)
    assert d["limit_cycle"] is True
