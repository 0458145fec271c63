"""The biped adapter: resolves names once to index arrays, then reads named quantities from plain arrays."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path

import numpy as np

from fsmtool.errors import ModelError

# Control channels, in this order everywhere in the interpreter: the torso is a virtual channel (its
# torque is produced through the hips), the six others are the leg hinges.
CHANNELS = ("torso", "hip_l", "hip_r", "knee_l", "knee_r", "ankle_l", "ankle_r")
LEG_JOINTS = CHANNELS[1:]
SIDES = ("l", "r")  # index 0 is the left leg
NONFOOT_CONTACT_SENSORS = ("contact_torso", "contact_thigh_l", "contact_thigh_r",
                           "contact_shank_l", "contact_shank_r")


def bundled_model_path(name: str) -> Path:
    """Path of a bundled MJCF model by name; ModelError naming the available ones otherwise."""
    folder = resources.files("fsmtool") / "models"
    available = sorted(p.name[:-4] for p in folder.iterdir() if p.name.endswith(".xml"))
    if name not in available:
        raise ModelError(f"model {name!r} is not bundled; available: {', '.join(available)}")
    return Path(str(folder / f"{name}.xml"))


@dataclass(frozen=True)
class Biped:
    """A compiled biped model with every name resolved to an index into qpos, qvel, ctrl or sensordata."""

    model: object  # mujoco.MjModel
    name: str
    channel_qpos: np.ndarray  # (7,) qpos index of each channel (torso: root pitch)
    channel_dof: np.ndarray  # (7,) qvel index of each channel
    leg_ctrl: np.ndarray  # (6,) actuator index driving each leg channel
    ctrl_low: np.ndarray  # (6,) [N m] lower actuator limit per leg channel
    ctrl_high: np.ndarray  # (6,) [N m]
    root_x: int  # qpos index of the forward slide
    root_z: int
    foot_contact: np.ndarray  # (2,) sensordata index: number of foot-ground contacts, left, right
    nonfoot_contact: np.ndarray  # (5,) sensordata index of the other bodies' ground contacts
    com: int  # sensordata index of the centre of mass (x, y, z)
    com_vel: int  # sensordata index of the centre-of-mass velocity
    ankle_pos: np.ndarray  # (2,) sensordata index of each ankle position (x, y, z)
    timestep: float  # [s]
    hip_height: float  # [m] hip above the soles in the zero pose

    # Named accessors on batched arrays (n_sim, ...): the rest of the interpreter uses only these.
    def angles(self, qpos: np.ndarray) -> np.ndarray:
        return qpos[:, self.channel_qpos]

    def velocities(self, qvel: np.ndarray) -> np.ndarray:
        return qvel[:, self.channel_dof]

    def com_position(self, sensordata: np.ndarray) -> np.ndarray:
        return sensordata[:, self.com:self.com + 3]

    def com_velocity(self, sensordata: np.ndarray) -> np.ndarray:
        return sensordata[:, self.com_vel:self.com_vel + 3]

    def ankle_x(self, sensordata: np.ndarray) -> np.ndarray:
        return sensordata[:, self.ankle_pos]

    def ankle_z(self, sensordata: np.ndarray) -> np.ndarray:
        return sensordata[:, self.ankle_pos + 2]


def bind_biped(model, name: str = "biped") -> Biped:
    """Resolve every name fsmtool needs in a compiled MjModel; ModelError lists what is missing."""
    import mujoco

    def object_id(kind, obj_name: str) -> int:
        index = mujoco.mj_name2id(model, kind, obj_name)
        if index < 0:
            label = kind.name.replace("mjOBJ_", "").lower()
            count = {"joint": model.njnt, "actuator": model.nu, "sensor": model.nsensor}[label]
            names = [mujoco.mj_id2name(model, kind, i) for i in range(count)]
            raise ModelError(f"{label} {obj_name!r} not in model {name!r}; available: "
                             + ", ".join(n for n in names if n))
        return index

    joint = lambda n: object_id(mujoco.mjtObj.mjOBJ_JOINT, n)  # noqa: E731
    sensor = lambda n: int(model.sensor_adr[object_id(mujoco.mjtObj.mjOBJ_SENSOR, n)])  # noqa: E731
    joints = ["root_pitch", *LEG_JOINTS]
    qpos_idx = np.array([model.jnt_qposadr[joint(j)] for j in joints])
    dof_idx = np.array([model.jnt_dofadr[joint(j)] for j in joints])
    actuators = np.array([object_id(mujoco.mjtObj.mjOBJ_ACTUATOR, j) for j in LEG_JOINTS])
    return Biped(
        model=model,
        name=name,
        channel_qpos=qpos_idx,
        channel_dof=dof_idx,
        leg_ctrl=actuators,
        ctrl_low=model.actuator_ctrlrange[actuators, 0].copy(),
        ctrl_high=model.actuator_ctrlrange[actuators, 1].copy(),
        root_x=int(model.jnt_qposadr[joint("root_x")]),
        root_z=int(model.jnt_qposadr[joint("root_z")]),
        foot_contact=np.array([sensor("contact_foot_l"), sensor("contact_foot_r")]),
        nonfoot_contact=np.array([sensor(n) for n in NONFOOT_CONTACT_SENSORS]),
        com=sensor("com"),
        com_vel=sensor("com_vel"),
        ankle_pos=np.array([sensor("ankle_l"), sensor("ankle_r")]),
        timestep=float(model.opt.timestep),
        hip_height=float(model.body_pos[model.jnt_bodyid[joint("root_pitch")], 2]),
    )


@lru_cache(maxsize=8)
def load_bundled(name: str) -> Biped:
    """Compile a bundled model once per process and bind it."""
    import mujoco

    return bind_biped(mujoco.MjModel.from_xml_path(str(bundled_model_path(name))), name)
