"""Gait analysis on synthetic recordings: cycles, their figures, the human comparison and its signs."""

from __future__ import annotations

import numpy as np
import pytest
from gait_synthetic import DT, SPEED, Program, human_curve, recording

from fsmtool.analysis.cycles import N_POINTS, clean_contact, cut_cycles, normalised, touch_downs
from fsmtool.analysis.gait import PERCENT, analyse, batch_naturalness, gait_naturalness
from fsmtool.analysis.normative import CURVE, RMS_SCALE, SAGITTAL, human_band, naturalness, similarity
from fsmtool.analysis.reference import DEFAULT_REFERENCE, PERCENT_REF, reference
from fsmtool.analysis.series import gait_series
from fsmtool.body.channels import channel


def test_short_gaps_are_chatter_and_long_ones_are_air():
    on = np.array([0, 0, 1, 1, 1, 1, 0, 0, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1], bool)
    cleaned = clean_contact(on, dt=0.01)
    assert not cleaned[:2].any()  # starting in the air stays air
    assert cleaned[6:8].all()  # a 20 ms gap between two touches is chatter (DEBOUNCE)
    assert not cleaned[15:25].any()  # 100 ms in the air is a swing
    assert list(touch_downs(cleaned)) == [2, 25]


def test_cycles_of_a_regular_walk_have_its_figures():
    series = gait_series(*recording())
    cycles = cut_cycles(series)
    left = [c for c in cycles if c.side == 0]
    assert len(left) == 5  # touch-downs at 1..7 s (the run starts on the foot): 6 cycles, the first dropped
    for c in cycles:
        assert c.stride_time == pytest.approx(1.0, abs=DT)
        assert c.stride_length == pytest.approx(SPEED, abs=SPEED * DT * 1.01)
        assert c.stance_share == pytest.approx(0.6, abs=0.01)
        assert c.double_support_share == pytest.approx(0.2, abs=0.01)
        assert c.flight_share == 0.0
    figures = analyse(series).to_metrics()
    assert figures["cadence_steps_per_min"] == pytest.approx(120.0, rel=0.01)
    assert figures["stance_share"]["left"] == pytest.approx(0.6, abs=0.01)
    assert figures["swing_share"]["right"] == pytest.approx(0.4, abs=0.01)
    assert figures["toe_off_percent"]["left"] == pytest.approx(60.0, abs=1.0)
    assert figures["variability_cv"]["stride_time"] < 0.01
    assert figures["asymmetry"]["step_time"] < 0.02


def test_a_limping_walk_shows_its_asymmetry():
    # the right foot lands 0.4 s after the left: left-to-right steps 0.4 s, right-to-left 0.6 s
    figures = analyse(gait_series(*recording(offset=0.4))).to_metrics()
    assert figures["asymmetry"]["step_time"] == pytest.approx(0.4, abs=0.03)
    assert figures["variability_cv"]["step_time"] == pytest.approx(0.2, abs=0.02)


def test_a_run_has_flight_and_no_double_support():
    figures = analyse(gait_series(*recording(stance=0.4))).to_metrics()
    assert figures["double_support_share"] == 0.0
    assert figures["flight_share"] == pytest.approx(0.2, abs=0.01)


def test_heel_toe_chatter_adds_no_cycle():
    ts, tables = recording()
    plain = len(cut_cycles(gait_series(ts, tables)))
    chatter = ts["contact"].copy()
    for t in (2.2, 3.3, 4.1):  # a 10 ms lift in mid-stance of the left foot
        chatter[int(t / DT):int(t / DT) + 2, 0] = False
    assert len(cut_cycles(gait_series({**ts, "contact": chatter}, tables))) == plain


def test_a_bounce_before_the_landing_is_not_a_stride():
    """A foot that touches for 10 ms, flies 100 ms and then lands (the shipped run's feet do) makes one
    cycle, not two."""
    ts, tables = recording()
    plain = cut_cycles(gait_series(ts, tables))
    bounced = ts["contact"].copy()
    for t in range(1, 8):  # each left touch-down at t s comes after a touch at t - 0.11 s
        start = int(round((t - 0.11) / DT))
        bounced[start:start + 2, 0] = True
    cycles = cut_cycles(gait_series({**ts, "contact": bounced}, tables))
    assert [(c.start, c.end) for c in cycles] == [(c.start, c.end) for c in plain]


def test_cycles_are_cut_per_segment():
    series = gait_series(*recording(duration=12.0, segment_switch=6.25))
    analysis = analyse(series)
    assert analysis.composite
    for g in analysis.segments:
        assert g.cycles
        assert all(c.segment == g.segment for c in g.cycles)
        assert all(series.segment[c.start] == series.segment[c.end] for c in g.cycles)
    first, second = (len(g.cycles) for g in analysis.segments)
    # no cycle straddles the switch, and each leg's first cycle in a segment is a start-up
    assert first + second < len(cut_cycles(gait_series(*recording(duration=12.0))))
    metrics = analysis.to_metrics()
    assert [s["machine"] for s in metrics["segments"]] == ["walk", "walk_fast"]
    assert metrics["cycles"]["left"] == sum(s["cycles"]["left"] for s in metrics["segments"])


def test_a_stand_has_no_cycle_and_no_naturalness():
    ts, tables = recording()
    ts["contact"] = np.ones_like(ts["contact"])
    figures = analyse(gait_series(ts, tables)).to_metrics()
    assert figures["cycles"] == {"left": 0, "right": 0}
    assert figures["naturalness"] is None
    assert batch_naturalness({k: (v if k == "time" else v[:, None]) for k, v in ts.items()},
                             Program(tables)).tolist() == [0.0]


def test_normalised_cycles_run_from_touch_down_to_touch_down():
    series = gait_series(*recording())
    cycles = cut_cycles(series)
    ramp = np.repeat(np.arange(series.time.size, dtype=float)[:, None, None], 2, axis=2)
    curves = normalised(ramp, cycles)
    assert curves.shape == (len(cycles), N_POINTS, 1)
    for c, curve in zip(cycles, curves[:, :, 0], strict=True):
        assert curve[0] == c.start and curve[-1] == c.end
        assert np.allclose(np.diff(curve), (c.end - c.start) / (N_POINTS - 1))


def test_the_human_curve_scores_one_and_a_flat_or_flipped_curve_scores_less():
    ref = reference(DEFAULT_REFERENCE)
    for variable in SAGITTAL:
        human = ref.curves[CURVE[variable]].mean
        assert similarity(variable, PERCENT_REF, human) == {"r": 1.0, "rms_deg": 0.0, "score": 1.0}
        assert similarity(variable, PERCENT_REF, np.zeros_like(human))["score"] == 0.0
        assert similarity(variable, PERCENT_REF, -human)["score"] == 0.0
    shifted = {v: human_band(v, PERCENT)[0] + RMS_SCALE for v in SAGITTAL}
    assert naturalness(PERCENT, shifted)["naturalness"] == pytest.approx(np.exp(-1), abs=1e-3)


@pytest.mark.parametrize("world_hip", [False, True])
def test_a_biped_walking_the_human_curves_is_natural(world_hip):
    """fsmtool's signs (knee bent negative, hip recorded as a thigh angle while swinging, the thigh to the
    vertical as hip plus torso pitch) map onto the clinical ones: the human curves themselves score ~1."""
    ts, tables = recording(curves=human_curve, world_hip=world_hip, thigh=True)
    series = gait_series(ts, tables)
    assert gait_naturalness(series) == pytest.approx(1.0, abs=0.02)
    figures = analyse(series).to_metrics()
    assert set(figures["human"]) == set(SAGITTAL)
    assert all(j["r"] > 0.99 and j["rms_deg"] < 1.0 for j in figures["human"].values())
    assert figures["gait_profile_score_deg"] < 1.0
    assert figures["reference"]["key"] == DEFAULT_REFERENCE and "CC-BY-SA" in figures["reference"]["licence"]


def test_the_thigh_is_the_hip_plus_the_torso_pitch():
    """Without the torso's pitch the same hip curves are off the human thigh by it."""
    ts, tables = recording(curves=human_curve, thigh=True)
    lean = np.radians(10.0)
    ts["angle"][:, 0] += lean  # the torso 10 deg further back: the thighs 10 deg further forward
    figures = analyse(gait_series(ts, tables)).to_metrics()
    assert figures["human"]["thigh"]["rms_deg"] == pytest.approx(10.0, abs=0.5)
    assert figures["human"]["knee"]["rms_deg"] < 1.0


def test_the_knee_sign_matters():
    ts, tables = recording(curves=human_curve, thigh=True)
    ts["angle"][:, [channel("knee", 0), channel("knee", 1)]] *= -1  # knee flexion read as extension
    figures = analyse(gait_series(ts, tables)).to_metrics()
    assert figures["human"]["knee"]["score"] == 0.0
    assert figures["naturalness"] < 0.7


def test_gait_profile_score_is_the_rms_of_the_variable_scores():
    """Each curve one SD above the reference mean: every GVS is the RMS of that SD over the cycle and the
    GPS the RMS of those (Baker et al. 2009)."""
    ref = reference(DEFAULT_REFERENCE)
    sd = {v: human_band(v, PERCENT)[1] for v in SAGITTAL}
    up = lambda kind, cycle: human_curve(kind, cycle) + np.interp(  # noqa: E731
        100 * cycle, PERCENT, sd[{"hip": "thigh"}.get(kind, kind)])
    figures = analyse(gait_series(*recording(curves=up, thigh=True))).to_metrics()
    expected = {v: float(np.sqrt(np.mean(ref.curves[CURVE[v]].sd ** 2))) for v in SAGITTAL}
    for v in SAGITTAL:
        for side in ("left", "right"):
            assert figures["gait_variable_scores_deg"][v][side] == pytest.approx(expected[v], abs=0.3)
    gps = float(np.sqrt(np.mean([e ** 2 for e in expected.values()])))
    assert figures["gait_profile_score_deg"] == pytest.approx(gps, abs=0.3)
    assert figures["gait_profile_score_sagittal_deg"] == figures["gait_profile_score_deg"]  # planar


def test_the_chosen_reference_is_recorded_and_the_band_follows_the_speed():
    slow = analyse(gait_series(*recording(speed=0.8, thigh=True)), reference="schwartz2008").to_metrics()
    fast = analyse(gait_series(*recording(speed=1.6, thigh=True)), reference="schwartz2008").to_metrics()
    assert slow["reference"]["key"] == "schwartz2008-slow"
    assert fast["reference"]["key"] == "schwartz2008-fast"
    fixed = analyse(gait_series(*recording(speed=1.6)), reference="schwartz2008-free").to_metrics()
    assert fixed["reference"]["key"] == "schwartz2008-free"
    assert fixed["human"] != fast["human"]  # another curve, other figures


def test_batch_naturalness_scores_each_simulation():
    human, _ = recording(curves=human_curve, thigh=True)
    flat, tables = recording(curves=lambda kind, cycle: np.zeros_like(cycle), thigh=True)
    batch = {k: (human[k] if k == "time" else np.stack([human[k], flat[k]], axis=1)) for k in human}
    scores = batch_naturalness(batch, Program(tables))
    assert scores.shape == (2,)
    assert scores[0] > 0.95 and scores[1] == 0.0
