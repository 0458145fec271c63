"""The bundled 3D biped's MJCF: the bound names and axes, Winter's masses, mirrored legs, soles down."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from fsmtool.body.locate import bundled_path

HEIGHT, MASS = 1.75, 75.0  # [m], [kg]: the adult of docs/models.md
# Winter (2009), Table 4.1: segment mass fractions of the body mass.
FRACTIONS = {"pelvis": 0.142, "torso": 0.678 - 0.142, "thigh": 0.100, "shank": 0.0465, "foot": 0.0145}
ROOT = [("root_x", "slide", (1, 0, 0)), ("root_y", "slide", (0, 1, 0)), ("root_z", "slide", (0, 0, 1)),
        ("root_yaw", "hinge", (0, 0, 1)), ("root_pitch", "hinge", (0, -1, 0)),
        ("root_roll", "hinge", (1, 0, 0))]
# (body, joints with their axes in order) per leg, the side's suffix left out
LEG = [("thigh", [("hip_roll", (1, 0, 0)), ("hip", (0, -1, 0)), ("hip_yaw", (0, 0, 1))]),
       ("shank", [("knee", (0, -1, 0))]),
       ("foot", [("ankle", (0, -1, 0)), ("ankle_roll", (1, 0, 0))])]
LEG_JOINTS = [f"{name}_{side}" for side in "lr" for _, joints in LEG for name, _ in joints]
MIRRORED = ("hip_roll", "hip_yaw", "ankle_roll")  # about +x or +z: the right range is the left one negated
CONTACTS = ["foot_l", "foot_r", "pelvis", "torso", "thigh_l", "thigh_r", "shank_l", "shank_r"]


@pytest.fixture(scope="module")
def model():
    return mujoco.MjModel.from_xml_path(str(bundled_path("biped3d")))


def joints_of(model, body):
    """Names of the joints of ``body``, in MJCF order."""
    first, count = model.body(body).jntadr[0], model.body(body).jntnum[0]
    return [model.joint(j).name for j in range(first, first + count)]


def zero_pose(model, **angles):
    data = mujoco.MjData(model)
    for joint, angle in angles.items():
        data.qpos[model.joint(joint).qposadr[0]] = angle
    mujoco.mj_forward(model, data)
    return data


def test_root_is_six_plain_joints_in_order_on_the_pelvis(model):
    assert model.opt.timestep <= 0.001
    assert model.body(model.body("pelvis").parentid[0]).name == "world"
    assert joints_of(model, "pelvis") == [name for name, _, _ in ROOT]
    for name, kind, axis in ROOT:
        joint = model.joint(name)
        assert joint.type[0] == getattr(mujoco.mjtJoint, f"mjJNT_{kind.upper()}"), name
        np.testing.assert_array_equal(joint.axis, axis, err_msg=name)
        assert not joint.limited[0] and joint.armature[0] == 0 and joint.damping[0] == 0, name
    # the torso is welded to the pelvis: one rigid trunk
    assert model.body(model.body("torso").parentid[0]).name == "pelvis"
    assert joints_of(model, "torso") == []


def test_leg_bodies_and_joints_have_the_bound_names_axes_and_order(model):
    for side in "lr":
        parent = "pelvis"
        for body, joints in LEG:
            name = f"{body}_{side}"
            assert model.body(model.body(name).parentid[0]).name == parent
            assert joints_of(model, name) == [f"{joint}_{side}" for joint, _ in joints]
            for joint, axis in joints:
                j = model.joint(f"{joint}_{side}")
                assert j.type[0] == mujoco.mjtJoint.mjJNT_HINGE and j.limited[0]
                np.testing.assert_array_equal(j.axis, axis, err_msg=j.name)
                assert j.armature[0] == pytest.approx(0.05) and j.damping[0] == 0
            parent = name
        np.testing.assert_array_equal(model.site(f"ankle_{side}").pos, [0, 0, 0])
        assert model.site(f"ankle_{side}").bodyid[0] == model.body(f"foot_{side}").id
        assert model.geom(f"foot_{side}").type[0] == mujoco.mjtGeom.mjGEOM_BOX
    np.testing.assert_allclose(model.jnt_range[model.joint("knee_l").id], [-2.6, 0])
    assert model.body("thigh_l").pos[1] > 0  # left is +y


def test_masses_are_winters_fractions_of_a_75_kg_adult(model):
    assert model.body_subtreemass[0] == pytest.approx(MASS, rel=0.01)
    for body, fraction in FRACTIONS.items():
        names = [body] if body in ("pelvis", "torso") else [f"{body}_l", f"{body}_r"]
        for name in names:
            assert model.body(name).mass[0] == pytest.approx(fraction * MASS, rel=0.01), name


def test_segment_lengths_and_trunk_inertia_follow_winter(model):
    assert -model.body("shank_l").pos[2] == pytest.approx(0.245 * HEIGHT, rel=0.01)  # thigh
    assert -model.body("foot_l").pos[2] == pytest.approx(0.246 * HEIGHT, rel=0.01)  # shank
    assert 2 * model.geom("foot_l").size[0] == pytest.approx(0.152 * HEIGHT, rel=0.01)
    # pelvis and torso together: Winter's HAT, its centre of mass 0.626 and its radius of gyration
    # 0.496 of the trochanter-to-shoulder length (0.818 - 0.530) H above the hip joints
    length = (0.818 - 0.530) * HEIGHT
    parts = [model.body(name) for name in ("pelvis", "torso")]
    mass = sum(p.mass[0] for p in parts)
    com = sum(p.mass[0] * p.ipos for p in parts) / mass
    assert com[2] == pytest.approx(0.626 * length, rel=0.01)
    for axis in (0, 1):  # roll and pitch
        inertia = sum(p.inertia[axis] + p.mass[0] * (p.ipos[2] - com[2]) ** 2 for p in parts)
        assert np.sqrt(inertia / mass) == pytest.approx(0.496 * length, rel=0.01)


def test_zero_pose_puts_both_soles_on_the_floor(model):
    data = zero_pose(model)
    hip = data.xpos[model.body("thigh_l").id][2]
    assert hip == pytest.approx((0.530 * HEIGHT), rel=0.01)
    for side in "lr":
        assert data.sensor(f"contact_foot_{side}").data[0] > 0
        foot = model.geom(f"foot_{side}")
        sole = data.geom_xpos[foot.id][2] - foot.size[2]
        assert sole == pytest.approx(0, abs=0.002)
    assert data.ncon > 0 and min(data.contact.dist[: data.ncon]) > -0.002
    for body in CONTACTS[2:]:
        assert data.sensor(f"contact_{body}").data[0] == 0, body


def test_every_leg_joint_has_exactly_one_motor_named_like_it(model):
    motors = [model.actuator(a) for a in range(model.nu)]
    assert sorted(m.name for m in motors) == sorted(LEG_JOINTS)
    for motor in motors:
        assert model.joint(motor.trnid[0]).name == motor.name
        assert motor.gear[0] == 1 and motor.ctrllimited[0]
        low, high = motor.ctrlrange
        assert low == -high and 100 <= high <= 500, motor.name


def test_right_leg_is_the_left_one_mirrored(model):
    for body, joints in LEG:
        left, right = model.body(f"{body}_l"), model.body(f"{body}_r")
        np.testing.assert_allclose(right.pos, left.pos * [1, -1, 1], err_msg=body)
        assert right.mass[0] == left.mass[0]
        np.testing.assert_allclose(right.ipos, left.ipos * [1, -1, 1])
        np.testing.assert_allclose(right.inertia, left.inertia)
        for joint, _ in joints:
            low, high = model.jnt_range[model.joint(f"{joint}_l").id]
            mirrored = [-high, -low] if joint in MIRRORED else [low, high]
            np.testing.assert_allclose(model.jnt_range[model.joint(f"{joint}_r").id], mirrored,
                                       err_msg=joint)
            assert (model.actuator(f"{joint}_l").ctrlrange == model.actuator(f"{joint}_r").ctrlrange).all()
    for geom in ("thigh", "shank", "foot"):
        np.testing.assert_allclose(model.geom(f"{geom}_r").size, model.geom(f"{geom}_l").size)
    rest = zero_pose(model)
    np.testing.assert_allclose(rest.sensor("ankle_r").data, rest.sensor("ankle_l").data * [1, -1, 1])


def test_positive_roll_and_yaw_mean_what_the_comment_table_says(model):
    rest = zero_pose(model)
    ankle = rest.site_xpos[model.site("ankle_l").id]
    # hip_roll > 0 moves the foot towards +y: the left leg's abduction, the right leg's adduction
    for side in "lr":
        moved = zero_pose(model, **{f"hip_roll_{side}": 0.3}).site_xpos[model.site(f"ankle_{side}").id]
        assert moved[1] > rest.site_xpos[model.site(f"ankle_{side}").id][1] + 0.1
    # hip_yaw > 0 turns the left toe towards +y (out)
    toe = zero_pose(model, hip_yaw_l=0.3).geom_xpos[model.geom("foot_l").id]
    assert toe[1] > rest.geom_xpos[model.geom("foot_l").id][1] + 0.01
    # ankle_roll > 0 lifts the foot's +y edge: the left foot's outer edge
    roll = zero_pose(model, ankle_roll_l=0.3).geom_xmat[model.geom("foot_l").id].reshape(3, 3)
    assert roll[2, 1] > 0.2  # the foot box's +y axis tilts up
    # hip > 0 swings the thigh forward, knee < 0 bends it back
    assert zero_pose(model, hip_l=0.3).xpos[model.body("shank_l").id][0] > 0.1
    assert zero_pose(model, knee_l=-0.5).site_xpos[model.site("ankle_l").id][0] < ankle[0] - 0.1


def test_sensors_and_camera_are_the_ones_fsmtool_reads(model):
    data = zero_pose(model)
    for body in CONTACTS:
        sensor = model.sensor(f"contact_{body}")
        assert sensor.type[0] == mujoco.mjtSensor.mjSENS_CONTACT
        assert model.body(sensor.objid[0]).name == body and sensor.refid[0] == 0  # against the world
    assert model.sensor("com").type[0] == mujoco.mjtSensor.mjSENS_SUBTREECOM
    assert model.sensor("com_vel").type[0] == mujoco.mjtSensor.mjSENS_SUBTREELINVEL
    assert model.body(model.sensor("com").objid[0]).name == "pelvis"
    np.testing.assert_allclose(data.sensor("com").data, data.subtree_com[model.body("pelvis").id])
    np.testing.assert_allclose(data.sensor("ankle_l").data, data.site_xpos[model.site("ankle_l").id])
    camera = model.camera("follow")
    assert camera.mode[0] == mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM
    # the camera looks at the centre of mass: its -z axis points at it within 2 degrees
    look = -data.cam_xmat[camera.id].reshape(3, 3)[:, 2]
    towards = data.sensor("com").data - data.cam_xpos[camera.id]
    assert look @ towards / np.linalg.norm(towards) > np.cos(np.radians(2))


def test_a_naive_joint_pd_holds_it_a_second_without_a_blow_up(model):
    # kp 500, kd 50 on every leg joint towards 0 and nothing on the trunk: it tips slowly, never explodes
    data = zero_pose(model)
    joints = [model.joint(name) for name in LEG_JOINTS]
    qpos = [j.qposadr[0] for j in joints]
    dofs = [j.dofadr[0] for j in joints]
    motors = [model.actuator(name).id for name in LEG_JOINTS]
    for _ in range(round(1.0 / model.opt.timestep)):
        data.ctrl[motors] = -500 * data.qpos[qpos] - 50 * data.qvel[dofs]
        mujoco.mj_step(model, data)
        assert np.isfinite(data.qacc).all()
    assert [w.number for w in data.warning] == [0] * len(data.warning)
    assert data.sensor("contact_foot_l").data[0] > 0 and data.sensor("contact_foot_r").data[0] > 0
    assert abs(data.qpos[model.joint("root_z").qposadr[0]]) < 0.005  # [m] standing, not sinking
