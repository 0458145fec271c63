"""A free-joint root's trunk angles: yaw, pitch and roll from its quaternion, in the six-joint convention.

The six-joint root (biped3d) turns the pelvis by root_yaw about +z, then root_pitch about the turned -y,
then root_roll about the twice-turned +x: R = Rz(yaw) R_-y(pitch) Rx(roll), intrinsic z-y'-x'' Euler
angles with pitch positive leaning back. A free joint holds the same orientation as a quaternion
(w, x, y, z) and its angular velocity in the body frame; this module turns them into those three angles
and their rates, so that the trunk channels of a free root read what the six hinges would read. They are
taken from the root's rest orientation (its qpos0, after the binding's `turn`): a model whose root
frame is not the world's at rest (CMU's is y-up) reads 0 standing as it was built. The
native step (fsmtool/native/step.c, free_root_angles) computes the same formulas in the same order.
"""

from __future__ import annotations

import numpy as np

DERIVED = 6  # observation columns a free root adds: yaw, pitch, roll [rad], then their rates [rad/s]
IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])  # a rest orientation upright and facing +x
TRUNK_COLUMN = {"heading": 0, "torso": 1, "torso_roll": 2}  # trunk channel -> its derived column
TWO_PI = 2.0 * np.pi


def euler(quat: np.ndarray, previous_yaw: np.ndarray | None = None) -> np.ndarray:
    """(n, 3) [rad] yaw, pitch, roll of (n, 4) quaternions (w, x, y, z, normalised here).

    The yaw is unwrapped to the turn nearest ``previous_yaw`` (the last reading), so that a walker turning
    past +-pi reads on as a six-joint root's unbounded hinge does; without it, in (-pi, pi].
    """
    q = quat / np.sqrt((quat * quat).sum(axis=1))[:, None]
    w, x, y, z = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    r00, r10, r20 = 1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y)
    r21, r22 = 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)
    theta = np.arctan2(-r20, np.sqrt(r00 * r00 + r10 * r10))  # about +y; atan2 stays exact near 0
    yaw = np.arctan2(r10, r00)
    if previous_yaw is not None:
        turn = yaw - previous_yaw
        yaw = previous_yaw + (turn - TWO_PI * np.rint(turn / TWO_PI))
    return np.stack([yaw, -theta, np.arctan2(r21, r22)], axis=1)


def rates(angles: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """(n, 3) [rad/s] yaw, pitch and roll rates from the angles (n, 3) and the body-frame angular
    velocity (n, 3) a free joint's qvel holds (the inverse of the z-y'-x'' kinematic equations)."""
    theta, roll = -angles[:, 1], angles[:, 2]
    cr, sr = np.cos(roll), np.sin(roll)
    wx, wy, wz = omega[:, 0], omega[:, 1], omega[:, 2]
    theta_rate = wy * cr - wz * sr
    yaw_rate = (wy * sr + wz * cr) / np.cos(theta)
    roll_rate = wx + yaw_rate * np.sin(theta)
    return np.stack([yaw_rate, -theta_rate, roll_rate], axis=1)


def body_rates(angles: np.ndarray, rates_: np.ndarray) -> np.ndarray:
    """(n, 3) [rad/s] the body-frame angular velocity of yaw, pitch, roll rates at the angles: rates'
    inverse (the z-y'-x'' kinematic equations)."""
    theta, roll = -angles[:, 1], angles[:, 2]
    yaw_rate, theta_rate, roll_rate = rates_[:, 0], -rates_[:, 1], rates_[:, 2]
    cr, sr, ct = np.cos(roll), np.sin(roll), np.cos(theta)
    return np.stack([roll_rate - yaw_rate * np.sin(theta), theta_rate * cr + yaw_rate * ct * sr,
                     -theta_rate * sr + yaw_rate * ct * cr], axis=1)


def quaternion(yaw, pitch, roll) -> np.ndarray:
    """(n, 4) the quaternions (w, x, y, z) of yaw, pitch, roll [rad] (arrays or numbers): euler's inverse."""
    yaw, theta, roll = (np.atleast_1d(np.asarray(a, float)) / 2.0 for a in (yaw, -np.asarray(pitch), roll))
    cy, sy, cp, sp = np.cos(yaw), np.sin(yaw), np.cos(theta), np.sin(theta)
    cr, sr = np.cos(roll), np.sin(roll)
    return np.stack([cy * cp * cr + sy * sp * sr, cy * cp * sr - sy * sp * cr,
                     cy * sp * cr + sy * cp * sr, sy * cp * cr - cy * sp * sr], axis=1)


def _product(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(n, 4) the quaternion products a b of (n, 4) quaternions ``a`` and one quaternion ``b`` (4,)."""
    w, x, y, z = b
    return np.stack([a[:, 0] * w - a[:, 1] * x - a[:, 2] * y - a[:, 3] * z,
                     a[:, 0] * x + a[:, 1] * w + a[:, 2] * z - a[:, 3] * y,
                     a[:, 0] * y - a[:, 1] * z + a[:, 2] * w + a[:, 3] * x,
                     a[:, 0] * z + a[:, 1] * y - a[:, 2] * x + a[:, 3] * w], axis=1)


def relative(quat: np.ndarray, rest: np.ndarray) -> np.ndarray:
    """(n, 4) the rotation from the rest orientation ``rest`` (4,) to ``quat`` (n, 4), in the world frame:
    q conj(rest), R R_rest^T. The identity rest (biped3d_free, dm_control's humanoid) leaves q as it is."""
    return _product(quat, np.array([rest[0], -rest[1], -rest[2], -rest[3]]))  # conj: a unit's inverse


def compose(relative_quat: np.ndarray, rest: np.ndarray) -> np.ndarray:
    """(n, 4) the orientation ``relative_quat`` (n, 4) away from ``rest``: relative's inverse, q rest."""
    return _product(relative_quat, np.asarray(rest, float))


def matrix(quat: np.ndarray) -> np.ndarray:
    """(3, 3) the rotation matrix of a unit quaternion (4,)."""
    w, x, y, z = quat
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def derive(obs: np.ndarray, quat: int, omega: int, column: int, rest: np.ndarray) -> None:
    """Write a free root's angles and rates into the observation rows ``obs`` (n, width) at ``column``,
    from its quaternion at column ``quat`` and its body-frame angular velocity at column ``omega``, both
    taken from its rest orientation ``rest`` (4,): the angles of q conj(rest), the rates of R_rest w
    (the angular velocity in the rest-turned body frame); the yaw is unwrapped against the rows' last."""
    angles = euler(relative(obs[:, quat:quat + 4], rest), obs[:, column])
    obs[:, column:column + 3] = angles
    obs[:, column + 3:column + 6] = rates(angles, obs[:, omega:omega + 3] @ matrix(rest).T)
