"""Machine files: YAML -> schema -> Machine spec (the checks run above, on it), and Machine -> YAML text."""

from __future__ import annotations

import copy
import json
import math

from fsmtool.errors import MachineError
from fsmtool.findings import Finding, Severity, error, locate
from fsmtool.load.analysis import build_analysis, dump_analysis
from fsmtool.load.loaded import Loaded, usable
from fsmtool.load.model import build_model_ref, build_physics, dump_lines
from fsmtool.load.schema import sort_findings, subject, validate_against_schema
from fsmtool.load.yamlsafe import read_yaml
from fsmtool.spec.limits import MAX_ANGLE, MAX_ANGLE_DEG, MAX_BALANCE, MAX_BALANCE_DEG, finite_within
from fsmtool.spec.machine import (
    ALL_GAIN_KEYS,
    ALL_ROLES,
    BALANCE_KEYS,
    ROLES,
    Balance,
    Exit,
    Gains,
    Interpolation,
    Machine,
    Stance,
    State,
    played_roles,
    roles_for,
)
from fsmtool.spec.model import is_spatial
from fsmtool.spec.source import SourceMap

SCHEMA = "machine"


def roles_of(stance: Stance, roles: tuple[str, ...] = ROLES) -> tuple[str, ...]:
    """The roles a state with ``stance`` targets: no swing roles in double support."""
    return played_roles(roles, stance)


def load_machine_data(data, source: SourceMap) -> Loaded:
    """Schema findings of parsed machine data, and the Machine built for the semantic checks.

    The build goes on after schema errors that are local to one number (a duration, a target, a gain, a
    balance term: the build uses a placeholder there, its spec is withheld, and semantic findings at those
    pointers are moot) or that are unknown keys (ignored by the build). Any other schema error stops at
    the schema findings: there is nothing to check.
    """
    findings = validate_against_schema(data, SCHEMA, source)
    findings = sort_findings(findings + _radian_bounds(data, source))
    repaired = _repair(data, findings)
    if repaired is None:
        return Loaded(None, tuple(findings))
    data, patched = repaired
    machine = build_machine(data, source)
    moot = frozenset(patched | _misspelt_durations(findings))
    return Loaded(None if patched else machine, tuple(findings), draft=machine,
                  units=data.get("units", "radians"), moot=moot)


# Numbers whose schema bound is in degrees (the larger unit): (key, leaves, bound in radians, in degrees).
_ANGULAR = (("targets", ALL_ROLES, MAX_ANGLE, MAX_ANGLE_DEG, "rad", "a full turn"),
            ("balance", BALANCE_KEYS, MAX_BALANCE, MAX_BALANCE_DEG, "rad per m or m/s", "the feedback bound"))


def _radian_bounds(data, source: SourceMap) -> list[Finding]:
    """A radians file's key-pose angles and balance gains held to the schema's bounds in radians."""
    if not isinstance(data, dict) or data.get("units", "radians") != "radians":
        return []
    states = data.get("states") if isinstance(data.get("states"), list) else []
    blocks = [([], data)] + [(["states", i], s) for i, s in enumerate(states) if isinstance(s, dict)]
    findings = []
    for path, block in blocks:
        for key, leaves, bound, bound_deg, unit, what in _ANGULAR:
            values = block.get(key)
            for leaf in leaves if isinstance(values, dict) else ():
                value = values.get(leaf)
                if not finite_within(value, -bound_deg, bound_deg) or finite_within(value, -bound, bound):
                    continue  # not a number in the schema's range (the schema says so), or within
                rule, op = ("schema.maximum", "<=") if value > 0 else ("schema.minimum", ">=")
                pointer = "/" + "/".join(str(p) for p in [*path, key, leaf])
                findings.append(error(
                    f"{subject([*path, key, leaf], data)} must be {op} {math.copysign(bound, value):.4g} "
                    f"{unit} ({what}, {bound_deg:g} in degrees); got {value:g} (this file is in radians: "
                    "for degrees say units: degrees)", rule, locate(source, pointer)))
    return findings


# Number leaves a schema error may be about without stopping the semantic checks, and their placeholders.
_PLACEHOLDERS = {"duration": 1.0, "kp": 0.0, "kd": 0.0, **{key: 0.0 for key in BALANCE_KEYS}}


def _repair(data, findings: list[Finding]):
    """(data with placeholders at the pointers of local schema errors, those pointers), or None."""
    patched: set[str] = set()
    for f in findings:
        if f.rule == "schema.unknown-key":
            continue
        parts = f.location.json_path.split("/")
        leaf, parent = parts[-1], parts[-2] if len(parts) > 2 else ""
        if f.rule == "schema.required" or not (leaf in _PLACEHOLDERS or parent == "targets"):
            return None
        patched.add(f.location.json_path)
    if not patched:
        return data, patched
    data = copy.deepcopy(data)
    for pointer in patched:
        *steps, leaf = pointer.split("/")[1:]
        node = data
        for step in steps:
            node = node[int(step)] if isinstance(node, list) else node[step]
        node[leaf] = _PLACEHOLDERS.get(leaf, 0.0)
    return data, patched


def _misspelt_durations(findings: list[Finding]) -> set[str]:
    """Duration pointers of states whose unknown key is a misspelt 'duration' (reported once, as a typo)."""
    return {f.location.json_path.rsplit("/", 1)[0] + "/duration" for f in findings
            if f.rule == "schema.unknown-key" and "did you mean 'duration'?" in f.message}


def load_machine(path) -> Machine:
    """The Machine of file ``path`` as loaded, not checked (fsmtool/cli/checked.py chains the checks);
    MachineError carrying every error finding of loading it."""
    data, source, findings = read_yaml(path)
    if data is None and findings:
        raise MachineError([f for f in findings if f.severity is Severity.ERROR])
    loaded = load_machine_data(data, source).after(findings)
    return usable(loaded.spec, loaded.findings)


def build_machine(data: dict, source: SourceMap | None = None) -> Machine:
    """A Machine from schema-valid data; angles converted to radians."""
    scale = math.pi / 180.0 if data.get("units", "radians") == "degrees" else 1.0
    balance = _balance(data.get("balance") or {}, Balance(), scale)
    model = build_model_ref(data.get("model"), source, scale)
    states = tuple(_state(s, balance, scale, roles_for(model)) for s in data["states"])
    return Machine(
        name=data["name"],
        states=states,
        gains=_gains(data.get("gains")),
        model=model,
        physics=build_physics(data.get("physics")),
        description=data.get("description", ""),
        version=data["version"],
        symmetric=data.get("symmetric", False),
        interpolation=Interpolation(data.get("interpolation", "hold")),
        balance=balance,
        initial=data.get("initial"),
        limits=data.get("feasibility") or {},
        analysis=build_analysis(data.get("analysis")),
        source=source if source is not None else SourceMap(),
    )


def _state(raw: dict, balance: Balance, scale: float, model_roles: tuple[str, ...]) -> State:
    stance = Stance(raw["stance"]) if "stance" in raw else Stance.LEFT
    given = raw.get("targets") or {}
    # Every applicable role is spelt out (missing ones are 0); swing roles given in double support, and 3D
    # roles given for a planar body, are kept so that the semantic checks can point at them.
    roles = [r for r in ALL_ROLES if r in roles_of(stance, model_roles) or r in given]
    return State(
        name=raw["name"],
        duration=float(raw.get("duration", math.inf)),  # only an exit `never` may omit it
        exit=Exit(raw.get("exit", "timeout")),
        stance=stance,
        targets={r: float(given.get(r, 0.0)) * scale for r in roles},
        next=raw.get("next"),
        gains=_gains(raw.get("gains")),
        balance=_balance(raw["balance"], balance, scale) if "balance" in raw else None,
    )


def _gains(raw: dict | None) -> dict[str, Gains]:
    # only the schema's keys: an unknown key (a finding already) is ignored by the build, whatever it holds
    return {key: Gains(float(g["kp"]), float(g["kd"])) for key, g in (raw or {}).items()
            if key in ALL_GAIN_KEYS}


def _balance(raw: dict, inherited: Balance, scale: float) -> Balance:
    """A balance block; a missing key inherits ``inherited`` (already in radians)."""
    return Balance(**{key: raw[key] * scale if key in raw else getattr(inherited, key)
                      for key in BALANCE_KEYS})


# -- writing --------------------------------------------------------------------------------------------
def _scalar(value) -> str:
    """A YAML scalar that fsmtool's reader reads back as exactly ``value``."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(float(value))  # a float subclass (numpy's float64) would repr as 'np.float64(...)'
    if isinstance(value, int):
        return str(value)
    return json.dumps(value, ensure_ascii=False)  # a JSON string is a YAML double-quoted scalar


def _flow(mapping) -> str:
    items = (f"{k}: {_flow(v) if isinstance(v, dict) else _scalar(v)}" for k, v in mapping.items())
    return "{" + ", ".join(items) + "}"


def _gain_lines(gains, indent: str) -> list[str]:
    ordered = [k for k in ALL_GAIN_KEYS if k in gains] + [k for k in gains if k not in ALL_GAIN_KEYS]
    return [f"{indent}{k}: {_flow({'kp': gains[k].kp, 'kd': gains[k].kd})}" for k in ordered]


def _balance_fields(balance: Balance, spatial: bool) -> dict[str, float]:
    """A balance block's keys as written: the coronal ones only for a 3D body (or where they are set)."""
    keys = BALANCE_KEYS if spatial or balance.cd_lateral or balance.cv_lateral else BALANCE_KEYS[:2]
    return {key: getattr(balance, key) for key in keys}


def dump_machine(machine: Machine, folder: str | None = None) -> str:
    """YAML text (radians) that loads back to a Machine equal to ``machine`` (its SourceMap aside).

    ``folder``: where the text will be written, so that a bound model's MJCF path still points at it."""
    lines = [
        "version: " + _scalar(machine.version),
        "name: " + _scalar(machine.name),
        "description: " + _scalar(machine.description),
        *dump_lines(machine.model, machine.physics, folder),
        "units: radians",
        "symmetric: " + _scalar(machine.symmetric),
        "interpolation: " + machine.interpolation.value,
        "balance: " + _flow(_balance_fields(machine.balance, is_spatial(machine.model))),
    ]
    if machine.initial is not None:
        lines.append("initial: " + _scalar(machine.initial))
    if machine.limits:
        lines.append("feasibility: " + _flow(dict(machine.limits)))
    lines += dump_analysis(machine.analysis)
    if machine.gains:
        lines += ["gains:"] + _gain_lines(machine.gains, "  ")
    lines.append("states:")
    for state in machine.states:
        lines.append("  - name: " + _scalar(state.name))
        if not (math.isinf(state.duration) and state.duration > 0):
            lines.append("    duration: " + _scalar(state.duration))
        lines.append("    exit: " + state.exit.value)
        lines.append("    stance: " + state.stance.value)
        lines.append("    targets: " + _flow(dict(state.targets)))
        if state.next is not None:
            lines.append("    next: " + _scalar(state.next))
        if state.gains:
            lines += ["    gains:"] + _gain_lines(state.gains, "      ")
        if state.balance is not None:
            lines.append("    balance: " + _flow(_balance_fields(state.balance, is_spatial(machine.model))))
    return "\n".join(lines) + "\n"
