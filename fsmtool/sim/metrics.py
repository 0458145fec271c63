"""What a run measured, per simulation: falls, distance, speed, flight, steps, effort, timeline."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fsmtool.sim.biped import NONFOOT_CONTACT_SENSORS, Biped
from fsmtool.sim.program import Program

# A fall: the hips closer than this to the lower ankle, the torso pitched past this, or any body but a
# foot on the ground. Standing, the hips are 0.90 m above the ankles; a deep crouch keeps them > 0.6 m.
FALL_HIP_HEIGHT = 0.45  # [m] hip above the lower ankle
FALL_TORSO_PITCH = 1.0  # [rad] |torso pitch| (57 degrees)
# A foot strike counts when a foot lands after this long in the air: heel-toe chatter is not a step.
STRIKE_MIN_AIRTIME = 0.05  # [s]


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

    def to_dict(self) -> dict:
        return dict(self.__dict__)


class MetricsAccumulator:
    """Accumulates every simulation's metrics on arrays, one update per control step."""

    def __init__(self, program: Program, biped: Biped, n: int, dt: float, k: int) -> None:
        self.program, self.biped, self.n, self.dt, self.k = program, biped, n, dt, k
        n_seg = len(program.seg_end)
        self.fall_time = np.full(n, np.nan)
        self.fall_reason: list[str | None] = [None] * n
        self.flight = np.zeros((n, n_seg))
        self.samples = np.zeros((n, n_seg))
        self.strikes = np.zeros(n, int)
        self.airtime = np.zeros((n, 2))  # [s] each foot's time off the ground so far
        self.abs_velocity = np.zeros(n)
        self.control_steps = np.zeros(n, int)
        self.timeline: list[list[dict]] = [[] for _ in range(n)]
        self.segment_log: list[list[dict]] = [[] for _ in range(n)]

    def begin(self, qpos: np.ndarray, sensordata: np.ndarray) -> None:
        self.com_x0 = self.biped.com_position(sensordata)[:, 0].copy()
        self.prev_feet = self.biped.feet_on_ground(sensordata).copy()
        self._last_com_x = self.com_x0.copy()
        first = int(self.program.seg_first[0])
        for i in range(self.n):
            self._enter(i, 0.0, first, self.com_x0[i])

    def _enter(self, sim: int, now: float, phase: int, com_x: float) -> None:
        info = self.program.phases[phase]
        self.timeline[sim].append({"t": round(now, 6), "machine": info.machine, "state": info.state,
                                   "stance": info.stance, "segment": info.segment})
        log = self.segment_log[sim]
        if not log or log[-1]["index"] != info.segment:
            if log:
                log[-1]["t_end"], log[-1]["com_x_end"] = now, com_x
            log.append({"index": info.segment, "t_start": now, "com_x_start": com_x})

    def transitions(self, now: float, sims: np.ndarray, phases: np.ndarray) -> None:
        for i in sims:
            self._enter(int(i), now, int(phases[i]), float(self._last_com_x[i]))

    def update(self, now, qpos, qvel, sensordata, feet, phase, active) -> np.ndarray:
        """Count this control step; returns the (n,) mask of simulations that fell at it."""
        biped = self.biped
        self._last_com_x = biped.com_position(sensordata)[:, 0]
        seg = self.program.segment[phase]
        rows = np.arange(self.n)
        alive = active.astype(float)
        self.samples[rows, seg] += alive
        self.flight[rows, seg] += alive * (~feet.any(axis=1))
        landed = feet & ~self.prev_feet & (self.airtime >= STRIKE_MIN_AIRTIME)
        self.strikes += landed.sum(axis=1) * active
        self.airtime = np.where(feet, 0.0, self.airtime + self.dt)
        self.prev_feet = feet.copy()
        self.abs_velocity += alive * np.abs(qvel[:, biped.channel_dof[1:]]).sum(axis=1) * self.dt
        self.control_steps += active
        hip_height = qpos[:, biped.root_z] + biped.hip_height - biped.ankle_z(sensordata).min(axis=1)
        pitch = qpos[:, biped.channel_qpos[0]]
        nonfoot = sensordata[:, biped.nonfoot_contact] > 0
        finite = np.isfinite(qpos).all(axis=1) & np.isfinite(qvel).all(axis=1)
        fell = active & (~finite | (hip_height < FALL_HIP_HEIGHT) | (np.abs(pitch) > FALL_TORSO_PITCH)
                         | nonfoot.any(axis=1))
        for i in np.flatnonzero(fell):
            if not finite[i]:
                reason = "diverged: non-finite state"
            elif nonfoot[i].any():
                body = NONFOOT_CONTACT_SENSORS[int(np.argmax(nonfoot[i]))].removeprefix("contact_")
                reason = f"{body} touched the ground"
            elif hip_height[i] < FALL_HIP_HEIGHT:
                reason = f"hips {hip_height[i]:.2f} m above the lower ankle (< {FALL_HIP_HEIGHT} m)"
            else:
                reason = f"torso pitched {pitch[i]:.2f} rad (|pitch| > {FALL_TORSO_PITCH} rad)"
            self.fall_time[i], self.fall_reason[i] = now, reason
        return fell

    def diverged(self, now: float, sims, messages) -> None:
        for i, message in zip(sims, messages, strict=True):
            self.fall_time[int(i)] = now
            self.fall_reason[int(i)] = f"diverged: {message.strip() or 'MuJoCo error'}"

    def finish(self, end_time: float, qpos, sensordata, wall: float) -> list[SimResult]:
        com_x = self.biped.com_position(sensordata)[:, 0]
        com_x = np.where(np.isfinite(com_x), com_x, self._last_com_x)
        results = []
        for i in range(self.n):
            fell = not np.isnan(self.fall_time[i])
            elapsed = float(self.fall_time[i]) if fell else end_time
            distance = float(com_x[i] - self.com_x0[i])
            log = self.segment_log[i]
            log[-1]["t_end"], log[-1]["com_x_end"] = elapsed, float(com_x[i])
            segments = []
            for entry in log:
                s = entry["index"]
                span = max(entry["t_end"] - entry["t_start"], 1e-9)
                seg_dist = entry["com_x_end"] - entry["com_x_start"]
                samples = max(self.samples[i, s], 1.0)
                segments.append({
                    "machine": self.program.seg_labels[s], "t_start": round(entry["t_start"], 6),
                    "t_end": round(entry["t_end"], 6), "distance_m": seg_dist,
                    "mean_speed_mps": seg_dist / span,
                    "flight_fraction": float(self.flight[i, s] / samples)})
            total = max(self.samples[i].sum(), 1.0)
            results.append(SimResult(
                duration_s=end_time,
                fell=fell,
                fall_time_s=elapsed if fell else None,
                fall_reason=self.fall_reason[i],
                distance_m=distance,
                mean_speed_mps=distance / max(elapsed, 1e-9),
                flight_fraction=float(self.flight[i].sum() / total),
                steps=int(self.strikes[i]),
                sum_abs_joint_velocity=float(self.abs_velocity[i]),
                physics_steps=int(self.control_steps[i] * self.k),
                timeline=self.timeline[i],
                segments=segments,
            ))
        return results
