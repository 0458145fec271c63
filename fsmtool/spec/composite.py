"""A composite machine as frozen data: a time schedule of machines, with duration and gain ramps."""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from fsmtool.spec.machine import Analysis, Gains, Machine
from fsmtool.spec.source import SourceMap


class SwitchRule(enum.Enum):
    """When a segment whose time is up hands over to the next one."""

    CYCLE_END = "cycle_end"  # at the end of the machine's cycle, where poses are close (default)
    IMMEDIATE = "immediate"  # at once, whatever the state


@dataclass(frozen=True)
class Ramp:
    """A value that moves linearly from ``start`` to ``end`` across a segment."""

    start: float
    end: float


@dataclass(frozen=True)
class Segment:
    """One machine in control from the previous segment's switch until ``until`` (and its switch rule)."""

    machine: Machine
    path: str  # the machine file as the composite names it
    until: float | None = None  # [s] nominal end from the start of the run; None: to the end
    switch: SwitchRule = SwitchRule.CYCLE_END
    durations: Ramp | None = None  # [s] every timeout state's duration, from -> to
    gain_scale: Ramp | None = None  # [-] factor on every kp and kd, from -> to
    gains: Mapping[str, Gains] = field(default_factory=dict)  # overrides of the machine's gains
    # [rad] a 3D body's turn: added to the heading target of every state of the segment (0: none)
    heading: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "gains", MappingProxyType(dict(self.gains)))


@dataclass(frozen=True)
class Composite:
    """A machine with no states of its own: it hands control to other machines on a schedule."""

    name: str
    segments: tuple[Segment, ...]
    description: str = ""
    version: int = 1
    source: SourceMap = SourceMap()
    analysis: Analysis = Analysis()  # the machines' own are not read: the composite's run is one analysis

    def __post_init__(self) -> None:
        object.__setattr__(self, "segments", tuple(self.segments))

    @property
    def duration(self) -> float | None:
        """[s] the end of the last timed segment: the natural length of a run."""
        ends = [s.until for s in self.segments if s.until is not None]
        return max(ends) if ends else None
