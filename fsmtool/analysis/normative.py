"""fsmtool's joints as the clinical variables of the human references (the one home of the sign mapping),
their human bands, and the naturalness figure: how close a gait's mean curves come to the reference.

The data and the choice of a reference are fsmtool/analysis/reference.py; the scores are
fsmtool/analysis/scores.py. fsmtool's bodies have no pelvis (the torso is one body from the hips up), so
the sagittal hip is compared as the thigh against the vertical: fsmtool's hip angle (thigh against torso)
plus the torso's pitch, against the reference's hip flexion minus its pelvic tilt (docs/gait-analysis.md).
"""

from __future__ import annotations

import numpy as np

from fsmtool.analysis import scores
from fsmtool.analysis.reference import DEFAULT_REFERENCE, Reference, reference, reference_keys
from fsmtool.analysis.scores import RMS_SCALE  # noqa: F401  (re-exported: the naturalness scale's home)

# fsmtool's sagittal angle [rad] of ``kind`` times this is the clinical angle [deg]: the hip's + forward is
# flexion, the knee bends negative (flexion is -knee), the ankle's + toe up is dorsiflexion.
CLINICAL_SIGN = {"hip": 1.0, "knee": -1.0, "ankle": 1.0}
SAGITTAL = ("thigh", "knee", "ankle")  # the variables every body is scored on
SPATIAL = ("pelvis_obliquity", "pelvis_rotation", "hip_adduction", "hip_rotation")  # and a 3D body
# variable -> the reference's curve it is compared with
CURVE = {"thigh": "thigh_flexion", "knee": "knee_flexion", "ankle": "ankle_dorsiflexion",
         "pelvis_obliquity": "pelvis_obliquity", "pelvis_rotation": "pelvis_rotation",
         "hip_adduction": "hip_adduction", "hip_rotation": "hip_rotation"}
CLINICAL_NAME = {"hip": "hip flexion", "thigh": "thigh flexion (to vertical)", "knee": "knee flexion",
                 "ankle": "ankle dorsiflexion", "pelvis_obliquity": "pelvic obliquity (torso roll)",
                 "pelvis_rotation": "pelvic rotation (torso yaw)", "hip_adduction": "hip adduction",
                 "hip_rotation": "hip rotation"}
# A 3D body's channels turn about world axes, the same for both legs (docs/conventions.md); the clinical
# variables are per leg: obliquity up on the leg's side, adduction toward the midline, internal rotation
# and pelvic rotation forward on the leg's side. Per leg (left, right), fsmtool's angle times this:
# torso_roll + lifts the left side (+y); hip_roll + swings the foot toward +y (out on the left); hip_yaw +
# turns the toe toward +y (out on the left); heading + turns the left side back.
SIDE_SIGN = {"pelvis_obliquity": (1.0, -1.0), "pelvis_rotation": (-1.0, 1.0),
             "hip_adduction": (-1.0, 1.0), "hip_rotation": (-1.0, 1.0)}


def clinical(kind: str, angle_rad: np.ndarray) -> np.ndarray:
    """fsmtool's sagittal ``kind`` angle [rad] as the clinical angle [deg] (flexion, dorsiflexion +)."""
    return CLINICAL_SIGN[kind] * np.degrees(angle_rad)


def clinical_cycles(angle: np.ndarray, trunk: np.ndarray, spatial: np.ndarray | None,
                    sides: np.ndarray) -> dict[str, np.ndarray]:
    """Each normalised cycle as the clinical variables [deg]: (n, points) per variable.

    ``angle`` (n, points, 3) [rad] hip (against the torso), knee, ankle of each cycle's own leg; ``trunk``
    (n, points, P) [rad] the trunk's world angles (torso pitch; 3D: torso roll, heading); ``spatial``
    (n, points, 3) [rad] hip roll, ankle roll, hip yaw of the leg, or None (planar); ``sides`` (n,)."""
    out = {"thigh": np.degrees(angle[:, :, 0] + trunk[:, :, 0]),
           "knee": clinical("knee", angle[:, :, 1]), "ankle": clinical("ankle", angle[:, :, 2])}
    if spatial is None or trunk.shape[2] < 3 or not len(sides):
        return out
    heading = trunk[:, :, 2] - trunk[:, :, 2].mean(axis=1, keepdims=True)  # against the line of progression
    raw = {"pelvis_obliquity": trunk[:, :, 1], "pelvis_rotation": heading,
           "hip_adduction": spatial[:, :, 0], "hip_rotation": spatial[:, :, 2]}
    for name, values in raw.items():
        sign = np.where(np.asarray(sides) == 0, SIDE_SIGN[name][0], SIDE_SIGN[name][1])[:, None]
        out[name] = sign * np.degrees(values)
    return out


def default() -> Reference:
    return reference(DEFAULT_REFERENCE)


def reference_used(figures: dict) -> Reference | None:
    """The reference a gait's figures (metrics.json's ``gait``, perhaps read back from a run folder) were
    scored against: its recorded key if it is a shipped one, else None (no human comparison)."""
    used = figures.get("reference") if isinstance(figures, dict) else None
    key = used.get("key") if isinstance(used, dict) else None
    return reference(key) if isinstance(key, str) and key in reference_keys() else None


def human_band(variable: str, percent: np.ndarray,
               ref: Reference | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(mean, sd) [deg] of the human curve of ``variable`` (SAGITTAL, SPATIAL) at ``percent`` [%]."""
    return (ref or default()).band(CURVE[variable], percent)


def toe_off_percent(ref: Reference | None = None) -> float | None:
    """[%] the reference's mean toe-off, where it gives one (the Pinzone data do not)."""
    value = (ref or default()).scalars.get("toe_off_percent")
    return None if value is None else value[0]


def similarity(variable: str, percent: np.ndarray, curve_deg: np.ndarray,
               ref: Reference | None = None) -> dict:
    """r, RMS [deg] and the score max(0, r) exp(-rms / RMS_SCALE) of a mean curve [deg] over ``percent``
    [%] against the human mean of ``variable``."""
    ref = ref or default()
    return scores.similarity(scores.at_reference(percent, curve_deg), ref.curves[CURVE[variable]].mean)


def naturalness(percent: np.ndarray, curves_deg: dict[str, np.ndarray], ref: Reference | None = None) -> dict:
    """Per variable ``similarity`` of the mean curves (those the reference has) and the naturalness: the
    mean score of the sagittal ones (thigh, knee, ankle; None if the reference has none of them)."""
    ref = ref or default()
    joints = {v: similarity(v, percent, c, ref) for v, c in curves_deg.items() if CURVE[v] in ref.curves}
    sagittal = [joints[v]["score"] for v in SAGITTAL if v in joints]
    return {"joints": joints, "naturalness": round(float(np.mean(sagittal)), 4) if sagittal else None}
