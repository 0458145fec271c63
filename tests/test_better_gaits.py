"""Issue 12's shipped search winners with the real simulation: machines/walk_rough.yaml over the step-down
course and through the shipped walk's robustness scenarios, machines/run_robust.yaml under +-400 N pushes;
20 s each (the figures are in the machines' descriptions and docs/optimize.md)."""

from __future__ import annotations

import subprocess
import sys
from functools import cache
from pathlib import Path

import pytest
from test_robustness import _up
from test_robustness import run as shipped_scenario_run

from fsmtool.load import load_file
from fsmtool.spec.scenario import TerrainKind

pytestmark = [pytest.mark.physics, pytest.mark.slow]

ROOT = Path(__file__).resolve().parent.parent
MACHINES = ROOT / "machines"
SEARCH_SCENARIOS = MACHINES / "searches" / "scenarios"
DURATION = 20.0  # [s]
COURSE_END = 15.0  # [m] step-down-course.yaml: the descent ends at x = 15 m, level ground from there


@cache
def run(machine: str, scenario: str | None) -> dict:
    """metrics.json of machines/``machine``.yaml in machines/searches/scenarios/``scenario``, or flat."""
    from fsmtool.sim.trial import simulate

    world = load_file(SEARCH_SCENARIOS / f"{scenario}.yaml") if scenario else None
    return simulate(load_file(MACHINES / f"{machine}.yaml"), scenario=world, duration=DURATION).metrics


def test_the_step_down_course_is_the_one_asked_for():
    course = load_file(SEARCH_SCENARIOS / "step-down-course.yaml")
    steps = [t for t in course.terrain if t.kind is TerrainKind.STEP]
    assert [s.height for s in steps] == [-0.20, -0.20, -0.20]
    gaps = [b.x - a.x for a, b in zip(steps, steps[1:], strict=False)]
    assert all(1.0 <= gap <= 2.0 for gap in gaps), gaps
    slopes = [t.degrees for t in course.terrain if t.kind is TerrainKind.SLOPE and t.x > steps[-1].x]
    assert slopes[:2] == [6, -6]


def test_the_shipped_walk_falls_on_the_step_down_course():
    """The course is a real target: what the search started from does not cross it."""
    metrics = run("walk", "step-down-course")
    assert metrics["fell"] and metrics["distance_m"] < COURSE_END


def test_rough_walk_crosses_the_step_down_course():
    metrics = run("walk_rough", "step-down-course")
    _up(metrics)
    assert metrics["distance_m"] > COURSE_END + 2.0  # past the last slope and on
    assert metrics["mean_speed_mps"] > 1.1, metrics["mean_speed_mps"]  # measured 1.34


def test_rough_walk_walks_forward_on_flat_ground():
    metrics = run("walk_rough", None)
    _up(metrics)
    assert metrics["mean_speed_mps"] > 1.2, metrics["mean_speed_mps"]  # measured 1.34 (walk.yaml 1.24)


def test_rough_walk_survives_alternating_600_newton_pushes_every_2_s():
    metrics = shipped_scenario_run("walk_rough", "pushes")
    assert len(metrics["perturbations"]) == 9
    _up(metrics)
    assert all(e["up_2s_later"] for e in metrics["perturbations"])
    assert metrics["distance_m"] > 20.0  # measured 26.1 m (walk.yaml 23.5 m)


def test_rough_walk_survives_a_3_kg_ball_at_8_m_s_into_the_torso():
    metrics = shipped_scenario_run("walk_rough", "ball")
    _up(metrics)
    assert metrics["perturbations"][0]["up_2s_later"] is True


@pytest.mark.parametrize("scenario", ["step-up", "step-down", "slope-up", "slope-down"])
def test_rough_walk_gets_past_the_shipped_steps_and_slopes(scenario):
    """test_robustness.py's thresholds: 2 m past a step at x = 2 m, 3 m along a slope from x = 1 m."""
    metrics = shipped_scenario_run("walk_rough", scenario)
    _up(metrics)
    assert metrics["distance_m"] > 4.0


def test_the_shipped_run_falls_under_400_newton_pushes():
    """The target is a real one: the run the search started from falls under these pushes."""
    assert run("run", "run-pushes-400")["fell"]


def test_robust_run_holds_alternating_400_newton_pushes_every_2_s():
    metrics = run("run_robust", "run-pushes-400")
    forces = [e["force_n"] for e in metrics["perturbations"]]
    assert forces[:4] == [400, -400, 400, -400] and len(forces) == 9  # at 2, 4, ..., 18 s
    _up(metrics)
    assert all(e["up_2s_later"] for e in metrics["perturbations"])
    assert metrics["flight_fraction"] > 0.3, metrics["flight_fraction"]  # measured 0.44: still a run
    assert metrics["mean_speed_mps"] > 2.3, metrics["mean_speed_mps"]  # measured 2.64


def test_robust_run_runs_on_flat_ground():
    metrics = run("run_robust", None)
    _up(metrics)
    assert metrics["flight_fraction"] > 0.3, metrics["flight_fraction"]  # measured 0.45
    assert metrics["mean_speed_mps"] > 2.4, metrics["mean_speed_mps"]  # measured 2.63


@pytest.mark.parametrize("name", ["walk_rough", "run_robust"])
def test_validate_accepts_the_new_machines(name):
    """Feasibility included: the check a user runs before simulating."""
    done = subprocess.run([sys.executable, "-m", "fsmtool", "validate", str(MACHINES / f"{name}.yaml")],
                          capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "0 errors" in done.stdout, done.stdout
