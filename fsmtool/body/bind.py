"""Binding a model: find its MJCF, check the names, add missing sensors, compile, resolve indices.

``load_body(model, physics)`` is the one way anything above this layer gets a model: the interpreter,
the scenario world, the viewer, the video and feasibility all start from the Body it returns.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from fsmtool.body import assemble, free
from fsmtool.body.biped import Biped
from fsmtool.body.channels import BODY_PARTS, LEG_KINDS
from fsmtool.body.check import axis_sign, binding_problems, convention_axis, world_axis
from fsmtool.body.ground import start_qpos
from fsmtool.body.indices import ctrl_range, held_joints, root_indices
from fsmtool.body.joints import descends, leg_actuators
from fsmtool.body.locate import model_file
from fsmtool.body.played import channel_set
from fsmtool.body.stated import root_joint_name
from fsmtool.errors import ModelError
from fsmtool.spec.model import (
    BUNDLED_FREE,
    BUNDLED_SPATIAL,
    SPATIAL_LEG_PARTS,
    JointRef,
    LegRef,
    ModelBinding,
    ModelRef,
    Physics,
    model_label,
)

KEEP_PHYSICS = Physics()  # the model's own timestep and integrator
# mjData.userdata slots every compiled model reserves for the native control step (fsmtool/native: the
# simulation's index and the run's token); the body layer compiles, so it reserves them
USERDATA_SLOTS = 2


def bundled_binding(name: str) -> ModelBinding:
    """A bundled model's binding: bundled models name their joints and feet like fsmtool's channels."""
    spatial, free = name in BUNDLED_SPATIAL, BUNDLED_FREE.get(name)
    extra = lambda side: {part: JointRef(f"{part}_{side}") for part in SPATIAL_LEG_PARTS} if spatial else {}  # noqa: E731
    legs = tuple(LegRef(*(JointRef(f"{kind}_{side}") for kind in LEG_KINDS), foot=f"foot_{side}",
                        **extra(side)) for side in ("l", "r"))
    root = () if free else (JointRef("root_x"), JointRef("root_z"), JointRef("root_pitch"))
    six = spatial and not free
    lateral = (JointRef("root_y"), JointRef("root_yaw"), JointRef("root_roll")) if six else None
    # biped3d's torso is a body welded on the pelvis (the root): pushes land on the chest, not the hips
    return ModelBinding(mjcf=f"{name}.xml", root=root, legs=legs, name=name, spatial_root=lateral,
                        torso="torso" if spatial else None, free_root=free)


def binding_of(model: ModelRef) -> ModelBinding:
    return bundled_binding(model) if isinstance(model, str) else model


class Body:
    """A bound model: its MJCF, the spec fsmtool simulates (with added sensors), and the Biped on it."""

    def __init__(self, model: ModelRef, physics: Physics = KEEP_PHYSICS) -> None:
        _no_log_file()
        self.ref, self.physics = model, physics
        self.path = model_file(model)
        self.binding = binding_of(model)
        self.label = model_label(model)
        first = self._base_spec()
        compiled = assemble.compile_spec(first, str(self.path))
        problems = binding_problems(compiled, self.binding)
        if problems:
            raise ModelError(f"model {self.label!r}: {problems[0][1]}")
        self.needs = _needs(compiled, self.binding)
        self._found = assemble.find_sensors(compiled, self.needs)
        self._plain = compiled  # the model as its MJCF has it: where the missing sensors go
        self.model = self.compile(self.spec())
        self.biped = self.bind(self.model)

    def _base_spec(self):
        spec = assemble.load_spec(str(self.path))
        assemble.apply_physics(spec, self.physics)
        assemble.apply_turn(spec, self.binding)
        return spec

    def spec(self):
        """A fresh MjSpec of the model with fsmtool's sensors and camera: the world adds terrain and balls
        to it."""
        spec = self._base_spec()
        if any(v is None for v in self._found.values()):
            assemble.add_missing(spec, self._plain, self.needs, self._found)
        self.camera = assemble.ensure_view(spec, self.needs.root)
        return spec

    def compile(self, spec):
        # userdata slots for the native control step (fsmtool/native): no effect on the physics
        spec.nuserdata = max(int(spec.nuserdata), USERDATA_SLOTS)
        return assemble.compile_spec(spec, str(self.path))

    @staticmethod
    def contact_sensor_name(body: str) -> str:
        """The name under which ``bind`` finds a sensor of ``body``'s ground contacts that does not touch
        the world body (a treadmill's belt)."""
        return f"{assemble.PREFIX}contact_{body}"

    def bind(self, model) -> Biped:
        """The Biped of ``model``, compiled from ``spec()`` (plus, possibly, a world's additions)."""
        return bind_biped(model, self.binding, self.needs, self.label)


def _needs(model, binding: ModelBinding) -> assemble.Needs:
    """The bodies fsmtool reads sensors of: root, feet (default: the ankle joints' bodies), the others."""
    import mujoco

    joint = lambda ref: mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, ref.joint)  # noqa: E731
    body_name = lambda b: model.body(int(b)).name  # noqa: E731
    root = int(model.jnt_bodyid[joint(JointRef(root_joint_name(binding)))])
    feet = tuple(leg.foot or body_name(model.jnt_bodyid[joint(leg.ankle)]) for leg in binding.legs)
    subtree = [b for b in range(1, model.nbody) if descends(model, b, root)]
    unnamed = [b for b in subtree if not body_name(b)]
    if unnamed:
        raise ModelError(f"body #{unnamed[0]} of the biped has no name; fsmtool names every body it watches")
    others = tuple(body_name(b) for b in subtree if body_name(b) not in feet)
    ankles = tuple(leg.ankle.joint for leg in binding.legs)
    return assemble.Needs(root=body_name(root), feet=feet, ankles=ankles, others=others)


def _sensor_adr(model, name: str) -> int:
    import mujoco

    sensor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, name)
    if sensor < 0:  # -1 would index the last sensor's data: a wrong reading, silently
        raise ModelError(f"the compiled model has no sensor {name!r} that fsmtool reads")
    return int(model.sensor_adr[sensor])


def _sensor(model, key: str, found: dict) -> int:
    """sensordata address of what ``key`` names: the model's own sensor, else the one fsmtool added."""
    sid = found.get(key)
    if sid is not None:
        return int(model.sensor_adr[sid])
    kind, _, name = key.partition(":")
    return _sensor_adr(model, f"{assemble.PREFIX}{'contact_' + name if kind == 'contact' else kind}"
                       if kind != "ankle" else f"{assemble.PREFIX}ankle_{name}")


def channel_refs(binding: ModelBinding) -> list[tuple[JointRef | None, str]]:
    """(joint reference, part) of every channel in channel-set order (channels.PLANAR or SPATIAL); a free
    root's trunk channels have no joint of their own (None)."""
    legs = binding.legs
    pitch = binding.root[2] if binding.root else None
    refs = [(pitch, "pitch"), *((leg.joints()[k], kind) for k, kind in enumerate(LEG_KINDS) for leg in legs)]
    if not binding.spatial:
        return refs
    _, yaw, roll = binding.spatial_root or (None, None, None)
    refs += [(roll, "roll"), (legs[0].hip_roll, "hip_roll"), (legs[1].hip_roll, "hip_roll"),
             (legs[0].ankle_roll, "ankle_roll"), (legs[1].ankle_roll, "ankle_roll"),
             (yaw, "yaw"), (legs[0].hip_yaw, "hip_yaw"), (legs[1].hip_yaw, "hip_yaw")]
    return refs


def bind_biped(model, binding: ModelBinding, needs: assemble.Needs, label: str) -> Biped:
    """Resolve every index fsmtool needs on compiled ``model`` (checked by binding_problems before)."""
    import mujoco

    found = assemble.find_sensors(model, needs)
    joint = lambda ref: mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, ref.joint)  # noqa: E731
    channels = channel_set(binding)
    pairs = channel_refs(binding)
    refs = [r for r, _ in pairs]
    ids = [joint(r) if r is not None else -1 for r in refs]
    signs = np.array([1.0 if r is None else r.sign if r.sign is not None else
                      axis_sign(world_axis(model, j), convention_axis(part), binding.axis_tolerance)
                      for (r, part), j in zip(pairs, ids, strict=True)], float)
    legs = list(channels.legs)
    actuators = np.array([leg_actuators(model, ids[c])[0] for c in legs])
    per_torque = signs[legs] / (model.actuator_gear[actuators, 0] * model.actuator_gainprm[actuators, 0])
    low, high = ctrl_range(model, actuators)
    t_a, t_b = low / per_torque, high / per_torque
    root = root_indices(model, binding, ids, channels)
    feet = tuple(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f) for f in needs.feet)
    offsets = np.array([r.offset if r is not None else 0.0 for r in refs], float)
    height, lever, leg = _hip_geometry(model, root, ids[1:3], ids[5:7], signs[0], offsets[0])
    held = held_joints(model, binding)
    return Biped(
        model=model, name=label, channel_set=channels,
        channel_qpos=np.array([model.jnt_qposadr[j] if j >= 0 else -1 for j in ids]),
        channel_dof=np.array([model.jnt_dofadr[j] if j >= 0 else -1 for j in ids]),
        channel_sign=signs, channel_offset=offsets,
        leg_ctrl=actuators, ctrl_low=low, ctrl_high=high, ctrl_per_torque=per_torque,
        torque_low=np.minimum(t_a, t_b), torque_high=np.maximum(t_a, t_b),
        root_x=root["x"], root_x_dof=root["x_dof"], root_y=root["y"], root_z=root["z"],
        root_z0=float(model.qpos0[root["z"]]),
        foot_contact=np.array([_sensor(model, f"contact:{f}", found) for f in needs.feet]),
        nonfoot_contact=np.array([_sensor(model, f"contact:{b}", found) for b in needs.others], int),
        nonfoot_names=needs.others,
        com=_sensor(model, "com", found), com_vel=_sensor(model, "com_vel", found),
        ankle_pos=np.array([_sensor(model, f"ankle:{a}", found) for a in needs.ankles]),
        timestep=float(model.opt.timestep), hip_height=height, hip_lever=lever, leg_length=leg,
        foot_bodies=feet, root_body=root["body"],
        part_bodies=_parts(model, _torso(model, binding, root["body"]), ids, feet),
        angle_col=root.get("angle_col"), rate_col=root.get("rate_col"), free_root=root.get("free"),
        free_rest=root.get("rest", (1.0, 0.0, 0.0, 0.0)),
        held=held, start_qpos=start_qpos(model, binding, root, held),
    )


def _torso(model, binding: ModelBinding, root: int) -> int:
    import mujoco

    if binding.torso is None:
        return root
    return mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, binding.torso)


def _parts(model, root: int, ids: list[int], feet: tuple[int, int]) -> dict[str, int]:
    """Body part -> body id: the torso, and per leg the bodies its hip and knee move, and its foot."""
    bodies = [root, *(int(model.jnt_bodyid[j]) for j in ids[1:5]), *feet]
    return dict(zip(BODY_PARTS, bodies, strict=True))


def _hip_geometry(model, root: dict, hips: list[int], ankles: list[int], sign: float,
                  offset: float) -> tuple[float, tuple[float, float], float]:
    """[m] the pitch axis' height at qpos0 (a free root's: its body's origin), the (forward, up) lever from
    it to the hips' midpoint, and the hips' height over the ankles' midpoint."""
    import mujoco

    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    pitch = root["pitch"]
    axis = data.xanchor[pitch] if pitch >= 0 else data.xpos[root["body"]]
    hip = (data.xanchor[hips[0]] + data.xanchor[hips[1]]) / 2
    # the lever is taken with the torso upright: undo qpos0's pitch, in the convention
    if pitch >= 0:
        theta = float(sign * (model.qpos0[model.jnt_qposadr[pitch]] - offset))
    else:  # 0 but for rounding: a free root's angles are read from its qpos0 orientation
        quat = root["free"][0]
        at_rest = free.relative(model.qpos0[None, quat:quat + 4], np.array(root["rest"]))
        theta = float(free.euler(at_rest)[0, 1])
    dx, dz = float(hip[0] - axis[0]), float(hip[2] - axis[2])
    c, s = np.cos(theta), np.sin(theta)
    lever = (dx * c + dz * s, -dx * s + dz * c) if theta else (dx, dz)
    leg = float(hip[2] - (data.xanchor[ankles[0]][2] + data.xanchor[ankles[1]][2]) / 2)
    return float(axis[2]), lever, leg


def _drop_warning(text: str) -> None:
    """MuJoCo's warning text, dropped: the run reads the warnings' counts (mjData.warning) instead."""


def _no_log_file() -> None:
    """Keep MuJoCo from writing MUJOCO_LOG.TXT into the current folder (a file the user never asked for)
    at each warning: a blow-up is read from mjData.warning and reported as a fall with its reason."""
    import mujoco

    if mujoco.get_mju_user_warning() is None:
        mujoco.set_mju_user_warning(_drop_warning)


@lru_cache(maxsize=16)
def load_body(model: ModelRef, physics: Physics = KEEP_PHYSICS) -> Body:
    """The Body of a model reference, compiled once per process."""
    return Body(model, physics)


def hip_lever_bound(biped: Biped, span: float) -> float:
    """[m] the lowest height of the hips over the pitch axis while |pitch| <= ``span`` [rad]."""
    forward, up = biped.hip_lever
    if forward == 0.0 and up == 0.0:
        return 0.0
    theta = np.linspace(-span, span, 2001)
    return float(np.min(forward * np.sin(theta) + up * np.cos(theta))) - 1e-6
