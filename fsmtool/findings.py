"""A finding of a check: severity, message, rule and the exact source location it is about."""

from __future__ import annotations

import enum
from dataclasses import dataclass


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
        if self.line is None:
            return self.file
        return f"{self.file}:{self.line}:{self.column or 1}"


@dataclass(frozen=True)
class Finding:
    """One thing wrong (or doubtful) in a file."""

    severity: Severity
    message: str
    rule: str  # a stable identifier, e.g. "schema.unknown-key", "semantics.joint-limit"
    location: Location

    def render(self) -> str:
        return f"{self.location.render()}: {self.severity.value}: {self.message} [{self.rule}]"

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
