"""What the gait analysis (issue 11B) adds to a 20 s `fsmtool simulate --out`, stage by stage, in one run.

    python benchmarks/bench_gait_report.py [--machine machines/walk.yaml] [--duration 20] [--out DIR]

In-process stages of one recorded run: the simulation, the rest of the report (timeseries.npz and .csv,
plots, report.html), the gait analysis, the cycle figure and the zoom on the last seconds, then
`fsmtool compare` of that run against itself (read back, analysed, plotted). Then the whole CLI in fresh
processes: `simulate --no-report`, `simulate --out` (the report, gait included) and `compare`. The
ratios printed at the end are the figures docs/performance.md quotes; no assertion here. Each figure is
given as wall time and as CPU time (this process's, or the children's): on a machine busy with other
jobs the CPU time is the steadier measure.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


class _Clock:
    """Wall and CPU seconds of what runs between start() and stop()."""

    def start(self) -> None:
        self.wall, self.cpu = time.perf_counter(), time.process_time()

    def stop(self) -> tuple[float, float]:
        return time.perf_counter() - self.wall, time.process_time() - self.cpu


def _stages(machine: str, duration: float, out: Path) -> dict[str, tuple[float, float]]:
    from fsmtool.analysis.folder import read_run
    from fsmtool.analysis.gait import analyse
    from fsmtool.analysis.series import run_series
    from fsmtool.cli.outputs import manifest
    from fsmtool.load import load_file
    from fsmtool.report.bundle import write_report
    from fsmtool.report.compare import entries, write_compare
    from fsmtool.report.cycles import write_gait
    from fsmtool.report.files import write_json
    from fsmtool.sim.simulate import simulate

    stages = {}
    clock = _Clock()
    clock.start()
    run = simulate(load_file(machine), duration=duration, record=True)
    stages["simulate (recorded)"] = clock.stop()
    clock.start()
    analysis = analyse(run_series(run), composite=run.metrics["kind"] == "composite")
    stages["gait analysis"] = clock.stop()
    gait_dir = out / "gait"
    gait_dir.mkdir()
    clock.start()
    write_gait(run, gait_dir, analysis)
    stages["cycle figure + zoom"] = clock.stop()
    report = out / "report"
    report.mkdir()
    clock.start()
    write_report(run, report)  # everything, the gait part included
    stages["whole report (incl. gait)"] = clock.stop()
    write_json(report / "metrics.json", run.metrics)
    write_json(report / "fsmtool-run.json", manifest("simulate", run.metrics["machine"], []))
    shutil.copytree(report, out / "again")
    cmp = out / "cmp"
    cmp.mkdir()
    clock.start()
    write_compare(entries([read_run(report), read_run(out / "again")]), cmp)
    stages["compare (2 runs)"] = clock.stop()
    return stages


def _cli(*argv: str) -> tuple[float, float]:
    """(wall, CPU) seconds of one fsmtool command in a fresh process."""
    env = {k: v for k, v in os.environ.items() if k != "MUJOCO_GL"}
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "fsmtool", *argv], check=True, capture_output=True, env=env)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime
    return time.perf_counter() - t, cpu


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--machine", default=str(ROOT / "machines" / "walk.yaml"))
    parser.add_argument("--duration", default="20")
    parser.add_argument("--out", default=None, help="scratch folder (default: a temporary one)")
    args = parser.parse_args()
    out = Path(args.out or tempfile.mkdtemp(prefix="bench-gait-"))
    out.mkdir(parents=True, exist_ok=True)
    (out / "stages").mkdir()
    stages = _stages(args.machine, float(args.duration), out / "stages")
    cli = {"CLI simulate --no-report": _cli("simulate", args.machine, "--duration", args.duration,
                                            "--no-report", "--out", str(out / "a")),
           "CLI simulate --out": _cli("simulate", args.machine, "--duration", args.duration, "--out",
                                      str(out / "b"))}
    _cli("simulate", args.machine, "--duration", args.duration, "--out", str(out / "c"))
    cli["CLI compare (2 runs)"] = _cli("compare", str(out / "b"), str(out / "c"), "--out", str(out / "cmp"))
    print(f"{'':<28} {'wall':>7} {'CPU':>7}")
    for name, (wall, cpu) in {**stages, **cli}.items():
        print(f"{name:<28} {wall:6.2f}s {cpu:6.2f}s")
    for k, kind in enumerate(("wall", "CPU")):
        gait = stages["gait analysis"][k] + stages["cycle figure + zoom"][k]
        run = stages["simulate (recorded)"][k] + stages["whole report (incl. gait)"][k]  # simulate --out
        ours = gait + stages["compare (2 runs)"][k]
        print(f"{kind}: gait analysis + figures + compare add {100 * ours / (run - gait):.0f} % to simulate "
              f"--out without them (in-process); the gait part alone {100 * gait / (run - gait):.0f} %")
        bare, full, compare = (cli[n][k] for n in cli)
        print(f"{kind}: CLI simulate --out + compare take {100 * (full + compare - bare) / bare:.0f} % more "
              "than simulate --no-report")
    if args.out is None:
        shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    main()
