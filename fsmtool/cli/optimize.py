"""``fsmtool optimize``: search a machine's gains; checkpoint every generation so no work is lost."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from fsmtool.errors import FsmtoolError, UsageError
from fsmtool.optimize.checkpoint import CHECKPOINT

OUTPUTS = (CHECKPOINT, "best.yaml", "result.json")  # what an optimize folder holds (and its manifest)


def add_parser(parser) -> None:
    parser.add_argument("file", help="machine YAML file whose default gains are searched")
    parser.add_argument("--method", default="local", choices=("local", "cma"),
                        help="local: the course project's random local search (default); cma: CMA-ES")
    parser.add_argument("--generations", type=int, default=20, metavar="N", help="default 20")
    parser.add_argument("--population", type=int, default=16, metavar="N",
                        help="candidates per generation, simulated as one batch (default 16)")
    parser.add_argument("--duration", default="10", metavar="S",
                        help="simulated time of each evaluation [s] (default 10)")
    parser.add_argument("--sigma", type=float, default=0.3, help="initial step in log-gain units")
    parser.add_argument("--gain-range", type=float, default=4.0, metavar="F",
                        help="each gain stays within [k0/F, k0*F] (default 4)")
    parser.add_argument("--min-speed", type=float, metavar="MPS",
                        help="required mean speed [m/s] (default: 90%% of the machine's own speed; "
                        "a machine that stays put must keep staying put)")
    parser.add_argument("--scenario", metavar="FILE",
                        help="scenario every candidate runs in (pushes, balls, terrain), so that the "
                        "search keeps gains that stay up; default: flat ground")
    parser.add_argument("--seed", type=int, default=0, metavar="N")
    parser.add_argument("--out", metavar="DIR", help="output folder (default runs/<name>-optimize)")
    parser.add_argument("--resume", action="store_true",
                        help=f"continue from DIR/{CHECKPOINT}: the same machine and options (only "
                        "--generations may change)")


def run(args) -> int:
    from fsmtool.cli.inputs import read_spec
    from fsmtool.cli.outputs import claim_in_place, default_out, manifest
    from fsmtool.optimize import GainSpace, SearchConfig
    from fsmtool.optimize.checkpoint import file_digest
    from fsmtool.spec import Machine
    from fsmtool.spec.scenario import Scenario

    _check_options(args)
    machine = read_spec(args.file, (Machine,))  # a composite's machines are optimised one by one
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
    from fsmtool.load import dump_machine
    from fsmtool.optimize import Objective, start_state
    from fsmtool.optimize import search as run_search
    from fsmtool.optimize.checkpoint import checkpoint_data
    from fsmtool.optimize.search import simulate_points
    from fsmtool.report.files import write_atomic, write_json

    biped = body_of(machine).biped
    if start is None:
        [base_run] = simulate_points(space, np.zeros((1, space.dimension)), config, biped)
        objective = (Objective(config.duration, args.min_speed) if args.min_speed is not None
                     else Objective.for_baseline(config.duration, base_run))
        base_score = objective.score(base_run)
        state, baseline = start_state(space, base_score, config), base_score.__dict__
    else:
        state, objective, baseline = start

    def save(state) -> None:
        write_json(out / CHECKPOINT, checkpoint_data(file=str(args.file), min_speed=objective.min_speed,
                                                     baseline=baseline, state=state, **search))
        write_atomic(out / "best.yaml", _best_header(machine, state) + dump_machine(
            space.machine_at(state.best_x), str(out)))

    print(f"baseline cost {baseline['cost']:.2f} (effort {baseline['effort_rate']:.2f} rad/s, "
          f"speed {baseline['mean_speed_mps']:.2f} m/s, fell {baseline['fell']})", file=sys.stderr)
    with write_errors(out):
        save(state)
        try:
            for generation in run_search(space, objective, config, biped, state):
                save(generation.state)
                mark = "*" if generation.improved else " "
                print(f"{mark} generation {generation.index:3d}/{config.generations}  best "
                      f"{generation.state.best_cost:9.2f}  this {generation.costs.min():9.2f}  "
                      f"sigma {generation.state.sigma:.3f}", file=sys.stderr)
                state = generation.state
        except KeyboardInterrupt:
            print(f"interrupted: progress is saved in {out / CHECKPOINT}; continue with --resume",
                  file=sys.stderr)
            return 130
        result = {"baseline": baseline, "best": state.best_score, "best_gains": space.describe(state.best_x),
                  "evaluations": state.evaluations, "generations": state.generation}
        write_json(out / "result.json", result)
        write_json(out / MANIFEST, manifest("optimize", machine.name, OUTPUTS,
                                                      generations=state.generation))
    print(json.dumps(result, indent=2))
    print(f"best machine: {out / 'best.yaml'}", file=sys.stderr)
    return 0


def _best_header(machine, state) -> str:
    return (f"# Gains found by fsmtool optimize from machine '{machine.name}': generation "
            f"{state.generation}, {state.evaluations} evaluations, cost {state.best_cost:.3f}\n")
