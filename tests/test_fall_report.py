"""Issue 11A, must hold: the shipped walk made to fall (stance knee target -0.9) gives metrics, summary, page,
plots and video that all show the fall time and its direction; the video draws legs, pushes and balls.

Each runs `fsmtool simulate --video` in its own process (MuJoCo picks its GL backend once, at import).
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from fsmtool.report.colours import FALL, LEG

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent
WALK = ROOT / "machines" / "walk.yaml"
FPS = 30  # [1/s] simulate's video frame rate
PLOTS = ("joints.png", "com.png", "torso.png", "contacts.png", "torques.png")


def _cli(cwd, *argv):
    environ = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "MUJOCO_GL")}
    return subprocess.run([sys.executable, "-m", "fsmtool", *argv], capture_output=True, text=True,
                          env=environ, cwd=cwd, timeout=600)


def _rgb(colour: str) -> np.ndarray:
    return np.array([int(colour[i:i + 2], 16) for i in (1, 3, 5)])


def _share(image: np.ndarray, colour: str, tolerance: int = 40) -> float:
    """Share of the pixels of ``image`` near ``colour``."""
    return float((np.abs(image[..., :3].astype(int) - _rgb(colour)).sum(axis=-1) < tolerance).mean())


@pytest.fixture(scope="module")
def fallen(tmp_path_factory):
    """The shipped walk with every stance knee target at -0.9 rad, 10 s asked, reported with a video."""
    tmp = tmp_path_factory.mktemp("fallen")
    text, count = re.subn(r"stance_knee: -?[0-9.]+", "stance_knee: -0.9", WALK.read_text(encoding="utf-8"))
    assert count == 2
    machine = tmp / "fallen-walk.yaml"
    machine.write_text(text, encoding="utf-8")
    proc = _cli(tmp, "simulate", str(machine), "--duration", "10", "--video", "--video-size", "320x240",
                "--out", "out")
    assert proc.returncode == 0, proc.stderr
    out = tmp / "out"
    return out, json.loads((out / "metrics.json").read_text()), proc.stdout


def test_metrics_give_the_fall_its_direction_and_the_time_simulated(fallen):
    _, metrics, _ = fallen
    assert metrics["fell"] and metrics["duration_s"] == 10.0
    fall = metrics["fall"]
    assert metrics["simulated_s"] == metrics["fall_time_s"] == fall["time_s"] < 2.0
    assert fall["direction"] == "backward" and fall["torso_pitch_rad"] > 0  # crouched: it sits down
    assert metrics["fall_reason"].startswith("torso pitched backward")
    assert fall["state"] in ("lift", "reach") and fall["stance"] in ("left", "right")
    assert metrics["physics_steps"] * metrics["timestep_s"] == pytest.approx(metrics["simulated_s"], abs=1e-3)


def test_the_summary_says_when_and_which_way_and_not_ten_seconds(fallen):
    _, metrics, stdout = fallen
    first = stdout.splitlines()[0]
    assert first.startswith(f"walk: FELL at {metrics['fall_time_s']:.2f} s of 10.0 s asked (torso pitched "
                            "backward")
    assert f"{metrics['simulated_s']:.2f} s simulated" in first and "10.0 s simulated" not in stdout


def test_the_page_heads_with_the_fall(fallen):
    out, metrics, _ = fallen
    text = (out / "report.html").read_text()
    head = text[:text.index("<table")]
    assert f"FELL at {metrics['fall_time_s']:.2f} s" in head and "torso pitched backward" in head
    assert "of 10 s asked" in head and f"Only {metrics['simulated_s']:.2f} s were simulated" in head
    assert "timeseries.csv" in text and (out / "timeseries.csv").stat().st_size > 1000


@pytest.mark.parametrize("name", PLOTS)
def test_every_plot_draws_the_fall(fallen, name):
    import imageio.v3 as iio

    out, _, _ = fallen
    image = iio.imread(out / name)
    red = (np.abs(image[..., :3].astype(int) - _rgb(FALL)).sum(axis=-1) < 40)
    assert (red.sum(axis=0) > 0.3 * image.shape[0]).any(), "a vertical line of the fall's red"


def test_the_video_goes_on_a_second_after_the_fall_and_labels_it(fallen):
    import imageio.v3 as iio

    out, metrics, _ = fallen
    frames = np.stack(list(iio.imiter(out / "report.mp4")))
    assert frames.shape[1:] == (240, 320, 3)
    expected = int(metrics["fall_time_s"] * FPS) + 1 + FPS  # up to the fall, then about 1 s more
    assert abs(len(frames) - expected) <= 2, (len(frames), expected)
    before, last = frames[int(metrics["fall_time_s"] * FPS) // 2], frames[-1]
    label = slice(18, 44), slice(0, 160)  # the red line below the state's
    assert _share(last[label], FALL, 90) > 0.3 and _share(before[label], FALL, 90) < 0.05
    for side in LEG:  # each leg in its colour (the left one, behind, shows when the legs part)
        assert max(_hue(frame, side) for frame in frames) > 0.001, side
    gif = np.stack(list(iio.imiter(out / "report.gif")))
    assert gif.shape[1:3] == (120, 160)


def _video(tmp, scenario_text: str, seconds: str) -> tuple[np.ndarray, dict]:
    import imageio.v3 as iio

    scenario = tmp / "scenario.yaml"
    scenario.write_text(scenario_text, encoding="utf-8")
    proc = _cli(tmp, "simulate", str(WALK), "--scenario", str(scenario), "--duration", seconds, "--video",
                "--out", "out")
    assert proc.returncode == 0, proc.stderr
    return np.stack(list(iio.imiter(tmp / "out" / "report.mp4"))), json.loads(
        (tmp / "out" / "metrics.json").read_text())


def _hue(frame: np.ndarray, what: str) -> float:
    """Share of the pixels below the label of a hue, however lit: "red" (push arrows, balls), or a leg's."""
    r, g, b = np.moveaxis(frame[48:].astype(float), -1, 0)
    mask = {"red": (r > 100) & (r > 3 * g) & (r > 3 * b),
            "left": (g > 80) & (g > 1.4 * r) & (g > 1.4 * b),  # LEG: green
            "right": (r > 120) & (r > 1.4 * g) & (g > 2 * b)}[what]  # LEG: orange (green in it, no blue)
    return float(mask.mean())


def test_a_push_is_an_arrow_while_it_acts(tmp_path):
    frames, metrics = _video(tmp_path, "kind: scenario\nversion: 1\nname: shove\n"
                             "pushes: [{at: 1.0, force: 300, duration: 0.3}]\n", "2")
    assert not metrics["fell"]
    during, before, after = frames[int(1.15 * FPS)], frames[int(0.8 * FPS)], frames[int(1.6 * FPS)]
    assert _hue(during, "red") > 0.0005 and _hue(before, "red") < 0.0001 and _hue(after, "red") < 0.0001


def test_a_thrown_ball_is_in_sight(tmp_path):
    frames, metrics = _video(tmp_path, "kind: scenario\nversion: 1\nname: one-ball\n"
                             "balls: [{at: 1.0, mass: 3, speed: 6, height: 1.2, from: front}]\n", "1.5")
    near = [_hue(frames[int(t * FPS)], "red") for t in (0.85, 0.9, 0.95)]  # flying in, before it hits
    assert max(near) > 0.0005 and _hue(frames[int(0.5 * FPS)], "red") < 0.0001, near
