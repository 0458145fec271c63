"""Composite files: YAML -> schema -> referenced machines loaded from their own files -> Composite spec."""

from __future__ import annotations

import os
from pathlib import Path

from fsmtool.findings import Finding, Severity, error, locate, quote
from fsmtool.load.analysis import build_analysis
from fsmtool.load.loaded import Loaded, Part, part_of
from fsmtool.load.machine import load_machine_data
from fsmtool.load.schema import sort_findings, suggest, validate_against_schema
from fsmtool.load.yamlsafe import read_yaml
from fsmtool.reading import examine, identity
from fsmtool.spec.composite import Composite, Ramp, Segment, SwitchRule
from fsmtool.spec.machine import ALL_GAIN_KEYS, Gains
from fsmtool.spec.source import SourceMap

SCHEMA = "composite"


def load_composite_data(data, source: SourceMap) -> Loaded:
    """Schema and referenced machines (their findings point into their own files); the Composite when
    nothing is wrong so far. Its schedule, and its machines' semantics, are for the checks (``parts``)."""
    findings = validate_against_schema(data, SCHEMA, source)
    if any(f.rule != "schema.unknown-key" for f in findings):
        return Loaded(None, tuple(findings))
    base = Path(source.path).parent if source.path else Path.cwd()
    parts: dict[tuple, Part | None] = {}
    segments = []
    for index, raw in enumerate(data["schedule"]):
        pointer = f"/schedule/{index}/machine"
        # Read through the path as joined, so findings in it read like the composite's own path.
        path = base / raw["machine"]
        key = identity(path)  # never Path.resolve(): it raises on a symlink loop
        if key not in parts:
            parts[key] = _referenced_machine(path, raw["machine"], source, pointer, findings)
        machine = parts[key].spec if parts[key] is not None else None
        if machine is None:
            continue
        segments.append(_segment(machine, raw))
    named = tuple(part for part in parts.values() if part is not None)
    if any(f.severity is Severity.ERROR for f in findings):
        return Loaded(None, tuple(sort_findings(findings)), parts=named)
    composite = Composite(name=data["name"], segments=tuple(segments),
                          description=data.get("description", ""), version=data["version"],
                          source=source, analysis=build_analysis(data.get("analysis")))
    return Loaded(composite, tuple(sort_findings(findings)), parts=named)


def _segment(machine, raw: dict) -> Segment:
    return Segment(
        machine=machine,
        path=raw["machine"],
        until=raw.get("until"),
        switch=SwitchRule(raw.get("switch", "cycle_end")),
        durations=_ramp(raw.get("durations")),
        gain_scale=_ramp(raw.get("gain_scale")),
        gains={k: Gains(float(v["kp"]), float(v["kd"])) for k, v in (raw.get("gains") or {}).items()
               if k in ALL_GAIN_KEYS},  # an unknown key is a finding already, ignored by the build
        heading=float(raw.get("heading", 0.0)),
    )


MAX_SCANNED = 1000  # files of the composite's folder a "not found" message looks through for a near name


def _referenced_machine(path: Path, written: str, source: SourceMap, pointer: str,
                        findings: list[Finding]) -> Part | None:
    """The machine file a segment names as loaded, or None with a finding at the segment's line saying
    why it could not be read as one.

    Another file's content is never quoted here: a file that is not a machine (not a mapping with
    `states`) is reported as such, without its findings, which would quote it.
    """
    where = locate(source, pointer)
    named = f"machine file {quote(written)}"
    problem = examine(path)
    if problem is not None and problem.reason == "missing":
        findings.append(error(f"{named} not found ({quote(str(path), 120)} {problem.message})"
                              f"{_siblings(path, written, source)}", "composite.missing-machine", where))
        return None
    if problem is not None:
        rule = "composite.not-a-file" if problem.reason == "not-a-file" else "composite.unreadable-machine"
        findings.append(error(f"{named} {problem.message}", rule, where))
        return None
    data, machine_source, parse_findings = read_yaml(path)
    if data is None:
        findings.extend(parse_findings)
        findings.append(error(f"{named} cannot be read as YAML (see its own findings)",
                              "composite.invalid-machine", where))
        return None
    if isinstance(data, dict) and data.get("kind") == "composite":
        findings.append(error(f"{quote(written)} is a composite; a composite schedules machines, not other "
                              "composites (list its segments here instead)", "composite.nested", where))
        return None
    if not isinstance(data, dict) or "states" not in data:
        held = "a mapping without 'states'" if isinstance(data, dict) else _kind_of_value(data)
        findings.append(error(f"{named} is not a machine file: it holds {held}, not a mapping with "
                              "'states'", "composite.invalid-machine", where))
        return None
    findings.extend(parse_findings)
    invalid = error(f"{named} is invalid (its errors are listed at its own lines)",
                    "composite.invalid-machine", where)
    return part_of(load_machine_data(data, machine_source), invalid, findings)


def _kind_of_value(data) -> str:
    """What a parsed file holds, without a word of its content."""
    if isinstance(data, bool):
        return "a boolean"
    kinds = {str: "a string", list: "a list", int: "a number", float: "a number", type(None): "nothing"}
    return kinds.get(type(data), "a value")


def _siblings(path: Path, written: str, source: SourceMap) -> str:
    """"; did you mean 'walk.yaml'?" when the segment names a file in the composite's own folder: never a
    list of what a folder holds (a path into someone else's folder must not show its file names)."""
    try:
        home = Path(source.path).parent if source.path else Path.cwd()
        if os.path.realpath(path.parent) != os.path.realpath(home):  # realpath: no error on a loop
            return ""
        siblings = []
        with os.scandir(path.parent) as entries:
            for entry in entries:
                if len(siblings) >= MAX_SCANNED:
                    break
                if entry.name.endswith(".yaml"):
                    siblings.append(entry.name)
    except (OSError, ValueError):  # ValueError: a NUL in the path
        return ""
    return suggest(Path(written).name, sorted(siblings))


def _ramp(raw) -> Ramp | None:
    return None if raw is None else Ramp(float(raw["from"]), float(raw["to"]))
