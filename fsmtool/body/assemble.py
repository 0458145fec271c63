"""A bound model's MjSpec with what fsmtool reads added where the model lacks it.

fsmtool reads, per simulation: each foot's ground contacts, every other body's ground contacts (a fall),
the centre of mass and its velocity, and each ankle's position. A model that already has such sensors is
left exactly as it is (the bundled biped2d has all of them); the others get them through mujoco.MjSpec.
Physics overrides (timestep, integrator) are applied here too.
"""

from __future__ import annotations

from dataclasses import dataclass

from fsmtool.errors import ModelError
from fsmtool.findings import quote
from fsmtool.spec.limits import MAX_TIMESTEP, MIN_TIMESTEP
from fsmtool.spec.model import INTEGRATORS, Physics

PREFIX = "fsmtool_"  # names of everything fsmtool adds to a model
_CONTACT_FOUND = [1, 0, 1]  # contact sensor intprm: data "found", no reduction, one slot


@dataclass(frozen=True)
class Needs:
    """The bodies whose sensors fsmtool needs, by name: the root, the feet, the other biped bodies."""

    root: str  # the body the root joints move (its subtree is the biped)
    feet: tuple[str, str]  # left, right
    ankles: tuple[str, str]  # the ankle joints' names (a site is placed at each joint's anchor)
    others: tuple[str, ...]  # every other body of the biped


def _one_line(exc: Exception, limit: int = 300) -> str:
    """MuJoCo's message on one line, shortened: a finding never spans lines."""
    text = " ".join(str(exc).split())
    return text if len(text) <= limit else text[:limit] + "..."


def load_spec(path: str):
    """The MjSpec of an MJCF file; ModelError when it does not parse, or when the survey refuses it
    before MuJoCo reads it (fsmtool/body/mjcf.py: the files it names, its size)."""
    import mujoco

    from fsmtool.body.mjcf import survey

    survey(path)
    try:
        return mujoco.MjSpec.from_file(str(path))
    except (ValueError, RuntimeError) as exc:  # MuJoCo reports a bad MJCF as ValueError
        raise ModelError(f"model {quote(str(path))} does not load: {_one_line(exc)}") from None


def compile_spec(spec, path: str):
    """The compiled model; ModelError when it does not compile, or compiles only with a MuJoCo warning
    (a singular inertia: every run of it would diverge at once), which would else reach the terminal raw."""
    import warnings

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            compiled = spec.compile()
        except (ValueError, RuntimeError) as exc:
            raise ModelError(f"model {quote(str(path))} does not compile: {_one_line(exc)}") from None
    if caught:
        raise ModelError(f"model {quote(str(path))} compiles with MuJoCo's warning: "
                         f"{_one_line(caught[0].message)}")
    return compiled


CAMERA = "follow"  # a camera of this name follows the biped (the bundled model's); else fsmtool adds one
FRAME_SIZE = (1280, 720)  # [px] the largest offscreen frame fsmtool renders (video)


def ensure_view(spec, root: str) -> str:
    """The name of a camera that follows the biped, added to the root body when the model has none;
    the offscreen buffer is FRAME_SIZE, whatever the model asks (only fsmtool renders offscreen, and a
    model's offwidth of 100 000 px cannot be allocated). Neither changes the physics."""
    import mujoco

    glob = spec.visual.global_
    glob.offwidth, glob.offheight = FRAME_SIZE
    if spec.camera(CAMERA) is not None:
        return CAMERA
    name = f"{PREFIX}{CAMERA}"
    spec.body(root).add_camera(name=name, mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM, pos=[0, -4, 0.1],
                               xyaxes=[1, 0, 0, 0, 0, 1])
    return name


def apply_turn(spec, binding) -> None:
    """Turn a free root's body by the binding's ``turn`` [rad] about +z (nothing without one, or when
    the binding's checks will report the joint): a model built facing another way then faces +x."""
    import mujoco
    import numpy as np

    if not binding.turn or binding.free_root is None:
        return
    joint = spec.joint(binding.free_root)
    if joint is None:
        return
    body = joint.parent
    if body.alt.type != mujoco.mjtOrientation.mjORIENTATION_QUAT:  # euler, axisangle, ...: as compiled
        try:
            compiled = spec.compile()
        except ValueError:
            return  # a model that does not compile: compile_spec reports it
        body.alt.type = mujoco.mjtOrientation.mjORIENTATION_QUAT
        body.quat = np.array(compiled.body_quat[body.id])
    turn = np.array([np.cos(binding.turn / 2), 0.0, 0.0, np.sin(binding.turn / 2)])
    quat = np.zeros(4)
    mujoco.mju_mulQuat(quat, turn, np.asarray(body.quat, float))
    pos = np.zeros(3)
    mujoco.mju_rotVecQuat(pos, np.asarray(body.pos, float), turn)
    body.quat, body.pos = quat, pos  # about the world's z axis through its origin: the frame turns too


def apply_physics(spec, physics: Physics) -> None:
    """Set the machine's overrides on ``spec``; the schema's bounds hold here too (specs built in code)."""
    import mujoco

    if physics.timestep is not None and not MIN_TIMESTEP <= physics.timestep <= MAX_TIMESTEP:
        raise ModelError(f"physics timestep {physics.timestep:g} s is outside [{MIN_TIMESTEP:g}, "
                         f"{MAX_TIMESTEP:g}] s")
    if physics.integrator is not None and physics.integrator not in INTEGRATORS:
        raise ModelError(f"physics integrator {quote(physics.integrator)} is not one of "
                         f"{', '.join(INTEGRATORS)}")
    if physics.timestep is not None:
        spec.option.timestep = physics.timestep
    if physics.integrator is not None:
        spec.option.integrator = getattr(mujoco.mjtIntegrator, f"mjINT_{physics.integrator.upper()}")


def _sensor_index(model) -> dict[tuple, int]:
    """(type, object type, object id, reference type, reference id) -> sensor id, for every sensor."""
    return {(int(model.sensor_type[i]), int(model.sensor_objtype[i]), int(model.sensor_objid[i]),
             int(model.sensor_reftype[i]), int(model.sensor_refid[i])): i for i in range(model.nsensor)}


def _key(sensor_type, objtype, objid: int, reftype=None, refid: int = -1) -> tuple:
    """The _sensor_index key of a sensor (no reference object: MuJoCo's mjOBJ_UNKNOWN, -1)."""
    import mujoco

    ref = mujoco.mjtObj.mjOBJ_UNKNOWN if reftype is None else reftype
    return int(sensor_type), int(objtype), int(objid), int(ref), int(refid)


def find_sensors(model, needs: Needs) -> dict[str, int | None]:
    """Sensor ids of what fsmtool reads, None where the model has no such sensor.

    Keys: contact:<body> (contacts of a body with the world body), com, com_vel, ankle:<joint> (the
    position of a site of the foot body placed at that ankle joint's anchor).
    """
    import mujoco

    sens, obj = mujoco.mjtSensor, mujoco.mjtObj
    index = _sensor_index(model)
    body = lambda name: mujoco.mj_name2id(model, obj.mjOBJ_BODY, name)  # noqa: E731
    found: dict[str, int | None] = {}
    for name in (*needs.feet, *needs.others):
        sensor = index.get(_key(sens.mjSENS_CONTACT, obj.mjOBJ_BODY, body(name), obj.mjOBJ_BODY, 0))
        if sensor is not None and list(model.sensor_intprm[sensor][:3]) != _CONTACT_FOUND:
            sensor = None  # counts something else than "found"
        found[f"contact:{name}"] = sensor
    root = body(needs.root)
    found["com"] = index.get(_key(sens.mjSENS_SUBTREECOM, obj.mjOBJ_BODY, root))
    found["com_vel"] = index.get(_key(sens.mjSENS_SUBTREELINVEL, obj.mjOBJ_BODY, root))
    for joint_name in needs.ankles:
        found[f"ankle:{joint_name}"] = _ankle_sensor(model, index, joint_name)
    return found


def _ankle_sensor(model, index: dict, joint_name: str) -> int | None:
    import mujoco

    sens, obj = mujoco.mjtSensor, mujoco.mjtObj
    joint = mujoco.mj_name2id(model, obj.mjOBJ_JOINT, joint_name)
    body = int(model.jnt_bodyid[joint])
    for site in range(model.nsite):
        at_anchor = (abs(model.site_pos[site] - model.jnt_pos[joint]) < 1e-12).all()
        if int(model.site_bodyid[site]) == body and at_anchor:
            sensor = index.get(_key(sens.mjSENS_FRAMEPOS, obj.mjOBJ_SITE, site))
            if sensor is not None:
                return sensor
    return None


def add_missing(spec, model, needs: Needs, found: dict[str, int | None]) -> bool:
    """Add to ``spec`` every sensor ``found`` lacks; True if anything was added (recompile then)."""
    import mujoco

    sens, obj = mujoco.mjtSensor, mujoco.mjtObj
    added = False
    for key, sensor in found.items():
        if sensor is not None:
            continue
        added = True
        kind, _, name = key.partition(":")
        if kind == "contact":
            spec.add_sensor(name=f"{PREFIX}contact_{name}", type=sens.mjSENS_CONTACT, objtype=obj.mjOBJ_BODY,
                            objname=name, reftype=obj.mjOBJ_BODY, refname="world", intprm=_CONTACT_FOUND)
        elif kind in ("com", "com_vel"):
            sensor_type = sens.mjSENS_SUBTREECOM if kind == "com" else sens.mjSENS_SUBTREELINVEL
            spec.add_sensor(name=f"{PREFIX}{kind}", type=sensor_type, objtype=obj.mjOBJ_BODY,
                            objname=needs.root)
        else:  # an ankle: a site at the joint's anchor in the foot body, and its position
            joint = mujoco.mj_name2id(model, obj.mjOBJ_JOINT, name)
            body = spec.body(model.body(int(model.jnt_bodyid[joint])).name)
            if body is None:
                raise ModelError(f"ankle joint {quote(name)}: its body has no name in the MJCF")
            site = body.add_site(name=f"{PREFIX}ankle_{name}", pos=list(model.jnt_pos[joint]),
                                 size=[0.01, 0, 0])
            spec.add_sensor(name=f"{PREFIX}ankle_{name}", type=sens.mjSENS_FRAMEPOS, objtype=obj.mjOBJ_SITE,
                            objname=site.name)
    return added
