"""Human walking as a reference: the shipped normative curves, fsmtool's signs mapped onto them, and
the naturalness figure (how close a gait's mean joint curves come to them)."""

from __future__ import annotations

import json
import math
from functools import lru_cache
from importlib import resources

import numpy as np

from fsmtool.body.channels import LEG_KINDS

DATA = "normative_gait.json"
# fsmtool's angle [rad] times this is the clinical angle [deg]: the hip's + forward is flexion, the knee
# bends negative (flexion is -knee), the ankle's + toe up is dorsiflexion (docs/gait-analysis.md).
CLINICAL_SIGN = {"hip": 1.0, "knee": -1.0, "ankle": 1.0}
CLINICAL_NAME = {"hip": "hip flexion", "knee": "knee flexion", "ankle": "ankle dorsiflexion"}
# A joint's similarity is max(0, r) * exp(-rms / RMS_SCALE): 20 degrees of RMS difference costs 63 %.
RMS_SCALE = 20.0  # [deg]


@lru_cache(maxsize=1)
def normative() -> dict:
    """The shipped data file (fsmtool/analysis/data/normative_gait.json), with numpy arrays."""
    text = resources.files("fsmtool.analysis").joinpath("data", DATA).read_text(encoding="utf-8")
    data = json.loads(text)
    data["percent"] = np.asarray(data["percent"], float)
    for joint in data["joints"].values():
        joint["mean"], joint["sd"] = np.asarray(joint["mean"], float), np.asarray(joint["sd"], float)
    return data


def clinical(kind: str, angle_rad: np.ndarray) -> np.ndarray:
    """fsmtool's ``kind`` angle [rad] as the clinical angle [deg] (flexion, dorsiflexion positive)."""
    return CLINICAL_SIGN[kind] * np.degrees(angle_rad)


def human_band(kind: str, percent: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(mean, sd) [deg] of the human curve of ``kind`` at ``percent`` [%] of the cycle."""
    data = normative()
    joint = data["joints"][kind]
    return (np.interp(percent, data["percent"], joint["mean"]),
            np.interp(percent, data["percent"], joint["sd"]))


def similarity(kind: str, percent: np.ndarray, curve_deg: np.ndarray) -> dict:
    """How a clinical mean curve [deg] over ``percent`` [%] compares with the human mean of ``kind``:
    Pearson's r, the RMS difference [deg] and the score max(0, r) exp(-rms / RMS_SCALE) in [0, 1]."""
    data = normative()
    at = data["percent"]
    biped = np.interp(at, percent, curve_deg)
    human = data["joints"][kind]["mean"]
    spread = float(np.std(biped))
    r = float(np.corrcoef(biped, human)[0, 1]) if spread > 1e-9 else 0.0  # a flat curve has no shape
    rms = float(np.sqrt(np.mean((biped - human) ** 2)))
    score = max(0.0, r) * math.exp(-rms / RMS_SCALE)
    return {"r": round(r, 4), "rms_deg": round(rms, 2), "score": round(score, 4)}


def naturalness(percent: np.ndarray, curves_deg: dict[str, np.ndarray]) -> dict:
    """Per joint ``similarity`` of the clinical mean curves and the naturalness: their mean score."""
    joints = {kind: similarity(kind, percent, curves_deg[kind]) for kind in LEG_KINDS}
    overall = float(np.mean([j["score"] for j in joints.values()]))
    return {"joints": joints, "naturalness": round(overall, 4)}
