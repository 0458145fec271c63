"""Safe YAML reading: plain data plus the position of every key and value; every problem a Finding.

The file is read bounded (fsmtool/reading.py), decoded (scalars.decode) and parsed by PyYAML's pure
Python safe parser, whose events fsmtool/load/builder.py builds into data; this module is the front door
and words what the parser refuses (syntax, indentation, characters YAML does not allow).
"""

from __future__ import annotations

from types import MappingProxyType

import yaml

from fsmtool.findings import Finding, Location, error
from fsmtool.load.builder import Builder, Stop, mark_position
from fsmtool.load.indentation import indentation_problem
from fsmtool.load.scalars import decode
from fsmtool.reading import read_limited
from fsmtool.spec.source import Position, SourceMap


def _text_position(text: str, index: int) -> Position:
    line = text.count("\n", 0, index) + 1
    return Position(line, index - (text.rfind("\n", 0, index) + 1) + 1)


def parse_yaml(text: str, file: str = "<string>") -> tuple[object, SourceMap, list[Finding]]:
    """Plain data (dicts, lists, str, int, float, bool, None) of one YAML document, its SourceMap, findings.

    When a finding makes the data unusable (a syntax error, a refused tag, an alias bomb) the data is None.
    """
    builder = Builder(file)
    try:
        for ev in yaml.parse(text, Loader=yaml.SafeLoader):  # pure Python: same messages everywhere
            builder.feed(ev)
    except Stop:
        pass
    except yaml.MarkedYAMLError as exc:
        message, pos = indentation_problem(text, exc) or _marked(exc)
        builder.fail(f"YAML syntax: {message}", "yaml.syntax", pos)
    except yaml.reader.ReaderError as exc:
        char = chr(exc.character) if isinstance(exc.character, int) else str(exc.character)
        builder.fail(f"YAML syntax: character {char!r} (U+{ord(char[:1] or ' '):04X}) is not allowed in YAML",
                     "yaml.syntax", _text_position(text, exc.position))
    except yaml.YAMLError as exc:
        builder.fail(f"YAML syntax: {exc}", "yaml.syntax", Position(1, 1))
    builder.values.setdefault("", Position(1, 1))
    keys, values = MappingProxyType(builder.keys), MappingProxyType(builder.values)
    source = SourceMap(path=file, keys=keys, values=values)
    data = None if builder.fatal else builder.root
    return data, source, sorted(builder.findings, key=_order)


def _marked(exc: yaml.MarkedYAMLError) -> tuple[str, Position]:
    """PyYAML's own words for a syntax error, and where."""
    mark = exc.problem_mark or exc.context_mark
    message = exc.problem or exc.context or "invalid YAML"
    if exc.context and exc.problem and exc.context_mark is not None:
        message += f" ({exc.context} at line {exc.context_mark.line + 1})"
    return message, mark_position(mark) if mark is not None else Position(1, 1)


def _order(finding: Finding):
    loc = finding.location
    return (loc.line or 0, loc.column or 0, finding.rule, finding.message)


def read_yaml(path) -> tuple[object, SourceMap, list[Finding]]:
    """Read and safely parse one YAML file: (data, SourceMap, findings); data is None if unusable."""
    file = str(path)
    raw, problem = read_limited(path)
    if problem is not None:
        rule = "yaml.too-large" if problem.reason == "too-large" else "io.read"
        finding = error(f"the file {problem.message}", rule, Location(file, 1, 1, ""))
        return None, SourceMap(path=file), [finding]
    text, findings = decode(raw, file)
    if text is None:
        return None, SourceMap(path=file), findings
    return parse_yaml(text, file)
