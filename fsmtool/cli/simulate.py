"""``fsmtool simulate``: run a machine headless (in a scenario), write metrics.json and the report."""

from __future__ import annotations

import json
import math
from pathlib import Path

from fsmtool.errors import UsageError

VIDEO_FPS = 30  # [1/s] frames kept for --video


def _positive(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise UsageError(f"expected a number of seconds, got {text!r}") from None
    if not math.isfinite(value) or value <= 0:
        raise UsageError(f"expected a positive number of seconds, got {text!r}")
    return value


def add_parser(parser) -> None:
    parser.add_argument("file", help="machine or composite YAML file")
    parser.add_argument("--duration", metavar="S", help="simulated time [s] (default: 10 s for a "
                        "machine, the schedule's end for a composite)")
    parser.add_argument("--out", metavar="DIR", help="output folder (default: runs/<machine name>)")
    parser.add_argument("--json", action="store_true", help="print metrics.json instead of a summary")
    parser.add_argument("--seed", type=int, default=0, metavar="N",
                        help="seed of everything random in the run (default 0)")
    parser.add_argument("--control-dt", metavar="S",
                        help="control period [s], a multiple of the physics timestep (default: every step)")
    parser.add_argument("--scenario", metavar="FILE",
                        help="scenario YAML: terrain, friction, pushes, balls (see docs/scenarios.md)")
    parser.add_argument("--video", action="store_true",
                        help="also render report.mp4 and report.gif offscreen (camera following the biped)")
    parser.add_argument("--no-report", action="store_true",
                        help="write metrics.json only: no time series, plots or report.html")
    parser.add_argument("--progress", action="store_true",
                        help="always draw the progress bar on stderr (default: on a terminal, after 2 s)")


def run(args) -> int:
    from fsmtool.cli.outputs import prepare_dir
    from fsmtool.cli.progress import ProgressBar
    from fsmtool.report.files import write_json

    if args.video:
        if args.no_report:
            raise UsageError("--video makes a report; it cannot go with --no-report")
        from fsmtool.report.video import check_renderer, choose_gl

        choose_gl()  # before anything imports mujoco: MuJoCo reads MUJOCO_GL once, at import
        check_renderer()  # fail now, not after a long run
    from fsmtool.sim.simulate import simulate

    duration = _positive(args.duration) if args.duration is not None else None
    control_dt = _positive(args.control_dt) if args.control_dt is not None else None
    spec = _runnable(args.file)
    scenario = _scenario(args.scenario) if args.scenario is not None else None
    out = prepare_dir(args.out or Path("runs") / spec.name)
    report = not args.no_report
    bar = ProgressBar("simulating", always=args.progress)
    try:
        result = simulate(spec, duration=duration, control_dt=control_dt, seed=args.seed, scenario=scenario,
                          record=report, frame_rate=VIDEO_FPS if args.video else None, progress=bar)
        bar(result.metrics["duration_s"], result.metrics["duration_s"])
    finally:
        bar.close()
    write_json(out / "metrics.json", result.metrics)
    if report:
        from fsmtool.report.bundle import write_report

        frames = ProgressBar("rendering", always=args.progress, unit="frames")
        try:
            write_report(result, out, video=args.video, progress=frames)
        finally:
            frames.close()
    if args.json:
        print(json.dumps(result.metrics, indent=2))
    else:
        print(summary(result.metrics, out, report))
    return 0


def _runnable(text: str):
    """The Machine or Composite of file ``text`` (what simulate and view run)."""
    from fsmtool.cli.inputs import read_spec
    from fsmtool.spec import Composite, Machine

    return read_spec(text, (Machine, Composite))


def _scenario(text: str):
    """The Scenario of file ``text``; UsageError when it is missing or another kind of file."""
    from fsmtool.cli.inputs import read_spec
    from fsmtool.spec.scenario import Scenario

    return read_spec(text, (Scenario,), role="scenario file")


def summary(metrics: dict, out: Path, report: bool = False) -> str:
    """A few human lines: did it stand, how far and fast, how it moved."""
    status = (f"FELL at {metrics['fall_time_s']:.2f} s ({metrics['fall_reason']})"
              if metrics["fell"] else "no fall")
    lines = [
        f"{metrics['machine']}: {metrics['duration_s']:.1f} s simulated, {status}",
        f"  distance {metrics['distance_m']:.2f} m, mean speed {metrics['mean_speed_mps']:.2f} m/s, "
        f"{metrics['steps']} steps, flight {100 * metrics['flight_fraction']:.0f}% of the time",
        f"  sum |joint velocity| {metrics['sum_abs_joint_velocity']:.1f} rad, "
        f"{metrics['physics_steps']} physics steps in {metrics['wall_s']:.1f} s wall",
    ]
    for seg in metrics.get("segments", []):
        lines.append(f"  {seg['t_start']:6.2f}-{seg['t_end']:6.2f} s  {seg['machine']:<12} "
                     f"{seg['distance_m']:6.2f} m  {seg['mean_speed_mps']:5.2f} m/s  "
                     f"flight {100 * seg['flight_fraction']:.0f}%")
    for event in metrics.get("perturbations") or []:
        up = {True: "up 2 s later", False: "DOWN within 2 s", None: "run ended within 2 s"}[
            event["up_2s_later"]]
        what = f"push {event['force_n']:+.0f} N" if event["kind"] == "push" else f"ball {event['mass_kg']} kg"
        lines.append(f"  {event['t']:6.2f} s  {what:<14} {up}")
    lines.append(f"  metrics: {out / 'metrics.json'}")
    if report:
        lines.append(f"  report: {out / 'report.html'}")
    return "\n".join(lines)
