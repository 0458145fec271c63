"""A 3D body's coronal and transverse variables against the reference: fsmtool's world-axis channels
(torso roll, heading, hip roll and yaw of each leg) mapped onto the clinical per-leg signs."""

from __future__ import annotations

import numpy as np
import pytest
from gait_synthetic import human_curve, recording

from fsmtool.analysis.gait import analyse
from fsmtool.analysis.normative import SAGITTAL, SPATIAL, human_band
from fsmtool.analysis.series import gait_series
from fsmtool.body.channels import SPATIAL as CHANNELS

STRIDE, OFFSET = 1.0, 0.5


def human(variable: str, cycle: np.ndarray) -> np.ndarray:
    """[rad] the default reference's mean of ``variable`` at ``cycle`` (0..1) of the leg's cycle."""
    return np.radians(human_band(variable, 100.0 * cycle)[0])


def walk3d(world_hip: bool = False, flip: str | None = None, heading: float = 0.3) -> tuple[dict, dict]:
    """A 3D recording whose every channel walks the human curves through fsmtool's signs (inverted): the
    torso's roll and heading follow the left leg's pelvis, each hip its own leg's."""
    ts, tables = recording(curves=human_curve, world_hip=world_hip, thigh=True, stride=STRIDE, offset=OFFSET)
    time = ts["time"]
    left, right = np.mod(time / STRIDE, 1.0), np.mod(time / STRIDE - OFFSET, 1.0)
    extra = np.zeros((time.size, len(CHANNELS.names) - 7))
    ts["angle"] = np.hstack([ts["angle"], extra])
    ts["target"] = np.zeros_like(ts["angle"])
    col = CHANNELS.index
    angle = ts["angle"]
    angle[:, col("torso_roll")] = human("pelvis_obliquity", left)  # + lifts the left side
    angle[:, col("heading")] = heading - human("pelvis_rotation", left)  # + turns the left side back
    angle[:, col("hip_roll_l")] = -human("hip_adduction", left)  # + swings the left foot out
    angle[:, col("hip_roll_r")] = human("hip_adduction", right)
    angle[:, col("hip_yaw_l")] = -human("hip_rotation", left)  # + turns the left toe out
    angle[:, col("hip_yaw_r")] = human("hip_rotation", right)
    if flip:
        angle[:, [col(f"{flip}_l"), col(f"{flip}_r")]] *= -1
    if world_hip:  # the recorder keeps a world-frame hip: the trunk's angle in its plane added
        for plane in CHANNELS.planes[1:]:
            angle[:, list(plane.hips)] += angle[:, plane.trunk:plane.trunk + 1]
    return ts, tables


@pytest.mark.parametrize("world_hip", [False, True])
def test_a_3d_body_walking_the_human_curves_matches_them_in_every_plane(world_hip):
    gait = analyse(gait_series(*walk3d(world_hip))).to_metrics()
    assert set(gait["human"]) == set(SAGITTAL) | set(SPATIAL)
    for variable in ("hip_adduction", "hip_rotation", *SAGITTAL):
        assert gait["human"][variable]["r"] > 0.99 and gait["human"][variable]["rms_deg"] < 1.0, variable
    # the torso is one for both legs: the right leg's pelvis is the left's half a cycle later, mirrored,
    # which the published curves (both legs pooled) are to within 0.1 deg
    for variable in ("pelvis_obliquity", "pelvis_rotation"):
        assert gait["human"][variable]["r"] > 0.99 and gait["human"][variable]["rms_deg"] < 0.5, variable
    gvs = gait["gait_variable_scores_deg"]
    assert set(gvs) == set(gait["human"]) and all(set(v) == {"left", "right"} for v in gvs.values())
    assert gait["gait_profile_score_deg"] < 0.5 and gait["gait_profile_score_sagittal_deg"] < 0.5


@pytest.mark.parametrize(("flip", "variable"), [("hip_roll", "hip_adduction"), ("hip_yaw", "hip_rotation")])
def test_a_flipped_hip_channel_reads_as_the_opposite_motion(flip, variable):
    gait = analyse(gait_series(*walk3d(flip=flip))).to_metrics()
    assert gait["human"][variable]["r"] < -0.9
    assert gait["human"]["thigh"]["r"] > 0.99  # the sagittal plane untouched


def test_a_planar_body_is_scored_on_the_sagittal_variables_only():
    ts, tables = recording(curves=human_curve, thigh=True)
    gait = analyse(gait_series(ts, tables)).to_metrics()
    assert set(gait["human"]) == set(SAGITTAL)
    assert gait["gait_profile_score_deg"] == gait["gait_profile_score_sagittal_deg"]
