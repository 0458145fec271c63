"""Indentation errors of YAML in words: "check the indentation", with the line of the parent key."""

from __future__ import annotations

import re

import yaml

from fsmtool.findings import quote
from fsmtool.spec.source import Position

# YAML's line breaks (str.splitlines also breaks at \v, \f and others, which would shift line numbers).
_BREAKS = re.compile(r"\r\n|[\r\n\x85\u2028\u2029]")


def _indent(line: str) -> int:
    return len(line) - len(line.lstrip(" "))


def _key_column(line: str) -> int:
    """The column of a line's first key: after any '- ' list markers."""
    column = _indent(line)
    while line[column:column + 2] == "- ":
        column += 2 + _indent(line[column + 2:])
    return column


def indentation_problem(text: str, exc: yaml.MarkedYAMLError) -> tuple[str, Position] | None:
    """(a message saying to check the indentation, with the parent key's line; where), or None.

    None unless the error is an indentation one: a tab that indents, a line that ends a block where it
    fits no block ("expected <block end>"), a key indented under a value that is already complete
    ("mapping values are not allowed here" on a line of its own).
    """
    mark, problem = exc.problem_mark, exc.problem or ""
    if mark is None:
        return None
    lines = _BREAKS.split(text, maxsplit=mark.line + 1)
    if mark.line >= len(lines):
        return None
    line = lines[mark.line]
    start = _indent(line)
    here = Position(mark.line + 1, start + 1)
    if problem.startswith(r"found character '\t'") and line[:mark.column].strip(" \t") == "":
        return (f"line {here.line} is indented with a tab; YAML indents with spaces only: check the "
                "indentation"), Position(mark.line + 1, mark.column + 1)
    if problem.startswith("expected <block end>"):
        if line[:mark.column].strip() != "":
            return None
    elif problem != "mapping values are not allowed here" or ": " in line[start:mark.column] + " ":
        return None  # a colon inside a value ('description: a: b') is no indentation problem
    above = [(n, lines[n]) for n in range(mark.line)
             if lines[n].strip() and not lines[n].lstrip().startswith("#")]  # content lines
    parent = next(((n, text_) for n, text_ in reversed(above) if _indent(text_) < start), None)
    if parent is None:
        if problem.startswith("mapping values"):
            return None
        return f"line {here.line} starts at column {start + 1}, where no block above it lines up: " \
               "check the indentation", here
    return _indentation_message(here, start, parent, [t for n, t in above if n > parent[0]]), here


def _indentation_message(here: Position, start: int, parent: tuple[int, str], between: list[str]) -> str:
    """What is wrong with a line at column ``start`` under ``parent`` (line index, text), in words."""
    number, text = parent
    shown = f"line {number + 1} ({quote(text.strip())})"
    head = f"check the indentation: line {here.line} starts at column {start + 1}"
    entry = text[_indent(text):_indent(text) + 2] == "- "
    column = _key_column(text) if entry else _indent(between[0]) if between else None
    if column is not None and column != start:
        block = f"the keys of the entry at {shown} start" if entry else f"the block under {shown} starts"
        return f"{head}, but {block} at column {column + 1}"
    if column is not None:
        return f"{head}, like the list entries under {shown}, but is no entry: indent it into the entry " \
               "above or start it with '- '"
    value = text.split("#", 1)[0].partition(": ")[2].strip()
    if value:
        return f"{head}, under {shown}, whose key already has its value on that line"
    return f"{head}, below {shown}"
