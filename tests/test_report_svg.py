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
