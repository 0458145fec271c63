"""simulate --video --camera: side (the model's camera, as before), front, top and follow (free cameras
aimed at the centre of mass; follow behind the biped, turning with its heading), each rendered."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from fsmtool.cli.main import main
from fsmtool.cli.simulate import CAMERAS as CLI_CAMERAS
from fsmtool.report.scene import CAMERAS, FREE_VIEWS

ROOT = Path(__file__).resolve().parent.parent

# Rendered in a process of its own: MuJoCo picks its GL backend once per process, at import.
SCRIPT = """
import json, math, sys
import numpy as np
from fsmtool.report.video import choose_gl
choose_gl()
import mujoco
from fsmtool.load import load_file
from fsmtool.report.scene import CAMERAS, camera_of, render_model
from fsmtool.report.video import render_frames
from fsmtool.sim.trial import Trial

run = Trial(load_file(sys.argv[1]), duration=0.4, frame_rate=10).simulate()
model = render_model(run.world.model, run.biped, 96, 64)
states = np.asarray(run.film.frames)[-3:]
root = int(run.biped.root_body)
data = mujoco.MjData(model)
out = {}
for name in CAMERAS:
    view = camera_of(name, run.world.camera, root)
    frames = list(render_frames(model, states, ["t"] * len(states), camera=view, width=96, height=64))
    data.qpos[:] = states[-1]
    mujoco.mj_forward(model, data)
    aimed = view(data) if callable(view) else None
    frame = data.xmat[root]
    out[name] = {"shape": list(frames[-1].shape), "spread": float(np.std(frames[-1][20:])),
                 "mean": np.mean(frames[-1], axis=(0, 1)).tolist(), "pixels": frames[-1][20:].tolist(),
                 "lookat": None if aimed is None else list(aimed.lookat),
                 "azimuth": None if aimed is None else aimed.azimuth,
                 "elevation": None if aimed is None else aimed.elevation,
                 "com": data.subtree_com[root].tolist(),
                 "heading": math.degrees(math.atan2(frame[3], frame[0]))}
print(json.dumps(out))
"""


def test_the_cli_and_the_renderer_offer_the_same_cameras():
    assert CLI_CAMERAS == CAMERAS and set(FREE_VIEWS) == set(CAMERAS) - {"side"}


def test_camera_needs_a_video_and_names_the_choices(tmp_path, capsys):
    stand = str(ROOT / "machines" / "stand.yaml")
    assert main(["simulate", stand, "--camera", "top", "--duration", "0.1", "--out", str(tmp_path)]) == 2
    assert "--camera top chooses the video's camera; it needs --video" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["simulate", stand, "--camera", "drone", "--video"])
    assert "side|front|top|follow" in capsys.readouterr().err


@pytest.mark.physics
def test_each_camera_renders_the_biped_from_its_side():
    import numpy as np

    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.run([sys.executable, "-c", SCRIPT, str(ROOT / "machines" / "walk3d.yaml")],
                          capture_output=True, text=True, env=env, timeout=300)
    assert proc.returncode == 0, proc.stderr
    seen = json.loads(proc.stdout)
    assert set(seen) == set(CAMERAS)
    for name, view in seen.items():
        assert view["shape"] == [64, 96, 3] and view["spread"] > 5, name  # a picture, not a blank frame
        if name == "side":
            assert view["lookat"] is None  # the model's own camera, as every video before had
            continue
        azimuth, elevation, _ = FREE_VIEWS[name]
        assert view["lookat"] == pytest.approx(view["com"])  # aimed at the centre of mass
        assert view["elevation"] == elevation
        turn = view["heading"] if name == "follow" else 0.0  # follow stays behind the biped as it turns
        assert view["azimuth"] == pytest.approx(azimuth + turn)
    pictures = {name: np.asarray(view["pixels"], float) for name, view in seen.items()}
    for i, a in enumerate(CAMERAS):  # four different views
        for b in CAMERAS[i + 1:]:
            assert np.abs(pictures[a] - pictures[b]).mean() > 1.0, (a, b)
