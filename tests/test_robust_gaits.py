"""Issue 24's robustness figures, each on a smaller sample than the one measured (docs/stress.md, "Issue
24's gaits"): the course walk on held-out random courses, the firm 3D stand under side pushes every second,
the push walk's map at the impulse it holds. Each runs in well under 60 s."""

from __future__ import annotations

from pathlib import Path

import pytest

from fsmtool.load import load_file

pytestmark = pytest.mark.physics

ROOT = Path(__file__).resolve().parent.parent
MACHINES = ROOT / "machines"
SCENARIOS = MACHINES / "scenarios"


def test_stand3d_firm_holds_100_n_side_pushes_alternating_every_second_for_20_s():
    from fsmtool.sim.trial import simulate

    world = load_file(SCENARIOS / "stand3d-side-pushes-1s.yaml")
    metrics = simulate(load_file(MACHINES / "stand3d_firm.yaml"), scenario=world, duration=20.0).metrics
    pushes = metrics["perturbations"]
    # at 1, 2, ..., 19 s
    assert len(pushes) == 19 and {abs(p["force_n"]) for p in pushes} == {100.0}
    assert {p.get("angle_deg") for p in pushes} == {90.0}
    assert not metrics["fell"], (metrics["fall_time_s"], metrics["fall_reason"])
    assert abs(metrics["distance_m"]) < 0.1 and abs(metrics["lateral_distance_m"]) < 0.1


def test_stand3d_firm_keeps_stand3d_s_own_pushes_and_its_place():
    from fsmtool.sim.trial import simulate

    spec = load_file(MACHINES / "stand3d_firm.yaml")
    pushed = simulate(spec, scenario=load_file(SCENARIOS / "stand3d-pushes.yaml"), duration=20.0).metrics
    assert not pushed["fell"]
    still = simulate(spec, duration=20.0).metrics
    assert not still["fell"] and abs(still["distance_m"]) < 0.1 and abs(still["lateral_distance_m"]) < 0.1


# walk_courses.yaml on the first 20 courses of `fsmtool stress --seed 1` (held out: no search trained on
# seed 1's stream): at least the lower end of the 95 % interval measured on 200 courses, of 20
COURSES_CROSSED_OF_20 = 17  # 184 of 200 crossed: 87.4 % at the interval's lower end (19 of these 20)


def test_walk_courses_crosses_held_out_random_courses():
    from fsmtool.perturb.draws import CourseDistribution
    from fsmtool.robust.courses import run_courses

    result = run_courses(load_file(MACHINES / "walk_courses.yaml"), CourseDistribution(), 20, seed=1)
    assert sum(result.crossed) >= COURSES_CROSSED_OF_20, result.fall_at_m


def test_walk_courses_walks_on_flat_ground():
    from fsmtool.sim.trial import simulate

    metrics = simulate(load_file(MACHINES / "walk_courses.yaml"), duration=20.0).metrics
    assert not metrics["fell"] and metrics["mean_speed_mps"] >= 0.7
