"""A 3D body's transitions with one foot planted (spatial_dynamics.py) and its static checks, located."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("casadi")
pytest.importorskip("adam")

import mujoco  # noqa: E402

from fsmtool.check.feasibility import check_machine_feasibility, check_spatial_transitions  # noqa: E402
from fsmtool.check.feasibility.engine import engine_for  # noqa: E402
from fsmtool.load import load_file  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
WALK3D = ROOT / "machines" / "walk3d.yaml"
STAND3D = ROOT / "machines" / "stand3d.yaml"


@pytest.mark.parametrize("mode", ["l", "r"])
def test_planted_3d_torques_match_mj_inverse(mode):
    """mj_inverse's generalised force of a motion is the motors' torques plus the planted foot's contact
    wrench through MuJoCo's own foot Jacobian: solved for both, the torques are the reduced model's."""
    import casadi as ca

    engine = engine_for("biped3d")
    planted = engine.planted(mode)
    model = engine.body.model
    model.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONSTRAINT)
    data = mujoco.MjData(model)
    biped = engine.body.biped
    n = len(planted.names)
    r, v, a = ca.SX.sym("r", n), ca.SX.sym("v", n), ca.SX.sym("a", n)
    q = planted.full(r)
    jac = ca.jacobian(q, r)
    motion = ca.Function("motion", [r, v, a], [q, jac @ v, jac @ a + ca.jacobian(jac @ v, r) @ v])
    foot = biped.foot_bodies[0 if mode == "l" else 1]
    legs = [int(biped.channel_dof[c]) for c in biped.channel_set.legs]
    rng = np.random.default_rng(3)
    try:
        for _ in range(5):
            rv, vv, av = rng.uniform(-0.3, 0.3, n), rng.uniform(-2, 2, n), rng.uniform(-20, 20, n)
            data.qpos[:], data.qvel[:], data.qacc[:] = (np.array(x).ravel() for x in motion(rv, vv, av))
            mujoco.mj_inverse(model, data)
            np.testing.assert_allclose(data.xmat[foot].reshape(3, 3), np.eye(3), atol=1e-12)  # flat, fixed
            jp, jr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
            mujoco.mj_jacBody(model, data, jp, jr, foot)
            columns = np.column_stack([np.eye(model.nv)[:, legs], jp.T, jr.T])
            solution = np.linalg.lstsq(columns, data.qfrc_inverse, rcond=None)[0]
            mine = np.array(planted.inverse(rv, vv, av)).ravel()
            np.testing.assert_allclose(solution[:n] * biped.channel_sign[list(biped.channel_set.legs)], mine,
                                       rtol=1e-8, atol=1e-8)
    finally:
        model.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_CONSTRAINT)


def test_the_planted_sole_rests_on_the_ground():
    engine = engine_for("biped3d")
    for mode in ("l", "r"):
        planted = engine.planted(mode)
        sole = np.array(planted.swing_sole(np.zeros(len(planted.names))))
        assert abs(sole[1].min()) < 1e-9  # legs straight: the swing sole level with the planted one


def test_walk3d_transitions_pass():
    assert check_spatial_transitions(load_file(str(WALK3D))) == []


@pytest.mark.slow
def test_a_too_fast_3d_transition_is_refused_at_its_duration():
    walk = load_file(str(WALK3D))
    fast = replace(walk, states=(replace(walk.states[0], duration=0.04), *walk.states[1:]))
    findings = check_spatial_transitions(fast)
    assert [f.rule for f in findings] == ["feasibility.transition-too-fast"]
    (finding,) = findings
    assert finding.location.json_path == "/states/0/duration"
    # the half cycle's wrap: from 'reach' on the left into 'lift' played on the right
    assert finding.message.startswith("state 'lift' (right stance): transition from 'reach' needs at least")
    assert finding.message.endswith("has 0.04 s")


def test_a_buried_swing_foot_and_a_sideways_fall_are_located():
    walk = load_file(str(WALK3D))
    lift = walk.states[0]
    buried = replace(lift, targets={**lift.targets, "swing_hip": 0.0, "swing_knee": 0.0,
                                    "stance_knee": -0.8, "stance_ankle": 0.4})
    (finding,) = [f for f in check_machine_feasibility(replace(walk, states=(buried, walk.states[1])))
                  if f.severity.value == "error"]
    assert (finding.rule, finding.location.json_path) == ("feasibility.swing-foot-below-ground",
                                                          "/states/0/targets")
    stand = load_file(str(STAND3D))
    # standing on the left leg, both legs straight and the trunk upright: the centre of mass between the
    # feet is beside the left sole
    on_one_leg = replace(stand.states[0], stance=type(stand.states[0].stance)("left"), targets={})
    (finding,) = check_machine_feasibility(replace(stand, states=(on_one_leg,)))
    assert finding.rule == "feasibility.com-outside-support"
    assert finding.location.json_path == "/states/0/targets"
    assert finding.message.endswith("the pose falls to the right") and "support from x =" in finding.message
