"""Per-simulation numeric parameters of a batch: a Program's tunable arrays stacked along a sim axis."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.errors import FsmtoolError
from fsmtool.sim.program import PHASE_FIELDS, Program


@dataclass
class BatchParams:
    """Arrays of shape (n_sim, P, ...) for every field in PHASE_FIELDS."""

    target: np.ndarray
    target_next: np.ndarray
    kp: np.ndarray
    kd: np.ndarray
    cd: np.ndarray
    cv: np.ndarray
    cd_lateral: np.ndarray
    cv_lateral: np.ndarray
    duration: np.ndarray

    @property
    def n_sim(self) -> int:
        return self.kp.shape[0]

    @classmethod
    def repeat(cls, program: Program, n_sim: int) -> BatchParams:
        """n_sim copies of one program's parameters."""
        return cls(**{f: np.repeat(getattr(program, f)[None], n_sim, axis=0) for f in PHASE_FIELDS})

    @classmethod
    def stack(cls, programs: list[Program]) -> BatchParams:
        """One simulation per program; the programs must share their phase structure."""
        first = programs[0]
        for k, other in enumerate(programs[1:], start=1):
            if other.phases != first.phases or not np.array_equal(other.successor, first.successor):
                raise FsmtoolError(
                    f"program {k} has another phase structure than program 0 "
                    f"({other.n_phase} phases vs {first.n_phase}); a batch varies numbers only")
        return cls(**{f: np.stack([getattr(p, f) for p in programs]) for f in PHASE_FIELDS})
