"""compare.html: runs side by side: a table of their figures with the winners marked, and their gait
cycles and time series overlaid (fsmtool compare)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fsmtool.analysis.folder import RunFolder
from fsmtool.analysis.gait import GaitAnalysis, analyse, figures
from fsmtool.analysis.normative import SAGITTAL, reference_used
from fsmtool.analysis.series import gait_series
from fsmtool.findings import printable
from fsmtool.report.files import atomic, write_json
from fsmtool.report.html import STYLE
from fsmtool.report.overlay import cycles_plot, time_plot
from fsmtool.report.tables import esc, number

COMPARE_FILES = ("compare.html", "compare.json", "compare-cycles.svg", "compare-time.svg")
# what a compare folder held before its plots were SVG: such a folder is still an earlier compare's
EARLIER_FILES = ("compare-cycles.png", "compare-time.png")
MAX_RUNS = 8  # runs on one page: each needs a colour one can tell apart
EXTRA_STYLE = """.best{background:#e3f3e3;font-weight:bold}.most{background:#fbe6cf;font-weight:bold}
.tag{font-size:0.8em;font-weight:normal;color:#555}.headline li{margin:0.3em 0}"""
# (key, label, unit, format, what the largest value is called, the class marking it)
ROWS = (
    ("fell", "fell", "", "", None, None),
    ("simulated_s", "simulated", "s", ".1f", None, None),
    ("mean_speed_mps", "mean speed", "m/s", ".3f", "fastest", "best"),
    ("distance_m", "distance", "m", ".2f", "farthest", "best"),
    ("stride_length_m", "stride length", "m", ".3f", "longest strides", "best"),
    ("stride_time_s", "stride time", "s", ".3f", None, None),
    ("cadence_steps_per_min", "cadence", "steps/min", ".1f", None, None),
    ("double_support_share", "double support", "%", ".1%", None, None),
    ("flight_share", "flight", "%", ".1%", None, None),
    ("effort_per_m", "effort per metre", "rad/m", ".1f", "most effort", "most"),
    ("effort_per_s", "effort per second", "rad/s", ".1f", "most effort", "most"),
    ("naturalness", "naturalness (0 to 1)", "", ".3f", "most natural", "best"),
    # what a gait lab compares (issue 20): the reference, the events, each variable against it, the scores
    ("reference", "human reference", "", "", None, None),
    ("toe_off_percent", "toe-off (% of the cycle, mean of the legs)", "", ".1f", None, None),
    *((f"{v}_{what}", f"{v} {name}", unit, fmt, None, None) for v in SAGITTAL
      for what, name, unit, fmt in (("r", "r", "", ".2f"), ("rms_deg", "RMS", "deg", ".1f"),
                                    ("gvs_deg", "GVS (mean of the legs)", "deg", ".1f"))),
    ("gps_sagittal_deg", "Gait Profile Score, sagittal", "deg", ".1f", None, None),
    ("gps_deg", "Gait Profile Score", "deg", ".1f", None, None),
)


@dataclass(frozen=True)
class Entry:
    """One run of the comparison."""

    label: str
    folder: Path
    metrics: dict
    analysis: GaitAnalysis
    arrays: dict
    figures: dict


def _number(value) -> float | None:
    """A finite float, or None (what a table cell shows as "-")."""
    finite = isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
    return float(value) if finite else None


def _ratio(top: float | None, bottom: float | None) -> float | None:
    """top / bottom, or None where either is unknown, bottom is 0 or the quotient overflows."""
    return _number(top / bottom) if top is not None and bottom else None


def run_figures(metrics: dict, gait: dict) -> dict:
    """The table's figures of one run: metrics.json's (fsmtool.analysis.folder.check_metrics checked them)
    and the gait analysis's."""
    fell, simulated = metrics["fell"], _number(metrics["simulated_s"])
    distance, effort = _number(metrics.get("distance_m")), _number(metrics.get("sum_abs_joint_velocity"))
    return {
        "machine": metrics["machine"], "model": str(metrics.get("model") or "?"), "fell": fell,
        "simulated_s": simulated, "mean_speed_mps": _number(metrics.get("mean_speed_mps")),
        "distance_m": distance,
        "stride_length_m": (gait.get("stride_length_m") or {}).get("mean"),
        "stride_time_s": (gait.get("stride_time_s") or {}).get("mean"),
        "cadence_steps_per_min": gait.get("cadence_steps_per_min"),
        "double_support_share": gait.get("double_support_share"), "flight_share": gait.get("flight_share"),
        "effort_per_m": _ratio(effort, abs(distance) if distance is not None else None),
        "effort_per_s": _ratio(effort, simulated),
        "naturalness": gait.get("naturalness"),
        **lab_figures(gait),
    }


def _mean(values) -> float | None:
    known = [v for v in values if _number(v) is not None]
    return float(np.mean(known)) if known else None


def lab_figures(gait: dict) -> dict:
    """The gait lab's rows of one run from its gait figures (fsmtool.analysis.gait.figures, computed here
    from the run's arrays): the reference's key, the toe-off, per sagittal variable r, RMS and GVS, GPS."""
    human, gvs = gait.get("human") or {}, gait.get("gait_variable_scores_deg") or {}
    out = {"reference": (gait.get("reference") or {}).get("key"),
           "toe_off_percent": _mean((gait.get("toe_off_percent") or {}).values()),
           "gps_sagittal_deg": _number(gait.get("gait_profile_score_sagittal_deg")),
           "gps_deg": _number(gait.get("gait_profile_score_deg"))}
    for v in SAGITTAL:
        out[f"{v}_r"] = _number((human.get(v) or {}).get("r"))
        out[f"{v}_rms_deg"] = _number((human.get(v) or {}).get("rms_deg"))
        out[f"{v}_gvs_deg"] = _mean((gvs.get(v) or {}).values())
    return out


def entries(runs: list[RunFolder]) -> list[Entry]:
    """Each run analysed and labelled by its machine (and its folder where machines repeat)."""
    names = [r.metrics["machine"] for r in runs]
    out = []
    for run, name in zip(runs, names, strict=True):
        label = f"{name} ({printable(run.path.name)})" if names.count(name) > 1 else name  # a folder: escaped
        # scored against the reference the run was (a recorded shipped key; else the default's choice)
        used = reference_used(run.metrics.get("gait") or {})
        analysis = analyse(gait_series(run.arrays, run.arrays),
                           composite=run.metrics.get("kind") == "composite", reference=used and used.key)
        pooled = figures(analysis.all_cycles, analysis.reference)
        out.append(Entry(label, run.path, run.metrics, analysis, run.arrays,
                         run_figures(run.metrics, pooled)))
    return out


# figures that add up over the time simulated: a run's lead in them means nothing unless every run was
# simulated for the same time (a 30 s walk is not "farthest" against a 20 s one)
OVER_TIME = ("distance_m",)
SAME_TIME = 0.01  # [-] simulated times within this share of each other count as the same


def same_time(items: list[Entry]) -> bool:
    """Whether every run was simulated for the same time (within SAME_TIME)."""
    times = [e.figures.get("simulated_s") for e in items]
    return None not in times and max(times) - min(times) <= SAME_TIME * max(times)


def _leader(items: list[Entry], key: str) -> int | None:
    if key in OVER_TIME and not same_time(items):
        return None
    values = [e.figures.get(key) for e in items]
    known = [(v, i) for i, v in enumerate(values) if v is not None]
    if len(known) < 2 or len({v for v, _ in known}) < 2:
        return None
    return max(known)[1]


def headline(items: list[Entry]) -> list[str]:
    """Plain sentences: which run is fastest, has the longest strides, takes the most effort."""
    lines = []
    for key, label, unit, fmt, word, _ in ROWS:
        lead = _leader(items, key) if word else None
        if lead is None:
            continue
        unit = f" {unit}" if unit else ""
        others = [f"{e.label} {format(e.figures[key], fmt)}{unit}" for i, e in enumerate(items)
                  if i != lead and e.figures.get(key) is not None]
        best = items[lead].figures[key]
        lines.append(f"{word.capitalize()} ({label}): <b>{esc(items[lead].label)}</b>, "
                     f"{format(best, fmt)}{unit} against {esc(', '.join(others))}")
    if not same_time(items):
        times = ", ".join(f"{e.label} {number(e.figures.get('simulated_s'))} s" for e in items)
        lines.append(f"No run is called farthest: they were simulated for different times ({esc(times)}); "
                     "mean speed compares them")
    for e in items:
        if e.figures["fell"]:
            lines.append(f'<span class="fell">{esc(e.label)} fell at {e.figures["simulated_s"]:.2f} '
                         's</span>: its figures cover the time before the fall')
    return lines


def _cell(value, fmt: str, base, marked: str | None) -> str:
    """One table cell; ``base`` (run 1's value, None in run 1's own column) gives the change against it."""
    if isinstance(value, bool):
        return '<td class="fell">yes</td>' if value else '<td class="ok">no</td>'
    if value is None:
        return "<td>-</td>"
    if isinstance(value, str):
        return f"<td>{esc(value)}</td>"
    change = _ratio(100 * (value - base), abs(base)) if base else None
    diff = f' <span class="tag">{change:+.0f} %</span>' if change is not None else ""
    cls = f' class="{marked}"' if marked else ""
    return f"<td{cls}>{format(value, fmt)}{diff}</td>"


def table(items: list[Entry]) -> str:
    """The figures table: a column per run, the leader of each row marked, the change against run 1."""
    head = "".join(f"<th>{esc(e.label)}<br><span class=\"tag\">{esc(str(e.folder))}, "
                   f"{esc(e.figures['model'])}</span></th>" for e in items)
    rows = [f"<tr><th>figure</th>{head}</tr>"]
    for key, label, unit, fmt, word, cls in ROWS:
        lead = _leader(items, key) if word else None
        base = items[0].figures.get(key)
        cells = "".join(_cell(e.figures.get(key), fmt, base if i else None, cls if i == lead else None)
                        for i, e in enumerate(items))
        tag = f' <span class="tag">(marked: {word})</span>' if word else ""
        shown_unit = f" [{unit}]" if unit and unit != "%" else ""
        rows.append(f"<tr><th>{esc(label)}{shown_unit}{tag}</th>{cells}</tr>")
    return "<table>" + "".join(rows) + "</table>"


def write_compare(items: list[Entry], out: Path) -> list[Path]:
    """compare.html with its plots and compare.json (the table's figures) into ``out``."""
    record = {"runs": [{"label": e.label, "folder": str(e.folder), **e.figures} for e in items]}
    written = [write_json(out / "compare.json", record), cycles_plot(items, out / "compare-cycles.svg"),
               time_plot(items, out / "compare-time.svg")]
    title = "fsmtool compare: " + " vs ".join(e.label for e in items)
    lines = "".join(f"<li>{line}</li>" for line in headline(items)) or "<li>no figure tells them apart</li>"
    page = (f'<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>{esc(title)}</title>'
            f"<style>{STYLE}\n{EXTRA_STYLE}</style></head><body><h1>{esc(title)}</h1>"
            f'<ul class="headline">{lines}</ul>{table(items)}'
            "<p>Percentages: the change against the first run. Effort is the integral of the sum of the leg "
            "joints' absolute angular velocities (metrics.json's sum_abs_joint_velocity) over the distance "
            "walked or the time simulated; naturalness compares the mean hip, knee and ankle curves with "
            "human walking (docs/gait-analysis.md). Every figure covers the time before a fall.</p>"
            '<h2>Gait cycles</h2><img src="compare-cycles.svg" alt="mean joint curves over the gait cycle">'
            '<h2>Over time</h2><img src="compare-time.svg" alt="centre of mass and joints over time">'
            '<p>Files: <a href="compare.json">compare.json</a></p></body></html>\n')
    written.append(out / "compare.html")
    with atomic(out / "compare.html") as tmp:
        tmp.write_text(page, encoding="utf-8")
    return written
