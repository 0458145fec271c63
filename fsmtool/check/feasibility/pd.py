"""The PD view: with a state's gains and the actuator range, does each servo reach its target in time?"""

from __future__ import annotations

import numpy as np

from fsmtool.body.channels import channel_labels
from fsmtool.body.played import Phase, available_time, joint_pose, role_channels
from fsmtool.check.feasibility.dynamics import BOTH
from fsmtool.check.feasibility.limits import figure
from fsmtool.check.feasibility.static import pose_mode
from fsmtool.findings import Finding, locate, warning
from fsmtool.spec.machine import Interpolation, Machine

MIN_STEP = 0.05  # [rad] smaller steps are not worth a warning
REACH = 0.9  # share of the step that counts as "reached"
_DT = 5e-4  # [s] longest integration step of the one-joint response
_MAX_STEPS = 20000


def _reach_time(inertia, kp, kd, limit, step, horizon: float) -> np.ndarray:
    """[s] when each saturated PD servo on a rigid inertia covers REACH of ``step`` (inf: not in horizon)."""
    theta = np.zeros_like(step)
    omega = np.zeros_like(step)
    reached = np.full(step.shape, np.inf)
    # semi-implicit Euler is stable and accurate well inside dt < I / kd and dt < sqrt(I / kp)
    stiff = np.min(np.minimum(inertia / np.maximum(kd, 1e-9), np.sqrt(inertia / np.maximum(kp, 1e-9))))
    dt = min(_DT, 0.1 * float(stiff))
    steps = min(int(np.ceil(horizon / dt)), _MAX_STEPS)
    for n in range(1, steps + 1):
        tau = np.clip(kp * (step - theta) - kd * omega, -limit, limit)
        omega = omega + dt * tau / inertia
        theta = theta + dt * omega
        newly = np.isinf(reached) & (np.abs(theta) >= REACH * np.abs(step))
        reached[newly] = n * dt
        if not np.isinf(reached).any():
            break
    return reached


def check_pd(engine, machine: Machine, src: Phase, dst: Phase) -> list[Finding]:
    """Warnings for the world-frame torso and the swing leg servos of the state entered at ``dst``.

    The stance knee and ankle are left out: their motion is carried by gravity and the ground, so a
    one-joint PD response says nothing useful about them.
    """
    horizon = available_time(dst.state)
    if not np.isfinite(horizon) or machine.interpolation == Interpolation.LINEAR:
        return []  # a held pose has all the time; a blended target is a ramp, not a step
    mode = pose_mode(dst.stance)
    planted = engine.planted(mode)
    before, after = joint_pose(src.state, src.stance), joint_pose(dst.state, dst.stance)
    r = engine.reduced(after, mode)
    zero = np.zeros_like(r)
    rest = np.array(planted.inverse(r, zero, zero)).ravel()
    names = planted.names
    # the torso's servo is realised by the stance hip (the left one stands for both in double support)
    labels = channel_labels()
    swing_roles = () if mode == BOTH else ("swing_hip", "swing_knee", "swing_ankle")
    roles = {"torso": labels[role_channels("stance_hip", dst.stance)[0]],
             **{role: labels[role_channels(role, dst.stance)[0]] for role in swing_roles}}
    rows = []
    for role, joint in roles.items():
        k = names.index(joint)
        if role == "torso":
            step = after["torso"] - before["torso"]
        elif role == "swing_hip":  # servoed in the world frame: the thigh's world angle
            step = (after["torso"] + after[joint]) - (before["torso"] + before[joint])
        else:
            step = after[joint] - before[joint]
        if abs(step) < MIN_STEP:
            continue
        try:
            gains = machine.gains_for(dst.state, role)
        except KeyError:
            continue
        unit = zero.copy()
        unit[k] = 1.0
        inertia = float(np.array(planted.inverse(r, zero, unit)).ravel()[k] - rest[k])
        rows.append((role, joint, k, step, gains, inertia))
    if not rows:
        return []
    times = _reach_time(
        np.array([row[5] for row in rows]), np.array([row[4].kp for row in rows]),
        np.array([row[4].kd for row in rows]), np.array([planted.torque[row[2]] for row in rows]),
        np.array([row[3] for row in rows]), horizon * 1.001)
    findings = []
    for (role, joint, k, step, gains, inertia), reach in zip(rows, times, strict=True):
        if reach <= horizon:
            continue
        when = f"after {figure(reach, 2)} s" if np.isfinite(reach) else "not within the state"
        pointer = f"/states/{dst.index}/targets/{role}"
        if role not in dst.state.targets:
            pointer = f"/states/{dst.index}/duration"
        location = locate(machine.source, pointer)
        shown = joint if mode != BOTH else joint[:-2]
        limit = planted.torque[k]
        if gains.kp * abs(step) > limit:
            findings.append(warning(
                f"state {dst.label}: {role} ({shown}) PD saturates at {figure(limit)} N m for the "
                f"{step:+.2f} rad step from {src.label} (kp {gains.kp:g} N m/rad asks "
                f"{figure(gains.kp * abs(step))} N m) and "
                f"reaches {REACH:.0%} of it {when}; the state lasts {figure(horizon, 2)} s",
                "feasibility.pd-saturation", location))
        else:
            findings.append(warning(
                f"state {dst.label}: {role} ({shown}) PD (kp {gains.kp:g} N m/rad, "
                f"kd {gains.kd:g} N m s/rad, inertia {figure(inertia, 2)} kg m^2) reaches {REACH:.0%} of the "
                f"{step:+.2f} rad step from "
                f"{src.label} {when}; the state lasts {figure(horizon, 2)} s",
                "feasibility.pd-settling", location))
    return findings
