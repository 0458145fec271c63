"""The report of a run: every file exists and is non-trivial, the video decodes to its frames, the HTML links
everything relatively, and a missing renderer is a clear error, not a traceback."""

from __future__ import annotations

import ctypes.util
import io
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from fsmtool.load import load_file

ROOT = Path(__file__).resolve().parent.parent
WALK = ROOT / "machines" / "simbicon_walk.yaml"
STAND = ROOT / "machines" / "stand.yaml"
PLOTS = ("joints.png", "com.png", "torso.png", "contacts.png", "torques.png")
DURATION = 2.0  # [s]
FPS = 30


def _cli(cwd, *argv, env=None):
    environ = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "MUJOCO_GL")} | (env or {})
    return subprocess.run([sys.executable, "-m", "fsmtool", *argv], capture_output=True, text=True,
                          env=environ, cwd=cwd, timeout=300)


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """A 2 s walk with a push, reported with video by the CLI (in its own process: MuJoCo picks its GL
    backend once per process, at import), run once for the module."""
    tmp = tmp_path_factory.mktemp("report")
    scenario = tmp / "one-push.yaml"
    scenario.write_text("kind: scenario\nversion: 1\nname: one-push\npushes: [{at: 0.5, force: 300}]\n")
    proc = _cli(tmp, "simulate", str(WALK), "--scenario", str(scenario), "--duration", str(DURATION),
                "--video", "--out", "out")
    assert proc.returncode == 0, proc.stderr
    out = tmp / "out"
    return out, json.loads((out / "metrics.json").read_text()), sorted(out.iterdir())


def test_every_report_file_is_written(report):
    from fsmtool.report.bundle import REPORT_FILES

    out, _, written = report
    # a run with --video writes these, and nothing but files by which a folder is known as fsmtool's
    expected = {"metrics.json", "timeseries.npz", "timeseries.csv", *PLOTS, "report.html", "report.mp4",
                "report.gif"}
    names = {p.name for p in written} - {"fsmtool-run.json"}
    assert expected <= names <= set(REPORT_FILES)
    assert set(json.loads((out / "fsmtool-run.json").read_text())["files"]) == names
    for name in expected - {"metrics.json"}:
        assert (out / name).stat().st_size > 1000, name


def test_the_video_decodes_to_one_frame_per_thirtieth_of_a_second(report):
    import imageio.v3 as iio

    out, _, _ = report
    frames = np.stack(list(iio.imiter(out / "report.mp4")))
    assert frames.shape == (DURATION * FPS, 360, 480, 3)
    assert frames[10].std() > 10  # a picture, not a blank frame
    label = frames[10][:20, :120].astype(float)
    assert label.max() > 200 and label.min() < 40  # the state written in white on black, top left
    gif = np.stack(list(iio.imiter(out / "report.gif")))
    assert len(gif) == DURATION * FPS / 3 and gif.shape[1:3] == (180, 240)


@pytest.mark.parametrize("name", PLOTS)
def test_no_plot_is_blank(report, name):
    import imageio.v3 as iio

    out, _, _ = report
    image = iio.imread(out / name)[..., :3].reshape(-1, 3)
    colours = np.unique(image, axis=0)
    assert len(colours) > 50, "a plot with lines, bands and text has many colours"
    dark = (image.sum(axis=1) < 200).mean()
    assert 0.005 < dark < 0.5, "some ink on a mostly white page"


def test_the_html_shows_every_plot_and_the_video_by_relative_links(report):
    out, _, _ = report
    text = (out / "report.html").read_text()
    for name in PLOTS:
        assert f'src="{name}"' in text
    assert '<video src="report.mp4"' in text and 'href="report.gif"' in text
    links = re.findall(r'(?:src|href)="([^"]+)"', text)
    assert links and all(not re.match(r"^([a-z]+:|/)", link) for link in links), links
    assert all((out / link).exists() or link in ("metrics.json",) for link in links)
    assert "<link" not in text and "<script" not in text  # self-contained
    assert "one-push" in text and "push 300 N forward" in text


def test_the_time_series_file_holds_what_docs_promise(report):
    out, metrics, _ = report
    with np.load(out / "timeseries.npz") as ts:
        n = ts["time"].shape[0]
        assert ts["time"][-1] == pytest.approx(DURATION - metrics["control_dt_s"])
        assert ts["angle"].shape == ts["target"].shape == (n, 7)
        assert ts["torque"].shape == (n, 6) and ts["contact"].shape == (n, 2)
        assert ts["com"].shape == ts["com_vel"].shape == (n, 3)
        assert ts["phase"].max() < len(ts["state_names"])
        assert set(ts["state_names"]) == {"lift", "reach"}
        assert list(ts["channels"])[:2] == ["torso", "hip_l"]


def test_a_report_without_video_has_no_video_tag(tmp_path):
    from fsmtool.report.bundle import write_report
    from fsmtool.sim.trial import simulate

    run = simulate(load_file(STAND), duration=0.3, record=True)
    names = {p.name for p in write_report(run, tmp_path)}
    assert "report.mp4" not in names and "report.html" in names
    assert "<video" not in (tmp_path / "report.html").read_text()


# -- renderer choice and failures --------------------------------------------------------------------------
def test_choose_gl_prefers_the_users_then_a_display_then_headless():
    from fsmtool.errors import RenderError
    from fsmtool.report.video import choose_gl

    assert choose_gl({"MUJOCO_GL": "osmesa"}) == "osmesa"
    assert choose_gl({"DISPLAY": ":0"}) == "glfw"
    env: dict = {}
    assert choose_gl(env) in ("egl", "osmesa") and env["MUJOCO_GL"] in ("egl", "osmesa")
    with pytest.raises(RenderError, match="MUJOCO_GL='nope' is not a renderer"):
        choose_gl({"MUJOCO_GL": "nope"})


def test_an_invalid_renderer_is_a_clear_error_before_the_run(tmp_path):
    out = tmp_path / "out"
    proc = _cli(tmp_path, "simulate", str(STAND), "--duration", "0.2", "--video", "--out", str(out),
                env={"MUJOCO_GL": "invalid"})
    assert proc.returncode == 1
    assert "Traceback" not in proc.stderr
    assert "error: MUJOCO_GL='invalid' is not a renderer MuJoCo knows" in proc.stderr
    assert not out.exists() or not any(out.iterdir())


@pytest.mark.skipif(ctypes.util.find_library("OSMesa") is not None, reason="OSMesa is installed here")
def test_a_missing_renderer_library_is_a_clear_error(tmp_path):
    proc = _cli(tmp_path, "simulate", str(STAND), "--duration", "0.2", "--video", "--out", "o",
                env={"MUJOCO_GL": "osmesa"})
    assert proc.returncode == 1
    assert "Traceback" not in proc.stderr
    assert "no offscreen renderer works here (MUJOCO_GL=osmesa)" in proc.stderr
    assert "libosmesa6" in proc.stderr


def test_simulate_cli_writes_the_report_and_keeps_stdout_json(tmp_path):
    scenario = ROOT / "machines" / "scenarios" / "stand-pushes.yaml"
    proc = _cli(tmp_path, "simulate", str(STAND), "--scenario", str(scenario), "--duration", "2.5",
                "--out", "o", "--json", "--progress")
    assert proc.returncode == 0, proc.stderr
    metrics = json.loads(proc.stdout)
    assert metrics["scenario"] == "stand-pushes"
    assert metrics["perturbations"][0] | {"up_2s_later": None} == {
        "kind": "push", "index": 1, "t": 2.0, "force_n": 100.0, "duration_s": 0.1, "body": "torso",
        "up_2s_later": None}
    assert "simulating [" in proc.stderr and "2.5/2.5 s" in proc.stderr
    from fsmtool.report.bundle import REPORT_FILES

    names = {p.name for p in (tmp_path / "o").iterdir()} - {"fsmtool-run.json"}
    assert {"metrics.json", "timeseries.npz", "timeseries.csv", "report.html", *PLOTS} <= names
    assert names <= set(REPORT_FILES) - {"report.mp4", "report.gif"}


def test_simulate_cli_rejects_a_machine_as_scenario(tmp_path):
    proc = _cli(tmp_path, "simulate", str(STAND), "--scenario", str(WALK))
    assert proc.returncode == 2 and "is a machine file; a scenario file is expected here" in proc.stderr


def test_no_report_writes_metrics_only(tmp_path):
    proc = _cli(tmp_path, "simulate", str(STAND), "--duration", "0.2", "--out", "o", "--no-report")
    assert proc.returncode == 0, proc.stderr
    assert sorted(p.name for p in (tmp_path / "o").iterdir()) == ["fsmtool-run.json", "metrics.json"]


def test_the_progress_bar_draws_only_when_asked_or_on_a_terminal():
    from fsmtool.cli.progress import ProgressBar

    stream = io.StringIO()
    bar = ProgressBar("simulating", stream=stream, always=True)
    bar(5.0, 20.0)
    bar.close()
    assert stream.getvalue() == "\rsimulating [########......................] 5.0/20.0 s\n"
    quiet = io.StringIO()
    ProgressBar("simulating", stream=quiet)(5.0, 20.0)  # a StringIO is no terminal
    assert quiet.getvalue() == ""


def test_view_without_a_display_says_so(tmp_path):
    proc = _cli(tmp_path, "view", str(STAND))
    assert proc.returncode == 1
    assert "fsmtool view needs a display" in proc.stderr and "Traceback" not in proc.stderr
