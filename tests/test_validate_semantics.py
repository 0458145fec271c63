"""Semantic checks on machines built in code: graph, durations, gains, stances, joint limits."""

from __future__ import annotations

import math

import pytest

from fsmtool.check.semantics import TORSO_RANGE, check_machine
from fsmtool.spec import Exit, Gains, Machine, Stance, State

GAINS = {kind: Gains(300.0, 30.0) for kind in ("torso", "hip", "knee", "ankle")}


def _m(*states, **kw) -> Machine:
    kw.setdefault("gains", GAINS)
    return Machine(name="t", states=states, **kw)


def _rules(machine) -> list[str]:
    return sorted(f.rule for f in check_machine(machine))


def test_a_sound_machine_has_no_finding():
    m = _m(State("a", 0.3, targets={"swing_hip": 0.5}), State("b", 0.3, Exit.SWING_CONTACT, Stance.RIGHT))
    assert check_machine(m) == []


def test_findings_of_a_machine_without_source_name_no_line():
    finding = check_machine(_m(State("a", -1.0)))[0]
    assert finding.rule == "semantics.duration"
    assert finding.location.file == "<machine>" and finding.location.line is None
    assert finding.location.json_path == "/states/0/duration"


@pytest.mark.parametrize("duration", [0.0, -0.5, math.inf, math.nan])
def test_timed_states_need_a_finite_positive_duration(duration):
    assert _rules(_m(State("a", duration))) == ["semantics.duration"]
    assert _rules(_m(State("a", duration, Exit.SWING_CONTACT))) == ["semantics.duration"]


def test_held_state_ignores_a_missing_duration():
    assert _rules(_m(State("a", math.inf, Exit.NEVER))) == []


def test_held_state_may_keep_a_duration():
    assert _rules(_m(State("a", 5.0, Exit.NEVER))) == []


def test_gains_must_be_finite_and_non_negative():
    gains = dict(GAINS, knee=Gains(-1.0, 30.0), ankle=Gains(300.0, math.inf))
    m = _m(State("a", 0.3, gains={"hip": Gains(math.nan, 1.0)}), gains=gains)
    messages = [f.message for f in check_machine(m)]
    assert len(messages) == 3 and all("gains must be finite and >= 0" in s for s in messages)


def test_every_driven_role_needs_gains():
    gains = {"torso": Gains(1, 1), "hip": Gains(1, 1), "knee": Gains(1, 1)}
    findings = check_machine(_m(State("a", 0.3), gains=gains))
    assert [f.message for f in findings] == [
        "no gains for swing_ankle, stance_ankle: give 'ankle' (or 'swing_ankle', 'stance_ankle') under gains"]
    # A double-support state drives no swing leg: its ankles only need stance gains.
    both = State("s", math.inf, Exit.NEVER, Stance.BOTH, gains={"stance_ankle": Gains(1, 1)})
    assert check_machine(_m(both, gains=gains)) == []


def test_duplicate_state_names():
    assert _rules(_m(State("a", 0.3), State("a", 0.3))) == ["semantics.duplicate-state"]


def test_unknown_successor_and_initial():
    findings = check_machine(_m(State("lift", 0.3, next="strke"), State("strike", 0.3), initial="lfit"))
    assert sorted(f.rule for f in findings) == ["semantics.unknown-initial", "semantics.unknown-successor"]
    assert all("did you mean" in f.message for f in findings)


def test_unreachable_state_and_a_held_state_ends_the_graph():
    m = _m(State("a", 0.3, next="c"), State("b", 0.3), State("c", math.inf, Exit.NEVER), State("d", 0.3))
    unreached = [f.message for f in check_machine(m)]
    assert unreached == ["state 'b' is never reached from initial state 'a'",
                         "state 'd' is never reached from initial state 'a'"]


def test_reachability_follows_the_mirrored_half_of_a_symmetric_machine():
    # a -> b -> a (back: mirrored) -> b ...; c follows b only by `next`, which exists in both halves
    m = _m(State("a", 0.3), State("b", 0.3, next="a"), State("c", 0.3), symmetric=True)
    assert [f.message for f in check_machine(m)] == ["state 'c' is never reached from initial state 'a'"]


def test_double_support_has_no_swing_targets_nor_swing_contact():
    m = _m(State("s", 1.0, Exit.SWING_CONTACT, Stance.BOTH, targets={"swing_knee": -0.3, "torso": 0.0}))
    assert _rules(m) == ["semantics.stance", "semantics.stance"]


def test_swing_hip_limit_is_relative_to_the_torso():
    # hip_r range [-1.2, 2.2]: 2.1 with the torso upright is fine, with the torso leaning back (+0.2) too,
    # but with the torso leaning forward (-0.2) the hip must flex to 2.3.
    assert _rules(_m(State("a", 0.3, targets={"swing_hip": 2.1}))) == []
    assert _rules(_m(State("a", 0.3, targets={"swing_hip": 2.1, "torso": 0.2}))) == []
    findings = check_machine(_m(State("a", 0.3, targets={"swing_hip": 2.1, "torso": -0.2})))
    assert [f.rule for f in findings] == ["semantics.joint-limit"]
    assert "joint 'hip_r' at 2.3 rad" in findings[0].message


def test_joint_limits_use_the_legs_of_the_stance():
    state = State("a", 0.3, Exit.TIMEOUT, Stance.RIGHT, targets={"stance_knee": 0.2, "swing_ankle": 1.0})
    messages = sorted(f.message for f in check_machine(_m(state)))
    assert len(messages) == 2
    assert "stance_knee" in messages[0] and "joint 'knee_r'" in messages[0]
    assert "swing_ankle" in messages[1] and "joint 'ankle_l'" in messages[1]


@pytest.mark.parametrize("torso,bad", [(TORSO_RANGE[0] - 0.01, True), (TORSO_RANGE[1], False),
                                       (math.nan, True)])
def test_torso_range(torso, bad):
    assert bool(_rules(_m(State("a", 0.3, targets={"torso": torso})))) is bad


def test_unknown_model_lists_the_available_ones():
    findings = check_machine(_m(State("a", 0.3), model="biped9d"))
    assert [f.rule for f in findings] == ["semantics.model"]
    assert "available: biped2d, biped3d" in findings[0].message
