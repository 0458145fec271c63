"""The report's rough edges of issue 23: channel names that fit their plots, the time in flight in percent,
a heading per figure, none alike."""

from __future__ import annotations

import re

import numpy as np
import pytest

from fsmtool.body.channels import SPATIAL, leg_names
from fsmtool.report.cycles import gait_section
from fsmtool.report.html import summary
from fsmtool.report.plots import canvas, joints_figure, torques_figure


def _ts(channels, steps: int = 400) -> dict:
    time = np.arange(steps) * 0.01
    wave = np.sin(time)[:, None] * np.ones(len(channels))
    return {"time": time, "phase": (time // 0.5).astype(int) % 2, "angle": wave, "target": wave,
            "torque": 200 * np.sin(time)[:, None] * np.ones(len(leg_names(channels)))}


def _boxes(fig) -> list[tuple[str, object]]:
    """(text, extent in pixels) of every y label and in-axes text drawn."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    texts = [t for ax in fig.axes for t in (ax.yaxis.label, *ax.texts) if t.get_text()]
    return [(t.get_text(), t.get_window_extent(renderer)) for t in texts]


@pytest.mark.parametrize("draw", ["torques", "joints"])
def test_every_channel_name_of_a_3d_body_is_whole_on_its_plot(draw):
    channels = SPATIAL.names
    ts = _ts(channels)
    c = canvas(ts, ["lift", "reach"], None)
    low, high = -np.full(12, 300.0), np.full(12, 300.0)
    shares = dict.fromkeys(leg_names(channels), 0.05)
    fig = (torques_figure(c, ts, channels, low, high, shares) if draw == "torques"
           else joints_figure(c, ts, channels))
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    boxes = _boxes(fig)
    width, height = fig.bbox.width, fig.bbox.height
    names = leg_names(channels) if draw == "torques" else channels
    for name in names:  # each name drawn whole, once
        assert sum(text.split(":")[0].split(" (")[0] == name for text, _ in boxes) == 1, name
    for text, box in boxes:  # inside the figure (not clipped at its edge) ...
        assert box.x0 >= 0 and box.y0 >= 0 and box.x1 <= width and box.y1 <= height, text
    for i, (a, first) in enumerate(boxes):  # ... and over no other label
        for b, second in boxes[i + 1:]:
            assert not first.overlaps(second), (a, b)


def test_the_time_in_flight_is_a_percentage_never_an_exponent():
    page = summary({"fell": False, "flight_fraction": 1.667e-05})
    assert "time in flight</th><td>&lt; 0.1 %" in page and "e-05" not in page
    assert "time in flight</th><td>16.0 %" in summary({"fell": False, "flight_fraction": 0.16})
    assert "time in flight</th><td>0.0 %" in summary({"fell": False, "flight_fraction": 0.0})


def _segment(machine: str, kind: str, human: bool) -> dict:
    return {"machine": machine, "kind": kind, "stride_time_s": {"mean": 1.0},
            "cycles": {"left": 3, "right": 3},
            "human": {"thigh": {"r": 0.9, "rms_deg": 5.0, "score": 0.8}} if human else None,
            "naturalness": 0.8 if human else None, "reference": {"key": "pinzone2014"} if human else None,
            "no_reference": None if human else "a run"}


def test_each_figure_of_a_composite_has_its_own_heading():
    gait = {"segments": [_segment("walk", "walk", True), _segment("run", "run", False)]}
    page = gait_section(gait, ["cycles-1.svg", "cycles-2.svg", "joints-last.svg"])
    headings = re.findall(r"<h3>(.*?)</h3>", page)
    assert len(headings) == len(set(headings))
    assert "Segment 1 (walk): joints over the gait cycle against human walking" in page
    assert "Segment 2 (run): joints over the gait cycle (a run: no human band drawn)" in page


def test_a_3d_run_gets_its_sideways_position_and_heading_over_time(tmp_path):
    from fsmtool.body.channels import CHANNELS
    from fsmtool.report.html import plots_section
    from fsmtool.report.plots import PLOTS, sideways_figure, write_plots

    channels = SPATIAL.names
    ts = _ts(channels)
    ts["com"] = np.stack([ts["time"], 0.3 * np.sin(ts["time"]), np.full_like(ts["time"], 1.0)], axis=1)
    ts["com_vel"], ts["contact"] = np.zeros_like(ts["com"]), np.zeros((ts["time"].size, 2), bool)
    push = {"kind": "push", "t": 1.0, "force_n": -150.0, "angle_deg": 90.0, "duration_s": 0.1,
            "body": "torso"}
    fig = sideways_figure(canvas(ts, ["lift", "reach"], None, events=[push]), ts, channels)
    side, heading = fig.axes
    curves = lambda ax: [line for line in ax.lines if len(line.get_xdata()) > 2]  # noqa: E731
    assert np.array_equal(curves(side)[0].get_ydata(), ts["com"][:, 1])  # the COM's y [m], left +
    heading_rad = ts["angle"][:, channels.index("heading")]
    assert np.allclose(curves(heading)[0].get_ydata(), np.degrees(heading_rad))  # [deg]
    assert [t.get_text().strip() for t in side.texts] == ["150 N to the right"]  # where the push pushes
    assert any(list(line.get_xdata()) == [1.0, 1.0] for line in side.lines)  # its dashed line
    low, high = -np.full(12, 300.0), np.full(12, 300.0)
    written = write_plots(ts, ["lift", "reach"], tmp_path, channels=channels, torque_low=low,
                          torque_high=high, events=[push])
    assert "sideways.png" in [p.name for p in written] and (tmp_path / "sideways.png").is_file()
    assert PLOTS["sideways.png"].startswith("3D: ") and "<h3>3D: " in plots_section(["sideways.png"])
    planar = {**ts, "angle": ts["angle"][:, :7], "target": ts["target"][:, :7], "torque": ts["torque"][:, :6]}
    (tmp_path / "planar").mkdir()
    flat = write_plots(planar, ["lift", "reach"], tmp_path / "planar", channels=CHANNELS,
                       torque_low=low[:6], torque_high=high[:6])
    assert "sideways.png" not in [p.name for p in flat]  # a planar body cannot move sideways
