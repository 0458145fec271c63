"""The control law on tiny arrays: PD, SIMBICON's world-frame rules, and its compiled matrix form."""

from __future__ import annotations

import numpy as np
import pytest

from fsmtool.body import load_body
from fsmtool.sim import control
from fsmtool.sim.feedback import Layout, compile_gains
from fsmtool.sim.params import BatchParams
from fsmtool.sim.program import compile_program
from fsmtool.spec import Balance, Exit, Gains, Interpolation, Machine, Stance, State

# channels: torso, hip_l, hip_r, knee_l, knee_r, ankle_l, ankle_r; torques: the six leg channels
TORSO, HIP_L, HIP_R, KNEE_L = 0, 1, 2, 3
LEFT_STANCE = dict(hip_world=np.array([[0.0, 1.0]]), hip_stance=np.array([[1.0, 0.0]]),
                   stance_share=np.array([1.0]))
DOUBLE = dict(hip_world=np.array([[0.0, 0.0]]), hip_stance=np.array([[1.0, 1.0]]),
              stance_share=np.array([0.5]))


def row(values):
    return np.array([values], float)


def test_pd_torque_matches_the_hand_computed_value():
    # 300 (0.4 - 0.1) - 30 * 2 = 90 - 60 = 30
    assert control.pd_torque(300.0, 30.0, 0.4, 0.1, 2.0) == pytest.approx(30.0)


def law(angles, velocities, targets, kp=300.0, kd=30.0, rules=LEFT_STANCE):
    gains = np.full((1, 7), 1.0)
    return control.simbicon_torques(row(angles), row(velocities), row(targets), kp * gains, kd * gains,
                                    **rules)[0]


def test_swing_hip_is_servoed_on_the_world_frame_thigh_angle():
    # torso pitched 0.2, right hip 0.1 local: the right thigh is at 0.3 in the world
    angles = [0.2, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0]
    velocities = [0.5, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]
    targets = [0.2, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0]
    tau = law(angles, velocities, targets)
    assert tau[HIP_R - 1] == pytest.approx(300 * (0.5 - 0.3) - 30 * (0.5 + 1.0))


def test_stance_hip_takes_minus_torso_minus_swing_hip_torque():
    angles = [0.1, -0.2, 0.3, -0.5, -0.1, 0.05, 0.1]
    velocities = [-0.4, 0.3, 0.8, 0.0, 0.2, 0.0, -0.1]
    targets = [0.0, 0.0, 0.5, -0.05, -1.1, 0.2, 0.2]
    tau = law(angles, velocities, targets)
    tau_torso = 300 * (0.0 - 0.1) - 30 * (-0.4)
    tau_swing = 300 * (0.5 - (0.3 + 0.1)) - 30 * (0.8 - 0.4)
    assert tau[HIP_R - 1] == pytest.approx(tau_swing)
    assert tau[HIP_L - 1] == pytest.approx(-tau_torso - tau_swing)
    # knees and ankles: plain local PD
    assert tau[KNEE_L - 1] == pytest.approx(300 * (-0.05 + 0.5) - 0.0)
    assert tau[5] == pytest.approx(300 * (0.2 - 0.1) - 30 * (-0.1))


def test_double_support_hips_share_the_torso_torque():
    angles = [0.1, 0.2, -0.1, 0.0, 0.0, 0.0, 0.0]
    velocities = [0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    tau = law(angles, velocities, [0.0] * 7, rules=DOUBLE)
    tau_torso = 300 * (0.0 - 0.1) - 30 * 0.3
    assert tau[HIP_L - 1] == pytest.approx(-0.5 * tau_torso)
    assert tau[HIP_R - 1] == pytest.approx(-0.5 * tau_torso)


def test_balance_offset_is_cd_d_plus_cv_v():
    assert control.balance_offset(2.0, 0.5, 1.3, 1.1, 0.8) == pytest.approx(2.0 * 0.2 + 0.5 * 0.8)


def test_linear_form_reproduces_the_law():
    rng = np.random.default_rng(1)
    m = 5
    kp, kd = rng.uniform(100, 500, (m, 7)), rng.uniform(10, 50, (m, 7))
    rules = dict(hip_world=np.array([[0, 1], [1, 0], [0, 0], [0, 1], [1, 0]], float),
                 hip_stance=np.array([[1, 0], [0, 1], [1, 1], [1, 0], [0, 1]], float),
                 stance_share=np.array([1, 1, 0.5, 1, 1], float))
    t, a, v = control.linear_form(kp, kd, **rules)
    angles, velocities, targets = (rng.normal(size=(m, 7)) for _ in range(3))
    expected = control.simbicon_torques(angles, velocities, targets, kp, kd, **rules)
    got = (np.einsum("mjc,mc->mj", t, targets) - np.einsum("mjc,mc->mj", a, angles)
           - np.einsum("mjc,mc->mj", v, velocities))
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-9)


def test_compiled_gains_give_the_law_with_balance_and_blend():
    """K @ observation row equals simbicon_torques of the blended, balance-corrected targets."""
    biped = load_body("biped2d").biped
    gains = {k: Gains(300 + 10 * i, 30 + i) for i, k in enumerate(("torso", "hip", "knee", "ankle"))}
    targets = dict(torso=-0.1, swing_hip=0.4, swing_knee=-1.1, swing_ankle=0.2, stance_knee=-0.05,
                   stance_ankle=0.2)
    states = (State("a", 0.3, Exit.TIMEOUT, Stance.LEFT, targets, balance=Balance(1.5, 0.2)),
              State("b", 0.3, Exit.TIMEOUT, Stance.LEFT, {**targets, "swing_hip": -0.7}))
    machine = Machine("m", states, gains, symmetric=True, interpolation=Interpolation.LINEAR)
    program = compile_program(machine)
    params = BatchParams.repeat(program, 1)
    layout = Layout.of(biped.model)
    matrices = compile_gains(program, params, biped, layout)
    rng = np.random.default_rng(2)
    obs = layout.new_rows(1)
    obs[0, :layout.one] = rng.normal(size=layout.one)
    blend = 0.37
    obs[0, layout.blend] = blend
    sensors = obs[:, layout.sensor:layout.one]
    for phase in range(program.n_phase):
        start, end = params.target[0, phase], params.target_next[0, phase]
        target = (start + blend * (end - start))[None].copy()
        stance_x = biped.ankle_x(sensors)[0, program.stance_side[phase]]
        offset = control.balance_offset(params.cd[0, phase], params.cv[0, phase],
                                        biped.com_position(sensors)[0, 0], stance_x,
                                        biped.com_velocity(sensors)[0, 0])
        target[:, 1:3] += program.hip_world[phase] * offset
        expected = control.simbicon_torques(
            obs[:, biped.channel_qpos], obs[:, layout.qvel + biped.channel_dof], target,
            params.kp[:, phase], params.kd[:, phase], program.hip_world[phase][None],
            program.hip_stance[phase][None], program.stance_share[phase][None])
        np.testing.assert_allclose(matrices[0, phase] @ obs[0], expected[0], rtol=1e-10, atol=1e-9)
