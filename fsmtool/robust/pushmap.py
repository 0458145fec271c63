"""A push-recovery map: which impulses a gait survives, by the phase of its cycle and the push's direction.

The machine runs once undisturbed to find its steady cycle: the left foot's touch-downs after WARM_UP.
Then one batch on the native step holds every cell: one simulation per (impulse, phase, direction),
pushed once at that phase of the reference cycle (the gait is deterministic, so the undisturbed run's
cycle is where every simulation is when its push lands) for PUSH_DURATION, and judged up when it has
not fallen by the run's end. The largest impulse held per direction is the largest one survived at
every phase (a 70 N s hold means 350 N x 0.2 s lands at any phase of the cycle).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fsmtool.errors import FsmtoolError
from fsmtool.perturb.probe import KEY, Probes
from fsmtool.spec.scenario import Scenario

WARM_UP = 3.0  # [s] the gait's start-up is over by then: the reference cycle starts after it
PUSH_DURATION = 0.2  # [s] each push's duration: an impulse of J N s is J / 0.2 N
AFTER_PUSH = 3.0  # [s] simulated after the latest push: a fall it causes comes within this
PLANAR_DIRECTIONS = (0.0, 180.0)  # [deg] forward and backward
SPATIAL_DIRECTIONS = tuple(float(a) for a in range(0, 360, 45))  # [deg] eight, counter-clockwise from forward


@dataclass(frozen=True)
class MapPlan:
    """The cells of a map: every impulse [N s] at every phase [0, 1) of the cycle from every direction."""

    impulses: tuple[float, ...]
    phases: tuple[float, ...]
    directions: tuple[float, ...]
    duration: float = PUSH_DURATION  # [s] of each push

    @property
    def cells(self) -> list[tuple[float, float, float]]:
        return [(j, p, d) for j in self.impulses for p in self.phases for d in self.directions]


@dataclass
class PushMap:
    """The survived cells of a map and what they say."""

    plan: MapPlan
    cycle_start: float  # [s] the reference cycle's first touch-down
    cycle_time: float  # [s] its length
    survived: np.ndarray  # (impulses, phases, directions) bool
    fall_time: np.ndarray  # (impulses, phases, directions) [s] NaN where it held
    run_s: float  # [s] simulated per cell
    held: dict[float, float | None] = field(default_factory=dict)  # direction -> largest impulse held

    def to_dict(self) -> dict:
        return {"cycle_start_s": self.cycle_start, "cycle_time_s": self.cycle_time, "run_s": self.run_s,
                "push_duration_s": self.plan.duration, "impulses_ns": list(self.plan.impulses),
                "phases": list(self.plan.phases), "directions_deg": list(self.plan.directions),
                "survived": self.survived.tolist(),
                "largest_impulse_held_ns": {f"{d:g}": j for d, j in self.held.items()},
                "cells": len(self.plan.cells), "held_cells": int(self.survived.sum())}


def default_plan(spatial: bool, impulses=None, phases: int = 8) -> MapPlan:
    """8 phases, forward/backward in the plane or 8 directions in 3D, impulses 10..80 N s."""
    impulses = tuple(float(j) for j in (impulses or (10, 20, 30, 40, 50, 60, 70, 80)))
    return MapPlan(impulses, tuple(i / phases for i in range(phases)),
                   SPATIAL_DIRECTIONS if spatial else PLANAR_DIRECTIONS)


def reference_cycle(spec, control_dt: float | None = None) -> tuple[float, float]:
    """(start [s], length [s]) of the undisturbed gait's first steady left-foot cycle after WARM_UP."""
    from fsmtool.analysis.cycles import cut_cycles
    from fsmtool.analysis.series import run_series
    from fsmtool.sim.trial import simulate

    run = simulate(spec, duration=WARM_UP + 4.0, control_dt=control_dt, record=True)
    if run.metrics["fell"]:
        raise FsmtoolError(f"{spec.name!r} falls undisturbed at {run.metrics['fall_time_s']:.2f} s: there "
                           "is no gait cycle to push")
    series = run_series(run)
    cycles = [c for c in cut_cycles(series) if c.side == 0 and series.time[c.start] >= WARM_UP]
    if not cycles:
        raise FsmtoolError(f"{spec.name!r} has no steady left-foot cycle between {WARM_UP:g} and "
                           f"{WARM_UP + 4:g} s: a push-recovery map needs a walk or a run")
    return float(series.time[cycles[0].start]), cycles[0].stride_time


def push_map(spec, plan: MapPlan, *, control_dt: float | None = None, seed: int = 0) -> PushMap:
    """Every cell of ``plan`` as one batch of ``spec``; the survived cells and the largest impulse held."""
    from fsmtool.sim.params import BatchParams
    from fsmtool.sim.trial import Trial

    start, period = reference_cycle(spec, control_dt)
    cells = plan.cells
    at = tuple(start + phase * period for _, phase, _ in cells)
    probes = Probes(at=at, duration=(plan.duration,) * len(cells),
                    force=tuple(j / plan.duration for j, _, _ in cells), angle=tuple(d for *_, d in cells))
    run_s = max(at) + plan.duration + AFTER_PUSH
    trial = Trial(spec, Scenario(name="push-map", more=((KEY, probes),)), duration=run_s,
                  control_dt=control_dt, seed=seed)
    sims = trial.run(BatchParams.repeat(trial.program, len(cells))).sims
    shape = (len(plan.impulses), len(plan.phases), len(plan.directions))
    survived = np.array([not s.fell for s in sims]).reshape(shape)
    fall = np.array([s.fall_time_s if s.fell else np.nan for s in sims], float).reshape(shape)
    held = {}
    for k, direction in enumerate(plan.directions):
        every_phase = survived[:, :, k].all(axis=1)  # per impulse
        # the largest impulse survived at every phase, all smaller ones too (a map is not monotone
        # at its edge: a lucky larger push is no hold)
        up_to = int(np.argmin(every_phase)) if not every_phase.all() else len(every_phase)
        held[direction] = plan.impulses[up_to - 1] if up_to else None
    return PushMap(plan, start, period, survived, fall, run_s, held)
