"""Where each value of a spec came from: JSON paths mapped to file positions, for precise findings."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType


@dataclass(frozen=True)
class Position:
    """A 1-based line and column in a source file."""

    line: int
    column: int


@dataclass(frozen=True)
class SourceMap:
    """JSON-pointer-like paths ("/states/0/targets/swing_hip") to the position of that key or value.

    ``keys`` holds the position of a mapping key, ``values`` the position of the value itself; a
    finding about a misspelt key points at the key, one about a bad number at the value.
    """

    path: str | None = None
    keys: Mapping[str, Position] = field(default_factory=lambda: MappingProxyType({}))
    values: Mapping[str, Position] = field(default_factory=lambda: MappingProxyType({}))

    def value_position(self, pointer: str) -> Position | None:
        """The position of the value at ``pointer``, or of its nearest enclosing value."""
        return _nearest(self.values, pointer)

    def key_position(self, pointer: str) -> Position | None:
        """The position of the key naming ``pointer``, else of its value, else of a parent."""
        if pointer in self.keys:
            return self.keys[pointer]
        return _nearest(self.values, pointer)


def _nearest(table: Mapping[str, Position], pointer: str) -> Position | None:
    while True:
        if pointer in table:
            return table[pointer]
        if not pointer:
            return None
        pointer = pointer.rsplit("/", 1)[0]
