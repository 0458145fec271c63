"""``fsmtool studio FILE``: author a machine live in the browser, re-run on every save and slider move."""

from __future__ import annotations

import sys
import time

from fsmtool.errors import UsageError

DEFAULT_DURATION = 10.0  # [s] shown of each run: long enough to see a gait settle, short to re-run at once


def add_parser(parser) -> None:
    parser.add_argument("file", help="machine or composite YAML file: edited in place by the sliders")
    parser.add_argument("--scenario", metavar="FILE", help="scenario YAML the runs happen in")
    parser.add_argument("--duration", metavar="S",
                        help=f"simulated time shown [s] (default {DEFAULT_DURATION:g})")
    parser.add_argument("--port", type=int, default=0, metavar="N",
                        help="port on 127.0.0.1 (default: a free one)")
    parser.add_argument("--open", action="store_true", help="open the page in the default browser")


def run(args) -> int:
    from pathlib import Path

    from fsmtool.cli.checked import check_file
    from fsmtool.cli.inputs import read_scenario
    from fsmtool.cli.options import integer, seconds
    from fsmtool.studio.server import Studio
    from fsmtool.studio.session import Session

    duration = seconds(args.duration, "--duration", high=120.0) or DEFAULT_DURATION
    port = integer(args.port, "--port", 0, 65535)
    path = Path(args.file)
    if not path.is_file():
        raise UsageError(f"{args.file}: no such file")
    scenario = read_scenario(args.scenario) if args.scenario is not None else None
    session = Session(path, check_file, duration=duration, scenario=scenario)
    try:
        studio = Studio(session, port)
    except OSError as exc:
        raise UsageError(f"--port {port}: cannot listen on 127.0.0.1 ({exc.strerror or exc})") from None
    studio.start()
    print(f"fsmtool studio: {studio.url}", flush=True)
    print("edit and save the file, or move the sliders; Ctrl-C stops", file=sys.stderr)
    if args.open:
        import webbrowser

        webbrowser.open(studio.url)
    try:
        while True:
            time.sleep(3600)
    except KeyboardInterrupt:
        return 0
    finally:
        studio.close()
