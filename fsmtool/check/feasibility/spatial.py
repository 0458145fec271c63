"""Static feasibility of a 3D body's key poses, on the bound MuJoCo model's own kinematics.

The casadi model of the transition checks is the planar chain; a 3D body gets the static checks here:
the swing foot above the ground with the stance sole flat on it, and a held pose's centre of mass over
the support polygon of the planted soles, read from their real geometry (joint ranges are the semantic
checks'). The key pose is put on
the model exactly as the interpreter reads it (fsmtool.body.played.joint_pose, channel signs and offsets),
so nothing here is a second model.
"""

from __future__ import annotations

import numpy as np

from fsmtool.body.ground import lowest_points
from fsmtool.body.played import Phase, joint_pose, legs_of
from fsmtool.check.feasibility.limits import Limits, figure
from fsmtool.findings import Finding, error, locate
from fsmtool.spec.machine import Exit, Machine, Stance


def check_spatial_poses(machine: Machine, limits: Limits) -> list[Finding]:
    """Findings of every key pose of a machine on a 3D body, as played on either side."""
    from fsmtool.body import body_of
    from fsmtool.errors import ModelError
    from fsmtool.findings import Severity

    biped = body_of(machine).biped
    findings: list[Finding] = []
    for index, state in enumerate(machine.states):
        stances = [state.stance] + ([state.stance.mirrored()] if machine.symmetric and
                                    state.stance is not Stance.BOTH else [])
        for stance in stances:
            try:
                found = _pose_findings(biped, machine, Phase(index, state, stance), limits)
            except ModelError as exc:
                where = locate(machine.source, "/model")
                return [Finding(Severity.ERROR, str(exc), "feasibility.model", where)]
            findings += found
            if found:
                break  # one side says enough
    return findings


# A sole point counts as touching the ground within this of the foot's lowest point: the stance foot
# is laid flat by the key pose's rule, so its contacts are level to round-off; a tilted one touches on
# its lowest edge or corner only.
CONTACT_SLACK = 1e-3  # [m]


def sole_points(biped, data, side: int) -> np.ndarray:
    """(k, 3) [m] where a foot can meet the floor, world frame: the lowest points of each of its colliding
    geoms (a box's face, a capsule's contact line, a sphere's point, a cylinder's rim, an ellipsoid's
    point, a mesh's lowest hull vertices), those within CONTACT_SLACK of the foot's lowest."""
    model = biped.model
    points = []
    for g in np.flatnonzero(model.geom_bodyid == biped.foot_bodies[side]):
        if model.geom_contype[g] == 0 and model.geom_conaffinity[g] == 0:
            continue  # a visual geom: it collides with nothing
        points.append(lowest_points(model, data, int(g)))
    if not points:
        import mujoco

        from fsmtool.errors import ModelError

        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, int(biped.foot_bodies[side]))
        raise ModelError(f"foot body {name!r} has no geom that collides: no sole to stand on")
    cloud = np.concatenate(points)
    return cloud[cloud[:, 2] <= cloud[:, 2].min() + CONTACT_SLACK]


def posed_data(biped, pose: dict[str, float]):
    """MjData with the key pose set on the joints (root at the origin) and its kinematics computed."""
    import mujoco

    data = mujoco.MjData(biped.model)
    qpos = data.qpos[None].copy()
    biped.set_pose(qpos, pose)  # a free root's trunk angles as its quaternion
    data.qpos[:] = qpos[0]
    mujoco.mj_kinematics(biped.model, data)
    mujoco.mj_comPos(biped.model, data)
    return data


def _pose_findings(biped, machine: Machine, phase: Phase, limits: Limits) -> list[Finding]:
    data = posed_data(biped, joint_pose(phase.state, phase.stance, spatial=True))
    stance, swing = legs_of(phase.stance)
    planted = [0, 1] if swing < 0 else [stance]
    soles = {side: sole_points(biped, data, side) for side in (0, 1)}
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
        support = np.concatenate([soles[side][soles[side][:, 2] <= ground + CONTACT_SLACK, :2]
                                  for side in planted])
        com = np.array(data.subtree_com[biped.root_body][:2])
        outside, towards = _outside(support, com)
        if outside > limits.support_margin:
            low, high = support.min(axis=0), support.max(axis=0)
            out.append(error(f"{name}: held pose puts the centre of mass {figure(outside, 3)} m outside the "
                             f"support polygon of the planted soles, {towards} "
                             f"(CoM at x = {com[0]:+.3f}, y = {com[1]:+.3f} m; support from x = "
                             f"{low[0]:+.3f} to {high[0]:+.3f} m, y = {low[1]:+.3f} to {high[1]:+.3f} m); "
                             f"the pose falls {towards}", "feasibility.com-outside-support",
                             locate(machine.source, base)))
    return out


def _outside(points: np.ndarray, p: np.ndarray) -> tuple[float, str]:
    """[m] how far ``p`` lies outside the convex hull of 2D ``points`` (<= 0 inside), and which way.

    A hull of two points (one capsule's contact line) or one (a sphere's) has no inside: the distance
    to it is how far outside.
    """
    hull = _hull(points)
    if len(hull) == 0:  # every point the same (one sphere)
        hull = points[:1]
    if len(hull) < 3:
        a, b = hull[0], hull[-1]
        edge = b - a
        t = float(np.clip((p - a) @ edge / max(float(edge @ edge), 1e-24), 0.0, 1.0))
        gap = p - (a + t * edge)
        return float(np.linalg.norm(gap)), _direction(gap)
    worst, towards = -np.inf, "forward"
    for a, b in zip(hull, np.roll(hull, -1, axis=0), strict=True):
        edge = b - a
        normal = np.array([edge[1], -edge[0]]) / max(np.linalg.norm(edge), 1e-12)  # outward (hull is CCW)
        distance = float(normal @ (p - a))
        if distance > worst:
            worst, towards = distance, _direction(normal)
    return worst, towards


def _direction(vector: np.ndarray) -> str:
    """The body's way (+x forward, +y left) a horizontal vector points most along."""
    x, y = vector
    if abs(x) >= abs(y):
        return "forward" if x > 0 else "backward"
    return "to the left" if y > 0 else "to the right"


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
