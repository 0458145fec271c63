"""What explains a run to its author: which way and how it fell, and how long each joint sat at its limit.

The fall rules and their thresholds are fsmtool.sim.falls'; this module words and records what they found.
"""

from __future__ import annotations

import numpy as np

# A joint is at its actuator limit when its torque is within this share of the limit (the recorded torque
# is after MuJoCo's clamp, so a saturated joint sits exactly on it); above LIMIT_SHARE_WARN of the time
# the gait leans on saturated joints and simulate warns.
AT_LIMIT_TOLERANCE = 0.01  # [-] of |limit|
LIMIT_SHARE_WARN = 0.2  # [-] of the recorded control steps


def lean(pitch: float) -> str:
    """Which way a torso pitch leans, in fsmtool's convention (< 0 leans forward)."""
    return "forward" if pitch < 0 else "backward"


def tilt(pitch: float, roll: float | None) -> str:
    """Which way the trunk leans: forward or backward by its pitch, or on a 3D body left or right where its
    roll (about +x, > 0 toward -y: the right) is the larger."""
    if roll is None or abs(pitch) >= abs(roll):
        return lean(pitch)
    return "right" if roll > 0 else "left"


def fall_details(cause: str, pitch: float, hip_height: float, bodies: list[str],
                 hip_limit: float, pitch_limit: float, roll: float | None = None) -> tuple[str, dict]:
    """The one-line reason and the fields of a fall by ``cause`` ("body-contact", "hips-low", "torso-pitch",
    "torso-roll": a 3D body's sideways fall).

    ``pitch`` [rad] and ``hip_height`` [m] (above the lower ankle) at the fall; ``bodies``: the bodies
    other than the feet on the ground then, in the model's order; ``hip_limit`` [m] and ``pitch_limit``
    [rad]: the rules' thresholds (fsmtool.sim.falls); ``roll`` [rad]: a 3D body's torso roll.
    """
    way = tilt(pitch, roll)
    angles = f"torso pitch {pitch:+.2f} rad" + ("" if roll is None else f", roll {roll:+.2f} rad")
    if cause == "body-contact":
        also = f" (with {', '.join(bodies[1:])})" if len(bodies) > 1 else ""
        summary = f"{bodies[0]} touched the ground first, falling {way}"
        reason = f"{bodies[0]} touched the ground first{also}; {angles} ({way})"
    elif cause == "hips-low":
        summary = f"hips too low, torso leaning {way}"
        reason = (f"hips too low: {hip_height:.2f} m above the lower ankle (< {hip_limit} m); {angles} "
                  f"({way})")
    elif cause == "torso-roll":
        summary = f"torso rolled {way}"
        reason = f"torso rolled {way}: {roll:+.2f} rad (|roll| > {pitch_limit} rad)"
    else:
        summary = f"torso pitched {way}"
        reason = f"torso pitched {way}: {pitch:+.2f} rad (|pitch| > {pitch_limit} rad)"
    return reason, {"cause": cause, "direction": way, "summary": summary,
                    "body": bodies[0] if bodies else None, "bodies_on_ground": bodies,
                    "torso_pitch_rad": pitch, "hip_height_m": hip_height,
                    **({} if roll is None else {"torso_roll_rad": roll})}


def torque_limit_share(torque: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """(L,) share of the (T, L) recorded torques [N m] within AT_LIMIT_TOLERANCE of a limit, per joint."""
    torque = np.asarray(torque, float)
    if torque.shape[0] == 0:
        return np.zeros(torque.shape[1:])
    low, high = np.asarray(low, float), np.asarray(high, float)
    with np.errstate(invalid="ignore"):  # an unlimited actuator (+-inf): never at its limit
        near_low = torque <= low + AT_LIMIT_TOLERANCE * np.abs(low)
        near_high = torque >= high - AT_LIMIT_TOLERANCE * np.abs(high)
    return (near_low | near_high).mean(axis=0)


def torque_limits(torque: np.ndarray, low: np.ndarray, high: np.ndarray, joints) -> dict[str, float]:
    """metrics.json's ``torque_at_limit``: each leg joint's share of the run at its actuator limit."""
    return {name: float(share) for name, share in zip(joints, torque_limit_share(torque, low, high),
                                                       strict=True)}


def diverged_details() -> dict:
    """The fields of a fall that is a diverged simulation: no direction, no body."""
    return {"cause": "diverged", "direction": None, "summary": "the simulation diverged", "body": None,
            "bodies_on_ground": [], "torso_pitch_rad": None, "hip_height_m": None}


def at_fall(info: dict, time: float, timeline: list[dict]) -> dict:
    """The fall's fields with its time and the state in control then (the timeline's last entry)."""
    last = timeline[-1] if timeline else {}
    return {"time_s": time, **info, **{k: last.get(k) for k in ("machine", "state", "stance", "segment")}}
