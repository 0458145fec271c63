"""The rigid-body dynamics of any MJCF as casadi functions of MuJoCo's own qpos and qvel (adam-robotics).

adam's algorithms (CRBA, RNEA, forward kinematics, centre of mass) run on a tree built from the compiled
``mujoco.MjModel`` in rigid_tree.py, one link per joint at its anchor, so the tree is MuJoCo's exactly
(adam 0.5.0's own MuJoCo reader gets bodies with several joints or anchored joints wrong). Hinge and
slide joints; a free root joint is adam's floating base (its qvel mapped to adam's mixed base velocity).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.check.feasibility.rigid_tree import BALL, FREE, tree_factory
from fsmtool.errors import ModelError


@dataclass(frozen=True)
class Rigid:
    """casadi Functions of (qpos) or (qpos, qvel), MuJoCo's coordinates, and what they were built from."""

    nq: int
    nv: int
    mass_matrix: object  # Function q -> M (nv x nv), armature included [kg m^2, kg]
    bias: object  # Function (q, v) -> Coriolis, centrifugal and gravity forces (MuJoCo's qfrc_bias) [N m, N]
    bodies: tuple[int, ...]  # the bodies whose frames positions and rotations give, in this order
    positions: object  # Function q -> (3, len(bodies)): those bodies' frame origins in the world [m]
    rotations: object  # Function q -> (3, 3 len(bodies)): their frame rotations, side by side
    com: object  # Function q -> (3,) centre of mass of the whole model [m]
    total_mass: float  # [kg]


_READER = "adam.model.mj_factory.mujoco_model"


def _import_adam() -> None:
    """Import adam's algorithms, but not adam's own MuJoCo reader (unused here): it imports scipy.spatial,
    0.3 to 0.7 s that would double a planar validate. A later import of the reader gets the real one."""
    import sys
    import types

    if "adam.model" in sys.modules or _READER in sys.modules:
        return
    stub = types.ModuleType(_READER)
    stub.MujocoModelFactory = None  # what adam.model's __init__ takes from it
    sys.modules[_READER] = stub
    try:
        import adam.casadi.casadi_like  # noqa: F401
        import adam.core  # noqa: F401
        import adam.model
    finally:
        del sys.modules[_READER]
    package = sys.modules.get("adam.model.mj_factory")  # not imported when its module was found stubbed
    if getattr(package, "mujoco_model", None) is stub:
        del package.mujoco_model
    del adam.model.MujocoModelFactory

    def late(name: str):  # PEP 562: adam.model.MujocoModelFactory, should anyone ask, is the real one
        if name == "MujocoModelFactory":
            from adam.model.mj_factory.mujoco_model import MujocoModelFactory

            return MujocoModelFactory
        raise AttributeError(f"module 'adam.model' has no attribute {name!r}")

    adam.model.__getattr__ = late


def _check_joints(mujoco, model) -> None:
    for j in range(model.njnt):
        kind = int(model.jnt_type[j])
        root = int(model.body_parentid[model.jnt_bodyid[j]]) == 0
        if kind == BALL or (kind == FREE and not root):
            name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j) or f"#{j}"
            what = "a ball joint" if kind == BALL else "a free joint below the root"
            raise ModelError(f"joint {name!r} is {what}; the feasibility model takes hinges, slides and "
                             "one free root joint")


def build_rigid(model, bodies: tuple[int, ...] | None = None) -> Rigid:
    """The casadi dynamics of MjModel ``model`` in its own coordinates (qpos, qvel), by adam's algorithms,
    with the frames of ``bodies`` (default: every body but the world; each costs a kinematic chain)."""
    import casadi as ca
    import mujoco

    _import_adam()
    from adam.casadi.casadi_like import SpatialMath
    from adam.core import RBDAlgorithms
    from adam.model import Model

    _check_joints(mujoco, model)
    math = SpatialMath()
    factory, names, anchors, free_root = tree_factory(model, math)
    order = [j for j in range(model.njnt) if int(model.jnt_type[j]) != FREE]
    rbd = RBDAlgorithms(model=Model.build(factory=factory, joints_name_list=[f"joint{j}" for j in order]),
                        math=math)
    q, v = ca.SX.sym("q", model.nq), ca.SX.sym("v", model.nv)
    s = ca.vertcat(*[q[model.jnt_qposadr[j]] - model.qpos0[model.jnt_qposadr[j]] for j in order])
    # adam's generalised velocity (base twist in the mixed representation, joint rates) is T v
    n = len(order)
    t = ca.SX.zeros(6 + n, model.nv)
    for k, j in enumerate(order):
        t[6 + k, model.jnt_dofadr[j]] = 1
    if free_root:
        free = next(j for j in range(model.njnt) if int(model.jnt_type[j]) == FREE)
        a, d = int(model.jnt_qposadr[free]), int(model.jnt_dofadr[free])
        quat = q[a + 3:a + 7] / ca.norm_2(q[a + 3:a + 7])  # MuJoCo normalises it too
        rot = _symbolic_matrix(ca, quat)
        base = ca.vertcat(ca.horzcat(rot, q[a:a + 3]), ca.DM([[0, 0, 0, 1]]))
        t[0:3, d:d + 3] = ca.SX.eye(3)  # MuJoCo's linear velocity is the world one already
        t[3:6, d + 3:d + 6] = rot  # its angular velocity is in the body frame, adam's mixed one the world's
    else:
        base = ca.SX.eye(4)  # the world link is adam's base, fixed
    nu = t @ v
    mass, _ = rbd.crba(base, s)
    gravity = np.concatenate([model.opt.gravity, np.zeros(3)])
    h = rbd.rnea(base, s, nu[:6], nu[6:], gravity).array
    # d(T)/dt v vanishes: T is constant but for R, and d(R w_body)/dt at fixed w_body is R (w x w) = 0
    full_mass = t.T @ mass.array @ t + ca.diag(ca.DM(model.dof_armature))
    bodies = tuple(range(1, model.nbody)) if bodies is None else tuple(int(b) for b in bodies)
    links, com = _link_frames(rbd, base, s)
    frames = [links[names[b]] for b in bodies]
    # a link's frame sits at its last joint's anchor; the body's frame is that far back
    positions = [f[:3, 3] - f[:3, :3] @ ca.DM(anchors[b]) for b, f in zip(bodies, frames, strict=True)]
    return Rigid(
        nq=model.nq, nv=model.nv,
        mass_matrix=ca.Function("M", [q], [full_mass], {"cse": True}),
        bias=ca.Function("h", [q, v], [t.T @ h], {"cse": True}),
        bodies=bodies,
        positions=ca.Function("positions", [q], [ca.horzcat(*positions)], {"cse": True}),
        rotations=ca.Function("rotations", [q], [ca.horzcat(*[f[:3, :3] for f in frames])], {"cse": True}),
        com=ca.Function("com", [q], [com], {"cse": True}),
        total_mass=float(np.sum(model.body_mass[1:])),
    )


def _link_frames(rbd, base, s):
    """Every link's world frame in one pass down adam's tree (its joints' own transforms), and the centre
    of mass; adam's forward_kinematics and CoM_position walk from the root once per link."""
    base, s = rbd._convert_to_arraylike(base, s)
    frames, weighted, total = {}, 0, 0.0
    for node in rbd.model.tree:
        joint = node.parent_arc
        if joint is None:
            frames[node.name] = base
        else:
            angle = s[..., joint.idx] if joint.idx is not None else rbd.math.zeros_like(s[..., 0])
            frames[node.name] = frames[node.parent.name] @ joint.homogeneous(q=angle)
        mass = float(node.link.inertial.mass.array)
        if mass > 0:
            centre = (frames[node.name] @ node.link.homogeneous()).array[:3, 3]
            weighted, total = weighted + mass * centre, total + mass
    return {name: frame.array for name, frame in frames.items()}, weighted / total


def _symbolic_matrix(ca, quat):
    w, x, y, z = (quat[i] for i in range(4))
    return ca.vertcat(
        ca.horzcat(1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)),
        ca.horzcat(2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)),
        ca.horzcat(2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)))
