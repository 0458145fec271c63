"""Pushes: a horizontal force on a body part for a while, once or repeated (the scenario's ``pushes``)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from fsmtool.errors import ModelError
from fsmtool.findings import Finding, error, locate, quote
from fsmtool.perturb.base import EPS, Effect, EventLog
from fsmtool.spec.scenario import PUSH_DIRECTIONS, Push, Scenario, direction_words, heading

if TYPE_CHECKING:  # numpy only inside the effects: loading a scenario imports none
    import numpy as np

KEY = "pushes"  # the scenario file's key
EVENT = "push"  # the kind of the events it records


def semantics(data: dict, source) -> list[Finding]:
    """What the schema cannot say of the file's pushes: overlapping repeats, two directions."""
    findings = []
    for i, raw in enumerate(data.get(KEY) or []):
        duration, every = raw.get("duration", Push.duration), raw.get("every")
        if every is not None and every < duration:
            findings.append(error(f"push {i + 1}: 'every' {every:g} s is shorter than its duration "
                                  f"{duration:g} s; repeats would overlap", "scenario.push-overlap",
                                  locate(source, f"/pushes/{i}/every")))
        if "direction" in raw and "angle" in raw:
            findings.append(error(f"push {i + 1} gives both 'direction' ({raw['direction']}) and 'angle' "
                                  f"({raw['angle']:g} deg); give one", "scenario.push-direction",
                                  locate(source, f"/pushes/{i}/angle", at_key=True)))
    return findings


def parse(data: dict) -> dict:
    """The Scenario fields of schema-valid data: its pushes, defaults from the Push class."""
    pushes = []
    for raw in data.get(KEY) or []:
        given = {k: raw[k] for k in ("duration", "body", "every", "until", "alternate") if k in raw}
        angle = float(raw["angle"]) if "angle" in raw else PUSH_DIRECTIONS[raw.get("direction", "forward")]
        pushes.append(Push(at=float(raw["at"]), force=float(raw["force"]), angle=angle, **given))
    return {"pushes": tuple(pushes)}


def fits(scenario: Scenario, model: str, planar: bool) -> list[Finding]:
    """Findings of the pushes on model ``model`` (its label); ``planar``: it cannot move along y."""
    findings = []
    source = scenario.source
    for i, push in enumerate(scenario.pushes):
        if planar and push.lateral:
            # point at the key that turned the push, whichever the file used
            key = "angle" if f"/pushes/{i}/angle" in source.values else "direction"
            findings.append(error(
                f"push {i + 1} has a sideways component (angle {push.angle:g} deg) but model "
                f"{quote(model)} is planar: it has no lateral degree of freedom (no root slide along y), "
                "so it cannot be pushed sideways; push forward or backward, or run a 3D model",
                "scenario.push-planar", locate(source, f"/pushes/{i}/{key}", at_key=True)))
    return findings


def words(event: dict, short: bool = False) -> str:
    """A push event as the summary (``short``) or the report says it: its size and the way it pushes (a
    negative force along 'left' pushes to the right), e.g. 'push 150 N to the right'."""
    force = event.get("force_n")
    angle = event.get("angle_deg", 0.0)
    if _number(force, "g", "") != "-" and force < 0:  # the opposite way, at the force's size
        force, angle = -force, angle + 180.0
    towards = f" {way(angle)}" if _number(angle, "g", "") != "-" else ""
    if short:
        return f"push {_number(force, '.0f', ' N')}{towards}"
    return f"push {_number(force, '.0f', ' N')}{towards} for {event['duration_s']} s on {event['body']}"


# how each named direction reads after "push 150 N"
_WAYS = {"forward": "forward", "left": "to the left", "backward": "backward", "right": "to the right"}


def way(angle: float) -> str:
    """Where a push along ``angle`` [deg] (0 forward, 90 left) pushes: 'to the left', 'at 30 deg'."""
    named = direction_words(angle)
    if named in _WAYS:
        return _WAYS[named]
    turned = (angle + 180.0) % 360.0 - 180.0  # (-180, 180]: left of forward is positive
    return f"at {turned:g} deg ({'left' if turned > 0 else 'right'} of forward)"


def _number(value, form: str, unit: str) -> str:
    """``value`` in format ``form`` with ``unit``, or '-' where it is not a finite number."""
    finite = isinstance(value, int | float) and not isinstance(value, bool) and abs(value) < float("inf")
    return format(value, form) + unit if finite else "-"


def effect(scenario: Scenario, log: EventLog) -> Effect | None:
    """The effect of the scenario's pushes on a run, or None when it has none."""
    return Pushes(scenario, log) if scenario.pushes else None


class Pushes(Effect):
    """Every push of the scenario through ``xfrc_applied``, on the body part it names."""

    def __init__(self, scenario: Scenario, log: EventLog) -> None:
        self.pushes, self.log = scenario.pushes, log

    def bound(self, arena) -> None:
        self.table = _table(self.pushes, arena.biped.part_bodies, arena.duration)

    def start(self, sims, arena, seed: int) -> None:
        self.xfrc = sims.bind("xfrc_applied")
        self.xfrc[:] = 0.0
        self._next, self._on = 0, []

    def apply(self, sims, now: float, active: np.ndarray) -> None:
        changed = False
        if self._on and any(end <= now + EPS for _, end, *_ in self._on):
            self._on = [p for p in self._on if p[1] > now + EPS]
            changed = True
        while self._next < len(self.table) and self.table[self._next][0] <= now + EPS:
            start, end, _, force, index = occurrence = self.table[self._next]
            self._on.append(occurrence)
            self._next += 1
            changed = True
            spec = self.pushes[index]
            event = {"kind": EVENT, "index": index + 1, "t": round(start, 6), "force_n": force,
                     "duration_s": round(end - start, 6), "body": spec.body}
            if spec.angle != 0.0:  # forward pushes are recorded as they were before pushes had a side
                event["angle_deg"] = spec.angle
            self.log.record(active, event)
        if changed:
            self.xfrc[:] = 0.0
            for _, _, body, force, index in self._on:  # (F cos a, F sin a, 0)
                along_x, along_y = heading(self.pushes[index].angle)
                self.xfrc[:, body, 0] += force * along_x
                if along_y:
                    self.xfrc[:, body, 1] += force * along_y

    def next_due(self) -> float | None:
        times = [end for _, end, *_ in self._on]
        if self._next < len(self.table):
            times.append(self.table[self._next][0])
        return min(times) if times else None

    def at(self, now: float) -> list[tuple[int, float, float]]:
        """(body id, force [N], angle [deg]) of every push acting at time ``now``: the video draws them."""
        return [(body, force, self.pushes[index].angle)
                for start, end, body, force, index in self.table if start <= now + EPS < end]


def _table(pushes, parts: dict[str, int], duration: float) -> list[tuple[float, float, int, float, int]]:
    """(start, end, body id, force, push index) of every push occurrence, by start."""
    table = []
    for index, push in enumerate(pushes):
        body = parts.get(push.body)  # a scenario names body parts, whatever the model calls them
        if body is None:
            raise ModelError(f"push {index + 1}: body {quote(push.body)} is not a part of the biped; "
                             "available: " + ", ".join(parts))
        for start, force in push.times(duration):
            table.append((start, start + push.duration, body, force, index))
    return sorted(table)
