"""The batched interpreter: a batch gives each simulation exactly the run it would have alone."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fsmtool.body import load_body
from fsmtool.errors import FsmtoolError
from fsmtool.load.machine import load_machine
from fsmtool.sim.params import BatchParams
from fsmtool.sim.program import compile_program
from fsmtool.sim.setup import RunOptions
from fsmtool.sim.trial import run_batch
from fsmtool.sim.world import World
from fsmtool.spec.scenario import Scenario

pytestmark = pytest.mark.physics

WALK = Path(__file__).resolve().parents[1] / "machines" / "simbicon_walk.yaml"
DURATION = 2.0  # [s]: several steps of the walk, touch-down exits included


@pytest.fixture(scope="module")
def walk():
    program = compile_program(load_machine(WALK))
    return program, load_body("biped2d").biped


def still(biped) -> World:
    """The world of an empty scenario on ``biped``'s body: level ground, nothing happens."""
    return World(Scenario(), load_body("biped2d"), DURATION)


def run(program, biped, params, nthread=1, **options):
    return run_batch(program, params, still(biped),
                     RunOptions(duration=DURATION, nthread=nthread, record=True, **options))


def row(params: BatchParams, i: int) -> BatchParams:
    """Simulation i of a batch's parameters, as a batch of one."""
    return BatchParams(**{f: getattr(params, f)[i:i + 1].copy() for f in params.__dataclass_fields__})


def assert_same_run(batch, i, single):
    """Same metrics and time series; a run alone that fell stops there, in a batch it is frozen."""
    assert batch.sims[i].to_dict() == single.sims[0].to_dict()
    assert batch.timeseries.keys() == single.timeseries.keys()
    steps = len(single.timeseries["time"])
    assert steps == len(batch.timeseries["time"]) or single.sims[0].fell
    for key, series in batch.timeseries.items():
        series = series[:steps]
        ours = series if key == "time" else series[:, i]
        theirs = single.timeseries[key] if key == "time" else single.timeseries[key][:, 0]
        np.testing.assert_array_equal(ours, theirs, err_msg=key)


def test_a_batch_of_four_equals_four_single_runs_bit_for_bit(walk):
    program, biped = walk
    params = BatchParams.repeat(program, 4)
    batch = run(program, biped, params, nthread=2)
    assert batch.sims[0].steps >= 3 and not batch.sims[0].fell
    for i in range(4):
        assert_same_run(batch, i, run(program, biped, row(params, i)))


def test_different_parameters_in_one_batch_stay_independent(walk):
    program, biped = walk
    params = BatchParams.repeat(program, 3)
    params.kp[1] *= 1.5  # only simulation 1 gets stiffer gains
    params.kd[1] *= 1.5
    params.kp[2] = 0.0  # and simulation 2 has none: it falls, and stops being stepped
    params.kd[2] = 0.0
    batch = run(program, biped, params, nthread=2)
    alone = BatchParams.repeat(program, 1)
    assert_same_run(batch, 0, run(program, biped, alone))
    assert_same_run(batch, 1, run(program, biped, row(params, 1)))
    assert batch.sims[1].distance_m != batch.sims[0].distance_m
    assert batch.sims[2].fell and not batch.sims[0].fell
    assert_same_run(batch, 2, run(program, biped, row(params, 2)))


def test_control_dt_holds_the_torques_for_k_physics_steps(walk):
    program, biped = walk
    result = run(program, biped, BatchParams.repeat(program, 1), control_dt=0.002)
    assert result.control_dt == pytest.approx(0.002)
    assert result.sims[0].physics_steps == round(DURATION / biped.timestep)
    assert len(result.timeseries["time"]) == round(DURATION / 0.002)
    assert not result.sims[0].fell and result.sims[0].distance_m > 0.5


def test_control_dt_must_be_a_multiple_of_the_timestep(walk):
    program, biped = walk
    with pytest.raises(FsmtoolError, match="not a positive multiple"):
        run(program, biped, BatchParams.repeat(program, 1), control_dt=0.0007)


def test_recorded_torques_respect_the_actuator_limits(walk):
    program, biped = walk
    params = BatchParams.repeat(program, 1)
    params.kp *= 20.0  # far too stiff: torques saturate
    torque = run(program, biped, params).timeseries["torque"][:, 0]
    assert (torque <= biped.ctrl_high + 1e-12).all() and (torque >= biped.ctrl_low - 1e-12).all()
    assert np.isclose(np.abs(torque), biped.ctrl_high).any()


def test_a_gain_ramp_starts_from_its_first_value_at_the_switch():
    from fsmtool.spec import Composite, Ramp, Segment, SwitchRule

    walk = load_machine(WALK)
    spec = Composite("c", (Segment(walk, "walk.yaml", until=1.0, switch=SwitchRule.IMMEDIATE),
                           Segment(walk, "walk.yaml", until=3.0, gain_scale=Ramp(0.0, 1.0))))
    program, biped = compile_program(spec), load_body("biped2d").biped
    result = run_batch(program, BatchParams.repeat(program, 1), still(biped),
                       RunOptions(duration=1.2, nthread=1, record=True))
    series = result.timeseries
    switch = int(np.flatnonzero(np.isclose(series["time"], 1.0))[0])
    assert program.segment[series["phase"][switch, 0]] == 1
    np.testing.assert_array_equal(series["torque"][switch, 0], 0.0)  # scale 0 at progress 0
    assert np.abs(series["torque"][switch - 1, 0]).max() > 1.0
    assert np.abs(series["torque"][switch + 100, 0]).max() > 0.0


class _BlowUp:
    """A world that gives simulation 1 an absurd velocity: MuJoCo warns and resets it."""

    acts = True

    def __init__(self, biped):
        self.model, self.biped = biped.model, biped

    def start(self, sims, seed):
        sims.bind("qvel")[1, 3] = 1e12

    def apply(self, sims, now, active):
        pass

    def next_due(self):
        return None


def test_a_simulation_mujoco_resets_is_a_divergence_fall_and_the_others_go_on(walk):
    program, biped = walk
    result = run_batch(program, BatchParams.repeat(program, 2), _BlowUp(biped), RunOptions(duration=0.5))
    calm, blown = result.sims
    assert not calm.fell
    assert blown.fell and blown.fall_reason.startswith("diverged: ")
    assert "velocity" in blown.fall_reason
    assert blown.fall_time_s == pytest.approx(0.0005)
