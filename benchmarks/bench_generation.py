"""One generation of the gain search on the native step and on the numpy step, in one run.

    python benchmarks/bench_generation.py [--population 16] [--duration 10] [--repeat 3] [--json out.json]

A generation is what `fsmtool optimize` simulates per step of the search (optimize.search.simulate_points):
``--population`` candidates of the walk around the shipped gains (normal, 0.3 in log-gain units: the default
sigma), as one batch at the default 0.5 ms control, on all cores. Each step runs in its own subprocess
(FSMTOOL_NATIVE=1 or 0), alternately, ``--repeat`` times; the fastest of each is kept (other processes
only ever make a run slower) and the spread is printed. Both must give the same scores' inputs (checked).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MACHINE = ROOT / "machines" / "walk.yaml"


def generation(population: int, duration: float) -> dict:
    import numpy as np

    from fsmtool.load import load_file
    from fsmtool.optimize.engine import SearchRun
    from fsmtool.optimize.search import SearchConfig, simulate_points
    from fsmtool.spec.search import Search

    walk = load_file(MACHINE)
    space = SearchRun(Search("bench", str(MACHINE), walk, (), (), ()), None).space
    config = SearchConfig(population=population, duration=duration)
    points = np.random.default_rng(0).normal(0.0, config.sigma, (population, space.dimension))
    simulate_points(space, points[:1], SearchConfig(population=1, duration=0.1))  # warm up
    wall, cpu = time.perf_counter(), time.process_time()
    sims = simulate_points(space, points, config)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    return {"wall_s": wall, "cpu_s": cpu, "physics_steps": sum(s.physics_steps for s in sims),
            "fell": sum(s.fell for s in sims), "distance": [s.distance_m for s in sims]}


def _child(population: int, duration: float, step: str) -> dict:
    env = {**os.environ, "FSMTOOL_NATIVE": "1" if step == "native" else "0"}
    out = subprocess.run([sys.executable, __file__, "--child", json.dumps([population, duration])],
                         capture_output=True, text=True, check=True, cwd=ROOT, env=env)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--population", type=int, default=16)
    parser.add_argument("--duration", type=float, default=10.0)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--json", type=Path)
    parser.add_argument("--child", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        print(json.dumps(generation(*json.loads(args.child))))
        return
    runs = {"native": [], "numpy": []}
    load = os.getloadavg()[0]
    for _ in range(args.repeat):
        for step in runs:
            runs[step].append(_child(args.population, args.duration, step))
    native, numpy_ = runs["native"], runs["numpy"]
    gap = max(abs(a - b) / max(abs(a), 1e-9) for a, b in zip(native[0]["distance"], numpy_[0]["distance"],
                                                                strict=True))
    print(f"generation of {args.population} x {args.duration:g} s, control 0.5 ms, load {load:.1f} -> "
          f"{os.getloadavg()[0]:.1f}; {native[0]['fell']} of {args.population} fell; "
          f"distances agree within {gap:.1e} relative")
    for step, rows in runs.items():
        walls = sorted(r["wall_s"] for r in rows)
        print(f"  {step:6s}: wall {walls[0]:.2f} s (runs {', '.join(f'{w:.2f}' for w in walls)}), "
              f"CPU {min(r['cpu_s'] for r in rows):.2f} s")
    best = {step: min(r["wall_s"] for r in rows) for step, rows in runs.items()}
    pairs = [b["wall_s"] / a["wall_s"] for a, b in zip(native, numpy_, strict=True)]
    print(f"  native is {best['numpy'] / best['native']:.2f}x faster (best against best); per pair "
          f"{min(pairs):.2f}x to {max(pairs):.2f}x")
    if args.json:
        args.json.write_text(json.dumps(runs, indent=1))


if __name__ == "__main__":
    main()
