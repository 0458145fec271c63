"""Symbolic casadi model of a planar biped read from the compiled MuJoCo model: kinematics and dynamics.

The dynamics are the model's own (rigid.py: adam-robotics on MuJoCo's tree) in fsmtool's convention;
what is planar here is the planted-foot reduction it serves (dynamics.py).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.errors import ModelError

SIDES = ("l", "r")
_SLIDE, _HINGE = 2, 3  # mjtJoint values (compared as ints: numpy scalars and enums do not mix)


@dataclass(frozen=True)
class Leg:
    """One leg's indices in qpos (== qvel here: hinges and slides only) and its foot's sole points."""

    side: str
    joints: tuple[int, int, int]  # qpos indices of hip, knee, ankle
    names: tuple[str, str, str]
    foot_body: int
    sole: np.ndarray  # (k, 3) corner points of the foot geoms in the foot body frame [m]


@dataclass(frozen=True)
class SymbolicModel:
    """casadi Functions of the full configuration q (root x, z, pitch, then the leg joints)."""

    nq: int
    names: tuple[str, ...]  # joint name of each qpos entry
    lower: np.ndarray  # [rad] joint range lower bounds (-inf where the MJCF has none)
    upper: np.ndarray  # [rad]
    torque: np.ndarray  # [N m] actuator force limit per qpos entry (inf where unactuated)
    legs: dict  # side -> Leg
    root: tuple[int, int, int]  # qpos of root_x, root_z, root_pitch
    total_mass: float  # [kg]
    frames: object  # Function q -> (foot_l origin 3, foot_l R 3x3, foot_r origin, foot_r R, com 3)
    mass_matrix: object  # Function q -> M (nq x nq) incl. armature
    bias: object  # Function (q, v) -> C(q, v) v + g(q) + damping v   [N m or N]
    qpos0: np.ndarray


def _quat2mat(quat: np.ndarray) -> np.ndarray:
    w, x, y, z = quat / np.linalg.norm(quat)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def _name(mujoco, m, objtype, index: int) -> str:
    return mujoco.mj_id2name(m, objtype, index) or f"#{index}"


def _sole(mujoco, m, body: int) -> np.ndarray:
    """Points of a foot body's geoms that can touch the floor, in the body frame: a box's corners, a
    capsule's or cylinder's ends offset by its radius, a sphere's extremes (all in the x-z plane)."""
    geom = mujoco.mjtGeom
    corners = []
    for g in range(m.ngeom):
        if m.geom_bodyid[g] != body:
            continue
        kind, rot, size = int(m.geom_type[g]), _quat2mat(m.geom_quat[g]), m.geom_size[g]
        if kind == int(geom.mjGEOM_BOX):
            halves = [size * np.array([sx, 1.0, sz]) for sx in (-1, 1) for sz in (-1, 1)]
            corners += [m.geom_pos[g] + rot @ half for half in halves]
        elif kind in (int(geom.mjGEOM_CAPSULE), int(geom.mjGEOM_CYLINDER)):
            ends = [m.geom_pos[g] + rot @ np.array([0.0, 0.0, s * size[1]]) for s in (-1, 1)]
            corners += [end + np.array([0.0, 0.0, dz * size[0]]) for end in ends for dz in (-1, 1)]
        elif kind == int(geom.mjGEOM_SPHERE):
            corners += [m.geom_pos[g] + np.array([dx, 0.0, dz]) * size[0] for dx, dz in
                        ((-1, 0), (1, 0), (0, -1), (0, 1))]
        else:
            name = _name(mujoco, m, mujoco.mjtObj.mjOBJ_GEOM, g)
            raise ModelError(f"foot geom {name!r} is not a box, capsule, cylinder or sphere")
    if not corners:
        raise ModelError(f"foot body {_name(mujoco, m, mujoco.mjtObj.mjOBJ_BODY, body)!r} has no geom")
    return np.array(corners)


def _check_planar(mujoco, m, pitch_joint: int) -> None:
    """The reduced (planted-foot) model relies on hinge axes along the pitch axis and unrotated bodies."""
    pitch_axis = m.jnt_axis[pitch_joint]
    for j in range(m.njnt):
        if int(m.jnt_type[j]) not in (_HINGE, _SLIDE):
            name = _name(mujoco, m, mujoco.mjtObj.mjOBJ_JOINT, j)
            raise ModelError(f"joint {name!r} is not a hinge or slide")
        parallel = np.allclose(m.jnt_axis[j], pitch_axis) or np.allclose(m.jnt_axis[j], -pitch_axis)
        if int(m.jnt_type[j]) == _HINGE and not parallel:
            raise ModelError(
                f"joint {_name(mujoco, m, mujoco.mjtObj.mjOBJ_JOINT, j)!r} axis {m.jnt_axis[j].tolist()} "
                f"is not the pitch axis {pitch_axis.tolist()}; feasibility needs a planar biped"
            )
    for b in range(1, m.nbody):
        if not np.allclose(m.body_quat[b], [1, 0, 0, 0]):
            raise ModelError(f"body {_name(mujoco, m, mujoco.mjtObj.mjOBJ_BODY, b)!r} frame is rotated")


def _convention(biped, nq: int) -> tuple[np.ndarray, np.ndarray]:
    """Per qpos entry: q_model = offset + sign * q, q in fsmtool's convention (channels only)."""
    sign, offset = np.ones(nq), np.zeros(nq)
    sign[biped.channel_qpos] = biped.channel_sign
    offset[biped.channel_qpos] = biped.channel_offset
    return sign, offset


def _torque_limits(mujoco, m) -> np.ndarray:
    """[N m] actuator force limit per qpos entry (inf where unactuated or unlimited)."""
    torque = np.full(m.nq, np.inf)
    for a in range(m.nu):
        if int(m.actuator_trntype[a]) != int(mujoco.mjtTrn.mjTRN_JOINT):
            continue
        adr = m.jnt_qposadr[m.actuator_trnid[a, 0]]
        gear = abs(m.actuator_gear[a, 0] * m.actuator_gainprm[a, 0])
        if m.actuator_forcelimited[a]:
            limit = np.max(np.abs(m.actuator_forcerange[a])) * abs(m.actuator_gear[a, 0])
        elif m.actuator_ctrllimited[a]:
            limit = np.max(np.abs(m.actuator_ctrlrange[a])) * gear
        else:
            limit = np.inf
        torque[adr] = min(torque[adr], limit) if np.isfinite(torque[adr]) else limit
    return torque


def build_symbolic(m, biped) -> SymbolicModel:
    """Forward kinematics, mass matrix and bias forces of MjModel ``m`` as casadi Functions of the
    configuration in fsmtool's convention (``biped``'s channels signed and offset, see fsmtool.body)."""
    import casadi as ca
    import mujoco

    from fsmtool.check.feasibility.rigid import build_rigid

    _check_planar(mujoco, m, int(m.dof_jntid[biped.channel_dof[0]]))
    nq = m.nq
    if m.nv != nq:
        raise ModelError(f"model has nq={m.nq} but nv={m.nv}; only hinge and slide joints are supported")
    sign, offset = _convention(biped, nq)
    c = ca.SX.sym("q", nq)
    v = ca.SX.sym("v", nq)
    feet = tuple(int(b) for b in biped.foot_bodies)
    rigid = build_rigid(m, feet)
    # q_model = offset + sign q and v_model = sign v (nq == nv: hinges and slides), so the generalised
    # forces in the convention are sign times MuJoCo's; passive damping is added as a load
    q = ca.DM(offset) + ca.DM(sign) * c
    flip = ca.diag(ca.DM(sign))
    mass = flip @ rigid.mass_matrix(q) @ flip
    bias = ca.DM(sign) * (rigid.bias(q, ca.DM(sign) * v) + ca.DM(m.dof_damping) * (ca.DM(sign) * v))
    positions, rotations = rigid.positions(q), rigid.rotations(q)
    names, lower, upper = _names_and_ranges(mujoco, m, biped, sign, offset)
    legs, frames_out = {}, []
    for k, side in enumerate(SIDES):
        joints = tuple(int(biped.channel_qpos[1 + 2 * kind + k]) for kind in range(3))
        legs[side] = Leg(side, joints, tuple(names[i] for i in joints), feet[k], _sole(mujoco, m, feet[k]))
        frames_out += [positions[:, k], rotations[:, 3 * k:3 * k + 3]]
    return SymbolicModel(
        nq=nq, names=tuple(names), lower=lower, upper=upper, torque=_torque_limits(mujoco, m), legs=legs,
        root=(int(biped.root_x), int(biped.root_z), int(biped.channel_qpos[0])), total_mass=rigid.total_mass,
        frames=ca.Function("frames", [c], frames_out + [rigid.com(q)]),
        mass_matrix=ca.Function("M", [c], [mass]),
        bias=ca.Function("h", [c, v], [bias]),
        qpos0=np.array(m.qpos0, dtype=float),
    )


def _names_and_ranges(mujoco, m, biped, sign: np.ndarray, offset: np.ndarray):
    """Each qpos entry's name (a channel's name for the channels) and its range in the convention."""
    names = [""] * m.nq
    for j in range(m.njnt):
        names[m.jnt_qposadr[j]] = _name(mujoco, m, mujoco.mjtObj.mjOBJ_JOINT, j)
    for label, adr in zip(biped.channel_set.names, biped.channel_qpos, strict=True):
        names[adr] = label
    lower, upper = np.full(m.nq, -np.inf), np.full(m.nq, np.inf)
    for j in range(m.njnt):
        if m.jnt_limited[j]:
            adr = m.jnt_qposadr[j]
            a, b = (sign[adr] * (value - offset[adr]) for value in m.jnt_range[j])
            lower[adr], upper[adr] = min(a, b), max(a, b)
    return names, lower, upper
