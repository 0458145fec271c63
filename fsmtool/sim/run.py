"""The step loop: a few array operations per control step for a whole batch, physics in MuJoCo.

Per control step: copy the state into the observation rows, advance the FSM clocks, one stacked matrix
product for the torques (feedback.compile_gains), and the metrics' screens. Work that depends on the
phase is done only for the simulations that changed phase; see docs/performance.md for the costs.
"""

from __future__ import annotations

import math
import time as wallclock
from dataclasses import dataclass, field
from functools import cache

import numpy as np

from fsmtool.body.biped import Biped
from fsmtool.errors import FsmtoolError, UsageError
from fsmtool.sim import fsm
from fsmtool.sim.feedback import Layout, aligned_zeros, column_writer, compile_gains, has_blends, live_columns
from fsmtool.sim.metrics import MetricsAccumulator, SimResult
from fsmtool.sim.params import BatchParams
from fsmtool.sim.program import Program
from fsmtool.sim.series import Recording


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


def run_batch(program: Program, params: BatchParams, biped: Biped, options: RunOptions,
              world=None, observe=None) -> BatchResult:
    """Simulate params.n_sim copies of the biped, each with its own parameters, from the zero pose.

    ``world`` (optional, see fsmtool.sim.world) supplies the MuJoCo model with its terrain and balls
    and applies perturbations at each control step. ``observe(now, phase, sims)`` (optional) is called
    at every control step before the physics steps, with each simulation's current phase: a live viewer
    follows the run through it.

    The quiet steps run in C (fsmtool/native) when the extension is built and nothing is observed; the
    numpy loop below is the same law step by step, and the reference the native step is tested against.
    """
    if observe is None:
        from fsmtool.native import driver

        result = driver.run(program, params, biped, options, world)
        if result is not None:
            return result
    return _numpy_run(Setup(program, params, biped, options, world), observe)


class Setup:
    """Everything a run prepares before its first control step, for either step loop."""

    def __init__(self, program: Program, params: BatchParams, biped: Biped, options: RunOptions,
                 world=None, userdata=None) -> None:
        from mujoco import batch as mjbatch

        self.program, self.params, self.biped = program, params, biped
        self.options, self.world = options, world
        self.model = model = biped.model if world is None else world.model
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
        if world is not None:
            world.start(sims, options.seed)
        self.layout = layout = Layout.of(model)
        self.obs = obs = layout.new_rows(n)
        self.copies = layout.copies(obs, self.qpos, self.qvel, self.sensordata)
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
        self.clip = not bool(model.actuator_ctrllimited[biped.leg_ctrl].all())
        # MuJoCo resets a simulation whose state blows up (and only warns): without this it would carry on
        # from the rest pose as if nothing had happened. The counters are live views, per simulation.
        self.unstable = sims.warning[:, _unstable_warnings(), WARNING_COUNT]
        self.active = np.ones(n, bool)

    def refresh(self) -> None:
        """The observation rows from the batch's state and sensors."""
        for dst, src in self.copies:
            np.copyto(dst, src)

    def result(self, done: int, obs: np.ndarray, wall: float, timeseries: dict) -> BatchResult:
        end_time = min(self.n_control * self.dt, self.options.duration)
        results = self.metrics.finish(end_time, done, obs, wall)
        return BatchResult(results, self.dt, self.biped.timestep, wall, timeseries)


def _numpy_run(run: Setup, observe=None) -> BatchResult:
    """The step loop in numpy: one batch of array operations per control step."""
    from mujoco import batch as mjbatch

    program, params, biped, metrics, clocks = run.program, run.params, run.biped, run.metrics, run.clocks
    obs, layout, n, dt, k, sims, world = run.obs, run.layout, run.n, run.dt, run.k, run.sims, run.world
    copies, contact, feet, every_gain, active = run.copies, run.contact, run.feet, run.every_gain, run.active
    obs_column = obs[:, :, None]
    blend = obs[:, layout.blend] if has_blends(params) else None
    ramps = fsm.has_ramps(program)
    # One product per step gives the torques (rows :nt) and the metrics' screens (rows nt:), which stay
    # below their bounds while no simulation may have fallen and no foot changed contact.
    nt = every_gain.shape[2]  # leg channels: 6 planar, 12 in 3D
    gains = aligned_zeros((n, nt + metrics.n_screens, layout.width))
    gains[:, :nt] = every_gain[np.arange(n), clocks.phase]
    bounds = np.zeros((n, metrics.n_screens))
    metrics.attach_screens(gains[:, nt:], bounds)
    product = aligned_zeros((n, gains.shape[1], 1))
    tau, screens = product[:, :nt, 0], product[:, nt:, 0]
    quiet = np.zeros(bounds.shape, bool)
    wake = float(clocks.wake.min())  # [s] no exit or switch is due before
    write_ctrl = column_writer(run.ctrl, biped.leg_ctrl)
    clip = run.clip
    recorder = Recording(run) if run.options.record else None
    ids = None  # None: step every simulation
    durations = params.duration
    done = 0
    start = wallclock.perf_counter()
    (state_to, state_from), *rest = copies
    copy_more = rest[0] if len(rest) == 1 else None
    n_flags = quiet.size
    unstable = run.unstable
    copyto, matmul, less_equal, count_nonzero = np.copyto, np.matmul, np.less_equal, np.count_nonzero
    for step in range(run.n_control):
        now = step * dt
        if step:  # ufuncs take out positionally: keyword parsing is a measurable part of a step here
            copyto(state_to, state_from)
            if copy_more is not None:
                copyto(*copy_more)
            else:
                for dst, src in rest:
                    copyto(dst, src)
        if ramps:
            progress = fsm.refresh_ramps(program, clocks, durations, now)
            wake = float(clocks.wake.min())
        if blend is not None:
            _blend(clocks, now, blend)
        matmul(gains, obs_column, product)
        less_equal(screens, bounds, quiet)
        fell = None
        if now >= wake or count_nonzero(quiet) != n_flags:
            np.greater(feet(), 0, out=contact)
            landed = metrics.landings(contact)
            moved = bool((contact != metrics.prev_feet).any())
            touched = fsm.touch_downs(clocks, landed, step) if moved else None
            changed = fsm.advance(program, clocks, durations, step, now, touched, active)
            if len(changed):
                gains[changed, :nt] = every_gain[changed, clocks.phase[changed]]
                metrics.transitions(step, now, changed, clocks.phase, obs)
                if ramps:  # a simulation that switched segment starts its new segment's ramps at 0
                    progress = fsm.segment_progress(program, clocks, now)
                if blend is not None:
                    _blend(clocks, now, blend)
                np.matmul(gains, obs_column, out=product)
                wake = float(clocks.wake.min())
            if moved:
                metrics.contacts(step, contact, active)
            falling = ~quiet[:, :metrics.rules.shape[1]].all(axis=1) & active
            if falling.any():
                fell = metrics.falls(now, obs, np.flatnonzero(falling))
        if ramps:
            tau *= fsm.gain_scale(program, clocks, progress)[:, None]
        if clip:
            np.clip(tau, biped.ctrl_low, biped.ctrl_high, out=tau)
        write_ctrl(tau)
        metrics.effort()
        if world is not None:
            world.apply(sims, now, active)
        if observe is not None:
            observe(now, clocks.phase, sims)
        if recorder is not None:
            recorder.add(step, clocks, obs, tau)
        done = step + 1
        if fell is not None and len(fell):
            ids = _stop(fell, step, active, clocks, metrics, obs)
            wake = float(clocks.wake.min())
            if not len(ids):
                break
        try:
            sims.step(ids=ids, nstep=k)
        except mjbatch.SimulationError as exc:
            metrics.diverged(now + dt, exc.ids, [sims.error(int(i)) for i in exc.ids])
            ids = _stop(np.asarray(exc.ids, np.intp), step, active, clocks, metrics, obs)
            wake = float(clocks.wake.min())
            if not len(ids):
                break
        if count_nonzero(unstable):
            blown = np.flatnonzero(unstable.any(axis=1) & active)
            if len(blown):
                metrics.diverged(now + dt, blown, [unstable_message(unstable[i]) for i in blown])
                ids = _stop(blown, step, active, clocks, metrics, obs)
                wake = float(clocks.wake.min())
                if not len(ids):
                    break
    wall = wallclock.perf_counter() - start
    run.refresh()
    series = recorder.arrays(done, metrics.stopped_at) if recorder is not None else {}
    return run.result(done, obs, wall, series)


def unstable_message(counts: np.ndarray) -> str:
    what = [name for name, count in zip(UNSTABLE_NAMES, counts, strict=True) if count]
    return f"MuJoCo found a non-finite or huge {' and '.join(what)} and reset the simulation"


def _blend(clocks: fsm.Clocks, now: float, out: np.ndarray) -> None:
    """Each simulation's fraction of its phase elapsed, in [0, 1]: how far a linear blend has gone."""
    np.divide(fsm.time_in_phase(clocks, now), clocks.duration, out=out)
    np.minimum(out, 1.0, out=out)


def _stop(sims: np.ndarray, step: int, active: np.ndarray, clocks: fsm.Clocks,
          metrics: MetricsAccumulator, obs: np.ndarray) -> np.ndarray:
    """Stop simulations ``sims`` after control step ``step``; returns the ids still to step."""
    sims = sims[active[sims]]
    active[sims] = False
    fsm.freeze(clocks, sims)
    metrics.stop(step, sims, obs)
    return np.flatnonzero(active)


def _cores() -> int:
    import os

    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
