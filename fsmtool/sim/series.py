"""A run's time series: the raw rows of every control step, kept at the cost of a copy, then the report's
series (angles and targets in the machine's frames, torques, centre of mass, contacts) built once.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from fsmtool.sim import control, fsm

if TYPE_CHECKING:
    from fsmtool.sim.setup import Setup


class Recording:
    """The raw rows of every control step (observation, phase, torques, blend), kept at the cost of a copy;
    ``timeseries`` turns them into the report's series afterwards, for all steps at once."""

    def __init__(self, run: Setup) -> None:
        self.run = run
        shape = (run.n_control, run.n)
        self.obs = np.zeros((*shape, run.layout.width))
        self.tau = np.zeros((*shape, run.every_gain.shape[2]))
        self.phase = np.zeros(shape, np.int64)
        self.blend = np.zeros(shape)

    def add(self, step: int, clocks: fsm.Clocks, obs: np.ndarray, tau: np.ndarray) -> None:
        self.obs[step], self.tau[step], self.phase[step] = obs, tau, clocks.phase
        now = step * self.run.dt
        np.minimum(fsm.time_in_phase(clocks, now) / clocks.duration, 1.0, out=self.blend[step])

    def arrays(self, done: int, stopped_at: np.ndarray) -> dict[str, np.ndarray]:
        return timeseries(self.run, done, stopped_at, self.obs, self.phase, self.tau, self.blend)


def timeseries(run: Setup, done: int, stopped_at: np.ndarray, obs: np.ndarray, phase: np.ndarray,
               tau: np.ndarray, blend: np.ndarray) -> dict[str, np.ndarray]:
    """The time series of the first ``done`` control steps, in the frames of the machine's targets.

    Rows are (step, sim). A simulation that stopped keeps the values of its last step.
    """
    obs, phase, tau, blend = obs[:done].copy(), phase[:done].copy(), tau[:done].copy(), blend[:done].copy()
    for i in np.flatnonzero((stopped_at >= 0) & (stopped_at < done - 1)):
        last = stopped_at[i]
        for series in (obs, phase, tau, blend):
            series[last + 1:, i] = series[last, i]
    program, params, biped, layout = run.program, run.params, run.biped, run.layout
    steps, n = phase.shape
    flat = lambda a: a.reshape(steps * n, *a.shape[2:])  # noqa: E731
    rows, phase_flat, x = np.tile(np.arange(n), steps), flat(phase), flat(obs)
    sensors = x[:, layout.sensor:layout.one]
    com, com_vel = biped.com_position(sensors), biped.com_velocity(sensors)
    hip_world = program.hip_world[phase_flat]
    # angles in the frame of their targets: the swing hip as a world-frame thigh angle
    angle = biped.angles(x)
    start_pose = params.target[rows, phase_flat]
    target = start_pose + flat(blend)[:, None] * (params.target_next[rows, phase_flat] - start_pose)
    stance = np.arange(len(rows)), program.stance_side[phase_flat]
    feedback = {0: (params.cd, params.cv), 1: (params.cd_lateral, params.cv_lateral)}
    channels = program.channel_set
    if channels.spatial:
        axes = control.placement_axes(params.target[rows, phase_flat, channels.index("heading")])
    for plane in channels.planes:
        hips = list(plane.hips)
        angle[:, hips] += hip_world * angle[:, plane.trunk:plane.trunk + 1]
        if plane.balance_axis is not None:
            axis = plane.balance_axis
            cd, cv = (f[rows, phase_flat] for f in feedback[axis])
            if channels.spatial:  # d and v along the heading target's forward and left
                u = axes[axis]
                ankle = np.stack([sensors[:, biped.ankle_pos + k][stance] for k in (0, 1)], axis=1)
                offset = control.balance_offset(cd, cv, control.along(u, com), control.along(u, ankle),
                                                control.along(u, com_vel))
            else:
                ankle = sensors[:, biped.ankle_pos + axis][stance]
                offset = control.balance_offset(cd, cv, com[:, axis], ankle, com_vel[:, axis])
            target[:, hips] += hip_world * offset[:, None]
        # a stance hip has no target of its own (it takes the trunk's torque): NaN, not a fake 0
        target[:, hips] = np.where(program.hip_stance[phase_flat] > 0, np.nan, target[:, hips])
    contact = sensors[:, biped.foot_contact] > 0
    shaped = lambda a: a.reshape(steps, n, *a.shape[1:])  # noqa: E731
    # the raw state (views into the copied rows, no further copy): gait analysis's inverse dynamics
    # (fsmtool/analysis/kinetics.py) reads it; timeseries.npz does not keep it (fsmtool/report/bundle.py)
    return {"time": np.arange(steps) * run.dt, "phase": phase.astype(np.intp), "angle": shaped(angle),
            "target": shaped(target), "torque": shaped(biped.torques(flat(tau)[:, :len(biped.leg_ctrl)])),
            "com": shaped(com.copy()),
            "com_vel": shaped(com_vel.copy()), "contact": shaped(contact),
            "qpos": shaped(x[:, :layout.qvel]), "qvel": shaped(x[:, layout.qvel:layout.sensor])}
