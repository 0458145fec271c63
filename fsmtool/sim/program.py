"""Compiles machines (and composite schedules) into a Program: flat per-phase arrays the step loop indexes.

A phase is one state as played: a symmetric machine's state is two phases, as written and mirrored.
Every name is resolved here, once; the step loop only gathers rows by phase index.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from fsmtool.body.channels import PLANAR, ChannelSet
from fsmtool.body.played import channel_set, expand, legs_of, played_targets, role_channels
from fsmtool.spec.composite import Composite, Segment, SwitchRule
from fsmtool.spec.machine import Exit, Interpolation, Machine, Stance, State, played_roles

EXIT_CODES = {Exit.TIMEOUT: 0, Exit.SWING_CONTACT: 1, Exit.NEVER: 2}
SWITCH_CYCLE_END, SWITCH_IMMEDIATE = 0, 1
SWITCH_CODES = {SwitchRule.CYCLE_END: SWITCH_CYCLE_END, SwitchRule.IMMEDIATE: SWITCH_IMMEDIATE}
# Numeric per-phase fields that may differ between simulations of one batch (an optimiser varies them).
PHASE_FIELDS = ("target", "target_next", "kp", "kd", "cd", "cv", "cd_lateral", "cv_lateral", "duration")


@dataclass(frozen=True)
class PhaseInfo:
    """What a phase is, for timelines and reports."""

    machine: str
    state: str
    stance: str  # left | right | both
    segment: int
    mirrored: bool


@dataclass
class Program:
    """Per-phase arrays (leading axis: phase) and per-segment arrays (leading axis: segment)."""

    phases: tuple[PhaseInfo, ...]
    target: np.ndarray  # (P, C) [rad] channel targets; world frame for the trunk and swing hip
    target_next: np.ndarray  # (P, C) [rad] where a linear blend ends (= target under hold)
    kp: np.ndarray  # (P, C) [N m/rad]
    kd: np.ndarray  # (P, C) [N m s/rad]
    hip_world: np.ndarray  # (P, 2)
    hip_stance: np.ndarray  # (P, 2)
    stance_share: np.ndarray  # (P,)
    stance_side: np.ndarray  # (P,) 0 left, 1 right (left in double support: no balance term there)
    swing_side: np.ndarray  # (P,) 0, 1, or -1 in double support
    cd: np.ndarray  # (P,) [rad/m]
    cv: np.ndarray  # (P,) [rad s/m]
    cd_lateral: np.ndarray  # (P,) [rad/m] coronal foot placement (0 on a planar body)
    cv_lateral: np.ndarray  # (P,) [rad s/m]
    duration: np.ndarray  # (P,) [s]
    exit: np.ndarray  # (P,) EXIT_CODES
    successor: np.ndarray  # (P,) phase index
    cycle_end: np.ndarray  # (P,) True where leaving this phase completes the machine's cycle
    segment: np.ndarray  # (P,) segment index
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


def _phase_rows(machine: Machine, state: State, stance: Stance, channels: ChannelSet, turn: float):
    """Target, gain and rule rows of one state played with a given stance (targets: body/played.py)."""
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
    if sw < 0:  # double support: both hips share the torso torque
        hip_stance[:] = 1.0
        return target, kp, kd, defined, hip_world, hip_stance, 0.5, st, sw
    hip_world[sw] = 1.0
    hip_stance[st] = 1.0
    return target, kp, kd, defined, hip_world, hip_stance, 1.0, st, sw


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
        rows_of_phase = _phase_rows(machine, state, stance, channels, seg.heading)
        tgt, kp, kd, defined, hw, hs, share, st, sw = rows_of_phase
        balance = machine.balance_for(state)
        for key, value in (("target", tgt), ("kp", kp), ("kd", kd), ("defined", defined),
                           ("hip_world", hw), ("hip_stance", hs), ("stance_share", share),
                           ("stance_side", st), ("swing_side", sw), ("cd", balance.cd),
                           ("cv", balance.cv), ("cd_lateral", balance.cd_lateral),
                           ("cv_lateral", balance.cv_lateral), ("duration", state.duration),
                           ("exit", EXIT_CODES[state.exit]), ("successor", offset + succ),
                           ("cycle_end", succ == initial), ("segment", s),
                           ("linear", machine.interpolation is Interpolation.LINEAR)):
            rows[key].append(value)
        infos.append(PhaseInfo(machine.name, state.name, stance.value, s, mirrored))
    return offset + initial


def compile_program(spec: Machine | Composite) -> Program:
    """Lay out every segment's phases one after another and resolve successors and switches.

    A plain machine is a schedule of one segment that never ends.
    """
    segments = list(spec.segments) if isinstance(spec, Composite) else [Segment(spec, path="")]
    rows: dict[str, list] = {k: [] for k in (
        "target", "kp", "kd", "defined", "hip_world", "hip_stance", "stance_share", "stance_side",
        "swing_side", "cd", "cv", "cd_lateral", "cv_lateral", "duration", "exit", "successor", "cycle_end",
        "segment", "linear")}
    infos: list[PhaseInfo] = []
    seg_first = []
    channels = channel_set(segments[0].machine.model)  # one body per run (fsmtool.body.body_of)
    for s, seg in enumerate(segments):
        seg_first.append(_lay_out_segment(s, seg, channels, rows, infos))
    arrays = {k: np.array(v) for k, v in rows.items()}
    target = arrays["target"].astype(float)
    succ = arrays["successor"]
    # A linear blend heads, channel by channel, for the successor's target where the successor
    # targets that channel in the same frame; elsewhere the key pose is held.
    same = arrays["defined"] & arrays["defined"][succ]
    for plane in channels.planes:
        same[:, list(plane.hips)] &= arrays["hip_world"] == arrays["hip_world"][succ]
    blend = same & arrays["linear"][:, None]
    target_next = np.where(blend, target[succ], target)
    return Program(
        phases=tuple(infos),
        target=target,
        target_next=target_next,
        kp=arrays["kp"].astype(float),
        kd=arrays["kd"].astype(float),
        hip_world=arrays["hip_world"].astype(float),
        hip_stance=arrays["hip_stance"].astype(float),
        stance_share=arrays["stance_share"].astype(float),
        stance_side=arrays["stance_side"].astype(int),
        swing_side=arrays["swing_side"].astype(int),
        cd=arrays["cd"].astype(float),
        cv=arrays["cv"].astype(float),
        cd_lateral=arrays["cd_lateral"].astype(float),
        cv_lateral=arrays["cv_lateral"].astype(float),
        duration=arrays["duration"].astype(float),
        exit=arrays["exit"].astype(int),
        successor=succ.astype(int),
        cycle_end=arrays["cycle_end"].astype(bool),
        segment=arrays["segment"].astype(int),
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
