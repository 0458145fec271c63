"""Distributions of perturbations: random terrain courses and random pushes, each draw a Scenario.

Draw k of a distribution is made from the seed sequence it is given (a search gives (seed, generation,
entry, k); the stress tool (seed, k)), so a draw is the same whatever else was drawn. A course is level
for ``start`` metres, then has a change every ``spacing`` metres: a drop, a step up or a slope, each
equally likely, its size uniform up to its bound. A random push lands once, at a uniform time, with a
uniform impulse, from one of ``directions`` equally spaced ways.
"""

from __future__ import annotations

from dataclasses import dataclass

from fsmtool.spec.scenario import Push, Scenario, Terrain, TerrainKind

MIN_CHANGE = 0.01  # [m] or [deg]: a drawn change is at least this (a zero step is no feature)


def _rng(seeds):
    import numpy as np

    return np.random.default_rng(list(seeds))


@dataclass(frozen=True)
class CourseDistribution:
    """What a random course is drawn from."""

    drop: float = 0.2  # [m] largest drop
    step: float = 0.1  # [m] largest step up
    slope: float = 8.0  # [deg] steepest slope, up or down
    spacing: tuple[float, float] = (1.0, 3.0)  # [m] between two changes
    start: float = 2.0  # [m] level ground before the first change
    length: float = 60.0  # [m] changes are drawn up to here

    kind = "courses"  # a search file's `draw:`

    def draw(self, seeds, name: str) -> Scenario:
        """The course of seed sequence ``seeds`` as a scenario of terrain changes."""
        rng = _rng(seeds)
        changes, x = [], self.start
        while x < self.length:
            kind = int(rng.integers(3))
            if kind == 2:
                size = rng.uniform(MIN_CHANGE, max(MIN_CHANGE, self.slope)) * rng.choice((-1.0, 1.0))
                changes.append(Terrain(TerrainKind.SLOPE, round(x, 6), degrees=float(size)))
            else:
                top = max(MIN_CHANGE, self.drop if kind == 0 else self.step)
                size = rng.uniform(MIN_CHANGE, top) * (-1.0 if kind == 0 else 1.0)
                changes.append(Terrain(TerrainKind.STEP, round(x, 6), height=float(size)))
            x += float(rng.uniform(*self.spacing))
        return Scenario(name=name, terrain=tuple(changes))


@dataclass(frozen=True)
class PushDistribution:
    """What a random push is drawn from: one push on the torso per scenario."""

    impulse: tuple[float, float] = (20.0, 70.0)  # [N s] uniform between
    at: tuple[float, float] = (2.0, 8.0)  # [s] when, uniform between
    duration: float = 0.2  # [s] of the push: its force is impulse / duration
    directions: int = 2  # equally spaced ways, from forward: 2 is forward and backward

    kind = "pushes"

    def draw(self, seeds, name: str) -> Scenario:
        rng = _rng(seeds)
        impulse = float(rng.uniform(*self.impulse))
        angle = 360.0 * int(rng.integers(self.directions)) / self.directions
        push = Push(at=round(float(rng.uniform(*self.at)), 6), force=impulse / self.duration,
                    duration=self.duration, angle=angle)
        return Scenario(name=name, pushes=(push,))


DISTRIBUTIONS = {d.kind: d for d in (CourseDistribution, PushDistribution)}  # a search file's `draw:`
