"""How a machine's cycle is played: phases, mirroring, which leg carries, and roles to channels.

This is the one definition the interpreter, the semantic checks, feasibility and reports share. A phase
is a state as played: a symmetric machine plays each state as written and then mirrored (left and right
swapped); going back to an earlier (or the same) state of a symmetric machine starts the mirrored half.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING

from fsmtool.body.channels import PLANAR, SPATIAL, TRANSVERSE_PLANE, TRUNK_CHANNELS, ChannelSet, channel_name
from fsmtool.spec.machine import Exit, Interpolation, Machine, Stance, State, played_roles, role_kind
from fsmtool.spec.model import SPATIAL_LEG_PARTS, ModelRef, is_spatial

if TYPE_CHECKING:  # numpy is imported by played_targets alone: the semantic checks read the rest without it
    import numpy as np

SIDE_OF = {Stance.LEFT: 0, Stance.RIGHT: 1}  # the carrying leg of a single-support stance
SIDE_LETTER = {Stance.LEFT: "l", Stance.RIGHT: "r"}


@dataclass(frozen=True)
class Phase:
    """A state as played, with the stance it is played with."""

    index: int  # the state's index in the machine
    state: State
    stance: Stance

    @property
    def mirrored(self) -> bool:
        return self.stance != self.state.stance

    @property
    def label(self) -> str:
        return f"'{self.state.name}'" + (f" ({self.stance.value} stance)" if self.mirrored else "")


def _played(machine: Machine) -> Iterator[tuple[int, bool, int, bool]]:
    """(state, mirrored, successor state, successor mirrored) of every phase of a full cycle.

    A ``next`` naming no state is skipped: the semantic checks report it, and only valid machines run.
    """
    for mirrored in (False, True) if machine.symmetric else (False,):
        for i in range(len(machine.states)):
            try:
                j = machine.successor_index(i)
            except ValueError:
                continue
            yield i, mirrored, j, (not mirrored) if (machine.symmetric and j <= i) else mirrored


def played_stance(state: State, mirrored: bool) -> Stance:
    return state.stance.mirrored() if mirrored else state.stance


def expand(machine: Machine) -> tuple[list[tuple[int, bool]], list[int], int]:
    """Phases as (state index, mirrored), each phase's successor position, and the initial phase."""
    order = [(i, m) for i, m, _, _ in _played(machine)]
    position = {p: k for k, p in enumerate(order)}
    successors = [position[(j, m)] for _, _, j, m in _played(machine)]
    return order, successors, position[(machine.state_index(machine.initial_state), False)]


def transitions(machine: Machine) -> list[tuple[Phase, Phase]]:
    """Every (phase, successor phase) of the listed half of a cycle (a symmetric machine's other half
    mirrors these on a symmetric model)."""
    out = []
    for i, mirrored, j, next_mirrored in _played(machine):
        if mirrored:
            continue
        state, nxt = machine.states[i], machine.states[j]
        out.append((Phase(i, state, state.stance), Phase(j, nxt, played_stance(nxt, next_mirrored))))
    return out


def all_phases(machine: Machine) -> list[tuple[Phase, bool]]:
    """Every phase of a full cycle and whether leaving it completes the cycle (its successor is the
    initial state as written)."""
    initial = machine.state_index(machine.initial_state)
    return [(Phase(i, machine.states[i], played_stance(machine.states[i], m)), j == initial and not nm)
            for i, m, j, nm in _played(machine)]


def legs_of(stance: Stance) -> tuple[int, int]:
    """(stance leg, swing leg) as channel sides; double support: (0, -1), both legs carry."""
    if stance is Stance.BOTH:
        return 0, -1
    st = SIDE_OF[stance]
    return st, 1 - st


def channel_set(model: ModelRef) -> ChannelSet:
    """The channels a model (a bundled name or a binding) is driven through: the planar seven, or the 3D
    fifteen."""
    return SPATIAL if is_spatial(model) else PLANAR


def role_channels(role: str, stance: Stance, channels: ChannelSet = PLANAR) -> tuple[int, ...]:
    """The channels a role drives under ``stance``; a stance role drives both legs in double support."""
    if role in TRUNK_CHANNELS:
        return (TRUNK_CHANNELS[role],)
    leg, kind = role.split("_", 1)[0], role_kind(role)
    if stance is Stance.BOTH:
        return (channels.leg(kind, 0), channels.leg(kind, 1)) if leg == "stance" else ()
    st, sw = legs_of(stance)
    return (channels.leg(kind, st if leg == "stance" else sw),)


# Coronal and transverse leg roles are written outward-positive for whichever leg plays them (abduction,
# eversion, toe-out), while their channels turn about +x and +z for both legs: the left leg's outward is
# +, the right leg's -. The lateral lean is written toward the stance leg (in double support toward the
# left), and leaning toward +y is a negative roll about +x. The heading is a world yaw, never mirrored.
_OUTWARD = SPATIAL_LEG_PARTS  # every 3D leg hinge is signed outward


def role_sign(role: str, stance: Stance, side: int) -> float:
    """The factor from a role's written value to its channel's angle, on leg ``side`` (0 left)."""
    kind = role_kind(role)
    if kind in _OUTWARD:
        return 1.0 if side == 0 else -1.0
    if role == "torso_roll":
        return 1.0 if stance is Stance.RIGHT else -1.0
    return 1.0


def side_of_channel(channels: ChannelSet, ch: int) -> int:
    """0 for a left leg channel, 1 for a right one, -1 for a trunk channel."""
    name = channels.names[ch]
    return {"l": 0, "r": 1}.get(name.rsplit("_", 1)[-1], -1) if ch not in channels.trunks else -1


def played_targets(machine: Machine, state: State, stance: Stance, channels: ChannelSet,
                   turn: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """(C,) [rad] the channel targets of ``state`` played with ``stance``, and (C,) which channels it targets.

    As the controller reads them: each role's value with its leg's sign, the trunk and a swinging hip in
    the world frame. On a 3D body the swing thigh's yaw is written relative to the heading, and ``turn``
    [rad] (a composite segment's heading) turns the heading and that yaw with it.
    """
    import numpy as np

    target, defined = np.zeros(len(channels.names)), np.zeros(len(channels.names), bool)
    for role in played_roles(machine.roles, stance):
        for ch in role_channels(role, stance, channels):
            target[ch] = state.targets.get(role, 0.0) * role_sign(role, stance, side_of_channel(channels, ch))
            defined[ch] = True
    if channels.spatial:
        transverse = channels.plane(TRANSVERSE_PLANE)
        heading, yaw = transverse.trunk, list(transverse.hips)
        target[yaw] += np.where(defined[yaw], target[heading], 0.0)
        if turn:
            turned = [heading, *yaw]
            target[turned] += np.where(defined[turned], turn, 0.0)
    return target, defined


def joint_pose(state: State, stance: Stance, spatial: bool = False) -> dict[str, float]:
    """Channel angles [rad] of a state's key pose under ``stance``, keyed by channel name.

    The stance hip follows from the stance foot lying flat: torso = -(stance hip + knee + ankle). The
    swing hip target is the thigh's world angle, so its joint angle is that minus the torso pitch. On a
    3D body the same holds about the roll axis (the sole flat sideways too); about the yaw axis the
    stance foot points along the heading (a walker that turns sets its feet down turned), so the stance
    hip's rotation is 0 and the swing thigh's is its toe-out, written relative to the heading.
    """
    t = state.targets
    torso = float(t.get("torso", 0.0))
    knee, ankle = float(t.get("stance_knee", 0.0)), float(t.get("stance_ankle", 0.0))
    stance_leg = {"hip": -(torso + knee + ankle), "knee": knee, "ankle": ankle}
    swing_leg = {"hip": float(t.get("swing_hip", 0.0)) - torso, "knee": float(t.get("swing_knee", 0.0)),
                 "ankle": float(t.get("swing_ankle", 0.0))}
    st, sw = legs_of(stance)
    legs = {0: stance_leg, 1: stance_leg} if sw < 0 else {st: stance_leg, sw: swing_leg}
    pose = {channel_name(kind, side): value for side, leg in legs.items() for kind, value in leg.items()}
    pose["torso"] = torso
    if spatial:
        pose.update(_spatial_pose(t, stance, st, sw))
    return pose


def _spatial_pose(t, stance: Stance, st: int, sw: int) -> dict[str, float]:
    """The coronal and transverse channel angles [rad] of a key pose (see joint_pose)."""
    value = lambda role, side: float(t.get(role, 0.0)) * role_sign(role, stance, side)  # noqa: E731
    roll, heading = value("torso_roll", -1), float(t.get("heading", 0.0))
    pose = {"torso_roll": roll, "heading": heading}
    for side in (0, 1):
        ankle_roll = value("stance_ankle_roll", side)
        pose[channel_name("ankle_roll", side)] = ankle_roll
        pose[channel_name("hip_roll", side)] = -(roll + ankle_roll)
        pose[channel_name("hip_yaw", side)] = 0.0
    if sw >= 0:
        pose[channel_name("ankle_roll", sw)] = value("swing_ankle_roll", sw)
        pose[channel_name("hip_roll", sw)] = value("swing_hip_roll", sw) - roll
        pose[channel_name("hip_yaw", sw)] = value("swing_hip_yaw", sw)
    return pose


def available_time(state: State) -> float:
    """[s] how long a state lasts at most (inf for a held pose)."""
    return float("inf") if state.exit == Exit.NEVER else float(state.duration)


def transition_time(machine: Machine, src: Phase, dst: Phase) -> float:
    """[s] the time the controllers have to move the body from ``src``'s key pose to ``dst``'s.

    ``hold``: state j's targets are pose j from its start, so j's duration bounds the motion. ``linear``:
    state i blends from pose i to pose j across its own duration. A swing_contact state may end earlier at
    touch-down, never later.
    """
    if machine.interpolation == Interpolation.LINEAR:
        return available_time(src.state)
    return available_time(dst.state)
