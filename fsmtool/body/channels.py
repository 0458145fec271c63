"""The control channels a body is driven through: a planar set and a 3D set, each in one fixed order.

Every bound model, whatever its joint names, is driven through one of these channel sets; only the body
layer maps them to a model's joints. The 3D set starts with the planar set's seven channels in the same
order, so whatever reads the sagittal channels by index reads a 3D run the same way.

A channel set is cut into planes. Each plane has one virtual trunk channel (the torso's world angle in
that plane; its torque is produced through the hips), the two hips (servoed in the world frame while
swinging, taking the stance rule while carrying) and local channels (a PD on the joint angle). SIMBICON's
law is the same in every plane (docs/conventions.md).
"""

from __future__ import annotations

from dataclasses import dataclass

from fsmtool.spec.machine import TRUNK_ROLES
from fsmtool.spec.model import SIDE_NAMES

# The planar channels: the torso is a virtual channel; the six others are leg hinges.
CHANNELS = ("torso", "hip_l", "hip_r", "knee_l", "knee_r", "ankle_l", "ankle_r")
SIDES = tuple(side[0] for side in SIDE_NAMES)  # the leg channels' suffixes, "l" then "r": index 0 is left
LEG_KINDS = ("hip", "knee", "ankle")  # the sagittal leg hinges, which every body has
# The body parts a scenario may push: the torso (the body the root pitch hinge moves), then per leg the
# bodies its hip, knee and ankle hinges move (the foot: the bound foot body).
BODY_PARTS = ("torso", "thigh_l", "thigh_r", "shank_l", "shank_r", "foot_l", "foot_r")


@dataclass(frozen=True)
class Plane:
    """One plane of the law: a virtual trunk channel, the two hips, and local channels (indices)."""

    name: str  # sagittal | coronal | transverse
    trunk: int
    hips: tuple[int, int]  # left, right
    local: tuple[int, ...]
    balance_axis: int | None  # the centre-of-mass axis of foot placement (0: x, 1: y); None: no feedback


@dataclass(frozen=True)
class ChannelSet:
    """The channels of a body, cut into planes."""

    name: str  # planar | 3d
    names: tuple[str, ...]
    planes: tuple[Plane, ...]

    @property
    def trunks(self) -> tuple[int, ...]:
        return tuple(p.trunk for p in self.planes)

    @property
    def legs(self) -> tuple[int, ...]:
        """The leg channels in torque order: every channel that is not a trunk channel."""
        return tuple(c for c in range(len(self.names)) if c not in self.trunks)

    @property
    def leg_names(self) -> tuple[str, ...]:
        return tuple(self.names[c] for c in self.legs)

    @property
    def spatial(self) -> bool:
        return len(self.planes) > 1

    def index(self, name: str) -> int:
        return self.names.index(name)

    def plane(self, name: str) -> Plane:
        """The plane called ``name`` (SAGITTAL, CORONAL or TRANSVERSE); KeyError where the set has none."""
        found = [p for p in self.planes if p.name == name]
        if not found:
            raise KeyError(f"the {self.name} channels have no {name} plane")
        return found[0]

    def leg(self, kind: str, side: int) -> int:
        """Index of leg channel ``kind`` (hip, knee, ankle, hip_roll, ...) of leg ``side`` (0 left)."""
        return self.names.index(f"{kind}_{SIDES[side]}")


SAGITTAL_PLANE, CORONAL_PLANE, TRANSVERSE_PLANE = "sagittal", "coronal", "transverse"
SAGITTAL = Plane(SAGITTAL_PLANE, 0, (1, 2), (3, 4, 5, 6), 0)
PLANAR = ChannelSet("planar", CHANNELS, (SAGITTAL,))
SPATIAL = ChannelSet(
    "3d",
    CHANNELS + ("torso_roll", "hip_roll_l", "hip_roll_r", "ankle_roll_l", "ankle_roll_r",
                "heading", "hip_yaw_l", "hip_yaw_r"),
    (SAGITTAL, Plane(CORONAL_PLANE, 7, (8, 9), (10, 11), 1), Plane(TRANSVERSE_PLANE, 12, (13, 14), (), None)))
# The trunk channels are named as the format's trunk roles (torso, torso_roll, heading): role -> channel.
TRUNK_CHANNELS = {role: SPATIAL.index(role) for role in TRUNK_ROLES}


def channel_labels() -> tuple[str, ...]:
    """The planar channels' names, in order, for programs and reports (which must not hard-code them)."""
    return CHANNELS


def channel(kind: str, side: int) -> int:
    """Index of sagittal leg hinge ``kind`` (hip, knee, ankle) of leg ``side`` (0 left, 1 right); the same
    in both channel sets."""
    return 1 + 2 * LEG_KINDS.index(kind) + side


def channel_name(kind: str, side: int) -> str:
    return f"{kind}_{SIDES[side]}"


def leg_names(names: tuple[str, ...]) -> tuple[str, ...]:
    """The leg channels among channel ``names`` (every name but the trunk's), in torque order."""
    return tuple(n for n in names if n not in TRUNK_ROLES)
