"""A free-joint root (issue 22): its angles are the six-joint root's, and biped3d_free walks as biped3d."""

from __future__ import annotations

import math
import re
from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np
import pytest

from fsmtool import native
from fsmtool.body import free
from fsmtool.body.bind import load_body
from fsmtool.body.problems import model_problems
from fsmtool.load import load_file
from fsmtool.sim.feedback import Layout
from fsmtool.sim.trial import simulate

ROOT = Path(__file__).resolve().parents[1]
MODELS = ROOT / "fsmtool" / "models"
ANGLE_TOLERANCE = 1e-9  # [rad], [rad/s] the bound; measured: 4e-15
SIX_JOINTS = ("root_x", "root_y", "root_z", "root_yaw", "root_pitch", "root_roll")


def _rows(body, qpos, qvel) -> np.ndarray:
    """One observation row of ``body`` at the state (qpos, qvel), its free root's angles derived."""
    layout = Layout.of(body.model, body.biped)
    obs = layout.new_rows(1)
    obs[0, :body.model.nq], obs[0, layout.qvel:layout.sensor] = qpos, qvel
    derive = layout.deriver(obs, body.biped)
    if derive is not None:
        derive()
    return obs


def _same_pose_on_the_free_root(six, free_body, data):
    """The free root's (qpos, qvel) of the six-joint root's pose and motion in ``data``."""
    pelvis = six.model.body("pelvis").id
    velocity = np.zeros(6)  # [angular, linear] in the pelvis frame
    mujoco.mj_objectVelocity(six.model, data, mujoco.mjtObj.mjOBJ_BODY, pelvis, velocity, 1)
    qpos = np.concatenate([data.xpos[pelvis], data.xquat[pelvis], data.qpos[6:]])
    # a free joint's qvel: the linear velocity in the world frame, the angular one in the body frame
    qvel = np.concatenate([data.qvel[:3], velocity[:3], data.qvel[6:]])
    return qpos, qvel


def test_a_free_root_reads_the_six_joint_roots_angles_and_rates():
    six, free_body = load_body("biped3d"), load_body("biped3d_free")
    rng = np.random.default_rng(22)
    data = mujoco.MjData(six.model)
    worst = 0.0
    for _ in range(300):
        data.qpos[:] = six.model.qpos0 + rng.normal(0.0, 0.4, six.model.nq)
        data.qpos[3] = rng.uniform(-3.0, 3.0)  # any heading within a turn
        data.qvel[:] = rng.normal(0.0, 2.0, six.model.nv)
        mujoco.mj_forward(six.model, data)
        qpos, qvel = _same_pose_on_the_free_root(six, free_body, data)
        a, b = _rows(six, data.qpos, data.qvel), _rows(free_body, qpos, qvel)
        for read in ("angles", "velocities"):
            got, want = getattr(free_body.biped, read)(b), getattr(six.biped, read)(a)
            worst = max(worst, float(np.abs(got - want).max()))
        assert six.biped.hip_z(a[0]) == pytest.approx(free_body.biped.hip_z(b[0]), abs=1e-12)
    assert worst < ANGLE_TOLERANCE


def test_the_quaternion_of_the_angles_reads_back_and_the_yaw_unwraps():
    angles = np.array([[0.3, -0.2, 0.1], [3.0, 0.4, -0.5], [-2.9, 1.2, 0.7]])
    quat = free.quaternion(*angles.T)
    assert np.allclose(free.euler(quat), angles, atol=1e-14)
    # a heading that passed +pi reads on past it, as the six-joint root's hinge does
    past = free.quaternion(math.pi + 0.2, 0.0, 0.0)
    assert free.euler(past, np.array([math.pi - 0.1]))[0, 0] == pytest.approx(math.pi + 0.2, abs=1e-12)


def test_biped3d_free_is_biped3d_with_one_free_joint():
    six, free_body = load_body("biped3d"), load_body("biped3d_free")
    a, b = six.model, free_body.model
    assert b.nq == a.nq + 1 and b.nv == a.nv and b.nu == a.nu and b.nbody == a.nbody
    assert np.array_equal(a.body_mass, b.body_mass) and np.array_equal(a.body_inertia, b.body_inertia)
    assert np.array_equal(a.geom_size, b.geom_size) and np.array_equal(a.body_pos, b.body_pos)
    assert int(b.jnt_type[0]) == int(mujoco.mjtJoint.mjJNT_FREE) and b.joint(0).name == "root"
    assert not b.dof_armature[:6].any()  # as biped3d's root joints: no rotor inertia on the root
    # the MJCF is biped3d's with the six root joints replaced by the free joint, token for token
    tokens = lambda p: re.sub(r"<!--.*?-->", "", p.read_text(), flags=re.S).split()  # noqa: E731
    six_text = " ".join(tokens(MODELS / "biped3d.xml")).replace('model="biped3d"', 'model="biped3d_free"')
    six_text = re.sub(r'<joint name="root_x".*?<joint name="root_roll"[^>]*/>', '<freejoint name="root"/>',
                      six_text)
    assert not any(name in six_text for name in SIX_JOINTS)
    assert six_text == " ".join(tokens(MODELS / "biped3d_free.xml"))


def test_a_free_root_binding_validates_and_names_a_wrong_one():
    legs = {side: {"hip": f"hip_{s}", "knee": f"knee_{s}", "ankle": f"ankle_{s}", "hip_roll": f"hip_roll_{s}",
                   "ankle_roll": f"ankle_roll_{s}", "hip_yaw": f"hip_yaw_{s}"}
            for side, s in (("left", "l"), ("right", "r"))}
    from fsmtool.load.model import build_model_ref, model_data

    binding = build_model_ref({"package": "fsmtool", "mjcf": "models/biped3d_free.xml", "torso": "torso",
                               "root": {"free": "root"}, "legs": legs}, None, 1.0)
    assert binding.spatial and binding.free_root == "root" and model_problems(binding) == []
    assert model_data(binding)["root"] == {"free": "root"}
    wrong = replace(binding, free_root="hip_l")
    problems = dict(model_problems(wrong))
    assert "root free joint 'hip_l' must be a free joint; it is a hinge" in problems["/model/root/free/joint"]
    six = replace(binding, mjcf="models/biped3d.xml", free_root="root_x")
    assert "must be a free joint; it is a slide" in dict(model_problems(six))["/model/root/free/joint"]


def test_a_free_root_with_other_root_keys_is_a_located_schema_error(tmp_path):
    import json

    import yaml

    from fsmtool.cli.checked import check_file as check_machine_file

    data = yaml.safe_load((ROOT / "machines" / "stand3d.yaml").read_text())
    legs = {side: {k: f"{k}_{s}" for k in ("hip", "knee", "ankle", "hip_roll", "ankle_roll", "hip_yaw")}
            for side, s in (("left", "l"), ("right", "r"))}
    data["model"] = {"package": "fsmtool", "mjcf": "models/biped3d_free.xml", "legs": legs,
                     "root": {"free": "root", "pitch": "root"}}
    path = tmp_path / "both.yaml"
    path.write_text(json.dumps(data))
    _, findings = check_machine_file(path)
    assert [(f.rule, f.location.json_path) for f in findings] == [("schema.max-properties", "/model/root")]
    assert "has 2 keys (free, pitch); at most 1 is allowed: a free root is `{free: JOINT}` alone" in \
        findings[0].message


@pytest.mark.skipif(not native.status()[0], reason="the numpy step is forced or not built")
@pytest.mark.physics
def test_a_free_root_runs_alike_on_both_steps(monkeypatch):
    spec = replace(load_file(ROOT / "machines" / "walk3d.yaml"), model="biped3d_free")
    runs = {}
    for env in ("0", "1"):
        monkeypatch.setenv(native.ENV, env)
        runs[env] = simulate(spec, duration=3.0, record=True)
    a, b = runs["0"].timeseries, runs["1"].timeseries
    assert np.array_equal(a["phase"], b["phase"]) and np.array_equal(a["contact"], b["contact"])
    assert np.allclose(a["angle"], b["angle"], rtol=0, atol=1e-9)
    assert runs["0"].metrics["distance_m"] == pytest.approx(runs["1"].metrics["distance_m"], abs=1e-9)


WALK_SPEED_SHARE = 0.05  # the bounds: speed within 5 %, sideways drift within 0.2 m
WALK_DRIFT = 0.2  # [m]


@pytest.mark.slow
@pytest.mark.physics
def test_walk3d_on_a_free_root_walks_30_s_as_on_six_joints():
    spec = load_file(ROOT / "machines" / "walk3d.yaml")
    six = simulate(spec, duration=30.0).metrics
    on_free = simulate(replace(spec, model="biped3d_free"), duration=30.0).metrics
    assert not six["fell"] and not on_free["fell"] and on_free["simulated_s"] == 30.0
    assert abs(on_free["mean_speed_mps"] / six["mean_speed_mps"] - 1.0) < WALK_SPEED_SHARE
    assert abs(on_free["lateral_distance_m"] - six["lateral_distance_m"]) < WALK_DRIFT


@pytest.mark.parametrize("mode", ["l", "r"])
def test_the_3d_planted_model_is_the_same_on_both_roots(mode):
    """The transition checks' one-foot-planted dynamics: the same leg torques, swing sole and torso pitch
    of a motion on the free root as on the six joints (the free root's qvel from its angles' rates)."""
    pytest.importorskip("casadi")
    from fsmtool.check.feasibility.engine import engine_for

    six, on_free = (engine_for(name).planted(mode) for name in ("biped3d", "biped3d_free"))
    assert six.names == on_free.names
    rng = np.random.default_rng(22)
    n = len(six.names)
    for _ in range(5):
        r, v, a = rng.uniform(-0.3, 0.3, n), rng.uniform(-2, 2, n), rng.uniform(-20, 20, n)
        np.testing.assert_allclose(np.array(on_free.inverse(r, v, a)), np.array(six.inverse(r, v, a)),
                                   rtol=1e-9, atol=1e-8)
        np.testing.assert_allclose(np.array(on_free.swing_sole(r)), np.array(six.swing_sole(r)), atol=1e-12)
        assert float(on_free.torso(r)) == pytest.approx(float(six.torso(r)), abs=1e-12)


HALF = "0.7071067811865476"  # sqrt(1/2): the quaternion of a quarter turn about x


def _y_up_root(path: Path) -> Path:
    """biped3d_free with its pelvis frame turned 90 degrees about x (y up, as CMU's root) and everything
    in it turned back: the same body in the world, its free joint resting at quat (0.707, 0.707, 0, 0).
    Written as text: a quarter turn maps (x, y, z) to (x, z, -y) exactly, and MjSpec.to_xml would round
    the quaternions to 1e-8, enough to lift a foot off the floor."""
    lines, out, inside = (MODELS / "biped3d_free.xml").read_text().splitlines(), [], 0
    turn_back = lambda v: f"{v[0]} {v[2]} {-v[1] if v[1] else 0.0}"  # noqa: E731  Rx(-90 deg)
    for line in lines:
        if '<body name="pelvis"' in line:
            inside = 1
            out.append(line.replace('pos="0 0 0.9275"', f'pos="0 0 0.9275" quat="{HALF} {HALF} 0 0"'))
            continue
        direct = inside and line.startswith("      <") and not line.startswith("       ")
        if direct and ("<camera" in line or "xyaxes" in line):
            continue  # its view would need turning too; fsmtool adds its own camera
        if direct and line.strip().startswith(("<inertial", "<geom", "<body")):
            pos = re.search(r'pos="([^"]*)"', line)
            if pos:
                values = [float(x) for x in pos.group(1).split()]
                line = line.replace(pos.group(0), f'pos="{turn_back(values)}" quat="{HALF} -{HALF} 0 0"', 1)
        if line.startswith("    </body>"):
            inside = 0
        out.append(line)
    path.write_text("\n".join(out) + "\n")
    return path


@pytest.mark.physics
def test_a_free_root_reads_its_angles_from_its_rest_orientation(monkeypatch, tmp_path):
    """A root frame that is not the world's at rest (CMU's is y up) reads the angles of the body, not of
    its frame: the same as biped3d_free's on the same pose, and walk3d runs alike on both steps."""
    _y_up_root(tmp_path / "y_up.xml")
    legs = {side: {k: f"{k}_{s}" for k in ("hip", "knee", "ankle", "hip_roll", "ankle_roll", "hip_yaw")}
            for side, s in (("left", "l"), ("right", "r"))}
    from fsmtool.load.model import build_model_ref

    binding = build_model_ref({"mjcf": "y_up.xml", "torso": "torso", "root": {"free": "root"}, "legs": legs},
                              None, 1.0)
    binding = replace(binding, base=str(tmp_path))
    assert model_problems(binding) == []
    y_up, plain = load_body(binding), load_body("biped3d_free")
    assert np.allclose(y_up.biped.free_rest, [math.sqrt(0.5), math.sqrt(0.5), 0.0, 0.0])
    rng = np.random.default_rng(5)
    half = math.sqrt(0.5)
    for _ in range(20):
        qpos, qvel = plain.model.qpos0.copy(), rng.normal(0.0, 2.0, plain.model.nv)
        qpos[3:7] = free.quaternion(*rng.uniform(-1.0, 1.0, 3))[0]
        turned = qpos.copy()
        turned[3:7] = free.compose(qpos[None, 3:7], np.array([half, half, 0.0, 0.0]))[0]
        turned_v = qvel.copy()
        turned_v[3:6] = free.matrix(np.array([half, half, 0.0, 0.0])).T @ qvel[3:6]  # the frame's turn undone
        a, b = _rows(plain, qpos, qvel), _rows(y_up, turned, turned_v)
        assert np.allclose(y_up.biped.angles(b), plain.biped.angles(a), atol=1e-12)
        assert np.allclose(y_up.biped.velocities(b), plain.biped.velocities(a), atol=1e-12)
    spec = load_file(ROOT / "machines" / "walk3d.yaml")
    runs = {}
    for env in ("0", "1"):
        monkeypatch.setenv(native.ENV, env)
        runs[env] = simulate(replace(spec, model=binding), duration=3.0).metrics
    reference = simulate(replace(spec, model="biped3d_free"), duration=3.0).metrics
    assert not runs["0"]["fell"]
    assert runs["0"]["distance_m"] == pytest.approx(runs["1"]["distance_m"], abs=1e-9)
    assert runs["0"]["distance_m"] == pytest.approx(reference["distance_m"], abs=1e-6)


def test_a_turn_faces_a_model_built_along_y_to_x(tmp_path):
    """A model built facing -y (its pelvis turned -90 degrees about z), turned back by the binding's
    `turn`, binds and stands as biped3d_free does; a turn on a jointed root is refused at /model/turn."""
    pelvis = '<body name="pelvis" pos="0 0 0.9275"'
    text = (MODELS / "biped3d_free.xml").read_text().replace(pelvis, f'{pelvis} quat="{HALF} 0 0 -{HALF}"')
    (tmp_path / "along_y.xml").write_text(text)
    legs = {side: {k: f"{k}_{s}" for k in ("hip", "knee", "ankle", "hip_roll", "ankle_roll", "hip_yaw")}
            for side, s in (("left", "l"), ("right", "r"))}
    from fsmtool.load.model import build_model_ref

    raw = {"mjcf": "along_y.xml", "torso": "torso", "root": {"free": "root"}, "legs": legs}
    facing_y = replace(build_model_ref(raw, None, 1.0), base=str(tmp_path))
    assert "hip joint 'hip_l' turns about [-1.0, 0.0, 0.0]" in dict(model_problems(facing_y))[
        "/model/legs/left/hip/joint"]
    turned = replace(facing_y, turn=math.pi / 2)
    assert model_problems(turned) == []
    stand = load_file(ROOT / "machines" / "stand3d.yaml")
    on_turned = simulate(replace(stand, model=turned), duration=2.0).metrics
    plain = simulate(replace(stand, model="biped3d_free"), duration=2.0).metrics
    assert not on_turned["fell"]
    assert on_turned["distance_m"] == pytest.approx(plain["distance_m"], abs=1e-6)
    jointed = replace(load_body("biped3d").binding, mjcf="models/biped3d.xml", package="fsmtool", turn=0.5)
    assert "turn turns a free root's body at load" in dict(model_problems(jointed))["/model/turn"]
