"""The transition NLP itself: its answers respect every limit it promises, and the limits bind."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("casadi")

from fsmtool.body.played import joint_pose  # noqa: E402
from fsmtool.check.feasibility.engine import engine_for  # noqa: E402
from fsmtool.spec.machine import Exit, Stance, State  # noqa: E402

VELOCITY = np.full(6, 15.0)  # [rad/s]


@pytest.fixture(scope="module")
def engine():
    return engine_for("biped2d")


def _poses(engine, swing_hip: float, stance_knee: float):
    """A straight swing leg from behind to in front while the stance knee is bent: it would scrape."""
    def pose(hip):
        targets = {"swing_hip": hip, "stance_knee": stance_knee, "stance_ankle": -stance_knee / 2}
        state = State("s", 1.0, Exit.TIMEOUT, Stance.LEFT, targets)
        return engine.reduced(joint_pose(state, Stance.LEFT), "l")
    return pose(-swing_hip), pose(swing_hip)


def _lowest(planted, path) -> float:
    """[m] the swing sole's lowest corner over the interior knots of a trajectory."""
    knots = range(1, path.shape[1] - 1)
    return min(float(np.min(np.array(planted.swing_sole(path[:, k]))[1])) for k in knots)


def test_swing_foot_keeps_above_the_floor(engine):
    planted, nlp = engine.planted("l"), engine.nlp("l")
    start, end = _poses(engine, 0.8, -1.0)
    t_lower = float(np.max(np.abs(end - start) / VELOCITY))
    free = nlp.solve(start, end, VELOCITY, -10.0, t_lower, 0.3)
    kept = nlp.solve(start, end, VELOCITY, -0.01, t_lower, 0.3)
    assert free.solved and kept.solved
    assert _lowest(planted, free.path) < -0.05  # left alone, the straight leg goes through the floor
    assert _lowest(planted, kept.path) >= -0.01 - 1e-6


def test_answer_respects_range_velocity_and_torque(engine):
    planted, nlp = engine.planted("l"), engine.nlp("l")
    start, end = _poses(engine, 0.8, -1.0)
    result = nlp.solve(start, end, VELOCITY, -0.03, float(np.max(np.abs(end - start) / VELOCITY)), 0.3)
    path, t = result.path, result.min_time
    np.testing.assert_allclose(path[:, 0], start, atol=1e-9)
    np.testing.assert_allclose(path[:, -1], end, atol=1e-9)
    assert np.all(path >= planted.lower[:, None] - 1e-6) and np.all(path <= planted.upper[:, None] + 1e-6)
    limited = [k for k in range(6) if k not in planted.free_torque]
    assert np.all(result.peak_torque[limited] <= planted.torque[limited] * (1 + 1e-6))
    # the mean speed of the joint that moves farthest cannot beat its velocity limit
    assert t >= np.max(np.abs(end - start) / VELOCITY) * (1 - 1e-9)


def test_faster_motors_or_joints_never_slow_a_motion(engine):
    nlp = engine.nlp("r")
    start = np.array([-0.1, -0.1, 0.2, -0.1, -0.05, 0.15])
    end = np.array([0.5, -1.1, 0.6, 0.05, -0.05, 0.0])
    times = []
    for velocity in (8.0, 15.0, 40.0):
        v = np.full(6, velocity)
        best = min(nlp.solve(start, end, v, -0.03, float(np.max(np.abs(end - start) / v)), g).min_time
                   for g in (0.2, 0.5))
        times.append(best)
    assert times[0] > times[1] >= times[2] * (1 - 0.02)
    assert times[0] >= 1.0 / 8.0  # the knee's 1 rad at 8 rad/s


def test_witness_agrees_with_the_nlp(engine):
    """Whenever the smooth-profile witness accepts a duration, the NLP started from that very profile finds
    a motion at least as fast; and a duration the NLP proves too short, the witness rejects."""
    planted, nlp, witness = engine.planted("l"), engine.nlp("l"), engine.profile("l")
    rng = np.random.default_rng(11)
    accepted = rejected = 0
    for _ in range(8):
        start = rng.uniform(planted.lower * 0.5, planted.upper * 0.5 + 0.01)
        end = rng.uniform(planted.lower * 0.5, planted.upper * 0.5 + 0.01)
        start[1] = end[1] = -0.1  # stance knee
        t_lower = float(np.max(np.abs(end - start) / VELOCITY))
        for duration in (0.1, 0.4):
            result = nlp.solve(start, end, VELOCITY, -0.5, t_lower, duration)
            assert result.solved
            if witness.feasible(start, end, VELOCITY, -0.5, duration):
                accepted += 1
                assert result.min_time <= duration * (1 + 1e-6)
            if result.min_time > duration * 1.01:
                rejected += 1
                assert not witness.feasible(start, end, VELOCITY, -0.5, duration)
    assert accepted and rejected  # both branches were exercised
