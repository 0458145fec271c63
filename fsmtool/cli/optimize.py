"""``fsmtool optimize``: the one front door of the search, for a search file or a machine file and flags.

A machine file with flags is a quick run: the flags build the Search a search file with only ``machine:``
would (fsmtool/optimize/quick.py), and both run through the same engine, checkpoint and outputs
(fsmtool/cli/search.py).
"""

from __future__ import annotations

from fsmtool.errors import UsageError
from fsmtool.optimize.checkpoint import CHECKPOINT
from fsmtool.spec.settings import DEFAULT_RANGE, METHODS, SPEED_SHARE
from fsmtool.spec.settings import DEFAULTS as SEARCH

# The settings a flag may give, at the search's defaults (a search file states its own; a flag given
# overrides it); a search file's holdout_every has no flag.
DEFAULTS = {key: SEARCH[key] for key in ("method", "generations", "population", "duration", "sigma", "seed")}


def add_parser(parser) -> None:
    parser.add_argument("file", help="machine file whose default gains are searched, or a search file "
                        "(kind: search) naming the machine, parameters, objective and scenarios")
    parser.add_argument("--method", choices=METHODS,
                        help="local: the course project's random local search (default); cma: CMA-ES")
    parser.add_argument("--generations", type=int, metavar="N", help=f"default {DEFAULTS['generations']}")
    parser.add_argument("--population", type=int, metavar="N", help="candidates per generation, simulated "
                        f"as one batch (default {DEFAULTS['population']})")
    parser.add_argument("--duration", metavar="S",
                        help=f"simulated time of each evaluation [s] (default {DEFAULTS['duration']:g})")
    parser.add_argument("--sigma", type=float,
                        help=f"initial step in log-gain units (default {DEFAULTS['sigma']:g})")
    parser.add_argument("--gain-range", type=float, metavar="F", help="each gain stays within [k0/F, k0*F] "
                        f"(default {DEFAULT_RANGE:g}; machine files only)")
    parser.add_argument("--min-speed", type=float, metavar="MPS",
                        help=f"required mean speed [m/s] (default: {100 * SPEED_SHARE:.0f}%% of the "
                        "machine's own speed, if it stays up; a machine that stays put must keep staying "
                        "put; machine files only)")
    parser.add_argument("--scenario", metavar="FILE",
                        help="scenario every candidate runs in (pushes, balls, terrain), so that the "
                        "search keeps gains that stay up; default: flat ground (machine files only)")
    parser.add_argument("--seed", type=int, metavar="N", help=f"default {DEFAULTS['seed']}")
    parser.add_argument("--backend", choices=("local", "ray"), default="local",
                        help="local: batches here (default); ray: the same batches as Ray tasks "
                        "(pip install 'fsmtool[ray]')")
    parser.add_argument("--address", metavar="ADDR",
                        help="the Ray cluster to use (HOST:PORT, ray://HOST:10001, or auto: this node's "
                        "cluster); default: start a private local Ray, whatever RAY_ADDRESS says")
    parser.add_argument("--out", metavar="DIR", help="output folder (default runs/<name>-optimize)")
    parser.add_argument("--resume", action="store_true",
                        help=f"continue from DIR/{CHECKPOINT}: the same machine and options (only "
                        "--generations may change)")


def run(args) -> int:
    from fsmtool.cli.inputs import read_spec
    from fsmtool.cli.search import run_search, run_search_file
    from fsmtool.optimize.quick import flags_of, quick_search
    from fsmtool.optimize.record import files_read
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
        return run_search_file(args, machine, given)
    args.gain_range = DEFAULT_RANGE if args.gain_range is None else args.gain_range
    scenario = read_spec(args.scenario, (Scenario,), role="scenario file") if args.scenario else None
    search = quick_search(machine, args.file, method=args.method, generations=args.generations,
                          population=args.population, duration=args.duration, sigma=args.sigma,
                          seed=args.seed, gain_range=args.gain_range, scenario=scenario,
                          scenario_file=args.scenario)
    return run_search(args, search, files_read(search, None), machine_file=args.file,
                      flags=flags_of(args.gain_range, args.min_speed, args.scenario), target=args.min_speed,
                      ask=f"give --min-speed MPS, the mean speed '{args.file}' is to reach")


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
