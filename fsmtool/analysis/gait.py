"""A run's gait analysis per segment: its cycles, their figures (metrics.json's ``gait``) and mean curves.

Pure: returns data, prints nothing. ``analyse`` is the entry point; ``gait_naturalness`` and
``batch_naturalness`` are the figure alone, for the gain search.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.analysis.cycles import N_POINTS, Cycle, cut_cycles, normalised, steps
from fsmtool.analysis.normative import clinical, naturalness
from fsmtool.analysis.series import N_SIDES, GaitSeries, batch_series
from fsmtool.body.channels import LEG_KINDS

PERCENT = np.linspace(0.0, 100.0, N_POINTS)  # [%] of the cycle
SIDE_NAMES = ("left", "right")


@dataclass(frozen=True)
class SegmentGait:
    """The steady cycles of one segment and their normalised curves."""

    segment: int
    machine: str
    cycles: list[Cycle]
    angle: np.ndarray  # (n, N_POINTS, 3) [rad] each cycle's own leg: hip, knee, ankle, fsmtool's signs
    torque: np.ndarray  # (n, N_POINTS, 3) [N m]
    step_time: np.ndarray  # (m,) [s]
    step_side: np.ndarray  # (m,) landing foot of each step

    def side(self, s: int) -> np.ndarray:
        """Boolean mask of the cycles of leg ``s``."""
        return np.array([c.side == s for c in self.cycles], bool)

    def clinical_mean(self) -> dict[str, np.ndarray]:
        """The mean curve [deg] of each joint over every cycle of both legs, in the clinical convention."""
        return {kind: clinical(kind, self.angle[:, :, k]).mean(axis=0) for k, kind in enumerate(LEG_KINDS)}


def _stats(values) -> dict | None:
    values = np.asarray(values, float)
    if values.size == 0:
        return None
    return {"mean": round(float(values.mean()), 4), "sd": round(float(values.std()), 4)}


def _cv(values) -> float | None:
    values = np.asarray(values, float)
    if values.size < 2 or abs(values.mean()) < 1e-12:
        return None
    return round(float(values.std() / abs(values.mean())), 4)


def _asymmetry(left, right) -> float | None:
    """Symmetry index |L - R| / mean(L, R): 0 for a symmetric gait."""
    left, right = np.asarray(left, float), np.asarray(right, float)
    if left.size == 0 or right.size == 0:
        return None
    mean = 0.5 * (left.mean() + right.mean())
    return round(float(abs(left.mean() - right.mean()) / abs(mean)), 4) if abs(mean) > 1e-12 else None


def figures(gait: SegmentGait) -> dict:
    """The per-cycle figures of one segment, as metrics.json's ``gait`` holds them."""
    cycles = gait.cycles
    per_side = [[c for c in cycles if c.side == s] for s in range(N_SIDES)]
    out = {"cycles": {SIDE_NAMES[s]: len(per_side[s]) for s in range(N_SIDES)}}
    if not cycles:
        return {**out, "naturalness": None}
    stride_time = [c.stride_time for c in cycles]
    cadence = 120.0 / np.mean(stride_time)  # two steps per stride [steps/min]
    toe_off = {SIDE_NAMES[s]: round(100.0 * float(np.mean([c.stance_share for c in per_side[s]])), 2)
               for s in range(N_SIDES) if per_side[s]}
    out.update({
        "stride_length_m": _stats([c.stride_length for c in cycles]),
        "stride_time_s": _stats(stride_time),
        "cadence_steps_per_min": round(float(cadence), 2),
        "stance_share": {k: round(v / 100.0, 4) for k, v in toe_off.items()},
        "swing_share": {k: round(1.0 - v / 100.0, 4) for k, v in toe_off.items()},
        "toe_off_percent": toe_off,
        "double_support_share": round(float(np.mean([c.double_support_share for c in cycles])), 4),
        "flight_share": round(float(np.mean([c.flight_share for c in cycles])), 4),
        "variability_cv": {"stride_time": _cv(stride_time),
                           "stride_length": _cv([c.stride_length for c in cycles]),
                           "step_time": _cv(gait.step_time)},
        "asymmetry": {
            "step_time": _asymmetry(gait.step_time[gait.step_side == 0], gait.step_time[gait.step_side == 1]),
            "stance_share": _asymmetry([c.stance_share for c in per_side[0]],
                                       [c.stance_share for c in per_side[1]]),
            "stride_length": _asymmetry([c.stride_length for c in per_side[0]],
                                        [c.stride_length for c in per_side[1]])},
    })
    human = naturalness(PERCENT, gait.clinical_mean())
    out["human"] = human["joints"]
    out["naturalness"] = human["naturalness"]
    return out


@dataclass(frozen=True)
class GaitAnalysis:
    """Every segment's gait (segments without a single steady cycle included, with none)."""

    segments: list[SegmentGait]
    composite: bool

    @property
    def all_cycles(self) -> SegmentGait:
        """Every segment's cycles pooled (a composite's overall figures)."""
        parts = [g for g in self.segments if g.cycles]
        if not parts:
            return self.segments[0]
        def pooled(key: str) -> np.ndarray:
            return np.concatenate([getattr(g, key) for g in parts])

        return SegmentGait(-1, "all", [c for g in parts for c in g.cycles], pooled("angle"), pooled("torque"),
                           pooled("step_time"), pooled("step_side"))

    def to_metrics(self) -> dict:
        """metrics.json's ``gait``: a machine's figures; a composite's pooled ones with a per-segment list."""
        if not self.composite:
            return figures(self.segments[0])
        per_segment = [{"segment": g.segment, "machine": g.machine, **figures(g)} for g in self.segments]
        return {**figures(self.all_cycles), "segments": per_segment}


def analyse(series: GaitSeries, composite: bool | None = None) -> GaitAnalysis:
    """Cut ``series`` into gait cycles per segment and normalise every cycle to 0..100 %."""
    cycles = cut_cycles(series)
    step_time, step_side, step_segment = steps(series, cycles)
    parts = []
    for seg, name in enumerate(series.segment_names):
        mine = [c for c in cycles if c.segment == seg]
        empty = np.zeros((0, N_POINTS, len(LEG_KINDS)))
        parts.append(SegmentGait(
            seg, name, mine,
            normalised(series.angle, mine) if mine else empty,
            normalised(series.torque, mine) if mine else empty,
            step_time[step_segment == seg], step_side[step_segment == seg]))
    if composite is None:
        composite = len(series.segment_names) > 1
    return GaitAnalysis(parts, composite)


def gait_naturalness(series: GaitSeries) -> float | None:
    """The naturalness in [0, 1] of every steady cycle of ``series``, or None without one."""
    return analyse(series, composite=True).to_metrics()["naturalness"]


def batch_naturalness(timeseries: dict, program) -> np.ndarray:
    """(n,) naturalness of each simulation of a recorded run_batch (0 for one without a steady cycle):
    an objective term for the gain search, e.g. ``cost += w * (1 - batch_naturalness(ts, program))``."""
    values = [gait_naturalness(s) for s in batch_series(timeseries, program)]
    return np.array([0.0 if v is None else v for v in values], float)
