"""The whole report of a run in one folder: time series, plots, video and the HTML page that shows them."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from fsmtool.analysis.gait import analyse
from fsmtool.analysis.lab import lab_gait, merge, reference_of
from fsmtool.analysis.series import phase_tables, run_series
from fsmtool.report.cycles import EARLIER_GAIT_FILES, GAIT_FILES, gait_figures, gait_section
from fsmtool.report.export import EXPORT_FILES, write_exports
from fsmtool.report.html import write_html
from fsmtool.report.kinetics import LAB_FILES, lab_figures, lab_section
from fsmtool.report.plots import PLOTS, state_labels, write_plots
from fsmtool.report.timeseries import write_csv, write_timeseries

# Every file a run of `fsmtool simulate` may write (metrics.json is the caller's): the names by which an
# output folder is known to hold nothing but fsmtool's output (fsmtool/cli/outputs.py), an earlier
# version's gait figures (PNG then) included.
REPORT_FILES = ("metrics.json", "timeseries.npz", "timeseries.csv", *PLOTS, "report.html", "report.mp4",
                "report.gif", *GAIT_FILES, *EARLIER_GAIT_FILES, *LAB_FILES, *EXPORT_FILES.values())
# recorded for the inverse dynamics (fsmtool/analysis/lab.py), not kept in timeseries.npz
RAW_STATE = ("qpos", "qvel")


def write_report(run, out: Path, *, video: bool = False, progress=None, video_size=None,
                 reference: str | None = None, camera: str = "side", export=()) -> list[Path]:
    """Write the time series, the PNG plots, report.html and with ``video`` report.mp4/.gif into ``out``.

    ``run`` is a recorded fsmtool.sim.trial.SimulationRun (and, for a video, one run with a
    frame_rate); ``progress(done, total)`` follows the video's frames; ``video_size`` is (width, height)
    [px] of the MP4 (default fsmtool.report.video.WIDTH, HEIGHT). metrics.json is the caller's, to be
    written after this: the gait figures (gait cycles, against human walking) are added to run.metrics.
    ``reference``: the human reference to score the gait against (fsmtool.analysis.reference.choose: a
    family or a key; None: the default); ``camera``: the video's (fsmtool.report.scene.CAMERAS);
    ``export``: the formats the motion is also written in (fsmtool.report.export.EXPORT_FILES), linked
    from the page.
    """
    program, metrics, ts = run.program, run.metrics, run.timeseries
    labels = state_labels(program)
    analysis = analyse(run_series(run), composite=metrics.get("kind") == "composite", reference=reference)
    metrics["gait"] = analysis.to_metrics()
    # with what gait analysis needs to read it back; the raw state is the inverse dynamics', not the file's
    recorded = {**{k: v for k, v in ts.items() if k not in RAW_STATE}, **phase_tables(program)}
    if video and video_size is None:
        from fsmtool.report.video import HEIGHT, WIDTH

        video_size = (WIDTH, HEIGHT)
    # The CSV and the gait figures are numpy and zlib work, which release the GIL: on a second core they
    # overlap the time plots (matplotlib) instead of adding to them. The files are written atomically
    # either way, and an error in the thread is raised here, by result().
    with ThreadPoolExecutor(max_workers=1) as pool:
        pending = pool.submit(write_extras, ts, labels, [p.stance for p in program.phases], program.channels,
                              analysis, metrics["gait"], out)
        lab = pool.submit(write_lab, ts, run.biped, analysis, metrics["gait"], metrics.get("mean_speed_mps"),
                          out)
        written = _write_main(run, out, labels, recorded, video and camera, progress, video_size)
        extras = pending.result()
        lab_gait, lab_files = lab.result()
    mp4, gif = ("report.mp4", "report.gif") if video else (None, None)
    plots = [p for p in written if p.name in PLOTS]
    written += extras + lab_files
    gait_files = [p for p in extras if p.name in GAIT_FILES]
    if lab_gait is not None:
        merge(metrics["gait"], lab_gait)
    sections = [gait_section(metrics["gait"], [p.name for p in gait_files]),
                lab_section(metrics["gait"], [p.name for p in lab_files])]
    motion = write_exports(run, out, export, metrics["machine"]) if export else []
    written.append(write_html(out / "report.html", metrics, [p.name for p in plots], mp4, gif,
                              program=program, video_size=video_size, extra=sections,
                              files=[p.name for p in motion]))
    written[-1:-1] = motion
    return written


def _write_main(run, out: Path, labels, recorded: dict, video, progress, video_size) -> list[Path]:
    """timeseries.npz, the time plots and with ``video`` (the camera's name) report.mp4/.gif."""
    program, metrics, ts = run.program, run.metrics, run.timeseries
    written = [write_timeseries(out / "timeseries.npz", recorded, labels, program.channels)]
    plots = write_plots(ts, labels, out, channels=program.channels, torque_low=run.biped.torque_low,
                        torque_high=run.biped.torque_high, phases=program.phases,
                        events=metrics.get("perturbations"), fall=metrics.get("fall"),
                        end=metrics.get("simulated_s"), at_limit=metrics.get("torque_at_limit"))
    written += plots
    if video:
        from fsmtool.report.video import write_run_video

        write_run_video(run, labels, out / "report.mp4", out / "report.gif", size=video_size,
                        progress=progress, camera=video)
        written += [out / "report.mp4", out / "report.gif"]
    return written



def write_extras(ts: dict, labels: list[str], stances: list[str], channels: tuple[str, ...], analysis,
                 gait: dict, out: Path) -> list[Path]:
    """timeseries.csv, then the gait figures: what issue 11 added to a report (the benchmark's base runs
    without them)."""
    return [write_csv(out / "timeseries.csv", ts, labels, stances, channels),
            *gait_figures(analysis, gait, ts, channels, out)]


def write_lab(ts: dict, biped, analysis, gait: dict, speed_mps, out: Path):
    """(the gait lab's analysis, its figures written): events, spatio-temporal figures, kinetics and GRF
    (fsmtool/analysis/lab.py), against the reference ``gait`` names (issue 20's part of a report)."""
    lab = lab_gait(ts, biped, analysis, reference_of(gait, speed_mps))
    return lab, lab_figures(lab, {**gait, **lab.figures}, out)
