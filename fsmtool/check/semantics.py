"""Semantic checks of a Machine against itself and its model: names, successors, reachability, limits."""

from __future__ import annotations

import difflib
import math

from fsmtool.check.dimensions import TORSO_RANGE, check_dimensions, spatial_gains_missing
from fsmtool.check.reference import check_reference
from fsmtool.findings import Finding, error, locate, warning
from fsmtool.spec.machine import SPATIAL_ONLY_ROLES, Exit, Machine, Stance, played_roles, role_kind

# Plausibility (warnings): values the schema takes that look like another unit.
# A timed state longer than this looks like milliseconds: the shipped states last 0.18-1 s and a held
# pose is `exit: never`; `duration: 400` was meant as 0.4 s.
PLAUSIBLE_DURATION = 10.0  # [s]
# Under `units: degrees`, a gait (a state with a swing leg) whose every target is below this in size was
# written in radians: the swing thigh alone moves tens of degrees, and 1.6 is about pi/2.
RADIAN_SIZED = 1.6  # [deg, as written]

_SIDE = {Stance.LEFT: ("l", "r"), Stance.RIGHT: ("r", "l")}  # stance -> (stance side, swing side)


def check_machine(machine: Machine, units: str = "radians") -> list[Finding]:
    """Every semantic finding of ``machine`` (located through its SourceMap when it has one).

    ``units`` is the file's `units` (the Machine holds radians whatever the file said).
    """
    findings: list[Finding] = []
    findings += _check_names(machine)
    findings += _check_graph(machine)
    findings += _check_durations(machine)
    findings += _check_gains(machine)
    findings += _check_stances(machine)
    findings += _check_limits(machine)
    findings += check_dimensions(machine)
    findings += check_units(machine, units)
    findings += check_reference(machine)
    return findings


def check_units(machine: Machine, units: str = "radians") -> list[Finding]:
    """Warnings for durations and angles that look like the wrong unit, each with the likely unit."""
    return _durations_in_ms(machine) + (_radians_as_degrees(machine) if units == "degrees" else [])


def _durations_in_ms(machine: Machine) -> list[Finding]:
    out = []
    for i, state in enumerate(machine.states):
        seconds = state.duration
        if state.exit is Exit.NEVER or not PLAUSIBLE_DURATION < seconds < math.inf:
            continue
        out.append(warning(f"state '{state.name}' lasts {seconds:g} s: that looks like milliseconds "
                           f"(durations are in seconds); for {seconds:g} ms write "
                           f"duration: {seconds / 1000:g}",
                           "semantics.unit", _at(machine, f"/states/{i}/duration")))
    return out


def _radians_as_degrees(machine: Machine) -> list[Finding]:
    """A gait in a degrees file whose every target is radian-sized: one warning, at the largest."""
    written = [(abs(math.degrees(v)), math.degrees(v), i, role) for i, s in enumerate(machine.states)
               for role, v in s.targets.items()]
    if not any(s.stance is not Stance.BOTH for s in machine.states) or not written:
        return []
    size, value, i, role = max(written)
    if not 0 < size < RADIAN_SIZED:
        return []
    return [warning(f"every key-pose target is under {RADIAN_SIZED:g} in size (largest: {role} {value:.4g} "
                    f"in state '{machine.states[i].name}'): that looks like radians, but the file says "
                    f"units: degrees, so this is {value:.4g} deg; for radians write units: radians",
                    "semantics.unit", _at(machine, f"/states/{i}/targets/{role}"))]


def _at(machine: Machine, pointer: str, *, key: bool = False):
    return locate(machine.source, pointer, at_key=key)


def _rad(value: float) -> str:
    return f"{value:.4g} rad ({math.degrees(value):.4g} deg)"


def _check_names(machine: Machine) -> list[Finding]:
    out, first = [], {}
    for i, state in enumerate(machine.states):
        if state.name in first:
            loc = _at(machine, f"/states/{first[state.name]}/name")
            where = f" (first at line {loc.line})" if loc.line else f" (first is state {first[state.name]})"
            out.append(error(f"duplicate state name '{state.name}'{where}", "semantics.duplicate-state",
                             _at(machine, f"/states/{i}/name")))
        else:
            first[state.name] = i
    return out


def _suggest(word: str, names) -> str:
    match = difflib.get_close_matches(word, list(names), n=1, cutoff=0.6)
    return f"did you mean '{match[0]}'? " if match else ""


def _check_graph(machine: Machine) -> list[Finding]:
    """Successors and the initial state exist; every state is reached from the initial one."""
    out: list[Finding] = []
    names = [s.name for s in machine.states]
    listed = ", ".join(names)
    for i, state in enumerate(machine.states):
        if state.next is not None and state.next not in names:
            out.append(error(f"state '{state.name}' names successor '{state.next}', which does not exist; "
                             f"{_suggest(state.next, names)}states: {listed}", "semantics.unknown-successor",
                             _at(machine, f"/states/{i}/next")))
    initial = machine.initial_state
    if initial not in names:
        hint = _suggest(initial, names)
        out.append(error(f"initial state '{initial}' does not exist; {hint}states: {listed}",
                         "semantics.unknown-initial", _at(machine, "/initial")))
        return out
    reached = _reachable(machine)
    for i, state in enumerate(machine.states):
        if i not in reached:
            out.append(error(f"state '{state.name}' is never reached from initial state '{initial}'",
                             "semantics.unreachable-state", _at(machine, f"/states/{i}/name")))
    return out


def _reachable(machine: Machine) -> set[int]:
    """Indices of states reached from the initial one; with `symmetric`, across both mirrored halves.

    A state whose exit is `never` has no outgoing transition.
    """
    names = [s.name for s in machine.states]
    start = (names.index(machine.initial_state), False)
    seen, todo = {start}, [start]
    while todo:
        index, mirrored = todo.pop()
        state = machine.states[index]
        if state.exit is Exit.NEVER or (state.next is not None and state.next not in names):
            continue
        nxt = machine.successor_index(index)
        # Going back to an earlier (or the same) state starts the other, mirrored half of the cycle.
        node = (nxt, mirrored ^ (machine.symmetric and nxt <= index))
        if node not in seen:
            seen.add(node)
            todo.append(node)
    return {index for index, _ in seen}


def _check_durations(machine: Machine) -> list[Finding]:
    out = []
    for i, state in enumerate(machine.states):
        if state.exit is Exit.NEVER and state.duration > 0:
            continue  # a held pose: its duration is not used
        pointer = f"/states/{i}/duration"
        if 0 < state.duration < math.inf:
            continue
        if math.isinf(state.duration) and state.duration > 0 and pointer not in machine.source.values:
            problem = "has no duration"
        else:
            problem = f"has duration {state.duration:g} s"
        out.append(error(f"state '{state.name}' (exit {state.exit.value}) {problem}; it needs a finite "
                         "duration > 0 [s]", "semantics.duration", _at(machine, pointer)))
    return out


def _gain_tables(machine: Machine):
    yield "/gains", "machine", machine.gains
    for i, state in enumerate(machine.states):
        yield f"/states/{i}/gains", f"state '{state.name}'", state.gains


def _check_gains(machine: Machine) -> list[Finding]:
    """Gains are finite and >= 0, and every role a state drives has gains."""
    out = []
    for pointer, owner, table in _gain_tables(machine):
        for key, gains in table.items():
            for term in ("kp", "kd"):
                value = getattr(gains, term)
                if not (math.isfinite(value) and value >= 0):
                    out.append(error(f"{term} of '{key}' in {owner} is {value:g}; gains must be finite "
                                     "and >= 0", "semantics.gains", _at(machine, f"{pointer}/{key}/{term}")))
    lacking: dict[str, list[int]] = {}
    users: dict[str, int] = {}
    skip = SPATIAL_ONLY_ROLES if spatial_gains_missing(machine) else ()  # said once, by check_dimensions
    for i, state in enumerate(machine.states):
        for role in _driven_roles(machine, state.stance):
            if role in skip:
                continue
            users[role] = users.get(role, 0) + 1
            try:
                machine.gains_for(state, role)
            except KeyError:
                lacking.setdefault(role, []).append(i)
    everywhere: dict[str, list[str]] = {}  # kind -> roles lacking gains in every state that drives them
    for role, states in lacking.items():
        if len(states) == users[role]:
            everywhere.setdefault(role_kind(role), []).append(role)
            continue
        keys = _gain_keys_hint(role)
        for i in states:
            out.append(error(f"no gains for role '{role}' in state '{machine.states[i].name}': give {keys} "
                             "under the machine's or the state's gains", "semantics.gains",
                             _at(machine, f"/states/{i}/name")))
    for kind, roles in everywhere.items():
        keys = f"'{kind}'" if roles == [kind] else f"'{kind}' (or {', '.join(repr(r) for r in roles)})"
        out.append(error(f"no gains for {', '.join(roles)}: give {keys} under gains", "semantics.gains",
                         _at(machine, "/gains", key=True)))
    return out


def _gain_keys_hint(role: str) -> str:
    kind = role_kind(role)
    return f"'{kind}'" if kind == role else f"'{kind}' or '{role}'"


def _driven_roles(machine: Machine, stance: Stance) -> tuple[str, ...]:
    """Roles whose joints are servoed (the stance hip is not: it takes the torso torque)."""
    return played_roles(machine.roles, stance)


def _check_stances(machine: Machine) -> list[Finding]:
    """Double support has no swing leg: no swing targets, no swing-contact exit."""
    out = []
    for i, state in enumerate(machine.states):
        if state.stance is not Stance.BOTH:
            continue
        for role in state.targets:
            if role.startswith("swing_"):
                out.append(error(f"state '{state.name}' has stance 'both' (no swing leg) but targets "
                                 f"'{role}'; double support takes torso, stance_knee, stance_ankle",
                                 "semantics.stance",
                                 _at(machine, f"/states/{i}/targets/{role}", key=True)))
        if state.exit is Exit.SWING_CONTACT:
            out.append(error(f"state '{state.name}' has stance 'both' but exit 'swing_contact': there is no "
                             "swing foot to touch down; use timeout or never", "semantics.stance",
                             _at(machine, f"/states/{i}/exit")))
    return out


def _joint_of(role: str, stance_side: str, swing_side: str) -> str:
    leg, kind = role.split("_", 1)[0], role_kind(role)
    return f"{kind}_{stance_side if leg == 'stance' else swing_side}"


def _check_limits(machine: Machine) -> list[Finding]:
    """Every target within its joint's range (swing hip: relative to the torso); the torso in TORSO_RANGE."""
    from fsmtool.body.limits import channel_limits
    from fsmtool.body.problems import model_problems

    problems = model_problems(machine.model, machine.physics)
    if problems:
        return [error(message, "semantics.model", _at(machine, pointer)) for pointer, message in problems]
    limits = channel_limits(machine.model, machine.physics)
    out: list[Finding] = []
    for i, state in enumerate(machine.states):
        torso = state.targets.get("torso", 0.0)
        # as played: both sides where the state is mirrored (symmetric) or both legs carry
        sides = [("l", "r"), ("r", "l")] if machine.symmetric or state.stance is Stance.BOTH else \
            [_SIDE[state.stance]]
        for role, value in state.targets.items():
            pointer = f"/states/{i}/targets/{role}"
            if role in SPATIAL_ONLY_ROLES:
                continue  # a 3D body's roles: fsmtool.check.dimensions
            if role == "torso":
                lo, hi = TORSO_RANGE
                if not lo <= value <= hi:
                    out.append(error(f"torso target {_rad(value)} in state '{state.name}' is outside the "
                                     f"torso range [{lo:g}, {hi:g}] rad", "semantics.joint-limit",
                                     _at(machine, pointer)))
                continue
            if state.stance is Stance.BOTH and role.startswith("swing_"):
                continue  # reported by the stance check
            finding = _limit_finding(machine, limits, state.name, role, value, torso, sides, pointer)
            if finding is not None:
                out.append(finding)
    return out


def _limit_finding(machine, limits, state_name, role, value, torso, sides, pointer) -> Finding | None:
    for stance_side, swing_side in sides:
        joint = _joint_of(role, stance_side, swing_side)
        if joint not in limits:
            continue  # an unlimited joint (MuJoCo's limited="false")
        name, lo, hi = limits[joint]
        label = f"'{joint}'" if name == joint else f"'{name}' ({joint})"  # a bound model's joint, its channel
        angle = value - torso if role == "swing_hip" else value  # swing hip: world frame -> joint angle
        if lo <= angle <= hi:
            continue
        if role == "swing_hip":
            what = (f"swing_hip target {_rad(value)} with torso target {_rad(torso)} in state '{state_name}' "
                    f"puts joint {label} at {_rad(angle)}, outside its range")
        else:
            what = (f"{role} target {_rad(value)} in state '{state_name}' is outside the range of joint "
                    f"{label}")
        return error(f"{what} [{lo:g}, {hi:g}] rad", "semantics.joint-limit", _at(machine, pointer))
    return None
