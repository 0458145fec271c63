"""The world of a scenario in a run: pushes and throws applied, start noise, frames kept, what was survived.

The model it runs on (terrain and balls added to the biped MJCF) is built by fsmtool/sim/scenery.py.
"""

from __future__ import annotations

import math

import numpy as np

from fsmtool.errors import MachineError, ModelError
from fsmtool.sim.scenery import build_model, ground_height, ground_profile
from fsmtool.spec.scenario import BallSide, Scenario, heading

THROW_DISTANCE = 1.5  # [m] a ball starts this far from where it meets the torso
CHECK_AFTER = 2.0  # [s] a perturbation is survived when the biped is still up this long after it
AFTER_FALL = 1.0  # [s] of motion the video keeps after a fall, motors off (play_after_fall)


class World:
    """A scenario in a batch run: the model to simulate and the perturbations applied at each control step.

    The run loop calls ``start(sims, seed)`` once after reset and ``apply(sims, now, active)`` before every
    control step. Every simulation of the batch gets the same perturbations; ``events[i]`` lists those that
    simulation i received (while it was still up). With ``frame_rate``, the qpos of simulation 0 is kept at
    that rate for rendering; ``progress(now, total)`` is called as simulated time advances.
    """

    def __init__(self, scenario: Scenario, body, duration: float, *,
                 frame_rate: float | None = None, progress=None) -> None:
        self.scenario, self.duration = scenario, duration
        _check_fits(scenario, body)
        self.pieces = ground_profile(scenario)
        self.model = build_model(scenario, body)
        self.biped = body.bind(self.model)
        self.camera = body.camera
        self.frame_rate, self.progress = frame_rate, progress
        self._pushes = self._push_table()
        self._throws = sorted(((b.at - THROW_DISTANCE / b.speed, i) for i, b in enumerate(scenario.balls)))
        self.frames: list[np.ndarray] = []
        self.frame_times: list[float] = []
        self.after_fall: int | None = None  # index of the first frame played after the fall, if any

    def _push_table(self) -> list[tuple[float, float, int, float, int]]:
        """(start, end, body id, force, push index) of every push occurrence, by start."""
        table = []
        parts = self.biped.part_bodies  # a scenario names body parts, whatever the model calls them
        for index, push in enumerate(self.scenario.pushes):
            body = parts.get(push.body)
            if body is None:
                raise ModelError(f"push {index + 1}: body {push.body!r} is not a part of the biped; "
                                 "available: " + ", ".join(parts))
            for start, force in push.times(self.duration):
                table.append((start, start + push.duration, body, force, index))
        return sorted(table)

    def start(self, sims, seed: int) -> None:
        self.qpos, self.qvel = sims.bind("qpos"), sims.bind("qvel")
        self.xfrc = sims.bind("xfrc_applied")
        self.xfrc[:] = 0.0
        self.events: list[list[dict]] = [[] for _ in range(self.qpos.shape[0])]
        self._next_push, self._on, self._next_throw = 0, [], 0
        self._next_frame = 0.0
        self._next_progress = 0.0
        self.frames, self.frame_times = [], []  # a World may run more than once
        self.after_fall, self._sims = None, sims
        if self.scenario.start_noise > 0:
            self._perturb_start(sims, seed)

    def _perturb_start(self, sims, seed: int) -> None:
        """Random offsets of the torso pitch and leg joints, one draw per simulation, from ``seed``."""
        rng = np.random.default_rng(seed)
        biped, sensordata = self.biped, sims.bind("sensordata")
        sims.forward()
        rest = biped.ankle_z(sensordata).min(axis=1)  # [m] the lower ankle's height in the rest pose
        joints = biped.channel_qpos
        self.qpos[:, joints] += rng.normal(0.0, self.scenario.start_noise, (self.qpos.shape[0], len(joints)))
        sims.forward()
        # Stand the perturbed pose on the ground: the lower ankle back at its rest height, so that no
        # foot starts sunk into the floor (a violent first contact) or hanging in the air.
        self.qpos[:, biped.root_z] -= biped.ankle_z(sensordata).min(axis=1) - rest
        sims.forward()  # sensors and contacts of the seated pose, before the first control step

    def apply(self, sims, now: float, active: np.ndarray) -> None:
        eps = 1e-9
        changed = False
        if self._on and any(end <= now + eps for _, end, *_ in self._on):
            self._on = [p for p in self._on if p[1] > now + eps]
            changed = True
        while self._next_push < len(self._pushes) and self._pushes[self._next_push][0] <= now + eps:
            push = self._pushes[self._next_push]
            self._on.append(push)
            self._next_push += 1
            changed = True
            spec = self.scenario.pushes[push[4]]
            event = {"kind": "push", "index": push[4] + 1, "t": round(push[0], 6), "force_n": push[3],
                     "duration_s": round(push[1] - push[0], 6), "body": spec.body}
            if spec.angle != 0.0:  # forward pushes are recorded as they were before pushes had a side
                event["angle_deg"] = spec.angle
            self._record(active, event)
        if changed:
            self.xfrc[:] = 0.0
            for _, _, body, force, index in self._on:  # (F cos a, F sin a, 0)
                along_x, along_y = heading(self.scenario.pushes[index].angle)
                self.xfrc[:, body, 0] += force * along_x
                if along_y:
                    self.xfrc[:, body, 1] += force * along_y
        while self._next_throw < len(self._throws) and self._throws[self._next_throw][0] <= now + eps:
            self._throw(self._throws[self._next_throw][1], active)
            self._next_throw += 1
        if self.frame_rate and now >= self._next_frame - eps:
            self.frames.append(self.qpos[0].copy())
            self.frame_times.append(now)
            self._next_frame += 1.0 / self.frame_rate
        if self.progress is not None and now >= self._next_progress:
            self.progress(now, self.duration)
            self._next_progress = now + 0.05

    def next_due(self) -> float | None:
        """[s] the earliest time at which ``apply`` has something to do (a push starts or ends, a ball is
        thrown, a frame or a progress report is due); None: nothing more. A caller stepping many control
        steps at once (the native step) calls ``apply`` again at that time at the latest."""
        times = [end for _, end, *_ in self._on]
        if self._next_push < len(self._pushes):
            times.append(self._pushes[self._next_push][0])
        if self._next_throw < len(self._throws):
            times.append(self._throws[self._next_throw][0])
        if self.frame_rate:
            times.append(self._next_frame)
        if self.progress is not None:
            times.append(self._next_progress)
        return min(times) if times else None

    def play_after_fall(self, seconds: float = AFTER_FALL) -> int:
        """Frames of simulation 0 for ``seconds`` more after it fell, motors off and pushes over.

        The interpreter stops stepping a fallen simulation; this goes on from its state at the fall in an
        MjData of its own, at the frame rate, so the video shows where the fall leads. The run's metrics
        and time series end at the fall and are not touched. Returns the number of frames added (none
        after a diverged state); ``after_fall`` is the index of the first.
        """
        import mujoco

        data = self._sims.get_data(0)
        if not (self.frame_rate and np.isfinite(data.qpos).all() and np.isfinite(data.qvel).all()):
            return 0
        data.ctrl[:] = 0.0  # passive: the controller gave up at the fall
        data.xfrc_applied[:] = 0.0
        start, timestep = float(data.time), float(self.model.opt.timestep)
        self.after_fall = len(self.frames)
        at = max(self._next_frame, start)  # [s] the next frame on the run's frame grid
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

    def pushes_at(self, now: float) -> list[tuple[int, float, float]]:
        """(body id, force [N], angle [deg]) of every push acting at time ``now``: the video draws them."""
        return [(body, force, self.scenario.pushes[index].angle)
                for start, end, body, force, index in self._pushes if start <= now + 1e-9 < end]

    def _throw(self, index: int, active: np.ndarray) -> None:
        """Place ball ``index`` and give it the velocity that meets the torso at the ball's time."""
        ball = self.scenario.balls[index]
        joint = self.model.joint(f"ball_{index}")
        qa, da = int(joint.qposadr[0]), int(joint.dofadr[0])
        flight = THROW_DISTANCE / ball.speed  # [s]
        direction = -1.0 if ball.side is BallSide.FRONT else 1.0  # a ball from the front flies to -x
        root_x, root_vx = self.biped.root_x, self.biped.root_x_dof
        for sim in np.flatnonzero(active):
            meet_x = self.qpos[sim, root_x] + self.qvel[sim, root_vx] * flight
            z = ground_height(self.pieces, meet_x) + ball.height
            self.qpos[sim, qa:qa + 7] = [meet_x - direction * THROW_DISTANCE, 0.0, z, 1, 0, 0, 0]
            # thrown slightly upwards so that gravity brings it back to `height` at the meeting point
            gravity = -float(self.model.opt.gravity[2])  # [m/s^2]
            self.qvel[sim, da:da + 6] = [direction * ball.speed, 0.0, gravity * flight / 2, 0, 0, 0]
        self._record(active, {"kind": "ball", "index": index + 1, "t": round(ball.at, 6),
                              "mass_kg": ball.mass, "speed_mps": ball.speed, "height_m": ball.height,
                              "from": ball.side.value})

    def outcomes(self, sim: int, fall_time: float | None, end_time: float) -> list[dict]:
        """Simulation ``sim``'s perturbations, each with whether it was still up 2 s later."""
        return survived(self.events[sim], fall_time, end_time)

    def _record(self, active: np.ndarray, event: dict) -> None:
        for sim in np.flatnonzero(active):
            self.events[sim].append(dict(event))


def _check_fits(scenario: Scenario, body) -> None:
    """MachineError with located findings when the scenario asks what the body cannot do (a planar
    model pushed sideways)."""
    if not any(push.lateral for push in scenario.pushes):
        return  # only a sideways push depends on the model
    from fsmtool.check.scenario import check_scenario_fits

    findings = check_scenario_fits(scenario, body.label, not body.binding.spatial)
    if findings:
        raise MachineError(findings)


def survived(events: list[dict], fall_time: float | None, end_time: float) -> list[dict]:
    """Each event with ``up_2s_later``: True, False, or None when the run ended before it could tell."""
    out = []
    for event in events:
        check = event["t"] + CHECK_AFTER
        if fall_time is not None and fall_time <= check:
            up = False
        elif check <= end_time + 1e-9:
            up = True
        else:
            up = None
        out.append({**event, "up_2s_later": up})
    return out
