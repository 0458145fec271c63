"""The shipped 3D natural walk against issue 20's must-hold figures (30 s runs: slow).

Each figure is measured as the issue says: over 30 s from rest, on the mean cycle after 2 s
(fsmtool.analysis.walk_terms, the search's own figures), against the default reference (pinzone2014); the
step width from metrics.json's gait lab (foot placement at every heel strike). A figure the shipped machine
does not reach yet is marked ``xfail(strict=True)`` with its measured value in the reason: the file says
what is promised and what is not met, and a figure that starts to pass is reported (XPASS, strict: a
failure) until its mark is lifted.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import pytest

from fsmtool.analysis import walk_terms
from fsmtool.load import load_file
from fsmtool.sim.trial import simulate

ROOT = Path(__file__).resolve().parents[1]
MACHINE = ROOT / "machines" / "natural_walk3d.yaml"
SIDE_PUSHES = ROOT / "machines" / "scenarios" / "side_pushes.yaml"
DURATION = 30.0  # [s]
pytestmark = [pytest.mark.physics, pytest.mark.slow]

# The bands, each (low, high) in the figure's unit; None: unbounded that way.
SPEED = (1.2, 1.4)  # [m/s]
STEP_WIDTH = (0.05, 0.20)  # [m]
LATERAL = 1.0  # [m] largest sideways drift over 30 s
HEADING = 10.0  # [deg] largest heading drift over 30 s
R_MIN = {"thigh": 0.9, "knee": 0.9, "ankle": 0.8}
RMS_MAX = 8.0  # [deg] each curve's RMS against the reference's mean
GPS_MAX = 7.0  # [deg] Gait Profile Score, sagittal
BANDS = {
    "cadence": walk_terms.HUMAN_BANDS["cadence"],  # [steps/min]
    "toe_off": walk_terms.HUMAN_BANDS["toe_off"],  # [% of the cycle]
    "double_support": walk_terms.HUMAN_BANDS["double_support"],  # [%]
    "push_off": (None, walk_terms.PUSH_OFF_DEG),  # [deg] peak plantarflexion between 55 and 70 %
    "strike_knee": (None, walk_terms.STRIKE_KNEE_DEG),  # [deg] knee flexion at heel strike
    "gps": (None, GPS_MAX),
    **{f"{c}_r": (R_MIN[c], None) for c in walk_terms.CURVES},
    **{f"{c}_rms": (None, RMS_MAX) for c in walk_terms.CURVES},
}
# Not met by the shipped machine: the figure and what it measured (docs/authoring.md, "A 3D walk that looks
# human"). Lift an entry when a new version of the machine meets it.
NOT_MET = {
    "cadence": "133 steps/min, above the band's 125",
    "toe_off": "56.9 %, 0.1 % early",
    "double_support": "13.9 %, 0.1 % short",
    "ankle_r": "0.76: the ankle's shape short of 0.8",
    "ankle_rms": "9.2 deg against 8",
    "gps": "7.8 deg against 7",
    "push_off_at": "the ankle's deepest plantarflexion is at heel strike (100 %), not in 55-70 %",
    "side_pushes": "falls at 5.7 s, after the first 150 N push (at 3 s)",
}


def expect(name: str) -> list:
    """A strict xfail mark for a figure in NOT_MET (it must fail, and a pass is reported), else none."""
    return [pytest.mark.xfail(strict=True, reason=NOT_MET[name])] if name in NOT_MET else []


@cache
def flat_run():
    """(metrics, walk figures) of 30 s on flat ground, recorded."""
    run = simulate(load_file(MACHINE), duration=DURATION, record=True)
    return run.metrics, walk_terms.run_figures(run.timeseries, run.program, run.biped)


def within(value: float, band: tuple[float | None, float | None]) -> bool:
    low, high = band
    return (low is None or value >= low) and (high is None or value <= high)


def test_walks_30_s_at_adult_speed_on_its_line_and_heading():
    metrics, _ = flat_run()
    assert not metrics["fell"] and metrics["simulated_s"] == DURATION, metrics["fall_reason"]
    assert within(metrics["mean_speed_mps"], SPEED), metrics["mean_speed_mps"]
    assert abs(metrics["lateral_distance_m"]) < LATERAL and abs(metrics["heading_drift_deg"]) < HEADING


@pytest.mark.parametrize("figure", [pytest.param(f, marks=expect(f)) for f in sorted(BANDS)])
def test_the_mean_cycle_after_2_s_is_human(figure):
    _, walk = flat_run()
    assert walk["cycles"] >= 20  # 28 s of steady walking
    assert within(walk[figure], BANDS[figure]), f"{figure} = {walk[figure]:.2f}, band {BANDS[figure]}"


@pytest.mark.parametrize("figure", [pytest.param("push_off_at", marks=expect("push_off_at"))])
def test_peak_plantarflexion_is_in_the_push_off_window(figure):
    _, walk = flat_run()
    low, high = walk_terms.PUSH_OFF_WINDOW
    assert low <= walk["push_off_at"] <= high, walk["push_off_at"]


def test_step_width_from_the_gait_lab(tmp_path):
    import json

    from fsmtool.cli.main import main

    out = tmp_path / "run"
    assert main(["simulate", str(MACHINE), "--duration", str(DURATION), "--out", str(out)]) == 0
    gait = json.loads((out / "metrics.json").read_text())["gait"]
    width = gait["spatiotemporal"]["step_width_m"]["mean"]
    assert within(width, STEP_WIDTH), width


@pytest.mark.parametrize("figure", [pytest.param("side_pushes", marks=expect("side_pushes"))])
def test_holds_150_n_side_pushes_every_3_s(figure):
    m = simulate(load_file(MACHINE), scenario=load_file(SIDE_PUSHES)).metrics
    assert m["simulated_s"] == DURATION and not m["fell"], m["fall_reason"]
    pushes = m["perturbations"]
    assert len(pushes) == 9 and all(abs(p["force_n"]) == 150.0 and p["duration_s"] == 0.2 for p in pushes)
    assert {p["force_n"] > 0 for p in pushes} == {True, False}  # from both sides
    assert abs(m["lateral_distance_m"]) < LATERAL and abs(m["heading_drift_deg"]) < HEADING
