"""The shipped composite walk_run (stand, walk faster and faster, run) and a schedule of other times."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from fsmtool.load import load_file
from fsmtool.sim.trial import simulate
from fsmtool.spec import Composite

MACHINES = Path(__file__).resolve().parents[1] / "machines"
pytestmark = pytest.mark.physics


def window_speed(timeseries, start: float, end: float) -> float:
    """[m/s] centre-of-mass speed between two times of a recorded run."""
    t, x = timeseries["time"], timeseries["com"][:, 0]
    i, j = np.searchsorted(t, [start, end])
    return float((x[j] - x[i]) / (t[j] - t[i]))


@pytest.fixture(scope="module")
def walk_run():
    spec = load_file(MACHINES / "walk_run.yaml")
    return spec, simulate(spec, record=True)


def test_walk_run_reproduces_the_course_schedule(walk_run):
    spec, run = walk_run
    metrics = run.metrics
    assert isinstance(spec, Composite) and metrics["duration_s"] == pytest.approx(23.0)
    assert not metrics["fell"], metrics["fall_reason"]
    stand, walk, sprint = metrics["segments"]
    assert [s["machine"] for s in metrics["segments"]] == ["stand", "walk", "run"]
    assert abs(stand["distance_m"]) < 0.1
    assert walk["t_start"] == pytest.approx(3.0, abs=1e-3)
    # The run starts at the first end of a walk cycle at or after 13 s: the walk's last (mirrored)
    # state is the one that ends there, and no walk cycle ended between 13 s and the switch.
    timeline = metrics["timeline"]
    switch = next(i for i, e in enumerate(timeline) if e["segment"] == 2)
    assert sprint["t_start"] == timeline[switch]["t"] >= 13.0
    last_walk = timeline[switch - 1]
    assert (last_walk["state"], last_walk["stance"]) == ("reach", "right")
    cycle_ends = [e["t"] for e in timeline[:switch] if e["segment"] == 1 and e["state"] == "lift"
                  and e["stance"] == "left" and 13.0 <= e["t"]]
    assert cycle_ends == []
    assert sprint["mean_speed_mps"] > walk["mean_speed_mps"]
    assert sprint["flight_fraction"] >= 0.15


def test_walk_speeds_up_as_its_states_shrink(walk_run):
    """Beyond the speeding up from rest: the walk alone settles, the ramped walk keeps gaining."""
    spec, run = walk_run
    ramped = window_speed(run.timeseries, 11.0, 13.0) - window_speed(run.timeseries, 6.0, 8.0)
    stand, walk = spec.segments[:2]
    steady_spec = Composite(spec.name, (stand, replace(walk, durations=None)))
    steady = simulate(steady_spec, duration=13.0, record=True)
    settled = window_speed(steady.timeseries, 11.0, 12.9) - window_speed(steady.timeseries, 6.0, 8.0)
    assert ramped >= 0.05
    assert ramped > settled + 0.04


def test_a_composite_with_other_times_works_as_well(tmp_path):
    text = (MACHINES / "walk_run.yaml").read_text()
    text = text.replace("until: 3.0", "until: 2.0").replace("until: 13.0", "until: 8.0")
    text = text.replace("until: 23.0", "until: 15.0")
    for name in ("stand.yaml", "walk.yaml", "run.yaml"):
        (tmp_path / name).write_text((MACHINES / name).read_text())
    (tmp_path / "other.yaml").write_text(text)
    metrics = simulate(load_file(tmp_path / "other.yaml")).metrics
    assert not metrics["fell"], metrics["fall_reason"]
    stand, walk, sprint = metrics["segments"]
    assert metrics["duration_s"] == pytest.approx(15.0)
    assert walk["t_start"] == pytest.approx(2.0, abs=1e-3)
    assert 8.0 <= sprint["t_start"] < 9.5
    assert abs(stand["distance_m"]) < 0.1
    assert sprint["mean_speed_mps"] > walk["mean_speed_mps"] > 0.5
    assert sprint["flight_fraction"] >= 0.15
