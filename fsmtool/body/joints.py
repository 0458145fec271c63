"""A compiled model's names and joints as a binding refers to them: lookups with 'did you mean', the
joints a binding names, the body tree, and the one torque motor each leg joint must have.

What the binding checks (check.py), the stated joints (stated.py) and the start on the ground (ground.py)
all read; it imports none of them.
"""

from __future__ import annotations

import difflib

from fsmtool.findings import quote
from fsmtool.spec.model import (
    LEG_PARTS,
    ROOT_PARTS,
    SIDE_NAMES,
    SPATIAL_LEG_PARTS,
    SPATIAL_ROOT_PARTS,
    JointRef,
    ModelBinding,
)


def names_of(model, objtype, count: int) -> list[str]:
    import mujoco

    return [n for n in (mujoco.mj_id2name(model, objtype, i) for i in range(count)) if n]


def closest(word: str, names: list[str], what: str = "names") -> str:
    """'did you mean ...' text naming the closest names, then every name (or that there are none)."""
    if not names:
        return f"the model has no named {what}"
    near = difflib.get_close_matches(word, names, n=3, cutoff=0.4)
    hint = f"did you mean {', '.join(repr(n) for n in near)}? " if near else ""
    return f"{hint}available: {', '.join(names)}"


def joint_pointers(binding: ModelBinding) -> list[tuple[str, JointRef, str]]:
    """(JSON path, joint reference, part) of every joint of a binding: the root's (three, six or the free
    joint), then the legs'."""
    parts = ROOT_PARTS[:len(binding.root)]  # the three, or none for a free root
    out = [(f"/model/root/{part}", ref, part) for part, ref in zip(parts, binding.root, strict=True)]
    if binding.free_root is not None:
        out.append(("/model/root/free", JointRef(binding.free_root), "free"))
    if binding.spatial_root is not None:
        out += [(f"/model/root/{part}", ref, part)
                for part, ref in zip(SPATIAL_ROOT_PARTS, binding.spatial_root, strict=True)]
    for side, leg in zip(SIDE_NAMES, binding.legs, strict=True):
        out += [(f"/model/legs/{side}/{part}", ref, part)
                for part, ref in zip(LEG_PARTS, leg.joints(), strict=True)]
        if leg.spatial_joints():
            out += [(f"/model/legs/{side}/{part}", ref, part)
                    for part, ref in zip(SPATIAL_LEG_PARTS, leg.spatial_joints(), strict=True)]
    return out


def descends(model, body: int, ancestor: int) -> bool:
    """True if ``body`` is ``ancestor`` or below it in the body tree."""
    while body > 0:
        if body == ancestor:
            return True
        body = int(model.body_parentid[body])
    return False


def leg_actuators(model, joint: int) -> list[int]:
    import mujoco

    return [a for a in range(model.nu) if int(model.actuator_trntype[a]) == int(mujoco.mjtTrn.mjTRN_JOINT)
            and int(model.actuator_trnid[a, 0]) == joint]


def actuator_problem(model, joint: int, name: str) -> str | None:
    """None when exactly one torque motor drives ``joint``; else what is wrong."""
    import mujoco

    found, name = leg_actuators(model, joint), quote(name)
    if len(found) != 1:
        return (f"joint {name} has {len(found)} actuators; fsmtool drives each leg joint with exactly one "
                "motor")
    a = found[0]
    label = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_ACTUATOR, a) or f"#{a}"
    direct = int(model.actuator_gaintype[a]) == int(mujoco.mjtGain.mjGAIN_FIXED) and \
        int(model.actuator_biastype[a]) == int(mujoco.mjtBias.mjBIAS_NONE) and \
        int(model.actuator_dyntype[a]) == int(mujoco.mjtDyn.mjDYN_NONE)
    if not direct:
        return (f"actuator {label!r} of joint {name} is not a torque motor (a position or velocity servo, "
                "or one with dynamics); fsmtool computes torques itself: use <motor>")
    if model.actuator_gear[a, 0] * model.actuator_gainprm[a, 0] == 0:
        return f"actuator {label!r} of joint {name} has zero gain or gear"
    return None
