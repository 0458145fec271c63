"""Observers a run's world calls as time advances: frames kept for a video, progress reported."""

from __future__ import annotations

import math

import numpy as np

from fsmtool.perturb.base import EPS

AFTER_FALL = 1.0  # [s] of motion the video keeps after a fall, motors off (Film.play_after_fall)
PROGRESS_EVERY = 0.05  # [s] of simulated time between two progress reports


class Film:
    """The qpos of simulation 0 at ``frame_rate`` [1/s], for rendering, and its second after a fall."""

    def __init__(self, frame_rate: float) -> None:
        self.frame_rate = frame_rate
        self.frames: list[np.ndarray] = []
        self.frame_times: list[float] = []
        self.after_fall: int | None = None  # index of the first frame played after the fall, if any

    def start(self, sims, world) -> None:
        self.qpos, self.sims, self.model = sims.bind("qpos"), sims, world.model
        self.frames, self.frame_times, self.after_fall = [], [], None  # a world may run more than once
        self._next = 0.0

    def apply(self, now: float) -> None:
        if now >= self._next - EPS:
            self.frames.append(self.qpos[0].copy())
            self.frame_times.append(now)
            self._next += 1.0 / self.frame_rate

    def next_due(self) -> float:
        return self._next

    def play_after_fall(self, seconds: float = AFTER_FALL) -> int:
        """Frames of simulation 0 for ``seconds`` more after it fell, motors off and pushes over.

        The interpreter stops stepping a fallen simulation; this goes on from its state at the fall in an
        MjData of its own, at the frame rate, so the video shows where the fall leads. The run's metrics
        and time series end at the fall and are not touched. Returns the number of frames added (none
        after a diverged state); ``after_fall`` is the index of the first.
        """
        import mujoco

        data = self.sims.get_data(0)
        if not (np.isfinite(data.qpos).all() and np.isfinite(data.qvel).all()):
            return 0
        data.ctrl[:] = 0.0  # passive: the controller gave up at the fall
        data.xfrc_applied[:] = 0.0
        start, timestep = float(data.time), float(self.model.opt.timestep)
        self.after_fall = len(self.frames)
        at = max(self._next, start)  # [s] the next frame on the run's frame grid
        while at <= start + seconds + 1e-9:
            steps = max(0, math.ceil((at - float(data.time)) / timestep - 1e-6))
            if steps:
                mujoco.mj_step(self.model, data, steps)
            if not np.isfinite(data.qpos).all():
                break
            self.frames.append(data.qpos.copy())
            self.frame_times.append(at)
            at += 1.0 / self.frame_rate
        return len(self.frames) - self.after_fall


class Progress:
    """``report(now, total)`` [s] called every PROGRESS_EVERY of simulated time."""

    def __init__(self, report, total: float) -> None:
        self.report, self.total = report, total  # [s]

    def start(self, sims, world) -> None:
        self._next = 0.0

    def apply(self, now: float) -> None:
        if now >= self._next:
            self.report(now, self.total)
            self._next = now + PROGRESS_EVERY

    def next_due(self) -> float:
        return self._next
