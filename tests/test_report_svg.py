"""compare's SVG charts: well-formed SVG with round ticks, every line and its legend, thinned long lines,
and every run drawn."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from fsmtool.report.svg import Chart, nice_ticks

SVG = "{http://www.w3.org/2000/svg}"


def test_nice_ticks_are_round_and_cover_the_range():
    assert nice_ticks(0.0, 100.0, 10) == [0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100]
    assert nice_ticks(-13.2, 47.9, 6) == [0, 20, 40]
    assert nice_ticks(-13.2, 47.9, 7) == [-10, 0, 10, 20, 30, 40]
    assert nice_ticks(0.93, 1.04, 5) == [0.95, 1.0]
    assert nice_ticks(2.0, 2.0) == [2.0]


def test_a_chart_is_well_formed_svg_with_every_line_and_its_legend(tmp_path):
    chart = Chart(800, "title <with> & marks")
    ax = chart.add(200, ylabel="hip\n[deg]", xlabel="% of the cycle", xlim=(0.0, 100.0))
    x = np.linspace(0, 100, 51)
    ax.band(x, x - 5, x + 5, "#cccccc", label="band")
    ax.line(x, x, (0.1, 0.2, 0.3, 1.0), width=2, label="run a")
    ax.line(x, np.where(x > 50, np.nan, -x), "tab:red", dash="4,2", label="run b")
    ax.vline(60.0, "grey", dash="1,3")
    root = ET.fromstring(chart.svg())
    lines = root.findall(f".//{SVG}polyline")
    assert len(lines) == 2 and lines[0].get("stroke") == "#1a334c"
    assert len(lines[1].get("points").split()) == 26  # the NaNs left out
    texts = ["".join(t.itertext()) for t in root.iter(f"{SVG}text")]
    assert "title <with> & marks" in texts and "run a" in texts and "run b" in texts and "band" in texts
    assert "hipdeg]" not in texts and any(t.startswith("hip") for t in texts)
    assert {"0", "50", "100"} <= set(texts)


def test_a_long_line_is_thinned():
    chart = Chart(800)
    ax = chart.add(100)
    ax.line(np.arange(40_000.0), np.zeros(40_000), "black")
    points = ET.fromstring(chart.svg()).find(f".//{SVG}polyline").get("points").split()
    assert 1000 < len(points) <= 2 * 1500


def test_the_compare_charts_draw_every_run(tmp_path):
    from gait_synthetic import recording

    from fsmtool.analysis.folder import read_run
    from fsmtool.body.channels import channel_labels
    from fsmtool.cli.outputs import MANIFEST, manifest
    from fsmtool.report.compare import entries, write_compare
    from fsmtool.report.files import write_json
    from fsmtool.report.timeseries import write_timeseries

    folders = []
    for name, speed in (("quick", 1.2), ("plod", 0.8), ("mid", 1.0)):
        path = tmp_path / name
        ts, tables = recording(duration=6.0, speed=speed)
        path.mkdir()
        write_timeseries(path / "timeseries.npz", {**ts, **tables}, ["walk"], channel_labels())
        write_json(path / "metrics.json", {"machine": name, "kind": "machine", "model": "biped2d",
                                           "fell": False, "duration_s": 6.0, "simulated_s": 6.0,
                                           "distance_m": 6 * speed, "mean_speed_mps": speed,
                                           "sum_abs_joint_velocity": 100.0})
        write_json(path / MANIFEST, manifest("simulate", name, []))
        folders.append(path)
    out = tmp_path / "cmp"
    out.mkdir()
    write_compare(entries([read_run(p) for p in folders]), out)
    cycles = ET.parse(out / "compare-cycles.svg").getroot()
    # per joint: the human mean and each run's mean
    assert len(cycles.findall(f".//{SVG}polyline")) == 3 * (1 + 3)
    legend = ["".join(t.itertext()) for t in cycles.iter(f"{SVG}text")]
    for name in ("quick", "plod", "mid"):
        assert any(t.startswith(f"{name} (") and "naturalness" in t for t in legend), name
    timeplot = ET.parse(out / "compare-time.svg").getroot()
    assert len(timeplot.findall(f".//{SVG}polyline")) == 5 * 3  # speed, height, three joints per run
    assert Path(out / "compare.html").read_text().count('.svg"') == 2


def test_a_grid_puts_axes_side_by_side_and_breaks_lines_at_nans():
    chart = Chart(1000, columns=2)
    left = chart.add(100, title="left panel", xticks=False)
    right = chart.add(100, ylim=(0.0, 2.0), yticks=((0.5, "low"), (1.5, "high")))
    x = np.arange(10.0)
    left.lines(x, np.stack([x, 2 * x, 3 * x]), "#123456", opacity=0.3)  # three lines, one path
    left.line(x, np.where((x > 3) & (x < 6), np.nan, x), "black")  # a gap in the middle
    right.bars(x, (x > 2) & (x < 5) | (x > 7), 0.1, 0.9, "#d62728")
    root = ET.fromstring(chart.svg())
    paths = [p.get("d") for p in root.iter(f"{SVG}path")]
    assert len(paths) == 2 and paths[0].count("M") == 3 and paths[1].count("M") == 2
    rects = [r for r in root.iter(f"{SVG}rect") if r.get("fill") == "#d62728"]
    assert len(rects) == 2  # the two runs of samples where the bar holds
    frames = [r for r in root.iter(f"{SVG}rect") if r.get("stroke") == "#444"]
    assert float(frames[1].get("x")) >= 500 > float(frames[0].get("x")) + float(frames[0].get("width"))
    texts = ["".join(t.itertext()) for t in root.iter(f"{SVG}text")]
    assert {"left panel", "low", "high"} <= set(texts)
    assert "3" not in texts  # the left axes has no x tick labels


def _gait_figures(tmp_path, n_channels=7, reference=None):
    from gait_synthetic import recording

    from fsmtool.analysis.gait import analyse
    from fsmtool.analysis.series import gait_series
    from fsmtool.body.channels import SPATIAL
    from fsmtool.report.cycles import gait_figures

    ts, tables = recording(duration=12.0, stance=0.62)
    ts["target"][:, 1] = np.where(ts["contact"][:, 0], np.nan, 0.3)  # a stance hip has no target
    channels = SPATIAL.names[:n_channels]
    if n_channels > 7:  # a 3D run: more channels after the planar seven, more leg torques
        pad = np.zeros((ts["time"].size, n_channels - 7))
        ts["angle"], ts["target"] = np.hstack([ts["angle"], pad]), np.hstack([ts["target"], pad])
        ts["torque"] = np.hstack([ts["torque"], np.zeros((ts["time"].size, len(SPATIAL.legs) - 6))])
    analysis = analyse(gait_series(ts, tables), composite=False, reference=reference)
    gait = analysis.to_metrics()
    return analysis, gait, gait_figures(analysis, gait, ts, channels, tmp_path)


def test_the_cycle_figure_shows_every_cycle_the_means_the_human_bands_and_toe_off(tmp_path):
    from fsmtool.report.cycles import HUMAN_BAND, SIDE_COLOURS

    analysis, gait, written = _gait_figures(tmp_path, reference="schwartz2008")  # it gives a toe-off
    assert [p.name for p in written] == ["cycles.svg", "joints-last.svg"]
    root = ET.parse(tmp_path / "cycles.svg").getroot()
    n = gait["cycles"]
    # every cycle thin: per panel (3 angles, 3 torques) one path per leg with a subpath per cycle
    thin = {c: [p.get("d").count("M") for p in root.iter(f"{SVG}path") if p.get("stroke") == c]
            for c in SIDE_COLOURS}
    assert thin == {SIDE_COLOURS[0]: [n["left"]] * 6, SIDE_COLOURS[1]: [n["right"]] * 6}
    # each leg's mean thick with its +-1 SD band, in every panel
    means = [p for p in root.iter(f"{SVG}polyline") if p.get("stroke-width") == "2"]
    assert len(means) == 2 * 6
    bands = [p.get("fill") for p in root.iter(f"{SVG}polygon")]
    assert bands.count(HUMAN_BAND) == 3 and all(bands.count(c) == 6 for c in SIDE_COLOURS)
    # stance | swing: each leg's mean toe-off dashed in its colour in every panel, the human's dotted
    toe = [ln for ln in root.iter(f"{SVG}line") if ln.get("stroke-dasharray") == "5,3"
           and ln.get("stroke") in SIDE_COLOURS]
    assert len(toe) == 2 * 6 and {ln.get("stroke") for ln in toe} == set(SIDE_COLOURS)
    human_toe = [ln for ln in root.iter(f"{SVG}line") if ln.get("stroke-dasharray") == "1,3"]
    assert len(human_toe) == 3  # behind each angle
    frame = root.find(f".//{SVG}rect[@stroke='#444']")  # the hip angle's axes, 0 to 100 %
    at = [100 * (float(ln.get("x1")) - float(frame.get("x"))) / float(frame.get("width")) for ln in toe
          if ln.get("stroke") == SIDE_COLOURS[0] and float(ln.get("x1")) < 550]
    assert len(at) == 3 and np.allclose(at, gait["toe_off_percent"]["left"], atol=0.5)
    texts = ["".join(t.itertext()) for t in root.iter(f"{SVG}text")]
    assert any(t.startswith("thigh flexion (to vertical): r ") for t in texts)
    assert "joint torque (fsmtool's signs)" in texts
    assert {"human +-1 SD", "human mean", f"left mean +-1 SD ({n['left']})"} <= set(texts)
    assert any("naturalness" in t for t in texts)


def test_the_zoom_shows_the_last_seconds_over_the_feet_and_a_3d_run_draws_the_same(tmp_path):
    from fsmtool.report.cycles import SIDE_COLOURS

    for n_channels in (7, 15):
        out = tmp_path / str(n_channels)
        out.mkdir()
        _gait_figures(out, n_channels)
        root = ET.parse(out / "joints-last.svg").getroot()
        texts = ["".join(t.itertext()) for t in root.iter(f"{SVG}text")]
        assert {"left foot", "right foot", "time [s]", "torso", "hip_l", "knee_r", "ankle_l"} <= set(texts)
        assert "hip_roll_l" not in texts  # the sagittal joints only
        assert {"9", "10", "11"} <= set(texts)  # the last 3 s of 12
        feet = [r for r in root.iter(f"{SVG}rect") if r.get("fill") in SIDE_COLOURS]
        assert len(feet) >= 2 * 3  # a stance of each foot per stride of 1 s
        # the stance hip's NaN target breaks its dashed line, never bridged
        dashed = [p for p in root.iter(f"{SVG}path") if p.get("stroke") == SIDE_COLOURS[0]]
        assert dashed and dashed[0].get("d").count("M") >= 3
