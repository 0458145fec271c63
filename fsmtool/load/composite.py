"""Composite files: YAML -> schema -> referenced machines loaded from their own files -> Composite spec."""

from __future__ import annotations

from pathlib import Path

from fsmtool.findings import Finding, Severity, error, locate
from fsmtool.load.machine import check_machine_data
from fsmtool.load.schema import sort_findings, suggest, validate_against_schema
from fsmtool.load.yamlsafe import read_yaml
from fsmtool.spec.composite import Composite, Ramp, Segment, SwitchRule
from fsmtool.spec.machine import Gains
from fsmtool.spec.source import SourceMap

SCHEMA = "composite"


def check_composite_data(data, source: SourceMap) -> tuple[Composite | None, list[Finding]]:
    """Schema, referenced machines (their findings point into their own files) and schedule checks."""
    from fsmtool.check.composite import check_composite

    findings = validate_against_schema(data, SCHEMA, source)
    if any(f.rule != "schema.unknown-key" for f in findings):
        return None, findings
    base = Path(source.path).parent if source.path else Path.cwd()
    machines: dict[Path, object] = {}
    segments = []
    for index, raw in enumerate(data["schedule"]):
        pointer = f"/schedule/{index}/machine"
        # Read through the path as joined, so findings in it read like the composite's own path.
        path = base / raw["machine"]
        key = path.resolve()
        if key not in machines:
            machines[key] = _referenced_machine(path, raw["machine"], source, pointer, findings)
        machine = machines[key]
        if machine is None:
            continue
        segments.append(Segment(
            machine=machine,
            path=raw["machine"],
            until=raw.get("until"),
            switch=SwitchRule(raw.get("switch", "cycle_end")),
            durations=_ramp(raw.get("durations")),
            gain_scale=_ramp(raw.get("gain_scale")),
            gains={k: Gains(float(v["kp"]), float(v["kd"])) for k, v in (raw.get("gains") or {}).items()},
        ))
    if any(f.severity is Severity.ERROR for f in findings):
        return None, sort_findings(findings)
    composite = Composite(name=data["name"], segments=tuple(segments),
                          description=data.get("description", ""), version=data["version"],
                          source=source)
    return composite, sort_findings(findings + check_composite(composite))


def _referenced_machine(path: Path, written: str, source: SourceMap, pointer: str,
                        findings: list[Finding]):
    """The Machine a segment names, or None with a finding saying why not."""
    where = locate(source, pointer)
    if not path.is_file():
        siblings = sorted(p.name for p in path.parent.glob("*.yaml")) if path.parent.is_dir() else []
        hint = suggest(Path(written).name, siblings)
        listing = f"; files there: {', '.join(siblings)}" if siblings else ""
        findings.append(error(f"machine file '{written}' not found (looked for {path}){hint}{listing}",
                              "composite.missing-machine", where))
        return None
    data, machine_source, parse_findings = read_yaml(path)
    findings.extend(parse_findings)
    if data is None:
        return None
    if isinstance(data, dict) and data.get("kind") == "composite":
        findings.append(error(f"'{written}' is a composite; a composite schedules machines, not other "
                              "composites (list its segments here instead)", "composite.nested", where))
        return None
    machine, machine_findings = check_machine_data(data, machine_source)
    findings.extend(machine_findings)
    if machine is None or any(f.severity is Severity.ERROR for f in machine_findings):
        findings.append(error(f"machine file '{written}' is invalid (its errors are listed at its own "
                              "lines)", "composite.invalid-machine", where))
        return None
    return machine


def _ramp(raw) -> Ramp | None:
    return None if raw is None else Ramp(float(raw["from"]), float(raw["to"]))
