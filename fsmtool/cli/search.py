"""``fsmtool optimize SEARCH.yaml``: a search file's search, checkpointed after every generation."""

from __future__ import annotations

import json
import sys
from dataclasses import replace
from pathlib import Path

from fsmtool.errors import FsmtoolError, UsageError
from fsmtool.optimize.checkpoint import CHECKPOINT

OUTPUTS = (CHECKPOINT, "best.yaml", "result.json", "history.csv", "progress.png", "report.html")
KEPT = (CHECKPOINT, "best.yaml", "history.csv", "progress.png")  # what a resume keeps
FILE_ONLY = {"gain_range": "--gain-range", "min_speed": "--min-speed", "scenario": "--scenario"}


def run_search_file(args, search, given: dict) -> int:
    """The search of ``search`` with the flags in ``given`` overriding its settings."""
    from fsmtool.cli.outputs import claim_in_place, default_out, manifest
    from fsmtool.optimize.backend import backend, require_ray
    from fsmtool.optimize.engine import SearchRun
    from fsmtool.optimize.record import files_read
    from fsmtool.spec import limits

    for key, flag in FILE_ONLY.items():
        if getattr(args, key) is not None:
            raise UsageError(f"{flag} is for a machine file; a search file states it (docs/optimize.md)")
    if "duration" in given:
        given["duration"] = args.duration
    search = replace(search, **given)
    if search.generations * search.population > limits.MAX_EVALUATIONS:
        raise UsageError(f"--generations x --population is {search.generations * search.population} "
                         f"evaluations; a search file's search makes at most {limits.MAX_EVALUATIONS}")
    if search.method == "cma":
        from fsmtool.optimize.search import require_cma

        require_cma(import_it=False)
    if args.backend == "ray":
        require_ray()
    out = Path(args.out) if args.out else default_out(search.name, "-optimize")
    files = files_read(search, args.file)
    runner = SearchRun(search, None)
    if runner.space.dimension == 0:
        raise UsageError(f"'{args.file}' names nothing to search: give 'parameters'")
    keys = runner.space.keys
    if args.resume:
        start = _resume(out / CHECKPOINT, search, files, keys, runner)
    elif (out / CHECKPOINT).exists():
        raise UsageError(f"'{out / CHECKPOINT}' exists: pass --resume to continue that search, or "
                         "choose another --out")
    else:
        start = None
    claim_in_place(out, OUTPUTS, keep=KEPT if args.resume else (),
                   record=manifest("optimize", search.name, [], complete=False))
    runner.backend = backend(args.backend, args.address)
    try:
        return _loop(args, runner, out, files, keys, start)
    finally:
        runner.backend.close()


def _resume(path: Path, search, files, keys, runner):
    from fsmtool.optimize.record import mismatches, read_search_checkpoint, run_state_of
    from fsmtool.optimize.search import restore

    saved = read_search_checkpoint(path)
    differ = mismatches(saved, search, files, keys)
    if differ:
        raise UsageError(f"checkpoint '{path}' is of another search: it was made with {'; '.join(differ)}. "
                         "Resume with the same files and options (only --generations may change), or "
                         "start a new search in another --out")
    run = run_state_of(saved, path)
    try:
        restore(runner.space, runner.config, run.search)
    except FsmtoolError as exc:
        raise FsmtoolError(f"checkpoint '{path}': {exc}") from None
    return run


def _loop(args, runner, out: Path, files, keys, run) -> int:
    from fsmtool.cli.optimize import Progress, interrupted
    from fsmtool.cli.outputs import MANIFEST, manifest, write_errors
    from fsmtool.optimize.record import checkpoint_data, history_csv
    from fsmtool.report.files import write_atomic, write_json
    from fsmtool.report.search import write_progress, write_report

    search = runner.search
    with write_errors(out):
        if run is None:
            run = runner.start()
        base = run.baseline["training"]
        print(f"baseline cost {base['cost']:.4g} on {len(search.training)} training scenario(s)",
              file=sys.stderr)

        def save(run) -> None:
            write_json(out / CHECKPOINT, checkpoint_data(search, files, keys, run))
            write_atomic(out / "history.csv", history_csv(keys, run.terms, run.records))
            _write_best(args, runner, run, out)
            write_progress(out / "progress.png", run.records, run.heldout)

        save(run)
        show = Progress(search.generations * search.population + 1, run.search.evaluations)
        try:
            for generation, after in runner.generations(run):
                run = after
                save(run)
                show.generation(generation, search.generations)
        except KeyboardInterrupt:
            return interrupted(show, out)
        show.close()
        result = _result(runner, run)
        write_json(out / "result.json", result)
        write_report(out / "report.html", result)
        write_json(out / MANIFEST, manifest("optimize", search.name, OUTPUTS,
                                            generations=run.search.generation))
    print(json.dumps({k: result[k] for k in ("baseline", "best", "changes", "evaluations")}, indent=2))
    print(f"best machine: {out / 'best.yaml'}", file=sys.stderr)
    return 0


def _result(runner, run) -> dict:
    from fsmtool.optimize.edit import optimized_name
    from fsmtool.optimize.summary import result_of

    return result_of(runner, run, optimized_name(runner.search.machine.name))


def _write_best(args, runner, run, out: Path) -> None:
    from fsmtool.optimize.edit import best_text, optimized_name
    from fsmtool.optimize.summary import description_of
    from fsmtool.report.files import write_atomic

    search, state = runner.search, run.search
    result = _result(runner, run)
    changes = {c["parameter"]: c["after"] for c in result["changes"]}
    header = (f"# Found by fsmtool optimize, search '{search.name}': generation {state.generation}, "
              f"{state.evaluations} evaluations, training cost {state.best_cost:.4g}\n")
    machine_file = Path(args.file).parent / search.machine_path
    text = best_text(machine_file, search.machine, runner.space.machine_at(state.best_x), changes,
                     name=optimized_name(search.machine.name),
                     description=description_of(search.machine.description, result), out=out, header=header)
    write_atomic(out / "best.yaml", text)
