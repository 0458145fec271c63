"""Every shipped machine's gait cycles against its own controller: a walk is a walk and a run a run, and the
analysis cuts one cycle per stride, each as long as the FSM's own cycle (from one entry into the state its
cycle starts with to the next, read from the recorded phase).

This is what caught dm_control's walker read as a run of 303 steps/min: its flat capsule foot hops 1 mm
off the ground for 27 ms within each stance, which cut each 0.79 s stride into a 0.31 s and a 0.48 s
"cycle" with 27 ms of "flight" (cycles.MIN_SWING).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from fsmtool.analysis.cycles import MIXED, RUN, WALK
from fsmtool.analysis.gait import analyse
from fsmtool.analysis.series import run_series
from fsmtool.load import load_file
from fsmtool.sim.trial import simulate

MACHINES = Path(__file__).resolve().parents[1] / "machines"
NOT_MACHINES = {"scenarios", "searches"}  # folders of machines/ that hold other files
SHIPPED = sorted(p for p in [*MACHINES.glob("*.yaml"), *MACHINES.glob("*/*.yaml")]
                 if p.parent.name not in NOT_MACHINES)
# the gaits that are no walk (every other shipped machine that steps is one); a stand has no cycle
KINDS = {"run.yaml": RUN, "run_robust.yaml": RUN, "walk_run.yaml": MIXED}
SEGMENT_KINDS = {"walk_run.yaml": [None, WALK, RUN]}
DURATION = {"walk_run.yaml": 26.0}  # [s] its run lasts from 13 to 23 s
PACKAGES = {"dm_walker": "dm_control", "walker2d": "gymnasium"}  # the bodies other packages ship
SETTLE = 2.0  # [s] cycles starting earlier are the start from rest
pytestmark = [pytest.mark.slow, pytest.mark.physics]


def fsm_cycles(run, segment: int) -> np.ndarray:
    """[s] the times the controller enters its cycle's first state in ``segment`` (after a cycle's last)."""
    program = run.program
    phase = np.asarray(run.timeseries["phase"], int)
    time = np.asarray(run.timeseries["time"], float)
    change = np.flatnonzero(phase[1:] != phase[:-1]) + 1
    prev = phase[change - 1]
    closes = (program.cycle_end[prev] & (program.segment[prev] == segment)
              & (program.successor[prev] == phase[change]))
    return time[change[closes]]


def expected_kind(path: Path) -> str | None:
    return None if "stand" in path.stem else KINDS.get(path.name, WALK)


def check_strides(run, gait) -> None:
    """Per segment and leg: each steady cycle lasts one of the controller's cycles, and on average as long."""
    time = np.asarray(run.timeseries["time"], float)
    for seg in gait.segments:
        starts = fsm_cycles(run, seg.segment)
        for side in (0, 1):
            mine = [c for c in seg.cycles if c.side == side and time[c.start] >= SETTLE]
            if not mine:
                continue
            first, last = time[mine[0].start], time[mine[-1].end]
            # the controller's cycles over the same time (a turn's segment is short: its cycles overlap)
            periods = np.array([b - a for a, b in zip(starts[:-1], starts[1:], strict=True)
                                if a < last and b > first])
            assert periods.size >= len(mine), (seg.machine, side, periods.size, len(mine))
            strides = np.array([c.stride_time for c in mine])
            # no cycle is half a stride (a stance cut in two) or two strides (a swing merged away)
            assert strides.min() > 0.75 * periods.min() and strides.max() < 1.25 * periods.max(), (
                seg.machine, side, strides.min(), strides.max(), periods.min(), periods.max())
            assert strides.mean() == pytest.approx(periods.mean(), rel=0.05), seg.machine


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: str(p.relative_to(MACHINES)))
def test_a_shipped_machine_cuts_one_cycle_per_stride_of_its_kind(path):
    if path.parent.name in PACKAGES:
        pytest.importorskip(PACKAGES[path.parent.name])
    run = simulate(load_file(path), duration=DURATION.get(path.name, 12.0), record=True)
    gait = analyse(run_series(run))
    metrics = gait.to_metrics()
    assert not run.metrics["fell"]
    assert metrics["kind"] == expected_kind(path)
    if path.name in SEGMENT_KINDS:
        assert [s["kind"] for s in metrics["segments"]] == SEGMENT_KINDS[path.name]
    if metrics["kind"] is None:
        assert metrics["cycles"] == {"left": 0, "right": 0}
        return
    assert min(metrics["cycles"].values()) >= 2
    check_strides(run, gait)


def test_dm_walker_at_its_models_own_timestep_is_a_walk():
    """dm_control's walker.xml steps at 2.5 ms (Euler); the machine's 1 ms is an override. The rules are in
    seconds, so the same walk at the model's own step is cut the same way."""
    pytest.importorskip("dm_control")
    spec = load_file(MACHINES / "dm_walker" / "walk.yaml")
    spec = replace(spec, physics=replace(spec.physics, timestep=0.0025))
    run = simulate(spec, duration=12.0, record=True)
    assert float(run.timeseries["time"][1] - run.timeseries["time"][0]) == pytest.approx(0.0025)
    gait = analyse(run_series(run))
    metrics = gait.to_metrics()
    assert not run.metrics["fell"] and metrics["kind"] == WALK and metrics["flight_share"] == 0.0
    check_strides(run, gait)
