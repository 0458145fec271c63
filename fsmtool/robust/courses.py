"""Random terrain courses (fsmtool/perturb/draws.py), and the share of them a gait crosses.

Course i of seed s is drawn from the seed sequence (s, i), so a course is the same whatever the number
drawn. A course is crossed when the gait has not fallen by the run's end; the crossing rate comes with
its 95 % Wilson interval.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["CourseDistribution", "CourseResult", "run_courses", "wilson"]

from fsmtool.perturb.draws import CourseDistribution

Z95 = 1.959964  # the standard normal's 97.5 % quantile: a two-sided 95 % interval


@dataclass
class CourseResult:
    """How a gait did on drawn courses."""

    crossed: list[bool]
    fall_at_m: list[float | None]  # [m] forward travel where it fell
    seed: int
    duration: float  # [s] of each run

    @property
    def rate(self) -> float:
        return sum(self.crossed) / len(self.crossed)

    def interval(self) -> tuple[float, float]:
        """The 95 % Wilson interval of the crossing rate."""
        return wilson(sum(self.crossed), len(self.crossed))

    def to_dict(self) -> dict:
        low, high = self.interval()
        return {"courses": len(self.crossed), "crossed": sum(self.crossed), "rate": self.rate,
                "rate_95": [low, high], "seed": self.seed, "duration_s": self.duration,
                "fall_at_m": self.fall_at_m}


def wilson(successes: int, trials: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of ``successes`` out of ``trials`` (exact at 0 and at all)."""
    if trials == 0:
        return 0.0, 1.0
    share = successes / trials
    centre = (share + z * z / (2 * trials)) / (1 + z * z / trials)
    half = z * math.sqrt(share * (1 - share) / trials + z * z / (4 * trials * trials)) / (1 + z * z / trials)
    return max(0.0, centre - half), min(1.0, centre + half)


def run_courses(spec, distribution: CourseDistribution, count: int, *, seed: int = 0, duration: float = 20.0,
                control_dt: float | None = None, progress=None) -> CourseResult:
    """``spec`` on courses 0..count-1 of ``seed``; ``progress(done, count)`` after each."""
    from fsmtool.sim.trial import Trial

    crossed, falls = [], []
    for index in range(count):
        course = distribution.draw((seed, index), f"course-{seed}-{index}")
        result = Trial(spec, course, duration=duration, control_dt=control_dt, nthread=1).run().sims[0]
        crossed.append(not result.fell)
        falls.append(result.distance_m if result.fell else None)
        if progress is not None:
            progress(index + 1, count)
    return CourseResult(crossed, falls, seed, duration)
