"""JSON-Schema validation of parsed YAML, every schema error translated into a readable, located Finding."""

from __future__ import annotations

import difflib
import json
import math
import re
from functools import cache
from importlib import resources

from fsmtool.errors import FsmtoolError
from fsmtool.findings import Finding, Location, error, excerpt, quote
from fsmtool.load.scalars import escape_pointer
from fsmtool.spec.limits import NAME_PATTERN, STATE_NAME_PATTERN
from fsmtool.spec.source import SourceMap

_TYPE_NAMES = {
    "number": "a number",
    "integer": "an integer",
    "string": "a string",
    "boolean": "true or false",
    "object": "a mapping",
    "array": "a list",
    "null": "nothing (null)",
}


@cache
def load_schema(name: str) -> dict:
    """The bundled JSON Schema ``schemas/NAME.schema.json`` (package data)."""
    resource = resources.files("fsmtool").joinpath("schemas", f"{name}.schema.json")
    try:
        return json.loads(resource.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise FsmtoolError(f"no bundled schema named '{name}'") from None


@cache
def _validator(name: str):
    import jsonschema  # imported here: only checking a file needs it

    schema = load_schema(name)
    cls = jsonschema.validators.validator_for(schema)
    return cls(schema)


def validate_against_schema(data, schema_name: str, source_map: SourceMap) -> list[Finding]:
    """Every way ``data`` breaks schema ``schema_name``, as findings located through ``source_map``."""
    findings = [error(f"{subject(path, data)} is nan (not a number); give a finite number",
                      "schema.not-finite", _at(source_map, pointer_of(path))) for path in _nans(data)]
    for err in _validator(schema_name).iter_errors(data):
        findings.extend(_translate(err, data, source_map))
    return sort_findings(_unique(findings))


def _nans(data) -> list[list]:
    """The path of every nan in ``data``: the one number no schema bound refuses (every comparison with
    nan is false)."""
    out, stack = [], [([], data)]
    while stack:
        path, node = stack.pop()
        if isinstance(node, float) and math.isnan(node):
            out.append(path)
        elif isinstance(node, dict):
            stack.extend(([*path, k], v) for k, v in node.items())
        elif isinstance(node, list):
            stack.extend(([*path, i], v) for i, v in enumerate(node))
    return out


def sort_findings(findings: list[Finding]) -> list[Finding]:
    return sorted(findings, key=lambda f: (f.location.line or 0, f.location.column or 0, f.rule, f.message))


def _unique(findings: list[Finding]) -> list[Finding]:
    seen, out = set(), []
    for f in findings:
        if f not in seen:
            seen.add(f)
            out.append(f)
    return out


def pointer_of(path) -> str:
    return "".join("/" + escape_pointer(str(p)) for p in path)


def _at(source: SourceMap, pointer: str, *, key: bool = False) -> Location:
    pos = source.key_position(pointer) if key else source.value_position(pointer)
    file = source.path or "<data>"
    return Location(file, pos.line, pos.column, pointer) if pos else Location(file, None, None, pointer)


def _owner(path: list, data) -> tuple[str, list]:
    """The nearest named list item on ``path`` ("state 'lift'") and the rest of the path below it."""
    owner, rest, node = "", [], data
    for i, step in enumerate(path):
        node = _child(node, step)
        if isinstance(step, int) and i > 0:
            singular = str(path[i - 1]).removesuffix("s")
            name = node.get("name") if isinstance(node, dict) else None
            owner = f"{singular} {quote(name)}" if isinstance(name, str) else f"{path[i - 1]}[{step}]"
            rest = []
        else:
            rest.append(str(step))
    return owner, rest


def _child(node, step):
    try:
        return node[step]
    except (KeyError, IndexError, TypeError):
        return None


def subject(path, data) -> str:
    """How a message names the value at ``path``: "duration of state 'lift'", "'units'", "the file"."""
    owner, rest = _owner(list(path), data)
    if not rest:
        return owner or "the file"
    name = quote(".".join(rest))
    return f"{name} of {owner}" if owner else name


def where(path, data) -> str:
    """How a message names the mapping at ``path``: "in state 'lift'", "at the top level"."""
    owner, rest = _owner(list(path), data)
    if not rest:
        return f"in {owner}" if owner else "at the top level"
    name = quote(".".join(rest))
    return f"in {name} of {owner}" if owner else f"in {name}"


def show(value) -> str:
    """A value as a message quotes it: "string '1:30'", "number -2", "a mapping" (escaped, shortened)."""
    if isinstance(value, bool):
        return f"boolean {str(value).lower()}"
    if value is None:
        return "nothing (null)"
    if isinstance(value, str):
        return f"string {quote(value)}"
    if isinstance(value, (int, float)):
        return f"number {_num(value)}"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    return quote(repr(value))


def _num(value) -> str:
    if isinstance(value, float) and (math.isinf(value) or math.isnan(value)):
        return str(value)
    if isinstance(value, int) and abs(value) >= 10**15:
        return f"{float(value):g}"  # the YAML reader refuses integers beyond what a float holds
    return f"{value:g}" if isinstance(value, float) else str(value)


# What a pattern asks for, in words (a message never shows a regular expression).
_PATTERN_WORDS = {
    NAME_PATTERN: "a plain name: 1-64 letters, digits, '_', '.' or '-', starting with a letter or digit, "
                  "without '..'",
    STATE_NAME_PATTERN: "a plain state name: letters, digits, '_' or '-', not starting with '-' (no '.', "
                        "space or control character)",
    # model.package, as schemas/machine.schema.json states it (another pattern is shown as a pattern)
    r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*$": "a Python package name: words of letters, digits "
                                                          "and '_' joined by '.', none starting with a digit",
}


def suggest(word: str, choices) -> str:
    """"; did you mean 'duration'?" when ``word`` looks like a misspelt choice, else ""."""
    match = difflib.get_close_matches(str(word), [str(c) for c in choices], n=1, cutoff=0.6)
    return f"; did you mean {quote(match[0])}?" if match else ""


SPATIAL_MARK = "3D bodies only."  # how the machine schema's descriptions open for a 3D body's keys


def _listed(schema: dict, allowed: list[str], data) -> list[str]:
    """The keys an unknown-key message lists: a planar machine's file is not offered a 3D body's keys."""
    from fsmtool.spec.model import BUNDLED_SPATIAL

    model = data.get("model") if isinstance(data, dict) else None
    root = model.get("root") if isinstance(model, dict) else None
    spatial_root = isinstance(root, dict) and ("lateral" in root or "free" in root)
    if (isinstance(model, str) and model in BUNDLED_SPATIAL) or spatial_root:
        return allowed
    props = schema.get("properties", {})
    return [k for k in allowed if not str(props[k].get("description", "")).startswith(SPATIAL_MARK)]


_KEY_KINDS = ("additionalProperties", "required", "dependentRequired")  # about an object's keys


def _translate(err, data, source: SourceMap) -> list[Finding]:
    """The findings of one jsonschema error: about an object's keys (each key located), or its value."""
    path = list(err.absolute_path)
    if err.validator in _KEY_KINDS and isinstance(err.instance, dict):
        return _key_findings(err, data, source, path)
    return [_value_finding(err, subject(path, data), _at(source, pointer_of(path)))]


def _key_findings(err, data, source: SourceMap, path: list) -> list[Finding]:
    """Unknown keys (with a near name or the keys allowed), missing keys, keys missing their partners."""
    pointer, kind = pointer_of(path), err.validator
    if kind == "additionalProperties":
        allowed = list(err.schema.get("properties", {}))
        patterns = list(err.schema.get("patternProperties", {}))
        extras = [k for k in err.instance if k not in allowed and not any(re.search(p, k) for p in patterns)]
        out = []
        listed = _listed(err.schema, allowed, data)
        for key in extras:
            hint = suggest(key, allowed) or (f"; expected one of: {', '.join(listed)}" if listed else "")
            message = f"unknown key {quote(key)} {where(path, data)}{hint}"
            out.append(error(message, "schema.unknown-key", _at(source, f"{pointer}/{escape_pointer(key)}",
                                                                 key=True)))
        return out
    if kind == "required":
        missing = [k for k in err.validator_value if k not in err.instance]
        at = _at(source, pointer)
        place = where(path, data)
        return [error(f"missing required key '{k}' {place}", "schema.required", at) for k in missing]
    place, out = where(path, data), []
    for key, needs in err.validator_value.items():  # dependentRequired
        if key in err.instance:
            together = ", ".join([key, *needs])
            out += [error(f"missing key '{k}' {place}: {together} are given together", "schema.required",
                          _at(source, pointer)) for k in needs if k not in err.instance]
    return out[:1]  # every present key names the same missing one: say it once


_BOUNDS = {"minimum": (">=", "schema.minimum"), "exclusiveMinimum": (">", "schema.minimum"),
           "maximum": ("<=", "schema.maximum"), "exclusiveMaximum": ("<", "schema.maximum")}


def _value_finding(err, what: str, at: Location) -> Finding:
    """What is wrong with one value (``what`` names it), in words: its type, choices, bounds, length, form."""
    kind = err.validator
    if kind == "type":
        types = err.validator_value if isinstance(err.validator_value, list) else [err.validator_value]
        expected = " or ".join(_TYPE_NAMES.get(t, t) for t in types)
        if not err.absolute_path and "title" in err.schema:
            expected += f" ({err.schema['title']})"
        hint = ""
        if "string" in types and isinstance(err.instance, (bool, int, float)):
            hint = "; quote it to make it a string"
        return error(f"{what}: expected {expected}, got {show(err.instance)}{hint}", "schema.type", at)
    if kind in ("enum", "const"):
        choices = err.validator_value if kind == "enum" else [err.validator_value]
        listed = str(choices[0]) if len(choices) == 1 else "one of: " + ", ".join(str(c) for c in choices)
        hint = suggest(err.instance, choices) if isinstance(err.instance, str) else ""
        return error(f"{what} must be {listed}; got {show(err.instance)}{hint}", "schema.enum", at)
    if kind in _BOUNDS:
        op, rule = _BOUNDS[kind]
        return error(f"{what} must be {op} {_num(err.validator_value)}; got {_num(err.instance)}", rule, at)
    if kind in ("minItems", "minLength"):
        rule = "schema.min-items" if kind == "minItems" else "schema.min-length"
        n = err.validator_value
        unit = "items" if kind == "minItems" else "characters"
        need = "must not be empty" if n == 1 else f"needs at least {n} {unit}"
        return error(f"{what} {need}", rule, at)
    if kind == "pattern":
        words = _PATTERN_WORDS.get(err.validator_value)
        wanted = f"be {words}" if words else f"match the pattern {quote(err.validator_value)}"
        return error(f"{what} must {wanted}; got {show(err.instance)}", "schema.pattern", at)
    if kind == "not" and "description" in err.validator_value:  # a combination the schema rules out
        return error(f"{what}: {err.validator_value['description']}", "schema.not", at)
    if kind in ("oneOf", "anyOf"):  # jsonschema's own message quotes the whole value, unshortened
        return error(f"{what} is none of the forms it may take; got {show(err.instance)}",
                     "schema." + ("one-of" if kind == "oneOf" else "any-of"), at)
    if kind in ("maxItems", "maxLength"):
        unit = "items" if kind == "maxItems" else "characters"
        return error(f"{what} has {len(err.instance)} {unit}; at most {err.validator_value} are allowed",
                     "schema.max-items" if kind == "maxItems" else "schema.max-length", at)
    if kind in ("maxProperties", "minProperties") and isinstance(err.instance, dict):
        n, keys = err.validator_value, ", ".join(str(k) for k in err.instance) or "none"
        limit = f"at {'most' if kind == 'maxProperties' else 'least'} {n} {'is' if n == 1 else 'are'} allowed"
        # a subschema that only bounds the count (a free root's) says in its description what is meant
        hint = f": {err.schema['description']}" if "properties" not in err.schema and \
            "description" in err.schema else ""
        return error(f"{what} has {len(err.instance)} keys ({keys}); {limit}{hint}",
                     "schema." + ("max" if kind == "maxProperties" else "min") + "-properties", at)
    rule = "schema." + re.sub(r"(?<!^)(?=[A-Z])", "-", kind).lower()
    text, value = err.message, repr(err.instance)
    if text.startswith(value):  # jsonschema's messages open with the value: quoted as every message does
        text = show(err.instance) + text[len(value):]
    message, cut = excerpt(text, 200)
    return error(f"{what}: {message}{'...' if cut else ''}", rule, at)
