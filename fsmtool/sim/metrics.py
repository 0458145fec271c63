"""What a run measured, per simulation: falls, distance, speed, flight, steps, effort, timeline.

Per control step the accumulator integrates the effort (one array operation); the step loop screens
for contact changes and possible falls (``attach_screens``: rows of the control's matrix product) and
calls ``contacts`` and ``falls`` only when a screen fires. A simulation that stops (fall or MuJoCo
error) is no longer stepped, so its state is frozen; its figures are snapshotted when it stops.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fsmtool.body.biped import Biped
from fsmtool.sim.explain import at_fall, diverged_details
from fsmtool.sim.falls import fall_hip_height, fall_of, fall_rules
from fsmtool.sim.feedback import Layout, live_columns
from fsmtool.sim.program import Program
from fsmtool.sim.strikes import STRIKE_MIN_AIRTIME

_TINY = float(np.finfo(float).smallest_subnormal)
EFFORT_RING = 32  # control steps of |joint velocity| buffered before they are summed


@dataclass
class SimResult:
    """The measured outcome of one simulation (metrics.json is its dict)."""

    duration_s: float
    fell: bool
    fall_time_s: float | None
    fall_reason: str | None
    distance_m: float
    mean_speed_mps: float
    flight_fraction: float
    steps: int
    sum_abs_joint_velocity: float
    physics_steps: int
    timeline: list[dict] = field(default_factory=list)
    segments: list[dict] = field(default_factory=list)
    fall: dict | None = None  # the fall explained (fall_details), None unless it fell
    # a 3D body's (None on a planar one, and then not in metrics.json): the centre of mass's sideways
    # travel (+y, left) and the trunk's heading at the end against its start
    lateral_distance_m: float | None = None
    lateral_speed_mps: float | None = None  # lateral_distance_m over the time survived
    heading_drift_deg: float | None = None

    @property
    def simulated_s(self) -> float:
        """[s] the time actually simulated: up to the fall, else the whole duration asked for."""
        return self.fall_time_s if self.fell else self.duration_s

    def to_dict(self) -> dict:
        out = {}
        for key, value in self.__dict__.items():
            if value is None and key in SPATIAL_ONLY:
                continue
            out[key] = value
            if key == "duration_s":
                out["simulated_s"] = self.simulated_s
        return out


SPATIAL_ONLY = ("lateral_distance_m", "lateral_speed_mps", "heading_drift_deg")


class MetricsAccumulator:
    """Accumulates every simulation's metrics on arrays, one update per control step."""

    def __init__(self, program: Program, biped: Biped, n: int, dt: float, k: int, layout: Layout) -> None:
        self.program, self.biped, self.n, self.dt, self.k, self.layout = program, biped, n, dt, k, layout
        n_seg = len(program.seg_end)
        self.rules, self.bounds = fall_rules(biped, layout)
        self.fall_hip = fall_hip_height(biped)
        self.fall_time = np.full(n, np.nan)
        self.fall_reason: list[str | None] = [None] * n
        self.fall_info: list[dict | None] = [None] * n
        self.flight = np.zeros((n, n_seg), int)  # control steps with both feet off, per segment
        self.samples = np.zeros((n, n_seg), int)  # control steps per segment
        self.strikes = np.zeros(n, int)
        self.abs_velocity = np.zeros((n, len(biped.channel_set.legs)))  # [rad] integral of |qdot| / dt
        self.stopped_at = np.full(n, -1)  # control step at which a simulation stopped; -1: running
        self.stopped_com = np.full(n, np.nan)  # [m] centre of mass x when it stopped
        self.stopped_velocity = np.zeros(n)  # abs_velocity summed over joints when it stopped
        self.timeline: list[list[dict]] = [[] for _ in range(n)]
        self.segment_log: list[list[dict]] = [[] for _ in range(n)]
        self.min_air_steps = STRIKE_MIN_AIRTIME / dt - 1e-6
        self._ring = np.zeros((EFFORT_RING, *self.abs_velocity.shape))
        self._slots = list(self._ring)
        self._slot = 0

    def _com_x(self, obs: np.ndarray) -> np.ndarray:
        return obs[:, self.layout.sensor + self.biped.com]

    def _heading(self, obs: np.ndarray) -> np.ndarray | None:
        """(n,) [rad] the trunk's heading on a 3D body, else None."""
        channels = self.biped.channel_set
        return self.biped.angles(obs)[:, channels.index("heading")].copy() if channels.spatial else None

    def begin(self, obs: np.ndarray, feet: np.ndarray) -> None:
        """Start from the state in ``obs`` with contacts ``feet`` (n, 2)."""
        self.com_x0 = self._com_x(obs).copy()
        self.com_y0 = obs[:, self.layout.sensor + self.biped.com + 1].copy()
        self.heading0 = self._heading(obs)
        self.prev_feet = feet.copy()
        # step at which each foot last left the ground; a foot that starts in the air (a model whose feet
        # start above the floor) never left it in a step, so its first landing is no strike
        self.lift_step = np.where(feet, 0, np.iinfo(np.int64).max // 2).astype(int)
        self.air_start = np.zeros(self.n, int)  # step at which both feet last left the ground
        self.seg_start = np.zeros(self.n, int)  # step at which the current segment started
        self.segment = np.zeros(self.n, int)
        first = int(self.program.seg_first[0])
        for i in range(self.n):
            self._enter(i, 0.0, first, float(self.com_x0[i]))

    def _enter(self, sim: int, now: float, phase: int, com_x: float) -> None:
        info = self.program.phases[phase]
        self.timeline[sim].append({"t": round(now, 6), "machine": info.machine, "state": info.state,
                                   "stance": info.stance, "segment": info.segment})
        log = self.segment_log[sim]
        if not log or log[-1]["index"] != info.segment:
            if log:
                log[-1]["t_end"], log[-1]["com_x_end"] = now, com_x
            log.append({"index": info.segment, "t_start": now, "com_x_start": com_x})

    def transitions(self, step: int, now: float, sims: np.ndarray, phases: np.ndarray,
                    obs: np.ndarray) -> None:
        """Log the phases ``sims`` entered at this step; split step counts where a segment changed."""
        com_x = self._com_x(obs)
        for i in sims:
            i = int(i)
            segment = int(self.program.segment[phases[i]])
            if segment != self.segment[i]:
                self._close_segment(i, step)
                self.segment[i] = segment
            self._enter(i, now, int(phases[i]), float(com_x[i]))

    def _close_segment(self, i: int, step: int) -> None:
        """Credit sim i's current segment with its steps (and flight) up to, not including, ``step``."""
        s = self.segment[i]
        self.samples[i, s] += step - self.seg_start[i]
        self.seg_start[i] = step
        if not self.prev_feet[i].any():
            self.flight[i, s] += step - self.air_start[i]
            self.air_start[i] = step

    @property
    def n_screens(self) -> int:
        """Rows of the linear screen (``attach_screens``): the fall rules, then one per foot."""
        return self.rules.shape[1] + 2

    def attach_screens(self, screens: np.ndarray, bounds: np.ndarray) -> None:
        """Fill (n, n_screens, width) rows and (n, n_screens) bounds: while screens @ x <= bounds
        everywhere, no simulation has fallen and no foot has changed contact since the last call to
        ``contacts``. The step loop evaluates them with the torques, in one matrix product.
        """
        self.screens, self.screen_bounds = screens, bounds
        k = self.rules.shape[1]
        screens[:, :k] = self.rules.T
        bounds[:, :k] = self.bounds
        self._contact_screens(np.arange(self.n))

    def _contact_screens(self, sims: np.ndarray) -> None:
        # A foot off the ground stays off while its contact count is <= 0; one on it stays on while
        # -count <= -(smallest double), that is count > 0.
        k = self.rules.shape[1]
        on = self.prev_feet[sims]
        for foot, column in enumerate(self.biped.foot_contact):
            self.screens[sims, k + foot, self.layout.sensor + column] = np.where(on[:, foot], -1.0, 1.0)
            self.screen_bounds[sims, k + foot] = np.where(on[:, foot], -_TINY, 0.0)

    def landings(self, feet: np.ndarray) -> np.ndarray:
        """(n, 2) bool: feet on the ground now that were off it at the previous control step."""
        return feet & ~self.prev_feet

    def track_effort(self, obs: np.ndarray) -> None:
        """Remember the observation rows the effort integral reads each step (``effort``)."""
        legs = list(self.biped.channel_set.legs)
        self._leg_speed = live_columns(obs, np.sort(self.biped.channel_dof[legs]) + self.layout.qvel)

    def effort(self) -> None:
        """Add this control step's |joint velocity| to the effort integral.

        One array operation per step: |v| goes into a ring of EFFORT_RING slots, summed when it is full.
        """
        np.abs(self._leg_speed(), self._slots[self._slot])
        self._slot += 1
        if self._slot == EFFORT_RING:
            self._flush()

    def _flush(self) -> None:
        self.abs_velocity += self._ring[:self._slot].sum(axis=0)
        self._slot = 0

    def contacts(self, step: int, feet: np.ndarray, active: np.ndarray) -> None:
        """Some foot changed contact at ``step``: count strikes and flight, then remember ``feet``."""
        changed = feet != self.prev_feet
        landed = changed & feet
        strike = landed & (step - self.lift_step >= self.min_air_steps)
        self.strikes += strike.sum(axis=1) * active
        self.lift_step[changed & ~feet] = step
        was_air, now_air = ~self.prev_feet.any(axis=1), ~feet.any(axis=1)
        self.air_start[now_air & ~was_air] = step
        ended = np.flatnonzero(was_air & ~now_air)
        self.flight[ended, self.segment[ended]] += step - self.air_start[ended]
        self.prev_feet[...] = feet
        self._contact_screens(np.flatnonzero(changed.any(axis=1)))

    def falls(self, now: float, obs: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """The exact fall rules (falls.fall_of) on the simulations the linear screen (fall_rules) flagged.

        Returns the simulations among ``rows`` that fell, and records the time and reason of each.
        """
        fell = []
        for i in rows:
            found = fall_of(self.biped, self.layout, obs[i], self.fall_hip)
            if found is not None:
                self.fall_time[i], (self.fall_reason[i], self.fall_info[i]) = now, found
                fell.append(i)
        return np.array(fell, np.intp)

    def diverged(self, now: float, sims, messages) -> None:
        for i, message in zip(sims, messages, strict=True):
            self.fall_time[int(i)] = now
            self.fall_reason[int(i)] = f"diverged: {message.strip() or 'MuJoCo error'}"
            self.fall_info[int(i)] = diverged_details()

    def stop(self, step: int, sims: np.ndarray, obs: np.ndarray) -> None:
        """Simulations ``sims`` stop after control step ``step``: freeze their figures."""
        self.screen_bounds[sims] = np.inf  # a stopped simulation is frozen: nothing more to screen
        for i in sims:
            self._close_segment(int(i), step + 1)
        self.stopped_at[sims] = step
        self.stopped_com[sims] = self._com_x(obs)[sims]
        # the ring is summed for these rows only, so that the others' sums are grouped as in a run alone
        buffered = self._ring[:self._slot, sims].sum(axis=0)
        self.stopped_velocity[sims] = (self.abs_velocity[sims] + buffered).sum(axis=1)

    def finish(self, end_time: float, steps_done: int, obs: np.ndarray, wall: float) -> list[SimResult]:
        """Results after ``steps_done`` control steps; ``obs`` holds the final state."""
        self._flush()
        com_x = self._com_x(obs).copy()
        stopped = self.stopped_at >= 0
        com_x = np.where(stopped & ~np.isfinite(com_x), self.stopped_com, com_x)
        velocity = np.where(stopped, self.stopped_velocity, self.abs_velocity.sum(axis=1)) * self.dt
        heading = self._heading(obs)
        com_y = obs[:, self.layout.sensor + self.biped.com + 1]
        lateral = com_y - self.com_y0 if heading is not None else None
        results = []
        for i in range(self.n):
            if not stopped[i]:
                self._close_segment(i, steps_done)
            control_steps = self.stopped_at[i] + 1 if stopped[i] else steps_done
            fell = not np.isnan(self.fall_time[i])
            elapsed = float(self.fall_time[i]) if fell else end_time
            distance = float(com_x[i] - self.com_x0[i])
            log = self.segment_log[i]
            log[-1]["t_end"], log[-1]["com_x_end"] = elapsed, float(com_x[i])
            segments = _segment_figures(log, self.samples[i], self.flight[i], self.program.seg_labels)
            total = max(self.samples[i].sum(), 1)
            results.append(SimResult(
                duration_s=end_time,
                fell=fell,
                fall_time_s=elapsed if fell else None,
                fall_reason=self.fall_reason[i],
                distance_m=distance,
                mean_speed_mps=distance / max(elapsed, 1e-9),
                flight_fraction=float(self.flight[i].sum() / total),
                steps=int(self.strikes[i]),
                sum_abs_joint_velocity=float(velocity[i]),
                physics_steps=int(control_steps * self.k),
                timeline=self.timeline[i],
                segments=segments,
                fall=at_fall(self.fall_info[i], elapsed, self.timeline[i]) if fell else None,
                lateral_distance_m=None if lateral is None else float(lateral[i]),
                lateral_speed_mps=None if lateral is None else float(lateral[i]) / max(elapsed, 1e-9),
                heading_drift_deg=None if heading is None else
                float(np.degrees(heading[i] - self.heading0[i])),
            ))
        return results


def _segment_figures(log: list[dict], samples: np.ndarray, flight: np.ndarray, labels) -> list[dict]:
    """One simulation's figures per segment it ran (metrics.json's ``segments``) from its segment log and
    its control steps (``samples``) and flight steps per segment."""
    segments = []
    for entry in log:
        s = entry["index"]
        span = max(entry["t_end"] - entry["t_start"], 1e-9)
        seg_dist = entry["com_x_end"] - entry["com_x_start"]
        segments.append({
            "machine": labels[s], "t_start": round(entry["t_start"], 6),
            "t_end": round(entry["t_end"], 6), "distance_m": seg_dist,
            "mean_speed_mps": seg_dist / span,
            "flight_fraction": float(flight[s] / max(samples[s], 1))})
    return segments
