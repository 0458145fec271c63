"""Findings of the transition NLP: a motion from one key pose to the next that the limits cannot fit."""

from __future__ import annotations

import numpy as np

from fsmtool.body.played import SIDE_LETTER as SIDE
from fsmtool.body.played import Phase, available_time, joint_pose, transition_time
from fsmtool.check.feasibility.dynamics import BOTH
from fsmtool.check.feasibility.limits import Limits
from fsmtool.findings import Finding, error, locate, warning
from fsmtool.spec.machine import Interpolation, Machine, Stance

_SLACK = 1e-3  # relative slack on the duration: IPOPT's tolerance, not a physical margin


def transition_mode(src: Stance, dst: Stance) -> str:
    """Which foot is planted while state ``dst`` moves the body from pose ``src``.

    The new state's stance foot; entering double support from one leg, the old stance foot (the other
    one is still landing); double support to double support, both feet.
    """
    if dst != Stance.BOTH:
        return SIDE[dst]
    return BOTH if src == Stance.BOTH else SIDE[src]


def _describe(engine, mode: str, binding, limits_v: np.ndarray) -> str:
    if binding is None:
        return "the joint limits together"
    kind, k = binding
    if kind == "ground":
        return "the swing foot's clearance above the ground"
    planted = engine.planted(mode)
    name = engine.names(mode)[k]
    joint_kind, _, side = name.rpartition("_") if mode != BOTH else (name, "", "")
    # the role too: an author thinks in stance and swing legs, the model in left and right
    if mode == BOTH:
        name = f"{joint_kind}s of both legs"
    else:
        name = f"{'stance' if side == mode else 'swing'} {joint_kind} {name}"
    if kind == "velocity":
        return f"{name}: velocity limit {limits_v[k]:g} rad/s"
    if kind == "torque":
        return f"{name}: torque limit {planted.torque[k]:g} N m"
    return f"{name}: joint range {planted.lower[k]:g} to {planted.upper[k]:g} rad"


def check_transition(engine, machine: Machine, src: Phase, dst: Phase, limits: Limits,
                     pointer: str | None = None, switch: bool = False) -> list[Finding]:
    """Is there a trajectory from rest at ``src``'s key pose through ``dst``'s in the time it is given?

    The time is transition_time's; at a ``switch`` between machines, always ``dst``'s duration.
    """
    mode = transition_mode(src.stance, dst.stance)
    if engine.spatial and mode == BOTH:
        return []  # a 3D double support is not reduced (engine.SpatialEngine): its static checks only
    planted = engine.planted(mode)
    start = engine.reduced(joint_pose(src.state, src.stance, spatial=engine.spatial), mode)
    end = engine.reduced(joint_pose(dst.state, dst.stance, spatial=engine.spatial), mode)
    start, end = np.clip(start, planted.lower, planted.upper), np.clip(end, planted.lower, planted.upper)
    velocity = np.array([limits.velocity_of(name) for name in planted.names])
    if np.max(np.abs(end - start)) < 1e-6:
        return []
    blend = machine.interpolation == Interpolation.LINEAR and not switch
    duration = available_time(dst.state) if switch else transition_time(machine, src, dst)
    floor = -limits.ground_tolerance
    if mode != BOTH:  # a pose already below the floor is reported by the static check, not here
        heights = [float(np.min(np.array(planted.swing_sole(x))[1])) for x in (start, end)]
        floor = min([0.0, *heights]) - limits.ground_tolerance
    if engine.profile(mode).feasible(start, end, velocity, floor, duration):
        return []  # a smooth motion over the whole time already keeps every limit
    t_lower = max(float(np.max(np.abs(end - start) / velocity)), 1e-3)
    nlp = engine.nlp(mode)
    guess = max(1.5 * t_lower, min(duration, 1.0))
    result = nlp.solve(start, end, velocity, floor, t_lower, guess)
    # The problem is not convex: before calling a motion too slow (or giving up), start IPOPT elsewhere
    # and keep the shortest answer, so that an error rests on more than one local optimum.
    for retry in (1.5 * t_lower + 0.05, 2 * guess + 0.2):
        if result.solved and result.min_time <= duration * (1 + _SLACK):
            break
        other = nlp.solve(start, end, velocity, floor, t_lower, retry)
        if other.solved and (not result.solved or other.min_time < result.min_time):
            result = other
    bound = src if blend else dst  # the state whose duration is too short
    location = locate(machine.source, pointer or f"/states/{bound.index}/duration")
    name = (f"state {src.label}: blend to {dst.label}" if blend
            else f"state {dst.label}: transition from {src.label}")
    if not result.solved:
        if t_lower > duration * (1 + _SLACK):
            k = int(np.argmax(np.abs(end - start) / velocity))
            why = _describe(engine, mode, ("velocity", k), velocity)
            return [error(f"{name} needs at least {t_lower:.3g} s ({why}), has {duration:.3g} s",
                          "feasibility.transition-too-fast", location)]
        return [warning(f"{name}: the trajectory optimisation found no answer ({result.status}); "
                        "feasibility not decided", "feasibility.undecided", location)]
    if result.min_time > duration * (1 + _SLACK):
        return [error(f"{name} needs at least {result.min_time:.3g} s "
                      f"({_describe(engine, mode, result.binding, velocity)}), has {duration:.3g} s",
                      "feasibility.transition-too-fast", location)]
    return []
