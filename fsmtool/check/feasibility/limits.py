"""Documented defaults for the bounds an MJCF does not carry, and their overrides from a machine file."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from fsmtool.findings import Finding, error, locate

# Beyond this a figure in a message is shown in three significant digits (1.76e+14 N m), not in full:
# a model's mass of 1e300 kg would else print a 300-digit torque.
FULL_FIGURE = 1e6


def figure(value: float, decimals: int = 0) -> str:
    """``value`` as a message shows it: fixed-point with ``decimals``, or 3 significant digits when huge."""
    value = float(value)
    if math.isfinite(value) and abs(value) < FULL_FIGURE:
        return f"{value:.{decimals}f}"
    return f"{value:.3g}"


# Joint velocity limits [rad/s] per joint kind. MJCF has no velocity limits (MuJoCo's motors have none);
# 20 rad/s is about the peak knee speed of human sprinting (20-25 rad/s in the swing) and of fast
# electric leg actuators. The shipped run folds its swing knee 2.5 rad in 0.18 s at the end of the
# walk_run ramp: 0.14 s at 20 rad/s, but 0.178 s at 15 rad/s, too close to call.
VELOCITY_LIMIT = {"hip": 20.0, "knee": 20.0, "ankle": 20.0}  # [rad/s]
# How far a key pose may put the swing foot below the ground before it counts as "through the floor":
# a swing_contact state aims the foot slightly into the ground on purpose, to touch down.
GROUND_TOLERANCE = 0.03  # [m]
# How far the centre of mass of a held pose may lie outside the sole of the support foot.
SUPPORT_MARGIN = 0.0  # [m]

KEYS = ("velocity_limit", "ground_tolerance", "support_margin")


@dataclass(frozen=True)
class Limits:
    """The bounds the feasibility checks use for one machine."""

    velocity: dict = field(default_factory=lambda: dict(VELOCITY_LIMIT))  # kind -> [rad/s]
    ground_tolerance: float = GROUND_TOLERANCE  # [m]
    support_margin: float = SUPPORT_MARGIN  # [m]

    def velocity_of(self, joint: str) -> float:
        """The velocity limit of a joint named like ``knee_l`` [rad/s]."""
        return self.velocity[joint.split("_", 1)[0]]


def _number(value, pointer: str, source, findings: list, *, positive: bool) -> float | None:
    ok = isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
    if ok and (value > 0 if positive else value >= 0):
        return float(value)
    need = "a number > 0" if positive else "a number >= 0"
    findings.append(error(f"{pointer.rsplit('/', 1)[-1]} must be {need}, got {value!r}",
                          "feasibility.bad-limit", locate(source, pointer)))
    return None


def limits_for(machine) -> tuple[Limits, list[Finding]]:
    """The machine's limits: its ``feasibility`` overrides over the defaults; bad overrides as findings."""
    raw = dict(getattr(machine, "limits", None) or {})
    findings: list[Finding] = []
    base = "/feasibility"
    for key in raw:
        if key not in KEYS:
            where = locate(machine.source, f"{base}/{key}", at_key=True)
            findings.append(error(f"unknown feasibility limit {key!r}; known: {', '.join(KEYS)}",
                                  "feasibility.bad-limit", where))
    velocity = dict(VELOCITY_LIMIT)
    if "velocity_limit" in raw:
        value = raw["velocity_limit"]
        pointer = f"{base}/velocity_limit"
        if isinstance(value, dict):
            for kind, item in value.items():
                if kind not in velocity:
                    findings.append(error(f"unknown joint kind {kind!r} in velocity_limit; known: "
                                          f"{', '.join(velocity)}", "feasibility.bad-limit",
                                          locate(machine.source, f"{pointer}/{kind}", at_key=True)))
                    continue
                number = _number(item, f"{pointer}/{kind}", machine.source, findings, positive=True)
                if number is not None:
                    velocity[kind] = number
        else:
            number = _number(value, pointer, machine.source, findings, positive=True)
            if number is not None:
                velocity = dict.fromkeys(velocity, number)
    values = {}
    for key, default in (("ground_tolerance", GROUND_TOLERANCE), ("support_margin", SUPPORT_MARGIN)):
        values[key] = default
        if key in raw:
            number = _number(raw[key], f"{base}/{key}", machine.source, findings, positive=False)
            if number is not None:
                values[key] = number
    return Limits(velocity, values["ground_tolerance"], values["support_margin"]), findings
