"""A gait machine as frozen data: states with key poses, durations, exits, PD gains and balance feedback."""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from fsmtool.spec.model import SIDE_NAMES, ModelRef, Physics, is_spatial
from fsmtool.spec.source import SourceMap


@dataclass(frozen=True)
class Role:
    """What a state's key pose can target, declared once: the role's name is its leg (swing, stance, or
    none for the trunk) and the joint kind it drives; ``spatial``: a 3D body's only. Every role is an angle
    [rad] (the file may say degrees); its kind names the gains it takes and, with a leg's side, the
    body's channel (fsmtool/body/channels.py)."""

    kind: str
    leg: str | None  # "swing", "stance", or None: a world-frame angle of the trunk
    spatial: bool = False

    @property
    def name(self) -> str:
        return self.kind if self.leg is None else f"{self.leg}_{self.kind}"


# The stance hip has no target of its own: SIMBICON gives it the torque that keeps the torso on target
# (tau_stance_hip = -tau_torso - tau_swing_hip), in every plane. A 3D body adds the torso's lateral lean
# and heading, the coronal hinges and the swing hip's rotation (docs/conventions.md gives their signs).
ROLE_TABLE = (
    Role("torso", None), Role("hip", "swing"), Role("knee", "swing"), Role("ankle", "swing"),
    Role("knee", "stance"), Role("ankle", "stance"),
    Role("torso_roll", None, True), Role("heading", None, True), Role("hip_roll", "swing", True),
    Role("hip_yaw", "swing", True), Role("ankle_roll", "swing", True), Role("ankle_roll", "stance", True),
)
ROLES = tuple(r.name for r in ROLE_TABLE if not r.spatial)
SPATIAL_ONLY_ROLES = tuple(r.name for r in ROLE_TABLE if r.spatial)
SPATIAL_ROLES = ROLES + SPATIAL_ONLY_ROLES
ALL_ROLES = SPATIAL_ROLES
TRUNK_ROLES = tuple(r.name for r in ROLE_TABLE if r.leg is None)  # world-frame angles: no leg, no stance

# Gains are given per joint kind; a role name overrides its kind for that role only (the trunk's roles
# are their own kinds).
JOINT_KINDS = tuple(dict.fromkeys(r.kind for r in ROLE_TABLE if not r.spatial))
SPATIAL_ONLY_KINDS = tuple(k for k in dict.fromkeys(r.kind for r in ROLE_TABLE if r.spatial)
                           if k not in JOINT_KINDS)
ROLE_GAIN_KEYS = tuple(r.name for r in ROLE_TABLE if r.leg is not None and not r.spatial)
SPATIAL_ROLE_GAIN_KEYS = tuple(r.name for r in ROLE_TABLE if r.leg is not None and r.spatial)
GAIN_KEYS = JOINT_KINDS + ROLE_GAIN_KEYS
ALL_GAIN_KEYS = GAIN_KEYS + SPATIAL_ONLY_KINDS + SPATIAL_ROLE_GAIN_KEYS


# The balance block's keys: SIMBICON's sagittal pair, then a 3D body's coronal pair.
BALANCE_KEYS = ("cd", "cv", "cd_lateral", "cv_lateral")


def role_kind(role: str) -> str:
    """The joint kind a role drives: 'swing_hip_roll' -> 'hip_roll'; trunk roles are their own kind (and
    the stance hip, which no key pose targets, is a 'hip' as its name says)."""
    found = next((r.kind for r in ROLE_TABLE if r.name == role), None)
    if found is not None:
        return found
    leg, _, kind = role.partition("_")
    return kind if leg in ("swing", "stance") else role


def played_roles(roles: tuple[str, ...], stance: Stance) -> tuple[str, ...]:
    """The roles a state with ``stance`` targets among ``roles``: no swing roles in double support."""
    return tuple(r for r in roles if stance is not Stance.BOTH or not r.startswith("swing_"))


def roles_for(model: ModelRef) -> tuple[str, ...]:
    """The roles a machine on ``model`` targets: the planar six, or those and the 3D ones."""
    return SPATIAL_ROLES if is_spatial(model) else ROLES


class Exit(enum.Enum):
    """When a state hands over to its successor."""

    TIMEOUT = "timeout"  # after `duration`
    SWING_CONTACT = "swing_contact"  # at swing-foot touch-down, or after `duration` at the latest
    NEVER = "never"  # a held pose (a stand)


class Stance(enum.Enum):
    """Which leg carries the body in a state."""

    LEFT, RIGHT = SIDE_NAMES  # one leg carries
    BOTH = "both"  # double support: both hips share the torso torque, both legs take stance_* targets

    def mirrored(self) -> Stance:
        return {Stance.LEFT: Stance.RIGHT, Stance.RIGHT: Stance.LEFT}.get(self, self)


class Interpolation(enum.Enum):
    """How targets evolve inside a state."""

    HOLD = "hold"  # the key pose for the whole state (SIMBICON)
    LINEAR = "linear"  # blend joint by joint from this key pose to the successor's across the state


@dataclass(frozen=True)
class Gains:
    """PD gains of one joint."""

    kp: float  # [N m/rad]
    kd: float  # [N m s/rad]


@dataclass(frozen=True)
class Balance:
    """SIMBICON feedback on the swing-hip target: theta = theta0 + cd d + cv v."""

    cd: float = 0.0  # [rad/m] per metre of stance ankle -> centre of mass distance
    cv: float = 0.0  # [rad s/m] per m/s of centre-of-mass velocity
    # the coronal plane of a 3D body: on the swing hip's roll target, d and v along +y (left)
    cd_lateral: float = 0.0  # [rad/m]
    cv_lateral: float = 0.0  # [rad s/m]


def _frozen(mapping: Mapping | None) -> Mapping:
    return MappingProxyType(dict(mapping or {}))


@dataclass(frozen=True)
class Analysis:
    """How a run's gait is analysed (YAML key ``analysis``)."""

    # the human reference the gait is scored against: a family or key of fsmtool.analysis.reference (the
    # loader checks it); None: the default family
    reference: str | None = None


@dataclass(frozen=True)
class State:
    """One state of a machine: a key pose held (or blended) until its exit fires."""

    name: str
    duration: float  # [s] time of a timeout; longest wait of a swing_contact exit
    exit: Exit = Exit.TIMEOUT
    stance: Stance = Stance.LEFT
    targets: Mapping[str, float] = field(default_factory=dict)  # role -> [rad]
    next: str | None = None  # successor's name; None: the following state in the list, cyclically
    gains: Mapping[str, Gains] = field(default_factory=dict)  # overrides of the machine's gains
    balance: Balance | None = None  # None: the machine's

    def __post_init__(self) -> None:
        object.__setattr__(self, "targets", _frozen(self.targets))
        object.__setattr__(self, "gains", _frozen(self.gains))


@dataclass(frozen=True)
class Machine:
    """A gait: states, default gains and rules. Angles are radians whatever the file's units."""

    name: str
    states: tuple[State, ...]
    gains: Mapping[str, Gains]
    model: ModelRef = "biped2d"  # a bundled name, or a ModelBinding of an MJCF biped
    physics: Physics = Physics()  # overrides of the model's timestep and integrator
    description: str = ""
    version: int = 1
    symmetric: bool = False
    interpolation: Interpolation = Interpolation.HOLD
    balance: Balance = Balance()
    initial: str | None = None  # None: the first state
    source: SourceMap = SourceMap()
    # Feasibility bounds the MJCF lacks (YAML key `feasibility`), e.g. {"velocity_limit": 12.0} [rad/s];
    # see fsmtool/check/feasibility/limits.py for the keys and defaults.
    limits: Mapping[str, object] = field(default_factory=dict)
    analysis: Analysis = Analysis()

    def __post_init__(self) -> None:
        object.__setattr__(self, "states", tuple(self.states))
        object.__setattr__(self, "gains", _frozen(self.gains))
        object.__setattr__(self, "limits", _frozen(self.limits))

    @property
    def initial_state(self) -> str:
        return self.initial if self.initial is not None else self.states[0].name

    def state(self, name: str) -> State:
        for state in self.states:
            if state.name == name:
                return state
        raise KeyError(name)

    def state_index(self, name: str) -> int:
        return [s.name for s in self.states].index(name)

    def successor_index(self, index: int) -> int:
        """Index of the state that follows state ``index`` (its ``next``, else the following one)."""
        nxt = self.states[index].next
        if nxt is None:
            return (index + 1) % len(self.states)
        return self.state_index(nxt)

    def gains_for(self, state: State, role: str) -> Gains:
        """The gains that apply to ``role`` in ``state``: role override, then kind, state before machine."""
        kind = role_kind(role)
        for table in (state.gains, self.gains):
            for key in (role, kind):
                if key in table:
                    return table[key]
        raise KeyError(f"no gains for role {role!r} in state {state.name!r}")

    @property
    def roles(self) -> tuple[str, ...]:
        return roles_for(self.model)

    def balance_for(self, state: State) -> Balance:
        return state.balance if state.balance is not None else self.balance
