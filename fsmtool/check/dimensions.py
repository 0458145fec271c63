"""Planar or 3D: a machine's keys against its body's dimensions, and a 3D key pose against joint ranges.

A planar machine given to a 3D body, or a 3D key given to a planar body, is a located error: a 3D body
needs the coronal and transverse gains to stand at all, and a planar body has no joint a 3D role could
drive.
"""

from __future__ import annotations

import math

from fsmtool.findings import Finding, error, locate
from fsmtool.spec.limits import MAX_TORSO_TILT
from fsmtool.spec.machine import (
    SPATIAL_ONLY_KINDS,
    SPATIAL_ONLY_ROLES,
    SPATIAL_ROLE_GAIN_KEYS,
    Machine,
    Stance,
)
from fsmtool.spec.model import SPATIAL_LEG_PARTS, is_spatial, model_label

# The torso's pitch and roll targets are world-frame angles with no joint of their own; beyond the fall
# rule's tilt the biped is falling.
TORSO_RANGE = (-MAX_TORSO_TILT, MAX_TORSO_TILT)  # [rad]
_SPATIAL_GAINS = SPATIAL_ONLY_KINDS + SPATIAL_ROLE_GAIN_KEYS
_LATERAL = ("cd_lateral", "cv_lateral")


def _at(machine: Machine, pointer: str, *, key: bool = False):
    return locate(machine.source, pointer, at_key=key)


def spatial_gains_missing(machine: Machine) -> bool:
    """True for a machine on a 3D body that gives no gain for any coronal or transverse joint."""
    tables = [machine.gains, *(s.gains for s in machine.states)]
    return is_spatial(machine.model) and not any(k in t for t in tables for k in _SPATIAL_GAINS)


def check_dimensions(machine: Machine) -> list[Finding]:
    """Every key that does not fit the body's dimensions, and 3D targets outside their joints' ranges."""
    if is_spatial(machine.model):
        return _planar_on_spatial(machine) + _spatial_limits(machine)
    return _spatial_on_planar(machine)


def _planar_on_spatial(machine: Machine) -> list[Finding]:
    if not spatial_gains_missing(machine):
        return []
    label = model_label(machine.model)
    return [error(f"model '{label}' is 3D, but this machine gives no gains for its coronal and transverse "
                  f"joints ({', '.join(SPATIAL_ONLY_KINDS)}): a planar machine cannot hold a 3D body up; "
                  "add them under gains (docs/authoring.md, 'A 3D gait')", "semantics.dimensions",
                  _at(machine, "/model"))]


def _spatial_on_planar(machine: Machine) -> list[Finding]:
    label = model_label(machine.model)
    why = f"but model '{label}' is planar (it moves in the sagittal plane only); remove it, or drive a 3D " \
          "model such as biped3d"
    out = []
    for i, state in enumerate(machine.states):
        for role in state.targets:
            if role in SPATIAL_ONLY_ROLES:
                where = _at(machine, f"/states/{i}/targets/{role}", key=True)
                out.append(error(f"target '{role}' in state '{state.name}' drives a 3D body, {why}",
                                 "semantics.dimensions", where))
    tables = [("/gains", "the machine's gains", machine.gains)]
    tables += [(f"/states/{i}/gains", f"state '{s.name}'", s.gains) for i, s in enumerate(machine.states)]
    for pointer, owner, table in tables:
        for key in table:
            if key in _SPATIAL_GAINS:
                out.append(error(f"gains '{key}' in {owner} are a 3D body's, {why}", "semantics.dimensions",
                                 _at(machine, f"{pointer}/{key}", key=True)))
    blocks = [("/balance", machine.balance)]
    blocks += [(f"/states/{i}/balance", s.balance) for i, s in enumerate(machine.states) if s.balance]
    for pointer, balance in blocks:
        for key in _LATERAL:
            if getattr(balance, key) != 0.0 and machine.source.key_position(f"{pointer}/{key}") is not None:
                out.append(error(f"balance '{key}' is a 3D body's coronal foot placement, {why}",
                                 "semantics.dimensions", _at(machine, f"{pointer}/{key}", key=True)))
    return out


def _spatial_limits(machine: Machine) -> list[Finding]:
    """The torso roll within TORSO_RANGE, and every coronal and transverse joint of a key pose, as played
    on either side, within its range."""
    from fsmtool.body.limits import channel_limits
    from fsmtool.body.played import joint_pose
    from fsmtool.errors import ModelError

    try:
        limits = channel_limits(machine.model, machine.physics)
    except ModelError:
        return []  # a model that does not bind: the semantic model check reports it, located
    out: list[Finding] = []
    for i, state in enumerate(machine.states):
        roll = state.targets.get("torso_roll", 0.0)
        if not TORSO_RANGE[0] <= roll <= TORSO_RANGE[1]:
            out.append(error(f"torso_roll target {_rad(roll)} in state '{state.name}' is outside the torso "
                             f"range [{TORSO_RANGE[0]:g}, {TORSO_RANGE[1]:g}] rad", "semantics.joint-limit",
                             _at(machine, f"/states/{i}/targets/torso_roll")))
            continue
        stances = {state.stance, state.stance.mirrored()} if machine.symmetric else {state.stance}
        for stance in sorted(stances, key=lambda s: s.value):
            finding = _pose_finding(machine, i, stance, joint_pose(state, stance, spatial=True), limits)
            if finding is not None:
                out.append(finding)
                break
    return out


def _pose_finding(machine: Machine, i: int, stance: Stance, pose: dict, limits: dict) -> Finding | None:
    state = machine.states[i]
    for channel in sorted(pose):
        kind, _, side = channel.rpartition("_")
        if kind not in SPATIAL_LEG_PARTS or channel not in limits:
            continue
        name, lo, hi = limits[channel]
        if lo <= pose[channel] <= hi:
            continue
        role = _responsible(state, stance, kind, side)
        return error(f"key pose of state '{state.name}' ({stance.value} stance) puts joint '{name}' at "
                     f"{_rad(pose[channel])}, outside its range [{lo:g}, {hi:g}] rad (from target "
                     f"'{role}')", "semantics.joint-limit", _at(machine, f"/states/{i}/targets/{role}"))
    return None


def _responsible(state, stance: Stance, kind: str, side: str) -> str:
    """The target that sets joint ``kind`` of leg ``side`` under ``stance``: the swing leg's own role, the
    stance ankle's, or for the stance hip's roll (which follows from the sole lying flat) the torso's
    lean; the stance hip's rotation is 0 (played.joint_pose), never out of range."""
    swinging = stance is not Stance.BOTH and side != {Stance.LEFT: "l", Stance.RIGHT: "r"}[stance]
    if swinging:
        return f"swing_{kind}"
    if kind == "ankle_roll":
        return "stance_ankle_roll"
    return "torso_roll" if state.targets.get("torso_roll") else "stance_ankle_roll"


def _rad(value: float) -> str:
    return f"{value:.4g} rad ({math.degrees(value):.4g} deg)"
