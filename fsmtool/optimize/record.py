"""A search's checkpoint: plain JSON of schemas/search-checkpoint.schema.json, and history.csv.

One format for a search file's search and a quick run of a machine file (whose flags it keeps as
``flags``). Read back as untrusted (checkpoint.py): at most MAX_SEARCH_CHECKPOINT_BYTES (resume.py, with
the other bounds a resume checks), checked by its schema, and a resume is refused unless it is the same
search: the same bytes of every file read and the same settings (only the generations may change).
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

from fsmtool.errors import FsmtoolError, MachineError
from fsmtool.findings import quote
from fsmtool.optimize.engine import RunState
from fsmtool.optimize.resume import MAX_SEARCH_CHECKPOINT_BYTES, check_lengths
from fsmtool.optimize.search import SearchState
from fsmtool.spec.search import ScenarioRef
from fsmtool.spec.source import SourceMap

FORMAT = {"kind": "search-checkpoint", "version": 1}
MAX_PATH_SHOWN = 300  # [characters] of a file's path in a refusal (this run's own paths)
SETTINGS = ("method", "generations", "population", "duration", "sigma", "seed", "holdout_every")
FLAGS = {"method": "--method", "population": "--population", "duration": "--duration", "sigma": "--sigma",
         "seed": "--seed", "holdout_every": "holdout_every"}


def files_read(search, search_path: str | Path | None) -> list[dict]:
    """Every file the search depends on, with its digest: the search (None for a quick run, whose paths
    are as given), the machine, segments, scenarios, and the MJCF a machine binds with every file it
    names (inputs.model_files)."""
    from fsmtool.optimize.checkpoint import file_digest
    from fsmtool.optimize.inputs import model_files
    from fsmtool.spec.composite import Composite

    base = Path(search_path).parent if search_path is not None else Path()
    machine = base / search.machine_path
    paths = [Path(search_path), machine] if search_path is not None else [machine]
    if isinstance(search.machine, Composite):
        paths += [machine.parent / s.path for s in search.machine.segments]
    paths += [base / ref.path for ref in (*search.training, *search.heldout)
              if isinstance(ref, ScenarioRef) and ref.path != "flat"]  # a drawn entry names no file
    paths += model_files(search.machine)
    seen, out = set(), []
    for path in paths:
        if str(path) not in seen:
            seen.add(str(path))
            out.append({"path": str(path), "sha256": file_digest(path)})
    return out


def settings_of(search) -> dict:
    return {k: getattr(search, k) for k in SETTINGS}


def checkpoint_data(search, files: list[dict], keys: list[str], run: RunState, flags: dict | None) -> dict:
    """What DIR/checkpoint.json holds; ``flags`` (quick.flags_of) for a quick run of a machine file."""
    quick = {"flags": flags} if flags is not None else {}
    return {**FORMAT, "search": search.name, "files": files, "settings": settings_of(search), **quick,
            "keys": keys, "terms": run.terms, "baseline": run.baseline, "state": run.search.to_dict(),
            "records": run.records, "heldout": run.heldout}


def read_search_checkpoint(path: Path, limit: int = MAX_SEARCH_CHECKPOINT_BYTES, bounds: dict | None = None):
    """The checked contents of a search checkpoint of at most ``limit`` bytes, its lists within ``bounds``
    (resume.list_bounds) before the schema; UsageError when absent, MachineError on its shape."""
    from fsmtool.load.schema import validate_against_schema
    from fsmtool.optimize.checkpoint import read_json, strict_integers, strictly_valid

    raw = read_json(path, limit)
    if bounds is not None:
        check_lengths(raw, bounds, path)
    if strictly_valid(raw, "search-checkpoint"):  # one pass over a checkpoint that fits, the usual case
        return raw
    findings = validate_against_schema(raw, "search-checkpoint", SourceMap(path=str(path)))
    if findings:
        raise MachineError(findings)
    strict_integers(raw, "search-checkpoint", path)
    raise FsmtoolError(f"checkpoint '{path}' does not fit its schema")  # not reached: one of the two says why


def mismatches(saved: dict, search, files: list[dict], keys: list[str], flags: dict | None) -> list[str]:
    """How the checkpoint's search differs from this one, one phrase per difference."""
    from fsmtool.optimize.checkpoint import shown
    from fsmtool.optimize.inputs import model_files
    from fsmtool.optimize.quick import flag_mismatches

    if ("flags" in saved) != (flags is not None):
        then, now = (("a search file", "a machine file and flags") if flags is not None
                     else ("a machine file and flags", "a search file"))
        return [f"{then} (this run: {now})"]
    if flags is not None:
        out = flag_mismatches(saved, files, search.name, flags)
        # the machine and scenario are compared as its flags; the model files it binds here
        models = {str(p) for p in model_files(search.machine)}
        out += _changed_files(saved["files"], [f for f in files if f["path"] in models])
    else:
        out = _file_mismatches(saved, search, files)
    if saved["keys"] != keys and not out:
        out.append(_key_difference(saved["keys"], keys))
    now = settings_of(search)
    for name, flag in FLAGS.items():
        if saved["settings"][name] != now[name]:
            out.append(f"{flag} {shown(saved['settings'][name])} (this run: {shown(now[name])})")
    return out


def _file_mismatches(saved: dict, search, files: list[dict]) -> list[str]:
    """A search file's search: the same search, every file read with the same bytes."""
    out = []
    if saved["search"] != search.name:
        out.append(f"search {quote(saved['search'])} (this run: {quote(search.name)})")
    return out + _changed_files(saved["files"], files)


def _changed_files(saved: list[dict], files: list[dict]) -> list[str]:
    """Each file of ``files`` the checkpoint did not read, or read with other bytes."""
    old, out = {f["path"]: f["sha256"] for f in saved}, []
    for f in files:
        if f["path"] not in old:
            out.append(f"no file {quote(f['path'], MAX_PATH_SHOWN)} (this run reads it)")
        elif old[f["path"]] != f["sha256"]:
            out.append(f"file {quote(f['path'], MAX_PATH_SHOWN)} as it was then (it has changed since)")
    return out


def _key_difference(then: list[str], now: list[str]) -> str:
    """The first parameter path that differs (quoted: a checkpoint's strings are untrusted), or the counts."""
    if len(then) != len(now):
        return f"{len(then)} parameters (this run: {len(now)})"
    i = next(i for i, (a, b) in enumerate(zip(then, now, strict=True)) if a != b)
    return f"parameter {i + 1} {quote(then[i])} (this run: {quote(now[i])})"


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
    if saved["settings"]["method"] == "local" and state.cma:
        raise FsmtoolError(f"checkpoint '{path}': 'state.cma' holds a CMA-ES state, 'settings.method' "
                           "is local")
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
