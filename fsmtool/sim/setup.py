"""What a run prepares before its first control step, for either step (numpy or native), and its result."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cache

import numpy as np

from fsmtool.body.biped import Biped
from fsmtool.errors import FsmtoolError, UsageError
from fsmtool.sim import fsm
from fsmtool.sim.feedback import Layout, compile_gains, live_columns
from fsmtool.sim.metrics import MetricsAccumulator, SimResult
from fsmtool.sim.params import BatchParams
from fsmtool.sim.program import Program


@cache
def _unstable_warnings() -> slice:
    """mjWARN_BADQPOS, _BADQVEL and _BADQACC in MuJoCo's warning counters (consecutive: a slice keeps
    the live view that fancy indexing would copy)."""
    import mujoco

    codes = [int(getattr(mujoco.mjtWarning, f"mjWARN_BAD{name}")) for name in ("QPOS", "QVEL", "QACC")]
    if codes != list(range(codes[0], codes[0] + 3)):
        raise FsmtoolError(f"unexpected MuJoCo warning codes {codes}; fsmtool expects three in a row")
    return slice(codes[0], codes[0] + 3)


UNSTABLE_NAMES = ("position", "velocity", "acceleration")
# Batch.warning is (n_sim, mjNWARNING, 2): one mjWarningStat {lastinfo, number} per warning. The count is
# `number`, the second field; `lastinfo` is the DOF it last happened at (0 for DOF 0: it hid blow-ups).
WARNING_COUNT = 1


@dataclass
class RunOptions:
    """How to run: horizon, control rate, threads, what to record."""

    duration: float = 10.0  # [s] simulated time
    control_dt: float | None = None  # [s] control period; None: every physics step
    nthread: int = 0  # 0: one per core, at most one per simulation
    record: bool = False  # keep the time series of every control step
    seed: int = 0


@dataclass
class BatchResult:
    """Per-simulation results and, when recorded, the time series (leading axes: step, sim)."""

    sims: list[SimResult]
    control_dt: float  # [s]
    physics_dt: float  # [s]
    wall_s: float
    timeseries: dict[str, np.ndarray] = field(default_factory=dict)


def control_steps(biped: Biped, options: RunOptions) -> int:
    """Physics steps per control update; control_dt must be a positive multiple of the timestep."""
    if options.control_dt is None:
        return 1
    ratio = options.control_dt / biped.timestep
    k = round(ratio)
    if k < 1 or abs(ratio - k) > 1e-6:  # the period comes from --control-dt only: a usage error
        raise UsageError(f"control_dt {options.control_dt:g} s is not a positive multiple of the "
                         f"physics timestep {biped.timestep:g} s (--control-dt)")
    return k


class Setup:
    """Everything a run prepares before its first control step, for either step loop."""

    def __init__(self, program: Program, params: BatchParams, world, options: RunOptions,
                 userdata=None) -> None:
        from mujoco import batch as mjbatch

        self.program, self.params, self.biped = program, params, world.biped
        biped = world.biped
        self.options, self.world = options, world
        self.model = model = world.model
        self.n = n = params.n_sim
        self.k = k = control_steps(biped, options)
        self.dt = dt = k * biped.timestep
        self.n_control = int(math.ceil(options.duration / dt - 1e-9))
        nthread = max(1, min(n, options.nthread or _cores()))
        self.sims = sims = mjbatch.Batch(model, n, nthread=nthread)
        self.qpos, self.qvel, self.ctrl = sims.bind("qpos"), sims.bind("qvel"), sims.bind("ctrl")
        self.sensordata = sims.bind("sensordata")
        sims.reset()
        if userdata is not None:  # before the world's start: its forward() calls meet a marked simulation
            userdata(sims)
        if biped.start_qpos is not None:  # the binding's start: on the ground, held joints at their targets
            self.qpos[:] = biped.start_qpos
            sims.forward()
        world.start(sims, options.seed)
        self.layout = layout = Layout.of(model, biped)
        self.obs = obs = layout.new_rows(n)
        self.copies = layout.copies(obs, self.qpos, self.qvel, self.sensordata)
        self.derive = layout.deriver(obs, biped)  # a free root's angles, after each copy; None: none
        self.refresh()
        self.contact = np.zeros((n, 2), bool)
        self.feet = live_columns(self.sensordata, biped.foot_contact)
        np.greater(self.feet(), 0, out=self.contact)
        self.clocks = fsm.Clocks.start(program, params.duration)
        self.metrics = metrics = MetricsAccumulator(program, biped, n, dt, k, layout)
        metrics.begin(obs, self.contact)
        metrics.track_effort(obs)
        self.every_gain = compile_gains(program, params, biped, layout)
        # MuJoCo clamps the controls of ctrllimited actuators to their range, exactly as np.clip would.
        self.clip = not bool(model.actuator_ctrllimited[biped.drive_ctrl].all())
        # MuJoCo resets a simulation whose state blows up (and only warns): without this it would carry on
        # from the rest pose as if nothing had happened. The counters are live views, per simulation.
        self.unstable = sims.warning[:, _unstable_warnings(), WARNING_COUNT]
        self.active = np.ones(n, bool)

    def refresh(self) -> None:
        """The observation rows from the batch's state and sensors."""
        for dst, src in self.copies:
            np.copyto(dst, src)
        if self.derive is not None:
            self.derive()

    def result(self, done: int, obs: np.ndarray, wall: float, timeseries: dict) -> BatchResult:
        end_time = min(self.n_control * self.dt, self.options.duration)
        results = self.metrics.finish(end_time, done, obs, wall)
        return BatchResult(results, self.dt, self.biped.timestep, wall, timeseries)


def unstable_message(counts: np.ndarray) -> str:
    what = [name for name, count in zip(UNSTABLE_NAMES, counts, strict=True) if count]
    return f"MuJoCo found a non-finite or huge {' and '.join(what)} and reset the simulation"



def _cores() -> int:
    import os

    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
