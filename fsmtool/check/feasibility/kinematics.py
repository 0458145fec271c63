"""Symbolic casadi model of a planar biped read from the compiled MuJoCo model: kinematics and dynamics."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.errors import ModelError

SIDES = ("l", "r")
LEG_KINDS = ("hip", "knee", "ankle")
ROOT_JOINTS = ("root_x", "root_z", "root_pitch")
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


def _joint_index(mujoco, m, name: str) -> int:
    jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)
    if jid < 0:
        available = ", ".join(_name(mujoco, m, mujoco.mjtObj.mjOBJ_JOINT, j) for j in range(m.njnt))
        raise ModelError(f"joint {name!r} not in model; available: {available}")
    return jid


def _sole(mujoco, m, body: int) -> np.ndarray:
    """Corners of the box geoms of a foot body, in the body frame: the points that can touch the floor."""
    corners = []
    for g in range(m.ngeom):
        if m.geom_bodyid[g] != body:
            continue
        if int(m.geom_type[g]) != int(mujoco.mjtGeom.mjGEOM_BOX):
            raise ModelError(f"foot geom {_name(mujoco, m, mujoco.mjtObj.mjOBJ_GEOM, g)!r} is not a box")
        rot = _quat2mat(m.geom_quat[g])
        for sx in (-1, 1):
            for sz in (-1, 1):
                half = m.geom_size[g] * np.array([sx, 1.0, sz])
                corners.append(m.geom_pos[g] + rot @ half)
    if not corners:
        raise ModelError(f"foot body {_name(mujoco, m, mujoco.mjtObj.mjOBJ_BODY, body)!r} has no geom")
    return np.array(corners)


def _check_planar(mujoco, m) -> None:
    """The reduced (planted-foot) model relies on parallel hinge axes and unrotated body frames."""
    pitch_axis = m.jnt_axis[_joint_index(mujoco, m, "root_pitch")]
    for j in range(m.njnt):
        if int(m.jnt_type[j]) not in (_HINGE, _SLIDE):
            name = _name(mujoco, m, mujoco.mjtObj.mjOBJ_JOINT, j)
            raise ModelError(f"joint {name!r} is not a hinge or slide")
        if int(m.jnt_type[j]) == _HINGE and not np.allclose(m.jnt_axis[j], pitch_axis):
            raise ModelError(
                f"joint {_name(mujoco, m, mujoco.mjtObj.mjOBJ_JOINT, j)!r} axis {m.jnt_axis[j].tolist()} "
                f"is not the pitch axis {pitch_axis.tolist()}; feasibility needs a planar biped"
            )
    for b in range(1, m.nbody):
        if not np.allclose(m.body_quat[b], [1, 0, 0, 0]):
            raise ModelError(f"body {_name(mujoco, m, mujoco.mjtObj.mjOBJ_BODY, b)!r} frame is rotated")


def build_symbolic(m) -> SymbolicModel:
    """Forward kinematics, mass matrix and bias forces of MjModel ``m`` as casadi Functions."""
    import casadi as ca
    import mujoco

    _check_planar(mujoco, m)
    nq = m.nq
    if m.nv != nq:
        raise ModelError(f"model has nq={m.nq} but nv={m.nv}; only hinge and slide joints are supported")
    q = ca.SX.sym("q", nq)
    v = ca.SX.sym("v", nq)
    pos = [ca.SX.zeros(3)]
    rot = [ca.SX.eye(3)]
    axes: list[list] = [[]]  # per body: (dof, world axis) of the hinges between it and the world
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
                chain.append((m.jnt_dofadr[j], r @ m.jnt_axis[j]))
                r = r @ _rotation(ca, m.jnt_axis[j], angle)
                x = anchor - r @ m.jnt_pos[j]
            else:
                x = x + (r @ m.jnt_axis[j]) * angle
        pos.append(x)
        rot.append(r)
        axes.append(chain)

    mass = ca.SX.zeros(nq, nq)
    potential = 0
    com = ca.SX.zeros(3)
    pitch_axis = m.jnt_axis[_joint_index(mujoco, m, "root_pitch")]
    points, axis_inertia = [], []
    angle_map = np.zeros((m.nbody - 1, nq))
    for b in range(1, m.nbody):
        xi = pos[b] + rot[b] @ m.body_ipos[b]
        points.append(xi)
        # every hinge turns about the pitch axis (checked), so a body's pitch is the sum of its hinges
        for dof, _ in axes[b]:
            angle_map[b - 1, dof] = 1.0
        local = _quat2mat(m.body_iquat[b]) @ np.diag(m.body_inertia[b]) @ _quat2mat(m.body_iquat[b]).T
        axis_inertia.append(float(pitch_axis @ local @ pitch_axis))
        ri = rot[b] @ _quat2mat(m.body_iquat[b])
        jp = ca.jacobian(xi, q)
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
    bias = ca.jacobian(mv, q) @ v - 0.5 * ca.gradient(ca.dot(v, mv), q) + ca.gradient(potential, q)
    bias += ca.DM(m.dof_damping) * v

    names = [""] * nq
    for j in range(m.njnt):
        names[m.jnt_qposadr[j]] = _name(mujoco, m, mujoco.mjtObj.mjOBJ_JOINT, j)
    lower = np.full(nq, -np.inf)
    upper = np.full(nq, np.inf)
    for j in range(m.njnt):
        if m.jnt_limited[j]:
            lower[m.jnt_qposadr[j]], upper[m.jnt_qposadr[j]] = m.jnt_range[j]
    torque = np.full(nq, np.inf)
    for a in range(m.nu):
        if int(m.actuator_trntype[a]) != int(mujoco.mjtTrn.mjTRN_JOINT):
            continue
        adr = m.jnt_qposadr[m.actuator_trnid[a, 0]]
        gear = abs(m.actuator_gear[a, 0])
        if m.actuator_forcelimited[a]:
            limit = np.max(np.abs(m.actuator_forcerange[a]))
        elif m.actuator_ctrllimited[a]:
            limit = np.max(np.abs(m.actuator_ctrlrange[a])) * gear
        else:
            limit = np.inf
        torque[adr] = min(torque[adr], limit) if np.isfinite(torque[adr]) else limit

    legs = {}
    frames_out = []
    for side in SIDES:
        jids = [_joint_index(mujoco, m, f"{kind}_{side}") for kind in LEG_KINDS]
        foot = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"foot_{side}")
        if foot < 0:
            raise ModelError(f"body 'foot_{side}' not in model")
        legs[side] = Leg(
            side,
            tuple(int(m.jnt_qposadr[j]) for j in jids),
            tuple(f"{kind}_{side}" for kind in LEG_KINDS),
            int(foot),
            _sole(mujoco, m, foot),
        )
        frames_out += [pos[foot], rot[foot]]
    root = tuple(int(m.jnt_qposadr[_joint_index(mujoco, m, n)]) for n in ROOT_JOINTS)
    frames = ca.Function("frames", [q], frames_out + [com / total])
    return SymbolicModel(
        nq=nq,
        names=tuple(names),
        lower=lower,
        upper=upper,
        torque=torque,
        legs=legs,
        root=root,
        total_mass=total,
        frames=frames,
        mass_matrix=ca.Function("M", [q], [mass]),
        bias=ca.Function("h", [q, v], [bias]),
        bodies=ca.Function("bodies", [q], [ca.horzcat(*points)]),
        masses=np.array(m.body_mass[1:], dtype=float),
        axis_inertia=np.array(axis_inertia),
        angle_map=angle_map,
        qpos0=np.array(m.qpos0, dtype=float),
        armature=np.array(m.dof_armature, dtype=float),
        damping=np.array(m.dof_damping, dtype=float),
        gravity=np.array(m.opt.gravity, dtype=float),
    )
