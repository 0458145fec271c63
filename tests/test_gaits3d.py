"""The shipped 3D machines hold what issue 14 asks of them (full-length runs: slow)."""

from __future__ import annotations

from pathlib import Path

import pytest

from fsmtool.load import load_file
from fsmtool.sim.trial import simulate

ROOT = Path(__file__).resolve().parents[1]
MACHINES, SCENARIOS = ROOT / "machines", ROOT / "machines" / "scenarios"
pytestmark = [pytest.mark.physics, pytest.mark.slow]

STAND_DRIFT = 0.1  # [m] the stand's allowed drift over 20 s, forward or sideways
WALK_SPEED = 0.6  # [m/s] the walk's least forward speed over 30 s
WALK_LATERAL = 1.0  # [m] its largest sideways drift over 30 s
WALK_HEADING = 10.0  # [deg] its largest heading drift over 30 s


def run(machine: str, scenario: str | None = None, duration: float | None = None) -> dict:
    spec = load_file(MACHINES / f"{machine}.yaml")
    world = load_file(SCENARIOS / f"{scenario}.yaml") if scenario else None
    return simulate(spec, scenario=world, duration=duration).metrics


def test_stand3d_stands_20_s_within_10_cm():
    m = run("stand3d", duration=20.0)
    assert not m["fell"] and m["simulated_s"] == 20.0
    assert abs(m["distance_m"]) < STAND_DRIFT and abs(m["lateral_distance_m"]) < STAND_DRIFT


def test_stand3d_rides_out_100_n_pushes_from_the_front_and_the_side():
    m = run("stand3d", "stand3d-pushes")
    pushes = m["perturbations"]
    # up 2 s after each push (the last one's 2 s run past the end: None, not judged)
    assert not m["fell"] and all(p["up_2s_later"] in (True, None) for p in pushes)
    sides = {p.get("angle_deg", 0.0) for p in pushes}
    assert sides == {0.0, 90.0} and {abs(p["force_n"]) for p in pushes} == {100.0}
    assert {p["force_n"] > 0 for p in pushes} == {True, False}  # from both ways of each axis


def test_walk3d_walks_30_s_forward_on_its_line_and_heading():
    m = run("walk3d", duration=30.0)
    assert not m["fell"] and m["mean_speed_mps"] >= WALK_SPEED
    assert abs(m["lateral_distance_m"]) < WALK_LATERAL and abs(m["heading_drift_deg"]) < WALK_HEADING


@pytest.mark.parametrize("scenario", ["side_pushes", "front_pushes", "front_side_pushes"])
def test_walk3d_holds_150_n_pushes_every_3_s(scenario):
    m = run("walk3d", scenario)
    assert m["simulated_s"] == 30.0 and not m["fell"], m["fall_reason"]
    assert m["mean_speed_mps"] >= WALK_SPEED
    assert abs(m["lateral_distance_m"]) < WALK_LATERAL and abs(m["heading_drift_deg"]) < WALK_HEADING
    pushes = m["perturbations"]
    assert len(pushes) == 9 and all(abs(p["force_n"]) == 150.0 and p["duration_s"] == 0.2 for p in pushes)


def test_the_viewer_plays_a_3d_run():
    import mujoco
    from test_view import FakeClock, FakeViewer

    from fsmtool.body import load_body
    from fsmtool.cli.view import LivePlayer

    model = load_body("biped3d").biped.model
    viewer, clock = FakeViewer(), FakeClock()
    live = LivePlayer(viewer, model, mujoco.MjData(model), ["lift", "reach", "lift", "reach"], 4.0,
                      clock=clock, sleep=clock.sleep)
    m = simulate(load_file(MACHINES / "walk3d.yaml"), duration=1.0, observe=live).metrics
    assert not m["fell"] and viewer.syncs >= 55


def test_turn3d_turns_a_quarter_to_the_left_and_walks_on_along_y():
    m = simulate(load_file(MACHINES / "turn3d.yaml")).metrics
    assert not m["fell"] and m["simulated_s"] == 20.0
    assert abs(m["heading_drift_deg"] - 90.0) < 5.0
    # foot placement measured in the heading's frame: after the turn it walks along +y
    last = m["segments"][-1]
    assert m["lateral_distance_m"] > 5.0 and last["t_end"] - last["t_start"] > 8.0
