"""Files of every kind: the top-level `kind` (absent: machine) selects the checker that builds the spec."""

from __future__ import annotations

from fsmtool.errors import MachineError
from fsmtool.findings import Finding, Location, Severity, error, quote
from fsmtool.load.composite import check_composite_data
from fsmtool.load.machine import check_machine_data
from fsmtool.load.scenario import check_scenario_data
from fsmtool.load.schema import sort_findings, suggest
from fsmtool.load.search import check_search_data
from fsmtool.load.yamlsafe import read_yaml

# kind -> checker(data, SourceMap) -> (spec or None, findings). Composites and scenarios add one entry each.
KINDS = {
    "machine": check_machine_data,
    "composite": check_composite_data,
    "scenario": check_scenario_data,
    "search": check_search_data,
}
DEFAULT_KIND = "machine"


def kind_of(data) -> object:
    """The `kind` a parsed file declares (DEFAULT_KIND when it says nothing)."""
    return data.get("kind", DEFAULT_KIND) if isinstance(data, dict) else DEFAULT_KIND


def check_data(data, source) -> tuple[object | None, list[Finding]]:
    """The spec and every finding of parsed data, by its kind."""
    kind = kind_of(data)
    checker = KINDS.get(kind) if isinstance(kind, str) else None
    if checker is None:
        pos = source.value_position("/kind")
        hint = suggest(kind, KINDS) if isinstance(kind, str) else ""
        location = Location(source.path or "<data>", pos.line if pos else None, pos.column if pos else None,
                            "/kind")
        return None, [error(f"unknown kind {quote(kind)}; known kinds: {', '.join(KINDS)}{hint}",
                            "schema.enum", location)]
    return checker(data, source)


def check_file(path) -> tuple[object | None, list[Finding]]:
    """The spec (Machine, Composite ...) of any file and every finding: YAML, schema, semantics."""
    data, source, findings = read_yaml(path)
    if data is None and findings:
        return None, findings
    spec, more = check_data(data, source)
    return spec, sort_findings(findings + more)


def load_file(path):
    """The spec of any file (by its kind); raises MachineError carrying every error finding."""
    spec, findings = check_file(path)
    errors = [f for f in findings if f.severity is Severity.ERROR]
    if errors or spec is None:
        raise MachineError(errors)
    return spec
