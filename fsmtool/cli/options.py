"""Command-line numbers checked at the door: a bad one is a usage error naming the option and the value.

The bounds are fsmtool/spec/limits.py's, the same the files are held to; argparse has already turned
the text into an int where the option is an integer, so these see a number (or, for seconds, the text).
"""

from __future__ import annotations

import math

from fsmtool.errors import UsageError
from fsmtool.spec.limits import MAX_DURATION, MAX_SEED, MIN_TIME


def seconds(text: str | None, flag: str, *, low: float = MIN_TIME,
            high: float = MAX_DURATION) -> float | None:
    """``text`` as a time [s] in [low, high]; None stays None (the option was not given)."""
    if text is None:
        return None
    try:
        value = float(text)
    except ValueError:
        raise UsageError(f"{flag}: expected a number of seconds, got {text!r}") from None
    if not math.isfinite(value) or value <= 0:
        raise UsageError(f"{flag}: expected a positive number of seconds, got {text!r}")
    if not low <= value <= high:
        raise UsageError(f"{flag}: expected from {low:g} to {high:g} s, got {text!r}")
    return value


def number(value, flag: str, low: float, high: float, *, above_low: bool = False, unit: str = ""):
    """A finite float option within [low, high] (or (low, high] with ``above_low``); None stays None."""
    if value is None:
        return None
    text = f" {unit}" if unit else ""
    inside = math.isfinite(value) and (low < value if above_low else low <= value) and value <= high
    if not inside:
        span = f"{'above' if above_low else 'from'} {low:g} {'and at most' if above_low else 'to'} {high:g}"
        raise UsageError(f"{flag}: expected a number {span}{text}, got {value:g}")
    return float(value)


def integer(value: int, flag: str, low: int, high: int) -> int:
    """An integer option within [low, high]."""
    if not low <= value <= high:
        raise UsageError(f"{flag}: expected an integer from {low} to {high}, got {value}")
    return value


def seed(value: int, flag: str = "--seed") -> int:
    return integer(value, flag, 0, MAX_SEED)
