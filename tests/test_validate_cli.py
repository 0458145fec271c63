"""`fsmtool validate`: exit codes, text and JSON output, feasibility hook, kinds, and a light start."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from fsmtool.cli import validate
from fsmtool.cli.main import main
from fsmtool.findings import Location, error, warning

CORPUS = Path(__file__).resolve().parent / "corpus"
GOOD = str(CORPUS / "valid" / "walk_minimal.yaml")
BAD = str(CORPUS / "invalid" / "several_errors.yaml")


def _run(capsys, *argv) -> tuple[int, str, str]:
    try:
        rc = main(["validate", *argv])
    except SystemExit as exc:  # argparse's usage errors
        rc = exc.code
    out, err = capsys.readouterr()
    return rc, out, err


def test_valid_file_exits_0(capsys):
    rc, out, err = _run(capsys, "--no-feasibility", GOOD)
    assert (rc, err) == (0, "")
    assert out == f"{GOOD}: ok\n1 file checked: 0 errors, 0 warnings\n"


def test_invalid_file_exits_1_with_every_finding(capsys):
    rc, out, _ = _run(capsys, "--no-feasibility", BAD)
    assert rc == 1
    lines = out.splitlines()
    assert len(lines) == 11 and lines[-1] == "1 file checked: 10 errors, 0 warnings"
    assert all(line.startswith(f"{BAD}:") for line in lines[:-1])


def test_several_files_are_all_reported(capsys):
    rc, out, _ = _run(capsys, "--no-feasibility", GOOD, BAD)
    assert rc == 1
    assert out.startswith(f"{GOOD}: ok\n{BAD}:")
    assert out.endswith("2 files checked: 10 errors, 0 warnings\n")


def test_json_format(capsys):
    rc, out, _ = _run(capsys, "--no-feasibility", "--format", "json", GOOD, BAD)
    assert rc == 1
    report = json.loads(out)
    assert (report["valid"], report["errors"], report["warnings"]) == (False, 10, 0)
    good, bad = report["files"]
    assert (good["file"], good["valid"], good["findings"]) == (GOOD, True, [])
    first = bad["findings"][0]
    assert set(first) == {"file", "line", "column", "json_path", "severity", "message", "rule"}
    assert (first["line"], first["column"], first["json_path"], first["rule"]) == \
        (10, 3, "/gains/elbow", "schema.unknown-key")


@pytest.mark.parametrize("argv", [["/no/such/file.yaml"], [str(CORPUS)], ["--format", "xml", GOOD],
                                  ["--bogus", GOOD], []])
def test_usage_errors_exit_2_with_one_line(capsys, argv):
    rc, out, err = _run(capsys, "--no-feasibility", *argv)
    assert rc == 2 and out == ""
    messages = [line for line in err.splitlines() if "error:" in line]
    assert len(messages) == 1 and err.splitlines()[-1] == messages[0] and "Traceback" not in err


def test_missing_file_is_checked_before_any_output(capsys):
    rc, out, err = _run(capsys, "--no-feasibility", GOOD, "/no/such/file.yaml")
    assert (rc, out) == (2, "")
    assert err == "fsmtool validate: error: no such file: '/no/such/file.yaml'\n"


def test_unknown_kind(capsys, tmp_path):
    path = tmp_path / "k.yaml"
    path.write_text("kind: machin\nversion: 1\n", encoding="utf-8")
    rc, out, _ = _run(capsys, "--no-feasibility", str(path))
    assert rc == 1
    assert f"{path}:1:7: error: unknown kind 'machin'; known kinds: " in out
    assert "did you mean 'machine'?" in out


def _fake_feasibility(result, calls):
    def check(machine):
        calls.append(machine.name)
        return result
    return check


def test_feasibility_runs_unless_disabled(capsys, monkeypatch):
    calls: list[str] = []
    found = warning("pose is hard to reach", "feasibility.test", Location(GOOD, 3, 1, "/states/0"))
    monkeypatch.setitem(validate.FEASIBILITY, "Machine", _fake_feasibility([found], calls))
    rc, out, _ = _run(capsys, GOOD)
    assert rc == 0 and calls == ["walk-minimal"]
    assert out.startswith(f"{GOOD}:3:1: warning: pose is hard to reach [feasibility.test]\n")
    assert out.endswith("0 errors, 1 warning\n")
    _run(capsys, "--no-feasibility", GOOD)
    assert calls == ["walk-minimal"]


def test_feasibility_errors_fail_and_broken_files_skip_it(capsys, monkeypatch):
    calls: list[str] = []
    found = error("cannot reach", "feasibility.test", Location(GOOD, 3, 1, "/states/0"))
    monkeypatch.setitem(validate.FEASIBILITY, "Machine", _fake_feasibility([found], calls))
    assert _run(capsys, GOOD)[0] == 1
    assert _run(capsys, BAD)[0] == 1
    assert calls == ["walk-minimal"]  # not run on a file with errors


def test_validate_imports_no_heavy_module_and_prints_no_traceback():
    code = ("import sys\nfrom fsmtool.cli.main import main\n"
            f"rc = main(['validate', '--no-feasibility', {BAD!r}, {GOOD!r}])\n"
            "heavy = [m for m in ('mujoco', 'casadi', 'matplotlib', 'numpy') if m in sys.modules]\n"
            "print('HEAVY', heavy, file=sys.stderr)\nsys.exit(rc)\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 1
    assert proc.stderr.strip() == "HEAVY []"


def test_python_m_fsmtool_on_garbage_prints_no_traceback(tmp_path):
    path = tmp_path / "garbage.yaml"
    path.write_bytes(bytes(range(256)) * 4)
    proc = subprocess.run([sys.executable, "-m", "fsmtool", "validate", "--no-feasibility", str(path)],
                          capture_output=True, text=True)
    assert proc.returncode == 1 and proc.stderr == ""
    assert re.match(re.escape(str(path)) + r":\d+:\d+: error: not valid UTF-8", proc.stdout)
