"""Golden metrics: every shipped machine, composite and scenario run gives the figures it was recorded with.

tests/golden/metrics.json holds them, recorded on the numpy step by tests/golden/make_metrics.py; to
record a new machine or scenario run ``python tests/golden/make_metrics.py`` (it keeps every recorded
entry), and ``--rewrite`` only for a change meant to move figures. One test per run and step, so that
``-k walk3d`` re-checks one machine during a refactor.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests" / "golden"))

from make_metrics import GOLDEN, cases, measure_one, package_of  # noqa: E402
from test_native import FIGURE_ABS, TOLERANCE  # noqa: E402

RECORDED = json.loads(GOLDEN.read_text(encoding="utf-8"))
ABS = 1e-12  # a float at 0 may move this much on the native step
# gymnasium's Walker2d standing (RK4, gear 100) integrates its effort 1e-9 apart on the two steps, above
# 1e-9 relative of its 0.69 rad: the one shipped run held to test_native's absolute allowance instead
ABS_FOR = {"walker2d/stand": FIGURE_ABS}


def test_every_shipped_machine_and_scenario_run_is_recorded():
    """A machine, composite or scenario added under machines/ fails here until its figures are recorded;
    a recorded run whose file is gone fails too."""
    assert sorted(cases()) == sorted(RECORDED)


def _recorded(label: str) -> dict:
    package = package_of(label)
    if package:
        pytest.importorskip(package)  # the model is read from that package (fsmtool[models])
    return RECORDED[label]


@pytest.mark.slow
@pytest.mark.physics
@pytest.mark.parametrize("label", sorted(RECORDED))
def test_the_default_step_gives_the_recorded_figures(label):
    """On the default step (native where it is built) every recorded figure holds; figures added to the
    metrics since the entry was recorded are not compared."""
    then = _recorded(label)
    now = measure_one(label)
    assert _same_figures({k: now.get(k) for k in then}, then, ABS_FOR.get(label, ABS)), label


@pytest.mark.slow
@pytest.mark.physics
@pytest.mark.parametrize("label", sorted(RECORDED))
def test_the_numpy_step_gives_the_recorded_figures_bit_for_bit(label, monkeypatch):
    """The numpy step gives every recorded figure exactly, to the last bit; only the native step sums in
    another order (above)."""
    from fsmtool import native

    then = _recorded(label)
    monkeypatch.setenv(native.ENV, "0")
    assert native.status()[0] is False
    now = measure_one(label)
    assert {k: now.get(k) for k in then} == then, label


def _same_figures(now, then, abs_tol: float = ABS) -> bool:
    """Counts, flags and names exactly; floats within 1e-9 relative (``abs_tol`` absolute near 0): the
    native step sums the law's products in another order than numpy's BLAS (docs/performance.md)."""
    if isinstance(then, dict):
        return isinstance(now, dict) and sorted(now) == sorted(then) and all(
            _same_figures(now[k], then[k], abs_tol) for k in then)
    if isinstance(then, list):
        return isinstance(now, list) and len(now) == len(then) and all(
            _same_figures(a, b, abs_tol) for a, b in zip(now, then, strict=True))
    if isinstance(then, float) and isinstance(now, float):
        return math.isclose(now, then, rel_tol=TOLERANCE, abs_tol=abs_tol)
    return type(now) is type(then) and now == then


def test_figures_compare_within_the_native_allowance_only():
    """The comparison lets a float move by 1e-9 relative and nothing else."""
    then = {"distance_m": 1.0, "steps": 3, "fell": False, "timeline": [{"t": 0.5, "state": "lift"}]}
    assert _same_figures({"distance_m": 1.0 + 5e-10, "steps": 3, "fell": False,
                          "timeline": [{"t": 0.5, "state": "lift"}]}, then)
    assert not _same_figures({**then, "distance_m": 1.0 + 1e-8}, then)
    assert not _same_figures({**then, "steps": 4}, then)
    assert not _same_figures({**then, "timeline": [{"t": 0.5, "state": "reach"}]}, then)
