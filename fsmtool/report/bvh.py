"""motion.bvh: the biped as a BVH joint-angle skeleton, its hierarchy the model's body tree.

The root carries its world position and orientation (Z, Y, X Euler angles); every other body is a joint
where its hinges turn, at its offset from its parent's, with one rotation channel per hinge in the order
MuJoCo composes them, so a channel's value is the hinge's angle (its sign flipped for an axis along -x,
-y or -z). Lengths are
metres and the axes MuJoCo's (z up, x forward), as in the model.
"""

from __future__ import annotations

import numpy as np

from fsmtool.errors import ModelError
from fsmtool.findings import quote
from fsmtool.report.motion import Motion

AXES = "XYZ"


def token(name: str) -> str:
    """A model's name (the author's) as one token of a BVH or .mot file: letters, digits, '_', '-', '.';
    anything else (a space, a tab, a brace, a line break) becomes '_'."""
    return "".join(c if c.isascii() and (c.isalnum() or c in "_-.") else "_" for c in name)


def _name(model, body: int) -> str:
    return token(model.body(body).name or f"body{body}")


def channel(model, joint: int) -> tuple[str, float]:
    """(channel, sign) of hinge ``joint`` of a non-root body; ModelError for what BVH cannot say."""
    import mujoco

    name = quote(model.joint(joint).name or f"joint {joint}")
    if model.jnt_type[joint] != mujoco.mjtJoint.mjJNT_HINGE:
        raise ModelError(f"export bvh: joint {name} is a {mujoco.mjtJoint(model.jnt_type[joint]).name} joint "
                         "below the root; a BVH joint below the root only rotates (a hinge)")
    axis = np.asarray(model.jnt_axis[joint], float)
    k = int(np.argmax(np.abs(axis)))
    if not np.isclose(abs(axis[k]), 1.0):
        raise ModelError(f"export bvh: joint {name} turns about {_triple(axis)} in its body; a BVH channel "
                         "turns about x (1, 0, 0), y (0, 1, 0) or z (0, 0, 1)")
    return f"{AXES[k]}rotation", float(np.sign(axis[k]))


def anchor(model, body: int, joints: list[int]) -> np.ndarray:
    """[m] where ``body``'s hinges turn, in its frame: the BVH joint stands there (a MuJoCo joint may sit
    away from its body's origin, as dm_control's and gymnasium's do); ModelError when they differ."""
    points = {tuple(float(v) for v in model.jnt_pos[j]) for j in joints} or {(0.0, 0.0, 0.0)}
    if len(points) > 1:
        raise ModelError(f"export bvh: body {quote(model.body(body).name)}'s joints turn about different "
                         f"points {', '.join(map(_triple, sorted(points)))}; a BVH joint turns about one")
    return np.array(points.pop())


def _triple(values) -> str:
    return "(" + ", ".join(f"{float(v):.4g}" for v in values) + ")"


def zyx_degrees(quats: np.ndarray) -> np.ndarray:
    """(F, 3) [deg] the Z, Y, X Euler angles (intrinsic: R = Rz Ry Rx) of (F, 4) quaternions (w, x, y, z),
    unwrapped over the frames so that a turn past 180 deg does not jump."""
    w, x, y, z = quats.T
    r00, r10 = 1 - 2 * (y * y + z * z), 2 * (x * y + w * z)
    r20, r21, r22 = 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)
    angles = np.stack([np.arctan2(r10, r00), np.arcsin(np.clip(-r20, -1.0, 1.0)), np.arctan2(r21, r22)],
                      axis=1)
    return np.degrees(np.unwrap(angles, axis=0))


def _check_rest(model, bodies) -> None:
    """A BVH skeleton's rest pose is offsets only: every body below the root must sit unrotated."""
    for body in bodies[1:]:
        quat = np.asarray(model.body_quat[body], float)
        if not np.allclose(quat, (1.0, 0.0, 0.0, 0.0)):
            raise ModelError(f"export bvh: body {quote(model.body(body).name)} is rotated "
                             f"{_triple(quat)} in its parent; a BVH joint's rest pose is unrotated "
                             "(1, 0, 0, 0)")


def bvh_text(motion: Motion) -> str:
    """The BVH file of ``motion``: HIERARCHY (the body tree, channels per joint), then MOTION."""
    model, bodies = motion.model, motion.bodies
    _check_rest(model, bodies)
    children = {b: [c for c in bodies if int(model.body_parentid[c]) == b] for b in bodies}
    columns, lines = [motion.xpos[:, 0, :], zyx_degrees(motion.xquat[:, 0, :])], ["HIERARCHY"]

    def joint(body: int, depth: int) -> None:
        pad = "  " * depth
        if body == bodies[0]:
            lines.extend([f"ROOT {_name(model, body)}", "{", "  OFFSET 0.000000 0.000000 0.000000",
                          "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation"])
        else:  # from the parent's joint to this body's: its place in the parent, plus where its joint is
            parent = int(model.body_parentid[body])
            base = anchor(model, parent, motion.joints(parent)) if parent != bodies[0] else np.zeros(3)
            offset = model.body_pos[body] + anchor(model, body, motion.joints(body)) - base
            offset = " ".join(f"{v:.6f}" for v in offset)
            names = []
            for j in motion.joints(body):
                name, sign = channel(model, j)
                names.append(name)
                columns.append(sign * np.degrees(motion.angle(j))[:, None])
            lines.extend([f"{pad}JOINT {_name(model, body)}", f"{pad}{{", f"{pad}  OFFSET {offset}",
                          f"{pad}  CHANNELS {len(names)}" + "".join(f" {n}" for n in names)])
        for child in children[body]:
            joint(child, depth + 1)
        if not children[body]:  # a leaf ends in a site, as BVH readers expect
            lines.extend([f"{pad}  End Site", f"{pad}  {{", f"{pad}    OFFSET 0.000000 0.000000 0.000000",
                          f"{pad}  }}"])
        lines.append(f"{pad}}}")

    joint(bodies[0], 0)
    values = np.concatenate(columns, axis=1)
    lines += ["MOTION", f"Frames: {motion.time.size}", f"Frame Time: {motion.frame_time:.6f}"]
    lines += [" ".join(f"{v:.6f}" for v in row) for row in values]
    return "\n".join(lines) + "\n"
