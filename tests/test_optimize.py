"""Gain search: the search space, the objective's guards, both methods, checkpoints and resume."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from fsmtool.cli.main import main
from fsmtool.errors import UsageError
from fsmtool.load import load_file
from fsmtool.optimize import ParamSpace, SearchConfig, SearchState, search
from fsmtool.optimize.objective import Evaluation
from fsmtool.optimize.quick import gain_parameters
from fsmtool.spec import Exit, Gains, Machine, Stance, State

ROOT = Path(__file__).resolve().parents[1]


def machine() -> Machine:
    return Machine(name="m", states=(State("s", 1.0, Exit.NEVER, Stance.BOTH),),
                   gains={"torso": Gains(1000, 100), "knee": Gains(300, 30)})


def space_of(spec: Machine, gain_range: float = 4.0) -> ParamSpace:
    return ParamSpace.of(spec, gain_parameters(spec, gain_range))


def test_a_quick_runs_space_is_every_default_gain_within_the_range():
    space = space_of(machine(), gain_range=4.0)
    assert space.keys == ["gains.torso.kp", "gains.torso.kd", "gains.knee.kp", "gains.knee.kd"]
    assert space.machine_at(np.zeros(4)).gains == machine().gains
    far = space.machine_at(np.array([10.0, -10.0, 0.0, 0.0]))
    assert far.gains["torso"] == Gains(4000.0, 25.0)
    assert far.states == machine().states
    assert space_of(machine(), gain_range=2.0).machine_at(np.full(4, 10.0)).gains["knee"] == Gains(600, 60)


def test_zero_gain_cannot_be_searched():
    with pytest.raises(UsageError, match="a factor of 0 stays 0.*gains.knee.kd"):
        gain_parameters(Machine(name="m", states=machine().states,
                                gains={"torso": Gains(10, 1), "knee": Gains(10, 0)}))


OPTIMUM = np.array([0.5, -0.3, 0.2, 0.8])


def bowl(points):
    """A stand-in for the simulation: quadratic cost with a known minimum."""
    return [Evaluation(float(((p - OPTIMUM) ** 2).sum()), {}, {}) for p in points]


def start(space, config) -> SearchState:
    first = bowl(np.zeros((1, 4)))[0]
    return SearchState(best_x=[0.0] * 4, best_cost=first.cost, best_score=first.to_dict(), sigma=config.sigma,
                       evaluations=1)


def run(space, config, state):
    return search(space, config, state, evaluator=bowl, score_class=Evaluation)


@pytest.mark.parametrize("method", ["local", "cma"])
def test_both_methods_improve_on_the_start(method):
    space = space_of(machine())
    config = SearchConfig(method=method, generations=25, population=8, seed=3)
    generations = list(run(space, config, start(space, config)))
    assert len(generations) == 25
    best = generations[-1].state
    assert best.best_cost < 0.2 * float((OPTIMUM ** 2).sum())
    costs = [g.state.best_cost for g in generations]
    assert costs == sorted(costs, reverse=True)  # the best so far never gets worse


@pytest.mark.parametrize("method", ["local", "cma"])
def test_resuming_from_a_json_checkpoint_continues_exactly(method):
    space = space_of(machine())
    config = SearchConfig(method=method, generations=8, population=6, seed=1)
    straight = list(run(space, config, start(space, config)))[-1].state
    for generation in run(space, config, start(space, config)):
        if generation.index == 3:
            saved = json.loads(json.dumps(generation.state.to_dict()))
            break
    resumed = list(run(space, config, SearchState.from_dict(saved)))[-1].state
    assert resumed.best_x == straight.best_x
    assert resumed.history == straight.history


@pytest.mark.physics
def test_cli_search_checkpoints_and_resumes(tmp_path, capsys):
    out = tmp_path / "opt"
    args = ["optimize", str(ROOT / "machines" / "stand.yaml"), "--generations", "1", "--population",
            "4", "--duration", "1.5", "--out", str(out)]
    assert main(args) == 0
    saved = json.loads((out / "checkpoint.json").read_text())
    assert saved["state"]["generation"] == 1 and saved["state"]["evaluations"] == 5
    best = load_file(out / "best.yaml")
    assert set(best.gains) == set(load_file(ROOT / "machines" / "stand.yaml").gains)
    # Starting again over a checkpoint would lose it: refused, exit 2.
    assert main(args) == 2
    assert "--resume" in capsys.readouterr().err
    assert main(args[:3] + ["2"] + args[4:] + ["--resume"]) == 0
    assert json.loads((out / "checkpoint.json").read_text())["state"]["generation"] == 2
    result = json.loads((out / "result.json").read_text())
    assert result["best"]["training"]["cost"] <= result["baseline"]["training"]["cost"]
    assert result["evaluations"] == 9 and result["flags"]["gain_range"] == 4.0


@pytest.mark.parametrize(("flag", "value", "message"), [
    ("--generations", "0", "--generations: expected an integer from 1 to 1000, got 0"),
    ("--generations", "100000", "--generations: expected an integer from 1 to 1000, got 100000"),
    ("--population", "0", "--population: expected an integer from 1 to 256, got 0"),
    ("--gain-range", "0.5", "--gain-range: expected a number above 1 and at most 100, got 0.5"),
    ("--gain-range", "nan", "--gain-range: expected a number above 1 and at most 100, got nan"),
    ("--sigma", "inf", "--sigma: expected a number above 0 and at most 5, got inf"),
    ("--sigma", "0", "--sigma: expected a number above 0 and at most 5, got 0"),
    ("--min-speed", "nan", "--min-speed: expected a number from 0 to 10 m/s, got nan"),
    ("--seed", "-1", "--seed: expected an integer from 0 to 4294967295, got -1"),
    ("--duration", "inf", "--duration: expected a positive number of seconds, got 'inf'"),
    ("--duration", "1e9", "--duration: expected from 0.01 to 3600 s, got '1e9'"),
])
def test_bad_search_settings_are_usage_errors(tmp_path, capsys, flag, value, message):
    """Issue 9, defects 8 and 12: each bad option is one line naming it and its value, before any run."""
    args = ["optimize", str(ROOT / "machines" / "stand.yaml"), flag, value, "--out", str(tmp_path / "o")]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert not (tmp_path / "o").exists()


@pytest.mark.physics
def test_candidates_are_scored_in_the_scenario_given(tmp_path):
    from fsmtool.optimize.search import simulate_points
    from fsmtool.spec.scenario import Push, Scenario

    stand = load_file(ROOT / "machines" / "stand.yaml")
    space = space_of(stand)
    start = np.zeros((2, space.dimension))
    flat = SearchConfig(duration=1.5, population=2)
    shoved = SearchConfig(duration=1.5, population=2,
                          scenario=Scenario(pushes=(Push(at=0.5, force=3000.0, duration=0.2),)))
    assert not any(r.fell for r in simulate_points(space, start, flat))
    assert all(r.fell for r in simulate_points(space, start, shoved))


@pytest.mark.physics
def test_resume_refuses_another_scenario(tmp_path, capsys):
    scenario = ROOT / "machines" / "scenarios" / "stand-pushes.yaml"
    base = ["optimize", str(ROOT / "machines" / "stand.yaml"), "--generations", "1", "--population", "2",
            "--duration", "1", "--out", str(tmp_path / "o")]
    assert main(base + ["--scenario", str(scenario)]) == 0
    saved = json.loads((tmp_path / "o" / "checkpoint.json").read_text())
    assert saved["flags"]["scenario"]["path"] == str(scenario)
    result = json.loads((tmp_path / "o" / "result.json").read_text())
    assert [s["label"] for s in result["scenarios"]["training"]] == [str(scenario)]
    assert main(base + ["--resume"]) == 2
    assert f"--scenario {scenario} (this run: not given)" in capsys.readouterr().err


def test_a_finished_search_prints_its_outcome_not_its_whole_result(tmp_path, capsys):
    out = tmp_path / "opt"
    assert main(["optimize", str(ROOT / "machines" / "stand.yaml"), "--generations", "1", "--population",
                 "2", "--duration", "0.3", "--out", str(out)]) == 0
    printed = capsys.readouterr().out.splitlines()
    result = json.loads((out / "result.json").read_text())
    base, best = result["baseline"]["training"]["cost"], result["best"]["training"]["cost"]
    assert printed[0] == (f"best cost {best:.4g} against the baseline's {base:.4g} "
                          f"({100 * (best - base) / abs(base):+.1f} %) after {result['evaluations']} "
                          "evaluations")
    changes = [line.strip() for line in printed[1:-2]]
    assert changes == [f"{c['parameter']}: {c['before']:.5g} -> {c['after']:.5g}" for c in result["changes"]]
    assert printed[-2:] == [f"  best machine: {out / 'best.yaml'}",
                            f"  result: {out / 'result.json'}, report: {out / 'report.html'}"]
    assert not any(line.lstrip().startswith(("{", "}", '"')) for line in printed)  # no JSON dump
