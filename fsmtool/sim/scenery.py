"""The model a scenario runs on: the biped's MjSpec with terrain boxes and parked balls, compiled.

The ground profile's straight pieces become boxes in the world body that take the floor's contact
settings; balls wait out of the camera's sight until thrown. Built once per World (fsmtool/sim/world.py,
which applies the pushes and throws while the run steps).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fsmtool.spec.scenario import Scenario, TerrainKind

START_X = -200.0  # [m] where the ground begins, well behind the biped and the parked balls
RUN_OUT = 150.0  # [m] how far the last terrain piece reaches beyond the last feature
THICKNESS = 2.0  # [m] of every terrain box: deeper than any step
# [m] balls wait on the ground here (3 m apart), out of the camera's sight, until thrown; the schema keeps
# terrain changes at x >= -40 m, so the ground is level at z = 0 there
PARK_X = -45.0
# Balls touch the biped (contype 2, conaffinity 1) and the ground (contype 1, conaffinity 2): 3 & 3.
BALL_CONTYPE = BALL_CONAFFINITY = 3


@dataclass(frozen=True)
class Piece:
    """One straight piece of the ground profile, from (x0, z0) to (x1, z1)."""

    x0: float
    z0: float
    x1: float
    z1: float

    @property
    def angle(self) -> float:
        return math.atan2(self.z1 - self.z0, self.x1 - self.x0)


def ground_profile(scenario: Scenario) -> list[Piece]:
    """The ground as straight pieces: level at z = 0 until the first feature, then each feature's change."""
    pieces, x, z, slope = [], START_X, 0.0, 0.0
    for feature in scenario.terrain:
        end_z = z + (feature.x - x) * math.tan(slope)
        if feature.x > x:
            pieces.append(Piece(x, z, feature.x, end_z))
        x, z = feature.x, end_z
        if feature.kind is TerrainKind.STEP:
            z += feature.height
        else:
            slope = feature.angle
    end = max(x, 0.0) + RUN_OUT
    pieces.append(Piece(x, z, end, z + (end - x) * math.tan(slope)))
    return pieces


def ground_height(pieces: list[Piece], x: float) -> float:
    """[m] the ground's height at ``x`` (the higher side at a step)."""
    for piece in pieces:
        if piece.x0 <= x <= piece.x1:
            return piece.z0 + (x - piece.x0) * math.tan(piece.angle)
    return pieces[0].z0 if x < pieces[0].x0 else pieces[-1].z1


def _floor(spec):
    """The model's ground: the first plane of the world body, or None."""
    import mujoco

    planes = [g for g in spec.worldbody.geoms if g.type == mujoco.mjtGeom.mjGEOM_PLANE]
    return planes[0] if planes else None


def build_model(scenario: Scenario, body):
    """The compiled MjModel: the biped (a fsmtool.body.Body), its ground (floor or terrain boxes) and one
    free body per ball. Terrain takes the floor's contact settings, so it touches what the floor touches."""
    import mujoco

    spec = body.spec()
    world = spec.worldbody
    if scenario.terrain:
        floor = _floor(spec)
        material = floor.material if floor is not None else ""
        contype, conaffinity = (floor.contype, floor.conaffinity) if floor is not None else (1, 2)
        if floor is not None:
            spec.delete(floor)
        # in the world body, so that the contact sensors (body2="world") count the terrain as ground
        for i, piece in enumerate(ground_profile(scenario)):
            a = piece.angle
            length = math.hypot(piece.x1 - piece.x0, piece.z1 - piece.z0)
            normal = np.array([-math.sin(a), 0.0, math.cos(a)])
            mid = np.array([(piece.x0 + piece.x1) / 2, 0.0, (piece.z0 + piece.z1) / 2])
            world.add_geom(name=f"terrain_{i}", type=mujoco.mjtGeom.mjGEOM_BOX,
                           size=[length / 2, 2.0, THICKNESS / 2], pos=mid - normal * THICKNESS / 2,
                           quat=[math.cos(-a / 2), 0.0, math.sin(-a / 2), 0.0],
                           contype=contype, conaffinity=conaffinity, material=material, rgba=[1, 1, 1, 1])
    for i, ball in enumerate(scenario.balls):
        ball_body = world.add_body(name=f"ball_{i}", pos=[PARK_X - 3 * i, 0.0, ball.radius])
        ball_body.add_freejoint(name=f"ball_{i}")
        ball_body.add_geom(name=f"ball_{i}", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[ball.radius, 0, 0],
                      mass=ball.mass, contype=BALL_CONTYPE, conaffinity=BALL_CONAFFINITY,
                      rgba=[0.85, 0.2, 0.15, 1])
    if scenario.friction is not None:
        # MuJoCo takes the larger friction of two touching geoms: set every geom's
        for geom in spec.geoms:
            geom.friction = [scenario.friction, *list(geom.friction)[1:]]
    return body.compile(spec)
