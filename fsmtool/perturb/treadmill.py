"""A treadmill: the biped walks on belts that move backwards, one speed or one per leg (split-belt).

Each leg has its own belt, a long box on a slide joint along x: the belts lie where the floor was (the
floor is lowered under them for whatever falls off) and each foot touches only its own belt (contact
bits), so a split belt needs no geometry across. The foot contact sensors are pointed at the belts. A
belt is heavy (BELT_MASS) and its speed is set again every second, so the biped's steps slow it by
about 0.5 % at most. The biped starts at rest on the belt under its feet, as a subject standing on a
belt that runs at its start speed; with a ramp, the belts start at rest and reach their speeds
linearly. Metrics report the speed relative to the belts (the biped's own walking speed) and the
biped's travel over the ground (how far it drifted from where it started).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from fsmtool.findings import Finding, error, locate
from fsmtool.perturb.base import EPS, Effect
from fsmtool.spec.model import SIDE_NAMES
from fsmtool.spec.scenario import Scenario

if TYPE_CHECKING:  # numpy only inside the effects: loading a scenario imports none
    import numpy as np

KEY = "treadmill"
EVENT = None  # a treadmill is a condition of the whole run: no events
MAX_BELT_SPEED = 10.0  # [m/s] the schema's bound on a belt speed
MAX_RAMP = 60.0  # [s] the schema's bound on the ramp's time
# [kg] of each belt: between two settings of its speed (RESET_EVERY) the walk's steps change it by about
# 0.5 % (measured: 1.0 m/s -> 0.995 within a second, tests/test_treadmill.py)
BELT_MASS = 1e4
BELT_DEPTH = 0.1  # [m] the belts' thickness; the floor is lowered by this much under them
HALF_WIDTH = 2.0  # [m] of each belt across (y)
MARGIN = 50.0  # [m] of belt behind and ahead of the biped at every time of the run
RESET_EVERY = 1.0  # [s] the belts' speed is set again at least this often
RAMP_STEP = 0.01  # [s] the speed is raised at this interval during a ramp
SENSOR_GROUND = "world"  # what a contact sensor names as the ground


@dataclass(frozen=True)
class Treadmill:
    """The belts' speeds (the walking direction, +x, is positive: the belt surface moves to -x)."""

    left: float  # [m/s] the first leg's belt
    right: float  # [m/s] the second leg's belt
    ramp: float = 0.0  # [s] from rest to the speeds, linearly; 0: at speed from the start

    @property
    def speeds(self) -> np.ndarray:
        import numpy as np
        return np.array([self.left, self.right])

    def speeds_at(self, t: float) -> np.ndarray:
        """[m/s] each belt's speed at time ``t`` [s]."""
        scale = min(1.0, t / self.ramp) if self.ramp > 0 else 1.0
        return self.speeds * scale

    def travel(self, duration: float) -> float:
        """[m] the farthest a belt moves in ``duration`` [s]."""
        return float(self.speeds.max()) * duration


def semantics(data: dict, source) -> list[Finding]:
    """One speed for both belts or one per leg, and no terrain to put the belts on."""
    raw = data.get(KEY)
    if raw is None:
        return []
    findings = []
    split = [k for k in SIDE_NAMES if k in raw]  # a split belt: one speed per leg, by the leg's name
    if "speed" in raw and split:
        findings.append(error(f"treadmill gives 'speed' and '{split[0]}'; give one speed, or 'left' and "
                              "'right' for a split belt", "scenario.treadmill",
                              locate(source, f"/{KEY}/{split[0]}", at_key=True)))
    elif "speed" not in raw and len(split) != 2:
        missing = next(k for k in SIDE_NAMES if k not in split) if split else "speed"
        findings.append(error(f"treadmill needs '{missing}' (one 'speed', or 'left' and 'right')",
                              "scenario.treadmill", locate(source, f"/{KEY}")))
    if data.get("terrain"):
        findings.append(error("a treadmill is level ground: it cannot go with 'terrain'",
                              "scenario.treadmill", locate(source, f"/{KEY}", at_key=True)))
    return findings


def parse(data: dict) -> dict:
    """The Scenario's ``more`` entry of schema-valid data: the Treadmill, if the file has one."""
    raw = data.get(KEY)
    if raw is None:
        return {}
    left, right = (raw["speed"],) * 2 if "speed" in raw else (raw[side] for side in SIDE_NAMES)
    return {"more": ((KEY, Treadmill(float(left), float(right), float(raw.get("ramp", 0.0)))),)}


def describe(treadmill: Treadmill) -> str:
    """How a report names the condition: 'treadmill 1.3 m/s' or 'split belt 1.0 / 1.4 m/s'."""
    ramp = f", ramped over {treadmill.ramp:g} s" if treadmill.ramp else ""
    if treadmill.left == treadmill.right:
        return f"treadmill {treadmill.left:g} m/s{ramp}"
    return f"split belt {treadmill.left:g} / {treadmill.right:g} m/s (left / right){ramp}"


def effect(scenario: Scenario, log) -> Effect | None:
    """The effect of the scenario's treadmill on a run, or None when it has none."""
    treadmill = scenario.get(KEY)
    return Belts(treadmill) if treadmill is not None else None


class Belts(Effect):
    """Two belts, one per leg, kept at the treadmill's speeds."""

    edits_model = True

    def __init__(self, treadmill: Treadmill) -> None:
        self.treadmill = treadmill
        self.names = tuple(f"treadmill_belt_{i}" for i in range(2))

    def edit(self, spec, arena) -> None:
        import mujoco

        floor = arena.take_floor(spec, keep=True)
        friction = list(floor.friction) if floor is not None else [1.0, 0.005, 0.0001]
        if floor is not None:  # under the belts: what falls off them still lands on ground
            floor.pos = [floor.pos[0], floor.pos[1], floor.pos[2] - BELT_DEPTH]
        half = self.treadmill.travel(arena.duration) / 2 + MARGIN
        for bit, (name, foot) in enumerate(zip(self.names, arena.body.needs.feet, strict=True)):
            touch = 4 << bit  # contact bits 4 and 8: foot i and belt i only
            belt = spec.worldbody.add_body(name=name)
            belt.add_joint(name=name, type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1, 0, 0])
            # at the start it reaches MARGIN behind the biped; as it moves back, ahead of it
            belt.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_BOX, size=[half, HALF_WIDTH, BELT_DEPTH / 2],
                          pos=[half - MARGIN, 0.0, -BELT_DEPTH / 2], mass=BELT_MASS, contype=0,
                          conaffinity=touch, friction=friction, rgba=[0.25, 0.25, 0.28 + 0.1 * bit, 1])
            for geom in _geoms_under(spec.body(foot)):
                geom.contype = int(geom.contype) | touch
            for sensor in spec.sensors:
                if (sensor.type == mujoco.mjtSensor.mjSENS_CONTACT and sensor.objname == foot
                        and sensor.refname == SENSOR_GROUND):
                    sensor.refname = name  # the foot's ground is its belt, under the name bind finds
                    sensor.name = arena.body.contact_sensor_name(foot)

    def ground_dofs(self, model):
        import numpy as np
        return np.array([int(model.joint(n).dofadr[0]) for n in self.names])

    def start(self, sims, arena, seed: int) -> None:
        import numpy as np
        model = arena.model
        self.qpos_at = [int(model.joint(n).qposadr[0]) for n in self.names]
        self.dof_at = [int(model.joint(n).dofadr[0]) for n in self.names]
        self.qpos, self.qvel = sims.bind("qpos"), sims.bind("qvel")
        self._next = 0.0
        start = self.treadmill.speeds_at(0.0)
        self.qvel[:, arena.biped.root_x_dof] = -float(start.mean())  # at rest on the belt
        self._set(0.0, np.ones(self.qvel.shape[0], bool))
        sims.forward()  # the sensors read the start velocity before the first control step

    def apply(self, sims, now: float, active: np.ndarray) -> None:
        if now < self._next - EPS:  # only when due: the numpy and the native step act at the same times
            return
        self._set(now, active)
        ramping = now < self.treadmill.ramp
        self._next = now + (RAMP_STEP if ramping else RESET_EVERY)

    def _set(self, now: float, active: np.ndarray) -> None:
        import numpy as np
        speeds = self.treadmill.speeds_at(now)
        rows = np.flatnonzero(active)
        for dof, speed in zip(self.dof_at, speeds, strict=True):
            self.qvel[rows, dof] = -speed

    def next_due(self) -> float | None:
        return self._next

    def summary(self, sim: int, result: dict) -> dict:
        """The belts' speeds, the biped's speed relative to them and its travel over the ground."""
        import numpy as np
        time = result.get("simulated_s") or 0.0
        belt_travel = -float(np.mean([self.qpos[sim, at] for at in self.qpos_at]))  # [m] backwards
        ground = result.get("distance_m")
        relative = (ground + belt_travel) / time if time > 0 and ground is not None else None
        return {"left_mps": self.treadmill.left, "right_mps": self.treadmill.right,
                "ramp_s": self.treadmill.ramp, "belt_travel_m": belt_travel,
                "speed_relative_mps": relative, "drift_m": ground}


def _geoms_under(body) -> list:
    """Every geom of ``body`` (an MjsBody) and of the bodies below it."""
    geoms, stack = [], [body]
    while stack:
        here = stack.pop()
        geoms.extend(here.geoms)
        stack.extend(here.bodies)
    return geoms
