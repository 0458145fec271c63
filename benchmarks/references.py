"""The raw MuJoCo references bench_interpreter.py measures fsmtool against: the SIMBICON walk's own torques
replayed open loop through mj_step, native rollout and Batch.step, so MuJoCo integrates the same motion
with the same contacts as fsmtool did.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
MACHINE = ROOT / "machines" / "simbicon_walk.yaml"
SINGLE_DURATION = 10.0  # [s] simulated, one simulation
BATCH_DURATION = 2.0  # [s] simulated, per simulation of a batch
CHUNK = 200  # physics steps per rollout call: bounds the (n, steps, nu) control copy rollout makes


def _walk_torques(duration: float, control_dt: float | None):
    """The walk's model and the torques fsmtool applied, (control steps, 6), with steps per update."""
    from fsmtool.load.machine import load_machine
    from fsmtool.sim.trial import simulate

    run = simulate(load_machine(MACHINE), duration=duration, control_dt=control_dt, record=True)
    k = round(run.metrics["control_dt_s"] / run.metrics["timestep_s"])
    return run.biped, run.timeseries["torque"], k


def _timed(fn) -> dict:
    cpu, wall = time.process_time(), time.perf_counter()
    steps = fn()
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    return {"sim_steps": steps, "wall_s": wall, "cpu_s": cpu}


def _raw_mj_step(control_dt):
    """(start, go, final x): mj_step in a Python loop on one MjData, setting the recorded torques at the
    control rate; start puts the MjData back at the initial state (untimed)."""
    import mujoco

    biped, torques, k = _walk_torques(SINGLE_DURATION, control_dt)
    model, data = biped.model, mujoco.MjData(biped.model)
    controls = np.zeros((len(torques), model.nu))
    controls[:, biped.leg_ctrl] = torques
    ctrl = data.ctrl

    def go():
        step = mujoco.mj_step
        for u in controls:
            ctrl[:] = u
            for _ in range(k):
                step(model, data)
        return len(torques) * k

    return (lambda: mujoco.mj_resetData(model, data)), go, lambda: float(data.qpos[biped.root_x])


def raw_mj_step(control_dt):
    _, go, final_x = _raw_mj_step(control_dt)
    result = _timed(go)
    result["final_x"] = final_x()
    return result


def _raw_rollout(n: int, nthread: int, control_dt=None):
    """(start, go, final x): mujoco.batch rollout of n simulations on nthread threads, replaying the
    torques natively; start resets the batch (untimed)."""
    from mujoco import batch

    biped, torques, k = _walk_torques(BATCH_DURATION, control_dt)
    per_step = np.zeros((1, len(torques) * k, biped.model.nu))
    per_step[0][:, biped.leg_ctrl] = np.repeat(torques, k, axis=0)
    sims = batch.Batch(biped.model, n, nthread=nthread)
    qpos = sims.bind("qpos")
    sims.reset()

    def go():
        total = per_step.shape[1]
        for first in range(0, total, CHUNK):
            chunk = per_step[:, first:first + CHUNK]
            sims.rollout(chunk.shape[1], control=chunk, record=())
        return total * n

    return sims.reset, go, lambda: float(qpos[0, biped.root_x])


def raw_rollout(n: int, nthread: int, control_dt=None):
    _, go, final_x = _raw_rollout(n, nthread, control_dt)
    result = _timed(go)
    result["final_x"] = final_x()
    return result


def raw_batch_step(n: int, nthread: int, control_dt=None):
    """A bare mujoco.batch step loop: the recorded torques written with numpy, Batch.step(nstep=k)."""
    from mujoco import batch

    biped, torques, k = _walk_torques(BATCH_DURATION, control_dt)
    sims = batch.Batch(biped.model, n, nthread=nthread)
    ctrl, qpos = sims.bind("ctrl"), sims.bind("qpos")
    sims.bind("sensordata")  # the interpreter reads it, so the batch copies it out after every call
    sims.reset()
    legs = ctrl[:, biped.leg_ctrl[0]:biped.leg_ctrl[-1] + 1]

    def go():
        for u in torques:
            legs[...] = u
            sims.step(nstep=k)
        return len(torques) * k * n

    result = _timed(go)
    result["final_x"] = float(qpos[0, biped.root_x])
    return result
