"""Joint moments and powers by inverse dynamics, and each foot's ground reaction force, from a recorded
run's states (MuJoCo's ``mj_inverse`` on the recorded qpos and qvel, qacc by finite differences).

The net joint moment is what a gait lab's inverse dynamics measures: the generalized force the joint's own
structures put on the segments. In MuJoCo that is the joint's component of ``qfrc_inverse`` (the actuator:
with the recording's qacc the integrator's own it equals the recorded torque, tests/test_gait_lab.py)
plus its passive force (springs, damping) and its joint-limit and friction-loss constraint forces, minus
what the motor's rotor inertia (``armature``) takes: ``tau_net = qfrc_inverse + qfrc_passive
+ J'f(non-contact rows) - armature qacc`` at the leg channels' dofs. Ground contacts and pushes are
external: they are not a joint's. The mass is the biped's (the root body's subtree: no ball). Where the
recording's qacc is not the integrator's (RK4, a coarser control step), ``mj_forward`` with the recorded
torques stands in for the inverse. MuJoCo is imported when the pass runs.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np

MAX_SAMPLES = 2500  # states evaluated a run (20 steady cycles of a walk at 0.5 ms are 3-6 ms apart)


@dataclass(frozen=True)
class Dynamics:
    """Inverse dynamics at S recorded states (``index`` into the recording), in fsmtool's signs."""

    index: np.ndarray  # (S,) recorded steps evaluated, ascending
    moment: np.ndarray  # (S, L) [N m] net joint moment of each leg channel (fsmtool's signs: + turns + way)
    power: np.ndarray  # (S, L) [W] joint power: moment times the channel's angular velocity (+ generation)
    actuator: np.ndarray  # (S, L) [N m] the joint component of qfrc_inverse alone (fsmtool's signs)
    grf: np.ndarray  # (S, 2, 3) [N] the ground's force on each foot (left, right), world frame
    ankle: np.ndarray  # (S, 2, 3) [m] each ankle's position (the body's ankle sites)
    mass: float  # [kg] the biped's
    weight: float  # [N] its weight, mass times |gravity|


def samples(spans: list[tuple[int, int]], marks, steps: int, limit: int = MAX_SAMPLES) -> np.ndarray:
    """The recorded steps to evaluate: those in ``spans`` ((start, end) inclusive), evenly decimated to at
    most about ``limit``, plus every index in ``marks`` (events), all below ``steps - 1`` (qacc needs the
    next step)."""
    inside = np.zeros(steps, bool)
    for start, end in spans:
        inside[start:end + 1] = True
    picked = np.flatnonzero(inside)
    if picked.size > limit:
        picked = picked[::-(-picked.size // limit)]
    picked = np.union1d(picked, np.asarray(list(marks), int))
    return picked[(picked >= 0) & (picked < steps - 1)].astype(int)


def _ankle_sites(model, biped) -> list[int]:
    """The site ids the body's ankle position sensors read."""
    import mujoco

    out = []
    for adr in np.asarray(biped.ankle_pos).tolist():
        sensor = int(np.flatnonzero(model.sensor_adr == adr)[0])
        if model.sensor_objtype[sensor] != mujoco.mjtObj.mjOBJ_SITE:
            raise ValueError(f"ankle sensor {sensor} reads no site")  # assemble.py always adds a site
        out.append(int(model.sensor_objid[sensor]))
    return out


class _FootForces:
    """The ground's force on each foot, from MuJoCo's contacts between a foot's geom and a world-body geom
    (floor, terrain): gathered state by state in plain Python (a handful of contacts each: numpy's per-call
    cost would be most of it), turned into world-frame vectors for all states at once."""

    def __init__(self, model, biped, states: int) -> None:
        foot_of_body = np.full(model.nbody, -1)
        foot_of_body[list(biped.foot_bodies)] = (0, 1)
        self.foot = foot_of_body[model.geom_bodyid].tolist()  # each geom's foot: 0 left, 1 right, -1 none
        self.ground = (model.geom_bodyid == 0).tolist()
        self.model, self.states = model, states
        self.local: list[np.ndarray] = []  # (6,) each contact's force on the foot, contact frame
        self.frame: list[np.ndarray] = []  # (9,) its frame
        self.where: list[tuple[int, int, float]] = []  # (state, foot, +1 / -1: the foot is geom 2 / 1)

    def add(self, row: int, data) -> None:
        import mujoco

        n = data.ncon
        if not n:
            return
        contact = data.contact
        frames = None
        for c, (a, b) in enumerate(contact.geom[:n].tolist()):
            if self.foot[b] >= 0 and self.ground[a]:
                side, sign = self.foot[b], 1.0  # MuJoCo's force is geom 1's on geom 2
            elif self.foot[a] >= 0 and self.ground[b]:
                side, sign = self.foot[a], -1.0
            else:
                continue
            frames = contact.frame[:n] if frames is None else frames
            force = np.zeros(6)
            mujoco.mj_contactForce(self.model, data, c, force)
            self.local.append(force)
            self.frame.append(frames[c].copy())  # MuJoCo's memory: the next state overwrites it
            self.where.append((row, side, sign))

    def world(self) -> np.ndarray:
        """(states, 2, 3) [N] each foot's ground force, world frame."""
        out = np.zeros((self.states, 2, 3))
        if self.where:
            where = np.array(self.where)
            frames = np.array(self.frame).reshape(-1, 3, 3)  # rows: normal, tangent 1, tangent 2
            push = np.einsum("kij,ki->kj", frames, np.array(self.local)[:, :3]) * where[:, 2:3]
            np.add.at(out, (where[:, 0].astype(int), where[:, 1].astype(int)), push)
        return out


def ankle_positions(biped, qpos: np.ndarray, steps: np.ndarray) -> np.ndarray:
    """(k, 2, 3) [m] both ankles' positions at the recorded ``steps`` of ``qpos`` (T, nq): the kinematics
    alone (a few microseconds a state), for the feet's placement at every heel strike of a run."""
    import mujoco

    model = biped.model
    data, sites = mujoco.MjData(model), _ankle_sites(model, biped)
    out = np.zeros((len(steps), 2, 3))
    for row, step in enumerate(np.asarray(steps, int).tolist()):
        data.qpos = qpos[step]
        mujoco.mj_kinematics(model, data)
        out[row] = data.site_xpos[sites]
    return out


def _discrete(model, dt: float) -> bool:
    """Whether finite differences of the recorded qvel are the integrator's own qacc: an Euler-family
    integrator (with MuJoCo's discrete inverse) and a control step of one physics step."""
    import mujoco

    euler = (mujoco.mjtIntegrator.mjINT_EULER, mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
             mujoco.mjtIntegrator.mjINT_IMPLICIT)
    return model.opt.integrator in euler and abs(dt - model.opt.timestep) <= 1e-9 * dt


def inverse_dynamics(biped, qpos: np.ndarray, qvel: np.ndarray, dt: float, index: np.ndarray,
                     torque: np.ndarray | None = None) -> Dynamics:
    """Joint moments, powers and foot forces at the recorded steps ``index`` of ``qpos`` (T, nq), ``qvel``
    (T, nv), recorded every ``dt`` [s] on ``biped`` (the Biped the run used: its model is the run's world).

    Where the recording's qacc is the integrator's (``_discrete``): ``mj_inverse``, pushes included. Else
    (RK4, a control step of several physics steps) with the recorded ``torque`` (T, L) [N m]: ``mj_forward``
    at each state with the torque applied, exact but for a push acting then (not recorded)."""
    import mujoco

    model = copy.copy(biped.model)  # the run's model is shared: its options stay as they are
    inverse = _discrete(model, dt) or torque is None
    if inverse and model.opt.integrator != mujoco.mjtIntegrator.mjINT_RK4:
        model.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_INVDISCRETE  # qacc as the integrator took it
    data = mujoco.MjData(model)
    legs = np.asarray(biped.channel_set.legs)
    dofs, signs = np.asarray(biped.channel_dof)[legs], np.asarray(biped.channel_sign)[legs]
    armature = model.dof_armature[dofs]
    sites = _ankle_sites(model, biped)
    s = index.size
    feet, ankle = _FootForces(model, biped, s), np.zeros((s, 2, 3))
    qacc = (qvel[index + 1] - qvel[index]) / dt
    ctrl = None if inverse else np.clip(np.asarray(torque)[index] * biped.ctrl_per_torque, biped.ctrl_low,
                                         biped.ctrl_high)
    generalized = np.zeros((s, 3, model.nv))  # the actuation, qfrc_passive, the joint constraints' J'f
    for row, step in enumerate(index.tolist()):
        data.qpos, data.qvel = qpos[step], qvel[step]
        if inverse:
            data.qacc = qacc[row]
            mujoco.mj_inverse(model, data)
            generalized[row, 0] = data.qfrc_inverse
        else:
            data.ctrl[biped.leg_ctrl] = ctrl[row]
            mujoco.mj_forward(model, data)
            generalized[row, 0], qacc[row] = data.qfrc_actuator, data.qacc
        generalized[row, 1] = data.qfrc_passive
        # MuJoCo orders the constraint rows equality, friction loss, limits, then contacts
        structural = data.ne + data.nf + data.nl
        if structural:
            rows = np.zeros(data.nefc)
            rows[:structural] = data.efc_force[:structural]
            mujoco.mj_mulJacTVec(model, data, generalized[row, 2], rows)
        feet.add(row, data)
        ankle[row] = data.site_xpos[sites]
    act = generalized[:, 0, dofs]
    net = generalized[:, :, dofs].sum(axis=1) - armature * qacc[:, dofs]
    velocity = qvel[index][:, dofs]
    mass = float(model.body_subtreemass[biped.root_body])
    weight = mass * float(np.linalg.norm(model.opt.gravity))
    return Dynamics(index=index, moment=signs * net, power=net * velocity, actuator=signs * act,
                    grf=feet.world(), ankle=ankle, mass=mass, weight=weight)
