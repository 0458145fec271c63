"""Static feasibility of a 3D body's key poses, on the bound MuJoCo model's own kinematics.

The casadi model of the transition checks is the planar chain; a 3D body gets the static checks here:
the swing foot above the ground with the stance sole flat on it, and a held pose's centre of mass over
the support polygon of the planted soles (joint ranges are the semantic checks'). The key pose is put on
the model exactly as the interpreter reads it (fsmtool.body.played.joint_pose, channel signs and offsets),
so nothing here is a second model.
"""

from __future__ import annotations

import numpy as np

from fsmtool.body.played import Phase, joint_pose, legs_of
from fsmtool.check.feasibility.limits import Limits, figure
from fsmtool.findings import Finding, error, locate
from fsmtool.spec.machine import Exit, Machine, Stance


def check_spatial_poses(machine: Machine, limits: Limits) -> list[Finding]:
    """Findings of every key pose of a machine on a 3D body, as played on either side."""
    from fsmtool.body import body_of

    biped = body_of(machine).biped
    findings: list[Finding] = []
    for index, state in enumerate(machine.states):
        stances = [state.stance] + ([state.stance.mirrored()] if machine.symmetric and
                                    state.stance is not Stance.BOTH else [])
        for stance in stances:
            found = _pose_findings(biped, machine, Phase(index, state, stance), limits)
            findings += found
            if found:
                break  # one side says enough
    return findings


def sole_corners(biped, data, side: int) -> np.ndarray:
    """(4, 3) [m] the lowest four corners of a foot's box geoms (the sole), world frame."""
    model = biped.model
    corners = []
    for g in np.flatnonzero(model.geom_bodyid == biped.foot_bodies[side]):
        half = model.geom_size[g]
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
        local = signs * half
        corners.append(data.geom_xpos[g] + local @ data.geom_xmat[g].reshape(3, 3).T)
    points = np.concatenate(corners)
    return points[np.argsort(points[:, 2])[:4]]


def posed_data(biped, pose: dict[str, float]):
    """MjData with the key pose set on the joints (root at the origin) and its kinematics computed."""
    import mujoco

    data = mujoco.MjData(biped.model)
    for name, value in pose.items():
        c = biped.channel_set.index(name)
        data.qpos[biped.channel_qpos[c]] = biped.channel_offset[c] + biped.channel_sign[c] * value
    mujoco.mj_kinematics(biped.model, data)
    mujoco.mj_comPos(biped.model, data)
    return data


def _pose_findings(biped, machine: Machine, phase: Phase, limits: Limits) -> list[Finding]:
    data = posed_data(biped, joint_pose(phase.state, phase.stance, spatial=True))
    stance, swing = legs_of(phase.stance)
    planted = [0, 1] if swing < 0 else [stance]
    soles = {side: sole_corners(biped, data, side) for side in (0, 1)}
    ground = min(float(soles[side][:, 2].min()) for side in planted)  # the planted soles rest on z = 0
    name, out = f"state {phase.label}", []
    base = f"/states/{phase.index}/targets"
    if swing >= 0:
        gap = float(soles[swing][:, 2].min()) - ground
        if gap < -limits.ground_tolerance:
            out.append(error(f"{name}: key pose puts the swing foot {figure(-gap, 3)} m below the ground "
                             "while the stance foot is planted flat "
                             f"(tolerance {limits.ground_tolerance:g} m)",
                             "feasibility.swing-foot-below-ground", locate(machine.source, base)))
    if phase.state.exit == Exit.NEVER:
        support = np.concatenate([soles[side][:, :2] for side in planted])
        com = np.array(data.subtree_com[biped.root_body][:2])
        outside = _outside(support, com)
        if outside > limits.support_margin:
            out.append(error(f"{name}: held pose puts the centre of mass {figure(outside, 3)} m outside the "
                             "support polygon of the planted soles "
                             f"(CoM at x = {com[0]:+.3f}, y = {com[1]:+.3f} m); "
                             "the pose falls", "feasibility.com-outside-support",
                             locate(machine.source, base)))
    return out


def _outside(points: np.ndarray, p: np.ndarray) -> float:
    """[m] how far ``p`` lies outside the convex hull of 2D ``points`` (<= 0 inside)."""
    hull = _hull(points)
    worst = -np.inf
    for a, b in zip(hull, np.roll(hull, -1, axis=0), strict=True):
        edge = b - a
        normal = np.array([edge[1], -edge[0]]) / max(np.linalg.norm(edge), 1e-12)  # outward (hull is CCW)
        worst = max(worst, float(normal @ (p - a)))
    return worst


def _hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull (Andrew's monotone chain)."""
    pts = sorted(map(tuple, np.round(points, 12)))
    cross = lambda o, a, b: (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])  # noqa: E731
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])
