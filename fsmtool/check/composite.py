"""Semantic checks of a composite's schedule: times, models, and the pose jump at every switch."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.body.channels import ChannelSet
from fsmtool.body.played import channel_set, expand, played_stance, played_targets
from fsmtool.check.reference import check_reference
from fsmtool.findings import Finding, error, locate, warning
from fsmtool.spec.composite import Composite, Segment, SwitchRule
from fsmtool.spec.machine import GAIN_KEYS, Exit
from fsmtool.spec.model import is_spatial, model_label

# A warning when, where one segment hands over to the next, some joint target jumps by more than this
# beyond the largest jump the next machine's own cycle makes on that joint: the PD controller then asks
# for a correction larger than any the gait was tuned for (the course project's "successive poses must
# be close"). Entering a cycle the way the cycle itself moves is not a warning.
POSE_JUMP_TOLERANCE = 0.3  # [rad]


def check_composite(composite: Composite) -> list[Finding]:
    """Every finding about the schedule itself (the machines were checked in their own files)."""
    findings: list[Finding] = []
    source = composite.source
    previous = 0.0
    last = len(composite.segments) - 1
    for index, segment in enumerate(composite.segments):
        pointer = f"/schedule/{index}"
        if segment.until is None:
            if index != last:
                findings.append(error(
                    f"segment {index} ('{segment.path}') has no 'until'; only the last segment may "
                    "run to the end", "composite.until-missing", locate(source, pointer)))
            continue
        if segment.until <= previous:
            findings.append(error(
                f"segment {index} ('{segment.path}') ends at {segment.until:g} s, not after the "
                f"previous end {previous:g} s; segment times must increase", "composite.time-order",
                locate(source, pointer + "/until")))
        previous = max(previous, segment.until)
    models = {s.machine.model for s in composite.segments}
    if len(models) > 1:
        labels = sorted(model_label(m) for m in models)
        findings.append(error(f"segments run on different models ({', '.join(labels)}); one "
                              "composite drives one model", "composite.model-mismatch",
                              locate(source, "/schedule")))
    findings += _planar_turns(composite) + check_reference(composite)
    for index in range(last):
        findings.extend(_switch_jump(composite, index))
    return findings


def _planar_turns(composite: Composite) -> list[Finding]:
    """A segment's heading or 3D gains on a planar body: located errors (it has no yaw to turn)."""
    out = []
    for index, segment in enumerate(composite.segments):
        if is_spatial(segment.machine.model):
            continue
        label = model_label(segment.machine.model)
        if segment.heading:
            where = locate(composite.source, f"/schedule/{index}/heading", at_key=True)
            out.append(error(f"segment {index} ('{segment.path}') turns (heading {segment.heading:g} rad), "
                             f"but model '{label}' is planar: it has no heading to turn",
                             "composite.dimensions", where))
        for key in segment.gains:
            if key not in GAIN_KEYS:
                out.append(error(f"segment {index} ('{segment.path}') gives gains '{key}', a 3D body's, but "
                                 f"model '{label}' is planar", "composite.dimensions",
                                 locate(composite.source, f"/schedule/{index}/gains/{key}", at_key=True)))
    return out


@dataclass(frozen=True)
class _Pose:
    """A phase as the pose-jump check reads it: its state, channel targets [rad] and which it targets."""

    state: str
    target: np.ndarray
    targeted: np.ndarray


def _played(segment: Segment, channels: ChannelSet) -> tuple[list[_Pose], list[int], int]:
    """A segment's phases as played (body/played.py, the interpreter's rule), their successors, the first."""
    machine = segment.machine
    order, successors, initial = expand(machine)
    poses = []
    for i, mirrored in order:
        state = machine.states[i]
        stance = played_stance(state, mirrored)
        # what a phase targets is what the played rule defines: the trunk and the local joints always, a
        # hip only while it swings (world frame); a carrying hip follows the stance rule, it has no target
        target, targeted = played_targets(machine, state, stance, channels, segment.heading)
        poses.append(_Pose(state.name, target, targeted))
    return poses, successors, initial


def _switch_jump(composite: Composite, index: int) -> list[Finding]:
    """A warning where the pose that ends segment ``index`` and the next one's first pose are far apart."""
    before, after = composite.segments[index], composite.segments[index + 1]
    channels = channel_set(before.machine.model)
    mine, mine_next, mine_first = _played(before, channels)
    theirs, theirs_next, first = _played(after, channels)
    anywhere = _switches_anywhere(before)  # else only at the end of its cycle: leaving a phase for the first
    ending = [k for k, nxt in enumerate(mine_next) if anywhere or nxt == mine_first]
    usual = np.zeros(len(channels.names))
    for k, pose in enumerate(theirs):
        usual = np.maximum(usual, _jump(pose, theirs[theirs_next[k]]))
    worst = (0.0, None, None)
    for k in ending:
        excess = _jump(mine[k], theirs[first]) - usual
        channel = int(np.argmax(excess))
        if excess[channel] > worst[0]:
            worst = (float(excess[channel]), k, channel)
    size, k, channel = worst
    if k is None or size <= POSE_JUMP_TOLERANCE:
        return []
    jump = _jump(mine[k], theirs[first])[channel]
    return [warning(
        f"switch from '{before.path}' to '{after.path}': {channels.names[channel]} target jumps "
        f"{jump:.2f} rad (state '{mine[k].state}' -> '{theirs[first].state}'), "
        f"{size:.2f} rad more than any step of '{after.path}''s own cycle (tolerance "
        f"{POSE_JUMP_TOLERANCE} rad)", "composite.pose-jump",
        locate(composite.source, f"/schedule/{index + 1}/machine"))]


def _jump(a: _Pose, b: _Pose) -> np.ndarray:
    """(C,) [rad] target change from pose a to pose b on channels both target in the same frame."""
    both = a.targeted & b.targeted
    return np.where(both, np.abs(a.target - b.target), 0.0)


def _switches_anywhere(segment: Segment) -> bool:
    return segment.switch is SwitchRule.IMMEDIATE or any(s.exit is Exit.NEVER for s in segment.machine.states)
