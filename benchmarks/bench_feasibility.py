"""Benchmark: wall time of `fsmtool validate` with feasibility on every shipped machine, and its parts.

Run: python benchmarks/bench_feasibility.py [--repeat N] [FILE ...]
Prints, per machine, the median wall time of a fresh `fsmtool validate` process (what a user waits for)
next to the same with --no-feasibility, then an in-process breakdown (model, NLP build, checks).
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BUDGET = 2.0  # [s] issue 5: validate with feasibility on a shipped machine


def _wall(args: list[str], repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", "fsmtool", "validate", *args], cwd=ROOT, check=False,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def _breakdown(path: Path) -> dict[str, float]:
    """Seconds spent in each part of one in-process feasibility check (cold caches)."""
    from fsmtool.check.feasibility import check_machine_feasibility, engine
    from fsmtool.load import load_machine

    engine._engine.cache_clear()
    machine = load_machine(path)
    t0 = time.perf_counter()
    import casadi  # noqa: F401
    import mujoco  # noqa: F401

    t1 = time.perf_counter()
    eng = engine.engine_for(machine.model)
    t2 = time.perf_counter()
    for mode in {"l", "r"}:
        eng.nlp(mode)
    t3 = time.perf_counter()
    check_machine_feasibility(machine)
    t4 = time.perf_counter()
    check_machine_feasibility(machine)
    t5 = time.perf_counter()
    return {"import casadi+mujoco": t1 - t0, "symbolic model": t2 - t1, "NLP build": t3 - t2,
            "checks (cold)": t4 - t3, "checks (warm)": t5 - t4}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="*", type=Path)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    files = args.files or sorted((ROOT / "machines").glob("*.yaml"))
    print(f"{'machine':<28} {'validate':>9} {'--no-feas':>9} {'feasibility':>11}  budget {BUDGET:.1f} s")
    worst = 0.0
    for path in files:
        rel = str(path.relative_to(ROOT)) if path.is_absolute() else str(path)
        full = _wall([rel], args.repeat)
        bare = _wall(["--no-feasibility", rel], args.repeat)
        worst = max(worst, full)
        print(f"{rel:<28} {full:9.2f} {bare:9.2f} {full - bare:11.2f}  {'ok' if full < BUDGET else 'OVER'}")
    print(f"worst: {worst:.2f} s wall (median of {args.repeat})")
    print("in-process breakdown of the first file [s]:")
    for part, seconds in _breakdown(ROOT / files[0] if not files[0].is_absolute() else files[0]).items():
        print(f"  {part:<22} {seconds:6.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
