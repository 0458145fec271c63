"""Ray's overhead per generation of a search, against the local backend, on the same batches.

    python benchmarks/bench_search.py [--population 16] [--duration 2] [--scenarios 2] [--repeat 3]
                                      [--address ADDR] [--json out.json]

One generation is ``--scenarios`` batches (one per scenario: flat ground and pushes) of ``--population``
candidates of the walk, ``--duration`` s each. The local backend runs them one after another in this
process; Ray sends each to a task (a local Ray of the machine's CPUs, or the cluster at ``--address``).
The overhead is Ray's wall time per generation minus the local one; a Ray start is timed apart. Each is
the fastest of ``--repeat`` generations: other processes only ever make a generation slower. Both must
give the same figures, which this checks too.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # this checkout's fsmtool, here and (through it) on the Ray workers
MACHINE = ROOT / "machines" / "walk.yaml"


def tasks(population: int, duration: float, scenarios: int):
    from fsmtool.load import load_file
    from fsmtool.optimize.backend import BatchTask
    from fsmtool.optimize.engine import SearchRun
    from fsmtool.spec.scenario import Push, Scenario
    from fsmtool.spec.search import Search

    walk = load_file(MACHINE)
    search = Search("bench", str(MACHINE), walk, (), (), ())
    space = SearchRun(search, None).space
    points = np.random.default_rng(0).normal(0.0, 0.2, (population, space.dimension))
    worlds = [Scenario(), Scenario(pushes=(Push(at=0.5, force=300.0, every=1.0, alternate=True),))]
    return [BatchTask(space, points, worlds[i % len(worlds)], duration, 0) for i in range(scenarios)]


def fastest(backend, batches, repeat: int) -> tuple[float, list]:
    best, out = float("inf"), None
    for _ in range(repeat):
        start = time.perf_counter()
        out = backend.map(batches)
        best = min(best, time.perf_counter() - start)
    return best, out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--population", type=int, default=16)
    parser.add_argument("--duration", type=float, default=2.0)
    parser.add_argument("--scenarios", type=int, default=2)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--address")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    from fsmtool.optimize.backend import LocalBackend, RayBackend

    batches = tasks(args.population, args.duration, args.scenarios)
    local_s, local = fastest(LocalBackend(), batches, args.repeat)
    start = time.perf_counter()
    ray = RayBackend(args.address)
    fastest(ray, batches[:1], 1)  # workers start and import fsmtool and MuJoCo: timed with the start
    startup_s = time.perf_counter() - start
    ray_s, remote = fastest(ray, batches, args.repeat)
    ray.close()
    figures = {"cpus": len(os.sched_getaffinity(0)), "population": args.population,
               "duration_s": args.duration,
               "scenarios": args.scenarios, "local_generation_s": local_s, "ray_generation_s": ray_s,
               "ray_overhead_per_generation_s": ray_s - local_s, "ray_start_s": startup_s,
               "same_figures": local == remote}
    print(json.dumps(figures, indent=2))
    if args.json:
        args.json.write_text(json.dumps(figures, indent=2) + "\n")


if __name__ == "__main__":
    main()
