"""Per-simulation numeric parameters of a batch: a Program's tunable arrays stacked along a sim axis."""

from __future__ import annotations

from dataclasses import make_dataclass

import numpy as np

from fsmtool.errors import FsmtoolError
from fsmtool.sim.program import PHASE_FIELDS, Program


class _Batch:
    """What every BatchParams can do; its fields are Program's tunable per-phase fields (PHASE_FIELDS),
    so that a field declared there is a batch parameter without a second declaration."""

    @property
    def n_sim(self) -> int:
        return self.kp.shape[0]

    @classmethod
    def repeat(cls, program: Program, n_sim: int):
        """n_sim copies of one program's parameters."""
        return cls(**{f: np.repeat(getattr(program, f)[None], n_sim, axis=0) for f in PHASE_FIELDS})

    @classmethod
    def stack(cls, programs: list[Program]):
        """One simulation per program; the programs must share their phase structure."""
        first = programs[0]
        for k, other in enumerate(programs[1:], start=1):
            if other.phases != first.phases or not np.array_equal(other.successor, first.successor):
                raise FsmtoolError(
                    f"program {k} has another phase structure than program 0 "
                    f"({other.n_phase} phases vs {first.n_phase}); a batch varies numbers only")
        return cls(**{f: np.stack([getattr(p, f) for p in programs]) for f in PHASE_FIELDS})


BatchParams = make_dataclass(
    "BatchParams", [(name, np.ndarray) for name in PHASE_FIELDS], bases=(_Batch,),
    namespace={"__doc__": "Arrays of shape (n_sim, P, ...) for every field in PHASE_FIELDS.",
               "__module__": __name__})  # here, so that a batch pickles (the Ray backend sends it)
