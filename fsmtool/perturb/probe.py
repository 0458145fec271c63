"""Probe pushes: one push per simulation of a batch, each its own time, force and direction.

What a push-recovery map is made of (fsmtool/robust/pushmap.py): a batch of simulations of one machine,
each pushed once at its own phase of the gait cycle, with its own impulse and from its own direction. It
is not a key of scenario files (``parse`` reads nothing): the stress tool builds it; its events word
like pushes.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from fsmtool.errors import ModelError
from fsmtool.findings import quote
from fsmtool.perturb.base import EPS, Effect, EventLog
from fsmtool.spec.scenario import Scenario, heading

if TYPE_CHECKING:  # numpy only inside the effect: loading a scenario imports none
    import numpy as np

KEY = "probes"
EVENT = "probe"


@dataclass(frozen=True)
class Probes:
    """Simulation i is pushed from ``at[i]`` [s] for ``duration[i]`` [s] with ``force[i]`` [N] along
    ``angle[i]`` [deg] (counter-clockwise from forward, seen from above) on body part ``body``."""

    at: tuple[float, ...]
    duration: tuple[float, ...]
    force: tuple[float, ...]
    angle: tuple[float, ...]
    body: str = "torso"


def parse(data: dict) -> dict:
    return {}  # not in scenario files


def words(event: dict, short: bool = False) -> str:
    """A probe push as the summary (``short``) or the report says it."""
    return f"probe push {event['force_n']:+.0f} N at {event['angle_deg']:g} deg for {event['duration_s']} s"


def effect(scenario: Scenario, log: EventLog) -> Effect | None:
    """The effect of the scenario's probe pushes on a run, or None when it has none."""
    probes = scenario.get(KEY)
    if probes is not None and scenario.pushes:  # both set xfrc_applied wholesale on the bodies they push
        raise ModelError("probe pushes cannot go with a scenario's pushes; give one or the other")
    return ProbePushes(probes, log) if probes is not None else None


class ProbePushes(Effect):
    """Each simulation's one push through ``xfrc_applied``."""

    def __init__(self, probes: Probes, log: EventLog) -> None:
        self.probes, self.log = probes, log

    def bound(self, arena) -> None:
        self.body = arena.biped.part_bodies.get(self.probes.body)
        if self.body is None:
            raise ModelError(f"probe pushes: body {quote(self.probes.body)} is not a part of the biped; "
                             "available: " + ", ".join(arena.biped.part_bodies))

    def start(self, sims, arena, seed: int) -> None:
        import numpy as np

        n = sims.bind("qpos").shape[0]
        if len(self.probes.at) != n:
            raise ModelError(f"probe pushes: {len(self.probes.at)} pushes for a batch of {n} simulations")
        self.xfrc = sims.bind("xfrc_applied")
        self.start_at = np.asarray(self.probes.at, float)
        self.end_at = self.start_at + np.asarray(self.probes.duration, float)
        along = np.array([heading(a) for a in self.probes.angle])  # (n, 2): x and y of each direction
        self.vector = along * np.asarray(self.probes.force, float)[:, None]  # [N]
        self.on = np.zeros(n, bool)
        self.done = np.zeros(n, bool)

    def apply(self, sims, now: float, active: np.ndarray) -> None:
        import numpy as np

        starting = ~self.on & ~self.done & (self.start_at <= now + EPS)
        ending = self.on & (self.end_at <= now + EPS)
        if not (starting.any() or ending.any()):
            return
        self.on |= starting
        self.on &= ~ending
        self.done |= ending
        self.xfrc[:, self.body, :2] = np.where(self.on[:, None], self.vector, 0.0)
        for sim in np.flatnonzero(starting & active):
            self.log.events[sim].append({
                "kind": EVENT, "index": 1, "t": round(float(self.start_at[sim]), 6),
                "force_n": float(self.probes.force[sim]), "duration_s": float(self.probes.duration[sim]),
                "angle_deg": float(self.probes.angle[sim]), "body": self.probes.body})

    def next_due(self) -> float | None:
        import numpy as np

        pending = np.concatenate([self.start_at[~self.on & ~self.done], self.end_at[self.on]])
        return float(pending.min()) if len(pending) else None
