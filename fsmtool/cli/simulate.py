"""``fsmtool simulate``: run a machine headless (in a scenario), write metrics.json and the report."""

from __future__ import annotations

import json
from pathlib import Path

from fsmtool.errors import UsageError

VIDEO_FPS = 30  # [1/s] frames kept for --video
CAMERAS = ("side", "front", "top", "follow")  # fsmtool.report.scene.CAMERAS (a test keeps them one list)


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
    parser.add_argument("--camera", choices=CAMERAS, metavar="|".join(CAMERAS),
                        help="the video's camera: side (default: from the right, following the biped), front "
                        "(from ahead), top (from above), follow (behind, turning with the biped's heading)")
    parser.add_argument("--video-size", metavar="WxH",
                        help="size of report.mp4 in pixels, even numbers (default 480x360; the GIF is half)")
    parser.add_argument("--export", metavar="FORMATS",
                        help="also write the motion for other tools, comma-separated: gltf (motion.gltf: the "
                        "body's meshes animated), bvh (motion.bvh: a joint-angle skeleton), mot (motion.mot: "
                        "OpenSim's joint angles in degrees); see docs/report.md")
    parser.add_argument("--no-report", action="store_true",
                        help="write metrics.json only: no time series, plots or report.html")
    parser.add_argument("--progress", action="store_true",
                        help="always draw the progress bar on stderr (default: on a terminal, after 2 s)")
    parser.add_argument("--reference", metavar="KEY",
                        help="human reference the gait is scored against: a family (pinzone2014, "
                        "schwartz2008: the band nearest the gait's speed) or a key (schwartz2008-free, ...); "
                        "default: the machine's analysis.reference, else pinzone2014")
    parser.add_argument("--no-feasibility", dest="feasibility", action="store_false",
                        help="skip the feasibility check (casadi) whose findings are printed as warnings")


def run(args) -> int:
    from fsmtool.cli.inputs import read_runnable, read_scenario
    from fsmtool.cli.options import seconds, seed
    from fsmtool.cli.outputs import RunFolder, default_out, manifest, write_errors
    from fsmtool.spec.limits import MAX_CONTROL_DT

    duration = seconds(args.duration, "--duration")
    control_dt = seconds(args.control_dt, "--control-dt", low=0.0, high=MAX_CONTROL_DT)
    seed(args.seed)
    size = video_size(args.video_size) if args.video_size is not None else None
    if size is not None and not args.video:
        raise UsageError("--video-size sets the video's size; it needs --video")
    if getattr(args, "camera", None) is not None and not args.video:
        raise UsageError(f"--camera {args.camera} chooses the video's camera; it needs --video")
    if args.video:
        if args.no_report:
            raise UsageError("--video makes a report; it cannot go with --no-report")
        from fsmtool.report.video import check_renderer, choose_gl

        choose_gl()  # before anything imports mujoco: MuJoCo reads MUJOCO_GL once, at import
        check_renderer()  # fail now, not after a long run
    formats = _formats(args)
    reference = _reference(args.reference)
    if reference is not None and args.no_report:
        raise UsageError("--reference scores the report's gait analysis; it cannot go with --no-report")
    spec = read_runnable(args.file, warn=True)  # validate's warnings (units ...), as validate prints them
    if args.feasibility:
        warn_feasibility(spec, "simulate")
    scenario = read_scenario(args.scenario, warn=True) if args.scenario is not None else None
    from fsmtool.report.bundle import REPORT_FILES

    out = Path(args.out) if args.out else default_out(spec.name)
    folder = RunFolder(out, REPORT_FILES)  # before the run: an unusable folder is found first
    try:
        result = _simulate(args, spec, scenario, duration, control_dt)
        with write_errors(out):
            written = _write(args, result, folder.staging, size, reference or spec.analysis.reference,
                             formats)
            folder.commit(manifest("simulate", spec.name, written, seed=args.seed))
    finally:
        folder.discard()
    if args.json:
        print(json.dumps(result.metrics, indent=2))
    else:
        from fsmtool.cli.summary import summary

        print(summary(result.metrics, out, not args.no_report))
    return 0


def _simulate(args, spec, scenario, duration, control_dt):
    from fsmtool.cli.progress import ProgressBar
    from fsmtool.sim.trial import Trial

    bar = ProgressBar("simulating", always=args.progress)
    try:
        result = Trial(spec, scenario, duration=duration, control_dt=control_dt, seed=args.seed,
                       record=not args.no_report, frame_rate=VIDEO_FPS if args.video else None,
                       progress=bar).simulate()
        bar(result.metrics["simulated_s"], result.metrics["duration_s"])  # a fall ends the bar early
    finally:
        bar.close()
    return result


def _formats(args) -> tuple[str, ...]:
    """The formats of --export (none without it); a usage error for an unknown one or --no-report."""
    text = getattr(args, "export", None)
    if text is None:
        return ()
    if args.no_report:
        raise UsageError("--export writes the recorded motion; it cannot go with --no-report")
    from fsmtool.report.export import export_formats

    return export_formats(text)


def _reference(name: str | None) -> str | None:
    """--reference checked against the shipped human references (a usage error names the choices)."""
    if name is None:
        return None
    from fsmtool.analysis.reference import choices
    from fsmtool.findings import quote

    if name not in choices():
        raise UsageError(f"--reference {quote(name)}: no such human reference; available: "
                         f"{', '.join(choices())}")
    return name


def _write(args, result, staging: Path, size=None, reference: str | None = None, export=()) -> list[str]:
    """Write metrics.json and (unless --no-report) the report into ``staging``; the names written."""
    from fsmtool.cli.progress import ProgressBar
    from fsmtool.report.files import write_json

    written = []
    if not args.no_report:  # before metrics.json: the report adds the gait figures to the metrics
        from fsmtool.report.bundle import write_report

        frames = ProgressBar("rendering", always=args.progress, unit="frames")
        try:
            written += write_report(result, staging, video=args.video, progress=frames, video_size=size,
                                    reference=reference, camera=getattr(args, "camera", None) or "side",
                                    export=export)
        finally:
            frames.close()
    written.insert(0, write_json(staging / "metrics.json", result.metrics))
    return [p.name for p in written]


def warn_feasibility(spec, verb: str) -> None:
    """Print on stderr, as warnings, the feasibility findings that make `fsmtool validate` refuse ``spec``."""
    import dataclasses
    import sys

    from fsmtool.cli.validate import FEASIBILITY
    from fsmtool.findings import Severity

    checker = FEASIBILITY.get(type(spec).__name__)
    findings = checker(spec) if checker else []
    if not findings:
        return
    refused = any(f.severity is Severity.ERROR for f in findings)
    print(f"fsmtool {verb}: warning: {'fsmtool validate refuses this file: ' if refused else ''}"
          f"{len(findings)} feasibility finding{'s' * (len(findings) != 1)}; simulating anyway "
          "(--no-feasibility skips this check):", file=sys.stderr)
    for finding in findings:
        print(dataclasses.replace(finding, severity=Severity.WARNING).render(), file=sys.stderr)


def video_size(text: str) -> tuple[int, int]:
    """(width, height) [px] of ``--video-size WxH``; UsageError naming the value unless it is in bounds."""
    from fsmtool.errors import RenderError
    from fsmtool.report.video import check_size

    parts = text.lower().split("x")
    if len(parts) != 2 or not all(p.strip().isdigit() and len(p.strip()) <= 5 for p in parts):
        raise UsageError(f"--video-size {text!r}: expected WIDTHxHEIGHT in pixels, e.g. 640x480")
    width, height = (int(p) for p in parts)
    try:
        check_size(width, height)
    except RenderError as exc:
        raise UsageError(f"--video-size {text!r}: {exc}") from None
    return width, height
