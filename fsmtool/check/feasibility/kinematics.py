"""Symbolic casadi model of a planar biped read from the compiled MuJoCo model: kinematics and dynamics."""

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
    bodies: object  # Function q -> centre of mass of every body but the world, (3, nbody - 1) [m]
    masses: np.ndarray  # [kg] per body but the world
    axis_inertia: np.ndarray  # [kg m^2] inertia of each body about the common hinge axis
    angle_map: np.ndarray  # (nbody - 1, nq): a body's pitch is angle_map @ (q - qpos0) [rad]
    qpos0: np.ndarray
    armature: np.ndarray  # [kg m^2] rotor inertia per dof
    damping: np.ndarray  # [N m s/rad] passive damping per dof
    gravity: np.ndarray  # [m/s^2]


def _quat2mat(quat: np.ndarray) -> np.ndarray:
    w, x, y, z = quat / np.linalg.norm(quat)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def _rotation(ca, axis: np.ndarray, angle):
    """Rodrigues' rotation about a fixed unit axis by a symbolic angle."""
    axis = axis / np.linalg.norm(axis)
    k = ca.DM([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return ca.DM.eye(3) + ca.sin(angle) * k + (1 - ca.cos(angle)) * (k @ k)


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


def _chain(ca, m, q, sign: np.ndarray):
    """World position and rotation of every body (symbolic in q) and the hinges above each one."""
    pos = [ca.SX.zeros(3)]
    rot = [ca.SX.eye(3)]
    axes: list[list] = [[]]  # per body: (dof, world axis in the convention) of the hinges above it
    for b in range(1, m.nbody):
        p = m.body_parentid[b]
        x = pos[p] + rot[p] @ m.body_pos[b]
        r = rot[p] @ _quat2mat(m.body_quat[b])
        chain = list(axes[p])
        for j in np.flatnonzero(m.jnt_bodyid == b):
            adr = m.jnt_qposadr[j]
            angle = q[adr] - m.qpos0[adr]  # MuJoCo measures joints from qpos0
            if int(m.jnt_type[j]) == _HINGE:
                anchor = x + r @ m.jnt_pos[j]
                chain.append((m.jnt_dofadr[j], r @ m.jnt_axis[j] * sign[adr]))
                r = r @ _rotation(ca, m.jnt_axis[j], angle)
                x = anchor - r @ m.jnt_pos[j]
            else:
                x = x + (r @ m.jnt_axis[j]) * angle
        pos.append(x)
        rot.append(r)
        axes.append(chain)
    return pos, rot, axes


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

    _check_planar(mujoco, m, int(m.dof_jntid[biped.channel_dof[0]]))
    nq = m.nq
    if m.nv != nq:
        raise ModelError(f"model has nq={m.nq} but nv={m.nv}; only hinge and slide joints are supported")
    sign, offset = _convention(biped, nq)
    c = ca.SX.sym("q", nq)
    v = ca.SX.sym("v", nq)
    # biped2d's channels are the convention already: its expressions stay exactly as they were
    q = c if (sign == 1).all() and not offset.any() else ca.DM(offset) + ca.DM(sign) * c
    pos, rot, axes = _chain(ca, m, q, sign)
    mass = ca.SX.zeros(nq, nq)
    potential = 0
    com = ca.SX.zeros(3)
    pitch_axis = m.jnt_axis[int(m.dof_jntid[biped.channel_dof[0]])]
    points, axis_inertia = [], []
    angle_map = np.zeros((m.nbody - 1, nq))
    for b in range(1, m.nbody):
        xi = pos[b] + rot[b] @ m.body_ipos[b]
        points.append(xi)
        # every hinge turns about the pitch axis (checked; signed alike), so a body's pitch is their sum
        for dof, _ in axes[b]:
            angle_map[b - 1, dof] = 1.0
        local = _quat2mat(m.body_iquat[b]) @ np.diag(m.body_inertia[b]) @ _quat2mat(m.body_iquat[b]).T
        axis_inertia.append(float(pitch_axis @ local @ pitch_axis))
        ri = rot[b] @ _quat2mat(m.body_iquat[b])
        jp = ca.jacobian(xi, c)
        jr = ca.SX.zeros(3, nq)
        for dof, axis in axes[b]:
            jr[:, dof] = axis
        inertia = ri @ ca.diag(m.body_inertia[b]) @ ri.T
        mass += m.body_mass[b] * (jp.T @ jp) + jr.T @ inertia @ jr
        potential -= m.body_mass[b] * ca.dot(ca.DM(m.opt.gravity), xi)
        com += m.body_mass[b] * xi
    mass += ca.diag(ca.DM(m.dof_armature))
    total = float(np.sum(m.body_mass[1:]))
    # Lagrange: M a + (dM/dt) v - 1/2 d(v'Mv)/dq + dV/dq; MuJoCo's passive damping is added as a load.
    mv = mass @ v
    bias = ca.jacobian(mv, c) @ v - 0.5 * ca.gradient(ca.dot(v, mv), c) + ca.gradient(potential, c)
    bias += ca.DM(m.dof_damping) * v
    names, lower, upper = _names_and_ranges(mujoco, m, biped, sign, offset)
    legs, frames_out = {}, []
    for k, side in enumerate(SIDES):
        joints = tuple(int(biped.channel_qpos[1 + 2 * kind + k]) for kind in range(3))
        foot = int(biped.foot_bodies[k])
        legs[side] = Leg(side, joints, tuple(names[i] for i in joints), foot, _sole(mujoco, m, foot))
        frames_out += [pos[foot], rot[foot]]
    return SymbolicModel(
        nq=nq, names=tuple(names), lower=lower, upper=upper, torque=_torque_limits(mujoco, m), legs=legs,
        root=(int(biped.root_x), int(biped.root_z), int(biped.channel_qpos[0])), total_mass=total,
        frames=ca.Function("frames", [c], frames_out + [com / total]),
        mass_matrix=ca.Function("M", [c], [mass]),
        bias=ca.Function("h", [c, v], [bias]),
        bodies=ca.Function("bodies", [c], [ca.horzcat(*points)]),
        masses=np.array(m.body_mass[1:], dtype=float),
        axis_inertia=np.array(axis_inertia),
        angle_map=angle_map,
        qpos0=np.array(m.qpos0, dtype=float),
        armature=np.array(m.dof_armature, dtype=float),
        damping=np.array(m.dof_damping, dtype=float),
        gravity=np.array(m.opt.gravity, dtype=float),
    )


def _names_and_ranges(mujoco, m, biped, sign: np.ndarray, offset: np.ndarray):
    """Each qpos entry's name (a channel's name for the channels) and its range in the convention."""
    from fsmtool.body.channels import channel_labels

    names = [""] * m.nq
    for j in range(m.njnt):
        names[m.jnt_qposadr[j]] = _name(mujoco, m, mujoco.mjtObj.mjOBJ_JOINT, j)
    for label, adr in zip(channel_labels(), biped.channel_qpos, strict=True):
        names[adr] = label
    lower, upper = np.full(m.nq, -np.inf), np.full(m.nq, np.inf)
    for j in range(m.njnt):
        if m.jnt_limited[j]:
            adr = m.jnt_qposadr[j]
            a, b = (sign[adr] * (value - offset[adr]) for value in m.jnt_range[j])
            lower[adr], upper[adr] = min(a, b), max(a, b)
    return names, lower, upper
