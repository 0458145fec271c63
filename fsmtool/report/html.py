"""report.html: one self-contained page (inline style, relative links) with the summary, plots and video.

The page is a list of sections, each built by one function from metrics.json's dict (see ``sections``);
a further section (HTML) can be given to write_html and goes after the plots.
"""

from __future__ import annotations

import html
from pathlib import Path

from fsmtool.report import tables
from fsmtool.report.files import atomic
from fsmtool.report.plots import PLOTS
from fsmtool.report.tables import esc
from fsmtool.report.video import HEIGHT, WIDTH

STYLE = """body{font-family:system-ui,sans-serif;max-width:1040px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}
th{background:#f2f2f2}img,video{max-width:100%;border:1px solid #ddd;margin:0.5em 0}
.fell{color:#b00;font-weight:bold}.ok{color:#070;font-weight:bold}
.outcome{font-size:1.2em;padding:0.5em 0.8em;border-left:6px solid #070;background:#f3faf3}
.outcome.down{border-color:#c00000;background:#fdf1f1}
.swatch{display:inline-block;width:0.9em;height:0.9em;margin-right:0.4em;vertical-align:middle;
border:1px solid #888}"""
SUMMARY_KEYS = (
    ("machine", "machine", ""), ("scenario", "scenario", ""), ("simulated_s", "simulated", "s"),
    ("duration_s", "asked for", "s"), ("distance_m", "distance", "m"),
    ("mean_speed_mps", "mean speed", "m/s"),
    ("lateral_distance_m", "sideways (left +)", "m"), ("lateral_speed_mps", "mean sideways speed", "m/s"),
    ("heading_drift_deg", "heading drift (left +)", "deg"),
    ("steps", "foot strikes", ""), ("flight_fraction", "time in flight", "%"),
    ("sum_abs_joint_velocity", "sum |joint velocity|", "rad"), ("timestep_s", "physics timestep", "s"),
    ("physics_steps", "physics steps", ""), ("wall_s", "wall time", "s"),
)


PERCENT = {"flight_fraction"}  # fractions [-] the page shows in percent


def _value(value, key: str = "") -> str:
    if key in PERCENT and isinstance(value, int | float):
        return esc(percent(value))
    if isinstance(value, float):
        return f"{value:.4g}"
    return esc(value)


def percent(fraction: float) -> str:
    """A fraction [-] in percent to one decimal, a trace above zero as '< 0.1' (never 1.667e-03)."""
    if 0 < fraction < 0.0005:
        return "< 0.1"
    return f"{100 * fraction:.1f}"


def outcome(metrics: dict) -> str:
    """The headline: fell (when, which way, in which state) or stood the whole time asked for."""
    asked = metrics.get("duration_s")
    if metrics.get("fell"):
        fall = metrics.get("fall") or {}
        what = fall.get("summary") or metrics.get("fall_reason")
        state = (f" in state {esc(fall['state'])}, stance {esc(fall['stance'])}" if fall.get("state")
                 else "")
        return (f'<p class="outcome down"><span class="fell">FELL at {metrics["fall_time_s"]:.2f} s</span> '
                f'of {asked:g} s asked: {esc(what)}{state}. Only {metrics["simulated_s"]:.2f} s were '
                f'simulated; every figure below is over that time.</p>')
    return f'<p class="outcome"><span class="ok">no fall</span>: ran the whole {asked:g} s asked for.</p>'


def summary(metrics: dict) -> str:
    status = (f'<span class="fell">FELL at {metrics["fall_time_s"]:.2f} s: '
              f'{esc(metrics["fall_reason"])}</span>' if metrics.get("fell")
              else '<span class="ok">no fall</span>')
    rows = [f"<tr><th>outcome</th><td>{status}</td></tr>"]
    for key, label, unit in SUMMARY_KEYS:
        if metrics.get(key) is not None:
            rows.append(f"<tr><th>{label}</th><td>{_value(metrics[key], key)} {unit}</td></tr>")
    return "<table>" + "".join(rows) + "</table>"


def video_section(video: str | None, gif: str | None, size=None) -> str:
    if not video:
        return ""
    width, height = size or (WIDTH, HEIGHT)
    shown = min(width, 960)  # [px] on the page; the file keeps its size
    part = (f'<h2>Video</h2><video src="{video}" controls autoplay muted loop playsinline '
            f'width="{shown}" height="{round(height * shown / width)}"></video>')
    if gif:
        part += f'<p>Quick look: <a href="{gif}">{gif}</a></p>'
    return part


def plots_section(plots: list[str]) -> str:
    parts = ["<h2>Plots</h2>"]
    for name in plots:
        caption = PLOTS.get(name, name)
        parts.append(f'<h3>{html.escape(caption)}</h3><img src="{name}" alt="{html.escape(caption)}">')
    return "\n".join(parts)


def files_section(more=()) -> str:
    """Links to the data files, and to ``more`` (names in the folder: the motion --export wrote)."""
    names = ("metrics.json", "timeseries.npz", "timeseries.csv", *more)
    return "<p>Files: " + ", ".join(f'<a href="{esc(n)}">{esc(n)}</a>' for n in names) + "</p>"


def sections(metrics: dict, plots: list[str], video=None, gif=None, *, program=None, video_size=None,
             extra=(), files=()) -> list[str]:
    """The page's sections in order; ``extra`` (HTML) goes after the plots, ``files`` are linked last."""
    return [outcome(metrics), summary(metrics), tables.fall_section(metrics),
            tables.segments_section(metrics), tables.perturbations_section(metrics.get("perturbations")),
            tables.torque_section(metrics),
            video_section(video, gif, video_size), plots_section(plots), *extra,
            tables.timeline_section(metrics, program), files_section(files)]


def write_html(path: Path, metrics: dict, plots: list[str], video: str | None = None,
               gif: str | None = None, *, program=None, video_size=None, extra=(), files=()) -> Path:
    """Write report.html beside its files; ``plots``, ``video`` and ``gif`` are names in the same folder.

    ``program`` (the run's) gives the timeline the plots' state colours; ``extra``: further sections.
    """
    title = f"fsmtool report: {metrics.get('machine', '')}"
    parts = [f"<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>{esc(title)}"
             f"</title><style>{STYLE}</style></head><body>", f"<h1>{esc(title)}</h1>",
             *(s for s in sections(metrics, plots, video, gif, program=program, video_size=video_size,
                                   extra=extra, files=files) if s)]
    parts.append("</body></html>\n")
    with atomic(path) as tmp:
        tmp.write_text("\n".join(parts), encoding="utf-8")
    return path
