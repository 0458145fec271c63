"""Static checks of key poses: feet above the ground, held poses balanced and holdable at rest."""

from __future__ import annotations

import numpy as np

from fsmtool.body.played import SIDE_LETTER as SIDE
from fsmtool.body.played import Phase, joint_pose
from fsmtool.check.feasibility.dynamics import BOTH
from fsmtool.check.feasibility.limits import Limits, figure
from fsmtool.findings import Finding, error, locate
from fsmtool.spec.machine import Exit, Machine, Stance


def pose_mode(stance: Stance) -> str:
    """The planted mode of a key pose: its stance foot, or both feet."""
    return BOTH if stance == Stance.BOTH else SIDE[stance]


def _target_pointer(phase: Phase, role: str) -> str:
    base = f"/states/{phase.index}/targets"
    return f"{base}/{role}" if role in phase.state.targets else base


def swing_foot_height(engine, phase: Phase) -> float:
    """[m] the lowest sole corner of the swing foot of a key pose, its stance foot flat on z = 0."""
    mode = pose_mode(phase.stance)
    if mode == BOTH:
        return 0.0
    r = engine.reduced(joint_pose(phase.state, phase.stance), mode)
    return float(np.min(np.array(engine.planted(mode).swing_sole(r))[1]))


def check_pose(engine, machine: Machine, phase: Phase, limits: Limits) -> tuple[list[Finding], bool]:
    """Findings of one key pose, and whether it can be held at rest at all (else skip its transitions)."""
    findings: list[Finding] = []
    mode = pose_mode(phase.stance)
    planted = engine.planted(mode)
    r = engine.reduced(joint_pose(phase.state, phase.stance), mode)
    name = f"state {phase.label}"
    if mode != BOTH:
        height = swing_foot_height(engine, phase)
        if height < -limits.ground_tolerance:
            swing = "r" if mode == "l" else "l"
            findings.append(error(
                f"{name}: key pose puts the swing foot (foot_{swing}) {figure(-height, 3)} m below the "
                f"ground while the stance foot (foot_{mode}) is planted flat "
                f"(tolerance {limits.ground_tolerance:g} m)", "feasibility.swing-foot-below-ground",
                locate(machine.source, _target_pointer(phase, "swing_knee"))))
    if phase.state.exit == Exit.NEVER:
        com_x = float(np.array(planted.com(r))[0, 0])
        heel, toe = planted.support
        margin = limits.support_margin
        if not heel - margin <= com_x <= toe + margin:
            ahead = com_x > toe
            gap = com_x - toe if ahead else heel - com_x
            side = "ahead of the toe" if ahead else "behind the heel"
            findings.append(error(
                f"{name}: held pose puts the centre of mass {figure(gap, 3)} m {side} of the support (CoM at "
                f"x = {com_x:+.3f} m, support from {heel:+.3f} to {toe:+.3f} m around the ankle); "
                f"the pose falls {'forward' if ahead else 'backward'}",
                "feasibility.com-outside-support", locate(machine.source, _target_pointer(phase, "torso"))))
    holding = np.array(planted.inverse(r, np.zeros_like(r), np.zeros_like(r))).ravel()
    ok = True
    names = [f"each {n}" for n in engine.names(mode)] if mode == BOTH else engine.names(mode)
    load = np.abs(holding) / planted.torque
    load[list(planted.ankles)] = 0.0  # the stance ankle: balance is the centre-of-mass check's job
    for k in np.argsort(-load):
        if load[k] <= 1.0:
            break
        ok = False
        what = "holding its key pose" if phase.state.exit == Exit.NEVER else "its key pose, even at rest,"
        findings.append(error(
            f"{name}: {what} needs {figure(abs(holding[k]))} N m at {names[k]} (torque limit "
            f"{figure(planted.torque[k])} N m)", "feasibility.torque-limit",
            locate(machine.source, f"/states/{phase.index}/targets")))
        break  # the worst joint says enough
    return findings, ok
