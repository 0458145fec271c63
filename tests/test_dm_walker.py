"""dm_control's planar walker end to end (issue 10): the shipped stand stands and takes shoves, the walk
walks 20 s forward, and validate, simulate with a scenario, the report, the video and optimize all work on
a model read from another package. Skipped as a whole where dm_control (fsmtool[models]) is missing."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from functools import cache
from pathlib import Path

import pytest

pytest.importorskip("dm_control")

from fsmtool.load import load_file, load_machine  # noqa: E402
from fsmtool.load.scenario import build_scenario  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
STAND = ROOT / "machines" / "dm_walker" / "stand.yaml"
WALK = ROOT / "machines" / "dm_walker" / "walk.yaml"
LENGTH = 20.0  # [s] the horizon for both machines
REPORT = {"metrics.json", "timeseries.npz", "joints.png", "com.png", "torso.png", "contacts.png",
          "torques.png", "report.html"}


def _cli(cwd, *argv, env=None):
    """fsmtool in its own process (MuJoCo picks its GL backend once per process, at import)."""
    environ = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "MUJOCO_GL")} | (env or {})
    return subprocess.run([sys.executable, "-m", "fsmtool", *argv], capture_output=True, text=True,
                          env=environ, cwd=cwd, timeout=600)


def _pushes(force: float, name: str = "shoves") -> str:
    """A scenario: +-force [N] x 0.1 s on the torso every 2 s from 2 s, alternating (docs/scenarios.md)."""
    push = f"{{at: 2.0, every: 2.0, force: {force}, duration: 0.1, body: torso, alternate: true}}"
    return f"kind: scenario\nversion: 1\nname: {name}\npushes: [{push}]\n"


@cache
def _run(path: Path, force: float | None = None) -> dict:
    """metrics.json of a 20 s run from rest, on flat ground or under +-force shoves (cached)."""
    from fsmtool.load.yamlsafe import parse_yaml
    from fsmtool.sim.trial import simulate

    scenario = None
    if force is not None:
        scenario = build_scenario(parse_yaml(_pushes(force), "inline")[0])
    return simulate(load_machine(path), duration=LENGTH, scenario=scenario).metrics


def _renders() -> bool:
    """Whether an offscreen renderer works here (probed in its own process, as the CLI would choose)."""
    probe = "from fsmtool.report.video import check_renderer, choose_gl; choose_gl(); check_renderer()"
    environ = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "MUJOCO_GL")}
    return subprocess.run([sys.executable, "-c", probe], capture_output=True, env=environ,
                          timeout=120).returncode == 0


# -- the machines ---------------------------------------------------------------------------------------
@pytest.mark.slow
def test_the_stand_stands_20_s_in_place():
    metrics = _run(STAND)
    assert metrics["model"] == "dm_walker"
    assert not metrics["fell"], metrics["fall_reason"]
    assert metrics["duration_s"] == LENGTH
    assert abs(metrics["distance_m"]) < 0.1
    assert metrics["steps"] == 0


@pytest.mark.slow
def test_the_stand_rides_out_50_n_torso_shoves():
    metrics = _run(STAND, 50.0)
    assert not metrics["fell"], metrics["fall_reason"]
    shoves = metrics["perturbations"]
    assert [p["force_n"] for p in shoves] == [50.0, -50.0] * 4 + [50.0]  # 2, 4, ... 18 s
    assert all(p["up_2s_later"] for p in shoves)
    assert abs(metrics["distance_m"]) < 0.1


@pytest.mark.slow
def test_the_walk_walks_20_s_forward():
    metrics = _run(WALK)
    assert metrics["model"] == "dm_walker"
    assert metrics["timestep_s"] == 0.001  # the machine's physics override, not the model's 2.5 ms
    assert not metrics["fell"], metrics["fall_reason"]
    assert metrics["distance_m"] > 12.0  # measured 21.8 m (1.09 m/s): a floor well below, forward
    assert metrics["mean_speed_mps"] > 0.5
    assert metrics["steps"] > 30  # measured 50: a real gait, not a shuffle or a glide
    assert metrics["flight_fraction"] < 0.15  # a walk (measured 0.07): a foot down nearly always


@pytest.mark.slow
def test_the_walk_rides_out_100_n_torso_shoves():
    metrics = _run(WALK, 100.0)
    assert not metrics["fell"], metrics["fall_reason"]
    assert len(metrics["perturbations"]) == 9
    assert all(p["up_2s_later"] for p in metrics["perturbations"])
    assert metrics["distance_m"] > 8.0


# -- the tool on this model -----------------------------------------------------------------------------
@pytest.mark.slow
def test_validate_passes_both_machines_with_feasibility(tmp_path):
    proc = _cli(tmp_path, "validate", str(STAND), str(WALK), "--format", "json")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    report = json.loads(proc.stdout)
    assert report["valid"] and report["errors"] == 0
    assert [f["valid"] for f in report["files"]] == [True, True]


@pytest.mark.slow
def test_simulate_with_a_scenario_writes_the_report(tmp_path):
    (tmp_path / "shoves.yaml").write_text(_pushes(60.0, "dm-shoves"))
    proc = _cli(tmp_path, "simulate", str(WALK), "--scenario", "shoves.yaml", "--duration", "4.5",
                "--out", "out", "--json")
    assert proc.returncode == 0, proc.stderr
    out = tmp_path / "out"
    assert REPORT <= {p.name for p in out.iterdir()}
    for name in REPORT - {"metrics.json"}:
        assert (out / name).stat().st_size > 1000, name
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics == json.loads(proc.stdout)
    assert metrics["model"] == "dm_walker" and metrics["scenario"] == "dm-shoves"
    assert [p["force_n"] for p in metrics["perturbations"]] == [60.0, -60.0]
    assert not metrics["fell"] and metrics["distance_m"] > 2.0
    html = (out / "report.html").read_text()
    assert "dm-shoves" in html and "push 60 N forward" in html


@pytest.mark.slow
def test_simulate_writes_a_video_of_the_walker(tmp_path):
    if not _renders():
        pytest.skip("no offscreen renderer works here")
    import imageio.v3 as iio
    import numpy as np

    proc = _cli(tmp_path, "simulate", str(WALK), "--duration", "1", "--video", "--out", "out")
    assert proc.returncode == 0, proc.stderr
    frames = np.stack(list(iio.imiter(tmp_path / "out" / "report.mp4")))
    assert frames.shape == (30, 360, 480, 3)  # 30 frames a second
    assert frames[15].std() > 10  # a picture, not a blank frame
    assert (tmp_path / "out" / "report.gif").stat().st_size > 1000


@pytest.mark.slow
def test_optimize_with_a_tiny_budget_writes_a_best_machine_that_validates(tmp_path):
    proc = _cli(tmp_path, "optimize", str(WALK), "--out", "opt", "--method", "cma", "--generations", "1",
                "--population", "2", "--duration", "2")
    assert proc.returncode == 0, proc.stderr
    best = tmp_path / "opt" / "best.yaml"
    result = json.loads((tmp_path / "opt" / "result.json").read_text())
    assert result["generations"] == 1 and result["evaluations"] == 3  # the baseline and 2 candidates
    check = _cli(tmp_path, "validate", str(best))
    assert check.returncode == 0, check.stdout + check.stderr
    machine, shipped = load_file(best), load_machine(WALK)
    binding = ("package", "mjcf", "root", "legs", "name")
    assert [getattr(machine.model, k) for k in binding] == [getattr(shipped.model, k) for k in binding]
    assert machine.physics == shipped.physics  # the 1 ms step is kept: gains found at it only hold at it
    assert machine.states == shipped.states  # only the default gains are searched
