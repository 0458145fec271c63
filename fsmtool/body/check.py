"""Checks of a binding against its compiled model: names, joint kinds, axes, signs and actuators.

Each problem is (JSON path in the machine file, message); the semantic checks turn them into located
findings and the binder raises the first as a ModelError, so both say the same thing.
"""

from __future__ import annotations

import numpy as np

from fsmtool.body.joints import actuator_problem, closest, joint_pointers, names_of
from fsmtool.findings import quote
from fsmtool.spec.limits import MAX_JOINT_OFFSET, MAX_TIMESTEP, MAX_TURN, MIN_TIMESTEP
from fsmtool.spec.model import (
    DEFAULT_AXIS_TOLERANCE,
    LEG_PARTS,
    SIDE_NAMES,
    SPATIAL_LEG_PARTS,
    JointRef,
    ModelBinding,
)

_FREE, _SLIDE, _HINGE = 0, 2, 3  # mjtJoint values
CONVENTION_AXIS = np.array([0.0, -1.0, 0.0])  # fsmtool's sagittal hinges turn about -y: docs/conventions.md
ROLL_AXIS = np.array([1.0, 0.0, 0.0])  # a 3D body's roll hinges (root, hips, ankles) turn about +x
YAW_AXIS = np.array([0.0, 0.0, 1.0])  # and its yaw hinges (root, hips) about +z
ROOT_AXES = {"forward": np.array([1.0, 0.0, 0.0]), "up": np.array([0.0, 0.0, 1.0]),
             "lateral": np.array([0.0, 1.0, 0.0])}
HINGE_AXES = {"roll": ROLL_AXIS, "hip_roll": ROLL_AXIS, "ankle_roll": ROLL_AXIS, "yaw": YAW_AXIS,
              "hip_yaw": YAW_AXIS}  # every other hinge part: CONVENTION_AXIS
LEG_HINGES = LEG_PARTS + SPATIAL_LEG_PARTS  # the parts driven by a motor


def world_axis(model, joint: int) -> np.ndarray:
    """A joint's axis in the world frame at qpos0."""
    import mujoco

    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    return np.array(data.xaxis[joint])


def axis_sign(axis: np.ndarray, convention: np.ndarray = CONVENTION_AXIS,
              tolerance: float = DEFAULT_AXIS_TOLERANCE) -> float | None:
    """+1 for a hinge about the convention's axis (-y for sagittal hinges), -1 about its opposite, None
    for an axis more than ``tolerance`` [rad] from both."""
    tilt = axis_tilt(axis, convention)
    if tilt <= tolerance:
        return 1.0
    if np.pi - tilt <= tolerance:
        return -1.0
    return None


def axis_tilt(axis: np.ndarray, convention: np.ndarray) -> float:
    """[rad] the angle between ``axis`` and the convention's axis (0..pi; pi: the opposite way)."""
    unit = np.asarray(axis, float) / np.linalg.norm(axis)
    # atan2 of the cross and dot products: exact for small angles, where arccos of the dot is not
    return float(np.arctan2(np.linalg.norm(np.cross(unit, convention)), float(unit @ convention)))


def _tilt_words(axis: np.ndarray, convention: np.ndarray, tolerance: float) -> str:
    """How far ``axis`` is from the convention's axis or its opposite, and the tolerance, for messages."""
    tilt = axis_tilt(axis, convention)
    off = min(tilt, np.pi - tilt)
    return (f"{np.degrees(off):.3g} degrees ({off:.3g} rad) off it, beyond axis_tolerance "
            f"{tolerance:g} rad")

def convention_axis(part: str) -> np.ndarray:
    """The axis a hinge part turns about in fsmtool's convention."""
    return HINGE_AXES.get(part, CONVENTION_AXIS)


def _joint_problem(model, joint: int, part: str, ref: JointRef, tolerance: float) -> str | None:
    kind, name = int(model.jnt_type[joint]), quote(ref.joint)
    if part == "free":
        return None if kind == _FREE else \
            f"root free joint {name} must be a free joint; it is a {_kind(kind)}"
    axis = world_axis(model, joint)
    along = axis.round(6).tolist()
    if part in ROOT_AXES:
        if kind != _SLIDE:
            return f"root {part} joint {name} must be a slide; it is a {_kind(kind)}"
        if axis_tilt(axis, ROOT_AXES[part]) > tolerance:
            return (f"root {part} joint {name} slides along {along}; fsmtool needs "
                    f"{ROOT_AXES[part].tolist()} (forward is +x, up is +z): "
                    f"{_tilt_words(axis, ROOT_AXES[part], tolerance)}")
        return None
    if kind != _HINGE:
        return f"{part} joint {name} must be a hinge; it is a {_kind(kind)}"
    convention = convention_axis(part)
    sign = axis_sign(axis, convention, tolerance)
    letter = "xyz"[int(np.argmax(np.abs(convention)))]
    planar = part not in HINGE_AXES
    if sign is None:
        what = "a planar biped's hinges turn about the y axis" if planar else \
            f"fsmtool's {part} hinges turn about the {letter} axis"
        return f"{part} joint {name} turns about {along}; {what}, {_tilt_words(axis, convention, tolerance)}"
    if ref.sign is not None and ref.sign != sign:
        about = "-y" if planar else f"+{letter}"
        return (f"{part} joint {name} turns about {along}, so its sign is {sign:+g}, "
                f"not {ref.sign:+g} (fsmtool's {'' if planar else part + ' '}hinges turn about {about}; "
                "see docs/conventions.md)")
    return None


def _kind(kind: int) -> str:
    names = {0: "free joint", 1: "ball joint", _SLIDE: "slide", _HINGE: "hinge"}
    return names.get(kind, f"joint type {kind}")


def _dimension_problems(binding: ModelBinding) -> list[tuple[str, str]]:
    """A 3D root with a planar leg, or a 3D leg on a planar root: the binding is one or the other; a turn
    is a free root's."""
    out = []
    if binding.turn and binding.free_root is None:
        out.append(("/model/turn", "turn turns a free root's body at load; this root is jointed, whose "
                    "slides must lie along +x, +y, +z as the model has them"))
    elif not abs(binding.turn) <= MAX_TURN:
        out.append(("/model/turn", f"turn {binding.turn:g} rad is beyond +-{MAX_TURN:.4g} rad (half a turn; "
                    "for degrees say units: degrees)"))
    for side, leg in zip(SIDE_NAMES, binding.legs, strict=True):
        if binding.spatial and not leg.spatial_joints():
            out.append((f"/model/legs/{side}", f"the {side} leg has no hip_roll, ankle_roll, hip_yaw, but "
                        "the root is 3D (lateral, yaw, roll): every leg of a 3D binding has all three"))
        elif not binding.spatial and leg.spatial_joints():
            out.append((f"/model/legs/{side}/hip_roll", f"the {side} leg has 3D hinges, but the root has no "
                        "lateral, yaw, roll: a planar binding's legs have hip, knee and ankle only"))
    return out


# The object a compiled model's array describes, by the array's prefix (body_mass: a body's), for messages.
_OBJECTS = {"body": "BODY", "jnt": "JOINT", "geom": "GEOM", "site": "SITE", "actuator": "ACTUATOR",
            "cam": "CAMERA", "light": "LIGHT", "mesh": "MESH", "tendon": "TENDON", "sensor": "SENSOR",
            "eq": "EQUALITY", "mat": "MATERIAL", "pair": "PAIR"}


_DERIVED = "0"  # MuJoCo's derived arrays end in 0 (body_invweight0, actuator_acc0, dof_M0, ...)


def physics_problems(model) -> list[tuple[str, str]]:
    """The model's own physics held to the bounds of a machine's `physics:` (located at `model:`): its
    timestep, and every number MuJoCo compiled finite (a mass="inf" makes every run diverge at once)."""
    import mujoco

    out = []
    timestep = float(model.opt.timestep)
    if not MIN_TIMESTEP <= timestep <= MAX_TIMESTEP:  # nan is never within
        out.append(("/model", f"the model's own timestep {timestep:g} s (its <option timestep>) is outside "
                    f"[{MIN_TIMESTEP:g}, {MAX_TIMESTEP:g}] s, the bounds of physics: timestep; set "
                    "physics: {timestep: ...} or change the MJCF"))
    for field in ("gravity", "wind", "magnetic", "density", "viscosity", "impratio", "o_margin"):
        value = np.asarray(getattr(model.opt, field), float)
        if not np.isfinite(value).all():
            out.append(("/model", f"the model's <option {field}> is {value.tolist()}: not finite"))
    # what the MJCF states (masses, inertias, sizes) before what MuJoCo derived from it (actuator_acc0)
    for field in sorted((n for n in dir(model) if not n.startswith("_")), key=lambda n: (_DERIVED in n, n)):
        value = getattr(model, field, None)
        if not isinstance(value, np.ndarray) or value.dtype.kind != "f" or np.isfinite(value).all():
            continue
        row = int(np.flatnonzero(~np.isfinite(value.reshape(len(value), -1)).all(axis=1))[0])
        kind = _OBJECTS.get(field.split("_", 1)[0])
        label = mujoco.mj_id2name(model, getattr(mujoco.mjtObj, f"mjOBJ_{kind}"), row) if kind else None
        what = f"{kind.lower()} {quote(label)}" if label else f"entry {row}"
        out.append(("/model", f"the model's {field} of {what} is {value[row].tolist()}: not finite (an "
                    "inf or nan in the MJCF)"))
        break  # one is enough: the others follow from it
    return out


def binding_problems(model, binding: ModelBinding) -> list[tuple[str, str]]:
    """Every problem of ``binding`` on compiled ``model``, as (JSON path, message)."""
    import mujoco

    obj = mujoco.mjtObj
    joints = names_of(model, obj.mjOBJ_JOINT, model.njnt)
    dimensions = _dimension_problems(binding)
    out: list[tuple[str, str]] = physics_problems(model) + dimensions
    seen: dict[str, str] = {}
    for pointer, ref, part in joint_pointers(binding):
        where = pointer + "/joint"  # a joint given as a plain name is located at the name itself
        jid = mujoco.mj_name2id(model, obj.mjOBJ_JOINT, ref.joint)
        if jid < 0:
            hint = closest(ref.joint, joints, "joints")
            out.append((where, f"joint {quote(ref.joint)} not in model; {hint}"))
            continue
        if ref.joint in seen:
            out.append((where, f"joint {quote(ref.joint)} is bound twice ({seen[ref.joint]} and {pointer})"))
            continue
        seen[ref.joint] = pointer
        problem = _joint_problem(model, jid, part, ref, binding.axis_tolerance)
        if problem is None and abs(ref.offset) > MAX_JOINT_OFFSET:
            problem = f"offset {ref.offset:g} of joint {quote(ref.joint)} is beyond +-{MAX_JOINT_OFFSET:g}"
        if problem is None and part in LEG_HINGES:
            problem = actuator_problem(model, jid, ref.joint)
        if problem is not None:
            out.append((where, problem))
    bodies = names_of(model, obj.mjOBJ_BODY, model.nbody)
    for side, leg in zip(SIDE_NAMES, binding.legs, strict=True):
        if leg.foot is not None and mujoco.mj_name2id(model, obj.mjOBJ_BODY, leg.foot) < 0:
            message = f"body {quote(leg.foot)} not in model; {closest(leg.foot, bodies, 'bodies')}"
            out.append((f"/model/legs/{side}/foot", message))
    from fsmtool.body.stated import stated_problems

    # a leg without its 3D hinges is reported as such, not as three unstated joints
    return out + stated_problems(model, binding, unstated=not dimensions)


