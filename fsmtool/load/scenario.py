"""Scenario files: YAML -> schema -> Scenario spec, with the checks the schema cannot express.

Each perturbation kind's module (fsmtool/perturb) says what its key means: its checks beyond the
schema and how it becomes the Scenario's fields; this module only chains them.
"""

from __future__ import annotations

from fsmtool import perturb
from fsmtool.findings import Finding
from fsmtool.load.schema import sort_findings, validate_against_schema
from fsmtool.spec.scenario import Scenario
from fsmtool.spec.source import SourceMap

SCHEMA = "scenario"


def check_scenario_data(data, source: SourceMap) -> tuple[Scenario | None, list[Finding]]:
    """Schema then semantic findings of parsed scenario data; the Scenario when it could be built."""
    findings = validate_against_schema(data, SCHEMA, source)
    if any(f.rule != "schema.unknown-key" for f in findings):
        return None, findings
    findings += perturb.semantics(data, source)
    if any(f.rule != "schema.unknown-key" for f in findings):
        return None, sort_findings(findings)
    return build_scenario(data, source), sort_findings(findings)


def build_scenario(data: dict, source: SourceMap | None = None) -> Scenario:
    """A Scenario from schema-valid data."""
    given = {k: data[k] for k in ("description", "duration", "friction") if k in data}
    return Scenario(name=data["name"], version=data["version"], **given, **perturb.scenario_fields(data),
                    source=source if source is not None else SourceMap())
