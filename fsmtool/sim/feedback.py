"""The control law compiled per (simulation, phase) into one gain matrix over an observation row.

The observation row of a simulation holds its qpos, qvel and sensordata side by side, then a constant 1
and the phase's blend fraction, then, for a free-joint root, its yaw, pitch, roll and their rates
(written by the step before the product, fsmtool/body/free.py). For fixed phase parameters SIMBICON's
law (control.simbicon_torques, with the balance offset of control.balance_offset) is linear in that row,
so the step loop computes every simulation's leg torques with one stacked matrix product instead of some
thirty small numpy calls. A held joint's PD servo is one more row, the same in every phase.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.body import free
from fsmtool.body.biped import Biped
from fsmtool.errors import FsmtoolError
from fsmtool.sim import control
from fsmtool.sim.params import BatchParams
from fsmtool.sim.program import Program

_ROW_ALIGN = 8  # doubles: rows of 64 bytes, so every simulation's row is laid out alike in any batch


def aligned_zeros(shape: tuple[int, ...]) -> np.ndarray:
    """Zeros starting on a 64-byte boundary: BLAS then sees a batch's rows as it sees a single run's."""
    count = int(np.prod(shape))
    raw = np.zeros(count + 8)
    skip = (-raw.ctypes.data % 64) // 8
    return raw[skip:skip + count].reshape(shape)


def columns(indices: np.ndarray, offset: int = 0):
    """A slice when the indices are one ascending run (a view, no gather), else offset + indices."""
    indices = np.asarray(indices)
    start = int(indices[0])
    if np.array_equal(indices, np.arange(start, start + len(indices))):
        return slice(offset + start, offset + start + len(indices))
    return offset + indices


def live_columns(array: np.ndarray, indices: np.ndarray):
    """A function returning ``array[:, indices]`` as it is now: a kept view when the indices are one run,
    else a fresh gather (a model whose sensors or actuators are not in channel order)."""
    cols = columns(indices)
    if isinstance(cols, slice):
        view = array[:, cols]
        return lambda: view
    return lambda: array[:, cols]


def column_writer(array: np.ndarray, indices: np.ndarray):
    """A function writing (n, k) values into ``array[:, indices]``, through a view when it can."""
    cols = columns(indices)
    if isinstance(cols, slice):
        view = array[:, cols]
        return lambda values: np.copyto(view, values)

    def write(values):
        array[:, cols] = values
    return write


@dataclass(frozen=True)
class Layout:
    """Column offsets of the observation row."""

    nq: int
    nv: int
    nsensor: int
    nderived: int = 0  # a free root's angles and rates (free.DERIVED columns), 0 for a jointed root

    @property
    def qvel(self) -> int:
        return self.nq

    @property
    def sensor(self) -> int:
        return self.nq + self.nv

    @property
    def one(self) -> int:
        return self.sensor + self.nsensor

    @property
    def blend(self) -> int:
        return self.one + 1

    @property
    def derived(self) -> int:
        return self.blend + 1

    @property
    def width(self) -> int:
        return -(-(self.derived + self.nderived) // _ROW_ALIGN) * _ROW_ALIGN

    @classmethod
    def of(cls, model, biped: Biped | None = None) -> Layout:
        free_root = biped.free_root if biped is not None else None
        layout = cls(int(model.nq), int(model.nv), int(model.nsensordata), free.DERIVED if free_root else 0)
        if free_root is not None and free_root[2] != layout.derived:
            raise FsmtoolError(f"the free root's angles are bound to column {free_root[2]}, but the row "
                               f"puts them at {layout.derived}")
        return layout

    def deriver(self, obs: np.ndarray, biped: Biped):
        """A function writing a free root's angles and rates into ``obs`` from its qpos and qvel columns
        (call it after every refresh of the rows), or None for a jointed root."""
        if biped.free_root is None:
            return None
        quat, omega, column = biped.free_root
        rest = np.asarray(biped.free_rest)
        return lambda: free.derive(obs, quat, self.qvel + omega, column, rest)

    def new_rows(self, n: int) -> np.ndarray:
        """(n, width) observation buffer with the constant column set."""
        obs = aligned_zeros((n, self.width))
        obs[:, self.one] = 1.0
        return obs

    def copies(self, obs: np.ndarray, qpos: np.ndarray, qvel: np.ndarray,
               sensordata: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
        """(destination, source) views that refresh ``obs`` from the live arrays, for np.copyto.

        mujoco.batch keeps qvel right after qpos in each simulation's state row: then one copy moves both.
        """
        pairs = [(obs[:, self.sensor:self.one], sensordata)]
        row = qpos.strides[0]
        if qvel.strides == qpos.strides and qvel.ctypes.data == qpos.ctypes.data + self.nq * qpos.itemsize:
            state = np.lib.stride_tricks.as_strided(qpos, (len(qpos), self.nq + self.nv),
                                                    (row, qpos.itemsize), writeable=False)
            return [(obs[:, :self.sensor], state), *pairs]
        return [(obs[:, :self.nq], qpos), (obs[:, self.qvel:self.sensor], qvel), *pairs]


def compile_gains(program: Program, params: BatchParams, biped: Biped, layout: Layout) -> np.ndarray:
    """(n, P, L + H, width) matrices K with controls = K[sim, phase] @ observation row, before limits; L
    is the number of leg channels (6 planar, 12 in 3D), H the held joints' (their servos' rows)."""
    n, p = params.n_sim, program.n_phase
    m = n * p
    channels = program.channel_set
    n_tau = len(channels.legs)
    flat = lambda a: a.reshape(m, *a.shape[2:])  # noqa: E731  (sim, phase) -> one axis
    per_phase = lambda a: np.tile(a, (n,) + (1,) * (a.ndim - 1))  # noqa: E731
    hip_world = per_phase(program.hip_world)
    targets, stiffness, damping = control.linear_form(
        flat(params.kp), flat(params.kd), hip_world, per_phase(program.hip_stance),
        per_phase(program.stance_share), channels)
    gains = np.zeros((m, n_tau, layout.width))
    # Angles in the convention are sign * (qpos - offset): the law reads the model's qpos through them
    # (a free root's trunk angles: the columns derived from its quaternion).
    sign = biped.channel_sign
    gains[:, :, biped.angle_col] = -stiffness * sign
    gains[:, :, biped.rate_col] = -damping * sign
    # The balance offset cd (com - stance ankle) + cv com_v moves the world-frame hip targets, along x in
    # the sagittal plane and along y in the coronal plane.
    stance_ankle = biped.ankle_pos[per_phase(program.stance_side)]
    # on a moving ground (a treadmill) the velocity fed back is the centre of mass's against the belt
    # under the stance foot: in the belt's frame the law is the one on still ground
    stance = per_phase(program.stance_side)
    ground = None if biped.ground_dof is None else layout.qvel + biped.ground_dof[stance]
    sims = np.arange(m)
    feedback = {0: (params.cd, params.cv), 1: (params.cd_lateral, params.cv_lateral)}
    if channels.spatial:  # d and v along the heading target's forward and left (control.placement_axes)
        axes = control.placement_axes(flat(params.target)[:, channels.index("heading")])
    for plane in channels.planes:
        if plane.balance_axis is None:
            continue
        axis = plane.balance_axis
        hip_gain = np.einsum("mjc,mc->mj", targets[:, :, list(plane.hips)], hip_world)
        cd, cv = (flat(f)[:, None] for f in feedback[axis])
        if not channels.spatial:  # a planar body: along x, as it always was
            gains[:, :, layout.sensor + biped.com] += cd * hip_gain
            gains[sims, :, layout.sensor + stance_ankle] -= cd * hip_gain
            gains[:, :, layout.sensor + biped.com_vel] += cv * hip_gain
            if ground is not None:
                gains[sims, :, ground] -= cv * hip_gain
            continue
        for k, u in enumerate(axes[axis]):  # the x and y components of the plane's direction
            u = u[:, None]
            gains[:, :, layout.sensor + biped.com + k] += cd * u * hip_gain
            gains[sims, :, layout.sensor + stance_ankle + k] -= cd * u * hip_gain
            gains[:, :, layout.sensor + biped.com_vel + k] += cv * u * hip_gain
            if ground is not None and k == 0:  # the belts move along x
                gains[sims, :, ground] -= cv * u * hip_gain
    start = flat(params.target)
    gains[:, :, layout.one] = np.einsum("mjc,mc->mj", targets, start)
    gains[:, :, layout.blend] = np.einsum("mjc,mc->mj", targets, flat(params.target_next) - start)
    if biped.channel_offset.any():
        gains[:, :, layout.one] += stiffness @ (sign * biped.channel_offset)
    # Convention torques [N m] to the actuators' control values (gear, gain and axis sign).
    gains *= biped.ctrl_per_torque[None, :, None]
    return _with_held(gains.reshape(n, p, n_tau, layout.width), biped, layout)


def _with_held(gains: np.ndarray, biped: Biped, layout: Layout) -> np.ndarray:
    """(n, P, L + H, width) aligned: the leg channels' rows ``gains``, then the held joints' servos."""
    n, p, n_tau, width = gains.shape
    held = len(biped.held.ctrl)
    out = aligned_zeros((n, p, n_tau + held, width))
    out[:, :, :n_tau] = gains
    if held:
        out[:, :, n_tau:] = held_gains(biped, layout)
    return out


def held_gains(biped: Biped, layout: Layout) -> np.ndarray:
    """(H, width) rows of the held joints' PD servos, in control values: kp (target - q) - kd qdot on the
    model's own angles, the same in every phase (rows after the leg channels' in the gain matrix)."""
    held = biped.held
    rows = np.zeros((len(held.ctrl), layout.width))
    k = np.arange(len(held.ctrl))
    rows[k, held.qpos] = -held.kp
    rows[k, layout.qvel + held.dof] = -held.kd
    rows[k, layout.one] = held.kp * held.target
    return rows * held.ctrl_per_torque[:, None]


def has_blends(params: BatchParams) -> bool:
    """True if any phase of any simulation blends its targets (linear interpolation)."""
    return bool((params.target_next != params.target).any())
