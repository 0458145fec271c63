"""Scores of a gait's curves against a human reference: per-variable r and RMS, the Gait Variable Scores
and the Gait Profile Score (Baker et al. 2009), and the naturalness score of one variable.

R. Baker, J. L. McGinley, M. H. Schwartz, S. Beynon, A. Rozumalski, H. K. Graham, O. Tirosh, *The Gait
Profile Score and Movement Analysis Profile*, Gait & Posture 30(3):265-269, 2009: a variable's GVS is the
RMS difference over the cycle between a gait's curve and the reference mean, sampled where the reference
is (every 2 % of the cycle); the GPS is the RMS of the GVS over the variables scored. Pure functions on
numpy arrays; curves in degrees.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping

import numpy as np

from fsmtool.analysis.reference import PERCENT_REF, Reference

# A variable's naturalness score is max(0, r) exp(-rms / RMS_SCALE): 20 deg of RMS difference costs 63 %.
RMS_SCALE = 20.0  # [deg]
FLAT = 1e-9  # [deg] a curve whose SD over the cycle is below this has no shape: its r is 0


def at_reference(percent: np.ndarray, curve: np.ndarray) -> np.ndarray:
    """``curve`` sampled at ``percent`` [%] of the cycle, taken to the reference's points PERCENT_REF."""
    return np.interp(PERCENT_REF, np.asarray(percent, float), np.asarray(curve, float))


def correlation(curve: np.ndarray, human: np.ndarray) -> float:
    """Pearson's r of two curves on the same points: their shape (a flat curve has none and gets 0)."""
    curve, human = np.asarray(curve, float), np.asarray(human, float)
    if np.std(curve) < FLAT or np.std(human) < FLAT:
        return 0.0
    return float(np.corrcoef(curve, human)[0, 1])


def gait_variable_score(curve: np.ndarray, human: np.ndarray) -> float:
    """[deg] the GVS: RMS difference of two curves on the same points (offset and amplitude)."""
    diff = np.asarray(curve, float) - np.asarray(human, float)
    return float(np.sqrt(np.mean(diff ** 2)))


def gait_profile_score(scores: Iterable[float]) -> float | None:
    """[deg] the GPS: the RMS of Gait Variable Scores [deg]; None without one."""
    values = np.asarray(list(scores), float)
    return float(np.sqrt(np.mean(values ** 2))) if values.size else None


def naturalness_score(r: float, rms_deg: float) -> float:
    """A variable's closeness to the human curve in [0, 1]: max(0, r) exp(-rms / RMS_SCALE)."""
    return max(0.0, r) * math.exp(-rms_deg / RMS_SCALE)


def similarity(curve: np.ndarray, human: np.ndarray) -> dict:
    """r, RMS [deg] and the naturalness score of a curve against the human mean, both at PERCENT_REF."""
    r, rms = correlation(curve, human), gait_variable_score(curve, human)
    return {"r": round(r, 4), "rms_deg": round(rms, 2), "score": round(naturalness_score(r, rms), 4)}


def against(reference: Reference, percent: np.ndarray, curves: Mapping[str, np.ndarray],
            names: Mapping[str, str]) -> dict[str, dict]:
    """Per variable, ``similarity`` of ``curves[v]`` (over ``percent`` [%]) against the reference curve
    ``names[v]``; variables whose curve the reference lacks are left out."""
    out = {}
    for variable, curve in curves.items():
        name = names[variable]
        if name in reference.curves:
            out[variable] = similarity(at_reference(percent, curve), reference.curves[name].mean)
    return out


def variable_scores(reference: Reference, percent: np.ndarray, curves: Mapping[str, np.ndarray],
                    names: Mapping[str, str]) -> dict[str, float]:
    """[deg] the GVS of each variable of ``curves`` (one curve each, over ``percent`` [%]) against the
    reference curve ``names[v]``, rounded to 0.01 deg; variables the reference lacks are left out."""
    return {v: round(gait_variable_score(at_reference(percent, c), reference.curves[names[v]].mean), 2)
            for v, c in curves.items() if names[v] in reference.curves}
