"""Gains the body can carry: each PD servo stable at the model's timestep and not far beyond its motor.

Both checks read the bound MuJoCo model itself (mass matrix, armature, timestep, integrator, motor
ranges), so they hold for a planar or a 3D body alike; docs/feasibility.md derives the bound.
"""

from __future__ import annotations

import numpy as np

from fsmtool.body.played import Phase, joint_pose, role_channels, transitions
from fsmtool.check.feasibility.limits import figure
from fsmtool.findings import Finding, locate, quote, warning
from fsmtool.spec.machine import TRUNK_ROLES, Machine, role_kind

# A PD torque is computed from the state before each step and held over it. Semi-implicit Euler
# (MuJoCo's Euler, implicit and implicitfast integrate a motor's torque so) on I a = -kp q - kd v is
# stable iff kd dt / I + kp dt^2 / (2 I) < 2; with the torque held over an RK4 step (exact for a
# constant torque) iff kd dt / I < 2. Beyond it the servo's correction overshoots more each step.
STABILITY_BOUND = 2.0  # [1] of kd dt / I (+ kp dt^2 / (2 I) under Euler)
# A gain asking more than this many times its motor's torque for a state's step is a bang-bang switch
# over more than 90 % of the step: its kd acts only in the last tenth, and the run meets the motor's
# limits on both sides. The shipped gaits ask up to 6.9 times (dm_walker's walk: knee kp 500 on 50 N m).
SATURATION_FACTOR = 10.0  # [1]
_RK4 = 1  # mjtIntegrator.mjINT_RK4
_WORLD_FRAME = {"swing_hip": "torso", "swing_hip_roll": "torso_roll"}  # servoed on the thigh's world angle
_TRUNK_HIP = {"torso": "hip", "torso_roll": "hip_roll", "heading": "hip_yaw"}  # the stance hip that turns it


def check_gains(machine: Machine) -> list[Finding]:
    """Warnings at the gains (kd, kp) the model's timestep or its motors cannot carry; one per gain."""
    from fsmtool.body import body_of

    body = body_of(machine)
    model, biped = body.model, body.biped
    names = biped.channel_set.names
    spatial = biped.channel_set.spatial
    start = dict(zip(names, biped.pose_angles(model.qpos0[None])[0], strict=True))
    initial = machine.state_index(machine.initial_state)
    moves = [(None, Phase(initial, machine.states[initial], machine.states[initial].stance))]
    moves += transitions(machine)
    worst: dict[tuple[str, str], tuple[float, Finding]] = {}
    for src, dst in moves:
        before = start if src is None else joint_pose(src.state, src.stance, spatial=spatial)
        after = joint_pose(dst.state, dst.stance, spatial=spatial)
        servos = _servos(body, machine, dst, after)
        for role, channels, inertia, limit, joint in servos:
            gains = _gains(machine, dst, role)
            if gains is None:
                continue
            gains, pointers = gains
            score, found, by_kd = _stability(model, f"state {dst.label}: {role}", joint, gains, inertia,
                                             "at the key pose")
            if found is not None:
                _keep(worst, pointers["kd" if by_kd else "kp"], "feasibility.gain-unstable", score, machine,
                      found)
            step = max(abs(_measured(after, role, ch, names) - _measured(before, role, ch, names))
                       for ch in channels)
            ask = gains.kp * step
            if ask > SATURATION_FACTOR * limit:
                origin = "the start pose" if src is None else src.label
                message = (f"state {dst.label}: {role} kp {gains.kp:g} N m/rad on {joint} asks "
                           f"{figure(ask)} N m for the {step:.2f} rad step from {origin}, "
                           f"{ask / limit:.0f} times its motor's {figure(limit)} N m: the servo runs "
                           f"saturated, a bang-bang switch between the motor's limits over "
                           f"{1 - limit / ask:.0%} of the step (kp up to "
                           f"{figure(SATURATION_FACTOR * limit / step)} N m/rad stays within "
                           f"{SATURATION_FACTOR:g} times)")
                _keep(worst, pointers["kp"], "feasibility.gain-saturation", ask / limit, machine, message)
    _held_servos(body, machine, worst)
    return [finding for _, finding in sorted(worst.values(), key=lambda item: _order(item[1]))]


def _held_servos(body, machine: Machine, worst: dict) -> None:
    """The binding's held joints' servos held to the same stability bound, at the start pose (where they
    are held throughout), each warned at its held entry's kd or kp."""
    import mujoco

    from fsmtool.spec.machine import Gains

    model, held = body.model, body.biped.held
    if not len(held.ctrl):
        return
    data = mujoco.MjData(model)
    data.qpos[:] = body.biped.start_qpos
    mujoco.mj_kinematics(model, data)
    mujoco.mj_comPos(model, data)  # the bodies' inertias in the frame mj_crb composes them in
    mujoco.mj_crb(model, data)
    full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, full)
    for k, entry in enumerate(machine.model.held):
        dof = int(held.dof[k])
        score, found, by_kd = _stability(model, "held", quote(entry.joint), Gains(entry.kp, entry.kd),
                                         float(full[dof, dof]), "at the start pose")
        if found is not None:
            _keep(worst, f"/model/held/{k}/{'kd' if by_kd else 'kp'}", "feasibility.gain-unstable", score,
                  machine, found)


def _order(finding: Finding):
    loc = finding.location
    return (loc.line or 0, loc.column or 0, finding.rule)


def _keep(worst: dict, pointer: str, rule: str, score: float, machine: Machine, message: str) -> None:
    """Keep the worst case of each gain (a machine's knee gain serves many states and both knees)."""
    if (pointer, rule) not in worst or worst[(pointer, rule)][0] < score:
        worst[(pointer, rule)] = (score, warning(message, rule, locate(machine.source, pointer)))


def _stability(model, who: str, joint: str, gains, inertia: float, where: str):
    """(how far past the bound, the message or None, whether kd is the larger term) of one servo: ``who``
    (a state's role, a held joint) on ``joint``, its ``inertia`` [kg m^2] measured ``where``."""
    dt = float(model.opt.timestep)
    damping = gains.kd * dt / inertia
    euler = int(model.opt.integrator) != _RK4
    stiffness = gains.kp * dt * dt / (2 * inertia) if euler else 0.0
    ratio = damping + stiffness
    if ratio <= STABILITY_BOUND:
        return ratio, None, True
    which = "Euler" if euler else "RK4"
    rule = "kd dt / I + kp dt^2 / (2 I)" if euler else "kd dt / I"
    kd_max = max(STABILITY_BOUND - stiffness, 0.0) * inertia / dt
    message = (f"{who} kd {gains.kd:g} N m s/rad, kp {gains.kp:g} N m/rad on {joint} "
               f"(inertia {inertia:.3g} kg m^2 with its armature, {where}) at the "
               f"{dt * 1000:g} ms timestep: kd dt / I = {damping:.3g}, {rule} = {ratio:.3g} beyond the "
               f"{which} integrator's stability bound {STABILITY_BOUND:g}; the servo chatters (kd below "
               f"{kd_max:.3g} N m s/rad, or a shorter timestep)")
    return ratio, message, damping >= stiffness


def _gains(machine: Machine, phase: Phase, role: str):
    """(Gains, {"kp": pointer, "kd": pointer}) of ``role`` in a state (where its numbers are written), or
    None."""
    kind = role_kind(role)
    for table, base in ((phase.state.gains, f"/states/{phase.index}/gains"), (machine.gains, "/gains")):
        for key in (role, kind):
            if key in table:
                return table[key], {which: f"{base}/{key}/{which}" for which in ("kp", "kd")}
    return None


def _measured(pose: dict[str, float], role: str, ch: int, names) -> float:
    """[rad] what a role's servo measures on channel ``ch``: its joint angle, or the thigh's world angle."""
    trunk = _WORLD_FRAME.get(role)
    return pose[names[ch]] + (pose.get(trunk, 0.0) if trunk else 0.0)


def _servos(body, machine: Machine, phase: Phase, pose: dict[str, float]):
    """(role, channels, inertia [kg m^2], torque limit [N m], joint name) of every servo of a key pose.

    A joint's inertia is the diagonal of MuJoCo's mass matrix at the pose (the other joints held, the
    armature included): the limb the servo swings. A trunk role is turned by the stance hip(s) of its
    plane, which swing everything above them: the body less the stance legs, about the hip's axis.
    """
    import mujoco

    from fsmtool.check.feasibility.spatial import posed_data

    model, biped = body.model, body.biped
    data = posed_data(biped, pose)
    mujoco.mj_crb(model, data)
    full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, full)
    legs = list(biped.channel_set.legs)
    out = []
    for role in machine.roles:
        if role in TRUNK_ROLES:
            hips = role_channels(f"stance_{_TRUNK_HIP[role]}", phase.stance, biped.channel_set)
            if not hips:
                continue
            inertia = _above(model, data, biped, hips)
            limit = sum(_limit(biped, legs, ch) for ch in hips)
            trunk = (biped.channel_set.index(role),)
            out.append((role, trunk, inertia, limit, _joint(model, biped, hips[0])))
            continue
        for ch in role_channels(role, phase.stance, biped.channel_set):
            dof = int(biped.channel_dof[ch])
            inertia = float(full[dof, dof])
            out.append((role, (ch,), inertia, _limit(biped, legs, ch), _joint(model, biped, ch)))
    return out


def _limit(biped, legs: list, ch: int) -> float:
    k = legs.index(ch)
    return float(max(abs(biped.torque_low[k]), abs(biped.torque_high[k])))


def _joint(model, biped, ch: int) -> str:
    import mujoco

    j = int(model.dof_jntid[biped.channel_dof[ch]])
    return mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j) or biped.channel_set.names[ch]


def _above(model, data, biped, hips) -> float:
    """[kg m^2] inertia about the first hip's axis of every body but the legs of ``hips`` (and the world)."""
    excluded = set()
    for ch in hips:
        body = int(model.jnt_bodyid[model.dof_jntid[biped.channel_dof[ch]]])
        while int(model.body_parentid[body]) != biped.root_body and body > 0:
            body = int(model.body_parentid[body])  # up to the leg's first body below the root's
        excluded.add(body)
    j = int(model.dof_jntid[biped.channel_dof[hips[0]]])
    axis, anchor = data.xaxis[j], data.xanchor[j]
    total = float(model.dof_armature[biped.channel_dof[hips[0]]])
    for b in range(1, model.nbody):
        up = b
        while up > 0 and up not in excluded:
            up = int(model.body_parentid[up])
        if up in excluded:
            continue
        rot = data.ximat[b].reshape(3, 3)
        own = axis @ rot @ np.diag(model.body_inertia[b]) @ rot.T @ axis
        arm = np.cross(axis, data.xipos[b] - anchor)
        total += float(own + model.body_mass[b] * arm @ arm)
    return total
