"""Which body a machine drives: a bundled model by name, or an MJCF with its joints bound to roles."""

from __future__ import annotations

from dataclasses import dataclass

SIDE_NAMES = ("left", "right")  # the format's leg names, in channel order (left first)
LEG_PARTS = ("hip", "knee", "ankle")
ROOT_PARTS = ("forward", "up", "pitch")  # forward slide, vertical slide, pitch hinge
SPATIAL_ROOT_PARTS = ("lateral", "yaw", "roll")  # what a 3D root adds: +y slide, yaw and roll hinges
SPATIAL_LEG_PARTS = ("hip_roll", "ankle_roll", "hip_yaw")  # what a 3D leg adds
BUNDLED_SPATIAL = frozenset({"biped3d", "biped3d_free"})  # the bundled models that are 3D (others: planar)
BUNDLED_FREE = {"biped3d_free": "root"}  # the bundled models whose root is a free joint: its name
INTEGRATORS = ("Euler", "RK4", "implicit", "implicitfast")
DEFAULT_AXIS_TOLERANCE = 1e-6  # [rad] a joint's axis within this of fsmtool's counts as along it


@dataclass(frozen=True)
class JointRef:
    """A model joint taking SIMBICON-convention angles: q_model = offset + sign * q_convention."""

    joint: str
    sign: float | None = None  # +1 or -1 (-1 where the hinge axis points the other way); None: from the axis
    offset: float = 0.0  # [rad] (or [m] for a slide) the model's angle in fsmtool's zero pose


@dataclass(frozen=True)
class LegRef:
    """One leg of a bound model: its hinges and its foot body (None: the ankle joint's body)."""

    hip: JointRef
    knee: JointRef
    ankle: JointRef
    foot: str | None = None
    # a 3D leg's coronal and transverse hinges (None on a planar leg), in SPATIAL_LEG_PARTS order
    hip_roll: JointRef | None = None
    ankle_roll: JointRef | None = None
    hip_yaw: JointRef | None = None

    def joints(self) -> tuple[JointRef, JointRef, JointRef]:
        return (self.hip, self.knee, self.ankle)

    def spatial_joints(self) -> tuple[JointRef, ...]:
        """The 3D hinges, or () for a planar leg."""
        if self.hip_roll is None:
            return ()
        return (self.hip_roll, self.ankle_roll, self.hip_yaw)


@dataclass(frozen=True)
class HeldJoint:
    """A joint the FSM does not drive, held at a fixed angle by its PD servo (arms down, back straight)."""

    joint: str
    target: float = 0.0  # [rad] the model's joint angle it is held at (the model's own convention)
    kp: float = 0.0  # [N m/rad]
    kd: float = 0.0  # [N m s/rad]


@dataclass(frozen=True)
class Start:
    """Where a bound body starts: its joints' angles, and its root body's height or standing on the ground."""

    height: float | None = None  # [m] the root body's origin above z = 0
    on_ground: bool = False  # lowered (or raised) until its lowest geom touches z = 0
    pose: tuple[tuple[str, float], ...] = ()  # (joint, [rad] the model's own angle) set first


@dataclass(frozen=True)
class ModelBinding:
    """An MJCF file and the names that bind it to fsmtool's planar biped.

    ``mjcf`` is a path relative to ``base`` (the machine file's folder), or inside the installed Python
    package ``package`` when that is set. The root's three joints move the pelvis forward, up and in pitch.
    """

    mjcf: str
    root: tuple[JointRef, ...]  # forward slide, vertical slide, pitch hinge; () for a free root
    legs: tuple[LegRef, LegRef]  # left, right
    package: str | None = None
    base: str = "."  # folder the mjcf path is relative to (no package)
    name: str | None = None  # a label for reports; default: the MJCF file's stem
    # a 3D root's lateral slide, yaw and roll hinges (SPATIAL_ROOT_PARTS); None: a planar biped
    spatial_root: tuple[JointRef, JointRef, JointRef] | None = None
    torso: str | None = None  # the body a scenario pushes as "torso"; None: the body the root joints move
    # a free joint as the root (3D; ``root`` and ``spatial_root`` are then empty and None): its name
    free_root: str | None = None
    held: tuple[HeldJoint, ...] = ()  # the joints the FSM does not drive, held by their own PD servo
    passive: tuple[str, ...] = ()  # the joints the FSM does not drive, left free (stated, never guessed)
    start: Start | None = None  # None: the model's qpos0
    # [rad] how far a hinge's or slide's axis may be from fsmtool's axis (CMU's tilted hinges)
    axis_tolerance: float = DEFAULT_AXIS_TOLERANCE
    # [rad] a free root's body turned about +z when the model is loaded (a model built facing along y)
    turn: float = 0.0

    @property
    def spatial(self) -> bool:
        return self.spatial_root is not None or self.free_root is not None

    @property
    def label(self) -> str:
        if self.name:
            return self.name
        stem = self.mjcf.replace("\\", "/").rsplit("/", 1)[-1]
        return stem.rsplit(".", 1)[0] or self.mjcf


@dataclass(frozen=True)
class Physics:
    """Overrides of the model's own simulation settings; None keeps the model's."""

    timestep: float | None = None  # [s]
    integrator: str | None = None  # one of INTEGRATORS


ModelRef = str | ModelBinding  # a bundled model's name, or a binding


def is_spatial(model: ModelRef) -> bool:
    """True for a 3D body (a bundled 3D model, or a binding with a 3D root), False for a planar one."""
    return model in BUNDLED_SPATIAL if isinstance(model, str) else model.spatial


def model_label(model: ModelRef) -> str:
    """A model's name for messages and reports."""
    return model if isinstance(model, str) else model.label
