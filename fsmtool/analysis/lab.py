"""What a gait lab reports of a recorded run, in one pass: events, spatio-temporal figures, kinetics by
inverse dynamics and the vertical ground reaction force, each against a published reference.

``lab_gait`` is the entry point (fsmtool/report/bundle.py calls it); it needs the run's raw states
(``qpos``, ``qvel`` of the recording) and its Biped, so it runs on a live run, not on a run folder.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fsmtool.analysis.cycles import WALK
from fsmtool.analysis.events import foot_placement, gait_events, spatiotemporal
from fsmtool.analysis.gait import GaitAnalysis
from fsmtool.analysis.grf import grf_figures, vertical_curves
from fsmtool.analysis.inverse import ankle_positions, inverse_dynamics, samples
from fsmtool.analysis.kinetics import Kinetics, clinical_kinetics, kinetic_cycles, kinetics_figures


@dataclass(frozen=True)
class LabGait:
    """The figures (metrics.json's) and the curves the report draws."""

    figures: dict  # added to metrics.json's gait: events, spatiotemporal, kinetics, grf, reference
    kinetics: Kinetics | None = None
    grf_stance: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))  # (n, N_POINTS) [BW]
    grf_cycle: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))  # (n, N_POINTS) [BW]
    grf_sides: np.ndarray = field(default_factory=lambda: np.zeros(0, int))  # (n,) foot of each curve
    reference: object | None = None  # the fsmtool.analysis.reference.Reference compared with


def reference_of(gait: dict, speed_mps: float | None):
    """The reference gait metrics name (``gait.reference.key``), else the default family's band nearest
    ``speed_mps``; None for a gait that is no walk (a run has no human reference: cycles.gait_kind)."""
    from fsmtool.analysis import reference as ref

    if gait.get("kind") not in (None, WALK):
        return None
    named = gait.get("reference")
    key = named.get("key") if isinstance(named, dict) else named if isinstance(named, str) else None
    return ref.choose(key, speed_mps)


def lab_gait(ts: dict, biped, analysis: GaitAnalysis, reference) -> LabGait:
    """Events, spatio-temporal figures, kinetics and GRF of the recording ``ts`` (with ``qpos``, ``qvel``)
    of a run on ``biped``, over the steady cycles of ``analysis`` (every segment's, pooled)."""
    time = np.asarray(ts["time"], float)
    figures = {"events": gait_events(ts["contact"], time),
               "reference": reference.describe() if reference is not None else None}
    cycles = analysis.all_cycles.cycles
    spatial = biped.channel_set.spatial
    if not cycles or "qpos" not in ts or time.size < 3:
        figures["spatiotemporal"] = spatiotemporal(cycles, None, reference)
        if analysis.composite:
            figures["segments"] = [{"spatiotemporal": spatiotemporal(g.cycles, None, reference)}
                                   for g in analysis.segments]
        return LabGait(figures, reference=reference)
    chosen = kinetic_cycles(cycles)
    marks = [i for c in chosen for i in (c.start, c.toe_off, c.end)]  # the curves' ends exact
    index = samples([(c.start, c.end) for c in chosen], marks, time.size)
    qpos = np.asarray(ts["qpos"])
    dynamics = inverse_dynamics(biped, qpos, np.asarray(ts["qvel"]), float(time[1] - time[0]), index,
                                np.asarray(ts["torque"]))
    com = np.asarray(ts["com"], float)
    strikes = np.unique([c.start for c in cycles])
    at_strike = ankle_positions(biped, qpos, strikes)  # every cycle's, by kinematics alone

    def ankle_at(step: int) -> np.ndarray:
        return at_strike[int(np.searchsorted(strikes, step))]

    def placed(mine):
        return spatiotemporal(mine, foot_placement(mine, com, ankle_at, spatial), reference)

    figures["spatiotemporal"] = placed(cycles)
    if analysis.composite:
        figures["segments"] = [{"spatiotemporal": placed(g.cycles)} for g in analysis.segments]
    kinetics = clinical_kinetics(dynamics, chosen, biped.channel_set)
    figures["kinetics"] = kinetics_figures(kinetics, dynamics.mass, reference)
    stance, cycle, total = vertical_curves(dynamics, chosen)
    sides = np.array([c.side for c in chosen], int)
    figures["grf"] = grf_figures(stance, cycle, total, sides, reference)
    return LabGait(figures, kinetics, stance, cycle, sides, reference)


def merge(gait: dict, lab: LabGait) -> dict:
    """metrics.json's ``gait`` with ``lab``'s figures added (a composite's per segment too); the keys
    gait already has are kept."""
    figures = dict(lab.figures)
    per_segment = figures.pop("segments", None)
    for key, value in figures.items():
        gait.setdefault(key, value)
    for seg, extra in zip(gait.get("segments") or [], per_segment or [], strict=False):
        for key, value in extra.items():
            seg.setdefault(key, value)
    return gait
