"""The biped adapter: a compiled model with every name resolved to indices, and named accessors on arrays.

Angles are read in fsmtool's convention (q = sign * (q_model - offset)); torques are produced in N m in
that convention and turned into the model's control values (ctrl = torque * ctrl_per_torque).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.body import free
from fsmtool.body.channels import PLANAR, ChannelSet


@dataclass(frozen=True)
class Held:
    """The joints a binding holds at fixed angles (model's own angles), each by a PD servo on its motor."""

    qpos: np.ndarray  # (H,) qpos index of each held joint
    dof: np.ndarray  # (H,) its qvel index
    target: np.ndarray  # (H,) [rad] (a slide's [m]) the model's angle it is held at
    kp: np.ndarray  # (H,) [N m/rad]
    kd: np.ndarray  # (H,) [N m s/rad]
    ctrl: np.ndarray  # (H,) its motor
    ctrl_low: np.ndarray  # (H,) [ctrl units]
    ctrl_high: np.ndarray  # (H,)
    ctrl_per_torque: np.ndarray  # (H,) [1/(N m)] control value per model torque (1 / (gear gain))


NO_HELD = Held(*(np.zeros(0, int) for _ in range(2)), *(np.zeros(0) for _ in range(3)), np.zeros(0, int),
               *(np.zeros(0) for _ in range(3)))


@dataclass(frozen=True)
class Biped:
    """A compiled biped model with every name resolved to an index into qpos, qvel, ctrl or sensordata."""

    model: object  # mujoco.MjModel
    name: str
    # C channels (7 planar, 15 in 3D: channel_set.names) of which L are leg channels (6 or 12)
    # (C,) qpos and qvel index of each channel (trunk channels: the root hinges; -1 for a free root's)
    channel_qpos: np.ndarray
    channel_dof: np.ndarray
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
    # (C,) observation-row column of each channel's angle and rate: qpos and nq + qvel indices, but a free
    # root's trunk channels read the columns its angles are derived into (free.py); None: from the above
    angle_col: np.ndarray | None = None
    rate_col: np.ndarray | None = None
    # a free root: (its quaternion's qpos index, its angular velocity's qvel index, the first derived column)
    free_root: tuple[int, int, int] | None = None
    # its rest orientation (w, x, y, z): its qpos0, the binding's turn included; the trunk angles are read
    # from it (free.relative)
    free_rest: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)
    held: Held = NO_HELD
    start_qpos: np.ndarray | None = None  # (nq,) the state a run starts from (body/ground.py); None: qpos0

    def __post_init__(self) -> None:
        if self.angle_col is None:  # the six-joint or planar root: every channel is a joint
            object.__setattr__(self, "angle_col", np.asarray(self.channel_qpos))
            object.__setattr__(self, "rate_col", int(self.model.nq) + np.asarray(self.channel_dof))

    @property
    def drive_ctrl(self) -> np.ndarray:
        """(L + H,) the actuators the step writes: the leg channels', then the held joints'."""
        return np.concatenate([self.leg_ctrl, self.held.ctrl])

    @property
    def drive_low(self) -> np.ndarray:
        return np.concatenate([self.ctrl_low, self.held.ctrl_low])

    @property
    def drive_high(self) -> np.ndarray:
        return np.concatenate([self.ctrl_high, self.held.ctrl_high])

    # Named accessors on batched arrays (n_sim, ...): the rest of the interpreter uses only these.
    def angles(self, obs: np.ndarray) -> np.ndarray:
        """(n, C) [rad] channel angles in fsmtool's convention, of observation rows (fsmtool.sim.feedback)."""
        return self.channel_sign * (obs[:, self.angle_col] - self.channel_offset)

    def velocities(self, obs: np.ndarray) -> np.ndarray:
        """(n, C) [rad/s] channel rates in fsmtool's convention, of observation rows."""
        return self.channel_sign * obs[:, self.rate_col]

    def torso_pitch(self, row: np.ndarray) -> float:
        """[rad] one simulation's torso pitch (< 0 leans forward), of its observation row."""
        return float(self.channel_sign[0] * (row[self.angle_col[0]] - self.channel_offset[0]))

    def torso_roll(self, row: np.ndarray) -> float | None:
        """[rad] one simulation's torso roll about +x (> 0 leans right) on a 3D body; None on a planar one."""
        if not self.channel_set.spatial:
            return None
        c = self.channel_set.index("torso_roll")
        return float(self.channel_sign[c] * (row[self.angle_col[c]] - self.channel_offset[c]))

    def hip_z(self, qpos_row: np.ndarray) -> float:
        """[m] one simulation's hip height above z = 0."""
        pitch = self.torso_pitch(qpos_row)
        forward, up = self.hip_lever
        return float(qpos_row[self.root_z] - self.root_z0 + self.hip_height
                     + forward * np.sin(pitch) + up * np.cos(pitch))

    def pose_angles(self, qpos: np.ndarray) -> np.ndarray:
        """(n, C) [rad] the channel angles of states ``qpos`` (n, nq), a free root's trunk from its
        quaternion: what the observation rows of those states would read."""
        joints = self.channel_qpos >= 0
        out = np.zeros((len(qpos), len(self.channel_qpos)))
        out[:, joints] = self.channel_sign[joints] * (qpos[:, self.channel_qpos[joints]]
                                                      - self.channel_offset[joints])
        if self.free_root is not None:
            quat = self.free_root[0]
            angles = free.euler(free.relative(qpos[:, quat:quat + 4], np.asarray(self.free_rest)))
            for name, k in free.TRUNK_COLUMN.items():
                out[:, self.channel_set.index(name)] = angles[:, k]
        return out

    def set_pose(self, qpos: np.ndarray, pose: dict) -> None:
        """Write channel angles ``pose`` (name -> [rad], a number or (n,)) into states ``qpos`` (n, nq) in
        place; a free root's trunk angles (those not given kept) become its quaternion."""
        trunk = {}
        for name, value in pose.items():
            c = self.channel_set.index(name)
            if self.channel_qpos[c] >= 0:
                qpos[:, self.channel_qpos[c]] = self.channel_offset[c] + self.channel_sign[c] * value
            else:
                trunk[name] = value
        if trunk:
            quat, rest = self.free_root[0], np.asarray(self.free_rest)
            angles = free.euler(free.relative(qpos[:, quat:quat + 4], rest))
            for name, value in trunk.items():
                angles[:, free.TRUNK_COLUMN[name]] = value
            qpos[:, quat:quat + 4] = free.compose(free.quaternion(*angles.T), rest)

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
