"""``fsmtool`` entry point: parses the verb, runs it, turns FsmtoolError into a message and an exit code."""

from __future__ import annotations

import argparse
import importlib
import os
import sys

from fsmtool import __version__
from fsmtool.errors import FsmtoolError, MachineError

# Verb modules are imported lazily by name so that `fsmtool validate` never pays for mujoco or casadi.
VERBS = {
    "new": ("fsmtool.cli.new", "write a new machine file from a shipped one (walk, stand, run, ...)"),
    "validate": ("fsmtool.cli.validate", "check machine, composite and scenario files"),
    "simulate": ("fsmtool.cli.simulate", "run a machine on the biped and write metrics"),
    "models": ("fsmtool.cli.models", "list the bundled biped models"),
    "view": ("fsmtool.cli.view", "play a machine (in a scenario) in MuJoCo's interactive viewer"),
    "optimize": ("fsmtool.cli.optimize", "search a machine's PD gains (local search or CMA-ES)"),
    "studio": ("fsmtool.cli.studio", "author a machine live in the browser: re-run on save, sliders, pushes"),
    "stress": ("fsmtool.cli.stress", "a gait's push-recovery map and its crossing rate on random courses"),
    "compare": ("fsmtool.cli.compare", "put simulate run folders side by side in compare.html"),
    "doctor": ("fsmtool.cli.doctor", "say which control step runs here (native C or numpy) and why"),
}


class _Parser(argparse.ArgumentParser):
    """argparse that exits 2 with a one-line message (never a traceback) on bad usage."""

    def error(self, message: str) -> None:  # noqa: D401 - argparse API
        self.print_usage(sys.stderr)
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser(verb: str | None = None) -> argparse.ArgumentParser:
    parser = _Parser(prog="fsmtool", description="Author biped gaits as data and run them in MuJoCo.")
    parser.add_argument("--version", action="version", version=f"fsmtool {__version__}")
    sub = parser.add_subparsers(dest="verb", metavar="VERB", parser_class=_Parser)
    sub.required = True
    for name, (module_name, help_text) in VERBS.items():
        if verb is not None and name != verb:
            # Keep the other verbs listed in --help without importing their modules.
            sub.add_parser(name, help=help_text, add_help=False)
            continue
        module = importlib.import_module(module_name)
        module.add_parser(sub.add_parser(name, help=help_text, description=help_text))
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    verb = next((a for a in argv if not a.startswith("-")), None)
    parser = build_parser(verb if verb in VERBS else None)
    args = parser.parse_args(argv)
    module = importlib.import_module(VERBS[args.verb][0])
    try:
        return int(module.run(args) or 0)
    except MachineError as exc:
        # every finding, as `fsmtool validate` prints them: the user fixes them all in one go
        count = len(exc.findings)
        print(f"fsmtool {args.verb}: error: the file is invalid ({count} finding{'s' * (count != 1)}):",
              file=sys.stderr)
        for finding in exc.findings:
            print(finding.render(), file=sys.stderr)
        return exc.exit_code
    except FsmtoolError as exc:
        print(f"fsmtool {args.verb}: error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print(f"fsmtool {args.verb}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # the reader went away (`fsmtool simulate --json | head`): not an error of ours to report;
        # point stdout at /dev/null so that Python's flush at exit does not raise again
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141


if __name__ == "__main__":
    raise SystemExit(main())
