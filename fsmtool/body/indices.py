"""Indices a Biped reads beyond its channels: the root's (six joints or a free joint) and the held joints'."""

from __future__ import annotations

import numpy as np

from fsmtool.body import free
from fsmtool.body.biped import NO_HELD, Held
from fsmtool.body.joints import leg_actuators
from fsmtool.spec.model import ModelBinding


def root_indices(model, binding: ModelBinding, ids: list[int], channels) -> dict:
    """The root's qpos and qvel indices and body; for a free root also the observation columns its trunk
    channels read (fsmtool.body.free, after the row's blend column: fsmtool.sim.feedback.Layout)."""
    import mujoco

    if binding.free_root is None:
        x_joint, z_joint, pitch = (mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, r.joint)
                                   for r in binding.root)
        y_joint = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, binding.spatial_root[0].joint) \
            if binding.spatial else -1
        return {"x": int(model.jnt_qposadr[x_joint]), "x_dof": int(model.jnt_dofadr[x_joint]),
                "y": int(model.jnt_qposadr[y_joint]) if y_joint >= 0 else -1,
                "z": int(model.jnt_qposadr[z_joint]), "body": int(model.jnt_bodyid[pitch]), "pitch": pitch}
    jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, binding.free_root)
    qpos, dof = int(model.jnt_qposadr[jid]), int(model.jnt_dofadr[jid])
    column = int(model.nq + model.nv + model.nsensordata + 2)  # after the row's 1 and blend
    angle_col, rate_col = np.zeros(len(ids), int), np.zeros(len(ids), int)
    for c, j in enumerate(ids):
        if j >= 0:
            angle_col[c], rate_col[c] = model.jnt_qposadr[j], model.nq + model.jnt_dofadr[j]
        else:
            angle_col[c] = column + free.TRUNK_COLUMN[channels.names[c]]
            rate_col[c] = angle_col[c] + 3
    rest = model.qpos0[qpos + 3:qpos + 7] / np.linalg.norm(model.qpos0[qpos + 3:qpos + 7])
    return {"x": qpos, "x_dof": dof, "y": qpos + 1, "z": qpos + 2, "body": int(model.jnt_bodyid[jid]),
            "pitch": -1, "angle_col": angle_col, "rate_col": rate_col, "free": (qpos + 3, dof + 3, column),
            "rest": tuple(float(v) for v in rest)}


def held_joints(model, binding: ModelBinding) -> Held:
    """The held joints' indices, targets, gains and motors (checked by binding_problems before)."""
    import mujoco

    if not binding.held:
        return NO_HELD
    ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, h.joint) for h in binding.held]
    ctrl = np.array([leg_actuators(model, j)[0] for j in ids])
    low, high = ctrl_range(model, ctrl)
    as_array = lambda field: np.array([getattr(h, field) for h in binding.held], float)  # noqa: E731
    per_torque = 1.0 / (model.actuator_gear[ctrl, 0] * model.actuator_gainprm[ctrl, 0])  # model's sign
    return Held(qpos=np.array([model.jnt_qposadr[j] for j in ids]),
                dof=np.array([model.jnt_dofadr[j] for j in ids]),
                target=as_array("target"), kp=as_array("kp"), kd=as_array("kd"), ctrl=ctrl, ctrl_low=low,
                ctrl_high=high, ctrl_per_torque=per_torque)


def ctrl_range(model, actuators: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """[ctrl units] each actuator's control range, narrowed by its force range where that is limited."""
    low = np.where(model.actuator_ctrllimited[actuators], model.actuator_ctrlrange[actuators, 0], -np.inf)
    high = np.where(model.actuator_ctrllimited[actuators], model.actuator_ctrlrange[actuators, 1], np.inf)
    gain = model.actuator_gainprm[actuators, 0]
    limited = model.actuator_forcelimited[actuators].astype(bool)
    force = model.actuator_forcerange[actuators] / gain[:, None]
    f_low, f_high = np.minimum(force[:, 0], force[:, 1]), np.maximum(force[:, 0], force[:, 1])
    return np.where(limited, np.maximum(low, f_low), low), np.where(limited, np.minimum(high, f_high), high)
