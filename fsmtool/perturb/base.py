"""What every perturbation kind's effect can do in a run, and how its events are recorded."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:  # numpy only inside the effects: loading a scenario imports none
    import numpy as np

EPS = 1e-9  # [s] an action due at t happens at the control step whose time is within this of t


class Effect:
    """One perturbation kind's effect on a run (a base that does nothing; a kind overrides what it uses).

    The arena (fsmtool/sim/arena.py) calls ``edit(spec, arena)`` on the body's MjSpec before compiling
    it, then ``bound(arena)``; the world calls ``start(sims, arena, seed)`` once after reset, then
    ``apply(sims, now, active)`` before every control step, at least at every ``next_due()`` time;
    ``summary()`` is what the run's metrics say of the kind (None: nothing).
    """

    edits_model = False  # True: ``edit`` changes the model (it is compiled anew for the run)

    def edit(self, spec, arena) -> None:
        """Add bodies or geoms to the body's MjSpec ``spec`` before it is compiled."""

    def ground_dofs(self, model):
        """(2,) qvel index of the forward velocity of each foot's ground, if this kind moves it; else None."""
        return None

    def bound(self, arena) -> None:
        """Resolve names against the compiled model (``arena.model``, ``arena.biped``): ModelError if one
        is missing."""

    def start(self, sims, arena, seed: int) -> None:
        """Set up the batch ``sims`` after reset (state, controls)."""

    def apply(self, sims, now: float, active: np.ndarray) -> None:
        """Act before the control step at ``now`` [s] on the simulations still running (``active``)."""

    def next_due(self) -> float | None:
        """[s] the earliest time ``apply`` has something to do; None: nothing more."""
        return None

    def summary(self, sim: int, result: dict) -> dict | None:
        """What simulation ``sim``'s metrics say of this kind, given its result's figures; None: nothing."""
        return None


class EventLog:
    """The events each simulation of a batch received while it was up (pushes, throws)."""

    def __init__(self, n_sim: int) -> None:
        self.events: list[list[dict]] = [[] for _ in range(n_sim)]

    def record(self, active: np.ndarray, event: dict) -> None:
        import numpy as np
        for sim in np.flatnonzero(active):
            self.events[sim].append(dict(event))
