"""A search file's checkpoint: plain JSON of schemas/search-checkpoint.schema.json, and history.csv.

Read back like the command line's checkpoint (checkpoint.py): untrusted, at most
MAX_SEARCH_CHECKPOINT_BYTES, checked by its schema, and a resume is refused unless it is the same search:
the same bytes of every file read and the same settings (only the generations may change).
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

from fsmtool.errors import FsmtoolError, MachineError, UsageError
from fsmtool.optimize.engine import RunState
from fsmtool.optimize.search import SearchState
from fsmtool.spec.source import SourceMap

# MAX_EVALUATIONS records of MAX_PARAMETERS values (23 characters each, indented) are under 20 MB.
MAX_SEARCH_CHECKPOINT_BYTES = 32 * 2**20  # [bytes]
FORMAT = {"kind": "search-checkpoint", "version": 1}
SETTINGS = ("method", "generations", "population", "duration", "sigma", "seed", "holdout_every")
FLAGS = {"method": "--method", "population": "--population", "duration": "--duration", "sigma": "--sigma",
         "seed": "--seed", "holdout_every": "holdout_every"}


def files_read(search, search_path: str | Path) -> list[dict]:
    """Every file the search depends on, with its digest: the search, the machine, segments, scenarios."""
    from fsmtool.optimize.checkpoint import file_digest
    from fsmtool.spec.composite import Composite

    base = Path(search_path).parent
    machine = base / search.machine_path
    paths = [Path(search_path), machine]
    if isinstance(search.machine, Composite):
        paths += [machine.parent / s.path for s in search.machine.segments]
    paths += [base / ref.path for ref in (*search.training, *search.heldout) if ref.path != "flat"]
    seen, out = set(), []
    for path in paths:
        if str(path) not in seen:
            seen.add(str(path))
            out.append({"path": str(path), "sha256": file_digest(path)})
    return out


def settings_of(search) -> dict:
    return {k: getattr(search, k) for k in SETTINGS}


def checkpoint_data(search, files: list[dict], keys: list[str], run: RunState) -> dict:
    return {**FORMAT, "search": search.name, "files": files, "settings": settings_of(search), "keys": keys,
            "terms": run.terms, "baseline": run.baseline, "state": run.search.to_dict(),
            "records": run.records, "heldout": run.heldout}


def read_search_checkpoint(path: Path) -> dict:
    """The checked contents of a search checkpoint; UsageError when absent, MachineError on its shape."""
    from fsmtool.load.schema import validate_against_schema
    from fsmtool.optimize.checkpoint import read_json

    raw = read_json(path, MAX_SEARCH_CHECKPOINT_BYTES)
    if isinstance(raw, dict) and raw.get("kind") == "checkpoint":
        raise UsageError(f"checkpoint '{path}' is of a search of a machine file, not of a search file")
    findings = validate_against_schema(raw, "search-checkpoint", SourceMap(path=str(path)))
    if findings:
        raise MachineError(findings)
    return raw


def mismatches(saved: dict, search, files: list[dict], keys: list[str]) -> list[str]:
    """How the checkpoint's search differs from this one, one phrase per difference."""
    out = []
    if saved["search"] != search.name:
        out.append(f"search '{saved['search']}' (this run: '{search.name}')")
    old = {f["path"]: f["sha256"] for f in saved["files"]}
    for f in files:
        if f["path"] not in old:
            out.append(f"no file '{f['path']}' (this run reads it)")
        elif old[f["path"]] != f["sha256"]:
            out.append(f"file '{f['path']}' as it was then (it has changed since)")
    if saved["keys"] != keys and not out:
        out.append(f"parameters {', '.join(saved['keys'])} (this run: {', '.join(keys)})")
    now = settings_of(search)
    for name, flag in FLAGS.items():
        if saved["settings"][name] != now[name]:
            out.append(f"{flag} {saved['settings'][name]} (this run: {now[name]})")
    return out


def run_state_of(saved: dict, path: Path) -> RunState:
    """The RunState of checked checkpoint data, its parts agreeing with one another."""
    state = SearchState.from_dict(saved["state"])
    if len(state.best_x) != len(saved["keys"]):
        raise FsmtoolError(f"checkpoint '{path}': 'state.best_x' has {len(state.best_x)} values, 'keys' "
                           f"names {len(saved['keys'])}")
    if len(state.history) != state.generation or len(saved["records"]) != state.evaluations:
        raise FsmtoolError(f"checkpoint '{path}': {state.generation} generations and {state.evaluations} "
                           f"evaluations, but {len(state.history)} in 'state.history' and "
                           f"{len(saved['records'])} in 'records'")
    return RunState(state, saved["terms"], saved["baseline"], saved["records"], saved["heldout"])


def history_csv(keys: list[str], terms: list[dict], records: list[dict]) -> str:
    """history.csv: one row per evaluation, its generation, cost, each term (mean over the training
    scenarios), falls and every parameter's value."""
    names = [t["name"] for t in terms]
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["evaluation", "generation", "cost", *names, "falls", *keys])
    for r in records:
        writer.writerow([r["evaluation"], r["generation"], repr(r["cost"]),
                         *(repr(r["terms"][n]) for n in names), r["falls"], *(repr(v) for v in r["values"])])
    return out.getvalue()
