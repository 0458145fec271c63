"""A 3D body is another binding: channel sets, the law in three planes, 3D keys, their checks and runs."""

from __future__ import annotations

import textwrap
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from tests_binding import bound_mapping, machine_head

from fsmtool.body import load_body
from fsmtool.body.channels import PLANAR, SAGITTAL_PLANE, SPATIAL, TRANSVERSE_PLANE
from fsmtool.body.played import joint_pose
from fsmtool.check.feasibility import check_machine_feasibility
from fsmtool.cli.checked import check_file
from fsmtool.load import dump_machine, load_file, load_machine
from fsmtool.sim import control
from fsmtool.sim.feedback import Layout, compile_gains
from fsmtool.sim.params import BatchParams
from fsmtool.sim.program import compile_program
from fsmtool.sim.trial import simulate
from fsmtool.spec.machine import Stance

ROOT = Path(__file__).resolve().parents[1]
WALK3D = ROOT / "machines" / "walk3d.yaml"
STAND3D = ROOT / "machines" / "stand3d.yaml"


def test_the_3d_channel_set_extends_the_planar_one_in_its_order():
    assert SPATIAL.names[:7] == PLANAR.names
    assert [p.name for p in SPATIAL.planes] == ["sagittal", "coronal", "transverse"]
    assert SPATIAL.leg_names == ("hip_l", "hip_r", "knee_l", "knee_r", "ankle_l", "ankle_r", "hip_roll_l",
                                 "hip_roll_r", "ankle_roll_l", "ankle_roll_r", "hip_yaw_l", "hip_yaw_r")
    assert PLANAR.leg_names == PLANAR.names[1:]


def test_a_plane_is_found_by_name_with_its_trunk_and_hips():
    """The heading is the transverse plane's trunk and the hip yaws its hips (what a turn shifts)."""
    turn = SPATIAL.plane(TRANSVERSE_PLANE)
    assert SPATIAL.names[turn.trunk] == "heading"
    assert [SPATIAL.names[c] for c in turn.hips] == ["hip_yaw_l", "hip_yaw_r"]
    assert PLANAR.plane(SAGITTAL_PLANE) is SPATIAL.plane(SAGITTAL_PLANE)
    with pytest.raises(KeyError, match="the planar channels have no transverse plane"):
        PLANAR.plane(TRANSVERSE_PLANE)


def test_3d_roles_are_outward_for_the_leg_that_plays_them_and_the_heading_is_never_mirrored():
    machine = load_machine(WALK3D)
    state = machine.states[0]
    machine = replace(machine, states=(replace(state, targets={**state.targets, "torso_roll": 0.05,
                                                                "heading": 0.2, "swing_hip_yaw": 0.1}),
                                       *machine.states[1:]))
    program = compile_program(machine)
    ch = {name: i for i, name in enumerate(program.channels)}
    roll = state.targets["swing_hip_roll"]
    written, mirrored = 0, 2  # lift as written (left stance), then lift mirrored (right stance)
    assert program.phases[written].stance == "left" and program.phases[mirrored].stance == "right"
    # the swing leg's abduction: the right leg's outward is a negative roll about +x, the left's positive
    assert program.target[written, ch["hip_roll_r"]] == pytest.approx(-roll)
    assert program.target[mirrored, ch["hip_roll_l"]] == pytest.approx(roll)
    # the lean toward the stance leg: toward +y (left) is a negative roll about +x
    assert program.target[written, ch["torso_roll"]] == pytest.approx(-0.05)
    assert program.target[mirrored, ch["torso_roll"]] == pytest.approx(0.05)
    assert program.target[written, ch["heading"]] == program.target[mirrored, ch["heading"]] == 0.2
    # the swing thigh's yaw is toe-out relative to the heading
    assert program.target[written, ch["hip_yaw_r"]] == pytest.approx(0.2 - 0.1)
    assert program.target[mirrored, ch["hip_yaw_l"]] == pytest.approx(0.2 + 0.1)


def test_the_stance_hip_takes_the_trunk_rule_in_every_plane():
    rng = np.random.default_rng(3)
    c = len(SPATIAL.names)
    kp, kd = rng.uniform(100, 500, (1, c)), rng.uniform(10, 50, (1, c))
    angles, velocities, targets = (rng.normal(size=(1, c)) for _ in range(3))
    rules = dict(hip_world=np.array([[0.0, 1.0]]), hip_stance=np.array([[1.0, 0.0]]),
                 stance_share=np.array([1.0]))
    tau = control.simbicon_torques(angles, velocities, targets, kp, kd, **rules, channels=SPATIAL)
    legs = list(SPATIAL.legs)
    for plane in SPATIAL.planes:
        trunk = control.pd_torque(kp[0, plane.trunk], kd[0, plane.trunk], targets[0, plane.trunk],
                                  angles[0, plane.trunk], velocities[0, plane.trunk])
        left, right = (legs.index(h) for h in plane.hips)
        world = angles[0, plane.hips[1]] + angles[0, plane.trunk]  # the swing (right) thigh, world frame
        world_v = velocities[0, plane.hips[1]] + velocities[0, plane.trunk]
        swing = control.pd_torque(kp[0, plane.hips[1]], kd[0, plane.hips[1]], targets[0, plane.hips[1]],
                                  world, world_v)
        assert tau[0, right] == pytest.approx(swing)
        assert tau[0, left] == pytest.approx(-trunk - swing)
    planar = control.simbicon_torques(angles[:, :7], velocities[:, :7], targets[:, :7], kp[:, :7],
                                      kd[:, :7], **rules)
    np.testing.assert_array_equal(tau[:, :6], planar)  # the sagittal plane is the planar law, exactly


def test_compiled_gains_give_the_3d_law_with_foot_placement_in_both_planes():
    biped = load_body("biped3d").biped
    program = compile_program(load_machine(WALK3D))
    params = BatchParams.repeat(program, 1)
    layout = Layout.of(biped.model)
    matrices = compile_gains(program, params, biped, layout)
    obs = layout.new_rows(1)
    obs[0, :layout.one] = np.random.default_rng(4).normal(size=layout.one)
    sensors = obs[:, layout.sensor:layout.one]
    for phase in range(program.n_phase):
        target = params.target[0, phase][None].copy()
        ankle = sensors[0, biped.ankle_pos[program.stance_side[phase]]:][:2]
        com, com_v = biped.com_position(sensors)[0], biped.com_velocity(sensors)[0]
        feedback = ((params.cd, params.cv), (params.cd_lateral, params.cv_lateral))
        for plane, (cd, cv) in zip(SPATIAL.planes[:2], feedback, strict=True):
            axis = plane.balance_axis
            offset = control.balance_offset(cd[0, phase], cv[0, phase], com[axis], ankle[axis], com_v[axis])
            target[:, list(plane.hips)] += program.hip_world[phase] * offset
        angles = biped.angles(obs)
        velocities = biped.velocities(obs)
        expected = control.simbicon_torques(
            angles, velocities, target, params.kp[:, phase], params.kd[:, phase],
            program.hip_world[phase][None], program.hip_stance[phase][None],
            program.stance_share[phase][None], SPATIAL) * biped.ctrl_per_torque
        np.testing.assert_allclose(matrices[0, phase] @ obs[0], expected[0], rtol=1e-10, atol=1e-9)


def test_a_3d_machine_round_trips_and_a_planar_dump_keeps_its_keys(tmp_path):
    machine = load_machine(WALK3D)
    path = tmp_path / "walk3d.yaml"
    path.write_text(dump_machine(machine, str(tmp_path)))
    again = load_machine(path)
    assert replace(again, source=machine.source) == machine
    assert "cd_lateral" in path.read_text()
    planar = dump_machine(load_machine(ROOT / "machines" / "walk.yaml"))
    assert "lateral" not in planar and "roll" not in planar


def _write(tmp_path, text: str) -> Path:
    path = tmp_path / "m.yaml"
    path.write_text(textwrap.dedent(text))
    return path


def test_a_3d_key_on_a_planar_body_is_a_located_error(tmp_path):
    path = _write(tmp_path, """\
        version: 1
        name: m
        gains: {torso: {kp: 300, kd: 30}, hip: {kp: 300, kd: 30}, knee: {kp: 300, kd: 30},
                ankle: {kp: 300, kd: 30}, hip_roll: {kp: 300, kd: 30}}
        balance: {cd: 0, cv: 0.2, cd_lateral: 0.5}
        states:
          - {name: a, duration: 0.3, targets: {swing_hip: 0.4, swing_hip_roll: 0.1}}
        """)
    _, findings = check_file(path)
    dims = [(f.location.line, f.location.column, f.message) for f in findings
            if f.rule == "semantics.dimensions"]
    # at the keys: gains hip_roll, balance cd_lateral, the state's swing_hip_roll
    assert [(line, col) for line, col, _ in dims] == [(4, 35), (5, 27), (7, 56)]
    assert all("model 'biped2d' is planar" in message for *_, message in dims)


def test_a_planar_machine_on_the_3d_body_is_one_located_error(tmp_path):
    text = (ROOT / "machines" / "walk.yaml").read_text().replace("model: biped2d", "model: biped3d")
    path = tmp_path / "walk.yaml"
    path.write_text(text)
    _, findings = check_file(path)
    dims = [f for f in findings if f.rule == "semantics.dimensions"]
    assert len(dims) == 1 and "is 3D" in dims[0].message and dims[0].location.json_path == "/model"
    assert not [f for f in findings if f.rule == "semantics.gains"]  # said once, not per 3D joint


def test_a_3d_target_beyond_its_joint_names_the_joint_and_the_side(tmp_path):
    text = WALK3D.read_text().replace("swing_hip_roll: 0.05", "swing_hip_roll: 0.9", 1)
    path = tmp_path / "walk3d.yaml"
    path.write_text(text)
    _, findings = check_file(path)
    limits = [f for f in findings if f.rule == "semantics.joint-limit"]
    assert len(limits) == 1
    assert "'hip_roll_r'" in limits[0].message and "'swing_hip_roll'" in limits[0].message
    assert limits[0].location.json_path == "/states/0/targets/swing_hip_roll"


def test_the_3d_static_checks_find_a_swing_foot_in_the_ground_and_a_held_pose_that_falls():
    walk = load_machine(WALK3D)
    lift = walk.states[0]
    buried = replace(lift, targets={**lift.targets, "swing_hip": 0.0, "swing_knee": 0.0,
                                    "stance_knee": -0.8, "stance_ankle": 0.4})
    found = check_machine_feasibility(replace(walk, states=(buried, walk.states[1])))
    assert [f.rule for f in found] == ["feasibility.swing-foot-below-ground"]
    stand = load_machine(STAND3D)
    pose = stand.states[0]
    leaning = replace(pose, targets={**pose.targets, "torso": -0.8, "stance_ankle": 0.5})
    found = check_machine_feasibility(replace(stand, states=(leaning,)))
    assert [f.rule for f in found] == ["feasibility.com-outside-support"]
    assert check_machine_feasibility(stand) == [] and check_machine_feasibility(walk) == []


def test_a_key_pose_is_put_on_the_model_as_the_interpreter_reads_it():
    from fsmtool.check.feasibility.spatial import posed_data

    biped = load_body("biped3d").biped
    state = load_machine(WALK3D).states[1]
    pose = joint_pose(state, Stance.LEFT, spatial=True)
    data = posed_data(biped, pose)
    angles = biped.angles(np.array(data.qpos)[None])[0]
    for name, value in pose.items():
        assert angles[SPATIAL.index(name)] == pytest.approx(value)


@pytest.mark.physics
def test_a_side_push_moves_the_3d_body_sideways_and_is_reported_with_its_angle(tmp_path):
    scenario_path = tmp_path / "left.yaml"
    scenario_path.write_text("kind: scenario\nversion: 1\nname: left\npushes:\n"
                             "  - {at: 0.5, force: 100, duration: 0.1, body: torso, direction: left}\n")
    run = simulate(load_machine(STAND3D), duration=1.5, scenario=load_file(scenario_path))
    metrics = run.metrics
    assert metrics["lateral_distance_m"] > 0.005 and not metrics["fell"]
    assert metrics["lateral_speed_mps"] == pytest.approx(metrics["lateral_distance_m"] / 1.5)
    assert metrics["perturbations"][0]["angle_deg"] == 90.0
    assert "lateral_distance_m" not in simulate(load_machine(ROOT / "machines" / "stand.yaml"),
                                                duration=0.2).metrics


def _bound(tmp_path, model: dict | None = None) -> Path:
    """walk3d bound by path to the bundled biped3d.xml (or by the `model:` mapping ``model``)."""
    model = model or bound_mapping("biped3d", "models/biped3d.xml", package="fsmtool")
    body = WALK3D.read_text().split("units:", 1)[1]
    path = tmp_path / "bound3d.yaml"
    path.write_text(machine_head("bound3d", model) + "units:" + body)
    return path


def test_any_3d_mjcf_binds_through_the_model_key_and_runs_as_the_bundled_one(tmp_path):
    machine = load_machine(_bound(tmp_path))
    assert machine.model.spatial and machine.roles == load_machine(WALK3D).roles
    again = tmp_path / "again.yaml"
    again.write_text(dump_machine(machine, str(tmp_path)))
    assert load_machine(again).model == machine.model
    bound = simulate(machine, duration=1.0).metrics
    bundled = simulate(load_machine(WALK3D), duration=1.0).metrics
    assert [bound[k] for k in ("distance_m", "lateral_distance_m", "steps")] == \
        [bundled[k] for k in ("distance_m", "lateral_distance_m", "steps")]


def test_a_3d_binding_gives_its_3d_joints_all_together(tmp_path):
    model = bound_mapping("biped3d", "models/biped3d.xml", package="fsmtool")
    partial = {**model, "root": {k: v for k, v in model["root"].items() if k not in ("yaw", "roll")}}
    _, findings = check_file(_bound(tmp_path, partial))
    assert [(f.rule, f.location.json_path) for f in findings] == [("schema.required", "/model/root")]
    assert "lateral, yaw, roll are given together" in findings[0].message
    left = {k: v for k, v in model["legs"]["left"].items() if k not in ("hip_roll", "ankle_roll", "hip_yaw")}
    planar_legs = {**model, "legs": {**model["legs"], "left": left}}
    _, findings = check_file(_bound(tmp_path, planar_legs))
    found = [(f.rule, f.location.json_path) for f in findings if f.rule == "semantics.model"]
    assert found == [("semantics.model", "/model/legs/left")]


def test_a_turn_on_a_planar_body_is_a_located_error(tmp_path):
    (tmp_path / "walk.yaml").write_text((ROOT / "machines" / "walk.yaml").read_text())
    path = tmp_path / "turn.yaml"
    path.write_text("version: 1\nkind: composite\nname: turn\nschedule:\n"
                    "  - {machine: walk.yaml, until: 2.0}\n"
                    "  - {machine: walk.yaml, until: 4.0, heading: 0.2}\n")
    _, findings = check_file(path)
    found = [(f.rule, f.location.line, f.location.json_path) for f in findings if f.severity.value == "error"]
    assert found == [("composite.dimensions", 6, "/schedule/1/heading")]


def test_foot_placement_in_3d_is_measured_along_the_heading():
    axes = control.placement_axes(np.array([0.0, np.pi / 2]))
    np.testing.assert_allclose([a[0] for a in axes[0]], [1.0, 0.0])  # h = 0: forward is x, left is y
    np.testing.assert_allclose([a[0] for a in axes[1]], [0.0, 1.0])
    np.testing.assert_allclose([a[1] for a in axes[0]], [0.0, 1.0], atol=1e-15)  # turned left: forward +y
    np.testing.assert_allclose([a[1] for a in axes[1]], [-1.0, 0.0], atol=1e-15)
