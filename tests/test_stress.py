"""fsmtool stress: push-recovery maps from probe pushes, random courses and their crossing rate."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from fsmtool.cli.main import main
from fsmtool.load import load_file
from fsmtool.perturb.probe import KEY, Probes
from fsmtool.robust.courses import CourseDistribution, run_courses, wilson
from fsmtool.robust.pushmap import MapPlan, default_plan, push_map
from fsmtool.sim.trial import Trial
from fsmtool.spec.scenario import Scenario, TerrainKind

ROOT = Path(__file__).resolve().parents[1]
WALK = ROOT / "machines" / "walk.yaml"


def test_the_wilson_interval_is_the_textbook_one():
    low, high = wilson(8, 10)
    assert low == pytest.approx(0.4902, abs=1e-4) and high == pytest.approx(0.9433, abs=1e-4)
    assert wilson(0, 20)[0] == 0.0 and wilson(20, 20)[1] == 1.0 and wilson(0, 0) == (0.0, 1.0)


def test_a_course_is_the_same_whatever_the_count_and_within_its_bounds():
    shape = CourseDistribution(drop=0.15, step=0.05, slope=6.0, spacing=(1.0, 2.0))
    course = shape.draw((7, 3), "c")
    assert course == shape.draw((7, 3), "c") and course != shape.draw((7, 4), "c")
    assert course != shape.draw((8, 3), "c")
    xs = [t.x for t in course.terrain]
    assert xs[0] == shape.start and all(1.0 <= b - a <= 2.0 for a, b in zip(xs, xs[1:], strict=False))
    for change in course.terrain:
        if change.kind is TerrainKind.STEP:
            assert -0.15 <= change.height <= 0.05 and abs(change.height) >= 0.01
        else:
            assert abs(change.degrees) <= 6.0


def test_each_simulation_gets_its_own_probe_push_and_only_it():
    """Two simulations, one pushed hard from behind at 1 s: only it falls, and only it records the push."""
    walk = load_file(WALK)
    probes = Probes(at=(1.0, 1.0), duration=(0.2, 0.2), force=(0.0, 3000.0), angle=(0.0, 0.0))
    trial = Trial(walk, Scenario(more=((KEY, probes),)), duration=3.0)
    from fsmtool.sim.params import BatchParams

    calm, pushed = trial.run(BatchParams.repeat(trial.program, 2)).sims
    assert not calm.fell and pushed.fell and pushed.fall_time_s > 1.0
    assert trial.world.events[0][0]["force_n"] == 0.0 and trial.world.events[1][0]["force_n"] == 3000.0


def test_the_map_plans_eight_directions_in_3d_and_two_in_the_plane():
    assert default_plan(False).directions == (0.0, 180.0)
    assert len(default_plan(True).directions) == 8
    assert default_plan(True, (5, 10), 4).phases == (0, .25, .5, .75)


@pytest.mark.parametrize(("args", "words"), [
    (["--impulses", "0"], "--impulses: expected a number above 0 and at most 500 N s, got 0"),
    (["--impulses", "ten"], "expected numbers"),
    (["--phases", "0"], "--phases: expected an integer from 1 to 32"),
    (["--no-map", "--courses", "0"], "nothing to do"),
    (["--drop", "nan"], "--drop"),
])
def test_bad_options_are_one_line_errors(args, words, capsys, tmp_path):
    assert main(["stress", str(WALK), "--out", str(tmp_path / "s"), *args]) == 2
    err = capsys.readouterr().err
    assert words in err and "Traceback" not in err and not (tmp_path / "s").exists()


@pytest.mark.slow
@pytest.mark.physics
def test_a_map_holds_small_pushes_and_not_huge_ones():
    plan = MapPlan(impulses=(10.0, 400.0), phases=(0.0, 0.5), directions=(0.0, 180.0))
    found = push_map(load_file(WALK), plan)
    assert found.survived.shape == (2, 2, 2) and found.survived[0].all() and not found.survived[1].any()
    assert found.held == {0.0: 10.0, 180.0: 10.0} and 0.6 < found.cycle_time < 0.8
    assert np.isnan(found.fall_time[0]).all() and (found.fall_time[1] > found.cycle_start).all()


@pytest.mark.slow
@pytest.mark.physics
def test_stress_writes_its_page_tables_and_figures(tmp_path, capsys):
    out = tmp_path / "stress"
    assert main(["stress", str(WALK), "--impulses", "20,400", "--phases", "2", "--courses", "3",
                 "--course-duration", "5", "--out", str(out)]) == 0
    figures = json.loads((out / "stress.json").read_text())
    assert figures["push_map"]["cells"] == 8 and figures["courses"]["courses"] == 3
    assert figures["push_map"]["largest_impulse_held_ns"] == {"0": 20.0, "180": 20.0}
    page = (out / "stress.html").read_text()
    assert page.count("<svg") == 2 and "Random courses" in page
    assert len((out / "pushmap.csv").read_text().splitlines()) == 9
    assert len((out / "courses.csv").read_text().splitlines()) == 4
    assert "largest impulse held at every phase" in capsys.readouterr().out
    again = run_courses(load_file(WALK), CourseDistribution(), 3, duration=5.0)
    rows = (out / "courses.csv").read_text().splitlines()[1:]
    assert again.crossed == [row.split(",")[1] == "1" for row in rows]
    assert math.isclose(figures["courses"]["rate"], again.rate)
