"""Gait-lab figures of a recorded batch as terms for the gain search: the Gait Profile Score and the gait
events' distance from the human bands, one number per simulation, like ``gait.batch_naturalness``.

Both score the steady cycles that start after ``after`` seconds (the issue's "mean cycle after 2 s"), against
the reference a choice names (fsmtool.analysis.reference.choose: None the default family, at the gait's
speed): a search passes its machine's ``analysis.reference``, as fsmtool/optimize/backend.py does for the
naturalness and walking terms (a recorded program does not carry the choice). A simulation without such
a cycle gets ``NO_CYCLE``: worse than any gait that walks, never nan.
"""

from __future__ import annotations

import numpy as np

from fsmtool.analysis.cycles import cut_cycles
from fsmtool.analysis.events import EVENT_FIGURES, band_deviation, spatiotemporal
from fsmtool.analysis.series import batch_series

AFTER_S = 2.0  # [s] cycles starting earlier are the start from rest
NO_CYCLE = 90.0  # a simulation without a steady cycle: [deg] of GPS, human SDs of event deviation


def _steady(series, after: float):
    """(the GaitSeries' cycles starting at or after ``after`` [s], the gait's speed [m/s] or None)."""
    cycles = [c for c in cut_cycles(series) if series.time[c.start] >= after]
    time = sum(c.stride_time for c in cycles)
    return cycles, (sum(c.stride_length for c in cycles) / time if time > 0 else None)


def batch_gait_profile(timeseries: dict, program, reference: str | None = None, after: float = AFTER_S,
                       sagittal: bool = True) -> np.ndarray:
    """(n,) [deg] each simulation's Gait Profile Score (Baker et al. 2009: the RMS of its Gait Variable
    Scores, each leg's mean cycle against the reference mean) over its steady cycles after ``after`` [s];
    ``sagittal``: over the sagittal variables only (thigh, knee, ankle), else every variable scored.
    A term: ``cost += w * batch_gait_profile(ts, program)``."""
    from fsmtool.analysis.gait import analyse, figures

    key = "gait_profile_score_sagittal_deg" if sagittal else "gait_profile_score_deg"
    out = []
    for series in batch_series(timeseries, program):
        analysis = analyse(series, composite=True, reference=reference)
        pooled = analysis.all_cycles
        steady = [i for i, c in enumerate(pooled.cycles) if series.time[c.start] >= after]
        if not steady:
            out.append(NO_CYCLE)
            continue
        value = figures(_subset(pooled, steady), reference).get(key)
        out.append(NO_CYCLE if value is None else float(value))
    return np.array(out, float)


def _subset(gait, keep: list[int]):
    """The SegmentGait of ``gait``'s cycles ``keep`` (its per-cycle arrays cut alike)."""
    from dataclasses import fields, replace

    changes = {"cycles": [gait.cycles[i] for i in keep]}
    for f in fields(gait):
        value = getattr(gait, f.name)
        if isinstance(value, np.ndarray) and value.ndim >= 2 and value.shape[0] == len(gait.cycles):
            changes[f.name] = value[keep]
    return replace(gait, **changes)


def batch_event_deviation(timeseries: dict, program, reference: str | None = None, after: float = AFTER_S,
                          names: tuple[str, ...] = EVENT_FIGURES) -> np.ndarray:
    """(n,) each simulation's distance of its gait events from the human bands: over ``names`` (cadence,
    toe-off, double support), how many of the reference's SDs each mean lies outside the reference's mean
    +- 1 SD, summed (0 inside every band; a figure the reference has no band for counts 0: Pinzone's data
    give cadence, Schwartz's toe-off and double support). A term: ``cost += w * batch_event_deviation(...)``.
    """
    from fsmtool.analysis.reference import choose

    out = []
    for series in batch_series(timeseries, program):
        cycles, speed = _steady(series, after)
        if not cycles:
            out.append(NO_CYCLE)
            continue
        out.append(band_deviation(spatiotemporal(cycles, None, choose(reference, speed)), names))
    return np.array(out, float)
