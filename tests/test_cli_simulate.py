"""``fsmtool simulate`` on a user's mistakes: clear messages, exit codes, and no file left behind."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from fsmtool.cli.main import main

ROOT = Path(__file__).resolve().parents[1]
STAND = ROOT / "machines" / "stand.yaml"
INVALID = ROOT / "tests" / "corpus" / "invalid" / "several_errors.yaml"


def test_an_invalid_machine_lists_every_finding_and_writes_nothing(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["simulate", str(INVALID), "--out", str(out)]) == 1
    err = capsys.readouterr().err
    expected = (ROOT / "tests" / "corpus" / "invalid" / "several_errors.expected").read_text()
    findings = [line for line in expected.splitlines() if ": error: " in line]
    assert len(findings) > 1
    for line in findings:
        assert line.split(": error: ", 1)[1] in err
    assert "Traceback" not in err
    assert not out.exists()


@pytest.mark.parametrize(("extra", "message"), [
    (["--duration", "-1"], "expected a positive number of seconds, got '-1'"),
    (["--duration", "abc"], "expected a number of seconds, got 'abc'"),
    (["--control-dt", "0.0007"], "not a positive multiple of the physics timestep"),
    # issue 9, defects 8 and 12: run length and every number bounded, named with the value
    (["--duration", "1e9"], "--duration: expected from 0.01 to 3600 s, got '1e9'"),
    (["--duration", "1e308"], "--duration: expected from 0.01 to 3600 s, got '1e308'"),
    (["--duration", "inf"], "--duration: expected a positive number of seconds, got 'inf'"),
    (["--duration", "nan"], "--duration: expected a positive number of seconds, got 'nan'"),
    (["--control-dt", "1e308"], "--control-dt: expected from 0 to 0.01 s, got '1e308'"),
    (["--seed", "-1"], "--seed: expected an integer from 0 to 4294967295, got -1"),
    (["--seed", "99999999999999999999"], "--seed: expected an integer from 0 to 4294967295"),
])
def test_bad_values_are_one_line_errors(tmp_path, capsys, extra, message):
    assert main(["simulate", str(STAND), "--out", str(tmp_path / "run"), *extra]) in (1, 2)
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert not (tmp_path / "run" / "metrics.json").exists()


def test_an_unknown_flag_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as caught:
        main(["simulate", str(STAND), "--bogus"])
    assert caught.value.code == 2
    assert "unrecognized arguments: --bogus" in capsys.readouterr().err


def test_a_missing_file_and_an_unusable_folder_are_usage_errors(tmp_path, capsys):
    assert main(["simulate", str(tmp_path / "nope.yaml")]) == 2
    blocker = tmp_path / "file"
    blocker.write_text("")
    assert main(["simulate", str(STAND), "--out", str(blocker)]) == 2
    err = capsys.readouterr().err
    assert "no such file" in err and "cannot create output folder" in err


@pytest.mark.physics
def test_json_on_stdout_is_the_metrics_file(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["simulate", str(STAND), "--duration", "1", "--out", str(out), "--json",
                 "--no-report"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed == json.loads((out / "metrics.json").read_text())
    assert printed["machine"] == "stand" and printed["duration_s"] == 1.0
    # no temporary left over: the run's one file and the manifest naming it
    assert sorted(p.name for p in out.iterdir()) == ["fsmtool-run.json", "metrics.json"]


def test_a_file_of_the_wrong_kind_is_named_as_such(capsys):
    scenario = ROOT / "machines" / "scenarios" / "ball.yaml"
    assert main(["simulate", str(scenario)]) == 2
    assert main(["optimize", str(ROOT / "machines" / "walk_run.yaml")]) == 2
    err = capsys.readouterr().err
    assert "is a scenario file; a machine or composite file is expected here" in err
    assert "is a composite file; a machine file is expected here" in err
    assert "Traceback" not in err


def test_a_reader_that_goes_away_is_not_a_traceback():
    import subprocess
    import sys

    files = [str(p) for p in sorted((ROOT / "tests" / "corpus" / "yaml-test-suite").glob("*/*.yaml"))]
    proc = subprocess.Popen([sys.executable, "-m", "fsmtool", "validate", "--no-feasibility", *files * 5],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()  # like `| true`: nobody reads
    err = proc.stderr.read().decode()
    assert proc.wait() == 141
    assert "Traceback" not in err
