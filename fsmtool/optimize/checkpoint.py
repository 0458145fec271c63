"""optimize's checkpoint: plain JSON (never a pickle) checked against schemas/checkpoint.schema.json.

A checkpoint is read back from a folder anyone may have written into, so it is untrusted input: at most
MAX_CHECKPOINT_BYTES of a regular file, JSON without NaN or Infinity, every key and type checked by the
schema (a finding names the key), and a resume is refused unless it is the same search: the same
machine and scenario files (by digest) and the same options.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from fsmtool.errors import FsmtoolError, MachineError, UsageError
from fsmtool.optimize.search import SearchState
from fsmtool.spec.source import SourceMap

CHECKPOINT = "checkpoint.json"
# The largest checkpoint a search within the limits writes (MAX_GENERATIONS x MAX_POPULATION costs of 23
# characters, indented, plus the history) is under 10 MB; tests/test_checkpoint.py builds it.
MAX_CHECKPOINT_BYTES = 16 * 2**20  # [bytes]
FORMAT = {"kind": "checkpoint", "version": 1}
# The option each setting comes from, as a message names it.
FLAGS = {"method": "--method", "population": "--population", "duration": "--duration", "sigma": "--sigma",
         "gain_range": "--gain-range", "min_speed": "--min-speed", "seed": "--seed",
         "scenario": "--scenario"}


def file_digest(path: str | Path) -> str:
    """The SHA-256 of a machine or scenario file: a resume needs the very file the search began with."""
    from fsmtool.load.reading import read_limited

    data, problem = read_limited(path)
    if problem is not None:
        raise FsmtoolError(f"'{path}' {problem.message}")
    return hashlib.sha256(data).hexdigest()


def checkpoint_data(*, machine: str, machine_sha256: str, file: str, keys: list[str], settings: dict,
                    min_speed: float | None, baseline: dict, state: SearchState) -> dict:
    """What DIR/checkpoint.json holds (the schema's shape)."""
    return {**FORMAT, "machine": machine, "machine_sha256": machine_sha256, "file": file, "keys": keys,
            "settings": settings, "min_speed": min_speed, "baseline": baseline, "state": state.to_dict()}


def read_checkpoint(path: Path) -> dict:
    """The checked contents of checkpoint ``path``; UsageError when absent, FsmtoolError when unreadable,
    MachineError (every finding, each naming its key) when it breaks the schema."""
    path = Path(path)
    raw = read_json(path, MAX_CHECKPOINT_BYTES)
    from fsmtool.load.schema import validate_against_schema

    findings = validate_against_schema(raw, "checkpoint", SourceMap(path=str(path)))
    if findings:
        raise MachineError(findings)
    return raw


def read_json(path: Path, limit: int):
    """The JSON of checkpoint ``path`` (at most ``limit`` bytes, no NaN); UsageError when absent."""
    from fsmtool.load.reading import read_limited

    data, problem = read_limited(path, limit)
    if problem is not None and problem.reason == "missing":
        raise UsageError(f"nothing to resume: '{path}' {problem.message}")
    if problem is not None and problem.reason == "too-large":
        raise FsmtoolError(f"checkpoint '{path}' is larger than {limit} bytes: not one fsmtool writes")
    if problem is not None:
        raise FsmtoolError(f"checkpoint '{path}' {problem.message}")
    try:
        raw = json.loads(data.decode("utf-8"), parse_constant=_no_constant)
    except (UnicodeDecodeError, ValueError, RecursionError) as exc:
        raise FsmtoolError(f"checkpoint '{path}' is not JSON: {str(exc)[:200]}") from None
    return raw


def _no_constant(name: str):
    raise ValueError(f"{name} is not a number a checkpoint holds")


def mismatches(saved: dict, *, machine: str, machine_sha256: str, keys: list[str],
               settings: dict) -> list[str]:
    """How the search of checkpoint data ``saved`` differs from this one, one phrase per difference."""
    out = []
    if saved["machine"] != machine:
        out.append(f"machine '{saved['machine']}' (this run: '{machine}')")
    elif saved["machine_sha256"] != machine_sha256:
        out.append(f"machine file of '{machine}' as it was then (it has changed since)")
    if saved["keys"] != keys:
        out.append(f"gains {', '.join(saved['keys'])} (this machine: {', '.join(keys)})")
    for name, flag in FLAGS.items():
        old, new = saved["settings"][name], settings[name]
        if name == "scenario" and old and new and old["sha256"] != new["sha256"]:
            what = "the same file, changed since" if old["path"] == new["path"] else new["path"]
            out.append(f"{flag} {old['path']} as it was then (this run: {what})")
        elif name == "scenario" and bool(old) != bool(new):
            out.append(f"{flag} {_show(old and old['path'])} (this run: {_show(new and new['path'])})")
        elif name != "scenario" and old != new:
            out.append(f"{flag} {_show(old)} (this run: {_show(new)})")
    return out


def _show(value) -> str:
    if value is None:
        return "not given"
    return f"{value:g}" if isinstance(value, float) else str(value)


def state_of(saved: dict, path: Path) -> SearchState:
    """The SearchState of checked checkpoint data, its parts agreeing with one another."""
    state = SearchState.from_dict(saved["state"])
    if len(state.best_x) != len(saved["keys"]):
        raise FsmtoolError(f"checkpoint '{path}': 'state.best_x' has {len(state.best_x)} gains, 'keys' names "
                           f"{len(saved['keys'])}")
    if len(state.history) != state.generation:
        raise FsmtoolError(f"checkpoint '{path}': 'state.history' has {len(state.history)} generations, "
                           f"'state.generation' is {state.generation}")
    if saved["settings"]["method"] == "local" and state.cma:
        raise FsmtoolError(f"checkpoint '{path}': 'state.cma' holds a CMA-ES state, 'settings.method' "
                           "is local")
    return state
