"""The safe YAML reader: YAML 1.2 core scalars, refused constructs, the position of every key and value."""

from __future__ import annotations

import math

import pytest

from fsmtool.load import parse_yaml, read_yaml
from fsmtool.load.builder import MAX_DEPTH, MAX_NODES
from fsmtool.spec.source import Position


def _rules(text: str) -> list[str]:
    return [f.rule for f in parse_yaml(text, "t.yaml")[2]]


@pytest.mark.parametrize("text", ["on", "off", "yes", "no", "y", "n", "On", "NO", "1:30", "1_000", "0b101",
                                  "2001-12-14", "=", "<<x"])
def test_yaml11_surprises_stay_strings(text):
    data, _, findings = parse_yaml(f"a: {text}\n")
    assert findings == []
    assert data == {"a": text}


@pytest.mark.parametrize("text,value", [("true", True), ("False", False), ("~", None), ("", None),
                                        ("null", None), ("12", 12), ("-3", -3), ("0x1f", 31), ("0o17", 15),
                                        ("1.5", 1.5), ("-.5", -0.5), ("1e3", 1000.0), ("2.5E-2", 0.025),
                                        (".inf", math.inf), ("-.Inf", -math.inf)])
def test_core_schema_scalars(text, value):
    data, _, findings = parse_yaml(f"a: {text}\n")
    assert findings == [] and data["a"] == value and type(data["a"]) is type(value)


def test_nan_and_quoted_scalars():
    data, _, _ = parse_yaml("a: .nan\nb: '12'\nc: \"true\"\nd: !!str 1.5\ne: !!float 2\n")
    assert math.isnan(data["a"])
    assert (data["b"], data["c"], data["d"], data["e"]) == ("12", "true", "1.5", 2.0)
    assert type(data["e"]) is float


def test_keys_are_always_text():
    data, _, _ = parse_yaml("on: 1\n1: 2\ntrue: 3\n")
    assert data == {"on": 1, "1": 2, "true": 3}


def test_positions_of_keys_and_values():
    text = "name: walk\nstates:\n  - name: lift\n    targets: {swing_hip: 0.5}\n"
    _, source, _ = parse_yaml(text, "m.yaml")
    assert source.path == "m.yaml"
    assert source.keys["/states/0/targets/swing_hip"] == Position(4, 15)
    assert source.values["/states/0/targets/swing_hip"] == Position(4, 26)
    assert source.values["/states/0/name"] == Position(3, 11)
    assert source.key_position("/name") == Position(1, 1)
    assert source.value_position("/states/0/targets/knee") == Position(4, 14)  # nearest enclosing value


def test_pointer_segments_are_escaped():
    _, source, _ = parse_yaml("'a/b': {'c~d': 1}\n")
    assert source.values["/a~1b/c~0d"] == Position(1, 16)


def test_duplicate_key_names_both_positions():
    data, _, findings = parse_yaml("a: 1\nb:\n  c: 1\n  c: 2\n", "t.yaml")
    assert [f.render() for f in findings] == [
        "t.yaml:4:3: error: duplicate key 'c' (first at line 3, column 3) [yaml.duplicate-key]"]
    assert data == {"a": 1, "b": {"c": 2}}  # still usable for further checks


@pytest.mark.parametrize("text", ["a: !!python/object/apply:os.system ['ls']\n",
                                  "a: !!python/name:os.system\n", "a: !custom 1\n", "!!set {a, b}\n",
                                  "a: !!binary aGk=\n", "a: !!timestamp 2001-12-14\n"])
def test_tags_beyond_plain_data_are_refused(text):
    data, _, findings = parse_yaml(text)
    assert data is None
    assert [f.rule for f in findings] == ["yaml.tag"]


def test_mismatched_core_tag_is_refused():
    assert _rules("a: !!int abc\n") == ["yaml.tag"]


def test_aliases_expand_and_point_at_their_anchor():
    data, source, findings = parse_yaml("g: &g {kp: 1, kd: 2}\nh: *g\n")
    assert findings == [] and data["h"] == {"kp": 1, "kd": 2}
    assert source.values["/h"] == Position(2, 4)
    assert source.values["/h/kp"] == Position(1, 12)  # inside an alias: the anchor's definition


def test_merge_key_fills_missing_keys():
    data, source, findings = parse_yaml("a: &a {x: 1, y: 2}\nb:\n  <<: *a\n  y: 3\n")
    assert findings == [] and data["b"] == {"x": 1, "y": 3}
    assert source.keys["/b/x"] == Position(3, 3)


def test_alias_bomb_is_refused_quickly():
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, 10)]
    data, _, findings = parse_yaml("\n".join(lines) + "\n")
    assert data is None and [f.rule for f in findings] == ["yaml.too-large"]
    assert str(MAX_NODES) in findings[0].message


def test_recursive_and_undefined_aliases_are_refused():
    assert _rules("a: &a [*a]\n") == ["yaml.alias"]
    assert _rules("a: *nowhere\n") == ["yaml.alias"]


def test_deep_nesting_is_refused():
    depth = MAX_DEPTH + 1
    assert _rules("a: " + "[" * depth + "]" * depth + "\n") == ["yaml.too-deep"]
    assert _rules("a: " + "[" * 5000 + "]" * 5000 + "\n") == ["yaml.too-deep"]  # no RecursionError


def test_multi_document_stream_is_refused():
    data, _, findings = parse_yaml("a: 1\n---\nb: 2\n", "t.yaml")
    assert data is None
    assert findings[0].render().startswith("t.yaml:2:1: error: a file holds one YAML document")


def test_single_explicit_document_is_fine():
    assert parse_yaml("---\na: 1\n...\n")[0] == {"a": 1}


def test_complex_keys_are_refused():
    assert _rules("? [a, b]\n: 1\n") == ["yaml.key-type"]


def test_syntax_error_is_located():
    data, _, findings = parse_yaml("a: [1, 2\nb: 3\n", "t.yaml")
    assert data is None and findings[0].rule == "yaml.syntax"
    assert (findings[0].location.line, findings[0].location.column) == (2, 2)


def test_control_character_is_located():
    data, _, findings = parse_yaml("a: 1\nb: x\x07\n", "t.yaml")
    assert data is None and findings[0].rule == "yaml.syntax"
    assert (findings[0].location.line, findings[0].location.column) == (2, 5)


def test_empty_document_is_null():
    data, source, findings = parse_yaml("# nothing\n")
    assert (data, findings) == (None, [])
    assert source.values[""] == Position(1, 1)


def test_read_yaml_refuses_non_utf8(tmp_path):
    path = tmp_path / "latin1.yaml"
    path.write_bytes(b"a: 1\nname: caf\xe9\n")
    data, _, findings = read_yaml(path)
    assert data is None and findings[0].rule == "yaml.encoding"
    assert (findings[0].location.line, findings[0].location.column) == (2, 10)


def test_read_yaml_refuses_utf16_and_accepts_a_utf8_bom(tmp_path):
    (tmp_path / "u16.yaml").write_bytes("a: 1\n".encode("utf-16"))
    assert read_yaml(tmp_path / "u16.yaml")[2][0].rule == "yaml.encoding"
    (tmp_path / "bom.yaml").write_bytes(b"\xef\xbb\xbfa: 1\n")
    assert read_yaml(tmp_path / "bom.yaml")[:3:2] == ({"a": 1}, [])


def test_read_yaml_reports_a_missing_file(tmp_path):
    data, _, findings = read_yaml(tmp_path / "nope.yaml")
    assert data is None and findings[0].rule == "io.read"


def test_read_yaml_refuses_a_huge_file(tmp_path):
    from fsmtool.reading import MAX_BYTES

    path = tmp_path / "huge.yaml"
    path.write_bytes(b"# " + b"x" * MAX_BYTES + b"\n")
    data, _, findings = read_yaml(path)
    assert data is None and [f.rule for f in findings] == ["yaml.too-large"]
