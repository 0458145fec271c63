"""Gait analysis of the shipped gaits (slow: 20-30 s of physics each): the walk's cycle figure and its
comparison with human walking, a composite's per-segment cycles, and compare of walk and simbicon_walk."""

from __future__ import annotations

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
pytestmark = [pytest.mark.slow, pytest.mark.physics]


def _simulate(cwd: Path, machine: str, out: str, *extra: str) -> Path:
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "MUJOCO_GL")}
    proc = subprocess.run([sys.executable, "-m", "fsmtool", "simulate", str(ROOT / "machines" / machine),
                           "--out", out, *extra], capture_output=True, text=True, cwd=cwd, env=env,
                          timeout=600)
    assert proc.returncode == 0, proc.stderr
    return cwd / out


def _svg_size(path: Path) -> tuple[int, int]:
    import xml.etree.ElementTree as ET

    root = ET.parse(path).getroot()
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    return int(root.get("width")), int(root.get("height"))


@pytest.fixture(scope="module")
def walk30(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("walk30")
    return _simulate(tmp, "walk.yaml", "walk", "--duration", "30")


def test_the_walks_30_s_cycles_are_one_clear_cycle_against_the_human_bands(walk30):
    gait = json.loads((walk30 / "metrics.json").read_text())["gait"]
    # a steady gait: ~40 cycles a leg laid over each other, so the mean is one clear cycle
    assert min(gait["cycles"].values()) >= 35
    assert gait["variability_cv"]["stride_time"] < 0.02 and gait["variability_cv"]["stride_length"] < 0.1
    assert gait["asymmetry"]["step_time"] < 0.05
    assert 0.8 < gait["stride_length_m"]["mean"] < 1.05  # 1.26 m/s at 0.71 s a stride
    assert 40 < gait["toe_off_percent"]["left"] < 65
    for variable in ("thigh", "knee", "ankle"):
        sim = gait["human"][variable]
        assert -1 <= sim["r"] <= 1 and sim["rms_deg"] > 0 and 0 <= sim["score"] <= 1
    assert gait["human"]["thigh"]["r"] > 0.8 and gait["human"]["knee"]["r"] > 0.6  # the human pattern
    assert 0 < gait["naturalness"] < 1
    assert gait["reference"]["key"] == "pinzone2014" and 10 < gait["gait_profile_score_deg"] < 30
    width, height = _svg_size(walk30 / "cycles.svg")
    assert width == 1100 and 700 < height < 1000
    assert (walk30 / "joints-last.svg").stat().st_size > 20_000  # a 30 s run: the zoom too
    page = (walk30 / "report.html").read_text()
    assert "<h2>Gait cycles</h2>" in page and 'src="cycles.svg"' in page and 'src="joints-last.svg"' in page
    assert re.search(r"naturalness</th><td[^>]*><b>0\.\d\d</b>", page)
    listed = json.loads((walk30 / "fsmtool-run.json").read_text())["files"]
    assert {"cycles.svg", "joints-last.svg"} <= set(listed)


def test_the_recording_read_back_gives_the_same_gait(walk30):
    """compare reads timeseries.npz back: the same cycles and figures as the live run's metrics.json."""
    from fsmtool.analysis.folder import read_run
    from fsmtool.analysis.gait import analyse
    from fsmtool.analysis.series import gait_series

    run = read_run(walk30)
    again = analyse(gait_series(run.arrays, run.arrays), composite=False).to_metrics()
    live = json.loads(json.dumps(run.metrics["gait"]))
    # the gait-lab figures (events, kinetics, ...) need the raw state, which timeseries.npz does not keep
    assert again == {k: live[k] for k in again} and again["human"] and again["reference"]


def test_a_composite_is_cut_per_segment(tmp_path):
    from fsmtool.analysis.gait import analyse
    from fsmtool.analysis.series import run_series
    from fsmtool.sim.trial import simulate

    run = simulate(load_file(ROOT / "machines" / "walk_run.yaml"), record=True)
    gait = analyse(run_series(run), composite=True).to_metrics()
    by_machine = {s["machine"]: s for s in gait["segments"]}
    assert by_machine["stand"]["cycles"] == {"left": 0, "right": 0}
    assert by_machine["stand"]["naturalness"] is None
    assert min(by_machine["walk"]["cycles"].values()) >= 5 and min(by_machine["run"]["cycles"].values()) >= 5
    assert by_machine["run"]["stride_length_m"]["mean"] > by_machine["walk"]["stride_length_m"]["mean"]
    assert gait["cycles"]["left"] == sum(s["cycles"]["left"] for s in gait["segments"])
    from fsmtool.report.cycles import write_gait

    _, written = write_gait(run, tmp_path)
    assert sorted(p.name for p in written) == ["cycles-2.svg", "cycles-3.svg", "joints-last.svg"]


def test_compare_walk_against_simbicon_shows_faster_longer_strides_and_more_effort(walk30, tmp_path):
    simbicon = _simulate(tmp_path, "simbicon_walk.yaml", "simbicon", "--duration", "30")
    proc = subprocess.run([sys.executable, "-m", "fsmtool", "compare", str(walk30), str(simbicon), "--out",
                           "cmp"], capture_output=True, text=True, cwd=tmp_path, timeout=300)
    assert proc.returncode == 0, proc.stderr
    page = (tmp_path / "cmp" / "compare.html").read_text()
    figures = {r["machine"]: r for r in json.loads((tmp_path / "cmp" / "compare.json").read_text())["runs"]}
    walk, ref = figures["walk"], figures["simbicon_walk"]
    assert walk["mean_speed_mps"] > ref["mean_speed_mps"] and walk["stride_length_m"] > ref["stride_length_m"]
    assert "Fastest (mean speed): <b>walk</b>" in page
    assert "Longest strides (stride length): <b>walk</b>" in page
    for key, label in (("effort_per_m", "effort per metre"), ("effort_per_s", "effort per second")):
        more = max(figures, key=lambda m: figures[m][key])
        assert f"Most effort ({label}): <b>{more}</b>" in page
    cells = re.findall(r"<td[^>]*>", re.search(r"<tr><th>mean speed.*?</tr>", page).group(0))
    assert 'class="best"' in cells[0]  # the walk's column, first, is marked
    for name in ("compare-cycles.svg", "compare-time.svg"):
        assert f'src="{name}"' in page and (tmp_path / "cmp" / name).stat().st_size > 20_000
    assert np.isfinite([walk["naturalness"], ref["naturalness"]]).all()
