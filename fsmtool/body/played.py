"""How a machine's cycle is played: phases, mirroring, which leg carries, and roles to channels.

This is the one definition the interpreter, the semantic checks, feasibility and reports share. A phase
is a state as played: a symmetric machine plays each state as written and then mirrored (left and right
swapped); going back to an earlier (or the same) state of a symmetric machine starts the mirrored half.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from fsmtool.body.channels import channel, channel_name
from fsmtool.spec.machine import Exit, Interpolation, Machine, Stance, State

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


def role_channels(role: str, stance: Stance) -> tuple[int, ...]:
    """The channels a role drives under ``stance``; a stance role drives both legs in double support."""
    if role == "torso":
        return (0,)
    leg, kind = role.split("_", 1)
    if stance is Stance.BOTH:
        return (channel(kind, 0), channel(kind, 1)) if leg == "stance" else ()
    st, sw = legs_of(stance)
    return (channel(kind, st if leg == "stance" else sw),)


def joint_pose(state: State, stance: Stance) -> dict[str, float]:
    """Channel angles [rad] of a state's key pose under ``stance``, keyed by channel name.

    The stance hip follows from the stance foot lying flat: torso = -(stance hip + knee + ankle). The
    swing hip target is the thigh's world angle, so its joint angle is that minus the torso pitch.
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
