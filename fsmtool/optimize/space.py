"""The search space: a machine's default gains as a vector of log-factors, and back to a machine."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from fsmtool.errors import FsmtoolError
from fsmtool.spec.limits import MAX_GAIN_RANGE, finite_within
from fsmtool.spec.machine import Gains, Machine

# Gains move multiplicatively (x = log(k / k0)): a kp of 30 and one of 1000 are searched alike.
DEFAULT_RANGE = 4.0  # [-] each gain stays within [k0 / range, k0 * range]


@dataclass(frozen=True)
class GainSpace:
    """Every kp and kd of a machine's default gain table, in the table's order."""

    machine: Machine
    keys: tuple[tuple[str, str], ...]  # (gain key, "kp" | "kd")
    start: np.ndarray  # the machine's own values
    bound: float = math.log(DEFAULT_RANGE)  # |x| <= bound

    @classmethod
    def of(cls, machine: Machine, gain_range: float = DEFAULT_RANGE) -> GainSpace:
        if not finite_within(gain_range, 1.0, MAX_GAIN_RANGE) or gain_range == 1.0:
            raise FsmtoolError(f"gain range must be > 1 (a factor) and <= {MAX_GAIN_RANGE:g}, "
                               f"got {gain_range}")
        keys = tuple((key, part) for key in machine.gains for part in ("kp", "kd"))
        start = np.array([getattr(machine.gains[key], part) for key, part in keys], float)
        zero = [f"{key}.{part}" for (key, part), value in zip(keys, start, strict=True) if value <= 0]
        if zero:
            raise FsmtoolError(f"cannot search gains that are 0 (a factor of 0 stays 0): {', '.join(zero)}")
        return cls(machine, keys, start, math.log(gain_range))

    @property
    def dimension(self) -> int:
        return len(self.keys)

    def clip(self, x: np.ndarray) -> np.ndarray:
        return np.clip(x, -self.bound, self.bound)

    def values(self, x: np.ndarray) -> np.ndarray:
        return self.start * np.exp(self.clip(np.asarray(x, float)))

    def machine_at(self, x: np.ndarray) -> Machine:
        """The machine with its default gains replaced by the point ``x``."""
        values = self.values(x)
        gains = dict(self.machine.gains)
        for (key, part), value in zip(self.keys, values, strict=True):
            gains[key] = replace(gains[key], **{part: float(round(value, 3))})
        return replace(self.machine, gains={k: Gains(g.kp, g.kd) for k, g in gains.items()})

    def describe(self, x: np.ndarray) -> dict[str, float]:
        return {f"{key}.{part}": float(v) for (key, part), v in zip(self.keys, self.values(x), strict=True)}
