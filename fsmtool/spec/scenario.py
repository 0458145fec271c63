"""A scenario as frozen data: the world a machine runs in (terrain, friction) and what happens to it."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from fsmtool.errors import FsmtoolError
from fsmtool.spec.limits import MAX_DURATION, MAX_PUSH_REPEATS, MIN_TIME
from fsmtool.spec.source import SourceMap


class TerrainKind(enum.Enum):
    """What a terrain feature changes from its ``x`` onward."""

    STEP = "step"  # the ground rises (height > 0) or drops (height < 0) at x
    SLOPE = "slope"  # the ground tilts to ``degrees`` (uphill > 0) at x; 0 returns to level


class BallSide(enum.Enum):
    """Where a ball comes from, seen by the biped walking towards +x."""

    FRONT = "front"  # thrown backwards, against the walking direction
    BACK = "back"  # thrown forwards, from behind


# A push's named directions as angles [deg], counter-clockwise from forward (+x) seen from above: the
# walker walks towards +x, so its left is +y.
PUSH_DIRECTIONS = {"forward": 0.0, "left": 90.0, "backward": 180.0, "right": -90.0}
# Exact (cos, sin) of the quarter turns, so that a push along an axis has exact zeros across it
# (math.sin(math.pi) is 1.2e-16, not 0: a backward push would lean sideways by that much).
_QUARTERS = {0: (1.0, 0.0), 1: (0.0, 1.0), 2: (-1.0, 0.0), 3: (0.0, -1.0)}


def heading(angle: float) -> tuple[float, float]:
    """(cos, sin) of ``angle`` [deg]: the horizontal unit vector (x, y) of a push, exact on the axes."""
    if math.isfinite(angle) and angle % 90 == 0:
        return _QUARTERS[int(angle // 90) % 4]
    return math.cos(math.radians(angle)), math.sin(math.radians(angle))


def direction_words(angle: float) -> str:
    """How reports name a push's direction: 'left' for 90 (or -270) deg, else '30 deg'."""
    for name, named in PUSH_DIRECTIONS.items():
        if heading(named) == heading(angle):
            return name
    return f"{angle:g} deg"


@dataclass(frozen=True)
class Push:
    """A horizontal force on a body for ``duration``, at ``at`` and, with ``every``, repeatedly."""

    at: float  # [s] first push
    force: float  # [N] along ``angle`` (forward by default); negative pushes the opposite way
    duration: float = 0.1  # [s]
    body: str = "torso"
    every: float | None = None  # [s] period of the repeats; None: once
    until: float | None = None  # [s] no repeat starts after this; None: to the end of the run
    alternate: bool = False  # flip the force's sign on every repeat
    angle: float = 0.0  # [deg] horizontal direction, counter-clockwise from forward (+x): 90 is left (+y)

    @property
    def lateral(self) -> bool:
        """Whether the force has a component across the walking direction (along y)."""
        return heading(self.angle)[1] != 0.0

    def times(self, end: float) -> list[tuple[float, float]]:
        """(start [s], force [N]) of every occurrence that starts before ``end`` (and MAX_DURATION).

        The count is worked out before anything is listed: a period below MIN_TIME (the schema's bound)
        is refused, so no push can ask for an endless or enormous list.
        """
        last = min(end, MAX_DURATION) if self.until is None else min(end, self.until, MAX_DURATION)
        if self.every is None:
            return [(self.at, self.force)] if self.at < end else []
        if not (MIN_TIME <= self.every <= MAX_DURATION) or not math.isfinite(self.at):
            raise FsmtoolError(f"a push every {self.every!r} s at {self.at!r} s: the period must be "
                               f"{MIN_TIME}-{MAX_DURATION:g} s and the start finite")
        count = max(0, math.ceil((last - 1e-12 - self.at) / self.every))
        if count > MAX_PUSH_REPEATS:  # only a start long before 0 (the schema wants >= 0) gets here
            raise FsmtoolError(f"a push repeats {count} times; at most {MAX_PUSH_REPEATS}")
        return [(self.at + k * self.every, -self.force if self.alternate and k % 2 else self.force)
                for k in range(count)]


@dataclass(frozen=True)
class Ball:
    """A solid ball thrown horizontally at the biped; it hits through contact, then falls and rolls."""

    at: float  # [s] when it reaches the biped
    mass: float = 3.0  # [kg]
    speed: float = 8.0  # [m/s] horizontal speed at impact
    height: float = 1.2  # [m] above the ground under the biped at impact
    side: BallSide = BallSide.FRONT
    radius: float = 0.1  # [m]


@dataclass(frozen=True)
class Terrain:
    """One change of the ground profile at ``x`` (the biped starts at x = 0 on level ground, z = 0)."""

    kind: TerrainKind
    x: float  # [m] where the change begins
    height: float = 0.0  # [m] step only: rise (> 0) or drop (< 0)
    degrees: float = 0.0  # [deg] slope only: ground angle from x on, uphill towards +x > 0

    @property
    def angle(self) -> float:
        """[rad] the slope angle."""
        return math.radians(self.degrees)


@dataclass(frozen=True)
class Scenario:
    """Terrain, friction and perturbations for one run; an empty Scenario is level ground, no pushes."""

    name: str = "flat"
    description: str = ""
    duration: float | None = None  # [s] None: the machine's natural duration (or --duration)
    friction: float | None = None  # [-] sliding friction of every geom; None: the model's own
    start_noise: float = 0.0  # [rad] std of random start offsets of torso pitch and leg joints (seeded)
    pushes: tuple[Push, ...] = ()
    balls: tuple[Ball, ...] = ()
    terrain: tuple[Terrain, ...] = ()
    # the perturbations of kinds declared in fsmtool/perturb beyond the fields above (a treadmill):
    # (the kind's scenario key, its frozen spec), in the registry's order
    more: tuple[tuple[str, object], ...] = ()
    version: int = 1
    source: SourceMap = SourceMap()

    def __post_init__(self) -> None:
        object.__setattr__(self, "pushes", tuple(self.pushes))
        object.__setattr__(self, "balls", tuple(self.balls))
        object.__setattr__(self, "terrain", tuple(sorted(self.terrain, key=lambda t: t.x)))
        object.__setattr__(self, "more", tuple(self.more))

    def get(self, key: str):
        """The spec of the registered perturbation kind ``key`` in ``more`` (a Treadmill), or None."""
        return next((spec for name, spec in self.more if name == key), None)
