"""What the video draws that the physics does not: each leg in its colour, pushes as arrows while they act.

The colours are set on a copy of the model made for rendering; the simulated model is never changed.
"""

from __future__ import annotations

import copy

import numpy as np

from fsmtool.report.colours import LEG, rgba
from fsmtool.spec.model import SIDE_NAMES
from fsmtool.spec.scenario import heading

ARROW_M_PER_N = 1 / 600  # [m/N] arrow length per newton of push: a 300 N push is 0.5 m long
ARROW_LENGTH = (0.2, 1.5)  # [m] shortest and longest arrow, so that any push is visible and on screen
ARROW_WIDTH = 0.06  # [m]
ARROW_RGBA = (0.85, 0.1, 0.1, 1.0)
# The video's cameras: side is the model's camera (the body layer's, tracking the centre of mass from the
# right of the walking direction: fsmtool/body/assemble.py); the others are free cameras aimed at the
# centre of mass each frame, as (azimuth [deg], elevation [deg], distance [m]); follow turns with the
# biped's heading, behind it, so a side push is seen across the frame and not end-on.
CAMERAS = ("side", "front", "top", "follow")
DEFAULT_CAMERA = "side"
FREE_VIEWS = {"front": (180.0, -10.0, 4.0), "top": (90.0, -89.0, 5.0), "follow": (0.0, -15.0, 3.5)}


def leg_bodies(model, biped) -> dict[str, list[int]]:
    """Body ids of each leg: from its foot up to, not including, the body the root joints move."""
    out = {}
    for side, foot in zip(SIDE_NAMES, biped.foot_bodies, strict=True):  # both left first
        chain, body = [], int(foot)
        while body > 0 and body != biped.root_body:
            chain.append(body)
            body = int(model.body_parentid[body])
        out[side] = chain
    return out


def render_model(model, biped, width: int, height: int):
    """A copy of ``model`` for rendering: legs in their colours (LEG), an offscreen buffer of the size."""
    shown = copy.copy(model)  # MjModel's copy is deep: its arrays are the copy's own
    for side, bodies in leg_bodies(shown, biped).items():
        geoms = np.flatnonzero(np.isin(shown.geom_bodyid, bodies))
        shown.geom_matid[geoms] = -1  # a material's colour would win over the geom's
        shown.geom_rgba[geoms] = rgba(LEG[side])
    shown.vis.global_.offwidth = max(int(shown.vis.global_.offwidth), width)
    shown.vis.global_.offheight = max(int(shown.vis.global_.offheight), height)
    return shown


def arrow_ends(point: np.ndarray, force: float, angle: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Tail and head [m] of the arrow of a push of ``force`` [N] at ``point``: it ends there, pointing
    along the push's horizontal direction ``angle`` [deg] (0: +x); the camera projects it onto the view."""
    length = float(np.clip(abs(force) * ARROW_M_PER_N, *ARROW_LENGTH))
    along_x, along_y = heading(angle)
    head = np.asarray(point, float)
    tail = head - np.sign(force) * length * np.array([along_x, along_y, 0.0])
    return tail, head


def add_push_arrows(scene, data, pushes) -> int:
    """Append an arrow to ``scene`` per (body id, force, angle) in ``pushes``, at the body's centre of mass.

    Returns the number drawn (fewer when the scene has no room left).
    """
    import mujoco

    drawn = 0
    for body, force, angle in pushes:
        if scene.ngeom >= scene.maxgeom or force == 0:
            continue
        tail, head = arrow_ends(data.xipos[body], force, angle)
        geom = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_ARROW, np.zeros(3), np.zeros(3), np.eye(3).ravel(),
                            np.array(ARROW_RGBA, np.float32))
        mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_ARROW, ARROW_WIDTH, tail, head)
        scene.ngeom += 1
        drawn += 1
    return drawn


def camera_of(name: str, model_camera: str, root_body: int):
    """What ``mujoco.Renderer.update_scene`` takes as the camera for each frame: the model's camera
    ``model_camera`` for side, else ``aim(data)`` giving a free camera on the centre of mass of the tree
    under ``root_body``; UsageError naming the choices for another ``name``."""
    import math

    import mujoco

    from fsmtool.errors import UsageError

    if name == "side":
        return model_camera
    if name not in FREE_VIEWS:
        raise UsageError(f"--camera {name!r}: no such camera; choose one of {', '.join(CAMERAS)}")
    azimuth, elevation, distance = FREE_VIEWS[name]
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.elevation, camera.distance = elevation, distance

    def aim(data):
        camera.lookat[:] = data.subtree_com[root_body]
        turn = 0.0
        if name == "follow":  # the root body's heading: its x axis projected on the ground
            frame = data.xmat[root_body]
            turn = math.degrees(math.atan2(frame[3], frame[0]))
        camera.azimuth = azimuth + turn
        return camera

    return aim
