"""The symbolic casadi model agrees with MuJoCo to round-off: kinematics, mass matrix, planted torques."""

from __future__ import annotations

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")
pytest.importorskip("casadi")

from tests_binding import biped2d_at  # noqa: E402

from fsmtool.body.locate import model_file  # noqa: E402
from fsmtool.check.feasibility.dynamics import BOTH  # noqa: E402
from fsmtool.check.feasibility.engine import engine_for  # noqa: E402
from fsmtool.errors import ModelError  # noqa: E402

RNG_SEED = 7
CASES = 10


@pytest.fixture(scope="module")
def engine():
    return engine_for("biped2d")


@pytest.fixture(scope="module")
def mj():
    m = mujoco.MjModel.from_xml_path(str(model_file("biped2d")))
    m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONSTRAINT)  # free body: no contact forces
    return m, mujoco.MjData(m)


def _configurations(m, rng):
    for _ in range(CASES):
        q = rng.uniform(-1.0, 1.0, m.nq)
        yield q, rng.uniform(-4.0, 4.0, m.nv), rng.uniform(-30.0, 30.0, m.nv)


def test_forward_kinematics_matches_mujoco(engine, mj):
    m, d = mj
    for q, _, _ in _configurations(m, np.random.default_rng(RNG_SEED)):
        d.qpos[:] = q
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        foot_l, rot_l, foot_r, rot_r, com = (np.array(x) for x in engine.sym.frames(q))
        np.testing.assert_allclose(foot_l.ravel(), d.xpos[m.body("foot_l").id], atol=1e-12)
        np.testing.assert_allclose(foot_r.ravel(), d.site_xpos[m.site("ankle_r").id], atol=1e-12)
        np.testing.assert_allclose(rot_l, d.xmat[m.body("foot_l").id].reshape(3, 3), atol=1e-12)
        np.testing.assert_allclose(rot_r, d.xmat[m.body("foot_r").id].reshape(3, 3), atol=1e-12)
        np.testing.assert_allclose(com.ravel(), d.subtree_com[m.body("torso").id], atol=1e-12)


def test_mass_matrix_and_bias_match_mujoco(engine, mj):
    m, d = mj
    full = np.zeros((m.nv, m.nv))
    for q, v, _ in _configurations(m, np.random.default_rng(RNG_SEED + 1)):
        d.qpos[:], d.qvel[:] = q, v
        mujoco.mj_forward(m, d)
        mujoco.mj_fullM(m, d, full)
        np.testing.assert_allclose(np.array(engine.sym.mass_matrix(q)), full, atol=1e-10)
        np.testing.assert_allclose(np.array(engine.sym.bias(q, v)).ravel(), d.qfrc_bias, atol=1e-9)


@pytest.mark.parametrize("mode", ["l", "r", BOTH])
def test_planted_torques_match_mj_inverse(engine, mj, mode):
    """mj_inverse gives the generalised force of a motion of the free body; the planted foot supplies the
    root's share through its contact wrench. Solving qfrc_inverse = S' tau + Jc' lambda with MuJoCo's own
    foot Jacobians must give the torques of the reduced model."""
    import casadi as ca

    m, d = mj
    planted = engine.planted(mode)
    n = len(planted.names)
    r, v, a = ca.SX.sym("r", n), ca.SX.sym("v", n), ca.SX.sym("a", n)
    q = planted.full(r)
    jac = ca.jacobian(q, r)
    motion = ca.Function("motion", [r, v, a], [q, jac @ v, jac @ a + ca.jacobian(jac @ v, r) @ v])
    feet = {"l": ["foot_l"], "r": ["foot_r"], BOTH: ["foot_l", "foot_r"]}[mode]
    actuated = [m.jnt_qposadr[m.joint(f"{k}_{s}").id] for s in "lr" for k in ("hip", "knee", "ankle")]
    rng = np.random.default_rng(RNG_SEED + 2)
    for _ in range(CASES):
        rv, vv, av = rng.uniform(-0.8, 0.3, n), rng.uniform(-3, 3, n), rng.uniform(-20, 20, n)
        d.qpos[:], d.qvel[:], d.qacc[:] = (np.array(x).ravel() for x in motion(rv, vv, av))
        mujoco.mj_inverse(m, d)
        for foot in feet:  # the reduced configuration keeps the planted sole flat on z = 0
            assert abs(d.xmat[m.body(foot).id][0] - 1.0) < 1e-12
            assert abs(d.xpos[m.body(foot).id][2] - 0.05) < 1e-12
        columns = [np.eye(m.nv)[:, i] for i in actuated]
        for foot in feet:
            jp, jr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
            mujoco.mj_jacBody(m, d, jp, jr, m.body(foot).id)
            columns += [jp[0], jp[2], jr[1]]
        solution = np.linalg.lstsq(np.array(columns).T, d.qfrc_inverse, rcond=None)[0]
        tau = solution[:6]
        mine = np.array(planted.inverse(rv, vv, av)).ravel()
        if mode == BOTH:  # two coincident legs: only the sum on each joint pair is determined
            np.testing.assert_allclose(tau[:3] + tau[3:], 2 * mine, rtol=1e-9, atol=1e-8)
        else:
            np.testing.assert_allclose(tau, mine, rtol=1e-9, atol=1e-8)


def test_non_planar_model_is_refused(tmp_path):
    xml = tmp_path / "tilted.xml"
    source = model_file("biped2d").read_text(encoding="utf-8")
    xml.write_text(source.replace('name="knee_l" type="hinge" axis="0 -1 0"',
                                  'name="knee_l" type="hinge" axis="1 0 0"'), encoding="utf-8")
    with pytest.raises(ModelError, match="knee_l.*turns about .*y axis"):
        engine_for(biped2d_at(xml))


def test_missing_model_is_a_model_error(tmp_path):
    with pytest.raises(ModelError, match="not found"):
        engine_for(biped2d_at(tmp_path / "nope.xml"))
