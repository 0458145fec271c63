"""Key poses as joint angles, and the transitions of a machine as the interpreter plays them."""

from __future__ import annotations

from dataclasses import dataclass

from fsmtool.spec.machine import Exit, Interpolation, Machine, Stance, State

SIDE = {Stance.LEFT: "l", Stance.RIGHT: "r"}


@dataclass(frozen=True)
class Phase:
    """A state as played: a symmetric machine plays each state as written and mirrored."""

    index: int
    state: State
    stance: Stance

    @property
    def label(self) -> str:
        mirrored = self.stance != self.state.stance
        return f"'{self.state.name}'" + (f" ({self.stance.value} stance)" if mirrored else "")


def joint_pose(state: State, stance: Stance) -> dict[str, float]:
    """Joint angles [rad] (and the torso's world pitch) of a state's key pose under ``stance``.

    The stance hip follows from the stance foot lying flat: torso = -(stance hip + knee + ankle). The
    swing hip target is the thigh's world angle, so its joint angle is that minus the torso pitch.
    """
    t = state.targets
    torso = float(t.get("torso", 0.0))
    knee, ankle = float(t.get("stance_knee", 0.0)), float(t.get("stance_ankle", 0.0))
    stance_leg = {"hip": -(torso + knee + ankle), "knee": knee, "ankle": ankle}
    swing_leg = {
        "hip": float(t.get("swing_hip", 0.0)) - torso,
        "knee": float(t.get("swing_knee", 0.0)),
        "ankle": float(t.get("swing_ankle", 0.0)),
    }
    if stance == Stance.BOTH:
        legs = {"l": stance_leg, "r": stance_leg}
    else:
        s = SIDE[stance]
        legs = {s: stance_leg, ("r" if s == "l" else "l"): swing_leg}
    pose = {f"{kind}_{side}": value for side, leg in legs.items() for kind, value in leg.items()}
    pose["torso"] = torso
    return pose


def phases(machine: Machine) -> list[tuple[Phase, Phase]]:
    """Every (phase, successor phase) of one cycle, the listed half of a symmetric machine.

    As the interpreter plays it: going back to an earlier (or the same) state of a symmetric machine
    starts the mirrored half. The mirrored half's transitions mirror these ones on a symmetric model.
    """
    pairs = []
    for i, state in enumerate(machine.states):
        try:
            j = machine.successor_index(i)
        except ValueError:  # a `next` naming no state: the semantic checks report it
            continue
        mirrored = machine.symmetric and j <= i
        nxt = machine.states[j]
        stance = nxt.stance.mirrored() if mirrored else nxt.stance
        pairs.append((Phase(i, state, state.stance), Phase(j, nxt, stance)))
    return pairs


def available_time(state: State) -> float:
    """[s] how long a state lasts at most (inf for a held pose)."""
    return float("inf") if state.exit == Exit.NEVER else float(state.duration)


def transition_time(machine: Machine, src: Phase, dst: Phase) -> float:
    """[s] the time the controllers have to move the body from ``src``'s key pose to ``dst``'s.

    ``hold``: state j's targets are pose j from its start, so the motion happens while j is active and
    j's duration bounds it. ``linear``: state i blends its targets from pose i to pose j across its own
    duration, so i's duration does. A swing_contact state may end earlier at touch-down, never later.
    """
    if machine.interpolation == Interpolation.LINEAR:
        return available_time(src.state)
    return available_time(dst.state)


def all_phases(machine: Machine) -> list[tuple[Phase, bool]]:
    """Every phase of a full cycle (mirrored ones too) and whether leaving it completes the cycle.

    As the interpreter plays it: the cycle completes when the successor is the initial state as written.
    """
    initial = machine.state_index(machine.initial_state)
    out = []
    for mirrored in (False, True) if machine.symmetric else (False,):
        for i, state in enumerate(machine.states):
            try:
                j = machine.successor_index(i)
            except ValueError:
                continue
            next_mirrored = (not mirrored) if (machine.symmetric and j <= i) else mirrored
            stance = state.stance.mirrored() if mirrored else state.stance
            out.append((Phase(i, state, stance), j == initial and not next_mirrored))
    return out
