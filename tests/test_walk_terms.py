"""The search's walking terms (issue 20): each rises when what it measures gets worse, and bad weights are
located findings."""

from __future__ import annotations

import numpy as np
import pytest
from gait_synthetic import human_curve, recording
from test_optimize_search import findings_of, write_search

from fsmtool.analysis import walk_terms as W
from fsmtool.analysis.series import gait_series
from fsmtool.optimize.objective import VALUES, evaluate_terms, term_value, walk_term
from fsmtool.spec.search import Term
from fsmtool.spec.settings import TERM_UNITS, TERMS, WALK_TERMS

DURATION = 8.0  # [s] six steady cycles after the warm-up at a stride of 1 s


def figures(**options) -> dict:
    """The walk figures of a synthetic recording (human curves unless ``curves`` says otherwise)."""
    options.setdefault("curves", human_curve)
    ts, tables = recording(duration=DURATION, **options)
    series = gait_series(ts, tables)
    return W.cycle_figures(series, np.asarray(ts["angle"])[:, 0])


def shifted(joint: str, by: float):
    """The human curves with ``joint``'s moved by ``by`` [deg]."""
    return lambda kind, cycle: human_curve(kind, cycle) + (by if kind == joint else 0.0)


def test_every_walking_term_has_a_unit_and_a_name_in_the_schema():
    from fsmtool.load.schema import load_schema

    objective = load_schema("search")["properties"]["objective"]["properties"]
    for name in WALK_TERMS:
        assert name in TERMS and TERM_UNITS[name] and name in objective


def test_every_declared_term_is_computed_and_documented_with_its_unit():
    """fsmtool/spec/settings.py declares each term once: objective.py computes exactly those, and
    docs/optimize.md's table lists exactly those, each once with the declared unit."""
    import re
    from pathlib import Path

    assert list(VALUES) == list(TERMS)
    text = (Path(__file__).resolve().parents[1] / "docs" / "optimize.md").read_text(encoding="utf-8")
    table = text.split("### Objective terms", 1)[1].split("\n\n")[2]
    rows = re.findall(r"^\| `(\w+)` \|.*\| ([^|]+) \|$", table, re.M)
    assert len(rows) == len(TERMS) and dict(rows) == TERM_UNITS


def test_a_term_without_its_recording_is_refused_by_name():
    from fsmtool.errors import FsmtoolError

    run = {"fell": False, "survived_s": 8.0, "distance_m": 1.0, "mean_speed_mps": 0.1,
           "sum_abs_joint_velocity": 4.0}
    assert term_value(Term("effort", 1.0), run, 8.0) == 0.5
    for name in ("naturalness", "tracking", "no_such_term"):
        with pytest.raises(FsmtoolError, match=f"term '{name}' cannot be computed"):
            term_value(Term(name, 1.0), run, 8.0)


def test_tracking_rises_as_the_curves_leave_the_reference():
    near, far = figures(), figures(curves=shifted("knee", 12.0))
    assert far["knee_rms"] > near["knee_rms"] + 8
    assert walk_term("tracking", far) > walk_term("tracking", near)
    assert far["knee_r"] == pytest.approx(near["knee_r"], abs=1e-6)  # an offset keeps the shape


def test_events_outside_their_bands_cost_how_far_they_are():
    human = figures(stride=1.0, stance=0.6)  # 120 steps/min, toe-off 60 %, double support 20 %
    assert human["cadence"] == pytest.approx(120.0, abs=0.5)
    for name in W.HUMAN_BANDS:
        assert walk_term(name, human) == 0.0
    fast = figures(stride=0.6, stance=0.6)  # 200 steps/min
    assert walk_term("cadence", fast) == pytest.approx(200.0 - 125.0, abs=1.0)
    short = figures(stance=0.52)  # toe-off 52 %, double support 4 %
    assert walk_term("toe_off", short) == pytest.approx(57.0 - 52.0, abs=0.5)
    assert walk_term("double_support", short) == pytest.approx(14.0 - 4.0, abs=0.5)


def test_push_off_and_the_landing_knee():
    human = figures()
    assert human["push_off"] < W.PUSH_OFF_DEG and walk_term("push_off", human) == 0.0
    flat = figures(curves=shifted("ankle", 20.0))  # no plantarflexion left
    assert walk_term("push_off", flat) > 5.0
    assert walk_term("strike_knee", human) == 0.0
    bent = figures(curves=shifted("knee", 30.0))
    assert walk_term("strike_knee", bent) == pytest.approx(human["strike_knee"] + 30.0 - W.STRIKE_KNEE_DEG,
                                                           abs=0.5)


def test_no_steady_cycle_is_the_worst_a_term_says():
    ts, tables = recording(duration=DURATION, curves=human_curve)
    ts["contact"][:] = True  # never lifts a foot: no cycle
    empty = W.cycle_figures(gait_series(ts, tables), np.asarray(ts["angle"])[:, 0])
    assert empty["cycles"] == 0 and walk_term("tracking", empty) == W.NO_CYCLE_DEG
    assert walk_term("cadence", empty) == W.HUMAN_BANDS["cadence"][0]


def test_work_sway_and_bounce_rise_with_what_they_measure():
    ts, tables = recording(duration=DURATION, curves=human_curve)
    series = gait_series(ts, tables)
    work = W.work_per_metre(series, 80.0)
    assert work > 0
    doubled = gait_series({**ts, "torque": 2.0 * np.asarray(ts["torque"])}, tables)
    assert W.work_per_metre(doubled, 80.0) == pytest.approx(2.0 * work)
    time, torso = series.time, np.asarray(ts["angle"])[:, 0]
    assert W.torso_sway(3.0 * torso, time) == pytest.approx(3.0 * W.torso_sway(torso, time))
    assert W.torso_sway(torso, time) == pytest.approx(np.degrees(0.05) / np.sqrt(2), rel=0.02)
    bob = 0.1 * np.sin(2 * np.pi * 2 * time)  # [m/s] vertical speed, twice a stride
    expected = 0.1 * 4 * np.pi / np.sqrt(2)  # [m/s^2] RMS of its derivative
    assert W.bounce(bob, time) == pytest.approx(expected, rel=0.02)
    assert W.bounce(2 * bob, time) > W.bounce(bob, time)


def test_angular_momentum_of_a_rigid_rotation_is_the_inertia_about_the_com():
    import mujoco

    from fsmtool.body import load_body

    biped = load_body("biped2d").biped
    time = np.arange(0.0, 3.0, 0.005)
    rate = 0.8  # [rad/s] the whole body pitching backwards, every joint fixed
    angles = np.zeros((time.size, len(biped.channel_qpos)))
    angles[:, 0] = rate * time
    model = biped.model
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    com = (model.body_mass[:, None] * data.xipos).sum(0) / model.body_mass.sum()
    lever = (data.xipos - com)[:, [0, 2]]
    inertia = sum(model.body_inertia[b, 1] + model.body_mass[b] * (lever[b] ** 2).sum()
                  for b in range(1, model.nbody))  # every body's y axis is the world's at the zero pose
    # a rigid rotation keeps the inertia about the centre of mass: H = I w at every pitch
    assert W.angular_momentum(angles, time, biped) == pytest.approx(inertia * rate, rel=1e-3)
    swinging = angles.copy()
    swinging[:, 1] = 0.5 * np.sin(4 * time)  # a hip swinging on top
    assert W.angular_momentum(swinging, time, biped) != pytest.approx(inertia * rate, rel=1e-2)


def test_a_walking_term_is_weighted_and_its_figures_kept_out_of_the_stored_runs():
    run = {"fell": False, "survived_s": 10.0, "duration_s": 10.0, "distance_m": 12.0,
           "mean_speed_mps": 1.2, "sum_abs_joint_velocity": 100.0,
           "gait": {**figures(), "work": 1.5, "torso": 2.0, "bounce": 3.0, "angular_momentum": 4.0}}
    terms = (Term("work", 2.0), Term("torso", 1.0), Term("cadence", 1.0))
    score = evaluate_terms(terms, {"flat": run}, 10.0)
    assert score.terms == {"work": 1.5, "torso": 2.0, "cadence": 0.0}
    assert score.cost == pytest.approx(2 * 1.5 + 2.0)
    assert "gait" not in score.runs["flat"]


@pytest.mark.parametrize("body, rule", [
    ("objective:\n  tracking: -1\n", "schema.minimum"),
    ("objective:\n  work: {weight: fast}\n", "schema.type"),
    ("objective:\n  bounce: 2e6\n", "schema.maximum"),
    ("objective:\n  toe_off: {weight: 1, band: 3}\n", "schema.unknown-key"),
])
def test_a_bad_weight_is_a_finding_at_its_line(tmp_path, body, rule):
    [finding] = findings_of(write_search(tmp_path, body))
    assert finding.rule == rule and finding.location.line == 6


def test_a_limp_counts_toe_off_by_the_worse_leg():
    from gait_synthetic import contacts

    ts, tables = recording(duration=DURATION, curves=human_curve)
    right = contacts(ts["time"], stance=0.5)[:, 1]  # the right foot lifts at 50 %, the left at 60 %
    ts["contact"] = np.stack([ts["contact"][:, 0], right], axis=1)
    limp = W.cycle_figures(gait_series(ts, tables), np.asarray(ts["angle"])[:, 0])
    assert limp["toe_off"] == pytest.approx(50.0, abs=0.5)
    assert walk_term("toe_off", limp) == pytest.approx(7.0, abs=0.5)
