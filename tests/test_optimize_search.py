"""Search files (issue 12): loading with located findings, parameter paths, terms, best.yaml in place."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from fsmtool.cli.checked import check_file
from fsmtool.errors import MachineError, UsageError
from fsmtool.load import load_file
from fsmtool.optimize.objective import default_terms, evaluate_terms
from fsmtool.optimize.space import LINEAR_SPAN, ParamSpace
from fsmtool.spec import limits as L
from fsmtool.spec.search import PathError, Scale, Search, Term, expand, value_at, with_values

ROOT = Path(__file__).resolve().parents[1]
SEARCHES = ROOT / "machines" / "searches"
WALK = ROOT / "machines" / "walk.yaml"


def write_search(folder: Path, body: str, machine: Path = WALK) -> Path:
    path = folder / "s.yaml"
    path.write_text(f"version: 1\nkind: search\nname: s\nmachine: {machine}\n{body}")
    return path


def findings_of(path: Path) -> list:
    return [f for f in check_file(path)[1] if f.severity.value == "error"]


def test_every_shipped_search_loads():
    for path in SEARCHES.glob("*.yaml"):
        spec = load_file(path)
        if isinstance(spec, Search):
            assert spec.training, path
    course = load_file(SEARCHES / "course_project.yaml")
    assert course.method == "local" and [t.name for t in course.terms] == ["seed"]
    assert [p.path for p in course.parameters][:2] == ["gains.torso.kp", "gains.torso.kd"]
    assert all(p.scale is Scale.LOG and math.isclose(p.high / p.low, 16) for p in course.parameters)


def test_only_the_machine_means_the_command_lines_search(tmp_path):
    from fsmtool.optimize.engine import SearchRun

    search = load_file(write_search(tmp_path, ""))
    assert search.parameters == () and search.terms == ()
    assert (search.method, search.generations, search.population, search.duration) == ("local", 20, 16, 10.0)
    space = SearchRun(search, None).space
    assert space.keys == [f"gains.{k}.{p}" for k in ("torso", "hip", "knee", "ankle") for p in ("kp", "kd")]
    assert np.allclose(space.high, math.log(4)) and np.allclose(space.low, -math.log(4))


@pytest.mark.parametrize(("body", "rule", "line", "message"), [
    ("parameters:\n  - {path: gains.kne.kp}\n", "search.unknown-path", 6,
     "no 'kne' at gains; there: torso, hip, knee, ankle"),
    ("parameters:\n  - {path: states.lift.targets.swing_hip, low: 0.6, high: 0.9}\n", "search.bounds", 6,
     "the machine's value 0.502 must lie within low 0.6 < high 0.9"),
    ("parameters:\n  - {path: states.lift.targets.swing_hip}\n", "search.bounds", 6,
     "give its bounds: low and high, or spread"),
    ("parameters:\n  - {path: states.lift.duration, low: 0.001, high: 0.5}\n", "search.bounds", 6,
     "low 0.001 is outside the bounds of its kind, 0.01 to 3600"),
    ("parameters:\n  - {path: states.lift.targets.torso, range: 2}\n", "search.bounds", 6,
     "'range' is a factor, for a log-scaled parameter"),
    ("parameters:\n  - {path: gains.*.kp}\n  - {path: gains.knee.kp}\n", "search.duplicate-path", 7,
     "'gains.knee.kp' is searched twice"),
    ("objective:\n  speed: 200\n", "search.speed-target", 6, "term 'speed' needs its target [m/s]"),
    ("objective:\n  speed: {weight: 200}\n", "schema.required", 6, "missing required key 'target'"),
    ("objective:\n  fall: 1e9\n", "schema.maximum", 6, "must be <= 1e+06"),
    ("generations: 1000\npopulation: 256\n", "search.too-many-evaluations", 5, "at most 10000"),
    ("scenarios:\n  training: [nowhere.yaml]\n", "search.unreadable-file", 6, "does not exist"),
])
def test_a_bad_search_is_a_located_finding(tmp_path, body, rule, line, message):
    found = findings_of(write_search(tmp_path, body))
    assert any(f.rule == rule and f.location.line == line and message in f.message for f in found), \
        [f.render() for f in found]


def test_a_search_of_a_scenario_file_is_refused_at_its_line(tmp_path):
    scenario = ROOT / "machines" / "scenarios" / "pushes.yaml"
    found = findings_of(write_search(tmp_path, "", machine=scenario))
    assert [(f.rule, f.location.line) for f in found] == [("search.wrong-kind", 4)]
    assert "a machine or composite file is expected here" in found[0].message


def test_the_schema_bounds_are_the_limits_module():
    from fsmtool.load.schema import load_schema

    schema = load_schema("search")
    props = schema["properties"]
    assert props["generations"]["maximum"] == L.MAX_GENERATIONS
    assert props["population"]["maximum"] == L.MAX_POPULATION
    assert props["sigma"]["maximum"] == L.MAX_SIGMA and props["seed"]["maximum"] == L.MAX_SEED
    assert (props["duration"]["minimum"], props["duration"]["maximum"]) == (L.MIN_TIME, L.MAX_DURATION)
    assert props["parameters"]["maxItems"] == L.MAX_PARAMETERS
    assert props["scenarios"]["properties"]["training"]["maxItems"] == L.MAX_SCENARIOS
    assert props["objective"]["properties"]["fall"]["maximum"] == L.MAX_WEIGHT
    assert props["objective"]["properties"]["speed"]["properties"]["target"]["maximum"] == L.MAX_SPEED
    assert props["name"]["pattern"] == L.NAME_PATTERN
    low = schema["$defs"]["parameter"]["properties"]["low"]
    assert (low["minimum"], low["maximum"]) == (-L.MAX_PARAMETER_VALUE, L.MAX_PARAMETER_VALUE)


def test_paths_read_and_set_every_kind_of_number():
    walk = load_file(WALK)
    assert expand(walk, "states.*.balance.*") == ["states.lift.balance.cd", "states.lift.balance.cv",
                                                  "states.reach.balance.cd", "states.reach.balance.cv"]
    assert len(expand(walk, "states.*.targets.*")) == 12
    assert value_at(walk, "states.reach.gains.knee.kp") == 338  # inherited from the default table
    changed = with_values(walk, {"gains.knee.kp": 300.0, "states.lift.duration": 0.25,
                                 "states.lift.targets.swing_hip": 0.6, "states.reach.gains.knee.kd": 40.0,
                                 "states.reach.balance.cd": 1.5})
    assert changed.gains["knee"].kp == 300 and changed.state("lift").duration == 0.25
    assert changed.state("lift").targets["swing_hip"] == 0.6
    # the override's other part follows the default table, here searched too
    assert changed.state("reach").gains["knee"].kp == 300 and changed.state("reach").gains["knee"].kd == 40
    assert changed.state("reach").balance.cd == 1.5 and changed.state("lift") != walk.state("lift")
    with pytest.raises(PathError, match="there: torso, hip, knee, ankle"):
        expand(walk, "gains.elbow.kp")
    composite = load_file(ROOT / "machines" / "walk_run.yaml")
    assert expand(composite, "schedule.*.durations.*") == [
        "schedule.1.durations.from", "schedule.1.durations.to", "schedule.2.durations.from",
        "schedule.2.durations.to"]
    ramped = with_values(composite, {"schedule.1.durations.to": 0.22})
    assert ramped.segments[1].durations.end == 0.22 and ramped.segments[1].durations.start == 0.3


def test_a_space_starts_at_the_machine_and_keeps_every_bound():
    search = load_file(SEARCHES / "robust_walk.yaml")
    space = ParamSpace.of(search.machine, search.parameters)
    assert space.dimension == 25
    assert space.describe(np.zeros(25)) == {p.path: p.start for p in search.parameters}
    far = space.describe(np.full(25, 100.0))
    assert all(math.isclose(far[p.path], p.high, rel_tol=1e-4) for p in search.parameters)
    duration = next(i for i, p in enumerate(search.parameters) if p.path == "states.lift.duration")
    step = np.zeros(25)
    step[duration] = 1.0
    assert space.describe(step)["states.lift.duration"] == pytest.approx(0.3 + 0.08 / LINEAR_SPAN, abs=1e-4)


def run(fell=False, survived=10.0, speed=1.0, distance=10.0, velocity=50.0) -> dict:
    return {"fell": fell, "survived_s": survived, "duration_s": 10.0, "distance_m": distance,
            "mean_speed_mps": speed, "sum_abs_joint_velocity": velocity}


def test_each_term_is_reported_and_weighted():
    terms = (Term("seed", 1.0), Term("effort", 2.0), Term("fall", 1000.0), Term("speed", 200.0, target=1.2),
             Term("distance", 10.0, allowance=0.5))
    runs = {"flat": run(), "pushes": run(fell=True, survived=5.0, velocity=10.0)}
    score = evaluate_terms(terms, runs, 10.0)
    assert score.terms["seed"] == pytest.approx(30.0)  # the course project's sum, unchanged: (50 + 10) / 2
    assert score.terms["effort"] == pytest.approx((5.0 + 2.0) / 2)  # per second survived
    assert score.terms["fall"] == pytest.approx(0.25) and score.terms["speed"] == pytest.approx(0.2)
    assert score.terms["distance"] == pytest.approx(9.5)
    flat = 50 + 2 * 5 + 0 + 200 * 0.2 + 10 * 9.5
    assert score.runs["flat"]["cost"] == pytest.approx(flat)
    assert score.cost == pytest.approx((flat + 10 + 2 * 2 + 1000 * 0.5 + 40 + 95) / 2)
    assert score.falls == 1


def test_the_default_speed_target_never_comes_from_a_falling_start():
    walking = default_terms({"flat": run(speed=1.0)}, gait=True)
    assert walking[-1] == Term("speed", 200.0, target=pytest.approx(0.9))
    assert default_terms({"flat": run(speed=0.0, distance=0.0)}, gait=False)[-1].name == "distance"
    with pytest.raises(UsageError, match="state the speed to reach"):
        default_terms({"flat": run(fell=True, speed=0.4)}, gait=True)
    assert default_terms({"flat": run(fell=True, speed=0.4)}, gait=True, target=1.0)[-1].target == 1.0


def test_best_yaml_keeps_comments_and_layout_with_the_values_edited(tmp_path):
    from fsmtool.optimize.edit import best_text

    walk = load_file(WALK)
    changes = {"gains.knee.kp": 300.5, "states.lift.targets.swing_hip": 0.55, "states.lift.duration": 0.25}
    text = best_text(WALK, walk, with_values(walk, changes), changes, name="walk-optimized",
                     description="measured", out=tmp_path, header="# found\n")
    original = WALK.read_text().splitlines()
    lines = text.splitlines()
    assert lines[0] == "# found"
    comments = [line for line in original if line.lstrip().startswith("#") and "$schema=" not in line]
    assert all(c in lines for c in comments)  # every comment line kept
    assert len(lines) == len(original) + 1 - 3  # the 4-line folded description now on one line
    assert "\n  knee: {kp: 300.5, kd: 33.8}  # near the paper's 300" in text
    assert "    duration: 0.25       # [s] sets the rhythm" in text
    assert lines[2:10] == original[1:9]  # the header comments and the version, untouched
    schema = Path(lines[1].split("$schema=", 1)[1])  # the editor's schema line, right for best.yaml's place
    assert (schema if schema.is_absolute() else tmp_path / schema).is_file()
    (tmp_path / "best.yaml").write_text(text)
    best = load_file(tmp_path / "best.yaml")
    assert best.name == "walk-optimized" and best.description == "measured"
    assert best.states == with_values(walk, changes).states and best.gains["knee"].kp == 300.5


def test_best_yaml_falls_back_to_a_dump_where_the_file_has_no_such_value(tmp_path):
    from fsmtool.optimize.edit import best_text

    walk = load_file(WALK)
    changes = {"states.reach.gains.knee.kp": 250.0}  # the file gives no per-state gains
    text = best_text(WALK, walk, with_values(walk, changes), changes, name="walk-optimized",
                     description="measured", out=tmp_path, header="# found\n")
    (tmp_path / "best.yaml").write_text(text)
    best = load_file(tmp_path / "best.yaml")
    assert best.state("reach").gains["knee"].kp == 250 and best.name == "walk-optimized"


def test_a_composites_best_points_at_its_machines_from_the_output_folder(tmp_path):
    from fsmtool.optimize.edit import best_text

    composite = load_file(ROOT / "machines" / "walk_run.yaml")
    changes = {"schedule.1.durations.to": 0.22}
    out = tmp_path / "deep" / "out"
    out.mkdir(parents=True)
    text = best_text(ROOT / "machines" / "walk_run.yaml", composite, with_values(composite, changes), changes,
                     name="walk_run-optimized", description="d", out=out, header="")
    assert "durations: {from: 0.3, to: 0.22}    # [s] the lift state" in text
    (out / "best.yaml").write_text(text)
    best = load_file(out / "best.yaml")
    from fsmtool.load import dump_machine

    assert best.segments[1].durations.end == 0.22
    assert dump_machine(best.segments[1].machine) == dump_machine(composite.segments[1].machine)


def test_naturalness_is_a_term(tmp_path):
    path = write_search(tmp_path, "objective:\n  naturalness: 10\n")
    assert findings_of(path) == []


def test_a_missing_optional_package_names_its_extra(monkeypatch):
    import importlib.util
    import sys

    from fsmtool.optimize.backend import backend
    from fsmtool.optimize.search import require_cma

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name == "cma" else real(name, *a))
    with pytest.raises(UsageError, match=r"pip install 'fsmtool\[optimize\]'"):
        require_cma(import_it=False)
    monkeypatch.setitem(sys.modules, "ray", None)  # an import of ray fails as if it were not installed
    with pytest.raises(UsageError, match=r"--backend ray needs Ray: pip install 'fsmtool\[ray\]'"):
        backend("ray")
    with pytest.raises(UsageError, match="--address names a Ray cluster"):
        backend("local", "ray://somewhere:10001")


def test_a_search_checkpoint_of_the_wrong_shape_names_the_key(tmp_path):
    from fsmtool.optimize.record import read_search_checkpoint

    path = tmp_path / "checkpoint.json"
    path.write_text(json.dumps({"kind": "search-checkpoint", "version": 1, "search": "s"}))
    with pytest.raises(MachineError) as caught:
        read_search_checkpoint(path)
    assert any("missing required key 'records'" in f.message for f in caught.value.findings)
    path.write_text(json.dumps({"kind": "checkpoint", "version": 1}))  # before quick runs kept records
    with pytest.raises(UsageError, match=r"is of an earlier fsmtool \(kind 'checkpoint'\), which kept no "
                       "record of each evaluation: it cannot be resumed"):
        read_search_checkpoint(path)


def test_with_values_leaves_the_original_alone():
    walk = load_file(WALK)
    before = replace(walk)
    with_values(walk, {"gains.knee.kp": 1.0})
    assert walk == before


@pytest.mark.parametrize("name", ["li.ft", "balance", "targets", "a.gains.b", "x.duration"])
def test_a_state_name_that_looks_like_a_path_is_one_name(name):
    """Issue 18, defect 4: a state named 'li.ft' (or 'balance', 'targets') with wildcard paths is searched
    like any other state, whatever the schema allows in a name; its duration stays a time."""
    from fsmtool.spec.search import default_scale, is_angle, limits_of, pointer

    walk = load_file(WALK)
    states = (replace(walk.states[0], name=name), *walk.states[1:])
    machine = replace(walk, states=states)
    paths = expand(machine, "states.*.duration") + expand(machine, "states.*.targets.torso") \
        + expand(machine, "states.*.balance.cv") + expand(machine, "states.*.gains.knee.kp")
    assert f"states.{name}.duration" in paths and f"states.{name}.gains.knee.kp" in paths
    assert expand(machine, f"states.{name}.duration") == [f"states.{name}.duration"]
    duration = f"states.{name}.duration"
    assert value_at(machine, duration) == walk.states[0].duration
    assert not is_angle(duration) and default_scale(duration) is Scale.LINEAR
    assert limits_of(duration) == (L.MIN_TIME, L.MAX_DURATION)
    target = f"states.{name}.targets.torso"
    assert is_angle(target) and limits_of(target) == (-L.MAX_ANGLE, L.MAX_ANGLE)
    assert default_scale(f"states.{name}.gains.knee.kp") is Scale.LOG
    assert pointer(machine, duration) == "/states/0/duration"
    changed = with_values(machine, {duration: 0.25, f"states.{name}.targets.torso": 0.01})
    assert changed.states[0].duration == 0.25 and changed.states[0].targets["torso"] == 0.01
    assert changed.states[1] == walk.states[1]
