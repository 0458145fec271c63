"""Where a body meets the ground: each geom's lowest points, and the start that sets the body on z = 0.

A stock humanoid's qpos0 hangs in the air (dm_control's humanoid 0.21 m up); a binding's `start:` puts it
on the ground, or at a height, and its held joints at their targets, before the first control step.
"""

from __future__ import annotations

import numpy as np

from fsmtool.body.joints import descends
from fsmtool.errors import ModelError
from fsmtool.findings import quote

_CIRCLE = 16  # points on a vertical cylinder's bottom disk
_ONE_DOF = (2, 3)  # mjtJoint: slide, hinge


def lowest_points(model, data, g: int) -> np.ndarray:
    """(k, 3) [m] the lowest points of one geom in the world frame (down is -z)."""
    import mujoco

    kind, size = int(model.geom_type[g]), model.geom_size[g]
    centre, rot = data.geom_xpos[g], data.geom_xmat[g].reshape(3, 3)
    down = np.array([0.0, 0.0, -1.0])
    types = mujoco.mjtGeom
    if kind == types.mjGEOM_SPHERE:
        return (centre + size[0] * down)[None]
    if kind == types.mjGEOM_CAPSULE:  # the segment's ends, each sphere's lowest point: a line or a point
        axis = rot[:, 2] * size[1]
        return np.array([centre - axis, centre + axis]) + size[0] * down
    if kind == types.mjGEOM_ELLIPSOID:  # the support point of an ellipsoid x' S^-2 x = 1 along -z
        local = rot.T @ down
        scaled = size**2 * local
        return (centre + rot @ (scaled / np.sqrt(local @ scaled)))[None]
    if kind == types.mjGEOM_CYLINDER:  # each end disk's lowest rim point (its whole rim when level)
        axis, radial = rot[:, 2], down - (down @ rot[:, 2]) * rot[:, 2]
        if np.linalg.norm(radial) < 1e-9:
            angles = np.linspace(0.0, 2 * np.pi, _CIRCLE, endpoint=False)
            rim = size[0] * (np.cos(angles)[:, None] * rot[:, 0] + np.sin(angles)[:, None] * rot[:, 1])
            return np.concatenate([centre + s * size[1] * axis + rim for s in (-1, 1)])
        radial = size[0] * radial / np.linalg.norm(radial)
        return np.array([centre + s * size[1] * axis + radial for s in (-1, 1)])
    if kind == types.mjGEOM_BOX:
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
        return centre + (signs * size) @ rot.T
    if kind == types.mjGEOM_MESH:  # MuJoCo collides a mesh by its convex hull, whose lowest points are
        mesh = int(model.geom_dataid[g])
        start, count = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
        return centre + model.mesh_vert[start:start + count].astype(float) @ rot.T
    name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or f"#{g}"
    raise ModelError(f"geom {name!r} is a plane, height field or SDF: it has no lowest point to stand on")


def lowest_height(model, data, bodies: set[int]) -> float:
    """[m] the lowest point of every geom of ``bodies`` that collides (contype or conaffinity set)."""
    geoms = [g for g in range(model.ngeom) if int(model.geom_bodyid[g]) in bodies
             and (model.geom_contype[g] or model.geom_conaffinity[g])]
    if not geoms:
        raise ModelError("start: on_ground: the biped has no geom that collides, nothing to stand on")
    return float(min(lowest_points(model, data, g)[:, 2].min() for g in geoms))


def start_problems(model, binding, biped_joints: list[int]) -> list[tuple[str, str]]:
    """The start pose's joints checked: each a hinge or slide of the biped (``biped_joints``: their ids)."""
    import mujoco

    out = []
    for k, (name, angle) in enumerate(binding.start.pose if binding.start is not None else ()):
        jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        where = f"/model/start/pose/{k}/joint"
        if jid < 0:
            from fsmtool.body.joints import closest, names_of

            names = names_of(model, mujoco.mjtObj.mjOBJ_JOINT, model.njnt)
            out.append((where, f"joint {quote(name)} not in model; {closest(name, names, 'joints')}"))
        elif jid not in biped_joints:
            out.append((where, f"start pose joint {quote(name)} is not a joint of the biped"))
        elif int(model.jnt_type[jid]) not in _ONE_DOF:
            out.append((where, f"start pose joint {quote(name)} is a free or ball joint; a pose sets hinges "
                        "and slides"))
        elif not np.isfinite(angle):
            out.append((where, f"start pose angle {angle} of joint {quote(name)} is not finite"))
    return out


def start_qpos(model, binding, root: dict, held) -> np.ndarray | None:
    """The state a run starts from: qpos0 with the held joints at their targets, the start pose's joints
    at their angles and the root moved by the binding's `start:` (its body's origin at `height`, or its
    lowest geom on z = 0); None: qpos0 itself.

    ``root`` is indices.root_indices' (the root body and its vertical slide or free joint's z), ``held``
    the Biped's Held.
    """
    import mujoco

    start = binding.start
    if start is None and not len(held.qpos):
        return None
    qpos = model.qpos0.copy()
    qpos[held.qpos] = held.target
    if start is None:
        return qpos
    for name, angle in start.pose:  # after the held targets: a stated start angle wins
        qpos[model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)]] = angle
    if start.height is None and not start.on_ground:
        return qpos
    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    mujoco.mj_kinematics(model, data)
    body = root["body"]
    if start.on_ground:
        bodies = {b for b in range(model.nbody) if descends(model, b, body)}
        lift = -lowest_height(model, data, bodies)
    else:
        lift = float(start.height) - float(data.xpos[body][2])
    qpos[root["z"]] += lift  # the vertical slide, or the free joint's z: the whole body moves up by lift
    if not np.isfinite(qpos).all():
        raise ModelError(f"start: the body {quote(model.body(body).name)} cannot be placed: not finite")
    return qpos
