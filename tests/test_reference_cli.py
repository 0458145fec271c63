"""Choosing the human reference end to end: a machine's ``analysis: {reference: ...}``, simulate's
``--reference``, what metrics.json records, and the errors for an unknown one."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from fsmtool.analysis.reference import DEFAULT_REFERENCE, nearest, reference
from fsmtool.cli.main import main
from fsmtool.load import load_file

ROOT = Path(__file__).resolve().parents[1]
WALK = ROOT / "machines" / "walk.yaml"
DURATION = "5"  # [s] a few steady cycles of the walk after its start


def with_reference(tmp_path: Path, name: str) -> Path:
    """machines/walk.yaml with ``analysis: {reference: name}`` (and its model path still valid)."""
    text = WALK.read_text(encoding="utf-8")
    path = tmp_path / "walk_ref.yaml"
    path.write_text(text + f"\nanalysis:\n  reference: {name}\n", encoding="utf-8")
    return path


def gait_of(folder: Path) -> dict:
    return json.loads((folder / "metrics.json").read_text(encoding="utf-8"))["gait"]


def simulate(*args: str) -> int:
    return main(["simulate", *args, "--duration", DURATION, "--no-feasibility"])


@pytest.mark.slow
def test_the_default_reference_is_recorded_in_metrics(tmp_path):
    assert simulate(str(WALK), "--out", str(tmp_path / "run")) == 0
    gait = gait_of(tmp_path / "run")
    used = reference(DEFAULT_REFERENCE)
    assert gait["reference"] == {"key": used.key, "title": used.title, "source": used.source,
                                 "licence": used.licence}
    assert set(gait["human"]) == {"thigh", "knee", "ankle"}
    assert gait["gait_profile_score_sagittal_deg"] > 0


def test_the_machine_key_picks_the_band_nearest_the_speed_and_the_option_overrides_it(tmp_path, capsys):
    machine = with_reference(tmp_path, "schwartz2008")
    assert load_file(machine).analysis.reference == "schwartz2008"
    assert simulate(str(machine), "--out", str(tmp_path / "family")) == 0
    family = gait_of(tmp_path / "family")
    printed = capsys.readouterr().out  # the summary says what the gait was scored against
    assert f"gait against {family['reference']['key']}: Gait Profile Score " in printed
    speed = family["stride_length_m"]["mean"] / family["stride_time_s"]["mean"]  # [m/s] the cycles' own
    assert family["reference"]["key"] == nearest(speed, "schwartz2008").key
    assert family["reference"]["key"].startswith("schwartz2008-")
    out = str(tmp_path / "opt")
    assert simulate(str(machine), "--reference", "schwartz2008-very-fast", "--out", out) == 0
    assert gait_of(tmp_path / "opt")["reference"]["key"] == "schwartz2008-very-fast"
    assert gait_of(tmp_path / "opt")["human"] != family["human"]


def test_an_unknown_reference_is_a_usage_error_or_a_located_finding(tmp_path, capsys):
    out = tmp_path / "run"
    assert simulate(str(WALK), "--reference", "adults", "--out", str(out)) == 2
    err = capsys.readouterr().err
    assert "--reference 'adults': no such human reference; available: pinzone2014, schwartz2008" in err
    assert "Traceback" not in err and not out.exists()
    assert main(["simulate", str(WALK), "--reference", "pinzone2014", "--no-report"]) == 2
    assert "cannot go with --no-report" in capsys.readouterr().err
    machine = with_reference(tmp_path, "adults")
    assert simulate(str(machine), "--out", str(out)) == 1
    err = capsys.readouterr().err
    assert "walk_ref.yaml:" in err and "unknown human reference 'adults'; available: pinzone2014" in err
    assert "[semantics.unknown-reference]" in err and not out.exists()


@pytest.mark.parametrize("name", ["Adults", "a b", "x" * 65, "12"])
def test_a_malformed_reference_is_a_schema_finding(tmp_path, capsys, name):
    machine = with_reference(tmp_path, json.dumps(name))
    assert main(["validate", "--no-feasibility", str(machine)]) == 1
    out = capsys.readouterr().out
    assert "/analysis/reference" in out or "reference" in out


@pytest.mark.slow
def test_a_composite_names_its_reference_and_an_unknown_one_is_located(tmp_path, capsys):
    (tmp_path / "walk.yaml").write_text(WALK.read_text(encoding="utf-8"), encoding="utf-8")
    text = ("version: 1\nkind: composite\nname: two_walks\nanalysis: {reference: %s}\nschedule:\n"
            "  - machine: walk.yaml\n    until: 2.0\n  - machine: walk.yaml\n    until: 4.0\n")
    path = tmp_path / "two.yaml"
    path.write_text(text % "schwartz2008-slow", encoding="utf-8")
    assert load_file(path).analysis.reference == "schwartz2008-slow"
    assert main(["simulate", str(path), "--no-feasibility", "--out", str(tmp_path / "run")]) == 0
    gait = gait_of(tmp_path / "run")
    assert gait["reference"]["key"] == "schwartz2008-slow"
    assert all(s["reference"]["key"] == "schwartz2008-slow" for s in gait["segments"] if s["reference"])
    path.write_text(text % "elders", encoding="utf-8")
    assert main(["validate", "--no-feasibility", str(path)]) == 1
    out = capsys.readouterr().out
    assert "two.yaml:4:" in out and "unknown human reference 'elders'" in out
