"""The numpy step: a few array operations per control step for a whole batch, physics in MuJoCo.

Per control step: copy the state into the observation rows, advance the FSM clocks, one stacked matrix
product for the torques (feedback.compile_gains), and the metrics' screens. Work that depends on the
phase is done only for the simulations that changed phase; see docs/performance.md for the costs. It is
the reference the native step (fsmtool/native) is tested against, and the step every observed run takes.
"""

from __future__ import annotations

import time as wallclock

import numpy as np

from fsmtool.sim import fsm
from fsmtool.sim.feedback import aligned_zeros, column_writer, has_blends
from fsmtool.sim.metrics import MetricsAccumulator
from fsmtool.sim.series import Recording
from fsmtool.sim.setup import BatchResult, Setup, unstable_message


def numpy_run(run: Setup, observe=None) -> BatchResult:
    """The batch prepared in ``run`` stepped to its end in numpy; ``observe(now, phase, sims)`` (optional)
    is called at every control step before the physics steps."""
    return _NumpyStep(run, observe).go()


class _NumpyStep:
    """The step loop's arrays and the steps of one control step, in the order the native step keeps."""

    def __init__(self, run: Setup, observe) -> None:
        self.run, self.observe = run, observe
        n, metrics, clocks, layout = run.n, run.metrics, run.clocks, run.layout
        self.obs_column = run.obs[:, :, None]
        self.blend = run.obs[:, layout.blend] if has_blends(run.params) else None
        self.ramps = fsm.has_ramps(run.program)
        # One product per step gives the torques (rows :nt) and the metrics' screens (rows nt:), which stay
        # below their bounds while no simulation may have fallen and no foot changed contact.
        self.nt = nt = run.every_gain.shape[2]  # leg channels (6 planar, 12 in 3D), then the held joints
        self.gains = aligned_zeros((n, nt + metrics.n_screens, layout.width))
        self.gains[:, :nt] = run.every_gain[np.arange(n), clocks.phase]
        self.bounds = np.zeros((n, metrics.n_screens))
        metrics.attach_screens(self.gains[:, nt:], self.bounds)
        self.product = aligned_zeros((n, self.gains.shape[1], 1))
        self.tau, self.screens = self.product[:, :nt, 0], self.product[:, nt:, 0]
        self.quiet = np.zeros(self.bounds.shape, bool)
        self.wake = float(clocks.wake.min())  # [s] no exit or switch is due before
        self.write_ctrl = column_writer(run.ctrl, run.biped.drive_ctrl)
        self.low, self.high = run.biped.drive_low, run.biped.drive_high
        self.recorder = Recording(run) if run.options.record else None
        self.ids = None  # None: step every simulation
        self.progress = None

    def go(self) -> BatchResult:
        run = self.run
        done = 0
        start = wallclock.perf_counter()
        (state_to, state_from), *rest = run.copies
        copy_more = rest[0] if len(rest) == 1 else None
        n_flags, quiet = self.quiet.size, self.quiet
        copyto, matmul, less_equal, count_nonzero = np.copyto, np.matmul, np.less_equal, np.count_nonzero
        # the world acts before the step reads the state, as on the native step (a belt's new speed is fed
        # back at once); a world with nothing in it costs the step loop nothing
        world_apply = run.world.apply if run.world.acts else None
        for step in range(run.n_control):
            now = step * run.dt
            if world_apply is not None:
                world_apply(run.sims, now, run.active)
            if step:  # ufuncs take out positionally: keyword parsing is a measurable part of a step here
                copyto(state_to, state_from)
                if copy_more is not None:
                    copyto(*copy_more)
                else:
                    for dst, src in rest:
                        copyto(dst, src)
                if run.derive is not None:  # a free root's angles from the rows just copied
                    run.derive()
            elif world_apply is not None:  # what the world did at the start, in the rows Setup filled
                run.refresh()
            if self.ramps:
                self.progress = fsm.refresh_ramps(run.program, run.clocks, run.params.duration, now)
                self.wake = float(run.clocks.wake.min())
            if self.blend is not None:
                _blend(run.clocks, now, self.blend)
            matmul(self.gains, self.obs_column, self.product)
            less_equal(self.screens, self.bounds, quiet)
            fell = self._settle(step, now) if now >= self.wake or count_nonzero(quiet) != n_flags else None
            self._control(step, now)
            done = step + 1
            if fell is not None and len(fell) and not self._stop(fell, step):
                break
            if not self._physics(step, now):
                break
        wall = wallclock.perf_counter() - start
        run.refresh()
        series = self.recorder.arrays(done, run.metrics.stopped_at) if self.recorder is not None else {}
        return run.result(done, run.obs, wall, series)

    def _settle(self, step: int, now: float):
        """Exits, switches, contacts and the exact fall test, when a screen or a clock asks: the fallen."""
        run, metrics, clocks, nt = self.run, self.run.metrics, self.run.clocks, self.nt
        contact = run.contact
        np.greater(run.feet(), 0, out=contact)
        landed = metrics.landings(contact)
        moved = bool((contact != metrics.prev_feet).any())
        touched = fsm.touch_downs(clocks, landed, step) if moved else None
        changed = fsm.advance(run.program, clocks, run.params.duration, step, now, touched, run.active)
        if len(changed):
            self.gains[changed, :nt] = run.every_gain[changed, clocks.phase[changed]]
            metrics.transitions(step, now, changed, clocks.phase, run.obs)
            if self.ramps:  # a simulation that switched segment starts its new segment's ramps at 0
                self.progress = fsm.segment_progress(run.program, clocks, now)
            if self.blend is not None:
                _blend(clocks, now, self.blend)
            np.matmul(self.gains, self.obs_column, out=self.product)
            self.wake = float(clocks.wake.min())
        if moved:
            metrics.contacts(step, contact, run.active)
        falling = ~self.quiet[:, :metrics.rules.shape[1]].all(axis=1) & run.active
        return metrics.falls(now, run.obs, np.flatnonzero(falling)) if falling.any() else None

    def _control(self, step: int, now: float) -> None:
        """The torques written, effort counted, the observer called, the step recorded."""
        run, tau = self.run, self.tau
        if self.ramps:
            tau *= fsm.gain_scale(run.program, run.clocks, self.progress)[:, None]
        if run.clip:
            np.clip(tau, self.low, self.high, out=tau)
        self.write_ctrl(tau)
        run.metrics.effort()
        if self.observe is not None:
            self.observe(now, run.clocks.phase, run.sims)
        if self.recorder is not None:
            self.recorder.add(step, run.clocks, run.obs, tau)

    def _physics(self, step: int, now: float) -> bool:
        """The physics steps of the simulations still up; a MuJoCo error or a blow-up stops those it hit.
        False: none is left."""
        from mujoco import batch as mjbatch

        run = self.run
        try:
            run.sims.step(ids=self.ids, nstep=run.k)
        except mjbatch.SimulationError as exc:
            run.metrics.diverged(now + run.dt, exc.ids, [run.sims.error(int(i)) for i in exc.ids])
            if not self._stop(np.asarray(exc.ids, np.intp), step):
                return False
        if np.count_nonzero(run.unstable):
            blown = np.flatnonzero(run.unstable.any(axis=1) & run.active)
            if len(blown):
                run.metrics.diverged(now + run.dt, blown, [unstable_message(run.unstable[i]) for i in blown])
                return self._stop(blown, step)
        return True

    def _stop(self, sims: np.ndarray, step: int) -> bool:
        """Stop ``sims`` after control step ``step``; False: none is left to step."""
        run = self.run
        self.ids = _stop(sims, step, run.active, run.clocks, run.metrics, run.obs)
        self.wake = float(run.clocks.wake.min())
        return bool(len(self.ids))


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
