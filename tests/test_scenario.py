"""Scenarios: files load (or fail with located findings), and the world applies terrain, pushes and balls."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from fsmtool.body import load_body
from fsmtool.errors import MachineError
from fsmtool.load import load_file, load_path
from fsmtool.load.kinds import load_data
from fsmtool.load.yamlsafe import parse_yaml
from fsmtool.perturb.terrain import ground_height, ground_profile
from fsmtool.sim.world import survived
from fsmtool.spec.scenario import Ball, BallSide, Push, Scenario, Terrain, TerrainKind

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ROOT / "machines" / "scenarios"
STAND = ROOT / "machines" / "stand.yaml"


def _check(text: str):
    data, source, findings = parse_yaml(text, "s.yaml")
    loaded = load_data(data, source)
    return loaded.spec, findings + list(loaded.findings)


HEAD = "kind: scenario\nversion: 1\nname: s\n"


@pytest.mark.parametrize("path", sorted(SCENARIOS.glob("*.yaml")), ids=lambda p: p.stem)
def test_every_shipped_scenario_loads(path):
    scenario = load_file(path)
    assert isinstance(scenario, Scenario)
    # every shipped scenario does something to the biped
    assert scenario.pushes or scenario.balls or scenario.terrain or scenario.start_noise > 0 or scenario.more


def test_the_issue_examples_build_the_spec():
    spec, findings = _check(HEAD + """duration: 12
friction: 0.8
pushes: [{at: 2.0, every: 2.0, force: 400, duration: 0.1, body: torso}]
balls: [{at: 5.0, mass: 3.0, speed: 8.0, height: 1.2, from: front}]
terrain: [{kind: slope, x: 1.0, degrees: 5}, {kind: step, x: 2.0, height: 0.05}]
""")
    assert findings == []
    assert spec.duration == 12 and spec.friction == 0.8
    assert spec.pushes == (Push(at=2.0, force=400.0, duration=0.1, body="torso", every=2.0),)
    assert spec.balls == (Ball(at=5.0, mass=3.0, speed=8.0, height=1.2, side=BallSide.FRONT),)
    assert [t.kind for t in spec.terrain] == [TerrainKind.SLOPE, TerrainKind.STEP]


@pytest.mark.parametrize("body, rule, message, line", [
    ("pushes: [{at: 1, force: 10, duraton: 0.1}]", "schema.unknown-key", "did you mean 'duration'", 4),
    ("pushes: [{at: 1, force: 10, body: head}]", "schema.enum", "one of: torso", 4),
    ("balls: [{at: 1, speed: -3}]", "schema.minimum", "must be >= 0.1", 4),
    ("terrain: [{kind: step, x: 1, degrees: 5}]", "scenario.terrain", "belongs to a slope", 4),
    ("terrain:\n  - {kind: slope, x: 1}", "scenario.terrain", "needs 'degrees'", 5),
    ("terrain:\n  - {kind: step, x: 3, height: 0.1}\n  - {kind: step, x: 2, height: 0.1}",
     "scenario.terrain-order", "increasing x", 6),
    ("pushes: [{at: 1, force: 10, duration: 0.5, every: 0.2}]", "scenario.push-overlap", "overlap", 4),
    ("duration: on", "schema.type", "expected a number", 4),
])
def test_mistakes_are_located_findings(body, rule, message, line):
    spec, findings = _check(HEAD + body + "\n")
    assert (spec is None) == (rule != "schema.unknown-key")  # an unknown key is ignored, as in machines
    assert any(f.rule == rule and message in f.message and f.location.line == line for f in findings), \
        [f.render() for f in findings]


def test_validate_cli_knows_scenarios(tmp_path, capsys):
    from fsmtool.cli.main import main

    bad = tmp_path / "bad.yaml"
    bad.write_text(HEAD + "friction: 0\n")
    assert main(["validate", "--no-feasibility", str(SCENARIOS / "ball.yaml")]) == 0
    assert main(["validate", "--no-feasibility", str(bad)]) == 1
    assert "bad.yaml:4:11: error: 'friction' must be >= 0.01" in capsys.readouterr().out


def test_load_file_raises_with_every_finding(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(HEAD + "balls: [{at: -1, mass: 0}]\n")
    with pytest.raises(MachineError) as info:
        load_file(bad)
    assert len(info.value.findings) == 2
    assert load_path(bad).spec is None


def test_repeated_pushes_alternate_and_stop():
    push = Push(at=2.0, force=600, every=2.0, alternate=True)
    assert push.times(9.0) == [(2.0, 600), (4.0, -600), (6.0, 600), (8.0, -600)]
    assert Push(at=1.0, force=5, every=1.0, until=2.5).times(10.0) == [(1.0, 5), (2.0, 5)]
    assert Push(at=3.0, force=5).times(2.0) == []


def test_ground_profile_joins_steps_and_slopes():
    scenario = Scenario(terrain=(Terrain(TerrainKind.SLOPE, 4.0, degrees=10),
                                 Terrain(TerrainKind.STEP, 1.0, height=-0.1)))
    pieces = ground_profile(scenario)
    assert ground_height(pieces, 0.5) == 0.0
    assert ground_height(pieces, 2.0) == pytest.approx(-0.1)
    assert ground_height(pieces, 6.0) == pytest.approx(-0.1 + 2.0 * math.tan(math.radians(10)))
    for a, b in zip(pieces, pieces[1:], strict=False):  # no gaps along x
        assert a.x1 == pytest.approx(b.x0)


def test_survival_is_judged_two_seconds_later():
    events = [{"t": 1.0}, {"t": 5.0}, {"t": 9.0}]
    assert [e["up_2s_later"] for e in survived(events, None, 10.0)] == [True, True, None]
    assert [e["up_2s_later"] for e in survived(events, 6.5, 10.0)] == [True, False, False]


# -- the world in the simulation (short runs of the shipped stand) ---------------------------------------
def _stand(scenario: Scenario, duration: float, **kw):
    from fsmtool.sim.trial import simulate

    return simulate(load_file(STAND), scenario=scenario, duration=duration, record=True, **kw)


def test_a_push_gives_the_biped_its_impulse():
    push = Push(at=0.2, force=300, duration=0.1)
    calm = _stand(Scenario(), 0.32).timeseries
    pushed = _stand(Scenario(pushes=(push,)), 0.32)
    mass = 90.0  # [kg] the biped's total
    gained = pushed.timeseries["com_vel"][-1, 0] - calm["com_vel"][-1, 0]
    assert gained == pytest.approx(push.force * push.duration / mass, rel=0.25)
    assert pushed.metrics["perturbations"][0] | {"up_2s_later": None} == {
        "kind": "push", "index": 1, "t": 0.2, "force_n": 300.0, "duration_s": 0.1, "body": "torso",
        "up_2s_later": None}


def test_terrain_counts_as_ground_for_the_foot_sensors():
    # the ground drops 5 cm under the biped's start: it falls onto the terrain box and stands on it
    run = _stand(Scenario(terrain=(Terrain(TerrainKind.STEP, -5.0, height=-0.05),)), 0.6)
    contact = run.timeseries["contact"]
    assert not contact[0].any()
    assert contact[-1].all()
    assert run.timeseries["com"][-1, 2] < run.timeseries["com"][0, 2] - 0.03


@pytest.mark.parametrize("side", [BallSide.FRONT, BallSide.BACK])
def test_a_ball_hits_the_torso(side):
    run = _stand(Scenario(balls=(Ball(at=0.3, mass=3.0, speed=8.0, side=side),)), 0.6, frame_rate=100)
    world = run.world
    qa = int(world.model.joint("ball_0").qposadr[0])
    frames, times = np.asarray(run.film.frames), np.asarray(run.film.frame_times)
    before = frames[np.searchsorted(times, 0.29)]
    after = frames[-1]
    direction = -1.0 if side is BallSide.FRONT else 1.0
    assert abs(before[qa + 2] - 1.2) < 0.05  # at the torso's height, just before the hit
    # it bounced off: it ends on the side it came from, short of the torso
    assert direction * (after[qa] - after[world.biped.root_x]) < 0
    speed = run.timeseries["com_vel"][:, 0]
    assert direction * (speed[-1] - speed[0]) > 0.05  # and the biped was shoved its way
    assert [e["kind"] for e in run.metrics["perturbations"]] == ["ball"]


def test_an_unknown_push_body_is_a_model_error():
    from fsmtool.errors import ModelError
    from fsmtool.sim.world import World

    with pytest.raises(ModelError, match="body 'head' is not a part of the biped; available: torso, thigh_l"):
        World(Scenario(pushes=(Push(at=0, force=1, body="head"),)), load_body("biped2d"), 1.0)


def test_friction_is_set_on_every_geom():
    from fsmtool.body import load_body
    from fsmtool.sim.world import World

    model = World(Scenario(friction=0.4), load_body("biped2d"), 1.0).model
    assert np.all(model.geom_friction[:, 0] == 0.4)


def test_balls_wait_apart_and_behind_all_terrain():
    from fsmtool.body import load_body
    from fsmtool.sim.world import World

    scenario = Scenario(balls=tuple(Ball(at=float(i)) for i in range(20)),
                        terrain=(Terrain(TerrainKind.SLOPE, -40.0, degrees=-30),))
    model = World(scenario, load_body("biped2d"), 1.0).model
    xs = [model.body(f"ball_{i}").pos[0] for i in range(20)]
    assert max(xs) < -40.0 and min(np.diff(sorted(xs))) >= 2 * 0.1
    assert min(xs) > ground_profile(scenario)[0].x0  # on the ground, not beyond its start
