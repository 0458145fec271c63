"""What gait analysis reads of a recorded run: the leg angles in each joint's own frame, contacts, segments.

The recorder keeps the swing hip as a world-frame thigh angle (the frame of its target); gait analysis
wants every hip relative to the torso (flexion), so the phase's frame table undoes that here. The same
tables go into timeseries.npz (``phase_tables``), so a run folder is analysed exactly as the live run.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.body.channels import LEG_KINDS, SPATIAL, channel

N_SIDES = 2  # left (0) and right (1)
SPATIAL_KINDS = ("hip_roll", "ankle_roll", "hip_yaw")  # a 3D body's other leg channels (GaitSeries.spatial)


@dataclass(frozen=True)
class GaitSeries:
    """One simulation's recorded series, as gait analysis needs them (T control steps)."""

    time: np.ndarray  # (T,) [s]
    contact: np.ndarray  # (T, 2) bool, left and right foot on the ground
    com_x: np.ndarray  # (T,) [m] forward position of the centre of mass
    angle: np.ndarray  # (T, 3, 2) [rad] hip (thigh against torso), knee, ankle of each leg, fsmtool's signs
    torque: np.ndarray  # (T, 3, 2) [N m] the same joints
    segment: np.ndarray  # (T,) index of the composite segment in control
    segment_names: tuple[str, ...]  # the machine of each segment
    # (T, P) [rad] the trunk's world angle in each plane of the body: torso pitch (a 3D body: then the torso
    # roll and heading), so that thigh-to-vertical = hip + torso pitch (docs/gait-analysis.md)
    trunk: np.ndarray | None = None
    spatial: np.ndarray | None = None  # (T, 3, 2) [rad] SPATIAL_KINDS of each leg, joint frame; None: planar

    @property
    def dt(self) -> float:
        """[s] the control period (one recorded step)."""
        return float(self.time[1] - self.time[0]) if self.time.size > 1 else 0.0


def phase_tables(program) -> dict[str, np.ndarray]:
    """The per-phase tables that decode a recording: each phase's segment and which hips are world-frame."""
    return {"phase_segment": np.asarray(program.segment, int),
            "phase_hip_world": np.asarray(program.hip_world, float),
            "segment_names": np.array(program.seg_labels)}


def _legs(columns: np.ndarray, offset: int) -> np.ndarray:
    """(T, 3, 2) of the (T, C) channel columns; ``offset`` 1 for torques (they have no torso column)."""
    index = [[channel(kind, side) - offset for side in range(N_SIDES)] for kind in LEG_KINDS]
    return columns[:, np.array(index)]


def gait_series(ts: dict, tables: dict) -> GaitSeries:
    """GaitSeries of one simulation's recording ``ts`` (time, phase, angle, torque, com, contact) and
    the ``tables`` of ``phase_tables`` (from the program, or read back from timeseries.npz)."""
    phase = np.asarray(ts["phase"], int)
    angle = np.array(ts["angle"], float)
    world = np.asarray(tables["phase_hip_world"], float)[phase]  # (T, 2): 1 where the hip is a thigh angle
    spatial = angle.shape[1] == len(SPATIAL.names)
    planes = SPATIAL.planes if spatial else SPATIAL.planes[:1]  # the 3D set starts with the planar one
    for plane in planes:  # thigh angle - trunk angle = the hip's own angle, in every plane
        angle[:, list(plane.hips)] -= world * angle[:, plane.trunk:plane.trunk + 1]
    legs = [[SPATIAL.leg(kind, side) for side in range(N_SIDES)] for kind in SPATIAL_KINDS]
    return GaitSeries(
        time=np.asarray(ts["time"], float),
        contact=np.asarray(ts["contact"], bool),
        com_x=np.asarray(ts["com"], float)[:, 0],
        angle=_legs(angle, 0),
        torque=_legs(np.asarray(ts["torque"], float), 1),
        segment=np.asarray(tables["phase_segment"], int)[phase],
        segment_names=tuple(str(s) for s in np.asarray(tables["segment_names"]).tolist()),
        trunk=angle[:, [p.trunk for p in planes]],
        spatial=angle[:, np.array(legs)] if spatial else None,
    )


def run_series(run) -> GaitSeries:
    """GaitSeries of a recorded fsmtool.sim.trial.SimulationRun."""
    return gait_series(run.timeseries, phase_tables(run.program))


def batch_series(timeseries: dict, program) -> list[GaitSeries]:
    """One GaitSeries per simulation of a recorded run_batch (every series but time has a sim axis)."""
    tables = phase_tables(program)
    n = np.asarray(timeseries["phase"]).shape[1]
    return [gait_series({k: (v if k == "time" else np.asarray(v)[:, i]) for k, v in timeseries.items()},
                        tables) for i in range(n)]
