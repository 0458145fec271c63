"""Whether a compiled model is planar: its biped cannot move sideways (along y) at all."""

from __future__ import annotations

# A slide axis with less than this share along y (of a unit axis) is in the x-z plane: rounding only.
AXIS_TOLERANCE = 1e-9  # [-]


def is_planar(model) -> bool:
    """True unless a root joint (on a body of the world) is free or slides along y.

    Give the model as the body layer compiled it (``Body.model``): a scenario's world adds its balls on
    free joints of their own.
    """
    import mujoco

    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)  # world-frame joint axes at the model's reference pose
    for joint in range(model.njnt):
        if model.body_parentid[model.jnt_bodyid[joint]] != 0:
            continue  # not a root joint: it moves a body relative to another one
        kind = model.jnt_type[joint]
        if kind == mujoco.mjtJoint.mjJNT_FREE:
            return False
        if kind == mujoco.mjtJoint.mjJNT_SLIDE and abs(data.xaxis[joint][1]) > AXIS_TOLERANCE:
            return False
    return True
