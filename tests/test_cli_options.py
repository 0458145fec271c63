"""Every number on the command line is checked at the door (issue 9, defects 8 and 12): a usage error
naming the option and the value, before any file is read or any simulation runs."""

from __future__ import annotations

from pathlib import Path

import pytest

from fsmtool.cli.main import main
from fsmtool.cli.options import integer, number, seconds, seed
from fsmtool.errors import UsageError
from fsmtool.spec.limits import MAX_DURATION, MAX_SEED

ROOT = Path(__file__).resolve().parents[1]
ABSENT = str(ROOT / "no-such-machine.yaml")  # the options are refused before the file is looked at


@pytest.mark.parametrize(("text", "message"), [
    ("abc", "--duration: expected a number of seconds, got 'abc'"),
    ("0", "--duration: expected a positive number of seconds, got '0'"),
    ("-1", "--duration: expected a positive number of seconds, got '-1'"),
    ("nan", "--duration: expected a positive number of seconds, got 'nan'"),
    ("inf", "--duration: expected a positive number of seconds, got 'inf'"),
    ("1e-300", "--duration: expected from 0.01 to 3600 s, got '1e-300'"),
    ("3600.5", "--duration: expected from 0.01 to 3600 s, got '3600.5'"),
    ("1e308", "--duration: expected from 0.01 to 3600 s, got '1e308'"),
])
def test_a_time_is_finite_positive_and_at_most_an_hour(text, message):
    with pytest.raises(UsageError) as caught:
        seconds(text, "--duration")
    assert str(caught.value) == message


def test_the_bounds_themselves_are_accepted():
    assert seconds(str(MAX_DURATION), "--duration") == MAX_DURATION
    assert seconds(None, "--duration") is None
    assert seed(0) == 0 and seed(MAX_SEED) == MAX_SEED
    assert number(5.0, "--sigma", 0.0, 5.0, above_low=True) == 5.0
    assert integer(1, "--population", 1, 256) == 1
    with pytest.raises(UsageError, match="--sigma: expected a number above 0 and at most 5, got 0"):
        number(0.0, "--sigma", 0.0, 5.0, above_low=True)


@pytest.mark.parametrize(("args", "message"), [
    (["simulate", ABSENT, "--duration", "1e9"], "--duration: expected from 0.01 to 3600 s, got '1e9'"),
    (["simulate", ABSENT, "--control-dt", "inf"], "--control-dt: expected a positive number of seconds"),
    (["simulate", ABSENT, "--control-dt", "0.5"], "--control-dt: expected from 0 to 0.01 s, got '0.5'"),
    (["simulate", ABSENT, "--seed", "-1"], "--seed: expected an integer from 0 to 4294967295, got -1"),
    (["view", ABSENT, "--speed", "nan"], "--speed: expected a number above 0 and at most 100, got nan"),
    (["view", ABSENT, "--speed", "fast"], "--speed: expected a number, got 'fast'"),
    (["view", ABSENT, "--duration", "inf"], "--duration: expected a positive number of seconds, got 'inf'"),
    (["optimize", ABSENT, "--duration", "inf"], "--duration: expected a positive number of seconds"),
    (["optimize", ABSENT, "--population", "100000"], "--population: expected an integer from 1 to 256"),
    (["optimize", ABSENT, "--min-speed", "-1"], "--min-speed: expected a number from 0 to 10 m/s, got -1"),
])
def test_every_verb_refuses_a_bad_number_first(tmp_path, capsys, args, message):
    assert main([*args, "--out", str(tmp_path / "o")] if args[0] != "view" else args) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and len(err.splitlines()) == 1
    assert not (tmp_path / "o").exists()


def test_a_number_argparse_cannot_read_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as caught:
        main(["optimize", ABSENT, "--seed", "1.5"])
    assert caught.value.code == 2
    assert "argument --seed: invalid int value: '1.5'" in capsys.readouterr().err
