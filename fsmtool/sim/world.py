"""A scenario's world in a run: its arena, one effect per perturbation kind, and the run's observers."""

from __future__ import annotations

import numpy as np

from fsmtool import perturb
from fsmtool.errors import MachineError
from fsmtool.perturb.base import EventLog
from fsmtool.perturb.push import Pushes
from fsmtool.sim.arena import Arena
from fsmtool.spec.scenario import Scenario

CHECK_AFTER = 2.0  # [s] a perturbation is survived when the biped is still up this long after it


class World:
    """What a batch run steps in: the model (``model``, ``biped``) and what acts on it at each step.

    The step calls ``start(sims, seed)`` once after reset and ``apply(sims, now, active)`` before every
    control step, and again at ``next_due()`` at the latest (the native step runs many control steps at
    once in between). Every simulation of the batch gets the same perturbations; ``events[i]`` lists
    those simulation i received while it was up. Observers (fsmtool/sim/observers.py: a film, progress)
    are called after the perturbations, with the time.
    """

    def __init__(self, scenario: Scenario, body, duration: float, observers=()) -> None:
        problems = perturb.fits(scenario, body.label, not body.binding.spatial)
        if problems:
            raise MachineError(problems)
        self.scenario, self.duration = scenario, duration  # [s]
        self.log = EventLog(0)
        effects = ((kind, kind.effect(scenario, self.log)) for kind in perturb.KINDS)
        self.by_kind = [(kind, effect) for kind, effect in effects if effect is not None]
        self.effects = [effect for _, effect in self.by_kind]
        self.arena = arena = Arena(scenario, body, duration, self.effects)
        for effect in self.effects:
            effect.bound(arena)
        self.model, self.biped, self.camera = arena.model, arena.biped, arena.camera
        self.observers = list(observers)

    @property
    def acts(self) -> bool:
        """Whether ``apply`` ever does anything: a perturbation or an observer."""
        return bool(self.effects or self.observers)

    @property
    def events(self) -> list[list[dict]]:
        return self.log.events

    def start(self, sims, seed: int) -> None:
        self.log.events = [[] for _ in range(sims.bind("qpos").shape[0])]
        for effect in self.effects:
            effect.start(sims, self.arena, seed)
        for observer in self.observers:
            observer.start(sims, self)

    def apply(self, sims, now: float, active: np.ndarray) -> None:
        for effect in self.effects:
            effect.apply(sims, now, active)
        for observer in self.observers:
            observer.apply(now)

    def next_due(self) -> float | None:
        """[s] the earliest time at which ``apply`` has something to do; None: nothing more."""
        times = [t for part in (*self.effects, *self.observers) if (t := part.next_due()) is not None]
        return min(times) if times else None

    def pushes_at(self, now: float) -> list[tuple[int, float, float]]:
        """(body id, force [N], angle [deg]) of every push acting at ``now``: the video draws them."""
        return [p for effect in self.effects if isinstance(effect, Pushes) for p in effect.at(now)]

    def outcomes(self, sim: int, fall_time: float | None, end_time: float) -> list[dict]:
        """Simulation ``sim``'s perturbations, each with whether it was still up 2 s later."""
        return survived(self.events[sim], fall_time, end_time)

    def summaries(self, sim: int, result: dict) -> dict:
        """What each kind says of simulation ``sim``'s run (a treadmill's relative speed), by its key."""
        out = {}
        for kind, effect in self.by_kind:
            said = effect.summary(sim, result)
            if said is not None:
                out[kind.KEY] = said
        return out


def survived(events: list[dict], fall_time: float | None, end_time: float) -> list[dict]:
    """Each event with ``up_2s_later``: True, False, or None when the run ended before it could tell."""
    out = []
    for event in events:
        check = event["t"] + CHECK_AFTER
        if fall_time is not None and fall_time <= check:
            up = False
        elif check <= end_time + 1e-9:
            up = True
        else:
            up = None
        out.append({**event, "up_2s_later": up})
    return out
