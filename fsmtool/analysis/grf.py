"""The vertical ground reaction force [body weights] of each foot over its stance (0-100 % of stance) and
over the gait cycle, and its two humps: weight acceptance, the mid-stance valley, push-off.

The forces are MuJoCo's contact forces between a foot and the ground (fsmtool/analysis/inverse.py),
divided by the biped's weight. A reference's vertical_grf (Schwartz et al. 2008) is over the whole cycle;
over stance it is the same data resampled from 0 to the reference's own toe-off.
"""

from __future__ import annotations

import numpy as np

from fsmtool.analysis.cycles import N_POINTS, Cycle
from fsmtool.analysis.events import SIDE_NAMES
from fsmtool.analysis.kinetics import resample

PERCENT = np.linspace(0.0, 100.0, N_POINTS)  # [%] of stance or of the cycle
SPLIT = 50.0  # [%] of stance: the first hump is looked for before it, the second after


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


def humps(curve: np.ndarray, stance_percent: float) -> dict:
    """The two peaks [BW] of a mean stance curve (before and after SPLIT % of stance) and the valley
    between them, each with its timing in % of stance and % of the cycle (``stance_percent`` of it)."""
    first, second = PERCENT <= SPLIT, PERCENT >= SPLIT
    a = int(np.flatnonzero(first)[np.argmax(curve[first])])
    b = int(np.flatnonzero(second)[np.argmax(curve[second])])
    v = a + int(np.argmin(curve[a:b + 1]))

    def point(i: int) -> dict:
        return {"bw": round(float(curve[i]), 4), "stance_percent": round(float(PERCENT[i]), 1),
                "cycle_percent": round(float(PERCENT[i] * stance_percent / 100.0), 1)}

    return {"first_peak": point(a), "valley": point(v), "second_peak": point(b)}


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
