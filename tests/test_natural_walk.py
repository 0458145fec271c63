"""The planar natural walk (issue 20): over 30 s, the mean cycle after 2 s against the adult reference,
and its robustness to pushes and 5 cm steps (slow: 30 s of physics each)."""

from __future__ import annotations

from pathlib import Path

import pytest

from fsmtool.analysis.walk_terms import run_figures
from fsmtool.load import load_file, load_machine
from fsmtool.sim.trial import simulate

ROOT = Path(__file__).resolve().parents[1]
MACHINE = ROOT / "machines" / "natural_walk.yaml"
SCENARIOS = ROOT / "machines" / "scenarios"
pytestmark = [pytest.mark.slow, pytest.mark.physics]
DURATION = 30.0  # [s]


def _run(scenario: str | None = None):
    spec = load_machine(MACHINE)
    world = load_file(SCENARIOS / scenario) if scenario else None
    run = simulate(spec, duration=DURATION, scenario=world, record=True)
    return run.metrics, run_figures(run.timeseries, run.program, run.biped)


@pytest.fixture(scope="module")
def flat():
    return _run()


def test_it_walks_30_s_at_a_human_speed_and_cadence(flat):
    metrics, gait = flat
    assert not metrics["fell"]
    assert 1.2 <= metrics["mean_speed_mps"] <= 1.4
    assert 100 <= gait["cadence"] <= 125
    assert gait["cycles"] >= 40  # both legs, after the first 2 s


def test_its_events_are_in_the_adult_bands(flat):
    _, gait = flat
    assert 57 <= gait["toe_off"] <= 64
    assert 14 <= gait["double_support"] <= 26


def test_its_mean_cycle_follows_the_human_curves(flat):
    _, gait = flat
    assert gait["thigh_r"] >= 0.9 and gait["knee_r"] >= 0.9
    for curve in ("thigh", "knee", "ankle"):
        assert gait[f"{curve}_rms"] <= 8.0, curve


# Not met (docs/authoring.md, "A natural walk"): the ankle dorsiflexes too far in late stance (24 deg at
# 50 % against 10) and lands dorsiflexed, so its shape is off (r 0.72) and the GPS is 7.5 deg.
@pytest.mark.xfail(strict=True, reason="issue 20's ankle r >= 0.8 and GPS <= 7 deg are not met yet")
def test_its_ankle_and_gait_profile_score_are_human(flat):
    _, gait = flat
    assert gait["ankle_r"] >= 0.8 and gait["gps"] <= 7.0


def test_it_pushes_off_and_lands_on_a_straight_knee(flat):
    _, gait = flat
    assert gait["push_off"] <= -10.0  # the peak plantarflexion between 55 and 70 % of the cycle
    assert gait["strike_knee"] <= 10.0


@pytest.mark.parametrize("scenario", ["pushes-300.yaml", "step-up-5.yaml", "step-down-5.yaml"])
def test_it_rides_out_pushes_and_steps(scenario):
    metrics, _ = _run(scenario)
    assert not metrics["fell"], metrics.get("fall_reason")
    assert metrics["mean_speed_mps"] > 1.0
