"""The gait lab's figures of a report, as SVG (fsmtool/report/svg.py): joint moments and powers over the
cycle against the reference's bands (kinetics.svg), the vertical ground reaction force over stance and
over the cycle (grf.svg), and the movement analysis profile (map.svg: each variable's Gait Variable Score
and the Gait Profile Score, Baker et al. 2009)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fsmtool.analysis.events import LABELS
from fsmtool.analysis.grf import PERCENT as STANCE_PERCENT
from fsmtool.analysis.grf import human_stance
from fsmtool.analysis.kinetics import PERCENT, TITLES, VARIABLES
from fsmtool.report.cycles import HUMAN_BAND, HUMAN_MEAN, SIDE_COLOURS
from fsmtool.report.files import atomic
from fsmtool.report.svg import Chart
from fsmtool.spec.model import SIDE_NAMES

KINETICS, GRF, MAP = "kinetics.svg", "grf.svg", "map.svg"
LAB_FILES = (KINETICS, GRF, MAP)
WIDTH = 1100  # [px]
GPS_COLOUR = "#444444"
# the MAP's row labels: short enough for the axes' left margin (svg.LEFT)
SHORT = {"pelvis_obliquity": "obliquity", "pelvis_rotation": "pel. rot.", "hip_adduction": "hip add.",
         "hip_rotation": "hip rot."}


def _save(chart: Chart, path: Path) -> Path:
    with atomic(path) as tmp:
        tmp.write_text(chart.svg(), encoding="utf-8")
    return path


def _human(ax, mean: np.ndarray, sd: np.ndarray, at: np.ndarray, label: str | None) -> None:
    ax.band(at, mean - sd, mean + sd, HUMAN_BAND, opacity=1.0, label=label)
    ax.line(at, mean, HUMAN_MEAN, dash="5,3")


def _legs(ax, values: np.ndarray, sides: np.ndarray, at: np.ndarray, label: bool) -> None:
    """Each leg's cycles thin and their mean +-1 SD, in the leg's colour."""
    for s, colour in enumerate(SIDE_COLOURS):
        part = values[sides == s]
        if not part.shape[0]:
            continue
        ax.lines(at, part, colour, width=0.5, opacity=0.25)
        mean, sd = part.mean(axis=0), part.std(axis=0)
        ax.band(at, mean - sd, mean + sd, colour, opacity=0.2)
        ax.line(at, mean, colour, width=2, label=f"{SIDE_NAMES[s]} ({part.shape[0]})" if label else None)


def kinetics_figure(kinetics, reference, toe_off: dict, path: Path) -> Path:
    """Moments [N m/kg] and powers [W/kg] of every joint over the cycle (clinical convention), against the
    reference's mean +-1 SD where it has the curve; ``toe_off`` [%] each leg's mean toe-off."""
    key = reference.key if reference is not None else "none"
    chart = Chart(WIDTH, f"joint moments and powers by inverse dynamics, per kg of body mass; grey: "
                  f"{key} mean +-1 SD\ninternal moments (clinical convention), power generation +; dashed "
                  "lines: each leg's toe-off", columns=2)
    names = {k: (m, p) for k, m, p in VARIABLES}
    sides = np.array([c.side for c in kinetics.cycles], int)
    for j, kind in enumerate(kinetics.kinds):
        last = j == len(kinetics.kinds) - 1
        xlabel = "% of the gait cycle" if last else ""
        for values, name, unit in ((kinetics.moment, names[kind][0], "N m/kg"),
                                   (kinetics.power, names[kind][1], "W/kg")):
            what = "moment" if unit == "N m/kg" else "power"
            joint, plus = TITLES[kind]
            title = f"{joint} moment ({plus})" if what == "moment" else f"{joint} power (generation +)"
            ax = chart.add(170, xlim=(0.0, 100.0), title=title, xlabel=xlabel, ylabel=f"[{unit}]",
                           xticks=last)
            if reference is not None and name is not None and name in reference.curves:
                mean, sd = reference.band(name, PERCENT)
                _human(ax, mean, sd, PERCENT, f"{key} +-1 SD" if j == 0 else None)
            _legs(ax, values[:, :, j], sides, PERCENT, label=j == 0)
            for s, colour in enumerate(SIDE_COLOURS):
                if SIDE_NAMES[s] in toe_off:
                    ax.vline(toe_off[SIDE_NAMES[s]], colour, width=1.0, dash="5,3")
            ax.vline(0.0, "#999999", width=0.5)
            if j or what == "power":
                ax.legend.clear()
    return _save(chart, path)


def grf_figure(lab, path: Path) -> Path:
    """Each foot's vertical GRF [BW] over its stance and over the cycle, against the reference's."""
    ref = lab.reference
    key = ref.key if ref is not None else "none"
    has = ref is not None and "vertical_grf" in ref.curves
    chart = Chart(WIDTH, "vertical ground reaction force per foot [body weights]: every cycle thin, each "
                  f"foot's mean +-1 SD; grey: {key if has else 'the reference gives no GRF'}"
                  + (" mean +-1 SD" if has else ""), columns=2)
    stance = chart.add(260, xlim=(0.0, 100.0), title="over stance (foot contact to toe-off)",
                       xlabel="% of stance", ylabel="vertical GRF\n[BW]")
    cycle = chart.add(260, xlim=(0.0, 100.0), title="over the gait cycle", xlabel="% of the gait cycle",
                      ylabel="vertical GRF\n[BW]")
    human = human_stance(ref) if has else None
    if human is not None:
        _human(stance, human[0], human[1], STANCE_PERCENT, f"{key} +-1 SD")
    if has:
        mean, sd = ref.band("vertical_grf", PERCENT)
        _human(cycle, mean, sd, PERCENT, None)
    _legs(stance, lab.grf_stance, lab.grf_sides, STANCE_PERCENT, label=True)
    _legs(cycle, lab.grf_cycle, lab.grf_sides, PERCENT, label=False)
    for ax in (stance, cycle):
        ax.line([0.0, 100.0], [1.0, 1.0], "#999999", width=0.8, dash="2,3")  # one body weight
    return _save(chart, path)


def map_figure(gait: dict, path: Path) -> Path | None:
    """The movement analysis profile: each variable's GVS per leg [deg] and the GPS, as bars; None when
    the gait has no scores."""
    gvs = gait.get("gait_variable_scores_deg") or {}
    if not gvs:
        return None
    rows = [(f"{SHORT.get(v, v)[:9]} {SIDE_NAMES[s][0].upper()}", per.get(SIDE_NAMES[s]), SIDE_COLOURS[s])
            for v, per in gvs.items() for s in range(2) if per.get(SIDE_NAMES[s]) is not None]
    for key, label in (("gait_profile_score_sagittal_deg", "GPS sagittal"),
                       ("gait_profile_score_deg", "GPS")):
        if gait.get(key) is not None:
            rows.append((label, gait[key], GPS_COLOUR))
    reference = (gait.get("reference") or {}).get("key", "the reference")
    top = max(value for _, value, _ in rows) or 1.0
    chart = Chart(900, f"movement analysis profile against {reference}: Gait Variable Scores per leg "
                  "(RMS difference from the reference mean\nover the cycle) and the Gait Profile Score (RMS "
                  "of the GVS), Baker et al. 2009; obliquity, pel. rot.: the pelvis's\n(the torso's roll, "
                  "heading); hip add., hip rot.: the hip's adduction, rotation; no band of typical scores "
                  "(none is shipped with a citation)")
    n = len(rows)
    at = n - 1 - np.arange(n)  # the first row on top
    ax = chart.add(24 * n + 20, xlim=(0.0, 1.15 * top), ylim=(-0.6, n - 0.4), xlabel="[deg]",
                   yticks=tuple((float(y), label) for y, (label, _, _) in zip(at, rows, strict=True)))
    for y, (_, value, colour) in zip(at.tolist(), rows, strict=True):
        ax.bars(np.array([0.0, value]), np.array([True, True]), y - 0.35, y + 0.35, colour)
    return _save(chart, path)


def lab_figures(lab, gait: dict, out: Path) -> list[Path]:
    """The figures written: kinetics and GRF where the run had steady cycles, the MAP where it was scored."""
    written = []
    if lab is not None and lab.kinetics is not None and lab.kinetics.cycles:
        toe_off = gait.get("toe_off_percent") or {}
        written.append(kinetics_figure(lab.kinetics, lab.reference, toe_off, out / KINETICS))
        written.append(grf_figure(lab, out / GRF))
    chart = map_figure(gait, out / MAP)
    if chart is not None:
        written.append(chart)
    return written


def _band(human: dict | None, digits: int) -> str:
    return "-" if not human else f"{human['mean']:.{digits}f} +- {human['sd']:.{digits}f}"


def _spatiotemporal_table(st: dict, reference: str) -> str:
    rows = []
    for name, f in st.items():
        if f.get("mean") is None:
            continue
        digits = 1 if f["unit"] in ("%", "steps/min") else 3
        human = f.get("human")
        flag = ""
        if human and human["sd"] > 0 and abs(f["mean"] - human["mean"]) > human["sd"]:
            flag = ' class="most"'  # outside the human mean +- 1 SD
        rows.append(f"<tr><th>{LABELS.get(name, name)} [{f['unit']}]</th>"
                    f"<td{flag}>{f['mean']:.{digits}f} +- {f['sd']:.{digits}f}</td>"
                    f"<td>{_band(human, digits)}</td></tr>")
    return (f"<table><tr><th>spatio-temporal</th><th>this gait (mean +- SD over cycles; marked: outside "
            f"the human mean +- 1 SD)</th><th>human ({reference}, mean +- SD; -: the reference gives none)"
            f"</th></tr>{''.join(rows)}</table>")


def _kinetics_table(kinetics: dict) -> str:
    rows = []
    for kind, joint in kinetics.get("joints", {}).items():
        for what, unit in (("moment_n_m_per_kg", "N m/kg"), ("power_w_per_kg", "W/kg")):
            f, human = joint[what], joint[what].get("human")
            versus = (f"{human['r']:.2f}</td><td>{human['rms']:.2f}</td><td>{human['min']:.2f} .. "
                      f"{human['max']:.2f}") if human else "-</td><td>-</td><td>-"
            rows.append(f"<tr><th>{TITLES[kind][0]} {what.split('_')[0]} [{unit}]</th><td>{f['min']:.2f} .. "
                        f"{f['max']:.2f}</td><td>{versus}</td></tr>")
    return ("<table><tr><th>kinetics (mean cycle, both legs)</th><th>range</th><th>r</th><th>RMS</th>"
            f"<th>human range</th></tr>{''.join(rows)}</table>")


def _grf_table(grf: dict) -> str:
    rows = []
    feet = {**grf.get("feet", {}), **({"human": grf["human"]} if grf.get("human") else {})}
    for foot, f in feet.items():
        cells = "".join(f"<td>{f[k]['bw']:.2f} BW at {f[k]['stance_percent']:.0f} % of stance</td>"
                        if f.get(k) else "<td>none</td>" for k in ("impact", "first_peak", "valley",
                                                                   "second_peak"))
        rows.append(f"<tr><th>{foot}</th>{cells}</tr>")
    total = grf.get("cycle_mean_total_bw")
    note = f"<p>Both feet over a cycle: {total:.3f} BW on average (1 for a level gait).</p>" if total else ""
    return ("<table><tr><th>vertical GRF</th><th>landing impact (first 10 % of stance)</th>"
            "<th>first peak (loading)</th><th>mid-stance valley</th>"
            f"<th>second peak (push-off)</th></tr>{''.join(rows)}</table>{note}")


def lab_section(gait: dict, files: list[str]) -> str:
    """report.html's gait-lab section: the spatio-temporal table with the human bands, the kinetics and
    GRF tables, and the figures."""
    import html

    reference = html.escape(str((gait.get("reference") or {}).get("key", "none")))
    parts = ["<h2>What a gait lab reports</h2>"]
    if gait.get("spatiotemporal"):
        parts.append(_spatiotemporal_table(gait["spatiotemporal"], reference))
    if gait.get("kinetics"):
        parts.append(_kinetics_table(gait["kinetics"]))
    if gait.get("grf"):
        parts.append(_grf_table(gait["grf"]))
    captions = {KINETICS: "Joint moments and powers (inverse dynamics) against the reference",
                GRF: "Vertical ground reaction force over stance and over the cycle",
                MAP: "Movement analysis profile: Gait Variable Scores and the Gait Profile Score"}
    for name in files:
        parts.append(f'<h3>{captions[name]}</h3><img src="{name}" alt="{captions[name]}">')
    return "".join(parts) if len(parts) > 1 else ""
