"""The search behind ``fsmtool optimize``: a Search (from a search file or a quick run's flags) run
through the engine, checkpointed after every generation, with every output written."""

from __future__ import annotations

import os
import sys
from dataclasses import replace
from pathlib import Path

from fsmtool.errors import FsmtoolError, UsageError
from fsmtool.findings import printable
from fsmtool.optimize.checkpoint import CHECKPOINT
from fsmtool.optimize.objective import ASK_TARGET
from fsmtool.optimize.quick import FLAG_NAMES
from fsmtool.report.search import PROGRESS


def run_search_file(args, search, given: dict) -> int:
    """The search of search file ``args.file`` with the flags in ``given`` overriding its settings."""
    from fsmtool.optimize.record import files_read

    for key, flag in FLAG_NAMES.items():  # a quick run's flags: a search file states these itself
        if getattr(args, key) is not None:
            raise UsageError(f"{flag} is for a machine file; a search file states it (docs/optimize.md)")
    if "duration" in given:
        given["duration"] = args.duration
    search = replace(search, **given)
    return run_search(args, search, files_read(search, args.file),
                      machine_file=Path(args.file).parent / search.machine_path)


def run_search(args, search, files: list[dict], *, machine_file, flags: dict | None = None,
               target: float | None = None, ask: str = ASK_TARGET) -> int:
    """Run ``search`` into ``args.out`` (or resume it): ``flags`` and ``target`` [m/s] for a quick run."""
    from fsmtool.cli.outputs import (
        SEARCH_FILES,
        SEARCH_KEPT,
        check_replaceable,
        claim_in_place,
        default_out,
        manifest,
    )
    from fsmtool.optimize.backend import backend, check_backend
    from fsmtool.optimize.engine import SearchRun
    from fsmtool.spec import limits

    if search.generations * search.population > limits.MAX_EVALUATIONS:
        raise UsageError(f"--generations x --population is {search.generations * search.population} "
                         f"evaluations; a search makes at most {limits.MAX_EVALUATIONS}")
    if search.method == "cma":
        from fsmtool.optimize.search import require_cma

        require_cma(import_it=False)
    check_backend(args.backend, args.address)  # a usage error before the folder is touched
    out = Path(args.out) if args.out else default_out(search.name, "-optimize")
    runner = SearchRun(search, None, target=target, ask=ask)
    if runner.space.dimension == 0:
        raise UsageError(f"'{args.file}' names nothing to search: give 'parameters'")
    keys = runner.space.keys
    if args.resume:  # the whole checkpoint is checked here: a refused resume leaves the folder as it was
        start = _resume(out / CHECKPOINT, search, files, keys, runner, flags)
    elif (out / CHECKPOINT).exists():
        raise UsageError(f"'{out / CHECKPOINT}' exists: pass --resume to continue that search, or "
                         "choose another --out")
    else:
        start = None
    # A folder of someone else's files is refused before Ray starts (seconds); a Ray that cannot be
    # started or reached is refused before the folder is touched.
    check_replaceable(Path(os.path.realpath(out)), SEARCH_FILES, out)
    runner.backend = backend(args.backend, args.address)
    try:
        # The folder is the search's: result.json, report.html (written at the end) and stale temporaries
        # go, what a resume continues stays; before any simulation, so a bad folder is found first.
        claim_in_place(out, SEARCH_FILES, keep=SEARCH_KEPT if args.resume else (),
                       record=manifest("optimize", search.name, [], complete=False))
        if hasattr(runner.backend, "where"):  # which cluster the tasks (and their pickled results) go to
            print(f"backend: {runner.backend.where()}", file=sys.stderr)
        return _loop(args, runner, out, (files, keys, flags), machine_file, start)
    finally:
        runner.backend.close()


def _resume(path: Path, search, files, keys, runner, flags):
    from fsmtool.optimize.engine import labels
    from fsmtool.optimize.record import mismatches, read_search_checkpoint, run_state_of
    from fsmtool.optimize.resume import check_run, list_bounds, size_limit
    from fsmtool.optimize.search import restore

    training, heldout = labels(search.training), labels(search.heldout)
    limit = size_limit(search, keys, files, training, heldout)
    saved = read_search_checkpoint(path, limit, list_bounds(search, len(keys)))
    differ = mismatches(saved, search, files, keys, flags)
    if differ:
        what = "machine and options" if flags is not None else "files and options"
        raise UsageError(f"checkpoint '{path}' is of another search: it was made with {'; '.join(differ)}. "
                         f"Resume with the same {what} (only --generations may change), or start a new "
                         "search in another --out")
    run = run_state_of(saved, path)
    check_run(run, search, len(keys), training, heldout, path)
    try:
        restore(runner.space, runner.config, run.search)
    except FsmtoolError as exc:
        raise FsmtoolError(f"checkpoint '{path}': {exc}") from None
    return run


def _loop(args, runner, out: Path, made: tuple, machine_file, run) -> int:
    from fsmtool.cli.outputs import MANIFEST, SEARCH_FILES, manifest, write_errors
    from fsmtool.optimize.backend import BackendError
    from fsmtool.optimize.record import checkpoint_data, history_csv
    from fsmtool.report.files import write_atomic, write_json
    from fsmtool.report.search import write_progress, write_report

    search, (files, keys, flags) = runner.search, made
    with write_errors(out):
        if run is None:
            run = runner.start()
        base = run.baseline["training"]
        print(f"baseline cost {base['cost']:.4g} on {len(search.training)} training scenario(s)",
              file=sys.stderr)

        def save(run) -> None:
            write_json(out / CHECKPOINT, checkpoint_data(search, files, keys, run, flags))
            write_atomic(out / "history.csv", history_csv(keys, run.terms, run.records))
            _write_best(runner, run, out, machine_file, flags)
            write_progress(out / PROGRESS, run.records, run.heldout)

        save(run)
        show = Progress(search.generations * search.population + 1, run.search.evaluations)
        try:
            for generation, after in runner.generations(run):
                run = after
                save(run)
                show.generation(generation, search.generations, getattr(runner.backend, "nodes", ()))
        except KeyboardInterrupt:
            return interrupted(show, out)
        except BackendError as exc:  # a lost node or head: the finished generations are saved
            show.close()
            raise BackendError(f"{exc}; every finished generation is saved in '{out / CHECKPOINT}': "
                               "continue with --resume (and the same options)") from None
        show.close()
        result = _result(runner, run, flags)
        write_json(out / "result.json", result)
        write_report(out / "report.html", result)
        write_json(out / MANIFEST, manifest("optimize", search.name, SEARCH_FILES,
                                            generations=run.search.generation))
    print(outcome(result, out))
    return 0


def outcome(result: dict, out: Path) -> str:
    """What a finished search prints: the best cost against the baseline's, the parameters it changed and
    where its files are (result.json holds the whole result; printing it buried these lines)."""
    from fsmtool.cli.summary import figure
    from fsmtool.findings import printable

    base, best = result["baseline"]["training"]["cost"], result["best"]["training"]["cost"]
    change = figure(100 * (best - base) / abs(base), "+.1f", " %") if base else "-"
    lines = [f"best cost {figure(best, '.4g')} against the baseline's {figure(base, '.4g')} ({change}) after "
             f"{result['evaluations']} evaluations"]
    held = (result["best"].get("heldout") or {}).get("cost")
    if held is not None:
        lines.append(f"  held out: {figure(held, '.4g')} (baseline "
                     f"{figure((result['baseline'].get('heldout') or {}).get('cost'), '.4g')})")
    lines += [f"  {c['parameter']}: {figure(c['before'], '.5g')} -> {figure(c['after'], '.5g')}"
              for c in result["changes"]]
    lines += [f"  best machine: {out / 'best.yaml'}", f"  result: {out / 'result.json'}, report: "
              f"{out / 'report.html'}"]
    return "\n".join(printable(line) for line in lines)  # parameter paths and the folder are the user's


def _result(runner, run, flags) -> dict:
    from fsmtool.optimize.edit import optimized_name
    from fsmtool.optimize.summary import result_of

    return result_of(runner, run, optimized_name(runner.search.machine.name), flags)


def _write_best(runner, run, out: Path, machine_file, flags) -> None:
    from fsmtool.optimize.edit import best_text, optimized_name
    from fsmtool.optimize.summary import description_of
    from fsmtool.report.files import write_atomic

    search, state = runner.search, run.search
    result = _result(runner, run, flags)
    changes = {c["parameter"]: c["after"] for c in result["changes"]}
    what = f"from machine '{search.machine.name}'" if flags is not None else f"search '{search.name}'"
    header = (f"# Found by fsmtool optimize, {what}: generation {state.generation}, "
              f"{state.evaluations} evaluations, training cost {state.best_cost:.4g}\n")
    text = best_text(machine_file, search.machine, runner.space.machine_at(state.best_x), changes,
                     name=optimized_name(search.machine.name),
                     description=description_of(search.machine.description, result), out=out, header=header)
    write_atomic(out / "best.yaml", text)


class Progress:
    """A progress bar with the best so far and the time left on a terminal; one line a generation else."""

    def __init__(self, total: int, done: int) -> None:
        import time

        from fsmtool.cli.progress import ProgressBar

        self.bar = ProgressBar("search", unit="evaluations")
        self.total, self.first, self.started, self.clock = total, done, time.perf_counter(), time.perf_counter

    def generation(self, generation, generations: int, nodes=()) -> None:
        """A line per generation (the bar on a terminal); ``nodes``: the Ray nodes its tasks ran on."""
        state = generation.state
        if self.bar.enabled:
            elapsed, done = self.clock() - self.started, state.evaluations - self.first
            left = elapsed / done * (self.total - state.evaluations) if done else 0.0
            self.bar.label = f"best {state.best_cost:9.3f}  {_clock(left)} left"
            self.bar.delay = 0.0
            self.bar(state.evaluations, self.total)
            return
        mark = "*" if generation.improved else " "
        on = f"  on {len(nodes)} node(s): {printable(', '.join(nodes))}" if nodes else ""
        print(f"{mark} generation {generation.index:3d}/{generations}  best {state.best_cost:9.2f}  this "
              f"{generation.costs.min():9.2f}  sigma {state.sigma:.3f}{on}", file=sys.stderr)

    def close(self) -> None:
        self.bar.close()


def interrupted(show: Progress, out: Path) -> int:
    """Ctrl-C in a search: the last checkpoint holds every finished generation; say how to go on."""
    show.close()
    print(f"interrupted: progress is saved in {out / CHECKPOINT}; continue with --resume", file=sys.stderr)
    return 130


def _clock(seconds: float) -> str:
    seconds = int(round(seconds))
    return f"{seconds // 3600:d}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"
