"""The control law as pure functions on arrays: the PD regulator and SIMBICON's world-frame rules."""

from __future__ import annotations

import numpy as np

from fsmtool.body.channels import PLANAR, ChannelSet


def pd_torque(kp, kd, target, angle, velocity):
    """tau = kp (theta_target - theta) - kd theta_dot, elementwise. [N m]"""
    return kp * (target - angle) - kd * velocity


def simbicon_torques(
    angles: np.ndarray,  # (n, C) [rad] channel angles: trunk angles, then local leg hinge angles
    velocities: np.ndarray,  # (n, C) [rad/s]
    targets: np.ndarray,  # (n, C) [rad] trunk and swing hip in the world frame, others local
    kp: np.ndarray,  # (n, C) [N m/rad]
    kd: np.ndarray,  # (n, C) [N m s/rad]
    hip_world: np.ndarray,  # (n, 2) 1 where a hip is servoed in the world frame (the swing hip)
    hip_stance: np.ndarray,  # (n, 2) 1 where a hip takes the stance rule
    stance_share: np.ndarray,  # (n,) share of the trunk torque each stance hip takes (1 or 1/2)
    channels: ChannelSet = PLANAR,
) -> np.ndarray:
    """Torques (n, L) of the leg channels, in ``channels.legs`` order. [N m]

    In every plane of the channel set (the sagittal plane only, for a planar body) a world-frame hip is
    servoed on the thigh's absolute angle (trunk angle + hip angle), and each stance hip takes
    tau = -share * tau_trunk - tau_swing_hip, so that the hips together put the trunk's PD torque on the
    trunk: the trunk has no motor of its own.
    """
    angle = angles.copy()
    velocity = velocities.copy()
    for plane in channels.planes:
        hips = list(plane.hips)
        angle[:, hips] += hip_world * angles[:, plane.trunk:plane.trunk + 1]
        velocity[:, hips] += hip_world * velocities[:, plane.trunk:plane.trunk + 1]
    tau = pd_torque(kp, kd, targets, angle, velocity)
    for plane in channels.planes:
        hips = tau[:, list(plane.hips)]
        swing_sum = ((1.0 - hip_stance) * hips).sum(axis=1)
        stance_tau = -stance_share * tau[:, plane.trunk] - swing_sum
        tau[:, list(plane.hips)] = np.where(hip_stance > 0, stance_tau[:, None], hips)
    return tau[:, list(channels.legs)]


def balance_offset(cd, cv, com_x, stance_ankle_x, com_vx):
    """SIMBICON's swing-hip feedback cd d + cv v [rad], d and v horizontal, forward positive."""
    return cd * (com_x - stance_ankle_x) + cv * com_vx


def placement_axes(heading: np.ndarray) -> dict[int, tuple[np.ndarray, np.ndarray]]:
    """The horizontal unit vectors (x, y components) a 3D body's foot placement measures d and v along:
    forward (cos h, sin h) for the sagittal plane (axis 0), left (-sin h, cos h) for the coronal (axis 1),
    in the frame of the heading target h [rad], so that a walker turned to another heading balances as
    it did along x. At h = 0 they are the world's x and y."""
    c, s = np.cos(heading), np.sin(heading)
    return {0: (c, s), 1: (-s, c)}


def along(direction: tuple[np.ndarray, np.ndarray], xy: np.ndarray) -> np.ndarray:
    """The components of horizontal vectors ``xy`` (n, >= 2) along ``direction`` (x, y components)."""
    return direction[0] * xy[:, 0] + direction[1] * xy[:, 1]


def linear_form(kp, kd, hip_world, hip_stance, stance_share, channels: ChannelSet = PLANAR):
    """The law above as matrices: simbicon_torques(a, v, t, ...) = T @ t - A @ a - V @ v.

    For fixed gains and rules the law is linear in targets, angles and velocities, so the step loop can
    apply it as one matrix product per simulation. The matrices are read off simbicon_torques itself,
    column by column on unit inputs, so they cannot drift from it. Arguments are stacked (m, ...) rows;
    returns T, A, V, each (m, L, C).
    """
    m, c = kp.shape
    unit = np.tile(np.eye(c), (m, 1))  # (m*7, 7): each simulation's seven unit vectors
    zero = np.zeros_like(unit)
    rows = [np.repeat(np.asarray(a, float), c, axis=0) for a in (kp, kd, hip_world, hip_stance)]
    share = np.repeat(np.asarray(stance_share, float), c)

    def columns(angles, velocities, targets):
        tau = simbicon_torques(angles, velocities, targets, *rows[:2], rows[2], rows[3], share, channels)
        return tau.reshape(m, c, -1).transpose(0, 2, 1)

    return columns(zero, zero, unit), -columns(unit, zero, zero), -columns(zero, unit, zero)
