"""simulate's summary (fsmtool/cli/summary.py): a figure a run did not give is shown as '-', never a crash."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from fsmtool.cli.summary import UNKNOWN, figure, summary

OUT = Path("runs") / "diverged"


def _full() -> dict:
    """metrics.json of a fallen 3D composite run with a push and a ball, every figure given."""
    return {"machine": "walk3d", "fell": True, "fall_time_s": 1.25, "duration_s": 5.0, "simulated_s": 1.25,
            "fall_reason": "diverged: non-finite state", "distance_m": 0.52, "mean_speed_mps": 0.41,
            "steps": 3, "flight_fraction": 0.04, "sum_abs_joint_velocity": 12.5, "physics_steps": 2500,
            "wall_s": 0.3, "lateral_distance_m": -0.02, "lateral_speed_mps": -0.016,
            "heading_drift_deg": 1.5, "fall": {"state": "swing", "stance": "left"},
            "segments": [{"t_start": 0.0, "t_end": 1.25, "machine": "walk3d", "distance_m": 0.52,
                          "mean_speed_mps": 0.41, "flight_fraction": 0.04}],
            "perturbations": [{"kind": "push", "t": 0.5, "force_n": 100.0, "up_2s_later": False},
                              {"kind": "ball", "t": 0.8, "mass_kg": 2.0, "up_2s_later": None}],
            "gait": {"reference": {"key": "pinzone2014"}, "human": {"thigh": {"r": 0.9}, "knee": {"r": 0.7}},
                     "gait_profile_score_sagittal_deg": 19.4, "naturalness": 0.5},
            "torque_at_limit": {"knee_l": 0.5, "hip_r": 0.1}}


NULLABLE = ("fall_time_s", "simulated_s", "distance_m", "mean_speed_mps", "flight_fraction",
            "sum_abs_joint_velocity", "wall_s", "lateral_distance_m", "lateral_speed_mps",
            "heading_drift_deg")


def _nulled(metrics: dict) -> dict:
    """The same run as metrics.json holds one that diverged at once: every float figure null."""
    out = {**metrics, **dict.fromkeys(NULLABLE)}
    out["segments"] = [{**s, "distance_m": None, "mean_speed_mps": None, "flight_fraction": None}
                       for s in metrics["segments"]]
    out["perturbations"] = [{**e, "force_n": None, "mass_kg": None} for e in metrics["perturbations"]]
    out["gait"] = {**metrics["gait"], "human": {"thigh": {"r": None}, "knee": None},
                   "gait_profile_score_sagittal_deg": None, "naturalness": None}
    out["torque_at_limit"] = {"knee_l": None, "hip_r": 0.3}
    return out


def test_a_run_that_diverged_at_once_is_summarised_with_dashes():
    full = summary(_full(), OUT, report=True).splitlines()
    lines = summary(_nulled(_full()), OUT, report=True).splitlines()
    assert len(lines) == len(full)  # the same lines, the unknown figures dashed
    assert lines[0] == ("walk3d: FELL at - of 5.0 s asked (diverged: non-finite state), in swing "
                        "(stance left); - simulated")
    assert lines[1] == "  distance -, mean speed -, 3 steps, flight - of the time"
    assert lines[2] == "  sideways - (-, left +), heading drift - (left +)"
    assert lines[3] == "  sum |joint velocity| -, 2500 physics steps in - wall"
    assert lines[4].split() == ["0.00-", "1.25", "s", "walk3d", "-", "m", "-", "m/s", "flight", "-"]
    assert "push -" in lines[5] and "ball - " in lines[6]
    assert lines[7] == "  gait against pinzone2014: Gait Profile Score - (sagittal; thigh r -, knee r -), " \
                       "naturalness -"
    assert lines[8] == "  warning: at the torque limit more than 20% of the time: hip_r 30%"
    assert "distance 0.52 m, mean speed 0.41 m/s" in full[1] and "knee_l 50%" in full[8]


def test_a_planar_run_that_stood_with_null_figures():
    metrics = {k: v for k, v in _nulled(_full()).items() if not k.startswith(("lateral", "heading"))}
    text = summary({**metrics, "fell": False, "segments": [], "perturbations": [], "gait": None,
                    "torque_at_limit": None}, OUT)
    assert text.splitlines() == ["walk3d: - simulated, no fall",
                                 "  distance -, mean speed -, 3 steps, flight - of the time",
                                 "  sum |joint velocity| -, 2500 physics steps in - wall",
                                 f"  metrics: {OUT / 'metrics.json'}"]


@pytest.mark.parametrize("value", [None, math.nan, math.inf, -math.inf, True, "0.5", [], 10**400])
def test_a_figure_that_is_no_finite_number_is_unknown(value):
    assert figure(value, ".2f", " m") == UNKNOWN


def test_a_figure_is_formatted_with_its_unit_and_scale():
    assert figure(0.123, ".0f", "%", 100) == "12%"
    assert figure(np.float32(1.5), "+.1f", " m") == "+1.5 m"
    assert figure(np.int64(7), ".0f") == "7"
    assert figure(2.0, "", " kg") == "2.0 kg"
    assert figure(1e308, ".0f", scale=10) == UNKNOWN  # finite, but not once scaled
