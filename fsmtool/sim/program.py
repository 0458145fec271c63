"""Compiles machines (and composite schedules) into a Program: flat per-phase arrays the step loop indexes.

A phase is one state as played: a symmetric machine's state is two phases, as written and mirrored.
Every name is resolved here, once; the step loop only gathers rows by phase index.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, fields, replace

import numpy as np

from fsmtool.body.channels import PLANAR, ChannelSet
from fsmtool.body.played import channel_set, expand, legs_of, played_targets, role_channels
from fsmtool.spec.composite import Composite, Segment, SwitchRule
from fsmtool.spec.machine import Exit, Interpolation, Machine, Stance, State, played_roles

EXIT_CODES = {Exit.TIMEOUT: 0, Exit.SWING_CONTACT: 1, Exit.NEVER: 2}
SWITCH_CYCLE_END, SWITCH_IMMEDIATE = 0, 1
SWITCH_CODES = {SwitchRule.CYCLE_END: SWITCH_CYCLE_END, SwitchRule.IMMEDIATE: SWITCH_IMMEDIATE}


@dataclass(frozen=True)
class PhaseInfo:
    """What a phase is, for timelines and reports."""

    machine: str
    state: str
    stance: str  # left | right | both
    segment: int
    mirrored: bool


@dataclass(frozen=True)
class Played:
    """One phase as laid out: what each per-phase field of a Program is read from."""

    machine: Machine  # the segment's, its gain overrides merged
    state: State
    rows: dict  # the state's rows as played with its stance (_phase_rows), the segment's turn added
    successor: int  # [phase index]
    cycle_end: bool  # leaving this phase completes the machine's cycle
    segment: int


def phase_field(unit: str, read: Callable[[Played], object] | None, dtype: type = float, *,
                tunable: bool = False):
    """A per-phase array of Program, declared once: its unit, how a phase's row is read from the phase as
    played (None: worked out from the other fields in compile_program), its dtype, and whether it may
    differ between the simulations of one batch (an optimiser varies it: BatchParams)."""
    return field(metadata={"unit": unit, "read": read, "dtype": dtype, "tunable": tunable})


def _row(key: str) -> Callable[[Played], object]:
    return lambda played: played.rows[key]


def _balance(key: str) -> Callable[[Played], float]:
    return lambda played: getattr(played.machine.balance_for(played.state), key)


@dataclass
class Program:
    """Per-phase arrays (leading axis: phase, each a phase_field) and per-segment arrays (leading axis:
    segment)."""

    phases: tuple[PhaseInfo, ...]
    # (P, C) channel targets; world frame for the trunk and swing hip
    target: np.ndarray = phase_field("rad", _row("target"), tunable=True)
    # (P, C) where a linear blend ends (= target under hold)
    target_next: np.ndarray = phase_field("rad", None, tunable=True)
    kp: np.ndarray = phase_field("N m/rad", _row("kp"), tunable=True)  # (P, C)
    kd: np.ndarray = phase_field("N m s/rad", _row("kd"), tunable=True)  # (P, C)
    hip_world: np.ndarray = phase_field("-", _row("hip_world"))  # (P, 2)
    hip_stance: np.ndarray = phase_field("-", _row("hip_stance"))  # (P, 2)
    stance_share: np.ndarray = phase_field("-", _row("stance_share"))  # (P,)
    # (P,) 0 left, 1 right (left in double support: no balance term there)
    stance_side: np.ndarray = phase_field("-", _row("stance_side"), int)
    swing_side: np.ndarray = phase_field("-", _row("swing_side"), int)  # (P,) 0, 1, or -1 in double support
    cd: np.ndarray = phase_field("rad/m", _balance("cd"), tunable=True)  # (P,)
    cv: np.ndarray = phase_field("rad s/m", _balance("cv"), tunable=True)  # (P,)
    # (P,) coronal foot placement (0 on a planar body)
    cd_lateral: np.ndarray = phase_field("rad/m", _balance("cd_lateral"), tunable=True)
    cv_lateral: np.ndarray = phase_field("rad s/m", _balance("cv_lateral"), tunable=True)  # (P,)
    duration: np.ndarray = phase_field("s", lambda played: played.state.duration, tunable=True)  # (P,)
    exit: np.ndarray = phase_field("-", lambda played: EXIT_CODES[played.state.exit], int)  # (P,) EXIT_CODES
    successor: np.ndarray = phase_field("-", lambda played: played.successor, int)  # (P,) phase index
    cycle_end: np.ndarray = phase_field("-", lambda played: played.cycle_end, bool)  # (P,)
    segment: np.ndarray = phase_field("-", lambda played: played.segment, int)  # (P,) segment index
    seg_end: np.ndarray  # (S,) [s]
    seg_switch: np.ndarray  # (S,)
    seg_first: np.ndarray  # (S,) first phase of each segment
    seg_duration_ramp: np.ndarray  # (S, 2) [s] from, to; NaN where the segment has no ramp
    seg_gain_ramp: np.ndarray  # (S, 2) [-] from, to; 1, 1 without a ramp
    seg_labels: tuple[str, ...]
    channel_set: ChannelSet = PLANAR  # the body's channels: the columns of target, kp, kd

    @property
    def n_phase(self) -> int:
        return len(self.phases)

    @property
    def channels(self) -> tuple[str, ...]:
        """The name of each column of target, kp, kd."""
        return self.channel_set.names


PHASE_TABLE = tuple(f for f in fields(Program) if "read" in f.metadata)  # every per-phase field
READ = tuple(f for f in PHASE_TABLE if f.metadata["read"] is not None)  # those read from a played phase
# Numeric per-phase fields that may differ between simulations of one batch (an optimiser varies them).
PHASE_FIELDS = tuple(f.name for f in PHASE_TABLE if f.metadata["tunable"])


def _phase_rows(machine: Machine, state: State, stance: Stance, channels: ChannelSet,
                turn: float = 0.0) -> dict:
    """Target, gain and rule rows of one state played with a given stance (targets and which channels it
    sets: body/played.py, with a segment's ``turn`` [rad])."""
    target, defined = played_targets(machine, state, stance, channels, turn)
    kp = np.zeros(len(channels.names))
    kd = np.zeros(len(channels.names))
    hip_world = np.zeros(2)
    hip_stance = np.zeros(2)
    for role in played_roles(machine.roles, stance):
        gains = machine.gains_for(state, role)
        for ch in role_channels(role, stance, channels):
            kp[ch], kd[ch] = gains.kp, gains.kd
    st, sw = legs_of(stance)
    share = 1.0
    if sw < 0:  # double support: both hips share the torso torque
        hip_stance[:] = 1.0
        share = 0.5
    else:
        hip_world[sw] = 1.0
        hip_stance[st] = 1.0
    return {"target": target, "kp": kp, "kd": kd, "defined": defined, "hip_world": hip_world,
            "hip_stance": hip_stance, "stance_share": share, "stance_side": st, "swing_side": sw}


def _played_machine(segment: Segment) -> Machine:
    """The segment's machine with the segment's gain overrides merged into its defaults."""
    if not segment.gains:
        return segment.machine
    return replace(segment.machine, gains={**segment.machine.gains, **segment.gains})


def _lay_out_segment(s: int, seg: Segment, channels: ChannelSet, rows: dict, infos: list) -> int:
    """Append segment ``s``'s phases to ``rows`` and ``infos``; returns the index of its first phase."""
    machine = _played_machine(seg)
    phases, successors, initial = expand(machine)
    offset = len(infos)
    for (i, mirrored), succ in zip(phases, successors, strict=True):
        state = machine.states[i]
        stance = state.stance.mirrored() if mirrored else state.stance
        row = _phase_rows(machine, state, stance, channels, seg.heading)
        played = Played(machine, state, row, offset + succ, succ == initial, s)
        for f in READ:
            rows[f.name].append(f.metadata["read"](played))
        rows["defined"].append(row["defined"])  # for the blends (compile_program)
        rows["linear"].append(machine.interpolation is Interpolation.LINEAR)
        infos.append(PhaseInfo(machine.name, state.name, stance.value, s, mirrored))
    return offset + initial


def compile_program(spec: Machine | Composite) -> Program:
    """Lay out every segment's phases one after another and resolve successors and switches.

    A plain machine is a schedule of one segment that never ends.
    """
    segments = list(spec.segments) if isinstance(spec, Composite) else [Segment(spec, path="")]
    rows: dict[str, list] = {k: [] for k in (*(f.name for f in READ), "defined", "linear")}
    infos: list[PhaseInfo] = []
    seg_first = []
    channels = channel_set(segments[0].machine.model)  # one body per run (fsmtool.body.body_of)
    for s, seg in enumerate(segments):
        seg_first.append(_lay_out_segment(s, seg, channels, rows, infos))
    arrays = {k: np.array(v) for k, v in rows.items()}
    per_phase = {f.name: arrays[f.name].astype(f.metadata["dtype"]) for f in READ}
    target, succ = per_phase["target"], arrays["successor"]
    # A linear blend heads, channel by channel, for the successor's target where the successor
    # targets that channel in the same frame; elsewhere the key pose is held.
    same = arrays["defined"] & arrays["defined"][succ]
    for plane in channels.planes:
        same[:, list(plane.hips)] &= arrays["hip_world"] == arrays["hip_world"][succ]
    blend = same & arrays["linear"][:, None]
    return Program(
        phases=tuple(infos),
        **per_phase,
        target_next=np.where(blend, target[succ], target),
        seg_end=np.array([np.inf if seg.until is None else seg.until for seg in segments], float),
        seg_switch=np.array([SWITCH_CODES[seg.switch] for seg in segments], int),
        seg_first=np.array(seg_first, int),
        seg_duration_ramp=np.array([_pair(seg.durations, np.nan) for seg in segments], float),
        seg_gain_ramp=np.array([_pair(seg.gain_scale, 1.0) for seg in segments], float),
        seg_labels=tuple(seg.machine.name for seg in segments),
        channel_set=channels,
    )


def _pair(ramp, default: float) -> tuple[float, float]:
    return (default, default) if ramp is None else (ramp.start, ramp.end)
