"""A gain search as frozen data: the machine, its free parameters by path, the objective's terms, scenarios.

A parameter path names one number of a machine or composite in words, not file positions:
``gains.knee.kp``, ``balance.cv``, ``states.lift.duration``, ``states.lift.targets.swing_hip``,
``states.reach.gains.hip.kd``, ``states.reach.balance.cd``; a composite's own numbers
``schedule.1.durations.from``, ``schedule.1.gain_scale.to``, ``schedule.2.gains.knee.kp``. A ``*`` stands
for every name at its place (``gains.*.*``: every default gain). This module resolves such paths on a
spec, reads and replaces their values (stdlib only: it knows nothing of files or physics).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from fsmtool.spec.composite import Composite, Ramp
from fsmtool.spec.machine import ALL_GAIN_KEYS, BALANCE_KEYS, Balance, Gains, Machine, role_kind
from fsmtool.spec.model import is_spatial
from fsmtool.spec.numbers import Scale, default_scale, is_angle, limits_of
from fsmtool.spec.scenario import Scenario
from fsmtool.spec.settings import DEFAULT_RANGE, DEFAULTS, DRIFT_ALLOWANCE, METHODS, TERMS
from fsmtool.spec.source import SourceMap


class PathError(ValueError):
    """A parameter path that names nothing in the spec (the message says what is there instead)."""


@dataclass(frozen=True)
class Parameter:
    """One searched number: its resolved path, start value, bounds and scale."""

    path: str
    start: float
    low: float
    high: float
    scale: Scale


@dataclass(frozen=True)
class Term:
    """One weighted term of the objective; ``target`` [m/s] for speed, ``allowance`` [m] for distance."""

    name: str
    weight: float
    target: float | None = None
    allowance: float = DRIFT_ALLOWANCE


@dataclass(frozen=True)
class ScenarioRef:
    """A scenario of a set: its file as the search names it (``flat``: level ground) and its spec."""

    path: str
    scenario: Scenario


@dataclass(frozen=True)
class ScenarioDraw:
    """A set's drawn entry: ``count`` random scenarios of ``distribution`` (a fsmtool.perturb.draws
    distribution), drawn afresh each generation; ``path`` is how records name them (``courses[0]``)."""

    path: str
    count: int
    distribution: object  # CourseDistribution or PushDistribution (frozen, with draw(seeds, name))


@dataclass(frozen=True)
class Search:
    """What to search, how to score it and how long; defaults are the command line's."""

    name: str
    machine_path: str  # as the search file names it (relative to the search file)
    machine: Machine | Composite
    parameters: tuple[Parameter, ...]  # empty: every default gain, within a factor of 4 (today's search)
    terms: tuple[Term, ...]  # empty: the command line's guarded effort objective
    training: tuple[ScenarioRef | ScenarioDraw, ...]
    heldout: tuple[ScenarioRef | ScenarioDraw, ...] = ()
    method: str = DEFAULTS["method"]
    generations: int = DEFAULTS["generations"]
    population: int = DEFAULTS["population"]
    sigma: float = DEFAULTS["sigma"]
    duration: float = DEFAULTS["duration"]  # [s] each evaluation run
    seed: int = DEFAULTS["seed"]
    holdout_every: int = DEFAULTS["holdout_every"]  # [generations]
    quantile: float | None = None  # the cost over the scenarios: None their mean, else this quantile
    description: str = ""
    version: int = 1
    source: SourceMap = SourceMap()


# -- paths ----------------------------------------------------------------------------------------------
_PARTS = {"gains": ("kp", "kd"), "balance": ("cd", "cv"), "ramp": ("from", "to")}


def split(path: str) -> list[str]:
    """A path's tokens, where no name holds a dot (tokens() knows the spec's state names)."""
    return path.split(".")


def tokens(spec, path: str) -> list[str]:
    """``path``'s tokens in ``spec``: a state's name is one token even where it holds a dot
    (``states.li.ft.duration`` of a state 'li.ft'); the longest state name that fits is taken."""
    if isinstance(spec, Machine) and path.startswith("states."):
        rest = path[len("states."):]
        fits = [s.name for s in spec.states if rest == s.name or rest.startswith(f"{s.name}.")]
        if fits:
            name = max(fits, key=len)
            tail = rest[len(name) + 1:]
            return ["states", name, *(tail.split(".") if tail else [])]
    return split(path)


def choices(spec, tokens: list[str]) -> list[str]:
    """The names that may follow ``tokens`` on a path into ``spec`` (what a ``*`` there expands to)."""
    if isinstance(spec, Composite):
        return _composite_choices(spec, tokens)
    return _machine_choices(spec, tokens)


def _machine_choices(machine: Machine, tokens: list[str]) -> list[str]:
    depth, head = len(tokens), tokens[:1]
    if depth == 0:
        return ["gains", "balance", "states"]
    if head == ["gains"]:
        return list(machine.gains) if depth == 1 else list(_PARTS["gains"]) if depth == 2 else []
    if head == ["balance"]:
        return _balance_parts(machine) if depth == 1 else []
    if depth == 1:
        return [s.name for s in machine.states]
    state = next((s for s in machine.states if s.name == tokens[1]), None)
    if state is None:
        return []
    if depth == 2:
        return (["duration"] if math.isfinite(state.duration) else []) + ["targets", "gains", "balance"]
    what = tokens[2]
    if what == "targets":
        return list(state.targets) if depth == 3 else []
    if what == "gains":
        return list(state.gains) if depth == 3 else list(_PARTS["gains"]) if depth == 4 else []
    if what == "balance":
        return _balance_parts(machine) if depth == 3 else []
    return []


def _balance_parts(machine: Machine) -> list[str]:
    """cd and cv, and on a 3D body their coronal pair."""
    return list(BALANCE_KEYS if is_spatial(machine.model) else _PARTS["balance"])


def _composite_choices(composite: Composite, tokens: list[str]) -> list[str]:
    depth = len(tokens)
    if depth == 0:
        return ["schedule"]
    if depth == 1:
        return [str(i) for i in range(len(composite.segments))]
    if not tokens[1].isdigit() or int(tokens[1]) >= len(composite.segments):
        return []
    segment = composite.segments[int(tokens[1])]
    if depth == 2:
        present = [k for k in ("durations", "gain_scale") if getattr(segment, k) is not None]
        return present + (["gains"] if segment.gains else [])
    if tokens[2] in ("durations", "gain_scale"):
        return list(_PARTS["ramp"]) if depth == 3 else []
    if tokens[2] == "gains":
        return list(segment.gains) if depth == 3 else list(_PARTS["gains"]) if depth == 4 else []
    return []


def _allowed(spec, tokens: list[str], token: str) -> bool:
    """Whether ``token`` may follow ``tokens``: a listed name, or a state gain override to add."""
    if token in choices(spec, tokens):
        return True
    # a state may get an override of any gain key it inherits (searched from the inherited value)
    return (isinstance(spec, Machine) and len(tokens) == 3 and tokens[2] == "gains" and token in ALL_GAIN_KEYS
            and _inherited_gains(spec, tokens[1], token) is not None)


def expand(spec, pattern: str) -> list[str]:
    """Every concrete path ``pattern`` names in ``spec`` (each ``*`` expanded); PathError when none."""
    found: list[list[str]] = [[]]
    for token in tokens(spec, pattern):
        nxt = []
        for prefix in found:
            if token == "*":
                names = choices(spec, prefix)
            else:
                names = [token] if _allowed(spec, prefix, token) else []
            nxt.extend([*prefix, name] for name in names)
        if not nxt:
            raise PathError(_unknown(spec, found[0], token))
        found = nxt
    leaves = [p for p in found if not choices(spec, p) and _is_leaf(p)]
    if not leaves:
        raise PathError(f"'{pattern}' names no number; it goes on with one of: "
                        f"{', '.join(choices(spec, found[0]))}")
    return [".".join(p) for p in leaves]


def _is_leaf(tokens: list[str]) -> bool:
    return tokens[-1] in ("kp", "kd", *BALANCE_KEYS, "from", "to", "duration") or (
        len(tokens) == 4 and tokens[2] == "targets")


def _unknown(spec, prefix: list[str], token: str) -> str:
    where = ".".join(prefix) or "the top level"
    there = choices(spec, prefix)
    listed = ", ".join(there) if there else "nothing to search"
    return f"no '{token}' at {where}; there: {listed}"


def _inherited_gains(machine: Machine, state_name: str, key: str) -> Gains | None:
    state = next((s for s in machine.states if s.name == state_name), None)
    if state is None:
        return None
    kind = role_kind(key)
    for table in (state.gains, machine.gains):
        for k in (key, kind):
            if k in table:
                return table[k]
    return None


def value_at(spec, path: str) -> float:
    """The number ``path`` names (a state gain override it lacks: the value it inherits)."""
    t = tokens(spec, path)
    if isinstance(spec, Composite):
        segment = spec.segments[int(t[1])]
        if t[2] == "gains":
            return float(getattr(segment.gains[t[3]], t[4]))
        ramp = getattr(segment, t[2])
        return float(ramp.start if t[3] == "from" else ramp.end)
    if t[0] == "gains":
        return float(getattr(spec.gains[t[1]], t[2]))
    if t[0] == "balance":
        return float(getattr(spec.balance, t[1]))
    state = spec.state(t[1])
    if t[2] == "duration":
        return float(state.duration)
    if t[2] == "targets":
        return float(state.targets[t[3]])
    if t[2] == "gains":
        return float(getattr(_inherited_gains(spec, t[1], t[3]), t[4]))
    return float(getattr(spec.balance_for(state), t[3]))


def with_values(spec, values: dict[str, float]):
    """``spec`` with each path of ``values`` set to its number."""
    for path, value in values.items():
        spec = _set(spec, tokens(spec, path), float(value))
    return spec


def _set(spec, t: list[str], value: float):
    if isinstance(spec, Composite):
        index = int(t[1])
        segment = spec.segments[index]
        if t[2] == "gains":
            gains = dict(segment.gains)
            gains[t[3]] = replace(gains[t[3]], **{t[4]: value})
            segment = replace(segment, gains=gains)
        else:
            ramp = getattr(segment, t[2])
            ramp = Ramp(value, ramp.end) if t[3] == "from" else Ramp(ramp.start, value)
            segment = replace(segment, **{t[2]: ramp})
        segments = list(spec.segments)
        segments[index] = segment
        return replace(spec, segments=tuple(segments))
    if t[0] == "gains":
        gains = dict(spec.gains)
        gains[t[1]] = replace(gains[t[1]], **{t[2]: value})
        return replace(spec, gains=gains)
    if t[0] == "balance":
        return replace(spec, balance=replace(spec.balance, **{t[1]: value}))
    index = spec.state_index(t[1])
    state = spec.states[index]
    if t[2] == "duration":
        state = replace(state, duration=value)
    elif t[2] == "targets":
        state = replace(state, targets={**state.targets, t[3]: value})
    elif t[2] == "gains":
        gains = dict(state.gains)
        gains[t[3]] = replace(_inherited_gains(spec, t[1], t[3]), **{t[4]: value})
        state = replace(state, gains=gains)
    else:
        balance = state.balance if state.balance is not None else spec.balance
        state = replace(state, balance=replace(balance, **{t[3]: value}))
    states = list(spec.states)
    states[index] = state
    return replace(spec, states=tuple(states))


def pointer(spec, path: str) -> str:
    """The JSON pointer of ``path``'s value in the spec's file (states by index)."""
    t = tokens(spec, path)
    if isinstance(spec, Machine) and t[0] == "states":
        t = ["states", str(spec.state_index(t[1])), *t[2:]]
    return "/" + "/".join(t)


__all__ = ["Balance", "DEFAULTS", "DEFAULT_RANGE", "DRIFT_ALLOWANCE", "METHODS", "TERMS", "Parameter",
           "PathError", "Scale", "ScenarioRef", "Search", "Term", "default_scale", "is_angle", "limits_of"]
