"""Searches over distributions: drawn courses and pushes, fresh each generation, a held-out set from
seeds no generation uses, and the mean or a quantile of the scenarios' costs."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from fsmtool.cli.checked import check_file
from fsmtool.cli.main import main
from fsmtool.load import load_file
from fsmtool.optimize.backend import LocalBackend
from fsmtool.optimize.engine import HELD_OUT_STREAM, SearchRun, drawn, labels
from fsmtool.optimize.objective import evaluate_terms
from fsmtool.perturb.draws import CourseDistribution, PushDistribution
from fsmtool.spec.search import ScenarioDraw, Term

ROOT = Path(__file__).resolve().parents[1]
WALK = ROOT / "machines" / "walk.yaml"
DRAWS = """scenarios:
  training:
    - flat
    - {draw: courses, count: 2, drop: 0.1, step: 0.05, slope: 4}
  heldout:
    - {draw: pushes, count: 3, impulse: [10, 30], at: [1, 2]}
"""


def _search(tmp_path: Path, body: str) -> Path:
    path = tmp_path / "s.yaml"
    path.write_text(f"version: 1\nkind: search\nname: s\nmachine: {WALK}\n{body}")
    return path


def test_a_drawn_entry_loads_as_its_distribution_and_names_its_draws(tmp_path):
    search = load_file(_search(tmp_path, DRAWS + "aggregate: 0.9\n"))
    flat, courses = search.training
    assert courses == ScenarioDraw("courses[1]", 2, CourseDistribution(drop=0.1, step=0.05, slope=4))
    assert search.heldout[0].distribution == PushDistribution(impulse=(10.0, 30.0), at=(1.0, 2.0))
    assert labels(search.training) == ["flat", "courses[1]#1", "courses[1]#2"] and search.quantile == 0.9


@pytest.mark.parametrize(("entry", "rule"), [
    ("{draw: pushes, count: 2, drop: 0.1}", "search.draw-key"),
    ("{draw: courses, count: 2, spacing: [3, 1]}", "search.draw-range"),
    ("{draw: courses, count: 33}", "schema.maximum"),
    ("{draw: walls, count: 2}", "schema.enum"),
])
def test_a_bad_drawn_entry_is_a_located_finding(tmp_path, entry, rule):
    path = _search(tmp_path, f"scenarios:\n  training:\n    - {entry}\n")
    found = [f for f in check_file(path)[1] if f.severity.value == "error"]
    assert [f.rule for f in found] == [rule] and found[0].location.line == 7, found


def test_a_set_of_more_than_32_scenarios_is_refused(tmp_path):
    body = "scenarios:\n  training:\n" + "    - {draw: courses, count: 20}\n" * 2
    found = [f for f in check_file(_search(tmp_path, body))[1] if f.severity.value == "error"]
    assert [f.rule for f in found] == ["search.too-many-scenarios"]


def test_each_generation_draws_afresh_and_the_held_out_set_never_appears_in_training(tmp_path):
    search = load_file(_search(tmp_path, DRAWS))
    first, second = (drawn(search.training, search.seed, g) for g in (1, 2))
    assert [r.path for r in first] == [r.path for r in second]  # the same names ...
    assert first[1].scenario.terrain != second[1].scenario.terrain  # ... other courses
    assert drawn(search.training, search.seed, 1) == first  # a generation's draw is reproducible
    held = drawn(search.heldout, search.seed, HELD_OUT_STREAM)
    assert len(held) == 3 and all(r.scenario.pushes for r in held)
    assert held != drawn(search.heldout, search.seed, 1)


def test_a_quantile_summarises_the_scenarios_costs():
    runs = {f"s{i}": {"fell": i == 3, "survived_s": 0.0 if i == 3 else 10.0, "duration_s": 10.0}
            for i in range(4)}
    terms = (Term("fall", 100.0),)
    assert evaluate_terms(terms, runs, 10.0).cost == pytest.approx(25.0)
    assert evaluate_terms(terms, runs, 10.0, quantile=1.0).cost == pytest.approx(100.0)


def test_sideways_drawn_pushes_on_a_planar_machine_are_refused(tmp_path):
    from fsmtool.errors import UsageError

    body = "scenarios:\n  training:\n    - {draw: pushes, count: 2, directions: 8}\n"
    search = load_file(_search(tmp_path, body))
    with pytest.raises(UsageError, match="directions > 2.*planar"):
        SearchRun(search, LocalBackend())


@pytest.mark.slow
@pytest.mark.physics
def test_a_search_over_drawn_courses_runs_resumes_and_reports(tmp_path, capsys):
    path = _search(tmp_path, DRAWS + "generations: 2\npopulation: 2\nduration: 1.0\nholdout_every: 1\n")
    out = tmp_path / "out"
    assert main(["optimize", str(path), "--out", str(out)]) == 0
    result = json.loads((out / "result.json").read_text())
    assert [s["label"] for s in result["scenarios"]["training"]] == ["flat", "courses[1]#1", "courses[1]#2"]
    assert [s["label"] for s in result["scenarios"]["heldout"]] == [f"pushes[0]#{k}" for k in (1, 2, 3)]
    assert main(["optimize", str(path), "--out", str(out), "--resume", "--generations", "3"]) == 0
    again = json.loads((out / "result.json").read_text())
    assert again["generations"] == 3 and np.isfinite(again["best"]["training"]["cost"])
