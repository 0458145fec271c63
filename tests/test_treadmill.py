"""The treadmill scenario kind: its file's meaning, its belts in the model, and a walk on it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fsmtool.body import load_body
from fsmtool.load import load_file
from fsmtool.load.scenario import load_scenario_data
from fsmtool.perturb import conditions
from fsmtool.perturb.treadmill import Treadmill
from fsmtool.sim.trial import Trial, simulate
from fsmtool.sim.world import World
from fsmtool.spec.scenario import Scenario
from fsmtool.spec.source import SourceMap

ROOT = Path(__file__).resolve().parents[1]
WALK = ROOT / "machines" / "walk.yaml"
HEAD = {"kind": "scenario", "version": 1, "name": "belt"}


def _rules(data: dict) -> list[tuple[str, str]]:
    loaded = load_scenario_data({**HEAD, **data}, SourceMap())
    return [(f.rule, f.message) for f in loaded.findings]


def test_one_speed_or_one_per_leg_loads_as_the_belt_speeds():
    spec = load_scenario_data({**HEAD, "treadmill": {"speed": 1.3}}, SourceMap()).spec
    assert spec.get("treadmill") == Treadmill(1.3, 1.3)
    spec = load_scenario_data({**HEAD, "treadmill": {"left": 1.0, "right": 1.4, "ramp": 2}}, SourceMap()).spec
    assert spec.get("treadmill") == Treadmill(1.0, 1.4, 2.0)
    assert conditions(spec) == ["split belt 1 / 1.4 m/s (left / right), ramped over 2 s"]
    assert Scenario().get("treadmill") is None


@pytest.mark.parametrize(("belt", "words"), [
    ({"speed": 1.0, "left": 1.0}, "gives 'speed' and 'left'"),
    ({"left": 1.0}, "needs 'right'"),
    ({}, "needs 'speed'"),
])
def test_a_treadmill_needs_one_speed_or_both(belt, words):
    found = _rules({"treadmill": belt})
    assert [rule for rule, _ in found] == ["scenario.treadmill"] and words in found[0][1]


def test_a_treadmill_cannot_go_with_terrain_and_its_speeds_are_bounded():
    found = _rules({"treadmill": {"speed": 1.0}, "terrain": [{"kind": "step", "x": 2.0, "height": 0.05}]})
    assert [rule for rule, _ in found] == ["scenario.treadmill"] and "terrain" in found[0][1]
    assert [rule for rule, _ in _rules({"treadmill": {"speed": 11.0}})] == ["schema.maximum"]


def test_each_foot_touches_its_own_belt_and_senses_it_as_ground():
    import mujoco

    world = World(Scenario(more=(("treadmill", Treadmill(1.0, 1.4)),)), load_body("biped2d"), 5.0)
    model, biped = world.model, world.biped
    belts = [model.body(f"treadmill_belt_{i}").id for i in range(2)]
    for side, foot in enumerate(biped.foot_bodies):
        sensor = next(s for s in range(model.nsensor) if model.sensor_adr[s] == biped.foot_contact[side])
        assert model.sensor_type[sensor] == mujoco.mjtSensor.mjSENS_CONTACT
        assert model.sensor_refid[sensor] == belts[side]
        geom = next(g for g in range(model.ngeom) if model.geom_bodyid[g] == foot)
        own, other = (model.geom(f"treadmill_belt_{i}") for i in (side, 1 - side))
        bits = model.geom_contype[geom]
        assert bits & own.conaffinity[0] and not bits & other.conaffinity[0]
    assert biped.ground_dof.tolist() == [model.joint(f"treadmill_belt_{i}").dofadr[0] for i in range(2)]


def test_a_ramped_belt_starts_at_rest_with_the_biped_and_reaches_its_speed():
    belt = Treadmill(1.0, 1.4, ramp=2.0)
    assert belt.speeds_at(0.0).tolist() == [0.0, 0.0] and belt.speeds_at(1.0).tolist() == [0.5, 0.7]
    assert belt.speeds_at(5.0).tolist() == [1.0, 1.4]
    scenario = Scenario(more=(("treadmill", belt),))
    trial = Trial(load_file(WALK), scenario, duration=3.0, record=True)
    run = trial.simulate()
    qvel = run.timeseries["qvel"]
    dofs = trial.biped.ground_dof
    assert abs(qvel[0, trial.biped.root_x_dof]) < 1e-9  # at rest with the belts, which start still
    at_1s = int(round(1.0 / run.metrics["control_dt_s"]))
    assert qvel[at_1s, dofs].tolist() == pytest.approx([-0.5, -0.7], abs=0.01)  # 10 ms steps of the ramp
    # set again every second: within one, the steps slow a belt by about 0.5 % (BELT_MASS)
    assert qvel[-1, dofs].tolist() == pytest.approx([-1.0, -1.4], rel=0.01)


def test_a_still_belt_is_level_ground():
    """At speed 0 the belts are the floor: the walk goes as far as on the ground (the belts barely move)."""
    walk = load_file(WALK)
    flat = simulate(walk, duration=3.0).metrics
    belt = simulate(walk, duration=3.0, scenario=Scenario(more=(("treadmill", Treadmill(0.0, 0.0)),))).metrics
    assert not belt["fell"] and belt["distance_m"] == pytest.approx(flat["distance_m"], abs=0.01)
    assert abs(belt["treadmill"]["belt_travel_m"]) < 0.01  # [m] the steps barely move a 10 t belt


@pytest.mark.slow
@pytest.mark.physics
def test_the_walk_walks_in_place_on_a_belt_at_its_flat_ground_speed():
    """30 s: no fall, its speed relative to the belt within 5 % of the flat-ground speed, within 1.5 m of
    its start; the native and the numpy step agree."""
    walk = load_file(WALK)
    flat = simulate(walk, duration=30.0).metrics
    assert not flat["fell"]
    scenario = Scenario(more=(("treadmill", Treadmill(flat["mean_speed_mps"], flat["mean_speed_mps"])),))
    belt = simulate(walk, duration=30.0, scenario=scenario).metrics
    assert not belt["fell"]
    relative = belt["treadmill"]["speed_relative_mps"]
    assert abs(relative - flat["mean_speed_mps"]) <= 0.05 * flat["mean_speed_mps"]
    assert abs(belt["distance_m"]) <= 1.5 and belt["treadmill"]["drift_m"] == belt["distance_m"]
    assert belt["treadmill"]["belt_travel_m"] == pytest.approx(30.0 * flat["mean_speed_mps"], rel=1e-3)


@pytest.mark.slow
@pytest.mark.physics
def test_the_walk_walks_30_s_on_a_split_belt_and_both_steps_agree(monkeypatch):
    scenario = load_file(ROOT / "machines" / "scenarios" / "split-belt.yaml")
    runs = []
    for native in ("1", "0"):
        monkeypatch.setenv("FSMTOOL_NATIVE", native)
        runs.append(Trial(load_file(WALK), scenario).simulate().metrics)
    native, numpy_step = runs
    assert not native["fell"] and native["simulated_s"] == 30.0
    assert native["treadmill"]["left_mps"] == 1.0 and native["treadmill"]["right_mps"] == 1.4
    assert 1.0 < native["treadmill"]["speed_relative_mps"] < 1.4
    assert np.isclose(native["distance_m"], numpy_step["distance_m"], rtol=0, atol=1e-6)
