"""The biped adapter: a compiled model with every name resolved to indices, and named accessors on arrays.

Angles are read in fsmtool's convention (q = sign * (q_model - offset)); torques are produced in N m in
that convention and turned into the model's control values (ctrl = torque * ctrl_per_torque).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.body.channels import PLANAR, ChannelSet


@dataclass(frozen=True)
class Biped:
    """A compiled biped model with every name resolved to an index into qpos, qvel, ctrl or sensordata."""

    model: object  # mujoco.MjModel
    name: str
    # C channels (7 planar, 15 in 3D: channel_set.names) of which L are leg channels (6 or 12)
    channel_qpos: np.ndarray  # (C,) qpos index of each channel (trunk channels: the root hinges)
    channel_dof: np.ndarray  # (C,) qvel index of each channel
    channel_sign: np.ndarray  # (C,) +1 or -1: convention angle = sign * (qpos - offset)
    channel_offset: np.ndarray  # (C,) [rad] the model's angle in the convention's zero pose
    leg_ctrl: np.ndarray  # (L,) actuator index driving each leg channel
    ctrl_low: np.ndarray  # (L,) [ctrl units] the actuators' control range
    ctrl_high: np.ndarray  # (L,)
    ctrl_per_torque: np.ndarray  # (L,) [1/(N m)] control value per convention torque (sign / (gear gain))
    torque_low: np.ndarray  # (L,) [N m] convention torque limits of the leg channels
    torque_high: np.ndarray  # (L,) [N m]
    root_x: int  # qpos index of the forward slide
    root_x_dof: int  # qvel index of the forward slide
    root_y: int  # qpos index of the lateral slide (-1 on a planar body)
    root_z: int  # qpos index of the vertical slide
    root_z0: float  # [m] its qpos0
    foot_contact: np.ndarray  # (2,) sensordata index: number of foot-ground contacts, left, right
    nonfoot_contact: np.ndarray  # (k,) sensordata index of the other bodies' ground contacts
    nonfoot_names: tuple[str, ...]  # (k,) those bodies' names
    com: int  # sensordata index of the centre of mass (x, y, z)
    com_vel: int  # sensordata index of the centre-of-mass velocity
    ankle_pos: np.ndarray  # (2,) sensordata index of each ankle position (x, y, z)
    timestep: float  # [s]
    hip_height: float  # [m] height of the pitch axis at qpos0 (the hips' height when they sit on it)
    leg_length: float  # [m] hips' midpoint above the ankles' at qpos0
    hip_lever: tuple[float, float]  # [m] (forward, up) from the pitch axis to the hips, torso upright
    foot_bodies: tuple[int, int]  # body ids of the feet
    part_bodies: dict  # body part (channels.BODY_PARTS) -> body id
    root_body: int  # body id the root joints move
    channel_set: ChannelSet = PLANAR
    # (2,) qvel index of the forward velocity of each foot's ground (a treadmill's belts), left, right;
    # None: the ground is still. The balance feedback's velocity is taken against the stance foot's ground.
    ground_dof: np.ndarray | None = None

    # Named accessors on batched arrays (n_sim, ...): the rest of the interpreter uses only these.
    def angles(self, qpos: np.ndarray) -> np.ndarray:
        """(n, C) [rad] channel angles in fsmtool's convention."""
        return self.channel_sign * (qpos[:, self.channel_qpos] - self.channel_offset)

    def velocities(self, qvel: np.ndarray) -> np.ndarray:
        return self.channel_sign * qvel[:, self.channel_dof]

    def torso_pitch(self, qpos_row: np.ndarray) -> float:
        """[rad] one simulation's torso pitch (< 0 leans forward)."""
        return float(self.channel_sign[0] * (qpos_row[self.channel_qpos[0]] - self.channel_offset[0]))

    def torso_roll(self, qpos_row: np.ndarray) -> float | None:
        """[rad] one simulation's torso roll about +x (> 0 leans right) on a 3D body; None on a planar one."""
        if not self.channel_set.spatial:
            return None
        c = self.channel_set.index("torso_roll")
        return float(self.channel_sign[c] * (qpos_row[self.channel_qpos[c]] - self.channel_offset[c]))

    def hip_z(self, qpos_row: np.ndarray) -> float:
        """[m] one simulation's hip height above z = 0."""
        pitch = self.torso_pitch(qpos_row)
        forward, up = self.hip_lever
        return float(qpos_row[self.root_z] - self.root_z0 + self.hip_height
                     + forward * np.sin(pitch) + up * np.cos(pitch))

    def torques(self, ctrl: np.ndarray) -> np.ndarray:
        """(n, L) [N m] convention torques of control values, after the actuators' clamp."""
        return np.clip(ctrl, self.ctrl_low, self.ctrl_high) / self.ctrl_per_torque

    def com_position(self, sensordata: np.ndarray) -> np.ndarray:
        return sensordata[:, self.com:self.com + 3]

    def com_velocity(self, sensordata: np.ndarray) -> np.ndarray:
        return sensordata[:, self.com_vel:self.com_vel + 3]

    def ankle_x(self, sensordata: np.ndarray) -> np.ndarray:
        return sensordata[:, self.ankle_pos]

    def ankle_z(self, sensordata: np.ndarray) -> np.ndarray:
        return sensordata[:, self.ankle_pos + 2]
