"""Balls thrown at the biped's torso (the scenario's ``balls``): parked out of sight, then thrown."""

from __future__ import annotations

from typing import TYPE_CHECKING

from fsmtool.perturb.base import EPS, Effect, EventLog
from fsmtool.spec.scenario import Ball, BallSide, Scenario

if TYPE_CHECKING:  # numpy only inside the effects: loading a scenario imports none
    import numpy as np

KEY = "balls"
EVENT = "ball"
THROW_DISTANCE = 1.5  # [m] a ball starts this far from where it meets the torso
# [m] balls wait on the ground here (3 m apart), out of the camera's sight, until thrown; the schema keeps
# terrain changes at x >= -40 m, so the ground is level at z = 0 there
PARK_X = -45.0
PARK_SPACING = 3.0  # [m]
# Balls touch the biped (contype 2, conaffinity 1) and the ground (contype 1, conaffinity 2): 3 & 3.
BALL_CONTYPE = BALL_CONAFFINITY = 3


def parse(data: dict) -> dict:
    """The Scenario fields of schema-valid data: its balls, defaults from the Ball class."""
    balls = []
    for raw in data.get(KEY) or []:
        given = {k: float(raw[k]) for k in ("mass", "speed", "height", "radius") if k in raw}
        balls.append(Ball(at=float(raw["at"]), side=BallSide(raw.get("from", Ball.side.value)), **given))
    return {"balls": tuple(balls)}


def words(event: dict, short: bool = False) -> str:
    """A ball event as the summary (``short``) or the report says it."""
    if short:
        mass = event.get("mass_kg")
        return f"ball {mass} kg" if isinstance(mass, int | float) and not isinstance(mass, bool) else "ball -"
    return (f"ball {event['mass_kg']} kg at {event['speed_mps']} m/s from the {event['from']}, "
            f"{event['height_m']} m high")


def effect(scenario: Scenario, log: EventLog) -> Effect | None:
    """The effect of the scenario's balls on a run, or None when it has none."""
    return Throws(scenario.balls, log) if scenario.balls else None


class Throws(Effect):
    """Each ball placed and given the velocity that meets the torso at the ball's time."""

    edits_model = True

    def __init__(self, balls: tuple[Ball, ...], log: EventLog) -> None:
        self.balls, self.log = balls, log
        self.times = sorted((b.at - THROW_DISTANCE / b.speed, i) for i, b in enumerate(balls))

    def edit(self, spec, arena) -> None:
        import mujoco

        for i, ball in enumerate(self.balls):
            park = [PARK_X - PARK_SPACING * i, 0.0, ball.radius]
            body = spec.worldbody.add_body(name=f"ball_{i}", pos=park)
            body.add_freejoint(name=f"ball_{i}")
            body.add_geom(name=f"ball_{i}", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[ball.radius, 0, 0],
                          mass=ball.mass, contype=BALL_CONTYPE, conaffinity=BALL_CONAFFINITY,
                          rgba=[0.85, 0.2, 0.15, 1])

    def start(self, sims, arena, seed: int) -> None:
        self.qpos, self.qvel, self.arena = sims.bind("qpos"), sims.bind("qvel"), arena
        self._next = 0

    def apply(self, sims, now: float, active: np.ndarray) -> None:
        while self._next < len(self.times) and self.times[self._next][0] <= now + EPS:
            self._throw(self.times[self._next][1], active)
            self._next += 1

    def next_due(self) -> float | None:
        return self.times[self._next][0] if self._next < len(self.times) else None

    def _throw(self, index: int, active: np.ndarray) -> None:
        import numpy as np
        ball, arena = self.balls[index], self.arena
        joint = arena.model.joint(f"ball_{index}")
        qa, da = int(joint.qposadr[0]), int(joint.dofadr[0])
        flight = THROW_DISTANCE / ball.speed  # [s]
        direction = -1.0 if ball.side is BallSide.FRONT else 1.0  # a ball from the front flies to -x
        root_x, root_vx = arena.biped.root_x, arena.biped.root_x_dof
        gravity = -float(arena.model.opt.gravity[2])  # [m/s^2]
        for sim in np.flatnonzero(active):
            meet_x = self.qpos[sim, root_x] + self.qvel[sim, root_vx] * flight
            z = arena.ground_height(meet_x) + ball.height
            self.qpos[sim, qa:qa + 7] = [meet_x - direction * THROW_DISTANCE, 0.0, z, 1, 0, 0, 0]
            # thrown slightly upwards so that gravity brings it back to `height` at the meeting point
            self.qvel[sim, da:da + 6] = [direction * ball.speed, 0.0, gravity * flight / 2, 0, 0, 0]
        self.log.record(active, {"kind": EVENT, "index": index + 1, "t": round(ball.at, 6),
                                 "mass_kg": ball.mass, "speed_mps": ball.speed, "height_m": ball.height,
                                 "from": ball.side.value})
