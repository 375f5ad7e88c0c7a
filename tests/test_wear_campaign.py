"""The wear route (Table 4 as data, the speed rule, shares, the wheel combination), the campaign (resume after
a kill, a bad step), the worn-profile files and the wear measures."""

import math

import numpy as np
import pytest
from conftest import ROOT

from bogiesim.config import load_config
from bogiesim.errors import ConfigError
from bogiesim.track.layout import RAIL_CENTRE_DISTANCE, G
from bogiesim.units import KMH, MM
from bogiesim.wear import route as wr

TABLE_4 = {  # the paper's Table 4: radius -> (share %, cant mm, transition m, circular m)
    5000: (7, 120, 360, 210),
    5500: (7, 165, 360, 210),
    7000: (10, 145, 360, 210),
    8000: (8, 120, 340, 250),
    9000: (7, 100, 300, 320),
    12000: (1, 80, 220, 480),
}


def test_default_route_is_table_4_with_the_stated_speed_rule():
    route = wr.route_from_config(load_config(ROOT / "config" / "config.yaml")["wear"]["route"])
    assert route.pair == "NW-SR" and math.isclose(route.shares.sum(), 1.0)
    curves = {int(s.radius): s for s in route.segments if s.is_curve}
    assert set(curves) == set(TABLE_4)
    for radius, (share, cant, lt, lc) in TABLE_4.items():
        s = curves[radius]
        assert (s.share, s.cant, s.transition, s.circular) == pytest.approx((share / 100, cant * MM, lt, lc))
        assert s.measured_m == pytest.approx(2 * lt + lc)
        # cant deficiency I = s V^2 / (g R) - h at 300 km/h; above 90 mm the speed is lowered to I = 90 mm
        i300 = RAIL_CENTRE_DISTANCE * (300 * KMH) ** 2 / (G * radius) - cant * MM
        if i300 <= 0.090:
            assert s.speed == pytest.approx(300 * KMH)
        else:
            assert s.speed == pytest.approx(
                math.sqrt(G * radius * (cant * MM + 0.090) / RAIL_CENTRE_DISTANCE)
            )
            assert s.cant_deficiency == pytest.approx(0.090)
    assert curves[5000].speed / KMH == pytest.approx(298.27, abs=0.01)  # the only slowed curve
    assert all(curves[r].speed == pytest.approx(300 * KMH) for r in TABLE_4 if r != 5000)
    (tangent,) = [s for s in route.segments if not s.is_curve]
    assert tangent.share == pytest.approx(0.60) and tangent.speed == pytest.approx(300 * KMH)


def test_route_layout_turns_left_with_the_table_geometry():
    route = wr.route_from_config({"passes": 2, "gap_m": 80.0})
    s = route.specs()["R7000"]
    assert s.measured_m == pytest.approx(2 * (720 + 210) + 80)
    speed, layout, m0, m1 = s.run_geometry(x_start=20.0, vehicle_len=20.0)
    assert (m0, m1) == (pytest.approx(s.lead_in), pytest.approx(s.lead_in + s.measured_m))
    x_circ = 20.0 + s.lead_in + 360 + 105  # middle of the first circular part
    ev = layout.evaluate([x_circ, 20.0 + s.lead_in - 1.0])
    assert ev["kappa"][0] == pytest.approx(1 / 7000) and ev["kappa"][1] == 0.0  # left: kappa > 0
    assert abs(ev["h"][0]) == pytest.approx(0.145)
    assert route.specs()["tangent"].measured_m == pytest.approx(2 * 4000.0)


def test_route_shares_must_sum_to_100():
    segs = {"R5000": {"radius_m": 5000.0, "share_pct": 30.0, "cant_mm": 120.0, "transition_m": 300.0,
                      "circular_m": 200.0},
            "tangent": {"share_pct": 69.5, "length_m": 1000.0}}  # fmt: skip
    with pytest.raises(ConfigError, match=r"sum to 99\.5 %.*R5000 30 %, tangent 69\.5 %"):
        wr.route_from_config({"segments": segs})
    segs["tangent"]["share_pct"] = 70.0
    route = wr.route_from_config({"segments": segs})  # a given segments replaces Table 4 as a whole
    assert route.names == ("R5000", "tangent")


@pytest.mark.parametrize(
    "seg, match",
    [
        (
            {"radius_m": 5000.0, "share_pct": 100.0, "cant_mm": 120.0},
            r"segments\.R: a curve needs \['transition_m', 'circular_m'\]",
        ),
        ({"share_pct": 100.0}, "needs length_m"),
        ({"share_pct": 100.0, "length_m": 500.0, "cant_mm": 50.0}, "apply to curves only"),
        ({"radius_m": 50.0, "share_pct": 100.0}, "radius_m = 50.0"),
        ({"share_pct": 100.0, "length_m": 500.0, "speed_kmh": -3.0}, "speed_kmh = -3.0"),
    ],
)
def test_bad_route_segments_are_refused_naming_the_key(seg, match):
    with pytest.raises(ConfigError, match=match):
        wr.route_from_config({"segments": {"R": seg}})


def test_combine_wheels_is_the_mean_over_mirror_and_direction():
    rng = np.random.default_rng(1)
    d = rng.random((8, 5))
    both = wr.combine_wheels(d)
    assert both == pytest.approx(d.mean(axis=0))
    outer = wr.combine_wheels(d, wr.WHEEL_CLASSES["outer"])  # w0L w0R w3L w3R
    assert outer == pytest.approx((d[0] + d[1] + d[6] + d[7]) / 4)
    inner = wr.combine_wheels(d, wr.WHEEL_CLASSES["inner"])
    assert 0.5 * (outer + inner) == pytest.approx(both)
    with pytest.raises(ConfigError, match="shape"):
        wr.combine_wheels(d[:4])


def test_wear_measures_closed_form():
    from bogiesim.wear.campaign import wear_measures

    grid = np.linspace(-0.02, 0.02, 401)
    depth = np.clip(1e-4 * (1 - np.abs(grid) / 0.01), 0, None)  # a triangle 20 mm wide at the base
    dmax, width = wear_measures(grid, depth, 0.1)
    assert dmax == pytest.approx(1e-4)
    assert width == pytest.approx(2 * 0.009, abs=1e-4)  # depth >= 10 % of the maximum: |s| <= 9 mm
    assert wear_measures(grid, np.zeros_like(grid), 0.1) == (0.0, 0.0)


def test_campaign_mileage_must_be_whole_steps():
    from bogiesim.wear.campaign import CampaignSettings

    with pytest.raises(ConfigError, match="until_km = 25000 km is not a whole number .* step_km = 10000 km"):
        CampaignSettings.from_config({"until_km": 25000.0})
    assert CampaignSettings.from_config({"until_km": 30000.0}).n_steps == 3


def test_substep_length_keeps_each_update_below_the_limit_and_ends_the_step():
    from bogiesim.wear.campaign import CampaignSettings, substep_length

    st = CampaignSettings.from_config({"max_update_depth_mm": 0.05, "max_substeps": 4})
    step = st.step  # 10^4 km
    assert substep_length(1e-12, step, 0, st) == step  # 0.01 mm over the step: one update
    rate = 0.2e-3 / step  # 0.2 mm over the step: four updates of 0.05 mm
    lengths, left = [], step
    while left > 1e-9 * step:
        lengths.append(substep_length(rate, left, len(lengths), st))
        left -= lengths[-1]
    assert lengths == pytest.approx([step / 4] * 4)
    rate = 2e-3 / step  # 2 mm: the four allowed sub-steps share the step evenly, the last takes the rest
    lengths, left = [], step
    while left > 1e-9 * step:
        lengths.append(substep_length(rate, left, len(lengths), st))
        left -= lengths[-1]
    assert len(lengths) == 4 and sum(lengths) == pytest.approx(step)


# ---- the campaign on a tiny config ------------------------------------------------------------------------


def tiny_config(**campaign):
    """The config with a two-segment route of a few hundred metres, two 200 km steps, a coarse wear grid."""
    cfg = load_config(ROOT / "config" / "config.yaml")
    cfg["wear"] = {
        "model": {"n_strips": 8, "n_x": 8},
        "route": {
            "lead_in_m": 250.0,
            "segments": {
                "R5000": {
                    "radius_m": 5000.0,
                    "share_pct": 40.0,
                    "cant_mm": 120.0,
                    "transition_m": 40.0,
                    "circular_m": 40.0,
                },
                "tangent": {"share_pct": 60.0, "length_m": 200.0},
            },  # fmt: skip
        },
        "campaign": {
            "step_km": 200.0,
            "until_km": 400.0,
            "output_rate_hz": 50.0,
            "table_dy_mm": 0.2,
            "distribution_samples": 200,
            **campaign,
        },  # fmt: skip
    }
    return cfg


class Killed(Exception):
    pass


@pytest.mark.slow
def test_campaign_resumes_after_a_kill_with_the_same_result(tmp_path):
    from bogiesim.wear.campaign import CampaignSetup, checkpoint_for, depth_frame, run_campaign, summary_frame

    setup = CampaignSetup.from_config(tiny_config())
    x = np.array(list(setup.vehicle.design().values()))
    full = run_campaign(setup, x, checkpoint=checkpoint_for(tmp_path / "a", setup, x)).records
    assert [r.step for r in full] == [0, 1, 2] and full[-1].distance == pytest.approx(400e3)
    assert full[2].max_depth > full[1].max_depth > 0 and full[2].width > 0
    assert np.all(np.diff(full[2].profile_s) > 0)

    def kill(rec, total):
        if rec.step == 1:
            raise Killed

    ck = checkpoint_for(tmp_path / "b", setup, x)
    with pytest.raises(Killed):
        run_campaign(setup, x, checkpoint=ck, on_step=kill)
    resumed = run_campaign(setup, x, checkpoint=ck)
    assert resumed.restored == 2  # the new wheel and step 1 from the state, step 2 computed
    for a, b in zip(full, resumed.records, strict=True):
        assert np.array_equal(a.profile_z, b.profile_z) and np.array_equal(a.depth, b.depth)
        assert (a.conicity, a.critical_speed, a.max_depth) == (b.conicity, b.critical_speed, b.max_depth)
    s1, s2 = summary_frame(full, "X"), summary_frame(resumed.records, "X")
    cols = ["step", "distance_m", "max_depth_m", "width_m", "conicity", "critical_speed_m_per_s"]
    assert s1[cols].equals(s2[cols])
    d = depth_frame(full, setup.grid, "X")
    assert len(d) == 3 * setup.grid.size and (d["depth_m"] >= -1e-12).all()
    # a changed setting never resumes the old state
    other = CampaignSetup.from_config(tiny_config(smoothing_mm=3.0))
    assert checkpoint_for(tmp_path / "b", other, x).key != ck.key
    longer = CampaignSetup.from_config(tiny_config(until_km=600.0))  # a longer campaign continues
    assert checkpoint_for(tmp_path / "b", longer, x).key == ck.key


@pytest.mark.slow
def test_a_too_deep_step_stops_naming_the_step_and_keeps_the_last_good_state(tmp_path):
    from bogiesim.wear.campaign import (
        CampaignSetup,
        CampaignStopped,
        checkpoint_for,
        run_campaign,
        stored_steps,
    )

    setup = CampaignSetup.from_config(tiny_config(max_step_depth_mm=1e-6))
    x = np.array(list(setup.vehicle.design().values()))
    ck = checkpoint_for(tmp_path, setup, x)
    with pytest.raises(
        CampaignStopped, match=r"step 1 \(0 -> 200 km\).*exceeds max_step_depth = 1e-06 mm"
    ) as e:
        run_campaign(setup, x, checkpoint=ck)
    assert e.value.step == 1 and e.value.last_good.step == 0
    assert [r.step for r in stored_steps(ck)] == [0]  # the new wheel kept, nothing half-written


@pytest.mark.slow
def test_adaptive_update_runs_a_deep_step_as_sub_steps():
    """A step whose rate would wear more than max_update_depth runs as sub-steps on the profile each one
    wore; the record covers the whole step: its worn depth is the sum of the sub-steps' (to the normal
    projection of the update) and the mileage is the step's."""
    from bogiesim.wear.campaign import CampaignSetup, campaign_step, initial_record

    setup = CampaignSetup.from_config(tiny_config(max_update_depth_mm=1e-4, max_substeps=3, until_km=200.0))
    x = np.array(list(setup.vehicle.design().values()))
    rec, _ = campaign_step(setup, x, initial_record(setup, x))
    assert rec.substeps == 3 and rec.distance == pytest.approx(200e3)
    tread = np.abs(setup.grid) <= 0.035
    assert rec.depth[tread] == pytest.approx(rec.step_depth[tread], abs=0.02 * rec.max_depth)
    one = CampaignSetup.from_config(tiny_config(until_km=200.0, max_update_depth_mm=5.0))
    rec1, _ = campaign_step(one, x, initial_record(one, x))
    assert rec1.substeps == 1
    # the sub-stepped step wears the same order of depth as the single update (the profile changes little)
    assert rec.max_depth == pytest.approx(rec1.max_depth, rel=0.3)


def test_worn_profile_files_read_back_through_the_project_reader(tmp_path):
    from bogiesim.profiles import build_profile, hollow_wear, load_profile
    from bogiesim.wear.campaign import StepRecord, write_worn_profiles

    new = load_profile("S1002CN")
    worn = hollow_wear(new, depth_mm=0.4, width_mm=40.0, centre_mm=-5.0)
    z = np.zeros(3)
    rec = StepRecord(3, 30e6, worn.s, worn.z, z, z, z, {}, 0.0, 0.0, 0.2, 100.0, "hopf", "bogie hunting")
    paths = write_worn_profiles([rec], new, tmp_path, stem="wheel_D")
    assert sorted(p.name for p in paths) == ["wheel_D_0030000km.csv", "wheel_D_0030000km.prw"]
    for p in paths:
        back = load_profile(p, kind="wheel", origin="file")  # absolute: the worn radius at s = 0 kept
        assert np.allclose(back.s, worn.s, atol=1e-11) and np.allclose(back.z, worn.z, atol=1e-11)
        fed = build_profile("X", {"kind": "wheel", "file": str(p)})  # profiles: {X: {file: ...}}
        assert fed.kind == "wheel" and fed(0.0) == pytest.approx(0.0, abs=1e-12)  # referred to s = 0
        inner = worn.s[100:-100]
        assert np.allclose(fed(inner), worn(inner) - worn(0.0), atol=1e-9)


@pytest.mark.slow
def test_calibrated_first_step_of_the_baseline_is_the_documented_one():
    """The calibration chain (elastic contact tables, the KTH map, wear.model.k_scale, the route, the adaptive
    update): the default config's first 10^4 km step of the baseline design (Table 3's D) wears the new
    wheel 0.114 mm (docs/physics.md §7.6; 25 x 10^4 km of it average 0.031 mm per 10^4 km, inside the
    0.03-0.06 measured on Chinese EMUs: `bogiesim wear`). A change to the contact, the law or the route that
    moves this step means the calibration has to be redone, which this test says."""
    from bogiesim.wear.campaign import CampaignSetup, campaign_step, initial_record

    cfg = load_config(ROOT / "config" / "config.yaml")
    setup = CampaignSetup.from_config(cfg)
    assert setup.model.k_scale == pytest.approx(0.060)
    x = np.array(list(setup.vehicle.design().values()))
    rec, _ = campaign_step(setup, x, initial_record(setup, x))
    assert rec.max_depth == pytest.approx(0.1144e-3, rel=0.03)
    assert rec.substeps >= 2  # the running-in step is deeper than one 0.05 mm update


def test_worn_conicity_is_the_standard_rigid_one_at_every_recorded_amplitude():
    """The campaign's conicity of a wheel is EN 15302's, from the rigid contact geometry, whatever contact
    model the wear runs use (here elastic): the same number `bogiesim conicity` and the stability study give
    for the pair, at the main amplitude and at each of conicity_amplitudes_mm; the summary has one conicity
    and one critical-speed column per amplitude."""
    from dataclasses import replace

    from bogiesim.contact.conicity import equivalent_conicity
    from bogiesim.profiles import hollow_wear
    from bogiesim.wear.campaign import CampaignSetup, StepRecord, _stability, summary_frame

    cfg = tiny_config(conicity_amplitudes_mm=[4.0, 2.0, 2.0])
    setup = CampaignSetup.from_config(cfg)
    assert setup.pair.elastic is not None and setup.settings.conicity_amplitudes == (2e-3, 4e-3)
    x = np.array(list(setup.vehicle.design().values()))
    worn = hollow_wear(setup.pair.wheel, depth_mm=0.4, width_mm=30.0, centre_mm=0.0)
    for wheel in (setup.pair.wheel, worn):
        rigid, run = replace(setup.pair, wheel=wheel).tables()
        assert run is not rigid and len(run.y) == len(rigid.y)  # the runs' table is the elastic one
        main, function = _stability(setup, x, rigid)
        assert main[0] == pytest.approx(equivalent_conicity(rigid, 3e-3, r0=setup.vehicle.r0), rel=1e-12)
        assert sorted(function) == [2e-3, 4e-3]
        for a, (lam, speed, status, _) in function.items():
            assert lam == pytest.approx(equivalent_conicity(rigid, a, r0=setup.vehicle.r0), rel=1e-12)
            assert speed > 0 and status
    z = np.zeros(3)
    rec = StepRecord(1, 1e7, worn.s, worn.z, z, z, z, {}, 0.0, 0.0, main[0], main[1], main[2], main[3],
                     conicity_function=function)  # fmt: skip
    row = summary_frame([rec], "D").iloc[0]
    assert row["conicity_2mm"] == function[2e-3][0] and row["critical_speed_4mm_m_per_s"] == function[4e-3][1]
    with pytest.raises(ConfigError, match="conicity_amplitudes_mm"):
        CampaignSetup.from_config(tiny_config(conicity_amplitudes_mm=[0.1]))


def test_worn_stability_figure_draws_every_recorded_amplitude(tmp_path):
    """figure_wear_stability: the main amplitude solid per design, each other amplitude of the summary's
    conicity function as a thin line of the design's colour, an infinite critical speed not joined."""
    import pandas as pd

    from bogiesim.plots.wear import _amplitude_columns, figure_wear_stability

    rows = []
    for d, lam in (("D", 0.2), ("B", 0.1)):
        for k in range(3):
            rows.append({"design": d, "distance_m": k * 1e7, "conicity": lam, "critical_speed_m_per_s": 150.0,
                         "conicity_2mm": lam / 2, "critical_speed_2mm_m_per_s": math.inf,
                         "conicity_3mm": lam, "critical_speed_3mm_m_per_s": 150.0,
                         "conicity_4p5mm": 2 * lam, "critical_speed_4p5mm_m_per_s": 100.0})  # fmt: skip
    summary = pd.DataFrame(rows)
    assert [a for a, _, _ in _amplitude_columns(summary, 3.0)] == [2.0, 4.5]
    fig = figure_wear_stability(summary, main_amplitude_mm=3.0)
    a, b = fig.axes
    labels = [t.get_text() for t in a.get_legend().get_texts()]
    assert labels == ["D", "B", "at 2 mm", "at 4.5 mm", "at 3 mm"]  # designs in the order given
    thin = [ln for ln in a.lines if ln.get_linewidth() == 0.8 and len(ln.get_xdata())]
    assert len(thin) == 4 and {ln.get_linestyle() for ln in thin} == {"--", ":"}
    fig.savefig(tmp_path / "f.png")
