"""The control law as pure functions on arrays: the PD regulator and SIMBICON's world-frame rules."""

from __future__ import annotations

import numpy as np


def pd_torque(kp, kd, target, angle, velocity):
    """tau = kp (theta_target - theta) - kd theta_dot, elementwise. [N m]"""
    return kp * (target - angle) - kd * velocity


def simbicon_torques(
    angles: np.ndarray,  # (n, 7) [rad] channel angles: torso pitch, then local leg hinge angles
    velocities: np.ndarray,  # (n, 7) [rad/s]
    targets: np.ndarray,  # (n, 7) [rad] torso and swing hip in the world frame, others local
    kp: np.ndarray,  # (n, 7) [N m/rad]
    kd: np.ndarray,  # (n, 7) [N m s/rad]
    hip_world: np.ndarray,  # (n, 2) 1 where a hip is servoed in the world frame (the swing hip)
    hip_stance: np.ndarray,  # (n, 2) 1 where a hip takes the stance rule
    stance_share: np.ndarray,  # (n,) share of the torso torque each stance hip takes (1 or 1/2)
) -> np.ndarray:
    """Torques (n, 6) for the leg channels hip_l, hip_r, knee_l, knee_r, ankle_l, ankle_r. [N m]

    A world-frame hip is servoed on the thigh's absolute angle (torso pitch + hip angle). Each stance
    hip takes tau = -share * tau_torso - tau_swing_hip, so that the hips together put the torso's
    PD torque on the torso: the torso has no motor of its own.
    """
    angle = angles.copy()
    velocity = velocities.copy()
    angle[:, 1:3] += hip_world * angles[:, :1]
    velocity[:, 1:3] += hip_world * velocities[:, :1]
    tau = pd_torque(kp, kd, targets, angle, velocity)
    hips = tau[:, 1:3]
    swing_sum = ((1.0 - hip_stance) * hips).sum(axis=1)
    stance_tau = -stance_share * tau[:, 0] - swing_sum
    tau[:, 1:3] = np.where(hip_stance > 0, stance_tau[:, None], hips)
    return tau[:, 1:]


def balance_offset(cd, cv, com_x, stance_ankle_x, com_vx):
    """SIMBICON's swing-hip feedback cd d + cv v [rad], d and v horizontal, forward positive."""
    return cd * (com_x - stance_ankle_x) + cv * com_vx


def linear_form(kp, kd, hip_world, hip_stance, stance_share):
    """The law above as matrices: simbicon_torques(a, v, t, ...) = T @ t - A @ a - V @ v.

    For fixed gains and rules the law is linear in targets, angles and velocities, so the step loop can
    apply it as one matrix product per simulation. The matrices are read off simbicon_torques itself,
    column by column on unit inputs, so they cannot drift from it. Arguments are stacked (m, ...) rows;
    returns T, A, V, each (m, 6, 7).
    """
    m, c = kp.shape
    unit = np.tile(np.eye(c), (m, 1))  # (m*7, 7): each simulation's seven unit vectors
    zero = np.zeros_like(unit)
    rows = [np.repeat(np.asarray(a, float), c, axis=0) for a in (kp, kd, hip_world, hip_stance)]
    share = np.repeat(np.asarray(stance_share, float), c)

    def columns(angles, velocities, targets):
        tau = simbicon_torques(angles, velocities, targets, *rows[:2], rows[2], rows[3], share)
        return tau.reshape(m, c, -1).transpose(0, 2, 1)

    return columns(zero, zero, unit), -columns(unit, zero, zero), -columns(zero, unit, zero)
