"""Issue 22's body layer on a stock humanoid: every joint stated (held or passive), the start, the axes."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from fsmtool import native
from fsmtool.body import body_of
from fsmtool.body.ground import lowest_height
from fsmtool.body.joints import descends
from fsmtool.cli.checked import check_file as check_machine_file
from fsmtool.load.machine import dump_machine, load_machine
from fsmtool.sim.trial import simulate

ROOT = Path(__file__).resolve().parents[1]
HUMANOID = ROOT / "tests" / "humanoid" / "dm_humanoid_stand.yaml"
BIPED3D = ROOT / "fsmtool" / "models" / "biped3d.xml"
pytest.importorskip("dm_control", reason="dm_control's humanoid: pip install 'fsmtool[models]'")


def _variant(tmp_path: Path, change, source: Path = HUMANOID, name: str = "variant.yaml") -> Path:
    """A copy of a machine file in ``tmp_path`` with ``change(data)`` applied to its data."""
    data = yaml.safe_load(source.read_text())
    change(data)
    path = tmp_path / name
    path.write_text(json.dumps(data))
    return path


def _errors(path: Path) -> list[tuple[str, str]]:
    _, findings = check_machine_file(path)
    return [(f.location.json_path, f.message) for f in findings if f.severity.name == "ERROR"]


def test_the_dm_humanoid_binds_with_every_hinge_stated():
    _, findings = check_machine_file(HUMANOID)
    assert [f for f in findings if f.severity.name == "ERROR"] == []
    biped = body_of(load_machine(HUMANOID)).biped
    assert biped.free_root is not None and len(biped.held.ctrl) == 9
    assert biped.channel_set.spatial and len(biped.drive_ctrl) == 12 + 9


def test_a_humanoid_binding_is_written_back_as_read(tmp_path):
    machine = load_machine(HUMANOID)
    again = tmp_path / "again.yaml"
    again.write_text(dump_machine(machine, str(tmp_path)))
    assert load_machine(again).model == machine.model
    binding = machine.model
    assert binding.free_root == "root" and binding.start.on_ground and binding.axis_tolerance == 0.48
    assert [h.joint for h in binding.held][:3] == ["abdomen_z", "abdomen_y", "abdomen_x"]


def test_an_unstated_joint_is_a_located_error_naming_it_and_the_others(tmp_path):
    def forget_abdomen(data):
        data["model"]["held"] = data["model"]["held"][3:]
    errors = _errors(_variant(tmp_path, forget_abdomen))
    assert errors == [("/model", "joint 'abdomen_z' of the biped is neither bound, held nor passive (nor "
                       "are 'abdomen_y', 'abdomen_x'): the FSM drives only its channels, so state each other "
                       "joint under `held:` (a target and PD gains) or `passive:` (docs/models.md)")]


def test_held_and_passive_names_are_checked(tmp_path):
    def confused(data):
        held = data["model"]["held"]
        data["model"]["passive"] = [held[0]["joint"], "left_elbw"]
        held.append({"joint": "left_knee", "kp": 1, "kd": 0})
    errors = dict(_errors(_variant(tmp_path, confused)))
    assert "is stated twice: it is bound to a channel" in errors["/model/held/9/joint"]
    assert "is stated twice: it is both held and passive" in errors["/model/passive/0"]
    assert "joint 'left_elbw' not in model; did you mean 'left_elbow'" in errors["/model/passive/1"]


def test_a_held_servo_the_timestep_cannot_carry_is_warned_at_its_gain(tmp_path):
    def stiff(data):
        data["model"]["held"][3]["kd"] = 80  # the right arm about its shoulder: 0.136 kg m^2
    from fsmtool.check.feasibility import check_machine_feasibility

    findings = check_machine_feasibility(load_machine(_variant(tmp_path, stiff)))
    unstable = [f for f in findings if f.rule == "feasibility.gain-unstable"]
    assert [f.location.json_path for f in unstable] == ["/model/held/3/kd"]
    assert unstable[0].message.startswith("held kd 80 N m s/rad, kp 50 N m/rad on 'right_shoulder1' "
                                          "(inertia 0.136 kg m^2 with its armature, at the start pose)")


def test_an_axis_off_by_more_than_the_tolerance_says_which_and_by_how_much(tmp_path):
    def strict(data):
        del data["model"]["axis_tolerance"]
    errors = dict(_errors(_variant(tmp_path, strict)))
    message = errors["/model/legs/left/ankle_roll/joint"]
    assert message.startswith("ankle_roll joint 'left_ankle_x' turns about [0.890821, 0.0, 0.454355]")
    assert "27 degrees (0.472 rad) off it, beyond axis_tolerance 1e-06 rad" in message
    # the hips sit 0.008 rad (0.46 degree) tilted under the pelvis's two quat="1 0 -.002 0"
    assert "0.458 degrees (0.008 rad) off it" in errors["/model/legs/left/hip_roll/joint"]


def test_the_dm_humanoid_starts_on_the_ground():
    import mujoco

    body = body_of(load_machine(HUMANOID))
    model, biped = body.model, body.biped
    data = mujoco.MjData(model)
    data.qpos[:] = biped.start_qpos
    mujoco.mj_kinematics(model, data)
    bodies = {b for b in range(model.nbody) if descends(model, b, biped.root_body)}
    assert lowest_height(model, data, bodies) == pytest.approx(0.0, abs=1e-12)
    assert model.qpos0[2] - biped.start_qpos[2] == pytest.approx(0.2145, abs=5e-4)  # qpos0: 0.21 m up


@pytest.mark.physics
def test_the_dm_humanoid_stands_3_s_on_the_numpy_step_and_falls_with_a_passive_waist(monkeypatch, tmp_path):
    monkeypatch.setenv(native.ENV, "0")
    stand = simulate(load_machine(HUMANOID), duration=3.0).metrics
    assert not stand["fell"] and stand["simulated_s"] == 3.0 and abs(stand["distance_m"]) < 0.02

    def passive(data):
        data["model"]["passive"] = [h["joint"] for h in data["model"].pop("held")]
    limp = simulate(load_machine(_variant(tmp_path, passive)), duration=3.0).metrics
    assert limp["fell"] and limp["fall_time_s"] < 3.0


ARM = """
      <body name="arm" pos="0 0.25 0.45">
        <joint name="shoulder" type="hinge" axis="0 -1 0"/>
        <geom name="arm" type="capsule" fromto="0 0 0 0 0 -0.5" size="0.04" mass="3.5" contype="2"
              conaffinity="1"/>
      </body>
"""


def _biped_with_an_arm(tmp_path: Path) -> Path:
    """biped3d with a 3.5 kg arm on a shoulder hinge and its motor: a joint the FSM does not drive."""
    text = BIPED3D.read_text()
    torso = text.index("<body name=\"torso\"")
    at = text.index("\n", text.index("<geom", torso))
    text = text[:at] + ARM + text[at:]
    motors = text.index("<actuator>") + len("<actuator>")
    text = text[:motors] + '\n    <motor name="shoulder" joint="shoulder" gear="1" ctrlrange="-100 100"/>' + \
        text[motors:]
    path = tmp_path / "armed.xml"
    path.write_text(text)
    return path


def _armed_stand(tmp_path: Path, stated: dict) -> Path:
    _biped_with_an_arm(tmp_path)
    kinds = ("hip", "knee", "ankle", "hip_roll", "ankle_roll", "hip_yaw")
    legs = {side: {kind: f"{kind}_{s}" for kind in kinds} for side, s in (("left", "l"), ("right", "r"))}
    model = {"mjcf": "armed.xml", "torso": "torso", "legs": legs,
             "root": {"forward": "root_x", "up": "root_z", "pitch": "root_pitch", "lateral": "root_y",
                      "yaw": "root_yaw", "roll": "root_roll"}, **stated}
    return _variant(tmp_path, lambda data: data.update(model=model), ROOT / "machines" / "stand3d.yaml",
                    "armed.yaml")


@pytest.mark.physics
def test_a_held_joint_is_servoed_alike_on_both_steps(monkeypatch, tmp_path):
    held = {"held": [{"joint": "shoulder", "target": 0.4, "kp": 200, "kd": 20}], "start": {"height": 0.93}}
    spec = load_machine(_armed_stand(tmp_path, held))
    biped = body_of(spec).biped
    assert biped.start_qpos[biped.held.qpos[0]] == 0.4  # held joints start at their targets
    runs = {}
    for env in ("0", "1"):
        monkeypatch.setenv(native.ENV, env)
        runs[env] = simulate(spec, duration=2.0, record=True)
    a, b = runs["0"], runs["1"]
    assert not a.metrics["fell"] and not b.metrics["fell"]
    shoulder = int(biped.held.qpos[0])
    arm = a.timeseries["qpos"][:, shoulder]
    assert abs(arm[-1] - 0.4) < 0.02  # held against gravity by its own servo
    assert np.allclose(a.timeseries["qpos"], b.timeseries["qpos"], rtol=0, atol=1e-9)
    assert a.timeseries["torque"].shape[-1] == 12  # the report's torques stay the leg channels'
    passive = simulate(load_machine(_armed_stand(tmp_path, {"passive": ["shoulder"]})), duration=2.0)
    assert passive.metrics["simulated_s"] > 0.0  # a passive arm binds and runs (it swings freely)


def test_a_start_height_and_pose_place_the_body(tmp_path):
    import mujoco

    start = {"height": 1.1, "pose": [{"joint": "shoulder", "angle": 0.3}, {"joint": "knee_l", "angle": -0.2}]}
    spec = load_machine(_armed_stand(tmp_path, {"passive": ["shoulder"], "start": start}))
    body = body_of(spec)
    data = mujoco.MjData(body.model)
    data.qpos[:] = qpos = body.biped.start_qpos
    mujoco.mj_kinematics(body.model, data)
    assert data.xpos[body.biped.root_body][2] == pytest.approx(1.1, abs=1e-12)
    model = body.model
    assert [qpos[model.jnt_qposadr[model.joint(n).id]] for n in ("shoulder", "knee_l")] == [0.3, -0.2]


def test_a_start_is_checked(tmp_path):
    path = _armed_stand(tmp_path, {"passive": ["shoulder"], "start": {"height": 1.0, "on_ground": True}})
    _, findings = check_machine_file(path)
    assert [(f.rule, f.location.json_path, f.message) for f in findings] == [
        ("schema.not", "/model/start", "'model.start': give `height` or `on_ground`, not both")]
    pose = {"on_ground": True, "pose": [{"joint": "sholder", "angle": 0.1}]}
    errors = _errors(_armed_stand(tmp_path, {"passive": ["shoulder"], "start": pose}))
    assert [where for where, _ in errors] == ["/model/start/pose/0/joint"]
    assert errors[0][1].startswith("joint 'sholder' not in model; did you mean 'shoulder',")


def test_cmu_turned_to_face_x_binds_but_for_its_ankle_roll(tmp_path):
    """dm_control's CMU humanoid faces -y with its root frame y up (euler="90 0 0"): turned 90 degrees it
    faces +x and every leg hinge binds within 0.5 rad but the ankle roll, which CMU has not (its foot's rz
    hinge turns about the shin's long axis)."""
    import mujoco

    from fsmtool.body.locate import package_root

    path = package_root("dm_control") / "suite" / "humanoid_CMU.xml"
    names = [mujoco.MjModel.from_xml_path(str(path)).joint(j).name for j in range(1, 57)]
    parts = {"hip": "femurrx", "knee": "tibiarx", "ankle": "footrx", "hip_roll": "femurrz",
             "ankle_roll": "footrz", "hip_yaw": "femurry", "foot": "foot"}
    sides = (("left", "l"), ("right", "r"))
    legs = {side: {part: s + joint for part, joint in parts.items()} for side, s in sides}
    bound = {joint for leg in legs.values() for part, joint in leg.items() if part != "foot"}
    model = {"package": "dm_control", "mjcf": "suite/humanoid_CMU.xml", "root": {"free": "root"},
             "turn": 1.5707963267948966, "axis_tolerance": 0.5, "legs": legs,
             "passive": [n for n in names if n not in bound]}
    path = _variant(tmp_path, lambda data: data.update(model=model), ROOT / "machines" / "stand3d.yaml")
    errors = _errors(path)
    assert [where for where, _ in errors] == ["/model/legs/left/ankle_roll/joint",
                                              "/model/legs/right/ankle_roll/joint"]
    assert "90 degrees (1.57 rad) off it" in errors[0][1]
