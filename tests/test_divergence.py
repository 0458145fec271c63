"""A blow-up MuJoCo resets is a fall ("diverged"), never "no fall" (issue 9, defect 3)."""

from __future__ import annotations

from pathlib import Path

from fsmtool.load import load_file
from fsmtool.sim.trial import simulate
from fsmtool.spec.scenario import Push, Scenario

STAND = Path(__file__).resolve().parent.parent / "machines" / "stand.yaml"


def test_a_huge_push_is_a_divergence_fall():
    # 1e308 N is beyond the scenario schema (MAX_PUSH_FORCE); built in code, it reaches the interpreter,
    # MuJoCo warns "Nan, Inf or huge value in QACC at DOF 0" and resets the state to rest.
    scenario = Scenario(pushes=(Push(at=0.2, force=1e308),))
    metrics = simulate(load_file(STAND), duration=0.5, scenario=scenario).metrics
    assert metrics["fell"] is True
    assert metrics["fall_reason"].startswith("diverged: MuJoCo found a non-finite or huge")
    assert 0.2 <= metrics["fall_time_s"] <= 0.21


def test_a_sane_push_is_no_divergence():
    scenario = Scenario(pushes=(Push(at=0.2, force=50.0),))
    metrics = simulate(load_file(STAND), duration=0.5, scenario=scenario).metrics
    assert metrics["fell"] is False and metrics["fall_reason"] is None
