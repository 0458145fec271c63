"""The vectorised FSM without physics: timeouts, touch-down exits, composite switches and ramps."""

from __future__ import annotations

import numpy as np
import pytest

from fsmtool.sim import fsm
from fsmtool.sim.params import BatchParams
from fsmtool.sim.program import compile_program
from fsmtool.spec import Composite, Exit, Gains, Machine, Ramp, Segment, Stance, State, SwitchRule

DT = 0.01  # [s] control period of these tests
GAINS = {k: Gains(300, 30) for k in ("torso", "hip", "knee", "ankle")}


def machine(*states, symmetric=False, name="m") -> Machine:
    return Machine(name=name, states=tuple(states), gains=GAINS, symmetric=symmetric)


def timed(name, duration, stance=Stance.LEFT) -> State:
    return State(name, duration, Exit.TIMEOUT, stance, {"torso": 0.0})


STAND = machine(State("hold", 1.0, Exit.NEVER, Stance.BOTH, {"torso": 0.0}), name="stand")
WALK = machine(timed("a", 0.3), timed("b", 0.3), symmetric=True, name="walk")  # a cycle of 1.2 s


class Driver:
    """Steps the FSM of n simulations at DT, with no feet ever landing unless told."""

    def __init__(self, spec, n=1):
        self.program = compile_program(spec)
        self.durations = BatchParams.repeat(self.program, n).duration
        self.clocks = fsm.Clocks.start(self.program, self.durations)
        self.active = np.ones(n, bool)
        self.step = 0
        self.log = []  # (time, sim, state label) of every change

    def run_until(self, time, landed=None):
        """Advance every control step before ``time``; ``landed(step)`` gives (n, 2) landings."""
        while self.step * DT < time - 1e-9:
            now = self.step * DT
            touched = None if landed is None else fsm.touch_downs(self.clocks, landed(self.step),
                                                                  self.step)
            if fsm.has_ramps(self.program):
                fsm.refresh_ramps(self.program, self.clocks, self.durations, now)
            for i in fsm.advance(self.program, self.clocks, self.durations, self.step, now, touched,
                                 self.active):
                self.log.append((round(now, 6), int(i), self.label(i)))
            self.step += 1

    def label(self, sim=0) -> str:
        info = self.program.phases[int(self.clocks.phase[sim])]
        return f"{info.machine}.{info.state}/{info.stance}"


def test_timeout_states_follow_each_other_after_their_durations():
    d = Driver(machine(timed("a", 0.3), timed("b", 0.5)))
    d.run_until(2.0)
    assert d.log == [(0.3, 0, "m.b/left"), (0.8, 0, "m.a/left"), (1.1, 0, "m.b/left"),
                     (1.6, 0, "m.a/left"), (1.9, 0, "m.b/left")]


def test_symmetric_machine_plays_the_mirrored_half_after_the_written_one():
    d = Driver(WALK)
    d.run_until(1.25)
    assert [entry[2] for entry in d.log] == ["walk.b/left", "walk.a/right", "walk.b/right",
                                             "walk.a/left"]


def swing(duration=1.0):
    return State("swing", duration, Exit.SWING_CONTACT, Stance.LEFT, {"torso": 0.0})


def landing_at(step, foot):
    def landed(k):
        out = np.zeros((1, 2), bool)
        out[0, foot] = k == step
        return out
    return landed


def test_swing_contact_exit_fires_when_the_swing_foot_lands():
    d = Driver(machine(swing(), timed("after", 5.0)))
    d.run_until(0.5, landing_at(20, foot=1))  # stance left: the right foot swings
    assert d.log == [(0.2, 0, "m.after/left")]


def test_landing_of_the_stance_foot_does_not_end_the_swing():
    d = Driver(machine(swing(), timed("after", 5.0)))
    d.run_until(0.5, landing_at(20, foot=0))
    assert d.log == []


def test_landing_right_after_entering_the_phase_is_not_a_touch_down():
    # The foot must have been seen off the ground in this phase: a landing one step after entry
    # (heel-toe chatter across the switch) does not count; two steps after, it does.
    d = Driver(machine(timed("lift", 0.1), swing(), timed("after", 5.0)))
    d.run_until(0.5, landing_at(11, foot=1))
    assert d.log == [(0.1, 0, "m.swing/left")]
    d = Driver(machine(timed("lift", 0.1), swing(), timed("after", 5.0)))
    d.run_until(0.5, landing_at(12, foot=1))
    assert d.log == [(0.1, 0, "m.swing/left"), (0.12, 0, "m.after/left")]


def test_swing_contact_exit_times_out_without_a_landing():
    d = Driver(machine(swing(duration=0.4), timed("after", 5.0)))
    d.run_until(1.0)
    assert d.log == [(0.4, 0, "m.after/left")]


def test_composite_switches_at_the_end_of_the_cycle_by_default():
    d = Driver(Composite("c", (Segment(WALK, "walk.yaml", until=1.0), Segment(STAND, "stand.yaml"))))
    d.run_until(2.0)
    # due at 1.0 in the middle of the cycle: the walk finishes its cycle (1.2 s), then the stand
    assert d.log[-1] == (1.2, 0, "stand.hold/both")
    assert [t for t, _, label in d.log if label.startswith("walk")] == [0.3, 0.6, 0.9]


def test_composite_switches_at_once_when_the_segment_says_immediate():
    d = Driver(Composite("c", (Segment(WALK, "walk.yaml", until=1.0, switch=SwitchRule.IMMEDIATE),
                               Segment(STAND, "stand.yaml"))))
    d.run_until(2.0)
    assert d.log[-1] == (1.0, 0, "stand.hold/both")


def test_a_never_exiting_stand_hands_over_at_its_time_even_at_cycle_end():
    d = Driver(Composite("c", (Segment(STAND, "stand.yaml", until=1.0), Segment(WALK, "walk.yaml"))))
    d.run_until(1.35)
    assert d.log == [(1.0, 0, "walk.a/left"), (1.3, 0, "walk.b/left")]


def test_duration_ramp_is_linear_from_start_to_end_of_the_segment():
    ramped = Segment(WALK, "walk.yaml", until=2.0, durations=Ramp(0.4, 0.2))
    d = Driver(Composite("c", (ramped, Segment(STAND, "stand.yaml"))))
    program, clocks = d.program, d.clocks
    for time, expected in ((0.0, 0.4), (0.5, 0.35), (1.0, 0.3), (2.0, 0.2), (3.0, 0.2)):
        fsm.refresh_ramps(program, clocks, d.durations, time)
        assert clocks.duration[0] == pytest.approx(expected)


def test_ramped_durations_shorten_the_states_as_the_segment_goes():
    ramped = Segment(WALK, "walk.yaml", until=2.0, durations=Ramp(0.4, 0.2))
    d = Driver(Composite("c", (ramped, Segment(STAND, "stand.yaml"))))
    d.run_until(1.9)
    times = [t for t, _, _ in d.log]
    gaps = np.diff([0.0, *times])
    assert gaps[0] == pytest.approx(0.37, abs=0.011)  # 0.4 - 0.2 * t / 2 first reached at t ~ 0.37
    assert (np.diff(gaps) < 0).all()  # every state shorter than the one before


def test_gain_ramp_scales_linearly_with_segment_progress():
    ramped = Segment(WALK, "walk.yaml", until=2.0, gain_scale=Ramp(0.5, 1.0))
    d = Driver(Composite("c", (ramped, Segment(STAND, "stand.yaml"))))
    for time, expected in ((0.0, 0.5), (1.0, 0.75), (2.0, 1.0)):
        progress = fsm.segment_progress(d.program, d.clocks, time)
        assert fsm.gain_scale(d.program, d.clocks, progress)[0] == pytest.approx(expected)


def test_a_plain_machine_has_no_ramps_and_no_segment_progress():
    d = Driver(WALK)
    assert not fsm.has_ramps(d.program)
    assert fsm.segment_progress(d.program, d.clocks, 100.0)[0] == 0.0


def test_each_simulation_keeps_its_own_clock_and_inactive_ones_never_change():
    d = Driver(machine(timed("a", 0.3), timed("b", 0.5)), n=3)
    d.durations[1] = [0.2, 0.5]  # simulation 1 has a shorter first state
    d.clocks = fsm.Clocks.start(d.program, d.durations)
    d.active[2] = False
    d.run_until(0.35)
    assert d.log == [(0.2, 1, "m.b/left"), (0.3, 0, "m.b/left")]


def test_frozen_simulations_raise_no_more_events():
    d = Driver(machine(timed("a", 0.3), timed("b", 0.5)), n=2)
    fsm.freeze(d.clocks, np.array([1]))
    d.active[1] = False
    d.run_until(1.0)
    assert {sim for _, sim, _ in d.log} == {0}
    assert d.clocks.wake[1] == np.inf


def test_each_per_phase_field_is_declared_once_and_laid_out_per_phase():
    """Program's per-phase fields come from one table (name, unit, how a phase gives its row): each
    compiled array has a row per phase, and the tunable ones are exactly a batch's parameters."""
    from dataclasses import fields

    from fsmtool.sim.program import PHASE_FIELDS, PHASE_TABLE

    program = compile_program(WALK)
    assert program.n_phase == 4
    for f in PHASE_TABLE:
        assert f.metadata["unit"], f.name
        assert getattr(program, f.name).shape[0] == program.n_phase, f.name
    assert tuple(f.name for f in fields(BatchParams)) == PHASE_FIELDS
    assert program.duration.tolist() == [0.3] * 4 and program.successor.tolist() == [1, 2, 3, 0]
    assert BatchParams.repeat(program, 3).duration.shape == (3, 4)
