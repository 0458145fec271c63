"""The PD view: with a state's gains and the actuator range, does each servo reach its target in time?"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from fsmtool.body.channels import PLANAR
from fsmtool.body.played import Phase, available_time, joint_pose, role_channels
from fsmtool.check.feasibility.dynamics import BOTH
from fsmtool.check.feasibility.limits import figure
from fsmtool.check.feasibility.static import pose_mode
from fsmtool.findings import Finding, locate, warning
from fsmtool.spec.machine import Gains, Interpolation, Machine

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


class _Servo(NamedTuple):
    """One servo of the state entered, with the step its target takes."""

    role: str
    joint: str  # the joint that realises it
    k: int  # its reduced coordinate
    step: float  # [rad]
    gains: Gains
    inertia: float  # [kg m^2] the inertia it moves, stance foot planted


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
    servos = _stepped_servos(engine, machine, src, dst, mode)
    if not servos:
        return []
    times = _reach_time(
        np.array([servo.inertia for servo in servos]),
        np.array([servo.gains.kp for servo in servos]), np.array([servo.gains.kd for servo in servos]),
        np.array([planted.torque[servo.k] for servo in servos]),
        np.array([servo.step for servo in servos]), horizon * 1.001)
    return [_slow_servo(machine, src, dst, planted, servo, reach, horizon)
            for servo, reach in zip(servos, times, strict=True) if not reach <= horizon]


def _servo_joints(mode: str, stance: str) -> dict[str, str]:
    """role -> joint of the servos checked: the torso's is realised by the stance hip (the left one stands
    for both in double support), the swing leg's by its own joints."""
    labels = PLANAR.names  # the planar check: a planar machine's roles on the sagittal channels
    swing_roles = () if mode == BOTH else ("swing_hip", "swing_knee", "swing_ankle")
    return {"torso": labels[role_channels("stance_hip", stance)[0]],
            **{role: labels[role_channels(role, stance)[0]] for role in swing_roles}}


def _target_step(role: str, joint: str, before: dict, after: dict) -> float:
    """[rad] how far the servo's target moves from the pose ``before`` to the pose ``after``."""
    if role == "torso":
        return after["torso"] - before["torso"]
    if role == "swing_hip":  # servoed in the world frame: the thigh's world angle
        return (after["torso"] + after[joint]) - (before["torso"] + before[joint])
    return after[joint] - before[joint]


def _stepped_servos(engine, machine: Machine, src: Phase, dst: Phase, mode: str) -> list[_Servo]:
    """The servos whose target steps at least MIN_STEP into ``dst`` and that have gains, with the inertia
    each moves in ``dst``'s pose."""
    planted = engine.planted(mode)
    before, after = joint_pose(src.state, src.stance), joint_pose(dst.state, dst.stance)
    r = engine.reduced(after, mode)
    zero = np.zeros_like(r)
    rest = np.array(planted.inverse(r, zero, zero)).ravel()  # [N m] the torques holding the pose
    servos = []
    for role, joint in _servo_joints(mode, dst.stance).items():
        k = planted.names.index(joint)
        step = _target_step(role, joint, before, after)
        if abs(step) < MIN_STEP:
            continue
        try:
            gains = machine.gains_for(dst.state, role)
        except KeyError:
            continue
        unit = zero.copy()
        unit[k] = 1.0  # [rad/s^2] this joint alone accelerates: the extra torque it asks is its inertia
        inertia = float(np.array(planted.inverse(r, zero, unit)).ravel()[k] - rest[k])
        servos.append(_Servo(role, joint, k, step, gains, inertia))
    return servos


def _slow_servo(machine: Machine, src: Phase, dst: Phase, planted, servo: _Servo, reach: float,
                horizon: float) -> Finding:
    """The warning for a servo that reaches REACH of its step only after ``reach`` [s] (inf: not in the
    state), ``horizon`` [s] the time the state lasts: saturating if kp asks more than the motor has."""
    role, joint, k, step, gains, inertia = servo
    when = f"after {figure(reach, 2)} s" if np.isfinite(reach) else "not within the state"
    pointer = f"/states/{dst.index}/targets/{role}"
    if role not in dst.state.targets:
        pointer = f"/states/{dst.index}/duration"
    location = locate(machine.source, pointer)
    shown = joint if planted.mode != BOTH else joint[:-2]
    limit = planted.torque[k]
    if gains.kp * abs(step) > limit:
        return warning(
            f"state {dst.label}: {role} ({shown}) PD saturates at {figure(limit)} N m for the "
            f"{step:+.2f} rad step from {src.label} (kp {gains.kp:g} N m/rad asks "
            f"{figure(gains.kp * abs(step))} N m) and "
            f"reaches {REACH:.0%} of it {when}; the state lasts {figure(horizon, 2)} s",
            "feasibility.pd-saturation", location)
    return warning(
        f"state {dst.label}: {role} ({shown}) PD (kp {gains.kp:g} N m/rad, "
        f"kd {gains.kd:g} N m s/rad, inertia {figure(inertia, 2)} kg m^2) reaches {REACH:.0%} of the "
        f"{step:+.2f} rad step from "
        f"{src.label} {when}; the state lasts {figure(horizon, 2)} s",
        "feasibility.pd-settling", location)
