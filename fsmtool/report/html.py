"""report.html: one self-contained page (inline style, relative links) with the summary, plots and video."""

from __future__ import annotations

import html
from pathlib import Path

from fsmtool.report.files import atomic

STYLE = """body{font-family:system-ui,sans-serif;max-width:1040px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}
th{background:#f2f2f2}img,video{max-width:100%;border:1px solid #ddd;margin:0.5em 0}
.fell{color:#b00;font-weight:bold}.ok{color:#070;font-weight:bold}"""
SUMMARY_KEYS = (
    ("machine", "machine", ""), ("scenario", "scenario", ""), ("duration_s", "simulated", "s"),
    ("distance_m", "distance", "m"), ("mean_speed_mps", "mean speed", "m/s"), ("steps", "foot strikes", ""),
    ("flight_fraction", "flight fraction", ""), ("sum_abs_joint_velocity", "sum |joint velocity|", "rad"),
    ("timestep_s", "physics timestep", "s"), ("physics_steps", "physics steps", ""),
    ("wall_s", "wall time", "s"),
)
PLOT_TITLES = {
    "joints.png": "Joint angles against their targets (FSM states shaded)",
    "com.png": "Centre of mass: forward speed and height (dashed: perturbations)",
    "torso.png": "Torso pitch",
    "contacts.png": "Foot contacts",
    "torques.png": "Joint torques against the actuator limits",
}


def _value(value) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    return html.escape(str(value))


def _summary(metrics: dict) -> str:
    status = (f'<span class="fell">FELL at {metrics["fall_time_s"]:.2f} s: '
              f'{html.escape(str(metrics["fall_reason"]))}</span>' if metrics.get("fell")
              else '<span class="ok">no fall</span>')
    rows = [f"<tr><th>outcome</th><td>{status}</td></tr>"]
    for key, label, unit in SUMMARY_KEYS:
        if metrics.get(key) is not None:
            rows.append(f"<tr><th>{label}</th><td>{_value(metrics[key])} {unit}</td></tr>")
    return "<table>" + "".join(rows) + "</table>"


def _perturbations(events: list[dict]) -> str:
    if not events:
        return ""
    rows = ["<tr><th>time [s]</th><th>what</th><th>up 2 s later</th></tr>"]
    for e in events:
        what = (f"push {e['force_n']:+.0f} N for {e['duration_s']} s on {html.escape(e['body'])}"
                if e["kind"] == "push" else
                f"ball {e['mass_kg']} kg at {e['speed_mps']} m/s from the {e['from']}, "
                f"{e['height_m']} m high")
        up = {True: '<span class="ok">yes</span>', False: '<span class="fell">no</span>',
              None: "run ended first"}[e["up_2s_later"]]
        rows.append(f"<tr><td>{e['t']:.2f}</td><td>{what}</td><td>{up}</td></tr>")
    return "<h2>Perturbations</h2><table>" + "".join(rows) + "</table>"


def _timeline(metrics: dict, limit: int = 40) -> str:
    timeline = metrics.get("timeline") or []
    rows = ["<tr><th>t [s]</th><th>state</th><th>stance</th></tr>"]
    for entry in timeline[:limit]:
        rows.append(f"<tr><td>{entry['t']:.3f}</td><td>{html.escape(str(entry['state']))}</td>"
                    f"<td>{html.escape(str(entry['stance']))}</td></tr>")
    more = (f"<p>... {len(timeline) - limit} more state changes in metrics.json</p>"
            if len(timeline) > limit else "")
    return "<details><summary>State timeline</summary><table>" + "".join(rows) + "</table>" + more + \
        "</details>"


def write_html(path: Path, metrics: dict, plots: list[str], video: str | None = None,
               gif: str | None = None) -> Path:
    """Write report.html beside its files; ``plots``, ``video`` and ``gif`` are names in the same folder."""
    title = f"fsmtool report: {metrics.get('machine', '')}"
    parts = [f"<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>{html.escape(title)}"
             f"</title><style>{STYLE}</style></head><body>", f"<h1>{html.escape(title)}</h1>",
             _summary(metrics), _perturbations(metrics.get("perturbations") or [])]
    if video:
        parts.append(f'<h2>Video</h2><video src="{video}" controls autoplay muted loop playsinline '
                     f'width="480" height="360"></video>')
        if gif:
            parts.append(f'<p>Quick look: <a href="{gif}">{gif}</a></p>')
    parts.append("<h2>Plots</h2>")
    for name in plots:
        caption = PLOT_TITLES.get(name, name)
        parts.append(f'<h3>{html.escape(caption)}</h3><img src="{name}" alt="{html.escape(caption)}">')
    parts.append(_timeline(metrics))
    parts.append('<p>Files: <a href="metrics.json">metrics.json</a>, '
                 '<a href="timeseries.npz">timeseries.npz</a></p>')
    parts.append("</body></html>\n")
    with atomic(path) as tmp:
        tmp.write_text("\n".join(parts), encoding="utf-8")
    return path
