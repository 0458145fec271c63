"""``fsmtool optimize``: search a machine's gains; checkpoint every generation so no work is lost."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from fsmtool.errors import FsmtoolError, UsageError
from fsmtool.optimize.checkpoint import CHECKPOINT

OUTPUTS = (CHECKPOINT, "best.yaml", "result.json")  # what an optimize folder holds (and its manifest)


# The command line's own defaults (a search file states its own; a flag given overrides it).
DEFAULTS = {"method": "local", "generations": 20, "population": 16, "duration": "10", "sigma": 0.3,
            "seed": 0}


def add_parser(parser) -> None:
    parser.add_argument("file", help="machine file whose default gains are searched, or a search file "
                        "(kind: search) naming the machine, parameters, objective and scenarios")
    parser.add_argument("--method", choices=("local", "cma"),
                        help="local: the course project's random local search (default); cma: CMA-ES")
    parser.add_argument("--generations", type=int, metavar="N", help="default 20")
    parser.add_argument("--population", type=int, metavar="N",
                        help="candidates per generation, simulated as one batch (default 16)")
    parser.add_argument("--duration", metavar="S", help="simulated time of each evaluation [s] (default 10)")
    parser.add_argument("--sigma", type=float, help="initial step in log-gain units (default 0.3)")
    parser.add_argument("--gain-range", type=float, metavar="F",
                        help="each gain stays within [k0/F, k0*F] (default 4; machine files only)")
    parser.add_argument("--min-speed", type=float, metavar="MPS",
                        help="required mean speed [m/s] (default: 90%% of the machine's own speed, if it "
                        "stays up; a machine that stays put must keep staying put; machine files only)")
    parser.add_argument("--scenario", metavar="FILE",
                        help="scenario every candidate runs in (pushes, balls, terrain), so that the "
                        "search keeps gains that stay up; default: flat ground (machine files only)")
    parser.add_argument("--seed", type=int, metavar="N", help="default 0")
    parser.add_argument("--backend", choices=("local", "ray"), default="local",
                        help="local: batches here (default); ray: the same batches as Ray tasks (search "
                        "files; pip install 'fsmtool[ray]')")
    parser.add_argument("--address", metavar="ADDR",
                        help="the Ray cluster to use (ray://HOST:10001 or auto); default: start a local Ray")
    parser.add_argument("--out", metavar="DIR", help="output folder (default runs/<name>-optimize)")
    parser.add_argument("--resume", action="store_true",
                        help=f"continue from DIR/{CHECKPOINT}: the same machine and options (only "
                        "--generations may change)")


def run(args) -> int:
    from fsmtool.cli.inputs import read_spec
    from fsmtool.cli.outputs import claim_in_place, default_out, manifest
    from fsmtool.optimize import GainSpace, SearchConfig
    from fsmtool.optimize.checkpoint import file_digest
    from fsmtool.spec import Composite, Machine
    from fsmtool.spec.scenario import Scenario
    from fsmtool.spec.search import Search

    given = {k: getattr(args, k) for k in DEFAULTS if getattr(args, k) is not None}
    for key, value in DEFAULTS.items():
        setattr(args, key, given.get(key, value))
    _check_options(args)
    machine = read_spec(args.file, (Machine, Composite, Search))
    if isinstance(machine, Composite):
        raise UsageError(f"'{args.file}' is a composite file; a machine file is expected here (to search a "
                         "composite, name it in a search file: docs/optimize.md)")
    if isinstance(machine, Search):
        from fsmtool.cli.search import run_search_file

        return run_search_file(args, machine, given)
    if args.backend != "local" or args.address:
        raise UsageError("--backend and --address take a search file (kind: search); see docs/optimize.md")
    if args.method == "cma":
        from fsmtool.optimize.search import require_cma

        require_cma(import_it=False)
    args.gain_range = 4.0 if args.gain_range is None else args.gain_range
    scenario = read_spec(args.scenario, (Scenario,), role="scenario file") if args.scenario else None
    try:  # bad flag values are usage errors (exit 2), whatever layer finds them
        config = SearchConfig(args.method, args.generations, args.population, args.sigma, args.duration,
                              args.seed, scenario=scenario)
        space = GainSpace.of(machine, args.gain_range)
    except UsageError:
        raise
    except FsmtoolError as exc:
        raise UsageError(str(exc)) from None
    out = Path(args.out) if args.out else default_out(machine.name, "-optimize")
    search = {"machine": machine.name, "machine_sha256": file_digest(args.file),
              "keys": [f"{k}.{p}" for k, p in space.keys], "settings": _settings(args, scenario)}
    if args.resume:
        start = _resume(out / CHECKPOINT, search, config, space)
    elif (out / CHECKPOINT).exists():
        raise UsageError(f"'{out / CHECKPOINT}' exists: pass --resume to continue that search, or "
                         "choose another --out")
    else:
        start = None
    # The folder is the search's: result.json (written at the end) and stale temporaries go, the
    # checkpoint and best.yaml of a resumed search stay; before any simulation, so a bad folder is found.
    claim_in_place(out, OUTPUTS, keep=(CHECKPOINT, "best.yaml") if args.resume else (),
                   record=manifest("optimize", machine.name, [], complete=False))
    return _search(args, machine, space, config, out, search, start)


def _check_options(args) -> None:
    """Every number on the command line within its bounds (limits.py), named with its value."""
    from fsmtool.cli.options import integer, number, seconds, seed
    from fsmtool.spec import limits

    integer(args.generations, "--generations", 1, limits.MAX_GENERATIONS)
    integer(args.population, "--population", 1, limits.MAX_POPULATION)
    args.duration = seconds(args.duration, "--duration")
    number(args.sigma, "--sigma", 0.0, limits.MAX_SIGMA, above_low=True)
    number(args.gain_range, "--gain-range", 1.0, limits.MAX_GAIN_RANGE, above_low=True)
    number(args.min_speed, "--min-speed", 0.0, limits.MAX_SPEED, unit="m/s")
    seed(args.seed)


def _settings(args, scenario) -> dict:
    """The options that decide what a cost means and which candidates are drawn: a resume repeats them."""
    from fsmtool.optimize.checkpoint import file_digest

    where = None
    if scenario is not None:
        where = {"path": str(Path(args.scenario).resolve()), "sha256": file_digest(args.scenario)}
    return {"method": args.method, "population": args.population, "duration": args.duration,
            "sigma": args.sigma, "gain_range": args.gain_range, "min_speed": args.min_speed,
            "seed": args.seed, "scenario": where}


def _resume(path: Path, search: dict, config, space):
    """(state, objective, baseline) of checkpoint ``path``, refused unless it is this very search."""
    from fsmtool.optimize import Objective
    from fsmtool.optimize.checkpoint import mismatches, read_checkpoint, state_of
    from fsmtool.optimize.search import restore

    saved = read_checkpoint(path)
    differ = mismatches(saved, **search)
    if differ:
        raise UsageError(f"checkpoint '{path}' is of another search: it was made with "
                         f"{'; '.join(differ)}. Resume with the same machine and options (only "
                         "--generations may change), or start a new search in another --out")
    state = state_of(saved, path)
    try:
        restore(space, config, state)  # a state that does not replay is refused before the folder is touched
    except FsmtoolError as exc:
        raise FsmtoolError(f"checkpoint '{path}': {exc}") from None
    return state, Objective(config.duration, saved["min_speed"]), saved["baseline"]


def _search(args, machine, space, config, out: Path, search: dict, start) -> int:
    import numpy as np

    from fsmtool.body import body_of
    from fsmtool.cli.outputs import MANIFEST, manifest, write_errors
    from fsmtool.optimize import Objective, start_state
    from fsmtool.optimize import search as run_search
    from fsmtool.optimize.checkpoint import checkpoint_data
    from fsmtool.optimize.engine import is_gait
    from fsmtool.optimize.search import simulate_points
    from fsmtool.report.files import write_json

    biped = body_of(machine).biped
    if start is None:
        [base_run] = simulate_points(space, np.zeros((1, space.dimension)), config, biped)
        if args.min_speed is None and base_run.fell and is_gait(machine):
            why = base_run.fall_reason or "a fall"
            raise UsageError(f"'{args.file}' falls in its own run ({why}), so its "
                             "speed is no floor to keep: give --min-speed MPS, the mean speed to reach")
        objective = (Objective(config.duration, args.min_speed) if args.min_speed is not None
                     else Objective.for_baseline(config.duration, base_run))
        base_score = objective.score(base_run)
        state, baseline = start_state(space, base_score, config), base_score.__dict__
    else:
        state, objective, baseline = start

    def save(state) -> None:
        write_json(out / CHECKPOINT, checkpoint_data(file=str(args.file), min_speed=objective.min_speed,
                                                     baseline=baseline, state=state, **search))
        _write_best(args, machine, space, state, baseline, out)

    print(f"baseline cost {baseline['cost']:.2f} (effort {baseline['effort_rate']:.2f} rad/s, "
          f"speed {baseline['mean_speed_mps']:.2f} m/s, fell {baseline['fell']})", file=sys.stderr)
    show = Progress(config.generations * config.population + 1, state.evaluations)
    with write_errors(out):
        save(state)
        try:
            for generation in run_search(space, objective, config, biped, state):
                save(generation.state)
                show.generation(generation, config.generations)
                state = generation.state
        except KeyboardInterrupt:
            return interrupted(show, out)
        show.close()
        result = {"baseline": baseline, "best": state.best_score, "best_gains": space.describe(state.best_x),
                  "changes": _gain_changes(space, state.best_x),
                  "evaluations": state.evaluations, "generations": state.generation}
        write_json(out / "result.json", result)
        write_json(out / MANIFEST, manifest("optimize", machine.name, OUTPUTS,
                                                      generations=state.generation))
    print(json.dumps(result, indent=2))
    print(f"best machine: {out / 'best.yaml'}", file=sys.stderr)
    return 0


def _gain_changes(space, x) -> list[dict]:
    """The gains the search changed, before and after (as best.yaml holds them, rounded)."""
    best = space.machine_at(x)
    out = []
    for (key, part), before in zip(space.keys, space.start, strict=True):
        after = float(getattr(best.gains[key], part))
        if after != before:
            out.append({"parameter": f"gains.{key}.{part}", "before": float(before), "after": after})
    return out


def _write_best(args, machine, space, state, baseline, out: Path) -> None:
    """best.yaml: the machine file, its changed gains edited in place, renamed, the figures described."""
    from fsmtool.optimize.edit import best_text, optimized_name
    from fsmtool.report.files import write_atomic

    best = space.machine_at(state.best_x)
    changes = {c["parameter"]: c["after"] for c in _gain_changes(space, state.best_x)}
    score = state.best_score
    first = machine.description.split(". ")[0].strip().rstrip(".")
    description = (f"{first + '. ' if first else ''}Found by fsmtool optimize ({args.method}, "
                   f"{state.evaluations} evaluations, seed {args.seed}, {args.duration:g} s runs) from "
                   f"'{machine.name}': cost {baseline['cost']:.4g} -> {score['cost']:.4g}, mean speed "
                   f"{baseline['mean_speed_mps']:.2f} -> {score['mean_speed_mps']:.2f} m/s, fell "
                   f"{str(baseline['fell']).lower()} -> {str(score['fell']).lower()}.")
    text = best_text(args.file, machine, best, changes, name=optimized_name(machine.name),
                     description=description, out=out, header=_best_header(machine, state))
    write_atomic(out / "best.yaml", text)


class Progress:
    """A progress bar with the best so far and the time left on a terminal; one line a generation else."""

    def __init__(self, total: int, done: int) -> None:
        import time

        from fsmtool.cli.progress import ProgressBar

        self.bar = ProgressBar("search", unit="evaluations")
        self.total, self.first, self.started, self.clock = total, done, time.perf_counter(), time.perf_counter

    def generation(self, generation, generations: int) -> None:
        state = generation.state
        if self.bar.enabled:
            elapsed, done = self.clock() - self.started, state.evaluations - self.first
            left = elapsed / done * (self.total - state.evaluations) if done else 0.0
            self.bar.label = f"best {state.best_cost:9.3f}  {_clock(left)} left"
            self.bar.delay = 0.0
            self.bar(state.evaluations, self.total)
            return
        mark = "*" if generation.improved else " "
        print(f"{mark} generation {generation.index:3d}/{generations}  best {state.best_cost:9.2f}  this "
              f"{generation.costs.min():9.2f}  sigma {state.sigma:.3f}", file=sys.stderr)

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


def _best_header(machine, state) -> str:
    return (f"# Gains found by fsmtool optimize from machine '{machine.name}': generation "
            f"{state.generation}, {state.evaluations} evaluations, cost {state.best_cost:.3f}\n")
