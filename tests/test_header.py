"""The `$schema` line of a written machine points at the schema from wherever the file is written."""

from __future__ import annotations

from pathlib import Path

from fsmtool.load.header import SCHEMA_LINE, retarget

ROOT = Path(__file__).resolve().parent.parent
TEXT = "# yaml-language-server: $schema=../schemas/machine.schema.json\nversion: 1\n"


def _target(text: str) -> str:
    return SCHEMA_LINE.search(text).group(0).split("$schema=", 1)[1]


def test_inside_the_checkout_the_line_is_relative_and_resolves(tmp_path):
    out = ROOT / "runs" / "deep" / "er" / "best.yaml"
    target = _target(retarget(TEXT, out))
    assert not Path(target).is_absolute()
    assert (out.parent / target).resolve() == (ROOT / "schemas" / "machine.schema.json").resolve()


def test_outside_the_checkout_the_line_is_absolute_and_exists(tmp_path):
    text = retarget(TEXT, tmp_path / "best.yaml", "composite.schema.json")
    target = Path(_target(text))
    assert target.is_absolute() and target.is_file() and target.name == "composite.schema.json"
    assert text.endswith("version: 1\n")


def test_a_file_without_the_line_is_left_alone(tmp_path):
    assert retarget("version: 1\n", tmp_path / "x.yaml") == "version: 1\n"
