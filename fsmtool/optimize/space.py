"""The search space: numbers of a machine as a vector (gains as log-factors), and back to a machine.

GainSpace is the command line's: every default gain, x = log(k / k0). ParamSpace is a search file's: any
parameter by path (fsmtool/spec/search.py), log-scaled ones as log-factors, linear ones in units of their
range / LINEAR_SPAN, so that a step sigma means the same share of every range.
"""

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

    def cma_bounds(self) -> list:
        return [-self.bound, self.bound]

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


# A linear parameter's range spans as many search units as a gain searched within a factor of 4 (ln 16).
LINEAR_SPAN = 2 * math.log(DEFAULT_RANGE)  # [search units]
SIGNIFICANT = 5  # digits a searched value keeps: best.yaml holds exactly what was simulated


@dataclass(frozen=True)
class ParamSpace:
    """A search file's parameters (fsmtool.spec.search.Parameter) around the spec's own values (x = 0)."""

    spec: object  # Machine or Composite
    parameters: tuple
    low: np.ndarray  # per coordinate, in search units
    high: np.ndarray

    @classmethod
    def of(cls, spec, parameters) -> ParamSpace:
        low = [cls._coordinate(p, p.low) for p in parameters]
        high = [cls._coordinate(p, p.high) for p in parameters]
        return cls(spec, tuple(parameters), np.array(low, float), np.array(high, float))

    @staticmethod
    def _coordinate(p, value: float) -> float:
        if p.scale.value == "log":
            return math.log(value / p.start)
        return (value - p.start) / ((p.high - p.low) / LINEAR_SPAN)

    @property
    def machine(self):
        return self.spec

    @property
    def dimension(self) -> int:
        return len(self.parameters)

    @property
    def keys(self) -> list[str]:
        return [p.path for p in self.parameters]

    def clip(self, x: np.ndarray) -> np.ndarray:
        return np.clip(x, self.low, self.high)

    def cma_bounds(self) -> list:
        return [list(self.low), list(self.high)]

    def values(self, x: np.ndarray) -> np.ndarray:
        x = self.clip(np.asarray(x, float))
        out = []
        for p, xi in zip(self.parameters, x, strict=True):
            if p.scale.value == "log":
                raw = p.start * math.exp(xi)
            else:
                raw = p.start + xi * (p.high - p.low) / LINEAR_SPAN
            out.append(float(f"{min(max(raw, p.low), p.high):.{SIGNIFICANT}g}"))
        return np.array(out)

    def machine_at(self, x: np.ndarray):
        """The spec with every parameter at the point ``x``."""
        from fsmtool.spec.search import with_values

        return with_values(self.spec, self.describe(x))

    def describe(self, x: np.ndarray) -> dict[str, float]:
        return {p.path: float(v) for p, v in zip(self.parameters, self.values(x), strict=True)}
