"""A 3D body with one foot planted flat: its twelve leg joints as reduced coordinates, on rigid.py's model.

The root's pose follows from the planted foot (flat on z = 0, its sole's lowest point on the ground,
pointing along +x: a world yaw changes neither the torques nor a foot's height), so every reduced
configuration keeps that foot fixed, and the joint torques of a motion are the model's generalised
force projected on the leg joints (d'Alembert), as in the plane. Double support is not reduced here.
"""

from __future__ import annotations

import numpy as np

from fsmtool.check.feasibility.dynamics import Planted
from fsmtool.errors import ModelError

_SLIDE, _HINGE = 2, 3  # mjtJoint values
# the stance leg's joints whose torque a motion does not limit (dynamics.py says why for the plane;
# a real foot rolls sideways as it rolls forward)
_FREE_KINDS = ("knee", "ankle", "ankle_roll")


def _euler(ca, rot, axes: list[int]):
    """Angles (a, b, c) about coordinate axes ``axes`` (distinct) with rot = R_a(a) R_b(b) R_c(c)."""
    a, b, c = axes
    parity = 1.0 if (a, b, c) in ((0, 1, 2), (1, 2, 0), (2, 0, 1)) else -1.0
    middle = ca.asin(ca.fmin(ca.fmax(parity * rot[a, c], -1.0), 1.0))
    first = ca.atan2(-parity * rot[b, c], rot[c, c])
    last = ca.atan2(-parity * rot[a, b], rot[a, a])
    return first, middle, last


def _root_joints(mujoco, model, root: int):
    """(slides, hinges) of the root body as (qpos index, coordinate axis, sign): three of each."""
    slides, hinges = [], []
    for j in np.flatnonzero(model.jnt_bodyid == root):
        axis = np.asarray(model.jnt_axis[j], float)
        k = int(np.argmax(np.abs(axis)))
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, int(j))
        if abs(abs(axis[k]) - 1.0) > 1e-9 or np.any(model.jnt_pos[j] != 0):
            raise ModelError(f"root joint {name!r} is not along a coordinate axis through the root's origin; "
                             "the 3D transition checks need that")
        entry = (int(model.jnt_qposadr[j]), k, float(np.sign(axis[k])))
        if int(model.jnt_type[j]) == _SLIDE:
            if hinges:
                raise ModelError(f"root slide {name!r} comes after a root hinge; the 3D transition checks "
                                 "need the slides first")
            slides.append(entry)
        else:
            hinges.append(entry)
    if len(slides) != 3 or len(hinges) != 3 or len({h[1] for h in hinges}) != 3:
        raise ModelError("the root needs three slides and three hinges about distinct axes for the 3D "
                         "transition checks")
    if not np.allclose(model.body_quat[root], [1, 0, 0, 0]):
        raise ModelError("the root body's frame is rotated; the 3D transition checks need it level")
    return slides, hinges


def _jointed_root(ca, mujoco, model, biped, q, r, v, shift, r_root):
    """(qpos, qvel, torso pitch) of a six-joint root carrying the pelvis by ``shift`` from its body
    position and turning it by ``r_root``, as functions of the reduced coordinates ``r`` and rates ``v``."""
    slides, hinges = _root_joints(mujoco, model, biped.root_body)
    full = ca.SX(q)
    for adr, k, sign in slides:
        full[adr] = model.qpos0[adr] + sign * shift[k]
    angles = _euler(ca, r_root, [h[1] for h in hinges])
    for (adr, _, sign), angle in zip(hinges, angles, strict=True):
        full[adr] = model.qpos0[adr] + sign * angle
    return full, ca.jacobian(full, r) @ v, full[int(biped.channel_qpos[0])]


def _free_root(ca, model, biped, q, r, v, p_root, r_root, channels):
    """(qpos, qvel, torso pitch) of a free root at ``p_root`` turned by ``r_root``: its quaternion from
    the yaw-pitch-roll angles (fsmtool/body/free.py's convention), its qvel the world linear velocity and
    the body-frame angular velocity of those angles' rates."""
    quat_at, omega_at, _ = biped.free_root
    if not np.allclose(model.qpos0[quat_at:quat_at + 4], [1.0, 0.0, 0.0, 0.0]):
        raise ModelError("the free root's qpos0 is turned; the 3D transition checks need it level")
    yaw, theta, roll = _euler(ca, r_root, [2, 1, 0])  # R = Rz(yaw) Ry(theta) Rx(roll), theta = -pitch
    full = ca.SX(q)
    full[quat_at - 3:quat_at] = p_root
    full[quat_at:quat_at + 4] = _quaternion(ca, yaw, theta, roll)
    qd = ca.SX.zeros(model.nv)
    for k, c in enumerate(channels):
        qd[int(biped.channel_dof[c])] = biped.channel_sign[c] * v[k]
    qd[omega_at - 3:omega_at] = ca.jacobian(p_root, r) @ v
    yaw_rate, theta_rate, roll_rate = (ca.jacobian(x, r) @ v for x in (yaw, theta, roll))
    cr, sr, ct = ca.cos(roll), ca.sin(roll), ca.cos(theta)
    qd[omega_at:omega_at + 3] = ca.vertcat(roll_rate - yaw_rate * ca.sin(theta),
                                           theta_rate * cr + yaw_rate * ct * sr,
                                           -theta_rate * sr + yaw_rate * ct * cr)
    return full, qd, -theta


def _quaternion(ca, yaw, theta, roll):
    """The quaternion (w, x, y, z) of Rz(yaw) Ry(theta) Rx(roll), symbolically (free.quaternion's)."""
    cy, sy, cp, sp = ca.cos(yaw / 2), ca.sin(yaw / 2), ca.cos(theta / 2), ca.sin(theta / 2)
    cr, sr = ca.cos(roll / 2), ca.sin(roll / 2)
    return ca.vertcat(cy * cp * cr + sy * sp * sr, cy * cp * sr - sy * sp * cr,
                      cy * sp * cr + sy * cp * sr, sy * cp * cr - cy * sp * sr)


def _ranges(model, biped, channels) -> tuple[np.ndarray, np.ndarray]:
    lower, upper = [], []
    for c in channels:
        j = int(model.dof_jntid[biped.channel_dof[c]])
        if not model.jnt_limited[j]:
            lower.append(-np.inf)
            upper.append(np.inf)
            continue
        ends = [biped.channel_sign[c] * (v - biped.channel_offset[c]) for v in model.jnt_range[j]]
        lower.append(min(ends))
        upper.append(max(ends))
    return np.array(lower), np.array(upper)


def _local_soles(biped) -> list[np.ndarray]:
    """Each foot's sole points in its own frame, read at the zero pose (the feet level)."""
    from fsmtool.check.feasibility.spatial import posed_data, sole_points

    data = posed_data(biped, {})
    out = []
    for side in (0, 1):
        body = biped.foot_bodies[side]
        rot = data.xmat[body].reshape(3, 3)
        out.append((sole_points(biped, data, side) - data.xpos[body]) @ rot)
    return out


def build_planted3d(body, rigid, mode: str) -> Planted:
    """The 3D body with foot ``mode`` ("l" or "r") planted flat at the origin, as a Planted."""
    import casadi as ca
    import mujoco

    model, biped = body.model, body.biped
    channels = list(biped.channel_set.legs)
    names = tuple(biped.channel_set.names[c] for c in channels)
    side = 0 if mode == "l" else 1
    soles = _local_soles(biped)
    r, v, a = (ca.SX.sym(x, len(channels)) for x in "rva")
    q = ca.SX(ca.DM(model.qpos0))
    for k, c in enumerate(channels):
        q[int(biped.channel_qpos[c])] = biped.channel_offset[c] + biped.channel_sign[c] * r[k]
    # the foot's frame with the root at qpos0 (its frame at body_pos, level): the root-to-foot transform
    at_rest = rigid.positions(q), rigid.rotations(q)
    root_pos = ca.DM(model.body_pos[biped.root_body])
    foot = 1 + side  # rigid was built with the frames of (root, left foot, right foot)
    p_rf = at_rest[0][:, foot] - root_pos
    r_rf = at_rest[1][:, 3 * foot:3 * foot + 3]
    height = -float(np.min(soles[side][:, 2]))  # the foot's origin this high puts its sole on z = 0
    r_root = r_rf.T  # the planted foot level and along +x: R_root R_rf = I
    p_root = ca.DM([0.0, 0.0, height]) - r_root @ p_rf
    if biped.free_root is None:
        full, qd, pitch = _jointed_root(ca, mujoco, model, biped, q, r, v, p_root - root_pos, r_root)
    else:
        full, qd, pitch = _free_root(ca, model, biped, q, r, v, p_root, r_root, channels)
    jac = ca.jacobian(qd, v)  # the generalised velocity is linear in the reduced one
    qdd = jac @ a + ca.jacobian(qd, r) @ v
    generalised = rigid.mass_matrix(full) @ qdd + rigid.bias(full, qd) + ca.DM(model.dof_damping) * qd
    tau = jac.T @ generalised  # the planted foot's reaction does no virtual work along the leg joints
    positions, rotations = rigid.positions(full), rigid.rotations(full)
    other = 2 - side
    points = [positions[:, other] + rotations[:, 3 * other:3 * other + 3] @ ca.DM(p) for p in soles[1 - side]]
    sole = ca.vertcat(ca.horzcat(*[p[0] for p in points]), ca.horzcat(*[p[2] for p in points]))
    legs = list(biped.channel_set.legs)
    torque = np.array([max(abs(biped.torque_low[legs.index(c)]), abs(biped.torque_high[legs.index(c)]))
                       for c in channels])
    stance = {f"{kind}_{mode}" for kind in _FREE_KINDS}
    free = tuple(k for k, name in enumerate(names) if name in stance)
    ankles = tuple(k for k, name in enumerate(names) if name in (f"ankle_{mode}", f"ankle_roll_{mode}"))
    lower, upper = _ranges(model, biped, channels)
    return Planted(
        mode=mode, names=names, qpos=tuple((int(biped.channel_qpos[c]),) for c in channels),
        lower=lower, upper=upper, torque=torque, free_torque=free, ankles=ankles,
        support=(float(np.min(soles[side][:, 0])), float(np.max(soles[side][:, 0]))),
        full=ca.Function("full", [r], [full]),
        inverse=ca.Function("inverse", [r, v, a], [tau]),
        swing_sole=ca.Function("swing_sole", [r], [sole]),
        com=ca.Function("com", [r], [rigid.com(full)]),
        torso=ca.Function("torso", [r], [pitch]),
    )
