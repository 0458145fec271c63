"""The native step: the C callback runs the control steps, Python runs what it must see.

The front door (fsmtool/sim/trial.py) picks it for every run it can take. Python prepares the run
exactly as the numpy step does (fsmtool.sim.setup.Setup), hands the C step the
compiled tables, and advances the batch in chunks of many control steps with one ``Batch.step`` each.
Chunks end where the world has something to do (a push, a throw, a video frame, progress). After a chunk
Python replays the C step's log (transitions, contact changes) into the metrics in the numpy loop's order,
with the metrics' own methods, and settles what it must decide:

- a fall found by the C step's screens: Python's exact test (metrics.falls) names it, and the fallen
  simulation gets back the state the C step kept at its fall, so that it is left where the numpy loop
  leaves it (not stepped after its fall);
- a MuJoCo error or blow-up: the simulations concerned are run again from the chunk's start one control
  step at a time, checked after each as the numpy loop checks them.

A run the native step cannot take (an observer, an unsupported model, the callback held elsewhere)
returns None, and the front door takes the numpy step.
"""

from __future__ import annotations

import ctypes
import time as wallclock

import numpy as np

from fsmtool import native
from fsmtool.body.bind import USERDATA_SLOTS
from fsmtool.errors import FsmtoolError
from fsmtool.native import tables as native_tables
from fsmtool.sim import fsm
from fsmtool.sim.series import timeseries
from fsmtool.sim.setup import BatchResult, RunOptions, Setup, unstable_message

# Control steps per Batch.step call at most: bounds the event log (two rows per simulation and step at
# most; pages never written are never mapped) and what a MuJoCo error makes run again step by step. The
# cost per chunk is a few numpy calls and a wake of the thread pool (docs/performance.md).
CHUNK = 2000
_RK4 = 1  # mjtIntegrator.mjINT_RK4: four forward passes (and control callbacks) per physics step


class Fallback(Exception):
    """The native step met something only the numpy loop settles exactly: run the batch there."""


def unsupported(model) -> str | None:
    """Why the native step cannot run ``model``, or None."""
    if int(model.nuserdata) < USERDATA_SLOTS:
        return f"the model has {model.nuserdata} userdata slots, the native step needs {USERDATA_SLOTS}"
    if (np.asarray(model.sensor_needstage) > 2).any():
        return "the model has acceleration-stage sensors"
    return None


def run(program, params, world, options: RunOptions) -> BatchResult | None:
    """The batch on the native step, or None when the numpy step must run it."""
    step = native.module()
    model = world.model
    if step is None or unsupported(model) is not None:
        return None
    import mujoco

    if not native.acquire():  # another thread's run holds the callback
        return None
    try:
        if mujoco.get_mjcb_control() is not None:  # someone else's controller: leave it be
            return None
        try:
            return _Run(step, program, params, world, options).go()
        except Fallback:
            return None
        finally:  # removed on the way out, however the run ended
            mujoco.set_mjcb_control(None)
            step.release()
    finally:
        native.release()


class _Run:
    def __init__(self, step, program, params, world, options) -> None:
        import mujoco

        self.step_module = step
        token = float(np.random.default_rng().integers(1, 2**52))
        self.run = run = Setup(program, params, world, options, userdata=_marker(token))
        if run.every_gain.shape[2] > step.MAX_TAU:  # a humanoid with many held joints: numpy drives them
            raise Fallback
        self.state = native_tables.State(run)
        # the metrics keep their contact screens up to date as contacts are replayed; the C step has its own
        screens = run.metrics.n_screens
        run.metrics.attach_screens(np.zeros((run.n, screens, run.layout.width)), np.zeros((run.n, screens)))
        nforward = 4 if int(run.model.opt.integrator) == _RK4 else 1
        self.tables = native_tables.build(run, self.state, token, nforward, CHUNK)
        try:
            step.configure(*self.tables.packed())
        except ValueError as exc:  # refused before any step: a bad index or a non-finite gain
            raise FsmtoolError(f"the native step refuses this run: {exc}") from None
        self.callback = ctypes.CDLL(step.__file__).fsmtool_control
        mujoco.set_mjcb_control(self.callback)
        # the replay's rows: each simulation's phase, centre of mass and feet as the metrics last saw them
        self.phases = np.zeros(run.n, np.intp)
        self.com = np.zeros_like(run.obs)
        self.feet = run.metrics.prev_feet.copy()

    def go(self) -> BatchResult:
        run, state = self.run, self.state
        start = wallclock.perf_counter()
        s = 0
        self.done = 0
        while s < run.n_control and run.active.any():
            end = self._chunk_end(s)
            self._chunk(s, end)
            s = end
        wall = wallclock.perf_counter() - start
        run.refresh()
        stopped = state.status != self.step_module.RUNNING
        run.obs[stopped] = state.obs[stopped]  # a stopped simulation's last row (its sensors included)
        run.metrics.abs_velocity[:] = state.effort()
        series = {}
        if run.options.record:
            series = timeseries(run, self.done, run.metrics.stopped_at, *self.tables.record())
        return run.result(self.done, run.obs, wall, series)

    def _chunk_end(self, s: int) -> int:
        """The control step the next chunk ends before: where the world next has something to do."""
        run = self.run
        end = min(run.n_control, s + CHUNK)
        self.step_module.set_armed(False)  # the world may call forward(); that is not a physics step
        run.world.apply(run.sims, s * run.dt, run.active)
        due = run.world.next_due()
        if due is not None:
            end = min(end, max(s + 1, _first_step_at(due, run.dt)))
        return end

    def _ids(self):
        active = self.run.active
        return None if active.all() else np.flatnonzero(active).astype(np.int32)

    def _chunk(self, s: int, end: int) -> None:
        from mujoco import batch as mjbatch

        run, state = self.run, self.state
        running = run.active.copy()
        before = state.snapshot(run.sims)
        state.log_count[0] = 0
        failed = np.zeros(0, np.intp)
        self.step_module.set_armed(True)
        try:
            run.sims.step(ids=self._ids(), nstep=(end - s) * run.k)
        except mjbatch.SimulationError as exc:
            failed = np.asarray(exc.ids, np.intp)
        finally:
            self.step_module.set_armed(False)
        if state.log_count[0] > state.log_capacity:
            raise FsmtoolError(f"native step: {state.log_count[0]} events in a chunk of {end - s} steps "
                               f"(capacity {state.log_capacity})")
        suspect = np.zeros(run.n, bool)
        suspect[failed] = True
        suspect |= run.unstable.any(axis=1)
        suspect &= running
        fell = running & ~suspect & (state.status == self.step_module.FELL)
        events = state.log_rows(keep=~suspect if suspect.any() else None)
        stops = []
        if fell.any():  # back to the state each had at its fall (the batch stepped it on to the chunk's end)
            sims = np.flatnonzero(fell)
            run.sims.state[sims] = state.fall_state[sims]
            stops += [(int(state.stop_step[i]), "fell", int(i)) for i in sims]
        if suspect.any():
            extra, more_stops = self._step_by_step(before, np.flatnonzero(suspect), s, end)
            events = np.concatenate([events, extra])
            stops += more_stops
        self._replay(events, stops)
        self.done = end if run.active.any() else max(stop for stop, _, _ in stops) + 1

    def _step_by_step(self, before, sims: np.ndarray, s: int, end: int):
        """The simulations that failed or blew up, again from the chunk's start, one control step at a time,
        checked after each step as the numpy loop checks them. Returns their log rows and stops."""
        from mujoco import batch as mjbatch

        run, state, step_module = self.run, self.state, self.step_module
        state.restore(before, sims, run.sims)
        run.sims.warning[sims] = before.warning[sims]
        rows, stops = [], []
        live = sims.copy()
        for t in range(s, end):
            if not len(live):
                break
            state.log_count[0] = 0
            step_module.set_armed(True)
            try:
                run.sims.step(ids=live.astype(np.int32), nstep=run.k)
                failed = np.zeros(0, np.intp)
            except mjbatch.SimulationError as exc:
                failed = np.asarray(exc.ids, np.intp)
            finally:
                step_module.set_armed(False)
            rows.append(state.log_rows())
            now = t * run.dt
            fell = live[state.status[live] == step_module.FELL]
            if len(fell):  # not stepped after its fall
                run.sims.state[fell] = state.fall_state[fell]
                stops += [(t, "fell", int(i)) for i in fell]
            if len(failed):
                run.metrics.diverged(now + run.dt, failed, [run.sims.error(int(i)) for i in failed])
                stops += [(t, "diverged", int(i)) for i in failed]
            rest = np.setdiff1d(live, np.concatenate([fell, failed]))
            blown = rest[run.unstable[rest].any(axis=1)]
            if len(blown):
                run.metrics.diverged(now + run.dt, blown, [unstable_message(run.unstable[i]) for i in blown])
                stops += [(t, "diverged", int(i)) for i in blown]
            for i in np.concatenate([failed, blown]).astype(np.intp):
                state.status[i], state.stop_step[i] = step_module.STOPPED, t
            live = np.setdiff1d(rest, blown)
        return (np.concatenate(rows) if rows else state.log_rows()[:0]), stops

    def _replay(self, events: np.ndarray, stops: list) -> None:
        """The chunk's transitions, contact changes and stops into the metrics, in the numpy loop's order:
        at each control step, the transitions (by simulation), then the contact changes, then the stops.

        The log is sorted once and read as plain lists, one metrics call per (step, kind) group: a chunk
        holds a few events per simulation and second, for which numpy calls per step cost more."""
        if not len(events) and not stops:
            return
        run, metrics, kind = self.run, self.run.metrics, self.step_module
        events = events[np.lexsort((events[:, 1], events[:, 2], events[:, 0]))]
        steps, sims, kinds, values = (events[:, column].tolist() for column in range(4))
        coms = self.state.log_com_of(events).tolist()
        groups = (np.flatnonzero(np.diff(events[:, 0] * 2 + events[:, 2])) + 1).tolist()
        starts, ends = ([0, *groups], [*groups, len(steps)]) if steps else ([], [])
        stop_at: dict[int, list] = {}
        for step, what, sim in stops:
            stop_at.setdefault(step, []).append((what, sim))
        pending = sorted(stop_at)
        phases, com, com_col, feet = self.phases, self.com, run.layout.sensor + run.biped.com, self.feet
        for a, b in zip(starts, ends, strict=True):
            step = steps[a]
            while pending and pending[0] < step:
                self._stops(pending.pop(0), stop_at)
            if kinds[a] == kind.LOG_TRANSITION:
                for sim, phase, x in zip(sims[a:b], values[a:b], coms[a:b], strict=True):
                    phases[sim], com[sim, com_col] = phase, x
                metrics.transitions(step, step * run.dt, sims[a:b], phases, com)
            else:
                for sim, both in zip(sims[a:b], values[a:b], strict=True):
                    feet[sim, 0], feet[sim, 1] = both & 1, both >> 1
                metrics.contacts(step, feet, run.active)
        while pending:
            self._stops(pending.pop(0), stop_at)

    def _stops(self, step: int, stop_at: dict) -> None:
        for what, sim in stop_at[step]:
            self._stop(step, step * self.run.dt, what, sim)

    def _stop(self, step: int, now: float, what: str, sim: int) -> None:
        run, state = self.run, self.state
        rows = np.array([sim], np.intp)
        if what == "fell" and not len(run.metrics.falls(now, state.obs, rows)):
            raise Fallback(f"simulation {sim}: the C step saw a fall at step {step}, metrics.falls does not")
        run.metrics.abs_velocity[sim] = state.effort()[sim]
        run.active[sim] = False
        fsm.freeze(run.clocks, rows)
        run.metrics.stop(step, rows, state.obs)


def _marker(token: float):
    """Write each simulation's index and the run's token into its userdata: the callback finds it there."""
    def mark(sims) -> None:
        userdata = sims.bind("userdata")
        userdata[:, 0] = np.arange(sims.nsim)
        userdata[:, 1] = token
    return mark


def _first_step_at(time: float, dt: float, eps: float = 1e-9) -> int:
    """The first control step whose time reaches ``time`` within eps (World.apply's comparison)."""
    step = int(np.ceil((time - eps) / dt))
    while step > 0 and (step - 1) * dt >= time - eps:
        step -= 1
    while step * dt < time - eps:
        step += 1
    return step
