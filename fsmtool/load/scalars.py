"""Text of a YAML file: UTF-8 decoding, YAML 1.2 core resolution of plain scalars, JSON-pointer segments."""

from __future__ import annotations

import re

from fsmtool.findings import Finding, Location, error
from fsmtool.reading import MAX_BYTES

# Digits of an integer the reader converts: every bound is far below 10**100, and Python refuses to print
# integers of more than 4300 digits (a message quoting one would crash).
MAX_INT_DIGITS = 100

# YAML 1.2 core schema, on plain (unquoted) scalars only. Unlike PyYAML's YAML 1.1 resolver, `on`, `no`,
# `y` stay strings and `1:30` is no sexagesimal number; a name or a duration never silently changes type.
_NULL = re.compile(r"^(?:~|null|Null|NULL|)$")
_TRUE = re.compile(r"^(?:true|True|TRUE)$")
_FALSE = re.compile(r"^(?:false|False|FALSE)$")
_INT = re.compile(r"^[-+]?[0-9]+$")
_INT_OCT = re.compile(r"^0o[0-7]+$")
_INT_HEX = re.compile(r"^0x[0-9a-fA-F]+$")
_FLOAT = re.compile(r"^[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?$")
_INF = re.compile(r"^[-+]?\.(?:inf|Inf|INF)$")
_NAN = re.compile(r"^\.(?:nan|NaN|NAN)$")



def resolve_plain(text: str):
    """The value of a plain scalar under the YAML 1.2 core schema (anything else is a string)."""
    if _NULL.match(text):
        return None
    if _TRUE.match(text):
        return True
    if _FALSE.match(text):
        return False
    if _INT.match(text):
        return int(text, 10)
    if _INT_OCT.match(text):
        return int(text[2:], 8)
    if _INT_HEX.match(text):
        return int(text[2:], 16)
    if _FLOAT.match(text):
        return float(text)
    if _INF.match(text):
        return float("-inf") if text.startswith("-") else float("inf")
    if _NAN.match(text):
        return float("nan")
    return text


def is_integer(text: str) -> bool:
    """Whether a plain scalar reads as an integer (decimal, octal or hex)."""
    return any(p.match(text) for p in (_INT, _INT_OCT, _INT_HEX))


def escape_pointer(key: str) -> str:
    """One JSON-pointer segment (RFC 6901)."""
    return key.replace("~", "~0").replace("/", "~1")


def decode(raw: bytes, file: str) -> tuple[str | None, list[Finding]]:
    """UTF-8 text of a file (a BOM is dropped), or a finding saying why it is not."""
    if raw.startswith((b"\xff\xfe", b"\xfe\xff")) or raw[:4] in (b"\x00\x00\xfe\xff", b"\xff\xfe\x00\x00"):
        return None, [error("the file is UTF-16 or UTF-32; fsmtool reads UTF-8 only", "yaml.encoding",
                            Location(file, 1, 1, ""))]
    if len(raw) > MAX_BYTES:
        return None, [error(f"the file is {len(raw)} bytes; more than {MAX_BYTES} is refused",
                            "yaml.too-large", Location(file, 1, 1, ""))]
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw.count(b"\n", 0, exc.start) + 1
        column = exc.start - (raw.rfind(b"\n", 0, exc.start) + 1) + 1
        return None, [error(f"not valid UTF-8: byte 0x{raw[exc.start]:02x}; fsmtool reads UTF-8 only",
                            "yaml.encoding", Location(file, line, column, ""))]
    return text.removeprefix("\ufeff"), []
