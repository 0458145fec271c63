"""``fsmtool stress FILE``: a gait's push-recovery map and its crossing rate on random courses."""

from __future__ import annotations

import json
from pathlib import Path

from fsmtool.errors import UsageError

MAX_IMPULSE = 500.0  # [N s] a push of 2500 N for 0.2 s: far beyond any gait's hold
MAX_IMPULSES, MAX_PHASES, MAX_COURSES = 32, 32, 2000  # a map of at most 8 x 32 x 32 = 8192 runs


def add_parser(parser) -> None:
    parser.add_argument("file", help="machine YAML file (a walk or a run)")
    parser.add_argument("--impulses", metavar="J,J,...",
                        help="push impulses [N s] of the map, each pushed for 0.2 s (default 10,20,...,80)")
    parser.add_argument("--phases", type=int, default=8, metavar="N",
                        help="phases of the gait cycle the pushes land at (default 8)")
    parser.add_argument("--no-map", dest="map", action="store_false", help="skip the push-recovery map")
    parser.add_argument("--courses", type=int, default=50, metavar="N",
                        help="random terrain courses to cross (default 50; 0: none)")
    parser.add_argument("--course-duration", metavar="S", help="simulated time per course [s] (default 20)")
    parser.add_argument("--drop", type=float, default=0.2, metavar="M", help="largest drop [m] (default 0.2)")
    parser.add_argument("--step", type=float, default=0.1, metavar="M",
                        help="largest step up [m] (default 0.1)")
    parser.add_argument("--slope", type=float, default=8.0, metavar="DEG",
                        help="steepest slope [deg], up or down (default 8)")
    parser.add_argument("--seed", type=int, default=0, metavar="N", help="seed of the courses (default 0)")
    parser.add_argument("--control-dt", metavar="S", help="control period [s] (default: every physics step)")
    parser.add_argument("--out", metavar="DIR", help="output folder (default: runs/stress_<machine name>)")
    parser.add_argument("--json", action="store_true", help="print stress.json instead of a summary")


def impulses(text: str | None) -> tuple[float, ...] | None:
    """``--impulses 10,20,40`` as N s, each in (0, MAX_IMPULSE], at most MAX_IMPULSES; None: the default."""
    from fsmtool.cli.options import number

    if text is None:
        return None
    parts = [p.strip() for p in text.split(",")]
    if not 1 <= len(parts) <= MAX_IMPULSES or not all(parts):
        raise UsageError(f"--impulses {text[:80]!r}: 1 to {MAX_IMPULSES} numbers [N s] separated by commas")
    try:
        values = [float(p) for p in parts]
    except ValueError:
        raise UsageError(f"--impulses {text[:80]!r}: expected numbers [N s], e.g. 10,20,40") from None
    return tuple(sorted({number(v, "--impulses", 0.0, MAX_IMPULSE, above_low=True, unit="N s")
                         for v in values}))


def run(args) -> int:
    from fsmtool.cli.inputs import read_runnable
    from fsmtool.cli.options import integer, number, seconds, seed
    from fsmtool.cli.outputs import RunFolder, default_out, manifest, write_errors
    from fsmtool.report.stress import STRESS_FILES, write_stress
    from fsmtool.robust.courses import CourseDistribution
    from fsmtool.spec.limits import MAX_CONTROL_DT, MAX_SLOPE_DEG, MAX_STEP_HEIGHT

    plan_impulses = impulses(args.impulses)
    phases = integer(args.phases, "--phases", 1, MAX_PHASES)
    count = integer(args.courses, "--courses", 0, MAX_COURSES)
    duration = seconds(args.course_duration, "--course-duration") or 20.0
    control_dt = seconds(args.control_dt, "--control-dt", low=0.0, high=MAX_CONTROL_DT)
    seed(args.seed)
    distribution = CourseDistribution(
        drop=number(args.drop, "--drop", 0.0, MAX_STEP_HEIGHT, unit="m"),
        step=number(args.step, "--step", 0.0, MAX_STEP_HEIGHT, unit="m"),
        slope=number(args.slope, "--slope", 0.0, MAX_SLOPE_DEG, unit="deg"))
    if not args.map and not count:
        raise UsageError("nothing to do: --no-map and --courses 0")
    spec = read_runnable(args.file)
    if not hasattr(spec, "states"):
        raise UsageError("stress takes a machine file (a walk or a run), not a composite")
    out = Path(args.out) if args.out else default_out(f"stress_{spec.name}")
    folder = RunFolder(out, STRESS_FILES)  # before the runs: an unusable folder is found first
    try:
        metrics = _measure(args, spec, plan_impulses, phases, count, duration, control_dt, distribution)
        with write_errors(out):
            written = write_stress(metrics, folder.staging)
            folder.commit(manifest("stress", spec.name, [p.name for p in written], seed=args.seed))
    finally:
        folder.discard()
    print(json.dumps(metrics, indent=2) if args.json else summary(metrics, out))
    return 0


def _measure(args, spec, plan_impulses, phases, count, duration, control_dt, distribution) -> dict:
    """The map and the courses as stress.json's figures."""
    import dataclasses

    from fsmtool.body import body_of
    from fsmtool.cli.progress import ProgressBar
    from fsmtool.robust.courses import run_courses
    from fsmtool.robust.pushmap import default_plan, push_map

    body = body_of(spec)
    metrics = {"machine": spec.name, "model": body.label, "seed": args.seed}
    if args.map:
        plan = default_plan(body.binding.spatial, plan_impulses, phases)
        metrics["push_map"] = push_map(spec, plan, control_dt=control_dt).to_dict()
    if count:
        bar = ProgressBar("courses", unit="courses")
        try:
            courses = run_courses(spec, distribution, count, seed=args.seed, duration=duration,
                                  control_dt=control_dt, progress=bar)
        finally:
            bar.close()
        metrics["courses"] = {**courses.to_dict(), "distribution": dataclasses.asdict(distribution)}
    return metrics


def summary(metrics: dict, out: Path) -> str:
    """The largest impulse held per direction, the crossing rate, and where the page is."""
    from fsmtool.findings import printable

    lines = [f"{printable(metrics['machine'])} on {printable(metrics['model'])}:"]
    push_map = metrics.get("push_map")
    if push_map:
        held = ", ".join(f"{d} deg {'-' if j is None else f'{j:g}'}"
                         for d, j in push_map["largest_impulse_held_ns"].items())
        lines.append(f"  push map: {push_map['held_cells']}/{push_map['cells']} cells held; largest impulse "
                     f"held at every phase [N s]: {held}")
    courses = metrics.get("courses")
    if courses:
        low, high = courses["rate_95"]
        lines.append(f"  courses: {courses['crossed']}/{courses['courses']} crossed, "
                     f"{100 * courses['rate']:.1f} % (95 % interval {100 * low:.1f}-{100 * high:.1f} %)")
    lines.append(f"  page: {printable(str(out / 'stress.html'))}")
    return "\n".join(lines)
