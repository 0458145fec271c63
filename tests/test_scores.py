"""Scores against a reference: r, RMS, the Gait Variable and Profile Scores (Baker et al. 2009)."""

from __future__ import annotations

import numpy as np
import pytest

from fsmtool.analysis import scores
from fsmtool.analysis.normative import CURVE, SAGITTAL
from fsmtool.analysis.reference import PERCENT_REF, reference, reference_keys

FINE = np.linspace(0.0, 100.0, 101)  # [%] a gait's own sampling (gait.PERCENT)


def curves_of(ref, shift=lambda band: 0.0) -> dict[str, np.ndarray]:
    """The reference's sagittal means (plus ``shift(band)``) resampled at 1 %, as a gait's would be."""
    return {v: np.interp(FINE, PERCENT_REF, ref.curves[CURVE[v]].mean + shift(ref.curves[CURVE[v]]))
            for v in SAGITTAL}


@pytest.mark.parametrize("key", reference_keys())
def test_the_reference_mean_scores_zero_and_one_sd_above_it_scores_the_rms_of_the_sds(key):
    ref = reference(key)
    same = scores.variable_scores(ref, FINE, curves_of(ref), CURVE)
    assert same == {v: 0.0 for v in SAGITTAL}
    assert scores.gait_profile_score(same.values()) == 0.0
    up = scores.variable_scores(ref, FINE, curves_of(ref, lambda band: band.sd), CURVE)
    for v in SAGITTAL:
        sd = ref.curves[CURVE[v]].sd
        assert up[v] == pytest.approx(np.sqrt(np.mean(sd ** 2)), abs=0.006)  # rounded to 0.01
    everything = np.concatenate([ref.curves[CURVE[v]].sd for v in SAGITTAL])
    rms_of_sds = np.sqrt(np.mean(everything ** 2))
    assert scores.gait_profile_score(up.values()) == pytest.approx(rms_of_sds, abs=0.01)


def test_correlation_is_the_shape_and_rms_the_offset():
    human = reference("pinzone2014").curves["knee_flexion"].mean
    assert scores.correlation(human + 7.0, human) == pytest.approx(1.0)
    assert scores.gait_variable_score(human + 7.0, human) == pytest.approx(7.0)
    assert scores.correlation(-human, human) == pytest.approx(-1.0)
    assert scores.correlation(np.full_like(human, 3.0), human) == 0.0  # a flat curve has no shape
    assert scores.similarity(human, human) == {"r": 1.0, "rms_deg": 0.0, "score": 1.0}
    assert scores.naturalness_score(1.0, scores.RMS_SCALE) == pytest.approx(np.exp(-1))
    assert scores.naturalness_score(-0.5, 0.0) == 0.0


def test_gps_of_nothing_is_none_and_of_one_variable_is_its_gvs():
    assert scores.gait_profile_score([]) is None
    assert scores.gait_profile_score([4.0]) == pytest.approx(4.0)
    assert scores.gait_profile_score([3.0, 4.0]) == pytest.approx(np.sqrt(12.5))


def test_variables_the_reference_lacks_are_left_out():
    pinzone = reference("pinzone2014")  # no knee rotation in its data
    curves = {"knee_rotation": np.zeros_like(FINE), "knee": curves_of(pinzone)["knee"]}
    names = {"knee_rotation": "knee_rotation", "knee": "knee_flexion"}
    assert set(scores.variable_scores(pinzone, FINE, curves, names)) == {"knee"}
    assert set(scores.against(pinzone, FINE, curves, names)) == {"knee"}
    assert set(scores.variable_scores(reference("schwartz2008-free"), FINE, curves, names)) == set(curves)
