"""The shipped machines: every file loads and round-trips; stand, walk, run and the SIMBICON walk do
what issue 2 section 7 promises with the real simulation, from rest in the zero pose on flat ground."""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path

import numpy as np
import pytest

from fsmtool.cli.checked import check_data
from fsmtool.load import dump_machine, load_machine, read_yaml
from fsmtool.load.named import kind_of
from fsmtool.load.yamlsafe import parse_yaml
from fsmtool.sim.program import compile_program

MACHINES = Path(__file__).resolve().parent.parent / "machines"


def _machine_files() -> list[Path]:
    """Every machines/*.yaml whose kind is a machine (absent kind), composites and scenarios aside."""
    files = []
    for path in sorted(MACHINES.rglob("*.yaml")):
        data, _, _ = read_yaml(path)
        if isinstance(data, dict) and "kind" not in data:
            files.append(path)
    return files


MACHINE_FILES = _machine_files()


@cache
def simulate(name: str, duration: float) -> dict:
    """metrics.json of one shipped machine simulated from rest on flat ground (cached across tests)."""
    from fsmtool.sim.trial import simulate as run

    return run(load_machine(MACHINES / f"{name}.yaml"), duration=duration).metrics


def test_the_four_shipped_gaits_are_there():
    names = {p.stem for p in MACHINE_FILES}
    assert {"stand", "walk", "run", "simbicon_walk"} <= names


@pytest.mark.parametrize("path", MACHINE_FILES, ids=lambda p: p.name)
def test_machine_file_loads_compiles_to_finite_phases_and_round_trips(path):
    text = path.read_text()
    up = "../" * len(path.relative_to(MACHINES).parts)
    assert text.startswith(f"# yaml-language-server: $schema={up}schemas/machine.schema.json")
    machine = load_machine(path)
    program = compile_program(machine)
    assert program.n_phase == len(machine.states) * (2 if machine.symmetric else 1)
    for field in ("target", "target_next", "kp", "kd", "cd", "cv"):
        assert np.isfinite(getattr(program, field)).all(), field
    timed = program.exit != 2  # a held pose (exit never) has no duration
    assert (np.isfinite(program.duration[timed]) & (program.duration[timed] > 0)).all()
    # dump -> load gives the same machine (source positions aside)
    data, source, findings = parse_yaml(dump_machine(machine), f"{path.name} (dumped)")
    assert not findings
    again, findings = check_data(data, source)
    assert not [str(f) for f in findings]
    assert again.states == machine.states
    assert dict(again.gains) == dict(machine.gains)
    fields = ("name", "symmetric", "interpolation", "balance", "model", "physics")
    assert [getattr(again, f) for f in fields] == [getattr(machine, f) for f in fields]
    assert kind_of(data) == "machine"


def test_simbicon_walk_is_the_published_table_unchanged():
    machine = load_machine(MACHINES / "simbicon_walk.yaml")
    lift, reach = machine.states
    assert machine.symmetric
    assert (lift.duration, lift.exit.value, reach.exit.value) == (0.3, "timeout", "swing_contact")
    assert dict(lift.targets) == {"torso": 0.0, "swing_hip": 0.4, "swing_knee": -1.1, "swing_ankle": 0.2,
                                  "stance_knee": -0.05, "stance_ankle": 0.2}
    assert dict(reach.targets) == {"torso": 0.0, "swing_hip": -0.7, "swing_knee": -0.05,
                                   "swing_ankle": 0.2, "stance_knee": -0.1, "stance_ankle": 0.2}
    assert (machine.balance_for(lift).cd, machine.balance_for(lift).cv) == (0.0, 0.2)
    assert (machine.balance_for(reach).cd, machine.balance_for(reach).cv) == (2.2, 0.0)
    assert {(g.kp, g.kd) for g in machine.gains.values()} == {(300, 30)}


@pytest.mark.physics
def test_stand_holds_20_s_within_10_cm():
    result = simulate("stand", 20.0)
    assert not result["fell"], result["fall_reason"]
    assert abs(result["distance_m"]) < 0.1


@pytest.mark.physics
def test_walk_walks_forward_30_s_between_0_8_and_1_6_m_per_s():
    result = simulate("walk", 30.0)
    assert not result["fell"], result["fall_reason"]
    assert 0.8 <= result["mean_speed_mps"] <= 1.6
    assert result["steps"] >= 30  # it walks, it does not slide or hop on one foot


@pytest.mark.physics
def test_run_runs_20_s_at_1_8_m_per_s_or_more_with_flight():
    result = simulate("run", 20.0)
    assert not result["fell"], result["fall_reason"]
    assert result["mean_speed_mps"] >= 1.8
    assert result["flight_fraction"] >= 0.2


@pytest.mark.physics
def test_published_simbicon_walk_walks_forward_30_s():
    result = simulate("simbicon_walk", 30.0)
    assert not result["fell"], result["fall_reason"]
    assert result["mean_speed_mps"] > 0.5


@pytest.mark.physics
def test_same_machine_twice_gives_the_identical_run():
    from fsmtool.sim.trial import simulate as run

    machine = load_machine(MACHINES / "walk.yaml")
    runs = [run(machine, duration=3.0, record=True) for _ in range(2)]
    first, second = (r.metrics for r in runs)
    assert first["steps"] > 0 and math.isfinite(first["distance_m"])
    for key in ("distance_m", "steps", "flight_fraction", "sum_abs_joint_velocity", "timeline"):
        assert first[key] == second[key], key
    assert runs[0].timeseries.keys() == runs[1].timeseries.keys() and runs[0].timeseries
    for key, series in runs[0].timeseries.items():
        # channels a state does not target (the stance hip) are recorded as NaN
        nan_ok = np.issubdtype(np.asarray(series).dtype, np.floating)
        assert np.array_equal(series, runs[1].timeseries[key], equal_nan=nan_ok), key
