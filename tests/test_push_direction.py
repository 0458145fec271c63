"""Pushes from any side: `direction` or `angle` in scenario files, bounded and located, refused sideways on a
planar model, applied as (F cos a, F sin a, 0), recorded and drawn only when not forward."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from fsmtool.body import load_body
from fsmtool.errors import MachineError
from fsmtool.load import load_file
from fsmtool.load.kinds import load_data
from fsmtool.load.yamlsafe import parse_yaml
from fsmtool.perturb import event_words
from fsmtool.report.scene import arrow_ends
from fsmtool.report.tables import perturbations_section
from fsmtool.sim.world import World
from fsmtool.spec import limits as L
from fsmtool.spec.scenario import Push, Scenario, direction_words, heading

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "machines" / "scenarios"
HEAD = "kind: scenario\nversion: 1\nname: s\n"


def _check(body: str):
    data, source, findings = parse_yaml(HEAD + body, "s.yaml")
    loaded = load_data(data, source)
    return loaded.spec, findings + list(loaded.findings)


@pytest.mark.parametrize("key, angle", [
    ("", 0.0), ("direction: forward", 0.0), ("direction: left", 90.0), ("direction: backward", 180.0),
    ("direction: right", -90.0), ("angle: 30", 30.0), ("angle: -135.5", -135.5), ("angle: 360", 360.0),
])
def test_a_direction_or_an_angle_loads_as_the_push_angle(key, angle):
    spec, findings = _check(f"pushes: [{{at: 1, force: 150, {key}}}]\n".replace(", }", "}"))
    assert findings == [] and spec.pushes[0].angle == angle


def test_the_default_push_is_the_push_of_before():
    spec, _ = _check("pushes: [{at: 1, force: -150}]\n")
    assert spec.pushes == (Push(at=1.0, force=-150.0),)
    assert heading(spec.pushes[0].angle) == (1.0, 0.0) and not spec.pushes[0].lateral


def test_quarter_turns_are_exact_and_other_angles_are_cos_sin():
    assert heading(180.0) == (-1.0, 0.0) and heading(-90.0) == (0.0, -1.0) and heading(450.0) == (0.0, 1.0)
    assert heading(30.0) == pytest.approx((math.sqrt(3) / 2, 0.5))
    assert not Push(at=0, force=1, angle=180.0).lateral and not Push(at=0, force=1, angle=-360.0).lateral
    assert Push(at=0, force=1, angle=1e-9).lateral  # any sideways component, however small
    assert [direction_words(a) for a in (0.0, 90.0, -270.0, 180.0, 270.0, 30.0)] == \
        ["forward", "left", "left", "backward", "right", "30 deg"]


def test_direction_and_angle_together_is_a_located_finding():
    spec, findings = _check("pushes:\n  - {at: 1, force: 10, direction: left, angle: 30}\n")
    assert spec is None
    (finding,) = findings
    assert finding.rule == "scenario.push-direction"
    assert "both 'direction' (left) and 'angle'" in finding.message
    assert (finding.location.file, finding.location.line, finding.location.column,
            finding.location.json_path) == ("s.yaml", 5, 41, "/pushes/0/angle")


@pytest.mark.parametrize("value, rule, message", [
    ("361", "schema.maximum", "must be <= 360"), ("-361", "schema.minimum", "must be >= -360"),
    ("1e308", "schema.maximum", "got 1e+308"), ("-.inf", "schema.minimum", "got -inf"),
    (".nan", "schema.not-finite", "is nan"), ("'90'", "schema.type", "expected a number"),
])
def test_an_angle_out_of_bounds_or_not_a_number_is_a_clean_finding(value, rule, message):
    spec, findings = _check(f"pushes:\n  - {{at: 1, force: 10, angle: {value}}}\n")
    assert spec is None
    assert any(f.rule == rule and message in f.message and f.location.line == 5
               and f.location.json_path == "/pushes/0/angle" for f in findings), [str(f) for f in findings]


def test_an_unknown_direction_is_a_located_finding():
    spec, findings = _check("pushes:\n  - {at: 1, force: 10, direction: up}\n")
    assert spec is None
    assert any(f.rule == "schema.enum" and "left" in f.message and f.location.line == 5 for f in findings)


def test_the_angle_bound_has_one_home():
    from fsmtool.load import load_schema

    angle = load_schema("scenario")["definitions"]["push"]["properties"]["angle"]
    assert (angle["minimum"], angle["maximum"]) == (-L.MAX_PUSH_ANGLE_DEG, L.MAX_PUSH_ANGLE_DEG)


def test_biped2d_is_planar_and_biped3d_is_not():
    assert not load_body("biped2d").binding.spatial and load_body("biped3d").binding.spatial


@pytest.mark.parametrize("machine", ["walker2d/stand.yaml", "dm_walker/stand.yaml"])
def test_the_example_models_are_planar(machine):
    from fsmtool.body import body_of

    pytest.importorskip("dm_control" if machine.startswith("dm") else "gymnasium")
    assert not body_of(load_file(ROOT / "machines" / machine)).binding.spatial


def test_a_sideways_push_on_a_planar_model_is_a_located_error_naming_the_model(tmp_path):
    path = tmp_path / "side.yaml"
    path.write_text(HEAD + "pushes:\n  - {at: 1, force: 100}\n  - {at: 2, force: 100, angle: 30}\n"
                    "  - {at: 3, force: 100, direction: right}\n"
                    "  - {at: 4, force: 100, direction: backward}\n")
    with pytest.raises(MachineError) as caught:
        World(load_file(path), load_body("biped2d"), 5.0)
    found = [(f.rule, f.location.line, f.location.json_path) for f in caught.value.findings]
    assert found == [("scenario.push-planar", 6, "/pushes/1/angle"),
                     ("scenario.push-planar", 7, "/pushes/2/direction")]
    message = caught.value.findings[0].message
    assert "push 2" in message and "'biped2d' is planar" in message and "lateral" in message


def test_forward_and_backward_pushes_on_a_planar_model_are_fine():
    from fsmtool.perturb import fits

    pushes = (Push(at=1.0, force=100.0), Push(at=1.5, force=100.0, angle=180.0), Push(at=2.0, force=-80.0))
    scenario = Scenario(pushes=pushes)
    assert fits(scenario, "biped2d", planar=True) == []
    world = World(scenario, load_body("biped2d"), 3.0)
    assert [start for start, *_ in world.effects[0].table] == [1.0, 1.5, 2.0]


def _applied(world: World, now: float) -> np.ndarray:
    """xfrc_applied of the pushed torso after ``apply`` at ``now`` (two simulations, both up)."""
    from mujoco import batch as mjbatch

    sims = mjbatch.Batch(world.model, 2, nthread=1)
    world.start(sims, seed=0)
    world.apply(sims, now, np.ones(2, bool))
    torso = world.biped.part_bodies["torso"]
    xfrc = sims.bind("xfrc_applied")
    assert np.array_equal(xfrc[0], xfrc[1])
    return xfrc[0, torso].copy(), world.events[0]


def test_a_forward_push_applies_and_records_exactly_what_it_did_before():
    world = World(Scenario(pushes=(Push(at=1.0, force=-150.0, duration=0.2),)), load_body("biped2d"), 2.0)
    force, events = _applied(world, 1.0)
    assert force.tolist() == [-150.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    assert events == [{"kind": "push", "index": 1, "t": 1.0, "force_n": -150.0, "duration_s": 0.2,
                       "body": "torso"}]  # no angle: metrics.json of forward pushes is unchanged
    assert world.pushes_at(1.1) == [(world.biped.part_bodies["torso"], -150.0, 0.0)]


def test_an_angled_push_applies_f_cos_f_sin_and_records_its_angle():
    world = World(Scenario(pushes=(Push(at=1.0, force=-200.0, angle=30.0, alternate=True, every=1.0),)),
                  load_body("biped3d"), 3.0)
    force, events = _applied(world, 1.0)
    assert force[:3] == pytest.approx([-200.0 * math.cos(math.radians(30)), -100.0, 0.0], abs=1e-12)
    assert not force[3:].any()
    assert events[0]["angle_deg"] == 30.0 and events[0]["force_n"] == -200.0
    # a backward push along the axis, exactly: no sideways crumb from sin(pi)
    world = World(Scenario(pushes=(Push(at=1.0, force=150.0, angle=180.0),)), load_body("biped2d"), 2.0)
    force, events = _applied(world, 1.0)
    assert force.tolist() == [-150.0, 0.0, 0.0, 0.0, 0.0, 0.0] and events[0]["angle_deg"] == 180.0


def test_the_arrow_points_the_way_of_the_push():
    tail, head = arrow_ends(np.zeros(3), 300.0, 90.0)
    assert head.tolist() == [0.0, 0.0, 0.0] and tail == pytest.approx([0.0, -0.5, 0.0])
    tail, _ = arrow_ends(np.zeros(3), -300.0, 90.0)  # a negative force pushes the other way
    assert tail == pytest.approx([0.0, 0.5, 0.0])
    assert [a.tolist() for a in arrow_ends(np.ones(3), 300.0)] == \
        [a.tolist() for a in arrow_ends(np.ones(3), 300.0, 0.0)] == [[0.5, 1.0, 1.0], [1.0, 1.0, 1.0]]


def test_the_report_says_where_a_push_pushes():
    event = {"kind": "push", "index": 1, "t": 3.0, "force_n": 150.0, "duration_s": 0.2, "body": "torso",
             "up_2s_later": True}
    page = perturbations_section([event])
    assert "push 150 N forward for 0.2 s" in page and "still up 2 s later" in page
    assert "push 150 N to the left for 0.2 s" in perturbations_section([{**event, "angle_deg": 90.0}])
    # a negative force along 'left' pushes to the right, at its size
    assert "push 150 N to the right for 0.2 s" in perturbations_section(
        [{**event, "force_n": -150.0, "angle_deg": 90.0}])
    assert "push 150 N backward" in perturbations_section([{**event, "force_n": -150.0}])
    assert event_words({**event, "angle_deg": 30.0}, short=True) == "push 150 N at 30 deg (left of forward)"
    assert event_words({**event, "force_n": -150.0, "angle_deg": 30.0}, short=True) == \
        "push 150 N at -150 deg (right of forward)"


def test_the_shipped_side_scenarios_push_sideways_for_a_3d_walker():
    side = load_file(SCENARIOS / "side_pushes.yaml")
    assert [(p.force, p.duration, p.every, p.angle, p.alternate) for p in side.pushes] == \
        [(150.0, 0.2, 3.0, 90.0, True)]
    both = load_file(SCENARIOS / "front_side_pushes.yaml")
    assert sorted(p.at for p in both.pushes) == [3.0, 6.0, 9.0, 12.0]
    assert {p.lateral for p in both.pushes} == {True, False}
    assert all(p.every == 12.0 and p.force == 150.0 and p.duration == 0.2 for p in both.pushes)
