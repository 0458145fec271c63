"""One simulation of a machine or composite from rest: the interpreter's front door for the CLI."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fsmtool.body import Biped, body_of
from fsmtool.sim.explain import torque_limits
from fsmtool.sim.params import BatchParams
from fsmtool.sim.program import Program, compile_program
from fsmtool.sim.run import RunOptions, run_batch
from fsmtool.spec.composite import Composite
from fsmtool.spec.machine import Machine
from fsmtool.spec.scenario import Scenario

DEFAULT_DURATION = 10.0  # [s] for a machine; a composite runs to the end of its schedule


@dataclass
class SimulationRun:
    """What one simulation produced: the metrics (metrics.json) and, when recorded, the time series."""

    metrics: dict
    program: Program
    biped: Biped
    timeseries: dict[str, np.ndarray] = field(default_factory=dict)
    world: object | None = None  # the fsmtool.sim.world.World it ran in (frames for a video), if any


def natural_duration(spec: Machine | Composite) -> float:
    """[s] how long a run lasts when the caller does not say."""
    if isinstance(spec, Composite) and spec.duration is not None:
        return spec.duration
    return DEFAULT_DURATION


def simulate(spec: Machine | Composite, *, duration: float | None = None, control_dt: float | None = None,
             seed: int = 0, world=None, record: bool = False, biped: Biped | None = None,
             scenario: Scenario | None = None, frame_rate: float | None = None,
             progress=None, observe=None) -> SimulationRun:
    """Run ``spec`` once from the zero pose and measure it.

    ``scenario`` (terrain, friction, pushes, balls) builds the world the run happens in; ``frame_rate``
    [1/s] keeps the state at that rate for a video; ``progress(now, total)`` is called as time advances;
    ``observe(now, phase, sims)`` at every control step (see run_batch).
    The duration is ``duration``, else the scenario's, else the spec's natural one.
    """
    duration = duration or (scenario.duration if scenario is not None else None) or natural_duration(spec)
    if world is None and (scenario is not None or frame_rate or progress is not None):
        from fsmtool.sim.world import World

        world = World(scenario or Scenario(), body_of(spec), duration, frame_rate=frame_rate,
                      progress=progress)
    if world is not None and biped is None:
        biped = getattr(world, "biped", None)
    biped = biped or body_of(spec).biped
    program = compile_program(spec)
    options = RunOptions(duration=duration, control_dt=control_dt, nthread=1, record=record, seed=seed)
    batch = run_batch(program, BatchParams.repeat(program, 1), biped, options, world=world,
                      observe=observe)
    result = batch.sims[0]
    metrics = {
        "machine": spec.name,
        "kind": "composite" if isinstance(spec, Composite) else "machine",
        "model": biped.name,
        "seed": seed,
        "timestep_s": batch.physics_dt,
        "control_dt_s": batch.control_dt,
        **result.to_dict(),
        "wall_s": batch.wall_s,
    }
    if isinstance(spec, Machine):
        metrics.pop("segments")
    if scenario is not None:
        metrics["scenario"] = scenario.name
        metrics["perturbations"] = world.outcomes(0, result.fall_time_s, result.duration_s)
    # time is one column for the batch; every other series has a simulation axis after the step axis
    timeseries = {k: v[:, 0] if k != "time" else v for k, v in batch.timeseries.items()} if record else {}
    if record:
        metrics["torque_at_limit"] = torque_limits(timeseries["torque"], biped.torque_low, biped.torque_high,
                                                   program.channel_set.leg_names)
    if result.fell and world is not None and getattr(world, "frames", None):
        world.play_after_fall()  # the video's second after the fall; the metrics end at the fall
    return SimulationRun(_plain(metrics), program, biped, timeseries, world)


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
