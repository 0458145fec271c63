"""``fsmtool optimize``: search a machine's gains; checkpoint every generation so no work is lost."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from fsmtool.errors import FsmtoolError, UsageError

CHECKPOINT = "checkpoint.json"


def add_parser(parser) -> None:
    parser.add_argument("file", help="machine YAML file whose default gains are searched")
    parser.add_argument("--method", default="local", choices=("local", "cma"),
                        help="local: the course project's random local search (default); cma: CMA-ES")
    parser.add_argument("--generations", type=int, default=20, metavar="N", help="default 20")
    parser.add_argument("--population", type=int, default=16, metavar="N",
                        help="candidates per generation, simulated as one batch (default 16)")
    parser.add_argument("--duration", type=float, default=10.0, metavar="S",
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
                        help=f"continue from DIR/{CHECKPOINT} (same machine and method)")


def run(args) -> int:
    import numpy as np

    from fsmtool.cli.inputs import read_spec
    from fsmtool.cli.outputs import prepare_dir
    from fsmtool.load import dump_machine
    from fsmtool.optimize import GainSpace, Objective, SearchConfig, SearchState, search, start_state
    from fsmtool.optimize.search import simulate_points
    from fsmtool.report.files import write_atomic, write_json
    from fsmtool.sim.biped import load_bundled
    from fsmtool.spec import Machine
    from fsmtool.spec.scenario import Scenario

    path = Path(args.file)
    machine = read_spec(args.file, (Machine,))  # a composite's machines are optimised one by one
    scenario = read_spec(args.scenario, (Scenario,), role="scenario file") if args.scenario else None
    scenario_path = str(Path(args.scenario).resolve()) if args.scenario else None
    try:  # bad flag values are usage errors (exit 2), whatever layer finds them
        config = SearchConfig(args.method, args.generations, args.population, args.sigma, args.duration,
                              args.seed, scenario=scenario)
        space = GainSpace.of(machine, args.gain_range)
    except UsageError:
        raise
    except FsmtoolError as exc:
        raise UsageError(str(exc)) from None
    out = prepare_dir(args.out or Path("runs") / f"{machine.name}-optimize")
    biped = load_bundled(machine.model)
    checkpoint_path = out / CHECKPOINT

    if args.resume:
        saved = _read_checkpoint(checkpoint_path, machine, config, space, scenario_path)
        state = SearchState.from_dict(saved["state"])
        objective = Objective(config.duration, saved["min_speed"])
        baseline = saved["baseline"]
    else:
        if checkpoint_path.exists():
            raise UsageError(f"'{checkpoint_path}' exists: pass --resume to continue that search, or "
                             "choose another --out")
        [base_run] = simulate_points(space, np.zeros((1, space.dimension)), config, biped)
        objective = (Objective(config.duration, args.min_speed) if args.min_speed is not None
                     else Objective.for_baseline(config.duration, base_run))
        base_score = objective.score(base_run)
        baseline = base_score.__dict__
        state = start_state(space, base_score, config)

    def save(state) -> None:
        write_json(checkpoint_path, {
            "machine": machine.name, "file": str(path), "method": config.method,
            "keys": [f"{k}.{p}" for k, p in space.keys], "min_speed": objective.min_speed,
            "scenario": scenario_path, "baseline": baseline,
            "config": {k: v for k, v in config.__dict__.items() if k != "scenario"},
            "state": state.to_dict()})
        write_atomic(out / "best.yaml", _best_header(machine, state) + dump_machine(
            space.machine_at(state.best_x)))

    save(state)
    print(f"baseline cost {baseline['cost']:.2f} (effort {baseline['effort_rate']:.2f} rad/s, "
          f"speed {baseline['mean_speed_mps']:.2f} m/s, fell {baseline['fell']})", file=sys.stderr)
    try:
        for generation in search(space, objective, config, biped, state):
            save(generation.state)
            mark = "*" if generation.improved else " "
            print(f"{mark} generation {generation.index:3d}/{config.generations}  best "
                  f"{generation.state.best_cost:9.2f}  this {generation.costs.min():9.2f}  "
                  f"sigma {generation.state.sigma:.3f}", file=sys.stderr)
            state = generation.state
    except KeyboardInterrupt:
        print(f"interrupted: progress is saved in {checkpoint_path}; continue with --resume",
              file=sys.stderr)
        return 130
    result = {"baseline": baseline, "best": state.best_score, "best_gains": space.describe(state.best_x),
              "evaluations": state.evaluations, "generations": state.generation}
    write_json(out / "result.json", result)
    print(json.dumps(result, indent=2))
    print(f"best machine: {out / 'best.yaml'}", file=sys.stderr)
    return 0


def _read_checkpoint(path: Path, machine, config, space, scenario: str | None) -> dict:
    if not path.is_file():
        raise UsageError(f"nothing to resume: '{path}' does not exist")
    try:
        saved = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise FsmtoolError(f"cannot read checkpoint '{path}': {exc}") from None
    keys = [f"{k}.{p}" for k, p in space.keys]
    for what, theirs, ours in (("machine", saved.get("machine"), machine.name),
                               ("method", saved.get("method"), config.method),
                               ("gains", saved.get("keys"), keys),
                               ("scenario", saved.get("scenario"), scenario)):
        if theirs != ours:
            raise UsageError(f"checkpoint '{path}' is for {what} {theirs!r}, this run is {ours!r}")
    return saved


def _best_header(machine, state) -> str:
    return (f"# Gains found by fsmtool optimize from machine '{machine.name}': generation "
            f"{state.generation}, {state.evaluations} evaluations, cost {state.best_cost:.3f}\n")
