"""A run owns its output folder (issue 9, defects 2, 9 and 10): what is in it is all of one run, a folder
holding anything else is refused, never wiped, and a folder that cannot be written is found first."""

from __future__ import annotations

import errno
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from fsmtool.cli.main import main
from fsmtool.cli.outputs import MANIFEST, default_out

ROOT = Path(__file__).resolve().parents[1]
STAND = str(ROOT / "machines" / "stand.yaml")
SHORT = ["--duration", "0.2"]


def simulate(out: Path, *extra: str) -> int:
    return main(["simulate", STAND, *SHORT, "--out", str(out), *extra])


def names(folder: Path) -> set[str]:
    return {p.name for p in folder.iterdir()}


def hidden_siblings(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.parent.iterdir() if p.name.startswith(f".{folder.name}."))


@pytest.mark.physics
def test_a_run_without_report_leaves_no_report_of_the_one_before(tmp_path):
    out = tmp_path / "run"
    assert simulate(out) == 0
    assert "report.html" in names(out)
    assert simulate(out, "--no-report") == 0
    assert names(out) == {"metrics.json", MANIFEST}
    assert json.loads((out / MANIFEST).read_text())["files"] == ["metrics.json"]
    assert hidden_siblings(out) == []


@pytest.mark.physics
def test_a_run_leaves_no_video_of_the_one_before(tmp_path):
    out = tmp_path / "run"
    out.mkdir()
    for name in ("report.mp4", "report.gif", "report.html", "metrics.json", ".metrics.tmp.json"):
        (out / name).write_text("a walk's run")  # what a video run (and a killed write) left
    assert simulate(out, "--no-report") == 0
    assert names(out) == {"metrics.json", MANIFEST}
    assert json.loads((out / "metrics.json").read_text())["machine"] == "stand"


@pytest.mark.parametrize("foreign", ["notes.txt", "subfolder"])
def test_a_folder_with_files_fsmtool_did_not_write_is_refused_untouched(tmp_path, capsys, foreign):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "metrics.json").write_text("{}")
    (out / foreign).mkdir() if foreign == "subfolder" else (out / foreign).write_text("keep me")
    before = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}
    assert simulate(out) == 2
    err = capsys.readouterr().err
    assert f"holds files fsmtool did not write ('{foreign}')" in err and "Traceback" not in err
    assert {p.name: p.stat().st_mtime_ns for p in out.iterdir()} == before
    assert hidden_siblings(out) == []


def test_the_current_folder_is_never_an_output_folder(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert simulate(Path(".")) == 2
    assert simulate(tmp_path.parent) == 2
    assert capsys.readouterr().err.count("holds the current folder") == 2


@pytest.mark.physics
def test_a_symlinked_folder_is_written_through(tmp_path):
    real = tmp_path / "real"
    real.mkdir()
    (tmp_path / "link").symlink_to(real)
    assert simulate(tmp_path / "link", "--no-report") == 0
    assert (tmp_path / "link").is_symlink() and names(real) == {"metrics.json", MANIFEST}


@pytest.mark.parametrize(("name", "folder"), [
    ("walk", "walk"),
    ("../../escaped", "escaped"),
    ("/tmp/x/victim", "tmp_x_victim"),
    ("..", "unnamed"),
    ("a/../../b", "a_____b"),
    ("x" * 300, "x" * 64),
])
def test_the_default_folder_is_one_safe_name_inside_runs(tmp_path, monkeypatch, name, folder):
    monkeypatch.chdir(tmp_path)
    assert default_out(name) == Path("runs") / folder
    assert default_out(name, "-optimize") == Path("runs") / f"{folder}-optimize"


def test_a_default_folder_that_is_a_link_out_of_runs_is_refused(tmp_path, monkeypatch):
    from fsmtool.errors import UsageError

    monkeypatch.chdir(tmp_path)
    (tmp_path / "runs").mkdir()
    (tmp_path / "elsewhere").mkdir()
    (tmp_path / "runs" / "walk").symlink_to(tmp_path / "elsewhere")
    with pytest.raises(UsageError, match="leads out of 'runs/'"):
        default_out("walk")


def _cli(*args: str, cwd: Path) -> subprocess.Popen:
    env = dict(os.environ, PYTHONPATH=str(ROOT), MPLCONFIGDIR=str(cwd / ".mpl"))
    return subprocess.Popen([sys.executable, "-m", "fsmtool", *args], cwd=cwd, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


@pytest.mark.physics
def test_a_killed_run_leaves_the_folder_as_it_was(tmp_path):
    out = tmp_path / "run"
    assert simulate(out, "--no-report") == 0
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    proc = _cli("simulate", STAND, "--duration", "3000", "--out", str(out), cwd=tmp_path)
    deadline = time.monotonic() + 60
    while not hidden_siblings(out) and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)  # until the run is building its folder
    assert hidden_siblings(out), proc.communicate()
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before  # no .tmp, no half of a run
    # the next run into the folder clears what the killed one left beside it
    assert simulate(out, "--no-report") == 0
    assert hidden_siblings(out) == []


def _no_simulation(monkeypatch):
    import fsmtool.sim.trial

    def refuse(*args, **kwargs):
        raise AssertionError("simulated although the folder cannot be written")

    monkeypatch.setattr(fsmtool.sim.trial, "simulate", refuse)


def _read_only_below(tmp_path, monkeypatch) -> None:
    """Folders below ``tmp_path`` cannot be created, as on a read-only mount (EROFS)."""
    real_mkdir = os.mkdir

    def read_only(path, *args, **kwargs):
        if str(path).startswith(str(tmp_path)):
            raise OSError(errno.EROFS, os.strerror(errno.EROFS), str(path))
        return real_mkdir(path, *args, **kwargs)

    monkeypatch.setattr(os, "mkdir", read_only)


def test_an_unwritable_place_is_found_before_simulating(tmp_path, monkeypatch, capsys):
    _no_simulation(monkeypatch)
    _read_only_below(tmp_path, monkeypatch)
    assert simulate(tmp_path / "run") == 2
    err = capsys.readouterr().err
    assert f"cannot create output folder '{tmp_path / 'run'}': Read-only file system" in err
    assert "Traceback" not in err and len(err.splitlines()) == 1


@pytest.mark.physics
def test_a_full_disk_is_one_clear_error_and_leaves_nothing(tmp_path, monkeypatch, capsys):
    import fsmtool.report.files

    def full(path, data):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(path))

    monkeypatch.setattr(fsmtool.report.files, "write_atomic", full)
    out = tmp_path / "run"
    assert simulate(out, "--no-report") == 1
    err = capsys.readouterr().err
    assert err.strip() == (f"fsmtool simulate: error: cannot write output folder '{out}': "
                           "No space left on device")
    assert list(tmp_path.iterdir()) == []


def _unshare_works() -> bool:
    if not shutil.which("unshare"):
        return False
    return subprocess.run(["unshare", "-rm", "true"], capture_output=True).returncode == 0


MOUNTED = """mount -t tmpfs -o {options} tmpfs "$1" && shift && exec "$@" """


@pytest.mark.physics
@pytest.mark.skipif(not _unshare_works(), reason="needs unprivileged user and mount namespaces")
@pytest.mark.parametrize(("options", "args", "code", "message"), [
    ("size=4k", ["--no-report"], 1, "No space left on device"),  # one page: the manifest does not fit
    ("ro", ["--no-report"], 2, "Read-only file system"),
])
def test_a_real_full_or_read_only_file_system(tmp_path, options, args, code, message):
    """As a user meets them: a tmpfs of 64 KiB, a read-only mount (in a private mount namespace)."""
    disk = tmp_path / "disk"
    disk.mkdir()
    env = dict(os.environ, PYTHONPATH=str(ROOT), MPLCONFIGDIR=str(tmp_path / "mpl"))
    proc = subprocess.run(["unshare", "-rm", "sh", "-c", MOUNTED.format(options=options), "sh", str(disk),
                           sys.executable, "-m", "fsmtool", "simulate", STAND, *SHORT, *args, "--out",
                           str(disk / "run")], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert proc.returncode == code, proc.stderr
    assert message in proc.stderr and "Traceback" not in proc.stderr
    assert len(proc.stderr.splitlines()) == 1, proc.stderr


def optimize(out: Path, generations: int, *extra: str) -> int:
    return main(["optimize", STAND, "--population", "2", "--duration", "0.2", "--generations",
                 str(generations), "--out", str(out), *extra])


@pytest.mark.physics
def test_a_search_folder_holds_one_search_and_a_resume_keeps_its_checkpoint(tmp_path):
    out = tmp_path / "opt"
    searched = {"checkpoint.json", "best.yaml", "result.json", "history.csv", "progress.png", "report.html",
                MANIFEST}
    assert optimize(out, 1) == 0
    assert names(out) == searched
    assert json.loads((out / MANIFEST).read_text())["complete"] is True
    for name in (".checkpoint.tmp.json", ".best.tmp.yaml"):
        (out / name).write_text("left by a killed write")
    assert optimize(out, 2, "--resume") == 0
    assert names(out) == searched
    assert json.loads((out / "result.json").read_text())["generations"] == 2


def test_a_search_is_not_started_in_another_verbs_folder(tmp_path, capsys):
    out = tmp_path / "run"
    out.mkdir()
    (out / "metrics.json").write_text("{}")
    assert optimize(out, 1) == 2
    assert "holds files fsmtool did not write ('metrics.json')" in capsys.readouterr().err
    assert names(out) == {"metrics.json"}


@pytest.mark.physics
def test_a_killed_search_leaves_its_checkpoint_marked_incomplete(tmp_path):
    from fsmtool.optimize.record import read_search_checkpoint as read_checkpoint

    out = tmp_path / "opt"
    proc = _cli("optimize", STAND, "--population", "2", "--duration", "0.2", "--generations", "1000",
                "--out", str(out), cwd=tmp_path)
    deadline = time.monotonic() + 60

    def generations() -> int:
        try:
            return read_checkpoint(out / "checkpoint.json")["state"]["generation"]
        except Exception:  # noqa: BLE001 - not written yet
            return 0

    while generations() < 1 and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert generations() >= 1, proc.communicate()
    assert json.loads((out / MANIFEST).read_text())["complete"] is False
    assert not (out / "result.json").exists()


def test_a_search_in_an_unwritable_place_is_refused_before_simulating(tmp_path, monkeypatch, capsys):
    import importlib

    def refuse(*args, **kwargs):
        raise AssertionError("simulated although the folder cannot be written")

    monkeypatch.setattr(importlib.import_module("fsmtool.optimize.backend"), "run_batch_task", refuse)
    _read_only_below(tmp_path, monkeypatch)
    assert optimize(tmp_path / "opt", 1) == 2
    err = capsys.readouterr().err
    assert "Read-only file system" in err and "Traceback" not in err and len(err.splitlines()) == 1


@pytest.mark.physics
def test_a_full_disk_during_a_search_is_one_clear_error(tmp_path, monkeypatch, capsys):
    import fsmtool.report.files

    real = fsmtool.report.files.write_atomic

    def full(path, data):
        if Path(path).name == "checkpoint.json":
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(path))
        return real(path, data)

    monkeypatch.setattr(fsmtool.report.files, "write_atomic", full)
    out = tmp_path / "opt"
    assert optimize(out, 1) == 1
    err = capsys.readouterr().err
    assert f"fsmtool optimize: error: cannot write output folder '{out}': No space left on device" in err
    assert "Traceback" not in err
