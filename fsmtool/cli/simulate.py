"""``fsmtool simulate``: run a machine or composite headless, write metrics.json, print a summary."""

from __future__ import annotations

import json
import math
from pathlib import Path

from fsmtool.errors import UsageError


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


def run(args) -> int:
    from fsmtool.cli.outputs import prepare_dir, write_json
    from fsmtool.load import load_file
    from fsmtool.sim.simulate import simulate

    path = Path(args.file)
    if not path.is_file():
        raise UsageError(f"no such file: '{path}'")
    duration = _positive(args.duration) if args.duration is not None else None
    control_dt = _positive(args.control_dt) if args.control_dt is not None else None
    spec = load_file(path)
    out = prepare_dir(args.out or Path("runs") / spec.name)
    result = simulate(spec, duration=duration, control_dt=control_dt, seed=args.seed)
    write_json(out / "metrics.json", result.metrics)
    if args.json:
        print(json.dumps(result.metrics, indent=2))
    else:
        print(summary(result.metrics, out))
    return 0


def summary(metrics: dict, out: Path) -> str:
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
    lines.append(f"  metrics: {out / 'metrics.json'}")
    return "\n".join(lines)
