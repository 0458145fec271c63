"""Issue 4's promises with the real simulation: the shipped walk and stand against pushes, a ball, steps and
slopes (the shipped scenarios under machines/scenarios/), 20 s each."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import pytest

from fsmtool.load import load_file

pytestmark = pytest.mark.physics

ROOT = Path(__file__).resolve().parent.parent
MACHINES = ROOT / "machines"
SCENARIOS = MACHINES / "scenarios"
DURATION = 20.0  # [s]


@cache
def run(machine: str, scenario: str | None) -> dict:
    """metrics.json of ``machine`` (a file name under machines/) in a shipped scenario, or on flat ground."""
    from fsmtool.sim.trial import simulate

    path = MACHINES / f"{machine}.yaml"
    world = load_file(SCENARIOS / f"{scenario}.yaml") if scenario else None
    return simulate(load_file(path), scenario=world, duration=DURATION).metrics


def _up(metrics: dict) -> None:
    assert not metrics["fell"], (f"fell at {metrics['fall_time_s']} s: {metrics['fall_reason']}; "
                                 f"distance {metrics['distance_m']:.2f} m")


def test_walk_survives_alternating_600_newton_pushes_every_2_s():
    metrics = run("walk", "pushes")
    forces = [e["force_n"] for e in metrics["perturbations"]]
    assert forces[:4] == [600, -600, 600, -600] and len(forces) == 9  # at 2, 4, ..., 18 s
    _up(metrics)
    assert all(e["up_2s_later"] for e in metrics["perturbations"])
    flat = run("walk", None)
    assert metrics["distance_m"] >= 0.5 * flat["distance_m"], (metrics["distance_m"], flat["distance_m"])


def test_stand_survives_100_newton_pushes():
    metrics = run("stand", "stand-pushes")
    assert len(metrics["perturbations"]) == 9
    _up(metrics)
    assert all(e["up_2s_later"] for e in metrics["perturbations"])


def test_walk_survives_a_3_kg_ball_at_8_m_s_into_the_torso():
    metrics = run("walk", "ball")
    assert [(e["kind"], e["mass_kg"], e["speed_mps"]) for e in metrics["perturbations"]] == [("ball", 3, 8)]
    _up(metrics)
    assert metrics["perturbations"][0]["up_2s_later"] is True


@pytest.mark.parametrize("scenario, edge", [("step-up", 2.0), ("step-down", 2.0)])
def test_walk_crosses_a_step(scenario, edge):
    metrics = run("walk", scenario)
    _up(metrics)
    assert metrics["distance_m"] > edge + 2.0  # well past the edge


@pytest.mark.parametrize("scenario", ["slope-up", "slope-down"])
def test_walk_makes_progress_on_a_slope(scenario):
    metrics = run("walk", scenario)
    _up(metrics)
    assert metrics["distance_m"] > 1.0 + 3.0  # at least 3 m along the slope, which starts at x = 1 m
