"""The vertical ground reaction force [body weights] of each foot over its stance (0-100 % of stance) and
over the gait cycle, and its two humps: weight acceptance, the mid-stance valley, push-off.

The forces are MuJoCo's contact forces between a foot and the ground (fsmtool/analysis/inverse.py),
divided by the biped's weight. A reference's vertical_grf (Schwartz et al. 2008) is over the whole cycle;
over stance it is the same data resampled from 0 to the reference's own toe-off.
"""

from __future__ import annotations

import numpy as np

from fsmtool.analysis.cycles import N_POINTS, Cycle
from fsmtool.analysis.kinetics import resample
from fsmtool.spec.model import SIDE_NAMES

PERCENT = np.linspace(0.0, 100.0, N_POINTS)  # [%] of stance or of the cycle
SPLIT = 50.0  # [%] of stance: the first hump is looked for before it, the second after
IMPACT = 10.0  # [%] of stance: a peak this early is the landing's impact (a human's first hump is near 25 %)
PROMINENCE = 0.05  # [BW] a hump stands at least this far above the valley (else it is a ripple)


def vertical_curves(dynamics, cycles: list[Cycle]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """((n, N_POINTS) over each cycle's stance, (n, N_POINTS) over the cycle) [BW] of the cycle's foot, and
    (n,) [BW] both feet's mean force over each cycle (1 when the body neither rises nor sinks)."""
    weight = dynamics.grf[:, :, 2] / dynamics.weight  # (S, 2)
    stance, cycle, total = [], [], []
    for c in cycles:
        column = weight[:, c.side:c.side + 1]
        stance.append(resample(dynamics.index, column, c.start, max(c.toe_off - 1, c.start + 1))[:, 0])
        both = resample(dynamics.index, weight, c.start, c.end)
        cycle.append(both[:, c.side])
        total.append(float(both[:-1].sum(axis=1).mean()))
    empty = np.zeros((0, N_POINTS))
    return (np.array(stance) if stance else empty), (np.array(cycle) if cycle else empty), np.array(total)


def _peak(curve: np.ndarray, low: float, high: float) -> int | None:
    """The highest local maximum of ``curve`` between ``low`` and ``high`` [% of stance], or None (a
    curve that only falls or only rises there has no hump)."""
    inner = np.arange(1, curve.size - 1)
    local = inner[(curve[inner] > curve[inner - 1]) & (curve[inner] >= curve[inner + 1])
                  & (PERCENT[inner] >= low) & (PERCENT[inner] <= high)]
    return int(local[np.argmax(curve[local])]) if local.size else None


def humps(curve: np.ndarray, stance_percent: float) -> dict:
    """The humps of a mean stance curve [BW]: the landing's ``impact`` (a peak in the first IMPACT % of
    stance, which a human walk's force does not have), the ``first_peak`` (weight acceptance, up to SPLIT %)
    and ``second_peak`` (push-off, after it), the ``valley`` between those two, each with its timing in %
    of stance and % of the cycle (``stance_percent`` of it); a hump the curve does not have is null, and
    so is the valley then. Humps less than PROMINENCE above the valley are none."""
    impact, first, second = _peak(curve, 0.0, IMPACT), _peak(curve, IMPACT, SPLIT), _peak(curve, SPLIT, 100.0)
    valley = None
    if first is not None and second is not None:
        valley = first + int(np.argmin(curve[first:second + 1]))
        if min(curve[first], curve[second]) - curve[valley] < PROMINENCE:
            first, second, valley = (None, second, None) if curve[first] < curve[second] else \
                (first, None, None)

    def point(i: int | None) -> dict | None:
        if i is None:
            return None
        return {"bw": round(float(curve[i]), 4), "stance_percent": round(float(PERCENT[i]), 1),
                "cycle_percent": round(float(PERCENT[i] * stance_percent / 100.0), 1)}

    return {"impact": point(impact), "first_peak": point(first), "valley": point(valley),
            "second_peak": point(second)}


def human_stance(reference) -> tuple[np.ndarray, np.ndarray] | None:
    """(mean, sd) [BW] of ``reference``'s vertical GRF over stance (PERCENT), or None without one."""
    if reference is None or "vertical_grf" not in reference.curves or \
            "toe_off_percent" not in reference.scalars:
        return None
    toe_off = reference.scalars["toe_off_percent"][0]
    return reference.band("vertical_grf", PERCENT * toe_off / 100.0)


def grf_figures(stance: np.ndarray, cycle: np.ndarray, total: np.ndarray, sides: np.ndarray,
                reference) -> dict:
    """metrics.json's ``gait.grf``: per foot the two humps of its mean stance curve, and both feet's mean
    force over a cycle (``total``: 1 BW when the body neither rises nor sinks, a check of the forces)."""
    out = {"unit": "BW", "feet": {}, "human": None}
    for s, name in enumerate(SIDE_NAMES):
        mine = sides == s
        if not mine.any():
            continue
        on = cycle[mine] > 0
        share = 100.0 * float(on.mean())  # the foot's stance share as the force sees it
        out["feet"][name] = {"cycles": int(mine.sum()), **humps(stance[mine].mean(axis=0), share)}
    if total.size:
        out["cycle_mean_total_bw"] = round(float(total.mean()), 4)
    human = human_stance(reference)
    if human is not None:
        toe_off = reference.scalars["toe_off_percent"][0]
        out["human"] = {"reference": reference.key, **humps(human[0], toe_off)}
    return out
