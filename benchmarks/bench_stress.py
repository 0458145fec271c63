"""What a push-recovery map costs against the same runs as one plain native batch (issue 24: <= 1.1x).

A 256-cell map of the shipped walk (16 impulses x 8 phases x 2 directions, forward and backward in the
plane) runs as one batch with one probe push per simulation, plus the undisturbed
run that finds the cycle. The baseline is the same 256 simulations for the same duration with no push,
one native batch. Both are timed in this one run, on this machine:
    python benchmarks/bench_stress.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

BOUND = 1.1  # issue 24: the map costs at most this times the plain batch


def main() -> int:
    from fsmtool.load import load_file
    from fsmtool.robust.pushmap import MapPlan, push_map
    from fsmtool.sim.params import BatchParams
    from fsmtool.sim.trial import Trial

    walk = load_file(ROOT / "machines" / "walk.yaml")
    plan = MapPlan(tuple(float(j) for j in range(5, 85, 5)), tuple(i / 8 for i in range(8)), (0.0, 180.0))
    push_map(walk, MapPlan((10.0,), (0.0,), (0.0,)))  # warm caches (model, imports)
    start = time.perf_counter()
    found = push_map(walk, plan)
    mapped = time.perf_counter() - start
    trial = Trial(walk, duration=found.run_s)
    start = time.perf_counter()
    trial.run(BatchParams.repeat(trial.program, len(plan.cells)))
    plain = time.perf_counter() - start
    ratio = mapped / plain
    print(f"map of {len(plan.cells)} cells, {found.run_s:.1f} s each: {mapped:.2f} s; the same runs as one "
          f"plain batch: {plain:.2f} s; ratio {ratio:.2f} (bound {BOUND})")
    return 0 if ratio <= BOUND else 1


if __name__ == "__main__":
    raise SystemExit(main())
