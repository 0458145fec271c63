"""Benchmark: wall time of `fsmtool validate` with feasibility on every shipped machine, and its parts.

Run: python benchmarks/bench_feasibility.py [--repeat N] [FILE ...]
Prints, per machine, the median wall time of a fresh `fsmtool validate` process (what a user waits for)
next to the same with --no-feasibility and the budget it is held to (issue 21: 1.5 s on a planar body,
3 s on a 3D one), then an in-process breakdown (imports, the rigid-body model, NLP build, checks).
Timings are printed, never asserted: a shared machine's load moves them.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

from fsmtool.errors import FsmtoolError

ROOT = Path(__file__).resolve().parent.parent
BUDGET = {"planar": 1.5, "3d": 3.0}  # [s] issue 21: validate with feasibility on a shipped machine


def _wall(args: list[str], repeat: int) -> tuple[float, float]:
    """Median wall and CPU (user + sys) seconds of a fresh `fsmtool validate` process."""
    walls, cpus = [], []
    for _ in range(repeat):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", "fsmtool", "validate", *args], cwd=ROOT, check=False,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        walls.append(time.perf_counter() - start)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return statistics.median(walls), statistics.median(cpus)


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
    from fsmtool.check.feasibility.rigid import _import_adam

    _import_adam()  # adam's algorithms without its own MuJoCo reader (and scipy)

    t2 = time.perf_counter()
    eng = engine.engine_for(machine.model)
    t3 = time.perf_counter()
    check_machine_feasibility(machine)  # builds the planted models, witnesses and NLPs it needs
    t4 = time.perf_counter()
    check_machine_feasibility(machine)
    t5 = time.perf_counter()
    return {"import casadi+mujoco": t1 - t0, "import adam": t2 - t1, "symbolic model": t3 - t2,
            "checks (cold)": t4 - t3, "checks (warm)": t5 - t4, "NLPs built": len(eng._nlp)}


def _files() -> list[Path]:
    """Every shipped machine and composite, those binding other packages' models included."""
    folders = (ROOT / "machines" / "dm_walker", ROOT / "machines" / "walker2d")
    bound = [path for folder in folders for path in sorted(folder.glob("*.yaml"))]
    return sorted((ROOT / "machines").glob("*.yaml")) + bound


def _kind(path: Path) -> str:
    from fsmtool.body import body_of
    from fsmtool.load import load_file

    return "3d" if body_of(load_file(str(path))).biped.channel_set.spatial else "planar"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="*", type=Path)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    files = args.files or _files()
    load = os.getloadavg()[0]
    print(f"load average {load:.1f} on {os.cpu_count()} cores; seconds, median of {args.repeat}")
    print(f"{'file':<46} {'wall':>6} {'cpu':>6} {'wall --no-feasibility':>22} {'budget':>7}")
    for path in files:
        rel = str(path.relative_to(ROOT)) if path.is_absolute() else str(path)
        budget = BUDGET[_kind(ROOT / rel)]
        full, cpu = _wall([rel], args.repeat)
        bare, _ = _wall(["--no-feasibility", rel], args.repeat)
        print(f"{rel:<46} {full:6.2f} {cpu:6.2f} {bare:22.2f} {budget:7.1f}  "
              f"{'within' if cpu <= budget else 'OVER'} (CPU)")
    first = files[0] if files[0].is_absolute() else ROOT / files[0]
    try:
        parts = _breakdown(first)
    except FsmtoolError:  # a composite or scenario: no single machine to break down
        return 0
    print(f"in-process breakdown of {first.name} [s]:")
    for part, value in parts.items():
        print(f"  {part:<22} {value:6.3f}" if isinstance(value, float) else f"  {part:<22} {value:6d}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
