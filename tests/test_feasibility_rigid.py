"""The casadi rigid-body model (adam-robotics on MuJoCo's tree) against MuJoCo itself, at random states."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("casadi")
pytest.importorskip("adam")

import mujoco  # noqa: E402

from fsmtool.check.feasibility.rigid import build_rigid  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
TOLERANCE = 1e-8  # relative to the largest entry of each quantity
# Every bundled and shipped body, as bound (fsmtool's sensors and sites added): the machines that bind them
BOUND = {"biped2d": "machines/stand.yaml", "biped3d": "machines/stand3d.yaml",
         "dm_control walker": "machines/dm_walker/stand.yaml",
         "gymnasium Walker2d": "machines/walker2d/stand.yaml"}
NEEDS = {"dm_control walker": "dm_control", "gymnasium Walker2d": "gymnasium"}


def _bound_model(name: str):
    if name in NEEDS:
        pytest.importorskip(NEEDS[name])
    from fsmtool.body import body_of
    from fsmtool.load import load_file

    return body_of(load_file(str(ROOT / BOUND[name]))).model


def _random_states(model, count: int, seed: int = 0):
    """``count`` MjData at random joint angles (free joints: random orientations) and velocities."""
    rng = np.random.default_rng(seed)
    data = mujoco.MjData(model)
    for _ in range(count):
        data.qpos[:] = model.qpos0 + rng.uniform(-0.6, 0.6, model.nq)
        for j in np.flatnonzero(model.jnt_type == mujoco.mjtJoint.mjJNT_FREE):
            a = model.jnt_qposadr[j]
            quat = rng.normal(size=4)
            data.qpos[a + 3:a + 7] = quat / np.linalg.norm(quat)
        data.qvel[:] = rng.uniform(-2.0, 2.0, model.nv)
        mujoco.mj_forward(model, data)
        yield data


def _relative(ours, theirs) -> float:
    ours = ours.full() if hasattr(ours, "full") else ours  # a casadi DM
    theirs = np.asarray(theirs, float)
    assert np.size(ours) == theirs.size
    ours = np.asarray(ours, float).reshape(theirs.shape)
    return float(np.abs(ours - theirs).max() / max(np.abs(theirs).max(), 1e-300))


def _cross_check(model, count: int = 100) -> dict[str, float]:
    rigid = build_rigid(model)
    assert rigid.total_mass == pytest.approx(float(model.body_subtreemass[0]), rel=1e-12)
    keys = ("mass matrix", "bias forces", "body positions", "body rotations", "centre of mass")
    worst = dict.fromkeys(keys, 0.0)
    full = np.zeros((model.nv, model.nv))
    for data in _random_states(model, count):
        mujoco.mj_fullM(model, data, full)
        rotations = np.hstack([r.reshape(3, 3) for r in data.xmat[1:]])
        pairs = {"mass matrix": (rigid.mass_matrix(data.qpos), full),
                 "bias forces": (rigid.bias(data.qpos, data.qvel), data.qfrc_bias),
                 "body positions": (rigid.positions(data.qpos), data.xpos[1:].T),
                 "body rotations": (rigid.rotations(data.qpos), rotations),
                 "centre of mass": (rigid.com(data.qpos), data.subtree_com[0])}
        for key, (ours, theirs) in pairs.items():
            worst[key] = max(worst[key], _relative(ours, theirs))
    return worst


@pytest.mark.parametrize("name", list(BOUND))
def test_the_casadi_model_is_mujocos_at_100_random_states(name):
    worst = _cross_check(_bound_model(name))
    assert max(worst.values()) < TOLERANCE, worst


@pytest.mark.slow
@pytest.mark.parametrize("mjcf", ["suite/humanoid.xml", "suite/humanoid_CMU.xml"])
def test_free_joint_humanoids_too(mjcf):
    """dm_control's humanoids (a free root, hinge chains, capsule feet), read raw: issue 22 binds them."""
    dm_control = pytest.importorskip("dm_control")
    model = mujoco.MjModel.from_xml_path(str(Path(dm_control.__file__).parent / mjcf))
    worst = _cross_check(model)
    assert max(worst.values()) < TOLERANCE, worst


def test_a_ball_joint_is_a_model_error():
    from fsmtool.errors import ModelError

    model = mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><body><joint type="ball"/><geom size="0.1"/></body></worldbody></mujoco>')
    with pytest.raises(ModelError, match="ball joint"):
        build_rigid(model)
