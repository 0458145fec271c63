"""The planar biped's control channels: one torso pitch and three hinges per leg, in one fixed order.

Every bound model, whatever its joint names, is driven through these channels; only the body layer maps
them to a model's joints.
"""

from __future__ import annotations

# The torso is a virtual channel (its torque is produced through the hips); the six others are leg hinges.
CHANNELS = ("torso", "hip_l", "hip_r", "knee_l", "knee_r", "ankle_l", "ankle_r")
LEG_CHANNELS = CHANNELS[1:]
N_CHANNEL = len(CHANNELS)
SIDES = ("l", "r")  # index 0 is the left leg
LEG_KINDS = ("hip", "knee", "ankle")
HIPS = slice(1, 3)  # the hip channels, left then right
# The body parts a scenario may push: the torso (the body the root pitch hinge moves), then per leg the
# bodies its hip, knee and ankle hinges move (the foot: the bound foot body).
BODY_PARTS = ("torso", "thigh_l", "thigh_r", "shank_l", "shank_r", "foot_l", "foot_r")


def channel_labels() -> tuple[str, ...]:
    """The channels' names, in order, for programs and reports (which must not hard-code them)."""
    return CHANNELS


def channel(kind: str, side: int) -> int:
    """Index of leg hinge ``kind`` (hip, knee, ankle) of leg ``side`` (0 left, 1 right)."""
    return 1 + 2 * LEG_KINDS.index(kind) + side


def channel_name(kind: str, side: int) -> str:
    return CHANNELS[channel(kind, side)]
