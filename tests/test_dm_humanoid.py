"""Issue 22's shipped humanoid machines (machines/dm_humanoid/), bound from dm_control's package.

What the stand holds is asserted at its real figures (docs/models.md, "Binding a humanoid"): 20 s
standing, 20 s under +-100 N x 0.1 s side pushes every 2 s, and `fsmtool validate` (with feasibility)
passing it. The issue's must-hold, 20 s under machines/scenarios/humanoid-stand-pushes.yaml (the side
pushes and, between them, +-100 N x 0.1 s pushes from the front and from behind), is not met: the stand
falls at 11.7 s, toppled backwards by a push from the front; that test is a strict xfail, so that a
stand which comes to hold it turns it red. dm_control's humanoid has acceleration-stage touch sensors,
so its runs take the numpy step.

The walk (walk.yaml) walks 30 s without falling, on its line and heading (lateral drift < 1 m, heading
drift < 10 deg: asserted), but at 0.34 m/s, not the issue's 0.8 m/s, and it falls at the first
+-100 N x 0.2 s side push of machines/scenarios/humanoid-side-pushes.yaml: both strict xfails.
"""

from __future__ import annotations

import dataclasses
import subprocess
import sys
from pathlib import Path

import pytest

from fsmtool.load import load_file
from fsmtool.sim.trial import simulate

ROOT = Path(__file__).resolve().parents[1]
STAND = ROOT / "machines" / "dm_humanoid" / "stand.yaml"
WALK = ROOT / "machines" / "dm_humanoid" / "walk.yaml"
SIDE_PUSHES = ROOT / "machines" / "scenarios" / "humanoid-side-pushes.yaml"
STAND_PUSHES = ROOT / "machines" / "scenarios" / "humanoid-stand-pushes.yaml"
pytest.importorskip("dm_control", reason="the humanoid is dm_control's: pip install 'fsmtool[models]'")

pytestmark = [pytest.mark.slow, pytest.mark.physics]


def _validate(path: Path) -> subprocess.CompletedProcess:
    """`fsmtool validate FILE`, feasibility included (its default), as a user runs it."""
    return subprocess.run([sys.executable, "-m", "fsmtool", "validate", str(path)], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("path", [STAND, WALK], ids=["stand", "walk"])
def test_the_shipped_humanoid_machines_validate_with_feasibility(path):
    pytest.importorskip("casadi", reason="the feasibility check needs casadi")
    run = _validate(path)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "0 errors, 0 warnings" in run.stdout


def test_the_humanoid_stand_stands_20_s():
    metrics = simulate(load_file(STAND), duration=20.0).metrics
    assert not metrics["fell"] and metrics["simulated_s"] == 20.0
    assert abs(metrics["distance_m"]) < 0.1 and abs(metrics["lateral_distance_m"]) < 0.01


def test_the_humanoid_stand_holds_20_s_of_side_pushes():
    scenario = load_file(STAND_PUSHES)
    pushes = {(p.angle, p.force, p.duration, p.every, p.alternate) for p in scenario.pushes}
    assert pushes == {(0.0, 100, 0.1, 2.0, True), (90.0, 100, 0.1, 2.0, True)}  # front and side, +-100 N
    side = dataclasses.replace(scenario, pushes=tuple(p for p in scenario.pushes if p.lateral))
    metrics = simulate(load_file(STAND), scenario=side, duration=20.0).metrics
    assert not metrics["fell"] and metrics["simulated_s"] == 20.0
    assert len(metrics["perturbations"]) == 9  # at 3, 5, ..., 19 s


@pytest.mark.xfail(strict=True, reason="issue 22's must-hold is not met: the stand falls at 11.7 s in "
                   "humanoid-stand-pushes.yaml (a 100 N push from the front topples it backwards)")
def test_the_humanoid_stand_holds_20_s_with_front_and_side_pushes():
    metrics = simulate(load_file(STAND), scenario=load_file(STAND_PUSHES), duration=20.0).metrics
    assert not metrics["fell"]


@pytest.fixture(scope="module")
def walk_30_s() -> dict:
    return simulate(load_file(WALK), duration=30.0).metrics


def test_the_humanoid_walk_walks_30_s_on_its_line(walk_30_s):
    assert not walk_30_s["fell"] and walk_30_s["simulated_s"] == 30.0
    assert walk_30_s["mean_speed_mps"] > 0.3 and walk_30_s["steps"] > 80  # 0.34 m/s, 95 steps
    assert abs(walk_30_s["lateral_distance_m"]) < 1.0  # 0.22 m
    assert abs(walk_30_s["heading_drift_deg"]) < 10.0  # 1.4 deg


@pytest.mark.xfail(strict=True, reason="issue 22's must-hold is not met: the walk goes 0.34 m/s")
def test_the_humanoid_walk_goes_0_8_m_per_s(walk_30_s):
    assert walk_30_s["mean_speed_mps"] >= 0.8


@pytest.mark.xfail(strict=True, reason="issue 22's must-hold is not met: the walk falls at the first "
                   "side push (3.9 s) of humanoid-side-pushes.yaml")
def test_the_humanoid_walk_holds_30_s_of_side_pushes():
    scenario = load_file(SIDE_PUSHES)
    assert {(p.angle, p.force, p.duration, p.every, p.alternate) for p in scenario.pushes} == \
        {(90.0, 100, 0.2, 3.0, True)}
    metrics = simulate(load_file(WALK), scenario=scenario, duration=30.0).metrics
    assert not metrics["fell"]
