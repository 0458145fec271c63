"""Synthetic recordings for the gait analysis and compare tests: a regular walk of chosen stride, stance
share and joint curves, in the recorder's arrays."""

from __future__ import annotations

import numpy as np

from fsmtool.analysis.normative import human_band
from fsmtool.body.channels import LEG_KINDS, channel

DT = 0.005  # [s]
SPEED = 1.2  # [m/s]


def contacts(time, stride=1.0, stance=0.6, offset=0.5):
    """Left foot down for the first ``stance`` of each stride, the right one ``offset`` later."""
    phase_l = np.mod(time, stride) / stride
    phase_r = np.mod(time - offset * stride, stride) / stride
    return np.stack([phase_l < stance, phase_r < stance], axis=1)


def recording(duration=8.0, stride=1.0, stance=0.6, offset=0.5, curves=None, world_hip=False,
              segment_switch=None, speed=SPEED, thigh=False):
    """A recorded run's dict (the recorder's keys) and its phase tables.

    ``curves(kind, cycle_phase)`` gives each leg joint's clinical angle [deg] over the cycle (0..1);
    ``thigh``: the "hip" curve is the thigh against the vertical (the hip recorded is it minus the torso
    pitch); ``world_hip`` records the hips as world-frame thigh angles (torso pitch added), as the
    recorder does for a swing hip; ``segment_switch`` [s] starts a second segment then.
    """
    time = np.arange(0.0, duration, DT)
    contact = contacts(time, stride, stance, offset)
    angle = np.zeros((time.size, 7))
    angle[:, 0] = 0.05 * np.sin(2 * np.pi * time)  # torso pitch [rad]
    sign = {"hip": 1.0, "knee": -1.0, "ankle": 1.0}
    for kind in LEG_KINDS:
        for side, shift in ((0, 0.0), (1, offset)):
            cycle = np.mod(time / stride - shift, 1.0)
            deg = curves(kind, cycle) if curves else 10 * np.sin(2 * np.pi * cycle)
            angle[:, channel(kind, side)] = sign[kind] * np.radians(deg)
            if thigh and kind == "hip":
                angle[:, channel(kind, side)] -= angle[:, 0]
    if world_hip:
        angle[:, 1:3] += angle[:, :1]
    phase = np.zeros(time.size, int)
    segments = ["walk"]
    if segment_switch is not None:
        phase[time >= segment_switch] = 1
        segments = ["walk", "walk_fast"]
    ts = {"time": time, "phase": phase, "angle": angle, "torque": np.ones((time.size, 6)),
          "com": np.stack([speed * time, np.zeros_like(time), np.ones_like(time)], axis=1),
          "com_vel": np.stack([np.full_like(time, speed), np.zeros_like(time), np.zeros_like(time)], axis=1),
          "target": np.zeros_like(angle), "contact": contact}
    n_phase = len(segments)
    tables = {"phase_segment": np.arange(n_phase), "segment_names": np.array(segments),
              "phase_hip_world": np.full((n_phase, 2), 1.0 if world_hip else 0.0)}
    return ts, tables


def human_curve(kind, cycle):
    """The default reference's mean [deg] of leg joint ``kind`` (the hip: the thigh against the vertical)."""
    return human_band({"hip": "thigh"}.get(kind, kind), 100 * cycle)[0]


class Program:
    """The three fields of a Program that gait analysis reads."""

    def __init__(self, tables):
        self.segment = tables["phase_segment"]
        self.hip_world = tables["phase_hip_world"]
        self.seg_labels = tuple(tables["segment_names"].tolist())
