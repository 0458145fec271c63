"""Composite machines: loading, schedule validation, and the schedule played on the biped."""

from __future__ import annotations

from pathlib import Path

import pytest

from fsmtool.cli.checked import check_file
from fsmtool.cli.main import main
from fsmtool.findings import Severity
from fsmtool.load import load_file
from fsmtool.spec import Composite, Machine, SwitchRule

CORPUS = Path(__file__).parent / "corpus" / "composite"


def rules(findings, severity=Severity.ERROR):
    return [f.rule for f in findings if f.severity is severity]


def test_composite_loads_every_segment_with_its_ramps_and_rules():
    spec = load_file(CORPUS / "stand_walk.yaml")
    assert isinstance(spec, Composite)
    assert [s.path for s in spec.segments] == ["stand.yaml", "walk.yaml", "walk.yaml"]
    assert all(isinstance(s.machine, Machine) for s in spec.segments)
    stand, ramped, last = spec.segments
    assert stand.until == 2 and stand.switch is SwitchRule.CYCLE_END
    assert (ramped.durations.start, ramped.durations.end) == (0.3, 0.2)
    assert (ramped.gain_scale.start, ramped.gain_scale.end) == (1.0, 1.2)
    assert last.switch is SwitchRule.IMMEDIATE and last.gains["ankle"].kp == 350
    assert spec.duration == 12
    # The same file in two segments is one machine, read once.
    assert ramped.machine is last.machine


def test_nested_composite_is_a_clear_error_at_the_segment():
    _, findings = check_file(CORPUS / "nested.yaml")
    [finding] = [f for f in findings if f.rule == "composite.nested"]
    assert finding.location.line == 7 and "stand_walk.yaml" in finding.message


def test_errors_of_a_referenced_machine_point_into_its_own_file():
    _, findings = check_file(CORPUS / "uses_broken.yaml")
    files = {Path(f.location.file).name: f for f in findings}
    assert files["broken_walk.yaml"].rule == "schema.unknown-key"
    assert files["broken_walk.yaml"].location.line == 7
    assert files["uses_broken.yaml"].rule == "composite.invalid-machine"


def test_missing_machine_suggests_the_intended_file(tmp_path):
    for name in ("stand.yaml", "walk.yaml"):
        (tmp_path / name).write_text((CORPUS / name).read_text())
    (tmp_path / "c.yaml").write_text(
        "version: 1\nkind: composite\nname: c\nschedule:\n"
        "  - machine: stand.yaml\n    until: 2\n  - machine: wallk.yaml\n    until: 4\n")
    _, findings = check_file(tmp_path / "c.yaml")
    [finding] = findings
    assert finding.rule == "composite.missing-machine"
    assert (finding.location.line, finding.location.column) == (7, 14)
    assert "did you mean 'walk.yaml'" in finding.message


def test_segment_times_must_increase_and_only_the_last_may_be_open(tmp_path):
    for name in ("stand.yaml", "walk.yaml"):
        (tmp_path / name).write_text((CORPUS / name).read_text())
    (tmp_path / "c.yaml").write_text(
        "version: 1\nkind: composite\nname: c\nschedule:\n"
        "  - machine: stand.yaml\n  - machine: walk.yaml\n    until: 4\n"
        "  - machine: walk.yaml\n    until: 3\n")
    _, findings = check_file(tmp_path / "c.yaml")
    assert sorted(rules(findings)) == ["composite.time-order", "composite.until-missing"]


def test_negative_ramp_is_a_schema_error_at_the_value():
    _, findings = check_file(CORPUS / "bad_schedule.yaml")
    [finding] = [f for f in findings if f.rule == "schema.minimum"]
    assert (finding.location.line, finding.location.column) == (8, 32)


def test_pose_jump_at_a_switch_is_a_warning_and_validate_still_passes(tmp_path, capsys):
    for name in ("stand.yaml", "walk.yaml"):
        (tmp_path / name).write_text((CORPUS / name).read_text())
    crouch = (CORPUS / "stand.yaml").read_text().replace("stance_knee: 0,", "stance_knee: -2.0,")
    crouch = crouch.replace("torso: 0,", "torso: 0.5,").replace("name: stand", "name: crouch")
    (tmp_path / "crouch.yaml").write_text(crouch)
    (tmp_path / "c.yaml").write_text(
        "version: 1\nkind: composite\nname: c\nschedule:\n"
        "  - machine: walk.yaml\n    until: 2\n  - machine: crouch.yaml\n    until: 4\n")
    _, findings = check_file(tmp_path / "c.yaml")
    assert rules(findings, Severity.WARNING) == ["composite.pose-jump"]
    assert main(["validate", "--no-feasibility", str(tmp_path / "c.yaml")]) == 0
    assert "composite.pose-jump" in capsys.readouterr().out


@pytest.mark.physics
def test_composite_switches_at_cycle_end_and_ramps_durations():
    from fsmtool.sim.trial import simulate

    spec = load_file(CORPUS / "stand_walk.yaml")
    metrics = simulate(spec).metrics
    assert not metrics["fell"], metrics["fall_reason"]
    stand, ramped, last = metrics["segments"]
    assert stand["t_start"] == 0 and stand["t_end"] == pytest.approx(2.0, abs=1e-3)
    assert abs(stand["distance_m"]) < 0.1
    # cycle_end: the switch waits for the walk's last (mirrored) state to end, within one cycle.
    assert 8.0 <= ramped["t_end"] < 8.0 + 2 * 1.0
    timeline = metrics["timeline"]
    switch = next(e for e in timeline if e["segment"] == 2)
    before = [e for e in timeline if e["t"] < switch["t"]][-1]
    assert before["state"] == "strike" and before["stance"] == "right"
    assert switch["state"] == "lift" and switch["stance"] == "left"
    # Timeout states follow the ramp: 0.3 s early in the segment, close to 0.2 s late.
    lifts = [(a["t"], b["t"] - a["t"]) for a, b in zip(timeline, timeline[1:], strict=False)
             if a["state"] == "lift" and a["segment"] == 1]
    early = [d for t, d in lifts if t < 3.0]
    late = [d for t, d in lifts if t > 7.0]
    assert early and late
    assert max(early) == pytest.approx(0.3, abs=0.03)
    assert max(late) == pytest.approx(0.2, abs=0.03)
