"""The gain search scores a gait against the human reference its machine names (``analysis.reference``),
not against the default: the naturalness term and the walking terms' curves (tracking, r, RMS) alike."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from fsmtool.analysis import reference as ref
from fsmtool.analysis import walk_terms
from fsmtool.load import load_file
from fsmtool.optimize.backend import BatchTask, run_batch_task
from fsmtool.optimize.quick import gain_parameters
from fsmtool.optimize.space import ParamSpace
from fsmtool.spec.machine import Analysis
from fsmtool.spec.scenario import Scenario

WALK = Path(__file__).resolve().parents[1] / "machines" / "walk.yaml"
NAMES = {"thigh": "thigh_flexion", "knee": "knee_flexion", "ankle": "ankle_dorsiflexion"}


def test_the_walking_terms_curves_are_the_chosen_references():
    percent, default = walk_terms.reference_curves()
    assert np.array_equal(percent, ref.PERCENT_REF)
    assert np.array_equal(default["knee"], ref.reference(ref.DEFAULT_REFERENCE).curves["knee_flexion"].mean)
    _, fast = walk_terms.reference_curves("schwartz2008", 1.55)  # a family: its band nearest 1.55 m/s
    chosen = ref.reference("schwartz2008-fast")
    for curve, name in NAMES.items():
        assert np.array_equal(fast[curve], chosen.band(name, ref.PERCENT_REF)[0])
    assert not np.allclose(fast["knee"], default["knee"])


def _scores(choice: str | None) -> dict:
    machine = load_file(WALK)
    machine = replace(machine, analysis=Analysis(reference=choice))
    space = ParamSpace.of(machine, gain_parameters(machine))
    task = BatchTask(space, np.zeros((1, space.dimension)), Scenario(), 5.0, 0, naturalness=True)
    return run_batch_task(task)[0]


@pytest.mark.slow
def test_the_search_scores_against_the_machines_reference():
    default, very_slow = _scores(None), _scores("schwartz2008-very-slow")
    assert default["gait"]["cycles"] > 0 and very_slow["gait"]["cycles"] == default["gait"]["cycles"]
    # the same gait (same simulation), scored against other curves: every curve figure differs
    assert default["gait"]["cadence"] == very_slow["gait"]["cadence"]
    for figure in ("gps", "thigh_rms", "knee_rms", "ankle_rms"):
        assert default["gait"][figure] != pytest.approx(very_slow["gait"][figure], abs=0.05), figure
    assert default["naturalness"] != pytest.approx(very_slow["naturalness"], abs=1e-3)
    # and by the named reference's own curves: the default's figures, redone with it by hand
    assert _scores("pinzone2014") == default
