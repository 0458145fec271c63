"""best.yaml: the searched file with the changed numbers edited in place, its comments and layout kept.

Each changed number is found through the loader's SourceMap (the line and column of its value) and its
text replaced; the name gets a suffix and the description the measured figures. The edited text is read
back and must give the expected spec, else (a value the file does not spell out, such as an inherited
gain, or a layout too unusual to edit) the whole spec is written by the loader's dump instead.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import replace
from pathlib import Path

from fsmtool.load.header import retarget
from fsmtool.load.model import model_data
from fsmtool.spec.composite import Composite
from fsmtool.spec.machine import Machine
from fsmtool.spec.search import is_angle, pointer

SUFFIX = "-optimized"
_END = ",}] \t#\n\r"  # what ends a plain scalar in block or flow style


def optimized_name(name: str) -> str:
    """``name`` with SUFFIX, kept within the 64 characters of a name."""
    return name[:64 - len(SUFFIX)] + SUFFIX


def best_text(path: str | Path, before, after, changes: dict[str, float], *, name: str, description: str,
              out: str | Path, header: str) -> str:
    """The text of best.yaml: the file at ``path`` (which gave spec ``before``) with ``changes`` made."""
    expected = replace(after, name=name, description=description)
    text = _read(path)
    edited = _edit(text, before, changes, name, description, Path(path), Path(out)) if text else None
    if edited is not None and _reads_as(edited, expected, Path(out) / "best.yaml"):
        kind = "composite.schema.json" if isinstance(expected, Composite) else "machine.schema.json"
        return header + retarget(edited, Path(out) / "best.yaml", kind)
    if isinstance(expected, Composite):
        return header + _dump_composite(expected, Path(path).parent, Path(out))
    from fsmtool.load import dump_machine

    return header + dump_machine(expected, str(out))


def _read(path) -> str | None:
    from fsmtool.reading import read_limited

    raw, problem = read_limited(path)
    if problem is not None:
        return None
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError:
        return None


def _edit(text: str, spec, changes, name, description, path: Path, out: Path) -> str | None:
    from fsmtool.load.yamlsafe import parse_yaml

    data, source, findings = parse_yaml(text, str(path))
    if data is None or not isinstance(data, dict):
        return None
    if isinstance(spec, Machine) and model_data(spec.model, str(out)) != model_data(spec.model):
        return None  # a model file beside the machine: its path must be rewritten, by the dump
    degrees = data.get("units", "radians") == "degrees"
    lines = text.split("\n")
    edits = []  # (line index, start column, end column, new text)
    for key, value in changes.items():
        shown = math.degrees(value) if degrees and is_angle(key) else value
        span = _scalar_span(lines, source.values.get(pointer(spec, key)))
        if span is None:
            return None
        edits.append((*span, _number(shown)))
    span = _scalar_span(lines, source.values.get("/name"), quoted=True)
    if span is None:
        return None
    edits.append((*span, json.dumps(name)))
    if isinstance(spec, Composite):
        for i, segment in enumerate(spec.segments):
            where = _scalar_span(lines, source.values.get(f"/schedule/{i}/machine"), quoted=True)
            if where is None:
                return None
            target = os.path.relpath(path.parent / segment.path, out)
            edits.append((*where, json.dumps(Path(target).as_posix())))
    for line, start, end, new in sorted(edits, reverse=True):
        lines[line] = lines[line][:start] + new + lines[line][end:]
    return _with_description(lines, source, description)


def _number(value: float) -> str:
    return repr(float(value))


def _scalar_span(lines: list[str], pos, *, quoted: bool = False):
    """(line index, start, end) of the one-line scalar at ``pos``, or None when it is not one."""
    if pos is None:
        return None
    line, start = pos.line - 1, pos.column - 1
    text = lines[line]
    if start >= len(text):
        return None
    if text[start] in "\"'":
        if not quoted:
            return None
        close = text.find(text[start], start + 1)
        return None if close < 0 else (line, start, close + 1)
    if text[start] in "|>&*!{[":
        return None
    end = start
    while end < len(text) and text[end] not in _END:
        end += 1
    return (line, start, end) if end > start else None


def _with_description(lines: list[str], source, description: str) -> str:
    """The text with its description replaced by (or given) ``description`` on one line."""
    new = "description: " + json.dumps(description, ensure_ascii=False)
    key = source.keys.get("/description")
    if key is None:
        at = source.keys.get("/name")
        lines.insert(at.line if at else 0, new)
        return "\n".join(lines)
    first = key.line - 1
    indent = len(lines[first]) - len(lines[first].lstrip())
    last = first + 1
    while last < len(lines) and (not lines[last].strip() or
                                 len(lines[last]) - len(lines[last].lstrip()) > indent):
        last += 1
    while last > first + 1 and not lines[last - 1].strip():
        last -= 1  # blank lines after the block belong to the layout, not to the description
    lines[first:last] = [" " * indent + new]
    return "\n".join(lines)


def _reads_as(text: str, expected, where: Path) -> bool:
    """Whether ``text``, read as a file at ``where``, gives ``expected`` (positions aside)."""
    from fsmtool.load.kinds import load_data
    from fsmtool.load.yamlsafe import parse_yaml

    data, source, findings = parse_yaml(text, str(where))
    if data is None:
        return False
    spec = load_data(data, source).spec  # loaded, not checked: the same spec is what matters here
    if spec is None or type(spec) is not type(expected):
        return False
    return _same(spec, expected)


def _same(a, b) -> bool:
    from fsmtool.load import dump_machine

    if isinstance(a, Machine):
        return dump_machine(a) == dump_machine(b)
    if len(a.segments) != len(b.segments) or (a.name, a.description) != (b.name, b.description):
        return False
    return all(_same(x.machine, y.machine) and (x.until, x.switch, x.durations, x.gain_scale, dict(x.gains))
               == (y.until, y.switch, y.durations, y.gain_scale, dict(y.gains))
               for x, y in zip(a.segments, b.segments, strict=True))


def _dump_composite(composite: Composite, base: Path, out: Path) -> str:
    """A composite's YAML (segments pointing at their files from ``out``), when editing in place failed."""
    lines = ["version: 1", "kind: composite", "name: " + json.dumps(composite.name),
             "description: " + json.dumps(composite.description), "schedule:"]
    for segment in composite.segments:
        lines.append("  - machine: " + json.dumps(Path(os.path.relpath(base / segment.path, out)).as_posix()))
        if segment.until is not None:
            lines.append(f"    until: {segment.until!r}")
        lines.append(f"    switch: {segment.switch.value}")
        for key in ("durations", "gain_scale"):
            ramp = getattr(segment, key)
            if ramp is not None:
                lines.append(f"    {key}: {{from: {ramp.start!r}, to: {ramp.end!r}}}")
        if segment.gains:
            lines.append("    gains:")
            lines += [f"      {k}: {{kp: {g.kp!r}, kd: {g.kd!r}}}" for k, g in segment.gains.items()]
    return "\n".join(lines) + "\n"
