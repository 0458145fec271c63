"""Start noise: random offsets of the start pose, one seeded draw per simulation (``start_noise``)."""

from __future__ import annotations

from fsmtool.perturb.base import Effect
from fsmtool.spec.scenario import Scenario

KEY = "start_noise"
EVENT = None  # it happens before the first step: no events


def parse(data: dict) -> dict:
    return {"start_noise": float(data[KEY])} if KEY in data else {}


def effect(scenario: Scenario, log) -> Effect | None:
    """The effect of the scenario's start noise on a run, or None when it has none."""
    return StartNoise(scenario.start_noise) if scenario.start_noise > 0 else None


class StartNoise(Effect):
    """Random offsets of the torso pitch and leg joints [rad], the perturbed pose stood on the ground."""

    def __init__(self, std: float) -> None:
        self.std = std  # [rad]

    def start(self, sims, arena, seed: int) -> None:
        import numpy as np
        rng = np.random.default_rng(seed)
        biped, sensordata, qpos = arena.biped, sims.bind("sensordata"), sims.bind("qpos")
        sims.forward()
        rest = biped.ankle_z(sensordata).min(axis=1)  # [m] the lower ankle's height in the rest pose
        joints = biped.channel_qpos
        noise = rng.normal(0.0, self.std, (qpos.shape[0], len(joints)))
        jointed = joints >= 0
        qpos[:, joints[jointed]] += noise[:, jointed]
        if not jointed.all():  # a free root's trunk angles: offset through its quaternion
            angles, names = biped.pose_angles(qpos), biped.channel_set.names
            biped.set_pose(qpos, {names[c]: angles[:, c] + noise[:, c] for c in np.flatnonzero(~jointed)})
        sims.forward()
        # Stand the perturbed pose on the ground: the lower ankle back at its rest height, so that no
        # foot starts sunk into the floor (a violent first contact) or hanging in the air.
        qpos[:, biped.root_z] -= biped.ankle_z(sensordata).min(axis=1) - rest
        sims.forward()  # sensors and contacts of the seated pose, before the first control step
