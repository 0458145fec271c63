"""Scenario files: YAML -> schema -> Scenario spec, with the checks the schema cannot express.

Each perturbation kind's module (fsmtool/perturb) says what its key means: its checks beyond the
schema and how it becomes the Scenario's fields; this module only chains them.
"""

from __future__ import annotations

from fsmtool import perturb
from fsmtool.load.loaded import Loaded
from fsmtool.load.schema import sort_findings, validate_against_schema
from fsmtool.spec.scenario import Scenario
from fsmtool.spec.source import SourceMap

SCHEMA = "scenario"


def load_scenario_data(data, source: SourceMap) -> Loaded:
    """Schema findings of parsed scenario data, then those of the rules the schema cannot express (each
    kind's: the terrain's order, a push's repeats, a treadmill's speeds); the Scenario when it could be
    built. What a scenario asks of the model it runs on is each kind's ``fits`` (fsmtool/perturb), checked
    where both are known."""
    findings = validate_against_schema(data, SCHEMA, source)
    if any(f.rule != "schema.unknown-key" for f in findings):
        return Loaded(None, tuple(findings))
    findings += perturb.semantics(data, source)
    if any(f.rule != "schema.unknown-key" for f in findings):
        return Loaded(None, tuple(sort_findings(findings)))
    return Loaded(build_scenario(data, source), tuple(sort_findings(findings)))


def build_scenario(data: dict, source: SourceMap | None = None) -> Scenario:
    """A Scenario from schema-valid data."""
    given = {k: data[k] for k in ("description", "duration", "friction") if k in data}
    return Scenario(name=data["name"], version=data["version"], **given, **perturb.scenario_fields(data),
                    source=source if source is not None else SourceMap())
