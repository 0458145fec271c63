"""The biped with its stance foot planted flat: reduced coordinates, inverse dynamics, feet and CoM."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.check.feasibility.kinematics import SIDES, SymbolicModel

BOTH = "both"  # double support: both legs move alike, both feet planted at the same place (planar)


@dataclass(frozen=True)
class Planted:
    """The model with ``mode``'s foot (or both feet) planted flat, its sole on the ground z = 0.

    Reduced coordinates r: the six leg joints (hip, knee, ankle left, then right) in single support;
    in double support the three joints both legs share. The root (x, z, pitch) follows from the planted
    foot, so every r is a configuration with that foot flat and fixed.
    """

    mode: str  # "l", "r" or BOTH
    names: tuple[str, ...]  # joint name of each reduced coordinate (the left leg's in double support)
    qpos: tuple[tuple[int, ...], ...]  # qpos indices each reduced coordinate drives
    lower: np.ndarray  # [rad]
    upper: np.ndarray  # [rad]
    torque: np.ndarray  # [N m] per-joint actuator limit of each reduced coordinate
    free_torque: tuple[int, ...]  # the planted legs' knees and ankles: not limited in motion (see below)
    ankles: tuple[int, ...]  # the planted ankles: not limited even at rest
    support: tuple[float, float]  # [m] x range of the planted sole (heel, toe) in the world
    full: object  # Function r -> q (full configuration)
    inverse: object  # Function (r, v, a) -> joint torques per reduced coordinate [N m] (per leg in BOTH)
    swing_sole: object  # Function r -> (x; z) of the free foot's sole corners [m]; empty in BOTH
    com: object  # Function r -> centre of mass (3) [m]
    torso: object  # Function r -> torso pitch [rad]


def build_planted(sym: SymbolicModel, mode: str) -> Planted:
    """Reduce ``sym`` to the configurations with ``mode``'s foot (or both feet) planted flat at the origin."""
    import casadi as ca

    qpos, names, anchor_leg = _reduced_coordinates(sym.legs, mode)
    n = len(qpos)
    r = ca.SX.sym("r", n)
    v = ca.SX.sym("v", n)
    a = ca.SX.sym("a", n)
    q = _planted_configuration(sym, qpos, anchor_leg, r)
    tau = _reduced_inverse(sym, q, r, v, a)
    if mode == BOTH:
        tau = tau / 2  # two identical legs in the same place share the load equally
    outs = sym.frames(q)
    free_torque, ankles = _free_torques(sym.legs, qpos, mode)
    return Planted(
        mode=mode,
        names=names,
        qpos=qpos,
        lower=np.array([max(sym.lower[i] for i in idx) for idx in qpos]),
        upper=np.array([min(sym.upper[i] for i in idx) for idx in qpos]),
        torque=np.array([min(sym.torque[i] for i in idx) for idx in qpos]),
        free_torque=free_torque,
        ankles=ankles,
        support=(float(np.min(anchor_leg.sole[:, 0])), float(np.max(anchor_leg.sole[:, 0]))),
        full=ca.Function("full", [r], [q]),
        inverse=ca.Function("inverse", [r, v, a], [tau]),
        swing_sole=ca.Function("swing_sole", [r], [_swing_sole(sym.legs, mode, outs)]),
        com=ca.Function("com", [r], [outs[4]]),
        torso=ca.Function("torso", [r], [q[sym.root[2]]]),
    )


def _reduced_coordinates(legs: dict, mode: str):
    """The qpos indices each reduced coordinate drives, their joint names, and the leg planted at the
    origin (the left one in double support, where both legs share three coordinates)."""
    if mode == BOTH:
        qpos = tuple((legs["l"].joints[k], legs["r"].joints[k]) for k in range(3))
        return qpos, legs["l"].names, legs["l"]
    qpos = tuple((i,) for side in SIDES for i in legs[side].joints)
    return qpos, legs["l"].names + legs["r"].names, legs[mode]


def _planted_configuration(sym: SymbolicModel, qpos, anchor_leg, r):
    """The full configuration q (casadi SX) of reduced coordinates ``r``: the leg joints from r, the root
    (x, z, pitch) where ``anchor_leg``'s foot lies flat, its sole on z = 0 and its origin at x = 0."""
    import casadi as ca

    q = ca.SX.zeros(sym.nq)
    for k, indices in enumerate(qpos):
        for i in indices:
            q[i] = r[k]
    ix, iz, ipitch = sym.root
    # All hinge axes are the root pitch axis (checked when built): the foot's world pitch is the sum.
    q[ipitch] = -sum(q[i] for i in anchor_leg.joints)
    side_index = 0 if anchor_leg.side == "l" else 2
    origin = sym.frames(q)[side_index]  # [m] the foot's origin with the root at x = z = 0
    height = -float(np.min(anchor_leg.sole[:, 2]))  # the ankle sits this high when the sole is on z = 0
    q[ix] = -origin[0]
    q[iz] = height - origin[2]
    return q


def _reduced_inverse(sym: SymbolicModel, q, r, v, a):
    """[N m] the torque of each reduced coordinate at rates ``v`` and accelerations ``a`` of ``r``."""
    import casadi as ca

    jac = ca.jacobian(q, r)
    qd = jac @ v
    qdd = jac @ a + ca.jacobian(qd, r) @ v
    # d'Alembert in the reduced coordinates: the planted foot's reaction does no virtual work along
    # them, so each coordinate's torque is the model's generalised force M qdd + h projected on it.
    return jac.T @ (sym.mass_matrix(q) @ qdd + sym.bias(q, qd))


def _swing_sole(legs: dict, mode: str, outs):
    """(x; z) [m] of the free foot's sole corners, from the frames ``outs`` of sym.frames; (2, 0) in
    double support, where no foot is free."""
    import casadi as ca

    if mode == BOTH:
        return ca.SX.zeros(2, 0)
    other = "r" if mode == "l" else "l"
    pos, rot = (outs[2], outs[3]) if other == "r" else (outs[0], outs[1])
    pts = [pos + rot @ corner for corner in legs[other].sole]
    return ca.vertcat(ca.horzcat(*[p[0] for p in pts]), ca.horzcat(*[p[2] for p in pts]))


def _free_torques(legs: dict, qpos, mode: str) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """The reduced coordinates whose torque is not limited in motion (the planted knees and ankles), and
    of those the planted ankles, not limited even at rest."""
    # A bolted foot would let the stance ankle hold the whole body like a flagpole; a real one rolls long
    # before its motor saturates, and a gait falls forward over it instead. Its torque is left free.
    # The planted knee carries the body as it vaults over the stance foot, an inverted pendulum driven by
    # momentum and gravity that a motion starting from rest cannot see: it would have to start the whole
    # body moving. Both are left free here; held poses check them at rest (static.py).
    planted_legs = SIDES if mode == BOTH else (mode,)
    carrying = {legs[side].joints[k] for side in planted_legs for k in (1, 2)}
    free_torque = tuple(k for k, idx in enumerate(qpos) if set(idx) & carrying)
    ankles = tuple(k for k in free_torque if set(qpos[k]) & {legs[side].joints[2] for side in planted_legs})
    return free_torque, ankles
