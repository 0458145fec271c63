"""The bundled biped: the SIMBICON demo's mass distribution and the SIMBICON 2D angle convention."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from fsmtool.body import load_body


@pytest.fixture(scope="module")
def model():
    return load_body("biped2d").biped.model


def test_masses_lengths_and_motors(model):
    masses = {n: float(model.body(n).mass[0]) for n in
              ("torso", "thigh_l", "thigh_r", "shank_l", "shank_r", "foot_l", "foot_r")}
    assert masses == {"torso": 70, "thigh_l": 5, "thigh_r": 5, "shank_l": 4, "shank_r": 4,
                      "foot_l": 1, "foot_r": 1}
    assert model.body("shank_l").pos[2] == pytest.approx(-0.45)  # thigh length
    assert model.body("foot_l").pos[2] == pytest.approx(-0.45)  # shank length
    assert 2 * model.geom("foot_l").size[0] == pytest.approx(0.2)
    assert model.body("torso").ipos[2] == pytest.approx(0.24)  # torso CoM above the hip
    assert model.opt.timestep <= 0.001
    for name in ("hip_l", "hip_r", "knee_l", "knee_r"):
        low, high = model.actuator(name).ctrlrange
        assert low <= -300 and high >= 300
    for name in ("hip_l", "knee_l", "ankle_l", "root_pitch"):
        np.testing.assert_array_equal(model.joint(name).axis, [0, -1, 0])
        if name != "root_pitch":
            assert model.jnt_limited[model.joint(name).id]


def position_after(model, **angles):
    data = mujoco.MjData(model)
    for joint, angle in angles.items():
        data.qpos[model.joint(joint).qposadr[0]] = angle
    mujoco.mj_kinematics(model, data)
    return data


def test_positive_angles_follow_simbicon_2d(model):
    rest = position_after(model)
    knee0 = rest.xpos[model.body("shank_l").id].copy()
    ankle0 = rest.xpos[model.body("foot_l").id].copy()
    # hip > 0 swings the thigh forward: the knee moves to +x
    assert position_after(model, hip_l=0.3).xpos[model.body("shank_l").id][0] > knee0[0] + 0.1
    # knee < 0 bends it: the ankle moves back, behind the knee
    assert position_after(model, knee_l=-0.5).xpos[model.body("foot_l").id][0] < ankle0[0] - 0.1
    # ankle > 0 lifts the toe
    toe = position_after(model, ankle_l=0.3)
    assert toe.geom_xpos[model.geom("foot_l").id][2] > rest.geom_xpos[model.geom("foot_l").id][2]
    # torso < 0 leans forward: the torso's top moves to +x
    lean = position_after(model, root_pitch=-0.3)
    assert lean.geom_xpos[model.geom("torso").id][0] > 0.05
