"""What a gain search minimises: the course project's effort measure, guarded against falls and stalls."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.sim.metrics import SimResult

# Weights that make the guards dominate: any fall costs more than any effort saving, and so does
# walking slower than asked. (Optimising effort alone makes winners fall or walk in place.)
FALL_WEIGHT = 1000.0  # [-] per fraction of the run not survived
SPEED_WEIGHT = 200.0  # [s/m] per m/s below the minimum speed
DRIFT_WEIGHT = 200.0  # [1/m] per metre of drift beyond the allowance, for machines that stay put
DRIFT_ALLOWANCE = 0.1  # [m]


@dataclass(frozen=True)
class Score:
    """A candidate's cost and the figures it came from."""

    cost: float
    effort_rate: float  # [rad/s] sum |joint velocity| per second survived
    fell: bool
    mean_speed_mps: float
    distance_m: float


@dataclass(frozen=True)
class Objective:
    """cost = effort rate + FALL_WEIGHT * share of the run lost to a fall + a speed or drift penalty.

    ``min_speed`` [m/s] set: a gait must move forward at least that fast on average. None: the machine
    should stay put (a stand), and drift beyond DRIFT_ALLOWANCE is penalised.
    """

    duration: float  # [s] of each evaluation run
    min_speed: float | None = None  # [m/s]

    def score(self, result: SimResult) -> Score:
        survived = result.fall_time_s if result.fell else result.duration_s
        survived = max(float(survived or 0.0), 1e-6)
        effort = result.sum_abs_joint_velocity / survived
        cost = effort + FALL_WEIGHT * (1.0 - min(survived / self.duration, 1.0))
        if self.min_speed is not None:
            cost += SPEED_WEIGHT * max(0.0, self.min_speed - result.mean_speed_mps)
        else:
            cost += DRIFT_WEIGHT * max(0.0, abs(result.distance_m) - DRIFT_ALLOWANCE)
        if not np.isfinite(cost):
            cost = FALL_WEIGHT * 10
        return Score(float(cost), float(effort), result.fell, result.mean_speed_mps, result.distance_m)

    @staticmethod
    def for_baseline(duration: float, baseline: SimResult, speed_share: float = 0.9) -> Objective:
        """Keep at least ``speed_share`` of the starting machine's speed; a machine that stays put stays."""
        moving = baseline.mean_speed_mps > 0.2 and not baseline.fell
        return Objective(duration, speed_share * baseline.mean_speed_mps if moving else None)
