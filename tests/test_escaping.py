"""Untrusted strings reaching a terminal, report.html or timeseries.csv are escaped (issue 18 #3): no raw
control character, no forged line, no spreadsheet formula, whatever names a run carries."""

from __future__ import annotations

import csv
import re
from pathlib import Path

import numpy as np

from fsmtool.body.channels import channel_labels, leg_names
from fsmtool.report.fixed import text_cell
from fsmtool.report.html import write_html
from fsmtool.report.timeseries import write_csv

# a newline that would forge a finding line, ESC ]0; ... BEL that would set a terminal's title, ESC [2J
FORGED = "lift\nwalk.yaml:2:2: error: forged\x1b]0;pwned\x07\x1b[2J\r"
CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")  # every C0/C1 control character but \t, \n


def _metrics(name: str = FORGED) -> dict:
    return {"machine": name, "fell": True, "fall_time_s": 0.5, "duration_s": 2.0, "simulated_s": 0.5,
            "fall_reason": f"torso pitched backward ({name})", "distance_m": 0.1, "mean_speed_mps": 0.2,
            "steps": 1, "flight_fraction": 0.0, "sum_abs_joint_velocity": 3.0, "physics_steps": 1000,
            "wall_s": 0.1, "fall": {"state": name, "stance": "left", "summary": name, "time_s": 0.5},
            "segments": [{"t_start": 0.0, "t_end": 0.5, "machine": name, "distance_m": 0.1,
                          "mean_speed_mps": 0.2, "flight_fraction": 0.0}],
            "perturbations": [], "torque_at_limit": {name: 0.5}}


def test_simulate_summary_prints_every_name_escaped():
    from fsmtool.cli.summary import summary

    text = summary(_metrics(), Path("runs") / "out\x1b[31m", report=True)
    assert not CONTROL.search(text) and "\r" not in text
    assert not any(line.startswith("walk.yaml:2:2") for line in text.splitlines())
    assert "lift\\nwalk.yaml:2:2: error: forged\\x1b]0;pwned\\x07" in text  # shown, escaped
    plain = summary(_metrics("walk"), Path("runs/walk"), report=True)
    assert len(text.splitlines()) == len(plain.splitlines())  # no line added by a name


def test_report_html_escapes_control_characters_and_markup(tmp_path):
    metrics = {**_metrics(FORGED + "<script>alert(1)</script>"), "timeline": [
        {"t": 0.0, "machine": FORGED, "state": FORGED, "stance": "left", "segment": 0}]}
    page = write_html(tmp_path / "report.html", metrics, []).read_text(encoding="utf-8")
    assert not CONTROL.search(page) and "\r" not in page
    assert "<script>" not in page and "&lt;script&gt;" in page
    assert "forged\\x1b]0;pwned\\x07" in page


def test_a_csv_text_cell_is_never_a_formula_and_never_holds_a_control_character():
    for formula in ("=HYPERLINK(\"http://x\")", "+1+cmd|' /C calc'!A0", "-2+3", "@SUM(A1:A9)", "-", "+"):
        assert text_cell(formula) == "'" + formula
    for plain in ("lift", "-0.5", "+3e-4", "12", ".5", "both"):
        assert text_cell(plain) == plain
    assert text_cell("\t=1") == "\\t=1" and text_cell("a\r\nb") == "a\\r\\nb"


def test_timeseries_csv_neutralises_state_cells_and_keeps_numbers(tmp_path):
    channels = channel_labels()
    rows = 5
    ts = {"time": np.arange(rows) * 0.01, "phase": np.array([0, 1, 2, 1, 0]),
          "angle": np.full((rows, len(channels)), -0.5), "target": np.full((rows, len(channels)), 0.25),
          "torque": np.zeros((rows, len(leg_names(channels)))), "com": np.zeros((rows, 3)),
          "com_vel": np.zeros((rows, 3)), "contact": np.ones((rows, 2), bool)}
    names = ["=cmd|'/C calc'!A0", "@SUM(A1)", FORGED]
    path = write_csv(tmp_path / "t.csv", ts, names, ["left", "right", "both"], channels)
    raw = path.read_bytes().decode("utf-8")
    assert not CONTROL.search(raw) and "\r" not in raw
    table = list(csv.reader(raw.splitlines()))
    assert len(table) == rows + 1 and all(len(r) == len(table[0]) for r in table)
    states = [r[1] for r in table[1:]]
    assert states[0] == "'=cmd|'/C calc'!A0" and states[1] == "'@SUM(A1)" and states[2].startswith("lift\\n")
    assert table[1][3] == "-0.5"  # a negative number stays a number
