"""Every joint of a bound biped is stated: bound to a channel, held by its own PD servo, or passive.

A humanoid has joints no gait drives (abdomen, arms, neck): left unstated, a passive waist folds and the
body falls, so a binding names each of them, and a joint it forgets is a located error at `model:`.
"""

from __future__ import annotations

import numpy as np

from fsmtool.body.joints import descends
from fsmtool.findings import quote
from fsmtool.spec.limits import MAX_HELD_TARGET
from fsmtool.spec.model import ModelBinding

_FREE = 0  # mjtJoint: a free joint (only the root may be one)
_ONE_DOF = (2, 3)  # mjtJoint: slide, hinge: what a held joint's servo can drive


def root_joint_name(binding: ModelBinding) -> str:
    """The joint whose body is the biped's root: the free joint, else the pitch hinge."""
    return binding.free_root if binding.free_root is not None else binding.root[2].joint


def biped_joints(model, binding: ModelBinding) -> list[int]:
    """Ids of every joint of the biped: those of the root body and of every body below it."""
    import mujoco

    jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, root_joint_name(binding))
    if jid < 0:
        return []
    root = int(model.jnt_bodyid[jid])
    return [j for j in range(model.njnt) if descends(model, int(model.jnt_bodyid[j]), root)]


def bound_names(binding: ModelBinding) -> set[str]:
    from fsmtool.body.joints import joint_pointers

    return {ref.joint for _, ref, _ in joint_pointers(binding)}


def stated_problems(model, binding: ModelBinding, unstated: bool = True) -> list[tuple[str, str]]:
    """The held and passive joints checked (they exist, are stated once, a held one has its motor), and,
    with ``unstated``, every joint of the biped that is neither bound, held nor passive, as (JSON path,
    message)."""
    import mujoco

    from fsmtool.body.joints import actuator_problem, closest, names_of

    joints = names_of(model, mujoco.mjtObj.mjOBJ_JOINT, model.njnt)
    bound, out, seen = bound_names(binding), [], set()
    entries = [(f"/model/held/{k}/joint", h.joint, h) for k, h in enumerate(binding.held)]
    entries += [(f"/model/passive/{k}", name, None) for k, name in enumerate(binding.passive)]
    for pointer, name, held in entries:
        jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        if jid < 0:
            out.append((pointer, f"joint {quote(name)} not in model; {closest(name, joints, 'joints')}"))
        elif name in bound or name in seen:
            out.append((pointer, f"joint {quote(name)} is stated twice: it is "
                        f"{'bound to a channel' if name in bound else 'both held and passive'}"))
        elif held is not None:
            problem = _held_problem(model, jid, held) or actuator_problem(model, jid, name)
            if problem:
                out.append((pointer, problem))
        seen.add(name)
    # a bound name the model lacks is reported at it; the joint it meant would only be named again here
    misspelt = any(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name) < 0 for name in bound)
    left = [model.joint(j).name or f"#{j}" for j in biped_joints(model, binding)
            if model.joint(j).name not in bound | seen] if unstated and not misspelt else []
    if left:
        others = f" (nor are {', '.join(quote(n) for n in left[1:])})" if len(left) > 1 else ""
        out.append(("/model", f"joint {quote(left[0])} of the biped is neither bound, held nor passive"
                    f"{others}: the FSM drives only its channels, so state each other joint under "
                    "`held:` (a target and PD gains) or `passive:` (docs/models.md)"))
    from fsmtool.body.ground import start_problems

    return out + start_problems(model, binding, biped_joints(model, binding))


def _held_problem(model, jid: int, held) -> str | None:
    kind = int(model.jnt_type[jid])
    if kind not in _ONE_DOF:
        what = "a free joint" if kind == _FREE else "a ball joint"
        return f"held joint {quote(held.joint)} is {what}; a held joint is a hinge or a slide (or passive)"
    if not np.isfinite(held.target) or abs(held.target) > MAX_HELD_TARGET:
        return f"held joint {quote(held.joint)}'s target {held.target:g} is beyond +-{MAX_HELD_TARGET:g} rad"
    return None
