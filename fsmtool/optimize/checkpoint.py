"""Reading a checkpoint back: untrusted bytes, bounded, JSON without NaN, never a pickle; file digests.

A checkpoint is read back from a folder anyone may have written into, so it is untrusted input: at most
a size limit of a regular file, JSON without NaN or Infinity; record.py checks it by its schema
(schemas/search-checkpoint.schema.json) and refuses a resume unless it is the same search.
"""

from __future__ import annotations

import hashlib
import json
from functools import cache
from pathlib import Path

from fsmtool.errors import FsmtoolError, UsageError

CHECKPOINT = "checkpoint.json"
# The format of fsmtool before quick runs went through the search engine: it kept no record of each
# evaluation, so history.csv cannot be rebuilt from it and a resume of it is refused (never guessed).
OLD_KIND = "checkpoint"


def file_digest(path: str | Path) -> str:
    """The SHA-256 of a machine or scenario file: a resume needs the very file the search began with."""
    from fsmtool.reading import read_limited

    data, problem = read_limited(path)
    if problem is not None:
        raise FsmtoolError(f"'{path}' {problem.message}")
    return hashlib.sha256(data).hexdigest()


def read_json(path: Path, limit: int):
    """The JSON of checkpoint ``path`` (at most ``limit`` bytes, no NaN); UsageError when absent."""
    from fsmtool.reading import read_limited

    data, problem = read_limited(path, limit)
    if problem is not None and problem.reason == "missing":
        raise UsageError(f"nothing to resume: '{path}' {problem.message}")
    if problem is not None and problem.reason == "too-large":
        raise FsmtoolError(f"checkpoint '{path}' is larger than {limit} bytes, more than this search writes")
    if problem is not None:
        raise FsmtoolError(f"checkpoint '{path}' {problem.message}")
    try:
        raw = json.loads(data.decode("utf-8"), parse_constant=_no_constant)
    except (UnicodeDecodeError, ValueError, RecursionError) as exc:
        raise FsmtoolError(f"checkpoint '{path}' is not JSON: {str(exc)[:200]}") from None
    if isinstance(raw, dict) and raw.get("kind") == OLD_KIND:
        raise UsageError(f"checkpoint '{path}' is of an earlier fsmtool (kind 'checkpoint'), which kept no "
                         "record of each evaluation: it cannot be resumed; start the search again in another "
                         "--out (its best.yaml is a machine file to start from)")
    return raw


def _no_constant(name: str):
    raise ValueError(f"{name} is not a number a checkpoint holds")


def shown(value) -> str:
    """A setting as a message shows it: 4 for 4.0, every digit that tells 1.0000001 from 1, 'not given'
    for None; text (a checkpoint's, untrusted) escaped and cut."""
    from fsmtool.findings import printable

    if value is None:
        return "not given"
    if isinstance(value, float):
        return f"{value:g}" if float(f"{value:g}") == value else repr(value)
    return printable(str(value)[:100])


@cache
def _strict(schema_name: str):
    """The schema's validator with an integer that is an int only (JSON Schema also takes 2.0)."""
    import jsonschema

    from fsmtool.load.schema import load_schema

    base = jsonschema.validators.validator_for(load_schema(schema_name))
    checker = base.TYPE_CHECKER.redefine("integer",
                                         lambda _, v: isinstance(v, int) and not isinstance(v, bool))
    return jsonschema.validators.extend(base, type_checker=checker)(load_schema(schema_name))


def strictly_valid(raw, schema_name: str) -> bool:
    """Whether ``raw`` fits the schema with integers that are ints: one pass over a checkpoint that does."""
    return next(_strict(schema_name).iter_errors(raw), None) is None


def strict_integers(raw, schema_name: str, path) -> None:
    """FsmtoolError at a number with a fraction's point where the schema asks for an integer (2.0): JSON
    Schema counts it an integer, but fsmtool writes none, and a float count would reach the messages,
    the history and the files (generation 2.0)."""
    from fsmtool.findings import quote

    for err in _strict(schema_name).iter_errors(raw):
        if err.validator == "type" and isinstance(err.instance, float):
            where = "".join(f"[{s}]" if isinstance(s, int) else f".{s}" for s in err.absolute_path)
            raise FsmtoolError(f"checkpoint '{path}': {quote(where.lstrip('.'))} must be an integer, got "
                               f"{err.instance!r}")
