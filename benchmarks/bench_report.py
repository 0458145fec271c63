"""Wall time of a 20 s walk's report with video, stage by stage (issue 4: well under a minute on 2 cores).

    python benchmarks/bench_report.py [--machine machines/simbicon_walk.yaml] [--out /tmp/bench-report]

Stages: the simulation with recording and frames kept, timeseries.npz, the PNG plots, the MP4 + GIF, the
HTML; then the whole CLI (`fsmtool simulate --scenario pushes.yaml --video`) in a fresh process.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--machine", default=str(ROOT / "machines" / "simbicon_walk.yaml"))
    parser.add_argument("--scenario", default=str(ROOT / "machines" / "scenarios" / "pushes.yaml"))
    parser.add_argument("--out", default="/tmp/bench-report")
    args = parser.parse_args()
    from fsmtool.report.video import choose_gl

    choose_gl()
    import numpy as np

    from fsmtool.load import load_file
    from fsmtool.report.html import write_html
    from fsmtool.report.plots import state_labels, write_plots
    from fsmtool.report.timeseries import write_timeseries
    from fsmtool.report.video import frame_labels, write_video
    from fsmtool.sim.trial import simulate

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    spec, scenario = load_file(args.machine), load_file(args.scenario)
    stages = {}
    t = time.perf_counter()
    run = simulate(spec, scenario=scenario, record=True, frame_rate=30)
    stages["simulate (recorded)"] = time.perf_counter() - t
    labels = state_labels(run.program)
    t = time.perf_counter()
    write_timeseries(out / "timeseries.npz", run.timeseries, labels)
    stages["timeseries.npz"] = time.perf_counter() - t
    t = time.perf_counter()
    plots = write_plots(run.timeseries, labels, out, ctrl_low=run.biped.ctrl_low,
                        ctrl_high=run.biped.ctrl_high, events=run.metrics.get("perturbations"))
    stages["plots"] = time.perf_counter() - t
    t = time.perf_counter()
    frames = write_video(run.world.model, np.asarray(run.film.frames),
                         frame_labels(run.film.frame_times, run.timeseries, labels),
                         out / "report.mp4", out / "report.gif")
    stages[f"video ({frames} frames)"] = time.perf_counter() - t
    t = time.perf_counter()
    write_html(out / "report.html", run.metrics, [p.name for p in plots], "report.mp4", "report.gif")
    stages["html"] = time.perf_counter() - t
    for name, seconds in stages.items():
        print(f"{name:<24} {seconds:6.2f} s")
    print(f"{'sum':<24} {sum(stages.values()):6.2f} s")
    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "fsmtool", "simulate", args.machine, "--scenario", args.scenario,
                    "--video", "--out", str(out / "cli")], check=True, capture_output=True,
                   env={k: v for k, v in os.environ.items() if k != "MUJOCO_GL"})
    print(f"{'whole CLI, fresh process':<24} {time.perf_counter() - t:6.2f} s")


if __name__ == "__main__":
    main()
