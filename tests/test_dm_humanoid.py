"""Issue 22's shipped humanoid machine (machines/dm_humanoid/stand.yaml), bound from dm_control's package.

What the stand holds is asserted at its real figures (docs/models.md, "Binding a humanoid"): 20 s
standing, 20 s under +-100 N x 0.1 s side pushes every 2 s, and `fsmtool validate` (with feasibility)
passing it. The issue's must-hold, 20 s under machines/scenarios/humanoid-stand-pushes.yaml (the side
pushes and, between them, +-100 N x 0.1 s pushes from the front and from behind), is not met: the stand
falls at 11.7 s, toppled backwards by a push from the front; that test is a strict xfail, so that a
stand which comes to hold it turns it red. dm_control's humanoid has acceleration-stage touch sensors,
so its runs take the numpy step.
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
STAND_PUSHES = ROOT / "machines" / "scenarios" / "humanoid-stand-pushes.yaml"
pytest.importorskip("dm_control", reason="the humanoid is dm_control's: pip install 'fsmtool[models]'")

pytestmark = [pytest.mark.slow, pytest.mark.physics]


def _validate(path: Path) -> subprocess.CompletedProcess:
    """`fsmtool validate FILE`, feasibility included (its default), as a user runs it."""
    return subprocess.run([sys.executable, "-m", "fsmtool", "validate", str(path)], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)


def test_the_shipped_humanoid_stand_validates_with_feasibility():
    pytest.importorskip("casadi", reason="the feasibility check needs casadi")
    run = _validate(STAND)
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
