"""The whole report of a run in one folder: time series, plots, video and the HTML page that shows them."""

from __future__ import annotations

from pathlib import Path

from fsmtool.report.html import write_html
from fsmtool.report.plots import state_labels, write_plots
from fsmtool.report.timeseries import write_timeseries

# Every file a run of `fsmtool simulate` may write (metrics.json is the caller's): the names by which an
# output folder is known to hold nothing but fsmtool's output (fsmtool/cli/outputs.py).
PLOTS = ("joints.png", "com.png", "torso.png", "contacts.png", "torques.png")
REPORT_FILES = ("metrics.json", "timeseries.npz", *PLOTS, "report.html", "report.mp4", "report.gif")


def write_report(run, out: Path, *, video: bool = False, progress=None) -> list[Path]:
    """Write timeseries.npz, the PNG plots, report.html and with ``video`` report.mp4/.gif into ``out``.

    ``run`` is a recorded fsmtool.sim.simulate.SimulationRun (and, for a video, one run with a
    frame_rate); ``progress(done, total)`` follows the video's frames. metrics.json is the caller's.
    """
    labels = state_labels(run.program)
    written = [write_timeseries(out / "timeseries.npz", run.timeseries, labels, run.program.channels)]
    events = run.metrics.get("perturbations")
    plots = write_plots(run.timeseries, labels, out, channels=run.program.channels,
                        torque_low=run.biped.torque_low, torque_high=run.biped.torque_high, events=events)
    written += plots
    mp4 = gif = None
    if video:
        import numpy as np

        from fsmtool.report.video import frame_labels, write_video

        world = run.world
        states = np.asarray(world.frames)
        names = [f"{label}, stance {p.stance}" for label, p in zip(labels, run.program.phases, strict=True)]
        write_video(world.model, states, frame_labels(world.frame_times, run.timeseries, names),
                    out / "report.mp4", out / "report.gif", camera=world.camera, progress=progress)
        mp4, gif = "report.mp4", "report.gif"
        written += [out / mp4, out / gif]
    written.append(write_html(out / "report.html", run.metrics, [p.name for p in plots], mp4, gif))
    return written
