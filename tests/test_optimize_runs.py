"""Search files run end to end (issue 12): every output, exact resume, kill -9 and resume, Ray = local.

Budgets are tiny (runs of a fraction of a second); the searches that must hold are measured outside the
test suite (docs/optimize.md, "Measured").
"""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from fsmtool.cli.main import main
from fsmtool.load import load_file

ROOT = Path(__file__).resolve().parents[1]
OUTPUTS = {"checkpoint.json", "best.yaml", "history.csv", "progress.png", "result.json", "report.html",
           "fsmtool-run.json"}
pytestmark = pytest.mark.physics


def tiny(folder: Path, method: str = "local", generations: int = 2, population: int = 3) -> Path:
    """A small search over targets, a duration, balance and gains, with a pushed training run."""
    (folder / "shove.yaml").write_text("kind: scenario\nversion: 1\nname: shove\npushes:\n"
                                       "  - {at: 0.2, force: 150, duration: 0.1}\n")
    (folder / "later.yaml").write_text("kind: scenario\nversion: 1\nname: later\npushes:\n"
                                       "  - {at: 0.3, force: -150, duration: 0.1}\n")
    path = folder / "search.yaml"
    path.write_text(f"""version: 1
kind: search
name: tiny
machine: {ROOT / 'machines' / 'walk.yaml'}
method: {method}
generations: {generations}
population: {population}
duration: 0.6
holdout_every: 1
parameters:
  - {{path: gains.knee.*, range: 2}}
  - {{path: states.lift.targets.swing_hip, spread: 0.1}}
  - {{path: states.lift.duration, low: 0.2, high: 0.4}}
  - {{path: states.reach.balance.cd, spread: 0.5}}
objective:
  fall: 1000
  speed: {{weight: 200, target: 1.0}}
  effort: 1
scenarios:
  training: [flat, shove.yaml]
  heldout: [later.yaml]
""")
    return path


def optimize(search: Path, out: Path, *extra: str) -> int:
    return main(["optimize", str(search), "--out", str(out), *extra])


def test_a_search_file_writes_every_output(tmp_path, capsys):
    out = tmp_path / "o"
    assert optimize(tiny(tmp_path), out) == 0
    assert {p.name for p in out.iterdir()} == OUTPUTS
    result = json.loads((out / "result.json").read_text())
    assert result["evaluations"] == 1 + 2 * 3 and result["best_machine"] == "walk-optimized"
    for which in ("training", "heldout"):
        assert set(result["best"][which]["terms"]) == {"fall", "speed", "effort"}
        assert result["best"][which]["cost"] == pytest.approx(result["best"][which]["cost"])
    assert [s["label"] for s in result["scenarios"]["training"]] == ["flat", "shove.yaml"]
    assert result["best"]["training"]["cost"] <= result["baseline"]["training"]["cost"]
    rows = list(csv.DictReader((out / "history.csv").open()))
    assert [int(r["evaluation"]) for r in rows] == list(range(1, 8))
    assert set(rows[0]) >= {"cost", "fall", "speed", "effort", "gains.knee.kp", "states.lift.duration"}
    assert float(rows[0]["states.lift.duration"]) == 0.3  # the baseline is the machine itself
    best = load_file(out / "best.yaml")
    assert best.name == "walk-optimized" and "Found by fsmtool optimize (search 'tiny'" in best.description
    for change in result["changes"]:
        if change["parameter"] == "states.lift.duration":
            assert best.state("lift").duration == change["after"]
    assert "# [s] sets the rhythm" in (out / "best.yaml").read_text()  # comments kept
    assert (out / "progress.png").read_bytes()[:4] == b"\x89PNG"
    assert "Changed parameters" in (out / "report.html").read_text()
    assert json.loads((out / "fsmtool-run.json").read_text())["complete"] is True
    assert "Traceback" not in capsys.readouterr().err


@pytest.mark.parametrize("method", ["local", "cma"])
def test_a_resumed_search_file_repeats_an_uninterrupted_one_byte_for_byte(tmp_path, method):
    search = tiny(tmp_path, method)
    straight, resumed = tmp_path / "straight", tmp_path / "resumed"
    assert optimize(search, straight) == 0
    assert optimize(search, resumed, "--generations", "1") == 0
    assert optimize(search, resumed, "--resume") == 0
    for name in ("checkpoint.json", "history.csv", "best.yaml", "result.json"):
        assert (resumed / name).read_bytes() == (straight / name).read_bytes(), name


def test_a_resume_of_another_search_is_refused_naming_each_difference(tmp_path, capsys):
    search = tiny(tmp_path)
    out = tmp_path / "o"
    assert optimize(search, out, "--generations", "1") == 0
    before = (out / "checkpoint.json").read_bytes()
    assert optimize(search, out, "--resume", "--seed", "3", "--population", "4") == 2
    err = capsys.readouterr().err
    assert "--population 3 (this run: 4)" in err and "--seed 0 (this run: 3)" in err
    (tmp_path / "shove.yaml").write_text((tmp_path / "shove.yaml").read_text().replace("150", "151"))
    assert optimize(search, out, "--resume") == 2
    changed = f"file '{tmp_path / 'shove.yaml'}' as it was then (it has changed since)"
    assert changed in capsys.readouterr().err
    assert (out / "checkpoint.json").read_bytes() == before
    assert optimize(search, out) == 2  # a new search over the checkpoint would lose it
    assert "pass --resume" in capsys.readouterr().err


def test_machine_file_flags_are_refused_with_a_search_file(tmp_path, capsys):
    assert optimize(tiny(tmp_path), tmp_path / "o", "--gain-range", "3") == 2
    assert "--gain-range is for a machine file" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_a_machine_file_search_from_a_falling_start_asks_for_a_speed(tmp_path, capsys):
    halved = ROOT / "machines" / "searches" / "walk_halved.yaml"
    args = ["optimize", str(halved), "--generations", "1", "--population", "2", "--duration", "3",
            "--out", str(tmp_path / "o")]
    assert main(args) == 2
    assert "give --min-speed MPS" in capsys.readouterr().err
    assert main([*args, "--min-speed", "0.8"]) == 0
    assert load_file(tmp_path / "o" / "best.yaml").name == "walk_halved-optimized"


def _cli(*args: str, cwd: Path) -> subprocess.Popen:
    env = dict(os.environ, PYTHONPATH=str(ROOT), MPLCONFIGDIR=str(cwd / "mpl"))
    return subprocess.Popen([sys.executable, "-m", "fsmtool", *args], cwd=cwd, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)


QUICK = ["--method", "cma", "--generations", "6", "--population", "2", "--duration", "0.3"]


@pytest.mark.parametrize("quick", [False, True], ids=["search-file", "quick-run"])
def test_a_search_killed_halfway_and_resumed_ends_as_an_uninterrupted_one(tmp_path, quick):
    """kill -9 and --resume: no evaluation lost or repeated, the same best; a quick run of a machine file
    and flags (the same engine) as a search file."""
    if quick:
        search, extra = ROOT / "machines" / "stand.yaml", QUICK
    else:
        search, extra = tiny(tmp_path, "cma", generations=6, population=2), []
    straight, killed = tmp_path / "straight", tmp_path / "killed"
    assert optimize(search, straight, *extra) == 0
    proc = _cli("optimize", str(search), "--out", str(killed), *extra, cwd=tmp_path)
    deadline = time.monotonic() + 120

    def generation() -> int:
        try:
            return json.loads((killed / "checkpoint.json").read_text())["state"]["generation"]
        except (OSError, ValueError, KeyError):
            return 0

    while generation() < 3 and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    proc.send_signal(signal.SIGKILL)
    proc.communicate()
    stopped = generation()
    assert 1 <= stopped < 6, "the search was not killed halfway"
    assert optimize(search, killed, "--resume", *extra) == 0
    done, whole = (json.loads((d / "checkpoint.json").read_text()) for d in (killed, straight))
    assert done["state"]["evaluations"] == 1 + 6 * 2 == len(done["records"])
    assert [r["evaluation"] for r in done["records"]] == list(range(1, 14))  # none lost, none repeated
    assert done == whole
    for name in ("best.yaml", "history.csv", "result.json"):
        assert (killed / name).read_bytes() == (straight / name).read_bytes(), name


def test_a_quick_run_writes_what_a_search_file_does(tmp_path, capsys):
    """A machine file and flags: the same outputs, the changed gains before and after in result.json and
    report.html, every evaluation in history.csv."""
    out = tmp_path / "o"
    stand = ROOT / "machines" / "stand.yaml"
    assert main(["optimize", str(stand), "--population", "3", "--generations", "2", "--duration", "0.3",
                 "--out", str(out)]) == 0
    assert {p.name for p in out.iterdir()} == OUTPUTS
    result = json.loads((out / "result.json").read_text())
    assert result["evaluations"] == 7 and result["flags"] == {"gain_range": 4.0, "min_speed": None,
                                                             "scenario": None}
    assert [t["name"] for t in result["terms"]] == ["effort", "fall", "distance"]  # a stand stays put
    rows = list(csv.DictReader((out / "history.csv").open()))
    assert [int(r["evaluation"]) for r in rows] == list(range(1, 8))
    assert float(rows[0]["gains.torso.kp"]) == 1000.0  # the baseline is the machine itself
    report = (out / "report.html").read_text()
    for change in result["changes"]:
        assert change["parameter"].startswith("gains.") and change["parameter"] in report
    best = load_file(out / "best.yaml")
    assert best.name == "stand-optimized" and "Found by fsmtool optimize (local, 7 evaluations of 0.3 s" in \
        best.description
    assert (out / "progress.png").read_bytes()[:4] == b"\x89PNG"
    assert "Traceback" not in capsys.readouterr().err


@pytest.mark.slow
def test_ray_gives_the_same_search_as_the_local_backend(tmp_path):
    pytest.importorskip("ray", reason="Ray is the optional extra fsmtool[ray]")
    from fsmtool.optimize.backend import LocalBackend, RayBackend
    from fsmtool.optimize.engine import SearchRun

    search = load_file(tiny(tmp_path, "cma", generations=2, population=3))
    ray = RayBackend(num_cpus=2)  # a local Ray of 2 CPUs, started here
    try:
        runs = []
        for backend in (LocalBackend(), ray):
            run = SearchRun(search, backend)
            state = run.start()
            for _, after in run.generations(state):
                state = after
            runs.append((state.records, state.search.best_x, state.heldout))
    finally:
        ray.close()
    assert runs[0] == runs[1]
