"""The pure data model of fsmtool: machines, states, key poses, gains, schedules (no I/O, no physics)."""

from fsmtool.spec.composite import Composite, Ramp, Segment, SwitchRule
from fsmtool.spec.machine import (
    GAIN_KEYS,
    ROLES,
    Analysis,
    Balance,
    Exit,
    Gains,
    Interpolation,
    Machine,
    Stance,
    State,
)
from fsmtool.spec.source import SourceMap

__all__ = [
    "GAIN_KEYS",
    "ROLES",
    "Analysis",
    "Balance",
    "Composite",
    "Ramp",
    "Segment",
    "SwitchRule",
    "Exit",
    "Gains",
    "Interpolation",
    "Machine",
    "SourceMap",
    "Stance",
    "State",
]
