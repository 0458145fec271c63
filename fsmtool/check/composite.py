"""Semantic checks of a composite's schedule: times, models, and the pose jump at every switch."""

from __future__ import annotations

import numpy as np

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
    findings += _planar_turns(composite)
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


def _switch_jump(composite: Composite, index: int) -> list[Finding]:
    """A warning where the pose that ends segment ``index`` and the next one's first pose are far apart."""
    from fsmtool.sim.program import compile_program

    before, after = composite.segments[index], composite.segments[index + 1]
    program = compile_program(Composite(composite.name, (before, after)))
    first = program.seg_first[1]
    mine = np.flatnonzero(program.segment == 0)
    ending = mine if _switches_anywhere(before) else mine[program.cycle_end[mine]]
    theirs = np.flatnonzero(program.segment == 1)
    usual = np.zeros(len(program.target[first]))
    for phase in theirs:
        usual = np.maximum(usual, _jump(program, phase, int(program.successor[phase])))
    worst = (0.0, None, None)
    for phase in ending:
        excess = _jump(program, phase, first) - usual
        channel = int(np.argmax(excess))
        if excess[channel] > worst[0]:
            worst = (float(excess[channel]), int(phase), channel)
    size, phase, channel = worst
    if phase is None or size <= POSE_JUMP_TOLERANCE:
        return []
    jump = _jump(program, phase, first)[channel]
    return [warning(
        f"switch from '{before.path}' to '{after.path}': {program.channels[channel]} target jumps "
        f"{jump:.2f} rad (state '{program.phases[phase].state}' -> '{program.phases[first].state}'), "
        f"{size:.2f} rad more than any step of '{after.path}''s own cycle (tolerance "
        f"{POSE_JUMP_TOLERANCE} rad)", "composite.pose-jump",
        locate(composite.source, f"/schedule/{index + 1}/machine"))]


def _jump(program, a: int, b: int) -> np.ndarray:
    """(7,) [rad] target change from phase a to phase b on channels both target in the same frame."""
    both = _targeted(program, a) & _targeted(program, b)
    return np.where(both, np.abs(program.target[a] - program.target[b]), 0.0)


def _switches_anywhere(segment: Segment) -> bool:
    return segment.switch is SwitchRule.IMMEDIATE or any(s.exit is Exit.NEVER for s in segment.machine.states)


def _targeted(program, phase: int) -> np.ndarray:
    """(7,) which channels a phase targets: torso, knees, ankles always; a hip only when it swings."""
    targeted = np.ones(len(program.target[phase]), bool)
    targeted[1:3] = program.hip_world[phase] > 0
    return targeted
