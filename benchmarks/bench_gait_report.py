"""What issue 11's gait analysis, figures, CSV and `fsmtool compare` add to a 20 s `fsmtool simulate --out`.

    python benchmarks/bench_gait_report.py [--machine machines/walk.yaml] [--duration 20] [--rounds 3]

The target (issue 11): report, cycle analysis and compare together add at most 20 % to the wall time of
a 20 s `simulate --out`. Counted here, each command in a fresh process as a user runs it:

- base: `simulate --out` without what issue 11 added to it: no timeseries.csv, no gait analysis, no
  cycle figure or zoom (run with those functions replaced by ones that write nothing); the rest of the
  report (npz, the five time plots, report.html) as shipped;
- full: `simulate --out` as shipped;
- compare: `fsmtool compare` of two such runs, the verb's whole wall time (a separate command);
- the figure: (full - base + compare) / base, in each round; rounds alternate the commands so that a
  change in the machine's load falls on all three.

Then, for where the time goes, the stages in this process one after another (CPU seconds). Wall and
CPU time are both given (CPU: the children's, from getrusage); on a machine busy with other jobs the
CPU figure is the steadier one. No assertion here: docs/performance.md
quotes the figures.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

# `simulate --out` without issue 11's additions: no CSV, no gait analysis or figures.
BASE = """
import sys
import fsmtool.report.bundle as bundle

class NoGait:
    segments, composite = [], False
    def to_metrics(self):
        return {}

bundle.analyse = lambda *args, **kw: NoGait()
bundle.write_extras = lambda *args: []
bundle.write_lab = lambda *args: (None, [])
from fsmtool.cli.main import main
raise SystemExit(main(sys.argv[1:]))
"""


def _cli(*argv: str, base: bool = False) -> tuple[float, float]:
    """(wall, CPU) seconds of one fsmtool command in a fresh process."""
    env = {k: v for k, v in os.environ.items() if k != "MUJOCO_GL"}
    command = [sys.executable, "-c", BASE, *argv] if base else [sys.executable, "-m", "fsmtool", *argv]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    subprocess.run(command, check=True, capture_output=True, env=env, cwd=ROOT)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime
    return time.perf_counter() - t, cpu


def _round(machine: str, duration: str, out: Path) -> dict[str, tuple[float, float]]:
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    sim = ("simulate", machine, "--duration", duration, "--no-feasibility", "--out")
    base = _cli(*sim, str(out / "base"), base=True)
    full = _cli(*sim, str(out / "a"))
    _cli(*sim, str(out / "b"))
    compare = _cli("compare", str(out / "a"), str(out / "b"), "--out", str(out / "cmp"))
    return {"base": base, "full": full, "compare": compare}


def _stages(machine: str, duration: float, out: Path) -> dict[str, float]:
    """CPU seconds of each part of a report, one after another in this process."""
    from fsmtool.analysis.folder import read_run
    from fsmtool.analysis.gait import analyse
    from fsmtool.analysis.series import run_series
    from fsmtool.load import load_file
    from fsmtool.report.compare import entries, write_compare
    from fsmtool.report.cycles import gait_figures
    from fsmtool.report.timeseries import write_csv
    from fsmtool.sim.trial import simulate

    out.mkdir(parents=True)
    stages = {}
    t = time.process_time()
    run = simulate(load_file(machine), duration=duration, record=True)
    stages["simulate (recorded)"] = time.process_time() - t
    t = time.process_time()
    import matplotlib.figure  # noqa: F401 - what the report's first figure pays

    stages["import matplotlib"] = time.process_time() - t
    t = time.process_time()
    analysis = analyse(run_series(run), composite=run.metrics["kind"] == "composite")
    gait = analysis.to_metrics()
    stages["gait analysis"] = time.process_time() - t
    program = run.program
    t = time.process_time()
    write_csv(out / "timeseries.csv", run.timeseries, [p.state for p in program.phases],
              [p.stance for p in program.phases], program.channels)
    stages["timeseries.csv"] = time.process_time() - t
    t = time.process_time()
    gait_figures(analysis, gait, run.timeseries, program.channels, out)
    stages["cycle figure + zoom (SVG)"] = time.process_time() - t
    from fsmtool.report.bundle import write_lab

    t = time.process_time()
    write_lab(run.timeseries, run.biped, analysis, gait, run.metrics.get("mean_speed_mps"), out)
    stages["gait lab (inverse dynamics, GRF, 3 SVG)"] = time.process_time() - t
    runs = []
    for name in ("a", "b"):
        _cli("simulate", machine, "--duration", str(duration), "--no-feasibility", "--out", str(out / name))
        runs.append(out / name)
    (out / "cmp").mkdir()
    t = time.process_time()
    write_compare(entries([read_run(p) for p in runs]), out / "cmp")
    stages["compare in-process (read, analyse, 2 SVG, page)"] = time.process_time() - t
    return stages


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--machine", default=str(ROOT / "machines" / "walk.yaml"))
    parser.add_argument("--duration", default="20")
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    scratch = Path(tempfile.mkdtemp(prefix="bench-gait-"))
    print("load average at the start: {:.1f} {:.1f} {:.1f}".format(*os.getloadavg()))
    try:
        print(f"{'round':<6} {'base wall':>9} {'full wall':>9} {'compare':>8}   added (wall)   added (CPU)")
        ratios = {"wall": [], "CPU": []}
        for r in range(args.rounds):
            got = _round(args.machine, args.duration, scratch / "round")
            for k, kind in enumerate(ratios):
                base, full, compare = (got[n][k] for n in ("base", "full", "compare"))
                ratios[kind].append(100 * (full - base + compare) / base)
            print(f"{r + 1:<6} {got['base'][0]:8.2f}s {got['full'][0]:8.2f}s {got['compare'][0]:7.2f}s"
                  f"   {ratios['wall'][-1]:+9.0f} %   {ratios['CPU'][-1]:+9.0f} %   (CPU base "
                  f"{got['base'][1]:.2f}s, full {got['full'][1]:.2f}s, compare {got['compare'][1]:.2f}s)")
        for kind, values in ratios.items():
            print(f"{kind}: simulate --out's CSV, gait analysis and figures plus compare add "
                  f"{statistics.median(values):.0f} % (median of {len(values)}; {min(values):.0f} to "
                  f"{max(values):.0f}) to simulate --out without them")
        print("\nstage (in this process, one after another)      CPU")
        for name, cpu in _stages(args.machine, float(args.duration), scratch / "stages").items():
            print(f"{name:<48} {cpu:5.2f}s")
        print("load average at the end: {:.1f} {:.1f} {:.1f}".format(*os.getloadavg()))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()
