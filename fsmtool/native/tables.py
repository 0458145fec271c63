"""The arrays the C step reads and writes: the compiled tables of a run and the per-simulation state rows.

Every table comes from the modules that define it (fsm.tables, feedback.compile_gains through Setup,
metrics' fall rules, the Biped's indices), laid out in the order the extension names them
(``_step.SCALARS``, ``REALS``, ``POINTERS``), so the C side has no copy of a rule, only of indices.
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np

from fsmtool.errors import FsmtoolError
from fsmtool.sim import falls, fsm, metrics
from fsmtool.sim.feedback import aligned_zeros, has_blends


def _lines(n: int, width: int, dtype=np.float64) -> np.ndarray:
    """(n, width) zeros, each row on whole 64-byte cache lines of its own (step.c says why)."""
    return aligned_zeros((n, -(-width // 8) * 8)).view(dtype)[:, :width]


class State:
    """Per-simulation rows the C step keeps between control steps (Python owns the memory)."""

    def __init__(self, run) -> None:
        from fsmtool.native import _step

        self.step = _step
        n, clocks = run.n, run.clocks
        self.n_tau = run.every_gain.shape[2]  # leg torques (6 planar, 12 in 3D) and held joints' servos
        self.n_effort = len(run.biped.channel_set.legs)  # the effort integral's: the leg channels
        self.icol = {name: k for k, name in enumerate(_step.ICOLS)}
        self.istate = _lines(n, len(_step.ICOLS), np.int64)
        self.dstate = _lines(n, _step.D_COLS)
        columns = {"phase": clocks.phase, "entry_step": clocks.entry_step,
                   "touch_foot": clocks.touch_index % fsm.FEET_COLUMNS,
                   "feet0": run.metrics.prev_feet[:, 0], "feet1": run.metrics.prev_feet[:, 1]}
        for name, values in columns.items():
            self.istate[:, self.icol[name]] = values
        self.istate[:, self.icol["stop_step"]] = -1
        for k, name in enumerate(("entry_time", "segment_start", "duration", "deadline", "due_time", "wake")):
            self.dstate[:, k] = getattr(clocks, name)
        self.prevsens = _lines(n, run.sensordata.shape[1])
        self.prevsens[:] = run.sensordata
        self.obs = aligned_zeros(run.obs.shape)
        self.obs[:] = run.obs
        self.log_count = _lines(1, 1, np.int64)[0]  # each thread adds to it: a line of its own
        self.fall_state = np.zeros_like(run.sims.state)  # a fallen simulation's state at its fall

    @property
    def status(self) -> np.ndarray:
        return self.istate[:, self.icol["status"]]

    @property
    def stop_step(self) -> np.ndarray:
        return self.istate[:, self.icol["stop_step"]]

    def effort(self) -> np.ndarray:
        """(n, L) the effort integral so far (|joint velocity| summed over control steps), per leg channel."""
        total, block, legs = self.step.D_EFF_TOTAL, self.step.D_EFF_BLOCK, self.n_effort
        return self.dstate[:, total:total + legs] + self.dstate[:, block:block + legs]

    def allocate_log(self, capacity: int) -> None:
        self.log_capacity = capacity
        self.log = np.zeros((capacity, self.step.LOG_COLS), np.int64)
        self.log_com = np.zeros(capacity)

    def log_rows(self, keep: np.ndarray | None = None) -> np.ndarray:
        """(m, 5) this chunk's log: step, sim, kind, value, the centre of mass x as float64 bits."""
        count = int(self.log_count[0])
        rows = np.concatenate([self.log[:count], self.log_com[:count].view(np.int64)[:, None]], axis=1)
        return rows if keep is None else rows[keep[rows[:, 1]]]

    @staticmethod
    def log_com_of(rows: np.ndarray) -> np.ndarray:
        return np.ascontiguousarray(rows[:, 4]).view(np.float64)

    def _arrays(self):
        return self.istate, self.dstate, self.prevsens, self.obs

    def snapshot(self, sims) -> Snapshot:
        return Snapshot(sims.state.copy(), sims.warning.copy(), tuple(a.copy() for a in self._arrays()))

    def put_rows(self, sims: np.ndarray, rows: tuple) -> None:
        for a, values in zip(self._arrays(), rows, strict=True):
            a[sims] = values

    def restore(self, before: Snapshot, sims: np.ndarray, batch) -> None:
        """Simulations ``sims`` back to the snapshot: their batch state rows and their C step rows."""
        batch.state[sims] = before.state[sims]
        self.put_rows(sims, tuple(a[sims] for a in before.arrays))


@dataclass
class Snapshot:
    state: np.ndarray
    warning: np.ndarray
    arrays: tuple


@dataclass
class Tables:
    scalars: dict
    reals: dict
    arrays: dict

    def packed(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(scalars, reals, pointers) in the extension's order; the arrays stay referenced here."""
        from fsmtool.native import _step

        scalars = np.array([int(self.scalars[k]) for k in _step.SCALARS], np.int64)
        reals = np.array([float(self.reals[k]) for k in _step.REALS], np.float64)
        pointers = np.array([_address(self.arrays.get(k)) for k in _step.POINTERS], np.uint64)
        return scalars, reals, pointers

    def record(self) -> tuple:
        return tuple(self.arrays[k] for k in ("rec_obs", "rec_phase", "rec_tau", "rec_blend"))


def _address(value) -> int:
    """A table's address: an array's data, a function's address as it is, 0 for none."""
    if value is None:
        return 0
    return value if isinstance(value, int) else value.ctypes.data


@cache
def get_state_address() -> int:
    """The address of MuJoCo's mj_getState in the libmujoco the mujoco package has loaded."""
    import mujoco

    libraries = sorted(Path(mujoco.__file__).parent.glob("libmujoco.so*"))
    if not libraries:
        raise FileNotFoundError(f"no libmujoco.so beside {mujoco.__file__}")
    return ctypes.cast(ctypes.CDLL(str(libraries[0])).mj_getState, ctypes.c_void_p).value


def nonzero_columns(rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For each (..., k, width) stack of rows: the columns where any row is not 0, ascending, padded with
    column 0, as (m, width); and their counts (m,). The C step sums a finite row over these only."""
    nonzero = (rows != 0).any(axis=-2).reshape(-1, rows.shape[-1])
    counts = nonzero.sum(axis=1)
    first = np.argsort(~nonzero, axis=1, kind="stable")  # the nonzero columns first, each group in order
    return _i64(np.where(np.arange(rows.shape[-1]) < counts[:, None], first, 0)), _i64(counts)


def _i64(values) -> np.ndarray:
    return np.ascontiguousarray(values, dtype=np.int64)


def _f64(values) -> np.ndarray:
    return np.ascontiguousarray(values, dtype=np.float64)


def build(run, state: State, token: float, nforward: int, chunk: int) -> Tables:
    """The tables of ``run`` (a fsmtool.sim.setup.Setup) for the C step."""
    signature = _state_signature(run.model, state)
    state.allocate_log(2 * run.n * chunk + 16)  # at most one transition and one contact change per step
    roll = _roll_channel(run.biped)
    return Tables(_scalars(run, state, signature, nforward, roll), _reals(run, token, roll),
                  _pointers(run, state))


def _state_signature(model, state: State) -> int:
    """The mjtState signature of a mujoco.batch state row, checked against the rows ``state`` keeps."""
    import mujoco

    signature = int(mujoco.mjtState.mjSTATE_INTEGRATION)  # what a mujoco.batch state row holds
    if mujoco.mj_stateSize(model, signature) != state.fall_state.shape[1]:
        raise FsmtoolError(f"the batch's state rows hold {state.fall_state.shape[1]} numbers, "
                           f"mjSTATE_INTEGRATION {mujoco.mj_stateSize(model, signature)}")
    return signature


def _roll_channel(biped) -> int | None:
    """The torso roll's channel of a 3D body (its roll is a fall too); None on a planar one."""
    channels = biped.channel_set
    return channels.index("torso_roll") if channels.spatial else None


def _pointers(run, state: State) -> dict:
    """The extension's POINTERS by name: the compiled tables, the state rows, the log and the recording
    (None for a table the run does not use)."""
    program, params, biped, layout, acc = run.program, run.params, run.biped, run.layout, run.metrics
    rules = fsm.tables(program)
    record = bool(run.options.record)
    gain_cols, gain_ncols = nonzero_columns(run.every_gain)
    rule_cols, rule_ncols = nonzero_columns(acc.rules.T[:, None, :])
    shape = (run.n_control, run.n) if record else (0, run.n)
    n_tau = run.every_gain.shape[2]  # leg torques (6 planar, 12 in 3D), then the held joints' servos
    arrays = {
        "gains": _f64(run.every_gain), "durations": _f64(params.duration),
        **{k: _i64(rules[k]) for k in ("successor", "segment", "touch_foot", "timed", "never", "cycle_end",
                                       "ramped", "seg_immediate", "seg_first")},
        **{k: _f64(rules[k]) for k in ("seg_end", "seg_duration_ramp", "seg_gain_ramp")},
        "rules": _f64(acc.rules.T), "rule_bounds": _f64(acc.bounds),
        "leg_ctrl": _i64(biped.drive_ctrl), "ctrl_low": _f64(biped.drive_low),
        "ctrl_high": _f64(biped.drive_high),
        "foot_col": _i64(biped.foot_contact),
        "effort_col": _i64(np.sort(biped.channel_dof[list(biped.channel_set.legs)]) + layout.qvel),
        "nonfoot_col": _i64(layout.sensor + np.asarray(biped.nonfoot_contact, np.int64)),
        "ankle_z_col": _i64(layout.sensor + biped.ankle_pos + 2),
        "istate": state.istate, "dstate": state.dstate, "prevsens": state.prevsens, "obs": state.obs,
        "log": state.log, "log_com": state.log_com, "log_count": state.log_count,
        "fall_state": state.fall_state, "get_state": get_state_address(),
        "gain_cols": gain_cols, "gain_ncols": gain_ncols, "rule_cols": rule_cols, "rule_ncols": rule_ncols,
        "rec_obs": np.zeros((*shape, layout.width)), "rec_tau": np.zeros((*shape, n_tau)),
        "rec_phase": np.zeros(shape, np.int64), "rec_blend": np.zeros(shape),
        "free_rest": _free_rest(biped),
    }
    if not record:
        for key in ("rec_obs", "rec_tau", "rec_phase", "rec_blend"):
            arrays[key] = None
    if not len(biped.nonfoot_contact):
        arrays["nonfoot_col"] = None
    return arrays


def _scalars(run, state: State, signature: int, nforward: int, roll: int | None) -> dict:
    """The extension's SCALARS by name: sizes, switches, qpos and observation indices."""
    program, biped, layout, acc, model = run.program, run.biped, run.layout, run.metrics, run.model
    return {
        "n": run.n, "P": program.n_phase, "S": len(program.seg_end), "width": layout.width, "nq": model.nq,
        "nv": model.nv, "nsens": model.nsensordata, "nu": model.nu, "k": run.k, "nforward": nforward,
        "n_control": run.n_control, "n_rule": acc.rules.shape[1], "n_nonfoot": len(biped.nonfoot_contact),
        "has_blends": has_blends(run.params), "ramps": fsm.has_ramps(program), "clip": run.clip,
        "record": bool(run.options.record), "log_capacity": state.log_capacity,
        "pitch_qpos": biped.angle_col[0], "height_qpos": biped.root_z, "effort_ring": metrics.EFFORT_RING,
        "com_col": layout.sensor + biped.com, "nstate": state.fall_state.shape[1], "state_sig": signature,
        "prevsens_stride": state.prevsens.strides[0] // state.prevsens.itemsize,
        "n_tau": run.every_gain.shape[2], "roll_qpos": biped.angle_col[roll] if roll is not None else -1,
        "n_effort": state.n_effort, **_free_columns(biped, layout),
    }


def _free_rest(biped) -> np.ndarray | None:
    """A free root's rest orientation as step.c reads it: its conjugate quaternion, then its matrix."""
    if biped.free_root is None:
        return None
    from fsmtool.body import free

    rest = np.asarray(biped.free_rest)
    return _f64(np.concatenate([rest * [1.0, -1.0, -1.0, -1.0], free.matrix(rest).ravel()]))


def _free_columns(biped, layout) -> dict:
    """A free root's quaternion, angular velocity and derived columns in the row (-1: a jointed root)."""
    if biped.free_root is None:
        return {"free_quat": -1, "free_omega": -1, "free_col": -1}
    quat, omega, column = biped.free_root
    return {"free_quat": quat, "free_omega": layout.qvel + omega, "free_col": column}


def _reals(run, token: float, roll: int | None) -> dict:
    """The extension's REALS by name: the control step and time tolerance [s], the run's token, and what
    the fall rules read: the torso's pitch and roll, the hips' height [m] and the bounds [m, rad]."""
    biped = run.biped
    forward, up = biped.hip_lever  # [m] from the pitch axis to the hips, torso upright
    return {
        "dt": run.dt, "time_tolerance": fsm.TIME_TOLERANCE, "token": token,
        "pitch_sign": biped.channel_sign[0], "pitch_offset": biped.channel_offset[0],
        "height_qpos0": biped.root_z0, "hip_height": biped.hip_height, "lever_forward": forward,
        "lever_up": up, "fall_hip": run.metrics.fall_hip, "fall_pitch": falls.FALL_TORSO_PITCH,
        "roll_sign": biped.channel_sign[roll] if roll is not None else 1.0,
        "roll_offset": biped.channel_offset[roll] if roll is not None else 0.0,
    }
