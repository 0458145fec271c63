"""The step loop: one numpy control computation per control step for a whole batch, physics in MuJoCo."""

from __future__ import annotations

import math
import time as wallclock
from dataclasses import dataclass, field

import numpy as np

from fsmtool.errors import FsmtoolError
from fsmtool.sim import control, fsm
from fsmtool.sim.biped import Biped
from fsmtool.sim.metrics import MetricsAccumulator, SimResult
from fsmtool.sim.params import BatchParams
from fsmtool.sim.program import Program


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
    if k < 1 or abs(ratio - k) > 1e-6:
        raise FsmtoolError(f"control_dt {options.control_dt} s is not a positive multiple of the "
                           f"physics timestep {biped.timestep} s")
    return k


def run_batch(program: Program, params: BatchParams, biped: Biped, options: RunOptions,
              world=None) -> BatchResult:
    """Simulate params.n_sim copies of the biped, each with its own parameters, from the zero pose.

    ``world`` (optional, see fsmtool.sim.world) supplies the MuJoCo model with its terrain and balls
    and applies perturbations at each control step.
    """
    from mujoco import batch as mjbatch

    model = biped.model if world is None else world.model
    n = params.n_sim
    k = control_steps(biped, options)
    dt = k * biped.timestep
    n_control = int(math.ceil(options.duration / dt - 1e-9))
    nthread = max(1, min(n, options.nthread or _cores()))
    sims = mjbatch.Batch(model, n, nthread=nthread)
    qpos, qvel, ctrl = sims.bind("qpos"), sims.bind("qvel"), sims.bind("ctrl")
    sensordata = sims.bind("sensordata")
    sims.reset()
    if world is not None:
        world.start(sims, options.seed)
    rows = np.arange(n)
    clocks = fsm.Clocks.start(program, n)
    metrics = MetricsAccumulator(program, biped, n, dt, k)
    metrics.begin(qpos, sensordata)
    recorder = _Recorder() if options.record else None
    active = np.ones(n, bool)
    ctrl_index = biped.leg_ctrl
    start = wallclock.perf_counter()
    for step in range(n_control):
        now = step * dt
        feet = biped.feet_on_ground(sensordata)
        swing = program.swing_side[clocks.phase]
        swing_contact = (swing >= 0) & feet[rows, np.maximum(swing, 0)]
        progress = fsm.segment_progress(program, clocks, now)
        durations = fsm.current_durations(program, params.duration, clocks, progress)
        changed = fsm.advance(program, clocks, now, dt, swing_contact, durations, active)
        if changed.any():
            metrics.transitions(now, np.flatnonzero(changed), clocks.phase)
            durations = fsm.current_durations(program, params.duration, clocks, progress)
        phase = clocks.phase
        blend = np.clip(clocks.time_in_phase / durations, 0.0, 1.0)[:, None]
        start_pose = params.target[rows, phase]
        targets = start_pose + blend * (params.target_next[rows, phase] - start_pose)
        com = biped.com_position(sensordata)
        com_vel = biped.com_velocity(sensordata)
        stance_x = biped.ankle_x(sensordata)[rows, program.stance_side[phase]]
        offset = control.balance_offset(params.cd[rows, phase], params.cv[rows, phase],
                                        com[:, 0], stance_x, com_vel[:, 0])
        hip_world = program.hip_world[phase]
        targets[:, 1:3] += hip_world * offset[:, None]
        scale = fsm.ramp(program.seg_gain_ramp[program.segment[phase]], progress)[:, None]
        torques = control.simbicon_torques(
            biped.angles(qpos), biped.velocities(qvel), targets,
            params.kp[rows, phase] * scale, params.kd[rows, phase] * scale,
            hip_world, program.hip_stance[phase], program.stance_share[phase])
        torques = np.clip(torques, biped.ctrl_low, biped.ctrl_high)
        ctrl[:, ctrl_index] = torques
        if world is not None:
            world.apply(sims, now, active)
        if recorder is not None:
            # angles in the frame of their targets: the swing hip as a world-frame thigh angle
            seen = biped.angles(qpos)
            seen[:, 1:3] += hip_world * seen[:, :1]
            recorder.add(now, phase, seen, targets, torques, com, com_vel, feet)
        active &= ~metrics.update(now, qpos, qvel, sensordata, feet, phase, active)
        if not active.any():
            break
        try:
            sims.step(ids=None if active.all() else np.flatnonzero(active), nstep=k)
        except mjbatch.SimulationError as exc:
            metrics.diverged(now + dt, exc.ids, [sims.error(int(i)) for i in exc.ids])
            active[exc.ids] = False
    wall = wallclock.perf_counter() - start
    end_time = min(n_control * dt, options.duration)
    results = metrics.finish(end_time, qpos, sensordata, wall)
    return BatchResult(results, dt, biped.timestep, wall,
                       recorder.arrays(program) if recorder is not None else {})


def _cores() -> int:
    import os

    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


class _Recorder:
    """Collects the time series of every control step."""

    def __init__(self) -> None:
        self.columns: dict[str, list] = {k: [] for k in (
            "time", "phase", "angle", "target", "torque", "com", "com_vel", "contact")}

    def add(self, now, phase, angle, target, torque, com, com_vel, contact) -> None:
        for key, value in (("time", now), ("phase", phase), ("angle", angle), ("target", target),
                           ("torque", torque), ("com", com), ("com_vel", com_vel),
                           ("contact", contact)):
            self.columns[key].append(np.array(value, copy=True))

    def arrays(self, program: Program) -> dict[str, np.ndarray]:
        return {k: np.stack(v) for k, v in self.columns.items()}
