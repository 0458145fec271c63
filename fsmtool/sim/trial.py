"""The one front door for a run: a machine or composite in a scenario, wired once, run once or as a batch.

Every caller goes through ``Trial``: the CLI's simulate and view, the search's backends, the benchmarks.
It owns the body, the world (the scenario's arena, perturbations and the run's observers), the program
and the run's duration, and picks the step: the native one (fsmtool/native) for every run it can take,
else the numpy step (fsmtool/sim/run.py) that is its reference and the only one an observer can follow.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fsmtool.body import Biped, body_of
from fsmtool.sim.explain import torque_limits
from fsmtool.sim.observers import Film, Progress
from fsmtool.sim.params import BatchParams
from fsmtool.sim.program import Program, compile_program
from fsmtool.sim.run import numpy_run
from fsmtool.sim.setup import BatchResult, RunOptions, Setup
from fsmtool.sim.world import World
from fsmtool.spec.composite import Composite
from fsmtool.spec.machine import Machine
from fsmtool.spec.scenario import Scenario

DEFAULT_DURATION = 10.0  # [s] for a machine; a composite runs to the end of its schedule


def natural_duration(spec: Machine | Composite) -> float:
    """[s] how long a run of ``spec`` lasts when neither the caller nor the scenario says."""
    if isinstance(spec, Composite) and spec.duration is not None:
        return spec.duration
    return DEFAULT_DURATION


def run_duration(spec, scenario: Scenario | None, duration: float | None) -> float:
    """[s] the one rule: the duration asked for, else the scenario's, else the spec's natural one."""
    return duration or (scenario.duration if scenario is not None else None) or natural_duration(spec)


def run_batch(program: Program, params: BatchParams, world: World, options: RunOptions,
              observe=None) -> BatchResult:
    """params.n_sim copies of the biped in ``world``, each with its own parameters, from the zero pose.

    ``observe(now, phase, sims)`` (optional) is called at every control step: a live viewer follows the
    run through it, on the numpy step. Without one, the native step runs the batch when it can.
    """
    if observe is None:
        from fsmtool.native import driver

        result = driver.run(program, params, world, options)
        if result is not None:
            return result
    return numpy_run(Setup(program, params, world, options), observe)


@dataclass
class SimulationRun:
    """What one simulation produced: the metrics (metrics.json) and, when recorded, the time series."""

    metrics: dict
    program: Program
    biped: Biped
    timeseries: dict[str, np.ndarray] = field(default_factory=dict)
    world: World | None = None  # the world it ran in: its model and camera, the pushes a video draws
    film: Film | None = None  # the frames kept for a video, if any


class Trial:
    """A spec wired for running: body, world, program, duration and options, built once.

    ``scenario`` (terrain, friction, pushes, balls, a treadmill) makes the world; ``frame_rate`` [1/s]
    keeps the state at that rate for a video (``film``); ``progress(now, total)`` is called as time
    advances; ``observe(now, phase, sims)`` at every control step (the numpy step).
    """

    def __init__(self, spec: Machine | Composite, scenario: Scenario | None = None, *, seed: int = 0,
                 control_dt: float | None = None, duration: float | None = None, record: bool = False,
                 frame_rate: float | None = None, progress=None, observe=None, nthread: int = 0) -> None:
        self.spec, self.scenario_given = spec, scenario is not None
        self.scenario = scenario if scenario is not None else Scenario()
        self.duration = run_duration(spec, scenario, duration)
        self.film = Film(frame_rate) if frame_rate else None
        observers = [self.film] if self.film is not None else []
        if progress is not None:
            observers.append(Progress(progress, self.duration))
        self.world = World(self.scenario, body_of(spec), self.duration, observers)
        self.biped = self.world.biped
        self.program = compile_program(spec)
        self.options = RunOptions(duration=self.duration, control_dt=control_dt, nthread=nthread,
                                  record=record, seed=seed)
        self.observe = observe

    def run(self, params: BatchParams | None = None, program: Program | None = None) -> BatchResult:
        """One simulation of the spec (``params`` None), or a batch of ``params`` (of ``program``)."""
        program = program or self.program
        params = params if params is not None else BatchParams.repeat(program, 1)
        return run_batch(program, params, self.world, self.options, self.observe)

    def run_specs(self, specs: list) -> BatchResult:
        """A batch of one simulation per spec (a search's candidates: the same states, other numbers)."""
        programs = [compile_program(spec) for spec in specs]
        return self.run(BatchParams.stack(programs), programs[0])

    def simulate(self) -> SimulationRun:
        """One simulation from the zero pose, measured: metrics.json's figures and the time series."""
        batch = self.run()
        result, spec, world = batch.sims[0], self.spec, self.world
        metrics = {"machine": spec.name, "kind": "composite" if isinstance(spec, Composite) else "machine",
                   "model": self.biped.name, "seed": self.options.seed, "timestep_s": batch.physics_dt,
                   "control_dt_s": batch.control_dt, **result.to_dict(), "wall_s": batch.wall_s}
        if isinstance(spec, Machine):
            metrics.pop("segments")
        if self.scenario_given:
            metrics["scenario"] = self.scenario.name
            metrics["perturbations"] = world.outcomes(0, result.fall_time_s, result.duration_s)
            metrics.update(world.summaries(0, metrics))
        # time is one column for the batch; every other series has a simulation axis after the step axis
        record = self.options.record
        timeseries = {k: v[:, 0] if k != "time" else v for k, v in batch.timeseries.items()} if record else {}
        if record:
            biped, legs = self.biped, self.program.channel_set.leg_names
            metrics["torque_at_limit"] = torque_limits(timeseries["torque"], biped.torque_low,
                                                       biped.torque_high, legs)
        if result.fell and self.film is not None:
            self.film.play_after_fall()  # the video's second after the fall; the metrics end at the fall
        return SimulationRun(_plain(metrics), self.program, self.biped, timeseries, world, self.film)


def simulate(spec: Machine | Composite, **options) -> SimulationRun:
    """One measured simulation of ``spec`` on one thread: ``Trial(spec, **options).simulate()``."""
    options.setdefault("nthread", 1)
    return Trial(spec, **options).simulate()


def _plain(value):
    """JSON-ready copy: numpy scalars to Python numbers, non-finite floats to None."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value
