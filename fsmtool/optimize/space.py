"""The search space: numbers of a machine as a vector, and back to a machine.

ParamSpace holds any parameter by path (fsmtool/spec/search.py; a quick run's are every default gain,
fsmtool/optimize/quick.py): log-scaled ones as log-factors, x = log(v / v0), linear ones in units of
their range / LINEAR_SPAN, so that a step sigma means the same share of every range.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fsmtool.spec.search import DEFAULT_RANGE

# Gains move multiplicatively (x = log(k / k0)): a kp of 30 and one of 1000 are searched alike.
# A linear parameter's range spans as many search units as a gain searched within a factor of 4 (ln 16).
LINEAR_SPAN = 2 * math.log(DEFAULT_RANGE)  # [search units]
SIGNIFICANT = 5  # digits a searched value keeps: best.yaml holds exactly what was simulated


@dataclass(frozen=True)
class ParamSpace:
    """A search's parameters (fsmtool.spec.search.Parameter) around the spec's own values (x = 0)."""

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
