"""What kind of number a parameter path names (a gain, a gain scale, an angle, a balance gain, a time):
its scale, its bounds (fsmtool/spec/limits.py) and whether a file states it in its units.

The kind is read from the path's end, which no name reaches: a path ends in a fixed word (kp, kd,
duration, a balance key, from, to) or in a role after 'targets', so a state named 'balance', 'targets'
or 'a.gains' does not change what its duration is (fsmtool/spec/search.py resolves the paths).
"""

from __future__ import annotations

import enum

from fsmtool.spec import limits as L
from fsmtool.spec.machine import BALANCE_KEYS


class Scale(enum.Enum):
    """How a parameter moves: gains multiplicatively, angles, times and feedback additively."""

    LOG = "log"
    LINEAR = "linear"


def _kind(path: str) -> str:
    """gain, gain_scale, time, balance or target."""
    t = path.split(".")
    if t[-1] in ("kp", "kd"):
        return "gain"
    if t[0] == "schedule" and len(t) >= 2 and t[-2] == "gain_scale":
        return "gain_scale"
    if t[-1] == "duration" or t[0] == "schedule":
        return "time"  # a state's duration, a composite's duration ramp
    if len(t) >= 2 and t[-2] == "balance" and t[-1] in BALANCE_KEYS:
        return "balance"
    if len(t) >= 4 and t[-2] == "targets":
        return "target"
    return "time"


def is_angle(path: str) -> bool:
    """Whether the file states this number in its `units` (key-pose angles and balance gains)."""
    return _kind(path) in ("target", "balance")


def default_scale(path: str) -> Scale:
    """log for gains and gain scales (they act as factors), linear for angles, times and feedback."""
    return Scale.LOG if _kind(path) in ("gain", "gain_scale") else Scale.LINEAR


def limits_of(path: str) -> tuple[float, float]:
    """The bounds a file holds this number to (fsmtool/spec/limits.py), in the spec's units."""
    kind, t = _kind(path), path.split(".")
    if kind == "gain":
        return (0.0, L.MAX_KP) if t[-1] == "kp" else (0.0, L.MAX_KD)
    if kind == "gain_scale":
        return L.MIN_GAIN_SCALE, L.MAX_GAIN_SCALE
    if kind == "balance":
        return -L.MAX_BALANCE, L.MAX_BALANCE
    if kind == "target":
        return -L.MAX_ANGLE, L.MAX_ANGLE
    return L.MIN_TIME, L.MAX_DURATION
