"""Feasibility checks: broken machines are caught with the constraint and numbers, sound ones pass."""

from __future__ import annotations

import os
import re
from dataclasses import replace
from pathlib import Path

import pytest

pytest.importorskip("casadi")

from feasibility_machines import GAINS, simbicon_walk, stand  # noqa: E402

from fsmtool.check.feasibility import check_machine_feasibility, check_switch  # noqa: E402
from fsmtool.cli.main import main  # noqa: E402
from fsmtool.findings import Severity  # noqa: E402
from fsmtool.spec.machine import Exit, Interpolation, Machine, Stance, State  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
CORPUS = sorted((Path(__file__).resolve().parent / "corpus" / "feasibility").glob("*.yaml"))
SHIPPED = sorted((ROOT / "machines").glob("*.yaml"))
UPDATE = os.environ.get("FSMTOOL_UPDATE_GOLDEN") == "1"  # rewrite the .expected files, then review


def _rules(findings) -> list[str]:
    return [f.rule for f in findings]


def _flick(duration: float, **machine) -> Machine:
    """The swing ankle turns 1.5 rad in ``duration``: bound by the ankle's velocity limit."""
    raise_ = {"swing_hip": 0.3, "swing_knee": -1.0, "swing_ankle": -0.7, "stance_knee": -0.05}
    states = (State("raise", 1.0, Exit.TIMEOUT, Stance.LEFT, raise_),
              State("flick", duration, Exit.TIMEOUT, Stance.LEFT, {**raise_, "swing_ankle": 0.8}))
    return Machine("flick", states, GAINS, **machine)


def _errors(machine) -> list:
    """The error findings (the PD view may add warnings about the same states)."""
    return [f for f in check_machine_feasibility(machine) if f.severity is Severity.ERROR]


def _needed(finding) -> float:
    return float(re.search(r"needs at least ([0-9.]+) s", finding.message).group(1))


def test_corpus_is_there():
    assert {p.stem for p in CORPUS} >= {"too_fast_velocity", "too_fast_torque", "swing_foot_through_floor",
                                        "stand_falls_forward"}


@pytest.mark.parametrize("path", CORPUS, ids=lambda p: p.stem)
def test_corpus_gives_golden_findings(path, capsys, monkeypatch):
    monkeypatch.chdir(ROOT)
    rc = main(["validate", str(path.relative_to(ROOT))])
    out, err = capsys.readouterr()
    golden = path.with_suffix(".expected")
    if UPDATE:
        golden.write_text(out, encoding="utf-8")
    assert err == ""
    assert out == golden.read_text(encoding="utf-8")
    lines = out.splitlines()[:-1]
    assert lines and all(re.search(r":\d+:\d+: (error|warning): state '[^']+'.* \[feasibility\.[a-z-]+\]$", x)
                         for x in lines)
    assert rc == (1 if " error: " in out else 0)


# shipped machines kept with warnings, each with its reason in the machine file's header: exactly these
# (state, role, rule) and no other finding
SHIPPED_WARNINGS = {
    # issue 24's course walk as measured (92 % of 200 courses): the one-joint PD estimate of its swing leg
    # in 'lift'; either change of that damping tried crossed fewer courses (machines/walk_courses.yaml)
    "walk_courses": [("lift", "swing_hip", "feasibility.pd-settling"),
                     ("lift", "swing_ankle", "feasibility.pd-settling")],
}


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_shipped_machine_is_feasible(path, capsys, monkeypatch):
    monkeypatch.chdir(ROOT)
    rc = main(["validate", str(path.relative_to(ROOT))])
    out, _ = capsys.readouterr()
    expected = SHIPPED_WARNINGS.get(path.stem, [])
    assert rc == 0 and f"0 errors, {len(expected)} warning" in out, out
    finding = r"warning: state '(\w+)' \([^)]*\): (\w+) .*\[([a-z.-]+)\]$"
    found = [(m[1], m[2], m[3]) for m in re.finditer(finding, out, flags=re.M)]
    assert found == expected, out


def test_published_simbicon_walk_is_feasible():
    assert check_machine_feasibility(simbicon_walk()) == []


def test_shortest_duration_is_the_threshold():
    """The time a finding says is needed is what the check itself accepts: a bit more passes, less fails."""
    (finding,) = _errors(_flick(0.05))
    assert finding.rule == "feasibility.transition-too-fast"
    assert "state 'flick': transition from 'raise'" in finding.message
    assert "(swing ankle ankle_r: velocity limit 20 rad/s), has 0.05 s" in finding.message
    needed = _needed(finding)
    assert 1.5 / 20 <= needed < 0.2  # at least the pure velocity bound, plus the time to accelerate
    assert _errors(_flick(needed * 1.03)) == []
    assert _rules(_errors(_flick(needed * 0.9))) == ["feasibility.transition-too-fast"]


def test_velocity_limit_override_changes_the_answer():
    (default,) = _errors(_flick(0.07))
    assert _errors(_flick(0.07, limits={"velocity_limit": 60.0})) == []
    (slow,) = _errors(_flick(0.07, limits={"velocity_limit": {"ankle": 6.0}}))
    assert "swing ankle ankle_r: velocity limit 6 rad/s" in slow.message
    assert _needed(slow) > _needed(default) >= 1.5 / 20


BAD_LIMITS = [({"velocity_limit": -1}, "/feasibility/velocity_limit"),
              ({"velocity_limit": {"elbow": 3}}, "/feasibility/velocity_limit/elbow"),
              ({"ground_clearance": 0.1}, "/feasibility/ground_clearance")]


@pytest.mark.parametrize("limits, pointer", BAD_LIMITS)
def test_bad_limits_are_findings(limits, pointer):
    (finding,) = check_machine_feasibility(_flick(1.0, limits=limits))
    assert finding.rule == "feasibility.bad-limit" and finding.location.json_path == pointer


def test_torque_bound_transition_names_the_motor():
    walk = simbicon_walk()
    fast = replace(walk, states=(replace(walk.states[0], duration=0.08), walk.states[1]))
    (finding,) = check_machine_feasibility(fast)
    assert finding.rule == "feasibility.transition-too-fast"
    pattern = (r"state 'swing' \(right stance\): transition from 'contact' needs at least 0\.0[89]\d* s "
               r"\(stance (hip|knee) (hip|knee)_r: torque limit 500 N m\), has 0\.08 s")
    assert re.search(pattern, finding.message)
    assert finding.location.json_path == "/states/0/duration"


def test_swing_foot_below_ground_and_its_tolerance():
    walk = simbicon_walk()
    sunk = {**walk.states[1].targets, "stance_knee": -0.6}
    broken = replace(walk, states=(walk.states[0], replace(walk.states[1], targets=sunk)))
    findings = check_machine_feasibility(broken)
    assert _rules(findings) == ["feasibility.swing-foot-below-ground"]
    assert re.search(r"state 'contact': key pose puts the swing foot \(foot_r\) 0\.0\d\d m below the ground",
                     findings[0].message)
    depth = float(re.search(r"foot_r\) ([0-9.]+) m", findings[0].message).group(1))
    lenient = replace(broken, limits={"ground_tolerance": depth + 0.01})
    assert check_machine_feasibility(lenient) == []


@pytest.mark.parametrize("targets, side", [({"stance_ankle": 0.3}, "forward"), ({"torso": -1.3}, "forward"),
                                           ({"stance_knee": -1.5}, "backward")])
def test_held_pose_outside_support_falls(targets, side):
    (finding,) = check_machine_feasibility(stand(**targets))
    assert finding.rule == "feasibility.com-outside-support" and finding.severity is Severity.ERROR
    assert finding.message.startswith("state 'stand': held pose puts the centre of mass")
    assert finding.message.endswith(f"the pose falls {side}")


def test_upright_stand_is_balanced():
    assert check_machine_feasibility(stand(stance_ankle=0.05)) == []


def test_pd_view_warns_of_a_soft_servo():
    back = {"swing_hip": -0.3, "swing_knee": -0.3, "stance_knee": -0.05}
    states = (State("back", 1.0, Exit.TIMEOUT, Stance.LEFT, back),
              State("swing", 0.3, Exit.TIMEOUT, Stance.LEFT, {**back, "swing_hip": 0.6}))
    soft = Machine("soft", states, {**GAINS, "hip": GAINS["hip"].__class__(60, 10)})
    findings = check_machine_feasibility(soft)
    assert _rules(findings) == ["feasibility.pd-settling"]
    assert findings[0].severity is Severity.WARNING and "swing_hip (hip_r)" in findings[0].message
    assert check_machine_feasibility(replace(soft, gains=GAINS)) == []


def test_switch_from_stand_into_walk():
    walk = simbicon_walk()
    assert check_switch(stand(stance_ankle=0.05), walk) == []
    rushed = replace(walk, states=(replace(walk.states[0], duration=0.03), walk.states[1]))
    (finding,) = check_switch(stand(stance_ankle=0.05), rushed)
    assert finding.message.startswith("switch to 'simbicon_walk': state 'swing': transition from 'stand' "
                                      "state 'stand' needs at least")


def test_library_prints_nothing(capfd):
    """Not even IPOPT's banner or casadi's warnings, at the file-descriptor level."""
    check_machine_feasibility(_flick(0.05))
    check_machine_feasibility(stand(stance_ankle=0.3))
    assert capfd.readouterr() == ("", "")


def test_linear_interpolation_moves_within_the_earlier_state():
    """`linear` blends from pose i to pose j across state i: state i's duration bounds that motion."""
    hold = _errors(_flick(1.0))
    assert hold == []
    linear = replace(_flick(1.0), interpolation=Interpolation.LINEAR,
                     states=(replace(_flick(1.0).states[0], duration=0.05), _flick(1.0).states[1]))
    (finding,) = _errors(linear)
    assert finding.message.startswith("state 'raise': blend to 'flick' needs at least 0.08")
    assert finding.location.json_path == "/states/0/duration"


def test_composite_checks_its_switches(tmp_path):
    """A composite that switches from a stand straight into a walk whose first state is far too short."""
    from fsmtool.check.feasibility import check_composite_feasibility
    from fsmtool.load import load_file

    (tmp_path / "stand.yaml").write_text(
        "version: 1\nname: stand\ngains: {torso: {kp: 1000, kd: 100}, hip: {kp: 300, kd: 30}, "
        "knee: {kp: 300, kd: 30}, ankle: {kp: 1000, kd: 100}}\nstates:\n  - name: stand\n    exit: never\n"
        "    stance: both\n    targets: {stance_ankle: 0.05}\n", encoding="utf-8")
    (tmp_path / "kick.yaml").write_text(
        "version: 1\nname: kick\ngains: {torso: {kp: 300, kd: 30}, hip: {kp: 300, kd: 30}, "
        "knee: {kp: 300, kd: 30}, ankle: {kp: 300, kd: 30}}\nstates:\n  - name: kick\n    duration: 0.04\n"
        "    stance: left\n    targets: {swing_hip: 1.0, swing_knee: -1.2, stance_ankle: 0.05}\n"
        "  - name: back\n    duration: 1.0\n    stance: left\n"
        "    targets: {swing_hip: 0.3, swing_knee: -1.2, stance_ankle: 0.05}\n", encoding="utf-8")
    (tmp_path / "c.yaml").write_text(
        "version: 1\nkind: composite\nname: c\nschedule:\n  - machine: stand.yaml\n    until: 1\n"
        "  - machine: kick.yaml\n", encoding="utf-8")
    composite = load_file(str(tmp_path / "c.yaml"))
    switch = [f for f in check_composite_feasibility(composite) if f.message.startswith("switch")]
    (finding,) = switch
    assert finding.message.startswith("switch to 'kick': state 'kick': transition from 'stand' state 'stand' "
                                      "needs at least")
    assert finding.location.file.endswith("c.yaml") and finding.location.json_path == "/schedule/1/machine"


def test_machine_file_overrides_the_velocity_limit(tmp_path, capsys, monkeypatch):
    """The YAML key `feasibility` reaches the checks: faster joints make the flick feasible."""
    text = (Path(__file__).resolve().parent / "corpus" / "feasibility" / "too_fast_velocity.yaml").read_text()
    text = text.replace("duration: 0.05", "duration: 0.07")
    path = tmp_path / "flick.yaml"
    path.write_text(text)
    assert main(["validate", str(path)]) == 1
    assert "swing ankle ankle_r: velocity limit 20 rad/s), has 0.07 s" in capsys.readouterr().out
    path.write_text(text.replace("states:\n", "feasibility: {velocity_limit: 60}\nstates:\n", 1))
    assert main(["validate", str(path)]) == 0
    assert "0 errors" in capsys.readouterr().out


def test_model_the_checks_cannot_use_is_a_finding(tmp_path):
    from tests_binding import biped2d_at

    (finding,) = check_machine_feasibility(_flick(1.0, model=biped2d_at(tmp_path / "missing.xml")))
    assert finding.rule == "feasibility.model" and "not found" in finding.message
    assert finding.location.json_path == "/model"


def test_pose_beyond_the_motors_even_at_rest(tmp_path):
    """With weak knee motors (60 N m, an MJCF the checks read), a crouch cannot even be held."""
    from tests_binding import biped2d_at

    from fsmtool.body.locate import model_file

    xml = model_file("biped2d").read_text(encoding="utf-8")
    weak = xml.replace('joint="knee_l" ctrlrange="-500 500"', 'joint="knee_l" ctrlrange="-60 60"')
    weak = weak.replace('joint="knee_r" ctrlrange="-500 500"', 'joint="knee_r" ctrlrange="-60 60"')
    assert weak.count('ctrlrange="-60 60"') == 2
    (tmp_path / "weak.xml").write_text(weak, encoding="utf-8")
    crouch = replace(stand(stance_knee=-0.8, stance_ankle=0.4), model=biped2d_at(tmp_path / "weak.xml"))
    findings = check_machine_feasibility(crouch)
    assert _rules(findings) == ["feasibility.torque-limit"]
    pattern = r"state 'stand': holding its key pose needs \d+ N m at each knee \(torque limit 60 N m\)$"
    assert re.match(pattern, findings[0].message)
    assert check_machine_feasibility(replace(crouch, model="biped2d")) == []
