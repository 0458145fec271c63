"""Gains the body can carry: the integrator's stability bound (against MuJoCo itself) and motor saturation."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("casadi")

from fsmtool.check.feasibility import check_machine_feasibility  # noqa: E402
from fsmtool.check.feasibility.gains import SATURATION_FACTOR, STABILITY_BOUND  # noqa: E402
from fsmtool.cli.main import main  # noqa: E402
from fsmtool.load import load_file  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
CORPUS = Path(__file__).resolve().parent / "corpus" / "feasibility"


def _gain_findings(path: Path) -> list:
    findings = check_machine_feasibility(load_file(str(path)))
    return [f for f in findings if f.rule.startswith("feasibility.gain")]


def _servo(integrator: str, dt: float, kp: float, kd: float, steps: int = 400) -> float:
    """|speed| [rad/s] after ``steps`` of a PD servo on one hinge (a 1 kg m^2 rotor: its armature),
    stepped by MuJoCo."""
    import mujoco

    xml = f"""<mujoco><option timestep="{dt}" integrator="{integrator}" gravity="0 0 0"/>
      <worldbody><body><joint name="j" type="hinge" axis="0 1 0" armature="1"/>
        <geom type="sphere" size="0.01" mass="1e-6"/></body></worldbody>
      <actuator><motor joint="j"/></actuator></mujoco>"""
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    data.qpos[0], data.qvel[0] = 0.1, 1.0
    for _ in range(steps):
        data.ctrl[0] = -kp * data.qpos[0] - kd * data.qvel[0]  # computed before the step, held over it
        mujoco.mj_step(model, data)
        if abs(data.qvel[0]) > 100.0:
            return float("inf")  # diverged (before MuJoCo resets a huge value)
    return abs(float(data.qvel[0]))


@pytest.mark.parametrize("integrator, kp", [("Euler", 0.0), ("Euler", 2000.0), ("implicitfast", 2000.0),
                                            ("RK4", 0.0), ("RK4", 2000.0)])
def test_the_stability_bound_is_mujocos(integrator, kp):
    """Just below the documented bound the servo settles in MuJoCo, just above it diverges."""
    dt = 0.005
    stiffness = kp * dt * dt / 2 if integrator != "RK4" else 0.0  # I = 1
    kd_bound = (STABILITY_BOUND - stiffness) / dt
    assert _servo(integrator, dt, kp, 0.97 * kd_bound) < 0.01
    assert _servo(integrator, dt, kp, 1.03 * kd_bound) > 10.0


def _kd_limit(finding) -> float:
    return float(re.search(r"kd below ([0-9.]+) N m s/rad", finding.message).group(1))


def test_unstable_kd_is_located_and_its_limit_is_exact(tmp_path):
    (finding,) = _gain_findings(CORPUS / "gain_unstable.yaml")
    assert finding.rule == "feasibility.gain-unstable" and finding.location.json_path == "/gains/ankle/kd"
    assert finding.location.line == 16 and finding.location.column == 24
    # the inertia is the foot's about the ankle, armature included: MuJoCo's mass matrix, read here directly
    import mujoco

    from fsmtool.body.locate import model_file

    model = mujoco.MjModel.from_xml_path(str(model_file("biped2d")))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, full)
    dof = model.jnt_dofadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "ankle_r")]
    shown = float(re.search(r"inertia ([0-9.]+) kg m\^2", finding.message).group(1))
    assert shown == pytest.approx(full[dof, dof], rel=1e-3)
    text = (CORPUS / "gain_unstable.yaml").read_text()
    below, above = 0.99 * _kd_limit(finding), 1.01 * _kd_limit(finding)
    for kd, count in ((below, 0), (above, 1)):
        path = tmp_path / "m.yaml"
        path.write_text(text.replace("ankle: {kp: 239, kd: 60}", f"ankle: {{kp: 239, kd: {kd:.4f}}}"))
        assert len(_gain_findings(path)) == count


def test_a_gain_far_beyond_its_motor_is_located_at_the_states_kp(tmp_path):
    (finding,) = _gain_findings(CORPUS / "gain_saturates.yaml")
    assert finding.rule == "feasibility.gain-saturation"
    assert finding.location.json_path == "/states/1/gains/swing_knee/kp"
    figures = re.search(r"asks (\d+) N m .* its motor's (\d+) N m", finding.message).groups()
    ask, limit = (float(x) for x in figures)
    assert ask > SATURATION_FACTOR * limit
    kp_max = float(re.search(r"kp up to (\d+) N m/rad", finding.message).group(1))
    text = (CORPUS / "gain_saturates.yaml").read_text()
    path = tmp_path / "m.yaml"
    path.write_text(text.replace("kp: 5000", f"kp: {0.99 * kp_max:.0f}"))
    assert _gain_findings(path) == []


def test_a_3d_body_gets_the_gain_warnings_too(tmp_path):
    """stand3d at 1 ms instead of 0.5: its ankle roll's kd 150 on a 0.05 kg m^2 foot is past the bound."""
    text = (ROOT / "machines" / "stand3d.yaml").read_text()
    path = tmp_path / "stand3d.yaml"
    path.write_text(text.replace("model: biped3d\n", "model: biped3d\nphysics: {timestep: 0.001}\n"))
    findings = _gain_findings(path)
    assert [(f.rule, f.location.json_path) for f in findings] == [("feasibility.gain-unstable",
                                                                   "/gains/ankle_roll/kd")]


def test_simulate_prints_the_gain_warnings(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(ROOT)
    path = "tests/corpus/feasibility/gain_saturates.yaml"
    assert main(["simulate", path, "--duration", "0.01", "--no-report", "--out", str(tmp_path / "run")]) == 0
    err = capsys.readouterr().err
    assert f"{path}:21:24: warning: state 'tuck': swing_knee kp 5000" in err
    assert "[feasibility.gain-saturation]" in err
