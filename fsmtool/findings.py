"""A finding of a check: severity, message, rule and the exact source location it is about."""

from __future__ import annotations

import enum
from dataclasses import dataclass

# How much of a user's value a message quotes: enough to recognise it, never a whole file's worth.
MAX_QUOTE = 60  # [characters]
_ESCAPES = {"\n": "\\n", "\r": "\\r", "\t": "\\t", "\\": "\\\\", "'": "\\'"}


def _escaped(char: str) -> str:
    if char in _ESCAPES:
        return _ESCAPES[char]
    if char.isprintable():
        return char
    code = ord(char)
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}" if code < 0x10000 else f"\\U{code:08x}"


def printable(text: str) -> str:
    """``text`` with every control or invisible character escaped (a newline becomes \\n): one line."""
    return "".join(c if c.isprintable() else _escaped(c) for c in text)


def excerpt(text: str, limit: int = MAX_QUOTE) -> tuple[str, bool]:
    """(``text`` escaped and cut to at most ``limit`` characters, whether it was cut)."""
    out, size = [], 0
    for char in text:
        piece = _escaped(char)
        if size + len(piece) > limit:
            return "".join(out), True
        out.append(piece)
        size += len(piece)
    return "".join(out), False


def quote(value, limit: int = MAX_QUOTE) -> str:
    """A user's value as every message quotes it: 'text', characters escaped, at most ``limit`` shown.

    Escaping keeps a finding on one line (a value with a newline cannot forge a `FILE:LINE: error:`
    line); the limit keeps another file's content out of a message beyond a short excerpt.
    """
    text = value if isinstance(value, str) else repr(value)
    shown, cut = excerpt(text, limit)
    return f"'{shown}'... ({len(text)} characters)" if cut else f"'{shown}'"


class Severity(enum.Enum):
    ERROR = "error"
    WARNING = "warning"


@dataclass(frozen=True)
class Location:
    """Where a finding points: a file, a 1-based line and column, and the JSON path of the value."""

    file: str
    line: int | None = None
    column: int | None = None
    json_path: str = ""

    def render(self) -> str:
        file = printable(self.file)
        if self.line is None:
            return file
        return f"{file}:{self.line}:{self.column or 1}"


@dataclass(frozen=True)
class Finding:
    """One thing wrong (or doubtful) in a file."""

    severity: Severity
    message: str
    rule: str  # a stable identifier, e.g. "schema.unknown-key", "semantics.joint-limit"
    location: Location

    def render(self) -> str:
        # printable(): a message that quotes a value without quote() still stays on one line
        return f"{self.location.render()}: {self.severity.value}: {printable(self.message)} [{self.rule}]"

    def to_dict(self) -> dict:
        return {
            "file": self.location.file,
            "line": self.location.line,
            "column": self.location.column,
            "json_path": self.location.json_path,
            "severity": self.severity.value,
            "message": self.message,
            "rule": self.rule,
        }


def error(message: str, rule: str, location: Location) -> Finding:
    return Finding(Severity.ERROR, message, rule, location)


def warning(message: str, rule: str, location: Location) -> Finding:
    return Finding(Severity.WARNING, message, rule, location)


def locate(source, pointer: str, *, at_key: bool = False) -> Location:
    """The Location of ``pointer`` in a spec's SourceMap (the key's position when ``at_key``)."""
    position = source.key_position(pointer) if at_key else source.value_position(pointer)
    file = source.path or "<machine>"
    if position is None:
        return Location(file, None, None, pointer)
    return Location(file, position.line, position.column, pointer)
