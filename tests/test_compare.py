"""fsmtool compare: run folders read back bounded and checked, the page marks the faster, longer-striding
and harder-working run, and whatever is not a simulate run folder is refused in one line."""

from __future__ import annotations

import io
import json
import os
import re
import subprocess
import sys
import zipfile
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from gait_synthetic import recording

from fsmtool.analysis.folder import read_run
from fsmtool.body.channels import channel_labels
from fsmtool.cli.outputs import MANIFEST, manifest
from fsmtool.errors import UsageError
from fsmtool.report.compare import COMPARE_FILES, entries, run_figures, table, write_compare
from fsmtool.report.files import write_json
from fsmtool.report.timeseries import write_timeseries
from fsmtool.spec.limits import MAX_NPZ_MEMBERS

ROOT = Path(__file__).resolve().parent.parent


def _folder(path: Path, name: str, speed: float, effort: float, duration: float = 8.0) -> Path:
    """A run folder as `fsmtool simulate --out` leaves it, of a synthetic walk at ``speed``."""
    ts, tables = recording(duration=duration, speed=speed)
    path.mkdir(parents=True)
    write_timeseries(path / "timeseries.npz", {**ts, **tables}, ["walk"], channel_labels())
    write_json(path / "metrics.json", {
        "machine": name, "kind": "machine", "model": "biped2d", "fell": False, "duration_s": duration,
        "simulated_s": duration, "distance_m": speed * duration, "mean_speed_mps": speed,
        "sum_abs_joint_velocity": effort})
    write_json(path / MANIFEST, manifest("simulate", name, ["metrics.json", "timeseries.npz"]))
    return path


@pytest.fixture
def two(tmp_path):
    # fast: 1.2 m/s, 100 rad over 9.6 m; slow: 0.8 m/s, 200 rad over 6.4 m (more effort either way)
    return (_folder(tmp_path / "fast", "quick", 1.2, 100.0), _folder(tmp_path / "slow", "plod", 0.8, 200.0))


def _row(page: str, label: str) -> str:
    match = re.search(rf"<tr><th>{re.escape(label)}.*?</tr>", page)
    assert match, label
    return match.group(0)


def test_the_page_marks_faster_longer_strides_and_more_effort(two, tmp_path):
    out = tmp_path / "cmp"
    out.mkdir()
    items = entries([read_run(p) for p in two])
    written = write_compare(items, out)
    assert sorted(p.name for p in written) == sorted(COMPARE_FILES)
    page = (out / "compare.html").read_text()
    cells = lambda row: re.findall(r"<td[^>]*>.*?</td>", row)  # noqa: E731
    speed, stride = cells(_row(page, "mean speed")), cells(_row(page, "stride length"))
    assert 'class="best"' in speed[0] and 'class="best"' not in speed[1]
    assert 'class="best"' in stride[0] and 'class="best"' not in stride[1]
    for label in ("effort per metre", "effort per second"):
        effort = cells(_row(page, label))
        assert 'class="most"' in effort[1] and 'class="most"' not in effort[0]
    assert "Fastest (mean speed): <b>quick</b>" in page
    assert "Longest strides (stride length): <b>quick</b>" in page
    assert "Most effort (effort per metre): <b>plod</b>" in page
    record = json.loads((out / "compare.json").read_text())["runs"]
    assert record[0]["stride_length_m"] == pytest.approx(1.2, rel=0.02)
    assert record[1]["stride_length_m"] == pytest.approx(0.8, rel=0.02)
    assert record[1]["effort_per_m"] == pytest.approx(200.0 / 6.4)
    # self-contained: every image is a file beside the page, nothing refers outside the folder
    for src in re.findall(r'(?:src|href)="([^"]+)"', page):
        assert "/" not in src and (out / src).is_file(), src


def test_one_machine_twice_is_told_apart_by_folder(tmp_path):
    a = _folder(tmp_path / "before", "walk", 1.0, 100.0)
    b = _folder(tmp_path / "best", "walk", 1.1, 90.0)
    assert [e.label for e in entries([read_run(a), read_run(b)])] == ["walk (before)", "walk (best)"]


def _refusal(path: Path) -> str:
    with pytest.raises(UsageError) as info:
        read_run(path)
    return str(info.value)


def test_what_is_not_a_simulate_run_folder_is_refused(two, tmp_path):
    good, _ = two
    assert "is not a folder" in _refusal(tmp_path / "nothing")
    (tmp_path / "file").write_text("x")
    assert "is not a folder" in _refusal(tmp_path / "file")
    (tmp_path / "plain").mkdir()
    assert "not an fsmtool run folder" in _refusal(tmp_path / "plain")
    opt = tmp_path / "opt"
    opt.mkdir()
    write_json(opt / MANIFEST, manifest("optimize", "walk", []))
    assert "best.yaml" in _refusal(opt)
    (good / "timeseries.npz").unlink()
    assert "--no-report" in _refusal(good)
    os.symlink("timeseries.npz", good / "timeseries.npz")  # a loop is not a --no-report run
    assert "is a symlink loop, not a file" in _refusal(good)
    (good / MANIFEST).unlink()
    os.symlink("nowhere", good / MANIFEST)
    assert "is a broken symlink" in _refusal(good)


def _npz_with(path: Path, arrays: dict, raw: dict | None = None) -> None:
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as archive:
        for key, value in arrays.items():
            member = io.BytesIO()
            np.lib.format.write_array(member, np.asarray(value), allow_pickle=True)
            archive.writestr(f"{key}.npy", member.getvalue())
        for key, data in (raw or {}).items():
            archive.writestr(f"{key}.npy", data)
    path.write_bytes(buffer.getvalue())


def test_a_hostile_or_broken_timeseries_is_refused_before_it_is_loaded(two):
    good, _ = two
    npz = good / "timeseries.npz"
    with np.load(npz) as data:
        arrays = {k: data[k] for k in data.files}
    _npz_with(npz, {**arrays, "time": np.array([object()] * 3, dtype=object)})
    assert "Python objects" in _refusal(good)
    # a header claiming 8 TB: refused from the header, never allocated
    header = io.BytesIO()
    np.lib.format.write_array_header_1_0(header, {"descr": "<f8", "fortran_order": False,
                                                  "shape": (10 ** 12,)})
    _npz_with(npz, {k: v for k, v in arrays.items() if k != "time"},
              {"time": b"\x93NUMPY\x01\x00" + header.getvalue()[8:] + b"\0" * 64})
    assert "unpack to more than" in _refusal(good)
    _npz_with(npz, {k: v for k, v in arrays.items() if k != "phase_hip_world"})
    assert "older fsmtool" in _refusal(good)
    _npz_with(npz, {**arrays, "phase": arrays["phase"] + 5})
    assert "indices outside" in _refusal(good)
    _npz_with(npz, {**arrays, "angle": arrays["angle"][:, :3]})
    assert "not that of a recording" in _refusal(good)
    npz.write_bytes(b"PK not a zip")
    assert "not a readable timeseries.npz" in _refusal(good)
    (good / "metrics.json").write_text("{not json")
    assert "is not JSON" in _refusal(good)


@pytest.mark.parametrize(("edit", "words"), [
    ({"fell": "no"}, "'fell' must be true or false, got 'no'"),
    ({"simulated_s": "10"}, "'simulated_s' must be a number from 0 to 3600, got '10'"),
    ({"simulated_s": None}, "lacks 'simulated_s'"),
    ({"machine": "walk\ud800"}, "'machine' must be a plain name"),
    ({"machine": ["walk"]}, "'machine' must be a plain name (1-64 letters, digits, '_', '.' or '-'), got a "
                            "list"),
    ({"sum_abs_joint_velocity": 1e308}, "'sum_abs_joint_velocity' must be a number from 0 to 1e+12"),
    ({"distance_m": -1e7}, "'distance_m' must be a number"),
    ({"mean_speed_mps": True}, "'mean_speed_mps' must be a number"),
    ({"kind": "search"}, "'kind' must be 'machine' or 'composite'"),
    ({"model": "m\x1b[2J"}, "'model' must be a line of at most 64 printable characters"),
])
def test_each_figure_of_metrics_json_is_checked(two, edit, words):
    good, _ = two
    metrics = json.loads((good / "metrics.json").read_text())
    metrics.update(edit)
    if None in edit.values():
        metrics = {k: v for k, v in metrics.items() if v is not None}
    (good / "metrics.json").write_text(json.dumps(metrics))
    assert words in _refusal(good)


@pytest.mark.parametrize(("text", "words"), [
    ('{"machine": "w", "steps": ' + "9" * 5000 + "}", "an integer of 5000 digits; at most 100 are read"),
    ('{"x": ' + "[" * 100_000 + "]" * 100_000 + "}", "nested deeper than the JSON reader goes"),
    ('{"distance_m": NaN}', "NaN is not a JSON number"),
])
def test_metrics_json_beyond_json_is_refused(two, text, words):
    good, _ = two
    (good / "metrics.json").write_text(text)
    assert words in _refusal(good)


def test_figures_that_overflow_together_are_unknown_not_inf(two):
    """Within the bounds, a ratio or a change against run 1 that overflows is shown as unknown ("-")."""
    items = entries([read_run(p) for p in two])
    tiny = {**items[0].metrics, "distance_m": 1e-310, "simulated_s": 1e-310, "sum_abs_joint_velocity": 1e12,
            "mean_speed_mps": 1e-310}
    figures = run_figures(tiny, {})
    assert figures["effort_per_m"] is None and figures["effort_per_s"] is None
    fast = {**items[1].metrics, "mean_speed_mps": 1e4}
    shown = table([replace(items[0], figures=figures), replace(items[1], figures=run_figures(fast, {}))])
    assert "10000.000</td>" in shown and "inf" not in shown and "nan" not in shown  # no change shown


@pytest.mark.parametrize(("key", "value", "words"), [
    ("time", lambda a: np.full_like(a, np.nan), "array 'time' must hold finite numbers"),
    ("angle", lambda a: np.full_like(a, np.inf), "array 'angle' must hold finite numbers"),
    ("com", lambda a: a + 1e7, "array 'com' must hold finite numbers within +-1e+06"),
    ("angle", lambda a: a.view("V8"), "array 'angle' must hold numbers, not |V8"),
    ("time", lambda a: a.astype(str), "array 'time' must hold numbers"),
    ("time", lambda a: a[::-1].copy(), "array 'time' must run forward"),
    ("contact", lambda a: a.astype(int) * 2, "array 'contact' must hold booleans"),
    ("segment_names", lambda a: np.array(["walk\nx.yaml:1:1: error: forged"]), "must hold plain names"),
    ("channels", lambda a: a.astype("V28"), "array 'channels' must hold plain names"),
])
def test_each_array_holds_what_a_recording_holds(two, key, value, words):
    good, _ = two
    npz = good / "timeseries.npz"
    with np.load(npz) as data:
        arrays = {k: data[k] for k in data.files}
    _npz_with(npz, {**arrays, key: value(arrays[key])})
    assert words in _refusal(good)


def test_more_members_than_a_run_writes_are_refused_from_the_directory_record(two):
    good, _ = two
    npz = good / "timeseries.npz"
    with np.load(npz) as data:
        arrays = {k: data[k] for k in data.files}
    _npz_with(npz, {**arrays, **{f"extra{i}": np.zeros(0) for i in range(MAX_NPZ_MEMBERS - len(arrays))}})
    read_run(good)  # as many as the bound: read
    _npz_with(npz, {**arrays, **{f"extra{i}": np.zeros(0) for i in range(MAX_NPZ_MEMBERS + 1 - len(arrays))}})
    assert f"it has {MAX_NPZ_MEMBERS + 1} members" in _refusal(good)
    with zipfile.ZipFile(npz, "w") as archive:  # 70 000 members: a zip64 end record carries the count
        for i in range(70_000):
            archive.writestr(str(i), b"")
    assert "it has 70000 members" in _refusal(good)


def test_a_damaged_or_foreign_zip_is_refused_in_one_line(two):
    """What the run-folder fuzz found: a damaged deflate stream (zlib.error) and a member compressed with
    bzip2 (zipfile's NotImplementedError for some methods) were tracebacks."""
    good, _ = two
    npz = good / "timeseries.npz"
    with np.load(npz) as data:
        arrays = {k: data[k] for k in data.files}
    with zipfile.ZipFile(npz, "w", zipfile.ZIP_BZIP2) as archive:
        for key, value in arrays.items():
            member = io.BytesIO()
            np.lib.format.write_array(member, value)
            archive.writestr(f"{key}.npy", member.getvalue())
    assert "compressed otherwise than numpy writes" in _refusal(good)
    np.savez_compressed(npz, **arrays)
    raw = bytearray(npz.read_bytes())
    for at in range(200, 2000, 7):  # inside the first members' deflate streams
        raw[at] ^= 0xFF
    npz.write_bytes(bytes(raw))
    assert "not a readable timeseries.npz" in _refusal(good)


def test_folder_names_with_control_characters_are_escaped_everywhere(tmp_path):
    """A folder's name labels a run where machines repeat: it reaches the summary, the page and the SVG
    legends escaped (an SVG with a raw ESC is not even XML)."""
    from fsmtool.cli.compare import summary

    folders = [_folder(tmp_path / "a\x1b]0;pwned\x07", "walk", 1.2, 100.0),
               _folder(tmp_path / "b\nx.yaml:1:1: error: forged", "walk", 0.8, 200.0)]
    items = entries([read_run(p) for p in folders])
    out = tmp_path / "cmp"
    out.mkdir()
    control = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")
    for path in write_compare(items, out):
        assert not control.search(path.read_text(encoding="utf-8")), path.name
    text = summary(items, out)
    assert not control.search(text) and len(text.splitlines()) == 3
    assert "walk (a\\x1b]0;pwned\\x07)" in text


def test_a_fifo_is_not_read(two):
    good, _ = two
    (good / "metrics.json").unlink()
    os.mkfifo(good / "metrics.json")
    assert "FIFO" in _refusal(good)  # and the test does not hang


def _cli(cwd, *argv):
    return subprocess.run([sys.executable, "-m", "fsmtool", "compare", *argv], capture_output=True, text=True,
                          cwd=cwd, timeout=120)


def test_cli_writes_the_folder_and_refuses_in_one_line(two, tmp_path):
    a, b = two
    proc = _cli(tmp_path, str(a), str(b), "--out", "cmp")
    assert proc.returncode == 0, proc.stderr
    assert "quick" in proc.stdout and "compare.html" in proc.stdout
    listed = json.loads((tmp_path / "cmp" / MANIFEST).read_text())
    assert listed["verb"] == "compare" and sorted(listed["files"]) == sorted(COMPARE_FILES)
    again = _cli(tmp_path, str(a), str(b), "--out", "cmp")  # its own earlier output is replaced
    assert again.returncode == 0, again.stderr
    (tmp_path / "cmp" / "notes.txt").write_text("mine")
    foreign = _cli(tmp_path, str(a), str(b), "--out", "cmp")
    assert foreign.returncode == 2 and "did not write" in foreign.stderr
    for argv, words in (((str(a),), "2 to 8 run folders"), ((str(a), str(tmp_path)), "not an fsmtool run")):
        proc = _cli(tmp_path, *argv, "--out", "other")
        assert proc.returncode == 2 and words in proc.stderr, proc.stderr
        assert len(proc.stderr.strip().splitlines()) == 1 and "Traceback" not in proc.stderr


def test_compare_reads_a_3d_run_with_more_channels(tmp_path):
    """A 3D body records 15 channels and 12 leg torques: compare reads its sagittal joints all the same."""
    from gait_synthetic import recording

    from fsmtool.analysis.folder import read_run
    from fsmtool.body.channels import SPATIAL
    from fsmtool.cli.outputs import MANIFEST, manifest
    from fsmtool.report.compare import entries, write_compare
    from fsmtool.report.files import write_json
    from fsmtool.report.timeseries import write_timeseries

    folders = []
    for name, extra in (("planar", 0), ("spatial", 8)):
        ts, tables = recording(duration=6.0)
        pad = np.zeros((ts["time"].size, extra))
        ts["angle"], ts["target"] = np.hstack([ts["angle"], pad]), np.hstack([ts["target"], pad])
        legs = len(SPATIAL.legs) if extra else 6
        ts["torque"] = np.hstack([ts["torque"], np.zeros((ts["time"].size, legs - 6))])
        path = tmp_path / name
        path.mkdir()
        write_timeseries(path / "timeseries.npz", {**ts, **tables}, ["walk"], SPATIAL.names[:7 + extra])
        write_json(path / "metrics.json", {"machine": name, "kind": "machine", "model": "m", "fell": False,
                                           "duration_s": 6.0, "simulated_s": 6.0, "distance_m": 7.2,
                                           "mean_speed_mps": 1.2, "sum_abs_joint_velocity": 100.0})
        write_json(path / MANIFEST, manifest("simulate", name, []))
        folders.append(path)
    runs = [read_run(p) for p in folders]
    assert runs[1].arrays["angle"].shape[1] == 15 and runs[1].arrays["torque"].shape[1] == 12
    items = entries(runs)
    assert items[0].figures["stride_length_m"] == items[1].figures["stride_length_m"]
    out = tmp_path / "cmp"
    out.mkdir()
    assert {p.name for p in write_compare(items, out)} >= {"compare.html", "compare-cycles.svg"}


def test_distance_has_no_leader_between_runs_of_different_lengths(tmp_path):
    # the same speed over 12 s and 8 s: the longer one went further only because it ran longer
    long, short = _folder(tmp_path / "long", "long", 1.0, 100.0, 12.0), _folder(tmp_path / "short", "short",
                                                                              1.0, 100.0, 8.0)
    out = tmp_path / "cmp"
    out.mkdir()
    write_compare(entries([read_run(long), read_run(short)]), out)
    page = (out / "compare.html").read_text()
    assert "Farthest" not in page and 'class="best"' not in _row(page, "distance")
    assert "No run is called farthest: they were simulated for different times (long 12 s, short 8 s)" in page
    same = (_folder(tmp_path / "a", "a", 1.2, 100.0), _folder(tmp_path / "b", "b", 0.8, 100.0))
    (tmp_path / "cmp2").mkdir()
    write_compare(entries([read_run(p) for p in same]), tmp_path / "cmp2")
    assert "Farthest (distance): <b>a</b>" in (tmp_path / "cmp2" / "compare.html").read_text()


def test_a_run_is_drawn_apart_from_the_human_walking_bands(tmp_path):
    from fsmtool.report.overlay import cycles_plot

    walk = _folder(tmp_path / "walk", "walk", 1.0, 100.0)
    running = tmp_path / "running"  # stance 0.35 of the cycle, legs half a cycle apart: flight, a run
    ts, tables = recording(duration=8.0, speed=3.0, stance=0.35)
    running.mkdir()
    write_timeseries(running / "timeseries.npz", {**ts, **tables}, ["run"], channel_labels())
    write_json(running / "metrics.json", {"machine": "run", "kind": "machine", "model": "biped2d",
                                          "fell": False, "duration_s": 8.0, "simulated_s": 8.0,
                                          "distance_m": 24.0, "mean_speed_mps": 3.0,
                                          "sum_abs_joint_velocity": 100.0})
    write_json(running / MANIFEST, manifest("simulate", "run", ["metrics.json", "timeseries.npz"]))
    items = entries([read_run(walk), read_run(running)])
    both = cycles_plot(items, tmp_path / "both.svg").read_text()
    assert "the runs, which no human walking band fits" in both
    assert both.count("human mean") == 1  # the walks' panel only (its legend)
    alone = cycles_plot(items[1:], tmp_path / "run.svg").read_text()
    assert "human mean" not in alone and "human +-1 SD" not in alone
