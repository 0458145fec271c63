"""simulate --export gltf,bvh,mot: the motion read back by real consumers (pygltflib, bvh) and as OpenSim's
.mot: body and geom positions within 1 mm and joint angles within 0.1 deg of the run, planar and 3D."""

from __future__ import annotations

import json
from pathlib import Path

import mujoco
import numpy as np
import pytest

from fsmtool.cli.main import main
from fsmtool.load import load_file
from fsmtool.report.export import EXPORT_FILES, write_exports
from fsmtool.report.motion import EXPORT_FPS, biped_bodies
from fsmtool.sim.trial import Trial

bvh = pytest.importorskip("bvh")
pygltflib = pytest.importorskip("pygltflib")

ROOT = Path(__file__).resolve().parent.parent
TO_MUJOCO = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])  # glTF's (y up) -> MuJoCo's
MM, TENTH_DEG = 1e-3, 0.1


# planar, 3D, and a gymnasium model whose joints sit away from their bodies' origins
@pytest.fixture(scope="module", params=["walk.yaml", "walk3d.yaml", "walker2d/walk.yaml"])
def exported(request, tmp_path_factory):
    """A 1.2 s run exported in every format, with the run (its model, recorded qpos)."""
    out = tmp_path_factory.mktemp("export")
    run = Trial(load_file(ROOT / "machines" / request.param), duration=1.2, record=True).simulate()
    written = write_exports(run, out, tuple(EXPORT_FILES), run.metrics["machine"])
    assert [p.name for p in written] == list(EXPORT_FILES.values())
    return out, run


def _truth(run, times):
    """The recorded qpos at ``times`` [s] and the model's bodies, geoms and joint anchors placed by MuJoCo
    from it."""
    model, ts = run.world.model, run.timeseries
    dt = float(ts["time"][1] - ts["time"][0])
    rows = np.rint(np.asarray(times) / dt).astype(int)
    qpos = np.asarray(ts["qpos"])[rows]
    data, xpos, xquat, geoms, anchors = mujoco.MjData(model), [], [], [], []
    for q in qpos:
        data.qpos[:] = q
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)  # the joints' world anchors
        xpos.append(data.xpos.copy())
        xquat.append(data.xquat.copy())
        geoms.append(data.geom_xpos.copy())
        anchors.append(data.xanchor.copy())
    return qpos, np.array(xpos), np.array(xquat), np.array(geoms), np.array(anchors)


def _accessor(gltf, index: int) -> np.ndarray:
    accessor = gltf.accessors[index]
    view = gltf.bufferViews[accessor.bufferView]
    data = gltf.get_data_from_buffer_uri(gltf.buffers[view.buffer].uri)
    width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[accessor.type]
    start = view.byteOffset + (accessor.byteOffset or 0)
    raw = np.frombuffer(data, np.float32, accessor.count * width, start)
    return raw.reshape(accessor.count, width) if width > 1 else raw


def _rotate(quat_xyzw: np.ndarray, vector: np.ndarray) -> np.ndarray:
    x, y, z, w = quat_xyzw
    u = np.array([x, y, z])
    return vector + 2 * np.cross(u, np.cross(u, vector) + w * vector)


def test_gltf_places_every_body_and_geom_where_mujoco_did(exported):
    out, run = exported
    gltf = pygltflib.GLTF2().load(str(out / "motion.gltf"))
    assert gltf.asset.version == "2.0"
    (animation,) = gltf.animations
    times = _accessor(gltf, animation.samplers[0].input)
    assert np.allclose(np.diff(times), 1.0 / EXPORT_FPS, atol=1e-6)  # a fixed rate
    qpos, xpos, xquat, geom_xpos, _ = _truth(run, times)
    model = run.world.model
    moved = {}
    for channel in animation.channels:
        values = _accessor(gltf, animation.samplers[channel.sampler].output)
        moved.setdefault(channel.target.node, {})[channel.target.path] = values
    bodies = biped_bodies(model, int(run.biped.root_body))
    assert len(moved) == len(bodies)
    for node_index, paths in moved.items():
        node = gltf.nodes[node_index]
        body = model.body(node.name).id
        assert np.abs(paths["translation"] @ TO_MUJOCO.T - xpos[:, body]).max() < MM, node.name
        rotation = paths["rotation"]  # (x, y, z, w) in glTF's axes; q and -q are one rotation
        mine = np.concatenate([xquat[:, body, :1], xquat[:, body, 1:] @ np.linalg.inv(TO_MUJOCO).T], axis=1)
        assert np.abs(np.abs(np.einsum("ij,ij->i", rotation, np.roll(mine, -1, axis=1))) - 1).max() < 1e-5
        for child in node.children or []:  # each geom's mesh where MuJoCo put the geom, in every frame
            geom = gltf.nodes[child]
            assert gltf.meshes[geom.mesh].primitives[0].attributes.POSITION is not None
            placed = np.array([t + _rotate(r, np.asarray(geom.translation)) for t, r in
                               zip(paths["translation"], rotation, strict=True)]) @ TO_MUJOCO.T
            assert np.abs(placed - geom_xpos[:, model.geom(geom.name).id]).max() < MM, geom.name
    shown = {model.geom(gltf.nodes[c].name).id for n in moved for c in gltf.nodes[n].children or []}
    assert shown == {g for g in range(model.ngeom) if model.geom_bodyid[g] in bodies}  # every body geom


def _zyx(z: float, y: float, x: float) -> np.ndarray:
    """Rz Ry Rx [rad]: BVH's channels composed in their order."""
    cz, sz, cy, sy, cx, sx = np.cos(z), np.sin(z), np.cos(y), np.sin(y), np.cos(x), np.sin(x)
    yaw = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    pitch = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    return yaw @ pitch @ np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])


def _bvh_places(mocap, frames: int) -> dict[str, np.ndarray]:
    """(F, 3) [m] every BVH joint's world position by the file's own kinematics: offsets, then channels."""
    turns = {"X": lambda a: _zyx(0, 0, a), "Y": lambda a: _zyx(0, a, 0), "Z": lambda a: _zyx(a, 0, 0)}
    names, out, frames_of = mocap.get_joints_names(), {}, {}
    for name in names:
        channels = mocap.joint_channels(name)
        values = np.radians(np.array(mocap.frames_joint_channels(name, channels), float)) if channels else \
            np.zeros((frames, 0))
        parent = mocap.joint_parent(name)
        if parent is None:  # the root: its position channels, then its rotations
            origin, turn = np.degrees(values[:, :3]), np.eye(3)[None].repeat(frames, 0)
            channels, values = channels[3:], values[:, 3:]
        else:
            p_origin, p_turn = frames_of[parent.name]
            origin = p_origin + np.einsum("fij,j->fi", p_turn, np.array(mocap.joint_offset(name), float))
            turn = p_turn.copy()
        for c, channel in enumerate(channels):
            turn = np.array([t @ turns[channel[0]](a) for t, a in zip(turn, values[:, c], strict=True)])
        frames_of[name] = (origin, turn)
        out[name] = origin
    return out


def test_bvh_channels_are_the_joint_angles_of_the_run(exported):
    out, run = exported
    mocap = bvh.Bvh((out / "motion.bvh").read_text())
    model = run.world.model
    times = np.arange(mocap.nframes) * mocap.frame_time
    assert mocap.frame_time == pytest.approx(1.0 / EXPORT_FPS)
    qpos, xpos, xquats, _, anchors = _truth(run, times)
    bodies = biped_bodies(model, int(run.biped.root_body))
    root = model.body(bodies[0]).name
    assert mocap.get_joints_names()[0] == root and len(mocap.get_joints_names()) == len(bodies)
    position = np.array(mocap.frames_joint_channels(root, ["Xposition", "Yposition", "Zposition"]), float)
    assert np.abs(position - xpos[:, bodies[0]]).max() < MM
    euler = np.radians(np.array(mocap.frames_joint_channels(root, ["Zrotation", "Yrotation", "Xrotation"]),
                                float))
    for (z, y, x), quat in zip(euler, xquats[:, bodies[0]], strict=True):
        turn = np.zeros(9)
        mujoco.mju_quat2Mat(turn, quat)
        assert np.abs(_zyx(z, y, x) - turn.reshape(3, 3)).max() < 1e-4  # the root's orientation
    placed = _bvh_places(mocap, len(times))
    checked = 0
    for body in bodies[1:]:
        name = model.body(body).name
        first = model.body_jntadr[body]  # the BVH joint stands where the body's hinges turn (or its origin)
        where = anchors[:, first] if model.body_jntnum[body] else xpos[:, body]
        assert np.abs(placed[name] - where).max() < MM, name
        for j in range(model.body_jntadr[body], model.body_jntadr[body] + model.body_jntnum[body]):
            k = int(np.argmax(np.abs(model.jnt_axis[j])))
            values = np.array(mocap.frames_joint_channels(name, ["XYZ"[k] + "rotation"]), float)[:, 0]
            angle = np.degrees(qpos[:, model.jnt_qposadr[j]]) * np.sign(model.jnt_axis[j][k])
            assert np.abs(values - angle).max() < TENTH_DEG, model.joint(j).name
            checked += 1
    assert checked == run.biped.torque_low.size  # every leg joint


def test_mot_is_opensims_motion_file_of_the_joint_angles(exported):
    out, run = exported
    lines = (out / "motion.mot").read_text().splitlines()
    end = lines.index("endheader")
    header = dict(line.split("=", 1) for line in lines[1:end])
    names, rows = lines[end + 1].split("\t"), np.array([r.split("\t") for r in lines[end + 2:]], float)
    assert names[0] == "time" and header["inDegrees"] == "yes"
    assert (int(header["nRows"]), int(header["nColumns"])) == rows.shape
    qpos = _truth(run, rows[:, 0])[0]
    model = run.world.model
    for column, name in enumerate(names[1:], 1):
        assert np.abs(rows[:, column] - np.degrees(qpos[:, model.joint(name).qposadr[0]])).max() < TENTH_DEG


def test_export_is_asked_by_name_and_needs_the_report(tmp_path, capsys):
    stand = str(ROOT / "machines" / "stand.yaml")
    assert main(["simulate", stand, "--export", "fbx", "--duration", "0.1",
                 "--out", str(tmp_path / "a")]) == 2
    assert "--export 'fbx': 'fbx'; give one or more of gltf, bvh, mot" in capsys.readouterr().err
    assert main(["simulate", stand, "--export", "bvh", "--no-report", "--duration", "0.1",
                 "--out", str(tmp_path / "b")]) == 2
    assert "cannot go with --no-report" in capsys.readouterr().err
    assert main(["simulate", stand, "--export", "mot,bvh", "--duration", "0.2", "--no-feasibility",
                 "--out", str(tmp_path / "c")]) == 0
    assert (tmp_path / "c" / "motion.mot").is_file() and (tmp_path / "c" / "motion.bvh").is_file()
    assert not (tmp_path / "c" / "motion.gltf").exists()
    page = (tmp_path / "c" / "report.html").read_text()
    assert '<a href="motion.mot">' in page and '<a href="motion.bvh">' in page  # the page links them
    manifest = json.loads((tmp_path / "c" / "fsmtool-run.json").read_text())
    assert {"motion.mot", "motion.bvh"} <= set(manifest["files"])


def test_what_bvh_cannot_say_is_refused_naming_the_joint_and_its_axis():
    from fsmtool.errors import ModelError
    from fsmtool.report.bvh import bvh_text, token
    from fsmtool.report.motion import Motion

    model = mujoco.MjModel.from_xml_string(
        "<mujoco><worldbody><body name='base'><freejoint/><geom size='0.1'/>"
        "<body name='arm' pos='0 0 0.3'><joint name='tilted' axis='0 0.6 0.8'/><geom size='0.1'/></body>"
        "</body></worldbody></mujoco>")
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    motion = Motion(model, (1, 2), np.zeros(1), data.qpos[None].copy(), data.xpos[None, 1:].copy(),
                    data.xquat[None, 1:].copy())
    refused = r"joint 'tilted' turns about \(0, 0.6, 0.8\) in its body; a BVH channel turns about x"
    with pytest.raises(ModelError, match=refused):
        bvh_text(motion)
    assert token("hip\tl{\n") == "hip_l__"  # a name cannot break a BVH or .mot line
