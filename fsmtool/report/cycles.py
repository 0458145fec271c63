"""The gait figures of a report: every joint over the normalised gait cycle against human walking, and a
zoom on the last seconds of a long run, as SVG (fsmtool/report/svg.py: no matplotlib, whose fixed cost per
axes made these two figures half a second). Also the report's gait section (its HTML fragment)."""

from __future__ import annotations

import html
from pathlib import Path

import numpy as np

from fsmtool.analysis.gait import PERCENT, GaitAnalysis, SegmentGait, analyse
from fsmtool.analysis.normative import CLINICAL_NAME, SAGITTAL, human_band, reference_used, toe_off_percent
from fsmtool.analysis.series import run_series
from fsmtool.body.channels import LEG_KINDS, channel
from fsmtool.report.files import atomic
from fsmtool.report.svg import Chart
from fsmtool.spec.limits import MAX_SEGMENTS
from fsmtool.spec.model import SIDE_NAMES

SIDE_COLOURS = ("#1f77b4", "#d62728")  # left, right: matplotlib's tab:blue and tab:red
HUMAN_BAND, HUMAN_MEAN, HUMAN_TOE_OFF = "#cccccc", "#737373", "#8c8c8c"
LONG_RUN = 10.0  # [s] runs longer than this also get the zoom on their last seconds
ZOOM_WINDOW = 3.0  # [s] the zoom's span: four or five strides of a walk
ZOOM = "joints-last.svg"
# the cycle figure of a machine, and of each segment of a composite (1-based, as the report counts them)
CYCLE_FILES = ("cycles.svg", *(f"cycles-{k}.svg" for k in range(1, MAX_SEGMENTS + 1)))
GAIT_FILES = (ZOOM, *CYCLE_FILES)
# what a run folder held before the gait figures were SVG: such a folder is still an earlier run's
EARLIER_GAIT_FILES = tuple(name.replace(".svg", ".png") for name in GAIT_FILES)
CYCLE_WIDTH, ZOOM_WIDTH = 1100, 1000  # [px]


def _save(chart: Chart, path: Path) -> Path:
    with atomic(path) as tmp:
        tmp.write_text(chart.svg(), encoding="utf-8")
    return path


def draw_human(ax, variable: str, ref) -> None:
    """The human mean (dashed) and its +-1 SD band (grey) of clinical ``variable`` in reference ``ref``
    (and its toe-off, dotted, where it gives one), behind whatever is drawn next; None draws nothing."""
    if ref is None:
        return
    mean, sd = human_band(variable, PERCENT, ref)
    ax.band(PERCENT, mean - sd, mean + sd, HUMAN_BAND, opacity=1.0, label="human +-1 SD")
    ax.line(PERCENT, mean, HUMAN_MEAN, dash="5,3", label="human mean")
    toe_off = toe_off_percent(ref)
    if toe_off is not None:
        ax.vline(toe_off, HUMAN_TOE_OFF, width=0.8, dash="1,3")


def _cycles(ax, values: np.ndarray, mask: np.ndarray, colour: str, label: str) -> None:
    """Every cycle thin, their mean thick with a +-1 SD band."""
    part = values[mask]
    if part.shape[0] == 0:
        return
    ax.lines(PERCENT, part, colour, width=0.5, opacity=0.3)
    mean, sd = part.mean(axis=0), part.std(axis=0)
    ax.band(PERCENT, mean - sd, mean + sd, colour, opacity=0.2)
    ax.line(PERCENT, mean, colour, width=2, label=f"{label} mean +-1 SD ({part.shape[0]})")


def _toe_offs(ax, gait: SegmentGait) -> None:
    """A line at each leg's mean toe-off: stance before it, swing after."""
    for s, colour in enumerate(SIDE_COLOURS):
        shares = [c.stance_share for c in gait.cycles if c.side == s]
        if shares:
            ax.vline(100.0 * float(np.mean(shares)), colour, width=1.2, dash="5,3")


def cycle_figure(gait: SegmentGait, figures: dict, path: Path, title: str) -> Path:
    """Hip, knee and ankle angles (clinical convention, against the human bands) and torques over 0..100 %
    of the gait cycle, left and right legs in their colours."""
    human_note = ", dotted grey the human's" if figures.get("human") else " (no human band: not a walk)"
    chart = Chart(CYCLE_WIDTH, f"{title}\nstance | swing: dashed lines at each leg's mean "
                  f"toe-off{human_note}", columns=2)
    human, ref = figures.get("human") or {}, reference_used(figures)
    clinical = gait.clinical_cycles()  # the thigh against the vertical, the knee, the ankle
    for k, (kind, variable) in enumerate(zip(LEG_KINDS, SAGITTAL, strict=True)):
        sim, last = human.get(variable), k == len(LEG_KINDS) - 1
        note = f": r {sim['r']:.2f}, RMS {sim['rms_deg']:.0f} deg" if sim else ""
        xlabel = "% of the gait cycle (touch-down to touch-down of the same foot)" if last else ""
        ang = chart.add(200, xlim=(0.0, 100.0), title=f"{CLINICAL_NAME[variable]}{note}", xlabel=xlabel,
                        ylabel=f"{CLINICAL_NAME[variable]}\n[deg]", xticks=last)
        tq = chart.add(200, xlim=(0.0, 100.0), title="joint torque (fsmtool's signs)" if k == 0 else "",
                       xlabel=xlabel, ylabel=f"{kind} torque [N m]", xticks=last)
        draw_human(ang, variable, ref)
        for s, colour in enumerate(SIDE_COLOURS):
            mask = gait.side(s)
            _cycles(ang, clinical[variable], mask, colour, SIDE_NAMES[s])
            _cycles(tq, gait.torque[:, :, k], mask, colour, SIDE_NAMES[s])
        for ax in (ang, tq):
            _toe_offs(ax, gait)
        tq.legend.clear()
        if k:
            ang.legend.clear()  # one legend, on the hip
    return _save(chart, path)


def zoom_figure(ts: dict, channels: tuple[str, ...], path: Path, window: float = ZOOM_WINDOW) -> Path:
    """The last ``window`` seconds of the torso and every sagittal leg channel against its target (left and
    right legs in their colours on one axes per joint), over the feet's contacts."""
    time = np.asarray(ts["time"])
    keep = np.flatnonzero(time >= time[-1] - window)
    t = time[keep]
    rows = [[0], *([channel(kind, side) for side in range(2)] for kind in LEG_KINDS)]
    chart = Chart(ZOOM_WIDTH, f"the last {window:g} s: joint angles (solid) against their targets (dashed), "
                  "left blue, right red;\ntorso and swing hip in the world frame (as their targets); below, "
                  "the feet on the ground")
    for columns in rows:
        ax = chart.add(140, xlim=(t[0], t[-1]), xticks=False,
                       ylabel=f"{' / '.join(channels[c] for c in columns)}\n[rad]")
        for col in columns:
            colour = "black" if len(columns) == 1 else SIDE_COLOURS[columns.index(col)]
            ax.line(t, ts["angle"][keep, col], colour, width=1.2, label=channels[col])
            ax.line(t, ts["target"][keep, col], colour, width=0.8, dash="4,3")
    feet = chart.add(50, xlim=(t[0], t[-1]), ylim=(0.0, 2.0), xlabel="time [s]",
                     yticks=((0.5, "left foot"), (1.5, "right foot")))
    contact = np.asarray(ts["contact"], bool)[keep]
    for s, colour in enumerate(SIDE_COLOURS):
        feet.bars(t, contact[:, s], s + 0.1, s + 0.9, colour)
    return _save(chart, path)


def _title(machine: str, figures: dict) -> str:
    if not figures.get("stride_time_s"):
        return f"{machine}: no steady gait cycle"
    n = figures["cycles"]
    return (f"{machine}: {' and '.join(f'{n[side]} {side}' for side in SIDE_NAMES)} cycles, stride "
            f"{figures['stride_length_m']['mean']:.2f} m in {figures['stride_time_s']['mean']:.2f} s, "
            + (f"naturalness {figures['naturalness']:.2f}" if figures.get("naturalness") is not None else
               f"a {figures.get('kind')}: no human reference"))


def gait_figures(analysis: GaitAnalysis, gait: dict, ts: dict, channels: tuple[str, ...],
                 out: Path) -> list[Path]:
    """The figures written: a cycle figure per segment with steady cycles (``gait``: metrics.json's, from
    ``analysis``) and, for a run longer than LONG_RUN, the zoom on the last seconds of ``ts``."""
    per_segment = gait.get("segments")
    written = []
    for g in analysis.segments:
        if not g.cycles:
            continue
        figures = per_segment[g.segment] if per_segment is not None else gait
        name = CYCLE_FILES[g.segment + 1] if analysis.composite else CYCLE_FILES[0]
        written.append(cycle_figure(g, figures, out / name, _title(g.machine, figures)))
    time = np.asarray(ts["time"])
    if time.size and time[-1] - time[0] > LONG_RUN:
        written.append(zoom_figure(ts, channels, out / ZOOM))
    return written


def write_gait(run, out: Path, analysis: GaitAnalysis | None = None) -> tuple[dict, list[Path]]:
    """(metrics.json's ``gait``, the figures written) of a recorded run."""
    analysis = analysis or analyse(run_series(run), composite=run.metrics.get("kind") == "composite")
    gait = analysis.to_metrics()
    return gait, gait_figures(analysis, gait, run.timeseries, run.program.channels, out)


def _num(value, unit: str = "", scale: float = 1.0, digits: int = 3) -> str:
    if value is None:
        return "-"
    return f"{scale * value:.{digits}g}{unit}"


def _sides(pair: dict | None, scale: float = 100.0, unit: str = " %") -> str:
    if not pair:
        return "-"
    return " / ".join(f"{_num(pair.get(s), unit, scale)}" for s in SIDE_NAMES)


def _figure_rows(f: dict) -> list[tuple[str, str]]:
    cv, asym = f.get("variability_cv") or {}, f.get("asymmetry") or {}
    return [
        (f"steady cycles ({' / '.join(SIDE_NAMES)})", " / ".join(str(f["cycles"][s]) for s in SIDE_NAMES)),
        ("stride length", _num((f.get("stride_length_m") or {}).get("mean"), " m")),
        ("stride time", _num((f.get("stride_time_s") or {}).get("mean"), " s")),
        ("cadence", _num(f.get("cadence_steps_per_min"), " steps/min", digits=4)),
        ("stance share (left / right)", _sides(f.get("stance_share"))),
        ("swing share (left / right)", _sides(f.get("swing_share"))),
        ("double support / flight", f"{_num(f.get('double_support_share'), ' %', 100)} / "
                                    f"{_num(f.get('flight_share'), ' %', 100)}"),
        ("variability (CV of stride time, stride length, step time)",
         " / ".join(_num(cv.get(k), " %", 100, 2) for k in ("stride_time", "stride_length", "step_time"))),
        ("left/right asymmetry (step time, stance, stride length)",
         " / ".join(_num(asym.get(k), " %", 100, 2) for k in ("step_time", "stance_share", "stride_length"))),
    ]


def _human_rows(f: dict) -> str:
    human = f.get("human")
    if not human:
        reason = f.get("no_reference")
        return f"<p>Not compared with human walking: {html.escape(reason)}.</p>" if reason else ""
    rows = "".join(f"<tr><td>{CLINICAL_NAME[k]}</td><td>{v['r']:.2f}</td><td>{v['rms_deg']:.1f}</td>"
                   f"<td>{v['score']:.2f}</td></tr>" for k, v in human.items())
    gps, used = f.get("gait_profile_score_deg"), f.get("reference") or {}
    profile = ("" if gps is None else f"<tr><th>Gait Profile Score</th><td colspan=\"3\">{gps:.1f} deg "
               f"(sagittal {f.get('gait_profile_score_sagittal_deg') or 0:.1f} deg)</td></tr>")
    return (f"<p>Against {html.escape(str(used.get('key', '')))}: {html.escape(str(used.get('title', '')))}"
            "</p><table><tr><th>against human walking</th><th>r</th><th>RMS [deg]</th><th>score</th></tr>"
            f"{rows}<tr><th>naturalness</th><td colspan=\"3\"><b>{f['naturalness']:.2f}</b> "
            f"(0 to 1; docs/gait-analysis.md)</td></tr>{profile}</table>")


def gait_section(gait: dict, files: list[str]) -> str:
    """report.html's gait section: the figures per segment, the human comparison, the cycle figures."""
    parts = ["<h2>Gait cycles</h2>"]
    blocks = [(seg["machine"], seg) for seg in gait["segments"]] if "segments" in gait else [("", gait)]
    for machine, f in blocks:
        if machine:
            parts.append(f"<h3>segment {html.escape(machine)}</h3>")
        if not f.get("stride_time_s"):
            parts.append("<p>no steady gait cycle (touch-down to touch-down of the same foot)</p>")
            continue
        rows = "".join(f"<tr><th>{label}</th><td>{value}</td></tr>" for label, value in _figure_rows(f))
        parts.append(f"<table>{rows}</table>{_human_rows(f)}")
    for name in files:
        caption = html.escape(_caption(name, gait))
        parts.append(f'<h3>{caption}</h3><img src="{name}" alt="{caption}">')
    return "".join(parts)


def _caption(name: str, gait: dict) -> str:
    """A figure's heading: each segment's cycle figure named by its segment, the human band said only
    where one is drawn (a walk), so no two headings read the same."""
    if name == ZOOM:
        return "The last seconds: joints against their targets, feet on the ground"
    k = CYCLE_FILES.index(name)
    figures = gait["segments"][k - 1] if k and "segments" in gait else gait
    whose = f"Segment {k} ({figures.get('machine', '?')}): joints" if k else "Joints"
    if figures.get("human"):
        return f"{whose} over the gait cycle against human walking (grey: the reference above, +-1 SD)"
    return f"{whose} over the gait cycle (a {figures.get('kind') or 'gait'}: no human band drawn)"
