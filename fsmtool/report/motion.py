"""A run's motion for other tools (simulate --export): the recorded qpos at a fixed rate and the biped's
bodies placed by MuJoCo's forward kinematics, what fsmtool/report/export.py writes as glTF, BVH and .mot."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

EXPORT_FPS = 50  # [1/s] frames per second asked for (0.02 s: whole steps of 0.5, 1 and 2 ms); the rate is
# a whole number of control steps


@dataclass(frozen=True)
class Motion:
    """The biped's motion at a fixed rate: its bodies (the tree under the root body) and their poses."""

    model: object  # the mujoco.MjModel the run was simulated on
    bodies: tuple[int, ...]  # body ids of the biped, parents before children
    time: np.ndarray  # (F,) [s] each frame's time, exactly a recorded step's
    qpos: np.ndarray  # (F, nq) the recorded state of each frame
    xpos: np.ndarray  # (F, B, 3) [m] each body's origin in the world, by forward kinematics
    xquat: np.ndarray  # (F, B, 4) each body's orientation (w, x, y, z), by forward kinematics

    @property
    def frame_time(self) -> float:
        """[s] between frames."""
        return float(self.time[1] - self.time[0]) if self.time.size > 1 else 1.0 / EXPORT_FPS

    def joints(self, body: int) -> list[int]:
        """The joints of ``body``, in the model's order (the order MuJoCo composes their motion in)."""
        first, count = int(self.model.body_jntadr[body]), int(self.model.body_jntnum[body])
        return list(range(first, first + count)) if first >= 0 else []

    def angle(self, joint: int) -> np.ndarray:
        """(F,) [rad] hinge ``joint``'s angle from its reference position in every frame."""
        address = int(self.model.jnt_qposadr[joint])
        return self.qpos[:, address] - float(self.model.qpos0[address])


def biped_bodies(model, root: int) -> tuple[int, ...]:
    """The root body and every body under it, parents first (MuJoCo numbers a parent before its children)."""
    inside = {root}
    for body in range(root + 1, model.nbody):
        if int(model.body_parentid[body]) in inside:
            inside.add(body)
    return tuple(sorted(inside))


def motion_of(run, fps: float = EXPORT_FPS) -> Motion:
    """The recorded ``run``'s motion every whole number of control steps nearest 1/``fps`` s."""
    import mujoco

    model, ts = run.world.model, run.timeseries
    time, qpos = np.asarray(ts["time"], float), np.asarray(ts["qpos"], float)
    dt = float(time[1] - time[0]) if time.size > 1 else 1.0 / fps
    every = max(1, round(1.0 / (fps * dt)))
    rows = np.arange(0, time.size, every)
    bodies = biped_bodies(model, int(run.biped.root_body))
    data = mujoco.MjData(model)
    xpos, xquat = np.zeros((rows.size, len(bodies), 3)), np.zeros((rows.size, len(bodies), 4))
    for k, row in enumerate(rows):
        data.qpos[:] = qpos[row]
        mujoco.mj_kinematics(model, data)
        xpos[k], xquat[k] = data.xpos[list(bodies)], data.xquat[list(bodies)]
    return Motion(model, bodies, time[rows], qpos[rows], xpos, xquat)
