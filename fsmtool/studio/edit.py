"""A machine file's numbers a slider may move, and the edit of one number in place in the YAML text.

An edit replaces the characters of one scalar at the position the loader recorded for it (the source
map's value position), so comments, layout and every other character of the file stay as they were. A
number is a knob when its path is a key pose's target, a state's duration, a gain or a balance value;
its slider's range comes from fsmtool/spec/limits.py around the value, in the file's own units.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from fsmtool.errors import UsageError
from fsmtool.spec import limits as L

# A path's last two parts -> (label, low, high) of its slider; None: bounds around the value (see _range).
_KINDS = {"duration": ("duration [s]", L.MIN_TIME, 2.0), "kp": ("kp", 0.0, None), "kd": ("kd", 0.0, None),
          "cd": ("cd", -2.0, 2.0), "cv": ("cv", -2.0, 2.0), "cd_lateral": ("cd lateral", -2.0, 2.0),
          "cv_lateral": ("cv lateral", -2.0, 2.0)}
TOKEN = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")  # a plain YAML number, as a file writes it
MAX_UNDO = 200  # edits kept for undo


@dataclass(frozen=True)
class Knob:
    """One number of the file a slider moves: its JSON path, what to call it, its value and range."""

    pointer: str
    label: str
    value: float
    low: float
    high: float


def knobs(data, degrees: bool) -> list[Knob]:
    """Every number of parsed machine data a slider may move, in file order."""
    found: list[Knob] = []
    _walk(data, "", degrees, found)
    return found


def _walk(node, pointer: str, degrees: bool, found: list[Knob]) -> None:
    if isinstance(node, dict):
        for key, value in node.items():
            _walk(value, f"{pointer}/{key}", degrees, found)
    elif isinstance(node, list):
        for index, value in enumerate(node):
            _walk(value, f"{pointer}/{index}", degrees, found)
    elif isinstance(node, int | float) and not isinstance(node, bool) and math.isfinite(node):
        knob = _knob(pointer, float(node), degrees)
        if knob is not None:
            found.append(knob)


def _knob(pointer: str, value: float, degrees: bool) -> Knob | None:
    parts = pointer.split("/")
    if len(parts) >= 3 and parts[-2] == "targets":  # a key pose's angle
        top = 180.0 if degrees else math.pi
        return Knob(pointer, f"{_where(parts)} {parts[-1]} [{'deg' if degrees else 'rad'}]", value, -top, top)
    kind = _KINDS.get(parts[-1])
    if kind is None or not any(p in ("states", "gains", "balance") for p in parts):
        return None
    label, low, high = kind
    if high is None:  # a gain: up to four times its value (a search's default range), at least 10
        high = max(10.0, 4.0 * abs(value))
    return Knob(pointer, f"{_where(parts)} {label}", value, min(low, value), max(high, value))


def _where(parts: list[str]) -> str:
    """'state 2', 'gains knee', 'balance': where in the file a knob is, for its label."""
    if len(parts) > 2 and parts[1] == "states":
        return f"state {parts[2]}" + (f" {parts[3]}" if len(parts) > 4 and parts[3] != "targets" else "")
    return " ".join(p for p in parts[1:-1])


def set_number(text: str, source, pointer: str, old: float, new: float) -> str:
    """``text`` with the number at ``pointer`` (``old`` as parsed) written as ``new``; UsageError when the
    file no longer holds that number there (it changed since it was read)."""
    position = source.values.get(pointer)
    if position is None:
        raise UsageError(f"{pointer}: not a value of the file")
    lines = text.splitlines(keepends=True)
    if not 1 <= position.line <= len(lines):
        raise UsageError(f"{pointer}: line {position.line} is not in the file any more")
    line = lines[position.line - 1]
    found = TOKEN.match(line, position.column - 1)
    if found is None or not math.isclose(float(found.group()), old, rel_tol=1e-12, abs_tol=1e-12):
        raise UsageError(f"{pointer}: the file changed at line {position.line}; reload it first")
    lines[position.line - 1] = line[:found.start()] + _format(new) + line[found.end():]
    return "".join(lines)


def _format(value: float) -> str:
    """A number as a person would write it: 6 significant digits, no trailing noise."""
    return f"{value:.6g}"
