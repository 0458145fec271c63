"""interpolation: linear, end to end: targets blend joint by joint from one key pose to the next."""

from __future__ import annotations

import numpy as np
import pytest

from fsmtool.sim.program import compile_program
from fsmtool.sim.trial import simulate
from fsmtool.spec import Exit, Gains, Interpolation, Machine, Stance, State

pytestmark = pytest.mark.physics
GAINS = {"torso": Gains(1000, 100), "hip": Gains(300, 30), "knee": Gains(300, 30), "ankle": Gains(1000, 100)}


def squat(interpolation: Interpolation) -> Machine:
    """Double support: knees from straight to bent and back, each over 0.5 s."""
    up = State("up", 0.5, Exit.TIMEOUT, Stance.BOTH, {"stance_knee": 0.0, "stance_ankle": 0.0})
    down = State("down", 0.5, Exit.TIMEOUT, Stance.BOTH, {"stance_knee": -0.6, "stance_ankle": 0.3})
    return Machine("squat", (up, down), GAINS, interpolation=interpolation)


def knee_target(run) -> tuple[np.ndarray, np.ndarray]:
    ts = run.timeseries
    return ts["time"], ts["target"][:, 3]  # knee_l


def test_linear_blends_across_each_state_and_hold_steps():
    linear = simulate(squat(Interpolation.LINEAR), duration=1.0, record=True)
    hold = simulate(squat(Interpolation.HOLD), duration=1.0, record=True)
    t, blended = knee_target(linear)
    _, held = knee_target(hold)
    at = lambda series, time: float(series[np.searchsorted(t, time)])  # noqa: E731
    # in 'up' (0-0.5 s) the target heads from 0 to 'down''s -0.6; in 'down' back towards 'up''s 0
    assert at(blended, 0.0) == pytest.approx(0.0)
    assert at(blended, 0.25) == pytest.approx(-0.3, abs=0.01)
    assert at(blended, 0.5) == pytest.approx(-0.6, abs=0.01)
    assert at(blended, 0.75) == pytest.approx(-0.3, abs=0.01)
    assert at(held, 0.25) == 0.0 and at(held, 0.75) == -0.6
    assert not linear.metrics["fell"] and not hold.metrics["fell"]


def test_a_swing_hip_blends_only_into_a_state_where_it_still_swings():
    """With stance changing, the next state's swing hip is the other leg: that hip holds its pose."""
    gains = dict(GAINS)
    a = State("a", 0.3, Exit.TIMEOUT, Stance.LEFT, {"swing_hip": 0.4})
    b = State("b", 0.3, Exit.TIMEOUT, Stance.LEFT, {"swing_hip": -0.2})
    c = State("c", 0.3, Exit.TIMEOUT, Stance.RIGHT, {"swing_hip": 0.5})
    program = compile_program(Machine("m", (a, b, c), gains, interpolation=Interpolation.LINEAR))
    hip_r = 2
    assert program.target_next[0, hip_r] == pytest.approx(-0.2)  # a -> b: right hip swings in both
    assert program.target_next[1, hip_r] == pytest.approx(-0.2)  # b -> c: right hip becomes stance
