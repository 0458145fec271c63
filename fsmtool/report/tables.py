"""The HTML tables of report.html: the fall, a composite's segments, torque limits, perturbations, timeline.

Each function takes metrics.json's dict and returns one section's HTML ("" when it has nothing to show).
"""

from __future__ import annotations

import html

from fsmtool.findings import printable
from fsmtool.perturb import event_words
from fsmtool.report.colours import STANCE_MARK, state_colours, state_key
from fsmtool.sim.explain import LIMIT_SHARE_WARN

TIMELINE_ROWS = 40  # state changes listed on the page; metrics.json has them all


def esc(value) -> str:
    """``value`` as HTML text: control and invisible characters escaped first (fsmtool.findings.printable:
    names and labels come from files), then HTML's own."""
    return html.escape(printable(str(value)))


def number(value, digits: str = ".4g") -> str:
    return "-" if value is None else (f"{value:{digits}}" if isinstance(value, float) else esc(value))


def table(head: list[str], rows: list[list[str]], cls: str = "") -> str:
    """A table of already escaped cells."""
    attr = f' class="{cls}"' if cls else ""
    lines = ["<tr>" + "".join(f"<th>{esc(h)}</th>" for h in head) + "</tr>"]
    lines += ["<tr>" + "".join(f"<td>{cell}</td>" for cell in row) + "</tr>" for row in rows]
    return f"<table{attr}>" + "".join(lines) + "</table>"


def fall_section(metrics: dict) -> str:
    """Why and when it fell, and in which state; "" when it did not."""
    fall = metrics.get("fall")
    if not metrics.get("fell") or not fall:
        return ""
    state = f"{fall.get('machine')} / {fall.get('state')}, stance {fall.get('stance')}"
    rows = [("time", f"{fall['time_s']:.3f} s of {metrics['duration_s']:g} s asked"),
            ("what", fall["summary"]), ("reason", metrics.get("fall_reason")),
            ("direction", fall.get("direction") or "-"),
            ("first body on the ground", fall.get("body") or "none (a foot only)"),
            ("torso pitch", f"{number(fall.get('torso_pitch_rad'), '+.3f')} rad (< 0 leans forward)"),
            ("hips above the lower ankle", f"{number(fall.get('hip_height_m'), '.3f')} m"),
            ("state then", state)]
    body = "".join(f"<tr><th>{esc(k)}</th><td>{esc(v)}</td></tr>" for k, v in rows)
    return '<h2 id="fall">The fall</h2><table class="fall">' + body + "</table>"


def segments_section(metrics: dict) -> str:
    """A composite's segments: machine, actual start and end, distance, speed, flight."""
    segments = metrics.get("segments") or []
    if not segments:
        return ""
    rows = [[esc(s["machine"]), f"{s['t_start']:.2f}", f"{s['t_end']:.2f}", f"{s['distance_m']:.2f}",
             f"{s['mean_speed_mps']:.2f}", f"{100 * s['flight_fraction']:.0f}%"] for s in segments]
    head = ["machine", "start [s]", "end [s]", "distance [m]", "mean speed [m/s]", "flight"]
    return "<h2>Segments</h2>" + table(head, rows)


def torque_section(metrics: dict) -> str:
    """Each leg joint's share of the run at its actuator limit, the high ones marked."""
    shares = metrics.get("torque_at_limit")
    if not shares:
        return ""
    rows = []
    for joint, share in shares.items():
        high = share > LIMIT_SHARE_WARN
        mark = f'<span class="fell">{100 * share:.1f}% (high)</span>' if high else f"{100 * share:.1f}%"
        rows.append([esc(joint), mark])
    note = (f"<p>Time with the torque within 1% of the actuator limit; above "
            f"{100 * LIMIT_SHARE_WARN:.0f}% the gait leans on saturated joints.</p>")
    return "<h2>Torque limits</h2>" + table(["joint", "time at the limit"], rows) + note


def perturbations_section(events: list[dict] | None) -> str:
    """Each perturbation event (in the words of its kind, fsmtool/perturb) and whether the biped was still
    up 2 s after it."""
    if not events:
        return ""
    rows = []
    for e in events:
        what = esc(event_words(e))
        up = {True: '<span class="ok">yes</span>', False: '<span class="fell">no</span>',
              None: "run ended first"}[e["up_2s_later"]]
        rows.append([f"{e['t']:.2f}", what, up])
    return "<h2>Perturbations</h2>" + table(["time [s]", "what", "still up 2 s later"], rows)



def timeline_colours(metrics: dict, program=None) -> dict[str, str]:
    """The state colours of the run: from every phase of ``program`` (as the plots), else the timeline."""
    if program is not None:
        keys = [state_key(p.machine, p.state) for p in program.phases]
    else:
        keys = [state_key(e["machine"], e["state"]) for e in metrics.get("timeline") or []]
    return state_colours(keys)


def timeline_section(metrics: dict, program=None, limit: int = TIMELINE_ROWS) -> str:
    """Every state change (the first ``limit``): time, machine, state in its colour, the leg that carries."""
    timeline = metrics.get("timeline") or []
    colours = timeline_colours(metrics, program)
    rows = []
    for entry in timeline[:limit]:
        colour = colours.get(state_key(entry["machine"], entry["state"]), "#ffffff")
        swatch = f'<span class="swatch" style="background:{colour}"></span>'
        stance = esc(entry["stance"])
        rows.append([f"{entry['t']:.3f}", esc(entry["machine"]), swatch + esc(entry["state"]),
                     f"{stance} ({STANCE_MARK.get(entry['stance'], '?')})"])
    more = (f"<p>... {len(timeline) - limit} more state changes in metrics.json</p>"
            if len(timeline) > limit else "")
    return ("<details><summary>State timeline</summary>"
            + table(["t [s]", "machine", "state", "stance (leg that carries)"], rows) + more + "</details>")
