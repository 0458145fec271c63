"""A scenario's start_noise: seeded random start poses, seated on the ground, so --seed means something."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fsmtool.body import load_body
from fsmtool.load import load_file, load_path
from fsmtool.sim.params import BatchParams
from fsmtool.sim.program import compile_program
from fsmtool.sim.setup import RunOptions
from fsmtool.sim.trial import run_batch, simulate
from fsmtool.sim.world import World
from fsmtool.spec.scenario import Scenario

ROOT = Path(__file__).resolve().parents[1]
STAND = ROOT / "machines" / "stand.yaml"


def test_the_shipped_scenario_loads_and_a_negative_noise_is_refused(tmp_path):
    scenario = load_file(ROOT / "machines" / "scenarios" / "jostled-start.yaml")
    assert scenario.start_noise == pytest.approx(0.01)
    bad = tmp_path / "bad.yaml"
    bad.write_text("version: 1\nkind: scenario\nname: bad\nstart_noise: -0.1\n")
    [finding] = load_path(bad).findings
    assert finding.rule == "schema.minimum" and (finding.location.line, finding.location.column) == (4, 14)


@pytest.mark.physics
def test_same_seed_same_run_other_seed_other_start():
    stand, noisy = load_file(STAND), Scenario(start_noise=0.02)
    first = simulate(stand, duration=0.5, scenario=noisy, seed=3, record=True)
    again = simulate(stand, duration=0.5, scenario=noisy, seed=3, record=True)
    other = simulate(stand, duration=0.5, scenario=noisy, seed=4, record=True)
    np.testing.assert_array_equal(first.timeseries["angle"], again.timeseries["angle"])
    assert first.metrics["distance_m"] == again.metrics["distance_m"]
    assert not np.array_equal(first.timeseries["angle"][0], other.timeseries["angle"][0])
    offsets = first.timeseries["angle"][0]
    assert 0 < np.abs(offsets).max() < 0.1  # a perturbed start, of the size asked for


@pytest.mark.physics
def test_without_noise_the_seed_changes_nothing():
    stand = load_file(STAND)
    a = simulate(stand, duration=0.3, scenario=Scenario(), seed=1, record=True)
    b = simulate(stand, duration=0.3, scenario=Scenario(), seed=2, record=True)
    np.testing.assert_array_equal(a.timeseries["angle"], b.timeseries["angle"])


@pytest.mark.physics
def test_each_simulation_of_a_batch_draws_its_own_start_seated_on_the_ground():
    program = compile_program(load_file(STAND))
    world = World(Scenario(start_noise=0.03), load_body("biped2d"), 0.01)
    result = run_batch(program, BatchParams.repeat(program, 4), world,
                       RunOptions(duration=0.01, seed=5, record=True))
    start = result.timeseries["angle"][0]  # (sims, channels)
    assert len({tuple(row) for row in start}) == 4
    # seated: the lower ankle is back at its rest height (5 cm), so a foot touches the ground
    assert result.timeseries["contact"][0].any(axis=1).all()
    assert not any(s.fell for s in result.sims)
