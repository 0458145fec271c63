"""``fsmtool doctor``: which control step runs here (the native C step or numpy) and why."""

from __future__ import annotations

import json


def add_parser(parser) -> None:
    parser.add_argument("--json", action="store_true", help="print a JSON object")


def run(args) -> int:
    import mujoco

    from fsmtool import __version__, native

    active, line = native.status()
    report = {"fsmtool": __version__, "mujoco": mujoco.__version__, "native_step": active, "step": line}
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        print(f"fsmtool {__version__}, MuJoCo {mujoco.__version__}")
        print(f"control step: {line}")
        if not active:
            print(f"(the numpy step gives the same results, more slowly; {native.ENV}=1 or unset to use "
                  "the native step once it is built: python -m pip install -e .)")
    return 0
