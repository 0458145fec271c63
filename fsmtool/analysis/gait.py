"""A run's gait analysis per segment: its cycles, their figures (metrics.json's ``gait``) and mean curves.

Pure: returns data, prints nothing. ``analyse`` is the entry point; ``gait_naturalness`` and
``batch_naturalness`` are the figure alone, for the gain search. The human reference a gait is scored
against is ``reference.choose(choice, speed)``: the machine's or the command line's choice (None: the
default family) at the gait's measured speed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.analysis.cycles import (
    MIXED,
    N_POINTS,
    RUN,
    WALK,
    Cycle,
    cut_cycles,
    gait_kind,
    normalised,
    steps,
)
from fsmtool.analysis.normative import CURVE, SAGITTAL, clinical_cycles, naturalness
from fsmtool.analysis.reference import choose
from fsmtool.analysis.scores import gait_profile_score, variable_scores
from fsmtool.analysis.series import N_SIDES, GaitSeries, batch_series
from fsmtool.body.channels import LEG_KINDS
from fsmtool.spec.model import SIDE_NAMES

PERCENT = np.linspace(0.0, 100.0, N_POINTS)  # [%] of the cycle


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
    trunk: np.ndarray | None = None  # (n, N_POINTS, P) [rad] the trunk's world angles (torso pitch first)
    spatial: np.ndarray | None = None  # (n, N_POINTS, 3) [rad] hip roll, ankle roll, hip yaw (3D bodies)

    def side(self, s: int) -> np.ndarray:
        """Boolean mask of the cycles of leg ``s``."""
        return np.array([c.side == s for c in self.cycles], bool)

    def clinical_cycles(self) -> dict[str, np.ndarray]:
        """Every cycle as the clinical variables [deg] (normative.SAGITTAL, and SPATIAL on a 3D body); a
        SegmentGait built without ``trunk`` has its torso pitch taken as 0 (thigh = hip)."""
        trunk = self.trunk if self.trunk is not None else np.zeros((*self.angle.shape[:2], 1))
        return clinical_cycles(self.angle, trunk, self.spatial, np.array([c.side for c in self.cycles], int))

    def clinical_mean(self) -> dict[str, np.ndarray]:
        """The mean curve [deg] of each clinical variable over every cycle of both legs."""
        return {v: curves.mean(axis=0) for v, curves in self.clinical_cycles().items()}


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


# Why a gait that is no walk is compared with no human reference (docs/gait-analysis.md)
NO_REFERENCE = {RUN: "a run: no running reference is shipped (none is on PyPI), and walking is none",
                MIXED: "walking and running cycles together: each segment is compared on its own"}


def unscored(kind: str) -> dict:
    """The human comparison of a gait of ``kind`` that is no walk: null, with the reason."""
    return {"reference": None, "human": None, "naturalness": None, "gait_variable_scores_deg": None,
            "gait_profile_score_deg": None, "gait_profile_score_sagittal_deg": None,
            "no_reference": NO_REFERENCE[kind]}


def human_figures(gait: SegmentGait, choice: str | None, speed_mps: float | None) -> dict:
    """The gait against the human reference ``choose(choice, speed_mps)``: the reference used, per variable
    r, RMS and score (both legs' mean cycle), the naturalness, each leg's Gait Variable Scores and the Gait
    Profile Score over every variable scored and over the sagittal ones (Baker et al. 2009)."""
    ref = choose(choice, speed_mps)
    curves = gait.clinical_cycles()
    human = naturalness(PERCENT, {v: c.mean(axis=0) for v, c in curves.items()}, ref)
    gvs: dict[str, dict[str, float]] = {}
    for s in range(N_SIDES):
        mask = gait.side(s)
        if mask.any():
            side = variable_scores(ref, PERCENT, {v: c[mask].mean(axis=0) for v, c in curves.items()}, CURVE)
            for v, value in side.items():
                gvs.setdefault(v, {})[SIDE_NAMES[s]] = value
    every = [x for v in gvs.values() for x in v.values()]
    sagittal = [x for v in SAGITTAL for x in gvs.get(v, {}).values()]
    rounded = lambda x: None if x is None else round(x, 2)  # noqa: E731
    return {"reference": ref.describe(), "human": human["joints"], "naturalness": human["naturalness"],
            "gait_variable_scores_deg": gvs, "gait_profile_score_deg": rounded(gait_profile_score(every)),
            "gait_profile_score_sagittal_deg": rounded(gait_profile_score(sagittal))}


def figures(gait: SegmentGait, reference: str | None = None) -> dict:
    """The per-cycle figures of one segment, as metrics.json's ``gait`` holds them; ``reference`` the
    choice of a human reference (reference.choose: None, a family or a key)."""
    cycles = gait.cycles
    per_side = [[c for c in cycles if c.side == s] for s in range(N_SIDES)]
    out = {"cycles": {SIDE_NAMES[s]: len(per_side[s]) for s in range(N_SIDES)}, "kind": gait_kind(cycles)}
    if not cycles:
        return {**out, "reference": None, "naturalness": None}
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
    stride_length = float(np.mean([c.stride_length for c in cycles]))
    speed = stride_length / float(np.mean(stride_time))  # [m/s]
    out.update(human_figures(gait, reference, speed) if out["kind"] == WALK else unscored(out["kind"]))
    return out


@dataclass(frozen=True)
class GaitAnalysis:
    """Every segment's gait (segments without a single steady cycle included, with none)."""

    segments: list[SegmentGait]
    composite: bool
    reference: str | None = None  # the choice of a human reference (reference.choose); None: the default

    @property
    def all_cycles(self) -> SegmentGait:
        """Every segment's cycles pooled (a composite's overall figures)."""
        parts = [g for g in self.segments if g.cycles]
        if not parts:
            return self.segments[0]
        def pooled(key: str) -> np.ndarray:
            return np.concatenate([getattr(g, key) for g in parts])

        def optional(key: str) -> np.ndarray | None:
            return None if any(getattr(g, key) is None for g in parts) else pooled(key)

        return SegmentGait(-1, "all", [c for g in parts for c in g.cycles], pooled("angle"), pooled("torque"),
                           pooled("step_time"), pooled("step_side"), optional("trunk"), optional("spatial"))

    def to_metrics(self) -> dict:
        """metrics.json's ``gait``: a machine's figures; a composite's pooled ones with a per-segment list."""
        if not self.composite:
            return figures(self.segments[0], self.reference)
        per_segment = [{"segment": g.segment, "machine": g.machine, **figures(g, self.reference)}
                       for g in self.segments]
        return {**figures(self.all_cycles, self.reference), "segments": per_segment}


def analyse(series: GaitSeries, composite: bool | None = None, reference: str | None = None) -> GaitAnalysis:
    """Cut ``series`` into gait cycles per segment and normalise every cycle to 0..100 %; ``reference``
    the choice of a human reference (a family or a key of fsmtool.analysis.reference; None: the default)."""
    cycles = cut_cycles(series)
    step_time, step_side, step_segment = steps(series, cycles)
    # the trunk angles are the same for both legs: one copy per leg, so that each cycle reads its own
    trunk = None if series.trunk is None else np.repeat(series.trunk[:, :, None], N_SIDES, axis=2)
    parts = []
    for seg, name in enumerate(series.segment_names):
        mine = [c for c in cycles if c.segment == seg]
        empty = np.zeros((0, N_POINTS, len(LEG_KINDS)))
        parts.append(SegmentGait(
            seg, name, mine,
            normalised(series.angle, mine) if mine else empty,
            normalised(series.torque, mine) if mine else empty,
            step_time[step_segment == seg], step_side[step_segment == seg],
            _per_cycle(trunk, mine), _per_cycle(series.spatial, mine)))
    if composite is None:
        composite = len(series.segment_names) > 1
    return GaitAnalysis(parts, composite, reference)


def _per_cycle(values: np.ndarray | None, cycles: list[Cycle]) -> np.ndarray | None:
    """(n, N_POINTS, k) of (T, k, 2) ``values`` over each cycle of its own leg; None stays None."""
    if values is None:
        return None
    return normalised(values, cycles) if cycles else np.zeros((0, N_POINTS, values.shape[1]))


def gait_naturalness(series: GaitSeries, reference: str | None = None) -> float | None:
    """The naturalness in [0, 1] of every steady cycle of ``series``, or None without one."""
    return analyse(series, composite=True, reference=reference).to_metrics()["naturalness"]


def batch_naturalness(timeseries: dict, program, reference: str | None = None) -> np.ndarray:
    """(n,) naturalness of each simulation of a recorded run_batch (0 for one without a steady cycle):
    an objective term for the gain search, e.g. ``cost += w * (1 - batch_naturalness(ts, program))``."""
    values = [gait_naturalness(s, reference) for s in batch_series(timeseries, program)]
    return np.array([0.0 if v is None else v for v in values], float)
