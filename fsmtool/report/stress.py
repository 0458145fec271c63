"""The stress test's page and tables: push-recovery maps as heat maps, the courses' crossing rate."""

from __future__ import annotations

import html
from pathlib import Path

from fsmtool.report.files import write_atomic
from fsmtool.report.html import STYLE

STRESS_FILES = ("stress.json", "stress.html", "pushmap.csv", "courses.csv")
CELL = 34  # [px] a map cell's side
HELD, FELL = "#3a9d5d", "#d0453a"


def heat_map(push_map: dict, k: int) -> str:
    """Direction ``k`` of a map (metrics' ``push_map``) as SVG: impulse up, phase of the cycle across."""
    impulses, phases = push_map["impulses_ns"], push_map["phases"]
    left, top = 64, 28
    width, height = left + CELL * len(phases) + 8, top + CELL * len(impulses) + 40
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
             'font-family="sans-serif" font-size="11">']
    direction = push_map["directions_deg"][k]
    parts.append(f'<text x="{left}" y="16" font-weight="bold">pushed towards {direction:g} deg</text>')
    for i, impulse in enumerate(impulses):
        y = top + CELL * (len(impulses) - 1 - i)  # the largest impulse on top
        parts.append(f'<text x="{left - 6}" y="{y + CELL / 2 + 4}" text-anchor="end">'
                     f'{impulse:g} N s</text>')
        for p, _ in enumerate(phases):
            held = push_map["survived"][i][p][k]
            title = f"{impulse:g} N s at {100 * phases[p]:.0f} % of the cycle: {'held' if held else 'fell'}"
            parts.append(f'<rect x="{left + CELL * p}" y="{y}" width="{CELL - 2}" height="{CELL - 2}" '
                         f'fill="{HELD if held else FELL}"><title>{title}</title></rect>')
    for p, phase in enumerate(phases):
        parts.append(f'<text x="{left + CELL * p + CELL / 2 - 1}" y="{top + CELL * len(impulses) + 14}" '
                     f'text-anchor="middle">{100 * phase:.0f}</text>')
    parts.append(f'<text x="{left}" y="{height - 6}">phase of the left cycle [%] (0: left touch-down)</text>')
    return "".join(parts) + "</svg>"


def page(metrics: dict) -> str:
    """stress.html: the maps, the largest impulse held per direction, the courses."""
    name = html.escape(str(metrics["machine"]))
    body = [f"<h1>Stress test: {name}</h1>", f"<p>model {html.escape(str(metrics['model']))}, "
            f"seed {metrics['seed']}</p>"]
    push_map = metrics.get("push_map")
    if push_map:
        held = ", ".join(f"{d} deg: {'-' if j is None else f'{j:g} N s'}"
                         for d, j in push_map["largest_impulse_held_ns"].items())
        body += ["<h2>Push-recovery map</h2>",
                 f"<p>Each cell is one run pushed once for {push_map['push_duration_s']:g} s at that "
                 f"phase of the steady cycle (it starts at {push_map['cycle_start_s']:.3f} s and lasts "
                 f"{push_map['cycle_time_s']:.3f} s), green when it had not fallen "
                 f"{push_map['run_s']:.1f} s into the run. {push_map['held_cells']} of "
                 f"{push_map['cells']} held.</p>",
                 f"<p>Largest impulse held at every phase, per direction (0 forward, 90 left): {held}</p>",
                 "<div>" + "".join(heat_map(push_map, k) for k in range(len(push_map["directions_deg"])))
                 + "</div>"]
    courses = metrics.get("courses")
    if courses:
        low, high = courses["rate_95"]
        shape = courses["distribution"]
        spacing = "-".join(f"{x:g}" for x in shape["spacing"])
        body += ["<h2>Random courses</h2>",
                 f"<p>{courses['crossed']} of {courses['courses']} courses crossed in "
                 f"{courses['duration_s']:g} s: {100 * courses['rate']:.1f} % (95 % interval "
                 f"{100 * low:.1f}-{100 * high:.1f} %). Drawn from: drops up to {shape['drop']:g} m, "
                 f"steps up to {shape['step']:g} m, slopes up to +-{shape['slope']:g} deg, a change every "
                 f"{spacing} m, seed {courses['seed']}.</p>"]
    return (f"<!doctype html><html><head><meta charset='utf-8'><title>stress: {name}</title>"
            f"<style>{STYLE}</style></head><body>" + "".join(body) + "</body></html>")


def pushmap_csv(push_map: dict) -> str:
    rows = ["impulse_ns,phase,direction_deg,held"]
    for i, impulse in enumerate(push_map["impulses_ns"]):
        for p, phase in enumerate(push_map["phases"]):
            for k, direction in enumerate(push_map["directions_deg"]):
                rows.append(f"{impulse:g},{phase:g},{direction:g},{int(push_map['survived'][i][p][k])}")
    return "\n".join(rows) + "\n"


def courses_csv(courses: dict) -> str:
    rows = ["course,crossed,fell_at_m"]
    for i, fall in enumerate(courses["fall_at_m"]):
        rows.append(f"{i},{int(fall is None)},{'' if fall is None else f'{fall:.3f}'}")
    return "\n".join(rows) + "\n"


def write_stress(metrics: dict, out: Path) -> list[Path]:
    """The page and the tables of a stress test into ``out``; the files written."""
    from fsmtool.report.files import write_json

    written = [write_json(out / "stress.json", metrics), write_atomic(out / "stress.html", page(metrics))]
    if metrics.get("push_map"):
        written.append(write_atomic(out / "pushmap.csv", pushmap_csv(metrics["push_map"])))
    if metrics.get("courses"):
        written.append(write_atomic(out / "courses.csv", courses_csv(metrics["courses"])))
    return written
