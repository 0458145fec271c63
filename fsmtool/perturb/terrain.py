"""Terrain: steps and slopes along x (the scenario's ``terrain``), built as boxes in place of the floor."""

from __future__ import annotations

import math
from dataclasses import dataclass

from fsmtool.findings import Finding, error, locate
from fsmtool.perturb.base import Effect
from fsmtool.spec.scenario import Scenario, Terrain, TerrainKind

KEY = "terrain"
EVENT = None  # terrain is there from the start: no events
START_X = -200.0  # [m] where the ground begins, well behind the biped and the parked balls
RUN_OUT = 150.0  # [m] how far the last terrain piece reaches beyond the last feature
THICKNESS = 2.0  # [m] of every terrain box: deeper than any step
HALF_WIDTH = 2.0  # [m] of every terrain box across (y)
# Each terrain kind's own key, and the other kind's key it must not carry.
TERRAIN_KEYS = {"step": ("height", "degrees"), "slope": ("degrees", "height")}


@dataclass(frozen=True)
class Piece:
    """One straight piece of the ground profile, from (x0, z0) to (x1, z1) [m]."""

    x0: float
    z0: float
    x1: float
    z1: float

    @property
    def angle(self) -> float:
        return math.atan2(self.z1 - self.z0, self.x1 - self.x0)


def semantics(data: dict, source) -> list[Finding]:
    """Each change's own key (a step's height, a slope's degrees), and changes in increasing x."""
    findings = []
    changes = data.get(KEY) or []
    for i, raw in enumerate(changes):
        own, other = TERRAIN_KEYS[raw["kind"]]
        if own not in raw:
            findings.append(error(f"terrain[{i}] ({raw['kind']}) needs '{own}'", "scenario.terrain",
                                  locate(source, f"/terrain/{i}")))
        if other in raw:
            findings.append(error(f"terrain[{i}] is a {raw['kind']}: '{other}' belongs to a "
                                  f"{'slope' if raw['kind'] == 'step' else 'step'}", "scenario.terrain",
                                  locate(source, f"/terrain/{i}/{other}", at_key=True)))
    for i in range(1, len(changes)):
        x, before = changes[i]["x"], changes[i - 1]["x"]
        if x <= before:
            findings.append(error(f"terrain[{i}] x = {x:g} m is not beyond terrain[{i - 1}] x = "
                                  f"{before:g} m; list terrain changes in increasing x",
                                  "scenario.terrain-order", locate(source, f"/terrain/{i}/x")))
    return findings


def parse(data: dict) -> dict:
    """The Scenario fields of schema-valid data: its terrain changes."""
    return {"terrain": tuple(Terrain(TerrainKind(t["kind"]), float(t["x"]),
                                     **{k: float(t[k]) for k in ("height", "degrees") if k in t})
                             for t in data.get(KEY) or [])}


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


def effect(scenario: Scenario, log) -> Effect | None:
    """The effect of the scenario's terrain on a run, or None when it has none."""
    return Ground(ground_profile(scenario)) if scenario.terrain else None


class Ground(Effect):
    """The ground profile's pieces as boxes in the world body, taking the floor's contact settings."""

    edits_model = True

    def __init__(self, pieces: list[Piece]) -> None:
        self.pieces = pieces

    def edit(self, spec, arena) -> None:
        import mujoco
        import numpy as np

        floor = arena.take_floor(spec)
        material = floor.material if floor is not None else ""
        contype, conaffinity = (floor.contype, floor.conaffinity) if floor is not None else (1, 2)
        # in the world body, so that the contact sensors (body2="world") count the terrain as ground
        for i, piece in enumerate(self.pieces):
            a = piece.angle
            length = math.hypot(piece.x1 - piece.x0, piece.z1 - piece.z0)
            normal = np.array([-math.sin(a), 0.0, math.cos(a)])
            mid = np.array([(piece.x0 + piece.x1) / 2, 0.0, (piece.z0 + piece.z1) / 2])
            spec.worldbody.add_geom(name=f"terrain_{i}", type=mujoco.mjtGeom.mjGEOM_BOX,
                                    size=[length / 2, HALF_WIDTH, THICKNESS / 2],
                                    pos=mid - normal * THICKNESS / 2,
                                    quat=[math.cos(-a / 2), 0.0, math.sin(-a / 2), 0.0],
                                    contype=contype, conaffinity=conaffinity, material=material,
                                    rgba=[1, 1, 1, 1])
