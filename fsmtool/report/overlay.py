"""compare.html's two charts as SVG: the runs' mean gait cycles (the walks over the human walking bands,
the runs apart) and their time series overlaid."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fsmtool.analysis.cycles import RUN, gait_kind
from fsmtool.analysis.gait import PERCENT, figures
from fsmtool.analysis.normative import CLINICAL_NAME, SAGITTAL, clinical, reference_used
from fsmtool.analysis.series import gait_series
from fsmtool.body.channels import LEG_KINDS
from fsmtool.report.cycles import ZOOM_WINDOW, draw_human
from fsmtool.report.files import atomic
from fsmtool.report.svg import Chart

# matplotlib's tab10, the runs' colours in order
TAB10 = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
         "#bcbd22", "#17becf")

def _colours(n: int) -> list[str]:
    return [TAB10[i % len(TAB10)] for i in range(n)]


def cycles_plot(items, path: Path) -> Path:
    """Each run's (and segment's) mean hip, knee and ankle curve +-1 SD over the cycle: the walks on the
    human walking bands, the runs (cycles.gait_kind) in a column of their own, on none."""
    scored = [figures(g, e.analysis.reference) for e in items for g in e.analysis.segments if g.cycles]
    ref = next((r for r in map(reference_used, scored) if r is not None), None)  # the first run's
    colours = dict(zip((e.label for e in items), _colours(len(items)), strict=True))
    shown = [(e, g) for e in items for g in e.analysis.segments if g.cycles]
    runs = [(e, g) for e, g in shown if gait_kind(g.cycles) == RUN]
    walks = [(e, g) for e, g in shown if gait_kind(g.cycles) != RUN]
    panels = [(pairs, band) for pairs, band in ((walks, ref), (runs, None)) if pairs] or [([], ref)]
    human = f"grey: human walking ({ref.key}, {ref.title})" if ref else "no human reference"
    apart = "; right: the runs, which no human walking band fits" if len(panels) == 2 else ""
    chart = Chart(1000 * len(panels) ** 0.5, f"mean joint curves +-1 SD over the gait cycle; {human}{apart}",
                  columns=len(panels))
    for k, variable in enumerate(SAGITTAL):
        last = k == len(SAGITTAL) - 1
        for pairs, band in panels:
            ax = chart.add(250, xlim=(0.0, 100.0), ylabel=f"{CLINICAL_NAME[variable]}\n[deg]",
                           xlabel="% of the gait cycle (touch-down to touch-down of the same foot; both "
                                  "legs pooled)" if last else "")
            draw_human(ax, variable, band if band is not None and pairs is not runs else None)
            for e, g in pairs:
                _mean_curve(ax, e, g, variable, colours[e.label], label=k == 0)
            if k:
                ax.legend.clear()  # one legend, on the first joint
    return _save(chart, path)


def _mean_curve(ax, e, g, variable: str, colour: str, label: bool) -> None:
    """Segment ``g`` of run ``e``: its mean curve of ``variable`` with a +-1 SD band."""
    curves = g.clinical_cycles()[variable]
    mean, sd = curves.mean(axis=0), curves.std(axis=0)
    name = e.label if len(e.analysis.segments) == 1 else f"{e.label}: {g.machine}"
    score = figures(g, e.analysis.reference).get("naturalness")
    ax.band(PERCENT, mean - sd, mean + sd, colour, opacity=0.2)
    ax.line(PERCENT, mean, colour, width=2,
            label=f"{name} ({len(g.cycles)} cycles, naturalness "
                  f"{'-' if score is None else format(score, '.2f')})" if label else None)


def time_plot(items, path: Path, window: float = ZOOM_WINDOW) -> Path:
    """Forward speed and height of the centre of mass over each whole run, then the left leg's joints over
    each run's last ``window`` seconds."""
    chart = Chart(1000)
    speed = chart.add(170, ylabel="COM forward\nspeed [m/s]")
    height = chart.add(170, ylabel="COM height [m]", xlabel="time [s]")
    joints = [chart.add(150, ylabel=f"left {CLINICAL_NAME[kind]}\n[deg]",
                        xlabel=f"time before the end of each run [s] (its last {window:g} s)"
                        if k == len(LEG_KINDS) - 1 else "") for k, kind in enumerate(LEG_KINDS)]
    for e, colour in zip(items, _colours(len(items)), strict=True):  # each run's whole time, then its end
        time = np.asarray(e.arrays["time"], float)
        speed.line(time, e.arrays["com_vel"][:, 0], colour, label=e.label)
        height.line(time, e.arrays["com"][:, 2], colour)
        series = gait_series(e.arrays, e.arrays)
        last = time >= time[-1] - window
        for k, kind in enumerate(LEG_KINDS):
            joints[k].line(time[last] - time[-1], clinical(kind, series.angle[last, k, 0]), colour)
    return _save(chart, path)


def _save(chart: Chart, path: Path) -> Path:
    with atomic(path) as tmp:
        tmp.write_text(chart.svg(), encoding="utf-8")
    return path


