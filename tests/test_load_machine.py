"""Machine files to specs: defaults, units, overrides, the dump-load round trip, errors and the schema."""

from __future__ import annotations

import dataclasses
import math
import textwrap
from pathlib import Path

import pytest

from fsmtool.cli.checked import check_file, checked_spec
from fsmtool.errors import MachineError
from fsmtool.load import dump_machine, load_file, load_machine, load_path, load_schema, read_yaml
from fsmtool.load.named import kind_of
from fsmtool.load.schema import SPATIAL_MARK
from fsmtool.spec import GAIN_KEYS, ROLES, Balance, Exit, Gains, Interpolation, Stance
from fsmtool.spec.machine import (
    ALL_GAIN_KEYS,
    BALANCE_KEYS,
    SPATIAL_ONLY_KINDS,
    SPATIAL_ONLY_ROLES,
    SPATIAL_ROLE_GAIN_KEYS,
    SPATIAL_ROLES,
)
from fsmtool.spec.source import SourceMap

CORPUS = Path(__file__).resolve().parent / "corpus"
GAINS = """\
gains:
  torso: {kp: 300, kd: 30}
  hip: {kp: 300, kd: 30}
  knee: {kp: 200, kd: 20}
  ankle: {kp: 100, kd: 10}
"""


def _write(tmp_path, body: str, name: str = "m.yaml") -> Path:
    path = tmp_path / name
    path.write_text(textwrap.dedent(body), encoding="utf-8")
    return path


def _machine(tmp_path, body: str):
    return load_machine(_write(tmp_path, "version: 1\nname: t\n" + GAINS + textwrap.dedent(body)))


def test_defaults(tmp_path):
    m = _machine(tmp_path, "states:\n  - name: a\n    duration: 0.5\n")
    assert (m.model, m.description, m.symmetric) == ("biped2d", "", False)
    assert m.interpolation is Interpolation.HOLD
    assert m.balance == Balance(0.0, 0.0) and m.initial is None and m.initial_state == "a"
    state = m.states[0]
    assert (state.exit, state.stance, state.next, state.balance) == (Exit.TIMEOUT, Stance.LEFT, None, None)
    assert dict(state.targets) == {role: 0.0 for role in ROLES}  # every role spelt out, 0 by default
    assert m.gains["knee"] == Gains(200.0, 20.0)


def test_state_fields_and_overrides(tmp_path):
    m = _machine(tmp_path, """\
        balance: {cd: 0.5, cv: 0.2}
        symmetric: true
        interpolation: linear
        initial: b
        states:
          - name: a
            duration: 0.3
            exit: swing_contact
            stance: right
            targets: {swing_hip: 0.4, stance_knee: -0.1}
            gains: {swing_knee: {kp: 50, kd: 5}}
            balance: {cv: 0.1}
          - name: b
            duration: 1.5
            stance: both
            next: a
        """)
    a, b = m.states
    assert (a.exit, a.stance, a.targets["swing_hip"], a.targets["stance_knee"]) == \
        (Exit.SWING_CONTACT, Stance.RIGHT, 0.4, -0.1)
    assert a.balance == Balance(cd=0.5, cv=0.1)  # a missing key inherits the machine's
    assert m.gains_for(a, "swing_knee") == Gains(50.0, 5.0)
    assert m.gains_for(a, "stance_knee") == Gains(200.0, 20.0)
    assert b.stance is Stance.BOTH and set(b.targets) == {"torso", "stance_knee", "stance_ankle"}
    assert b.duration == 1.5 and b.next == "a"
    assert m.initial_state == "b" and m.symmetric and m.interpolation is Interpolation.LINEAR


def test_a_held_state_needs_no_duration():
    stand = load_machine(CORPUS / "valid" / "stand_degrees.yaml").states[0]
    assert stand.exit is Exit.NEVER and math.isinf(stand.duration)


def test_degrees_convert_targets_and_balance_but_not_gains(tmp_path):
    m = _machine(tmp_path, """\
        units: degrees
        balance: {cd: 90, cv: 18}
        states:
          - name: a
            duration: 0.3
            targets: {swing_knee: -90, torso: 45}
            balance: {cd: 180}
        """)
    state = m.states[0]
    assert state.targets["swing_knee"] == pytest.approx(-math.pi / 2)
    assert state.targets["torso"] == pytest.approx(math.pi / 4)
    assert m.balance.cd == pytest.approx(math.pi / 2) and m.balance.cv == pytest.approx(math.pi / 10)
    assert state.balance.cd == pytest.approx(math.pi) and state.balance.cv == pytest.approx(math.pi / 10)
    assert m.gains["torso"] == Gains(300.0, 30.0)


def test_source_map_points_into_the_file(tmp_path):
    m = _machine(tmp_path, "states:\n  - name: a\n    duration: 0.5\n")
    assert m.source.path.endswith("m.yaml")
    assert m.source.values["/states/0/duration"].line == 10


def _without_source(machine):
    return dataclasses.replace(machine, source=SourceMap())


# Shipped machine files (composites in the same folder have their own tests).
SHIPPED = [p for p in sorted((CORPUS.parent.parent / "machines").rglob("*.yaml"))
           if kind_of(read_yaml(p)[0]) == "machine"]


@pytest.mark.parametrize("path", sorted((CORPUS / "valid").glob("*.yaml")) + SHIPPED, ids=lambda p: p.stem)
def test_dump_load_round_trip(path, tmp_path):
    from fsmtool.body.locate import model_file

    first = load_machine(path)
    text = dump_machine(first)
    second = load_machine(_write(tmp_path, dump_machine(first, str(tmp_path))))
    # written elsewhere, a bound model's MJCF path is rewritten to point at the same file
    assert model_file(second.model).resolve() == model_file(first.model).resolve()
    same_model = dataclasses.replace(second, model=first.model)
    assert _without_source(same_model) == _without_source(first)
    assert dump_machine(second, str(path.parent)) == text


def test_dump_quotes_names_that_look_like_other_things(tmp_path):
    m = _machine(tmp_path, """\
        states:
          - {name: "1_000", duration: 0.2, next: "true"}
          - {name: "true", duration: 0.2, next: "0x10"}
          - {name: "0x10", duration: 0.2, next: "1_000"}
        """)
    again = load_machine(_write(tmp_path, dump_machine(m), "again.yaml"))
    assert [s.name for s in again.states] == ["1_000", "true", "0x10"]


def test_load_machine_raises_with_every_error(tmp_path):
    text = "version: 1\nname: t\nstates:\n  - name: a\n    duraton: 1\n    exit: sometimes\n"
    path = _write(tmp_path, text)
    with pytest.raises(MachineError) as caught:
        load_machine(path)
    rules = sorted(f.rule for f in caught.value.findings)
    assert rules == ["schema.enum", "schema.unknown-key"]
    assert str(path) in str(caught.value) and "(and 1 more)" in str(caught.value)


def test_loading_gives_the_machine_and_its_own_findings_and_the_chain_checks_it(tmp_path):
    ok = load_path(CORPUS / "valid" / "walk_minimal.yaml")
    assert ok.spec is not None and ok.spec.name == "walk-minimal" and ok.findings == ()
    bad = load_path(CORPUS / "invalid" / "python_tag.yaml")
    assert bad.spec is None and {f.rule for f in bad.findings} == {"yaml.tag"}
    # A successor naming no state is a semantic error: the loader builds the machine without a word, the
    # chain (fsmtool/cli/checked.py) reports it and refuses the file.
    states = "states:\n  - {name: a, duration: 0.5, next: b}\n"
    path = _write(tmp_path, "version: 1\nname: t\n" + GAINS + states)
    assert load_machine(path).states[0].next == "b" and load_path(path).findings == ()
    spec, findings = check_file(path)
    assert spec is not None and [f.rule for f in findings] == ["semantics.unknown-successor"]
    with pytest.raises(MachineError) as caught:
        checked_spec(path)
    assert [f.rule for f in caught.value.findings] == ["semantics.unknown-successor"]


def test_load_file_dispatches_on_kind(tmp_path):
    machine = load_file(CORPUS / "valid" / "walk_minimal.yaml")
    assert machine.name == "walk-minimal"
    with pytest.raises(MachineError, match="unknown kind 'film'"):
        load_file(_write(tmp_path, "kind: film\n"))


def test_schema_vocabularies_match_the_spec():
    schema = load_schema("machine")
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema" and "$id" in schema
    state = schema["definitions"]["state"]["properties"]
    assert tuple(state["targets"]["properties"]) == SPATIAL_ROLES
    assert tuple(schema["definitions"]["gainTable"]["properties"]) == ALL_GAIN_KEYS
    assert tuple(schema["definitions"]["balance"]["properties"]) == BALANCE_KEYS
    # a 3D body's keys say so first (the unknown-key message of a planar file does not list them)
    defs = schema["definitions"]
    keys = {**state["targets"]["properties"], **defs["gainTable"]["properties"],
            **defs["balance"]["properties"]}
    spatial = [k for k, v in keys.items() if v["description"].startswith(SPATIAL_MARK)]
    assert sorted(set(spatial)) == sorted(set(SPATIAL_ONLY_ROLES + SPATIAL_ONLY_KINDS + SPATIAL_ROLE_GAIN_KEYS
                                              + ("cd_lateral", "cv_lateral")))
    assert state["exit"]["enum"] == [e.value for e in Exit]
    assert state["stance"]["enum"] == [s.value for s in Stance]
    assert schema["properties"]["interpolation"]["enum"] == [i.value for i in Interpolation]


def _walk(node, path=""):
    if isinstance(node, dict):
        yield path, node
        for key, value in node.items():
            yield from _walk(value, f"{path}/{key}")


def test_schema_describes_every_property_and_closes_every_object():
    import jsonschema

    schema = load_schema("machine")
    jsonschema.Draft7Validator.check_schema(schema)  # draft-07 editors understand it
    for path, node in _walk(schema):
        for name, prop in node.get("properties", {}).items():
            assert prop.get("description"), f"{path}/properties/{name} has no description"
        if node.get("type") == "object":
            assert node.get("additionalProperties") is False, path


def test_models_helpers():
    from fsmtool.body.limits import channel_limits
    from fsmtool.body.locate import bundled_names, bundled_path
    from fsmtool.errors import ModelError
    from fsmtool.spec.model import Physics

    assert "biped2d" in bundled_names()
    assert bundled_path("biped2d").is_file()
    limits = channel_limits("biped2d", Physics())
    assert limits["knee_l"] == ("knee_l", -2.6, 0.0) and limits["hip_r"] == ("hip_r", -1.2, 2.2)
    assert "root_x" not in limits
    with pytest.raises(ModelError, match="available: biped2d, biped3d"):
        bundled_path("biped4d")


def test_format_reference_documents_every_key():
    docs = (CORPUS.parent.parent / "docs" / "format.md").read_text(encoding="utf-8")
    schema = load_schema("machine")
    keys = set(schema["properties"]) | set(schema["definitions"]["state"]["properties"])
    keys |= set(GAIN_KEYS) | set(ROLES) | {"kp", "kd", "cd", "cv"}
    missing = sorted(k for k in keys if f"`{k}`" not in docs)
    assert not missing, f"docs/format.md does not mention {missing}"
