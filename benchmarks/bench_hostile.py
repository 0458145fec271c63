"""How long each hostile case takes to answer, against issue 9's bound (under 5 s each on 2 cores).

Runs every case of tests/hostile/ as the test runner does (same sandbox and fixtures), one at a time,
and prints the wall time of each and the slowest. Run it on an idle machine:
    python benchmarks/bench_hostile.py
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from test_hostile import CASES, _run, _setup, place  # noqa: E402

BOUND = 5.0  # [s] issue 9: every case answers under this on 2 cores


def time_case(case: Path) -> float:
    spec = yaml.safe_load((case / "case.yaml").read_text(encoding="utf-8"))
    with tempfile.TemporaryDirectory() as tmp:
        _, cwd, home = place(case, Path(tmp))
        undo: list = []
        try:
            _setup(spec.get("setup"), cwd, undo)
            start = time.perf_counter()
            _run(spec["args"], cwd, home, 120.0, spec.get("env"))
            return time.perf_counter() - start
        finally:
            for step in undo:
                step()


def main() -> int:
    times = {case.name: time_case(case) for case in CASES}
    for name, seconds in times.items():
        print(f"{seconds:6.2f} s  {name}{'  OVER' if seconds >= BOUND else ''}")
    worst = max(times, key=times.get)
    print(f"{len(times)} cases; slowest {times[worst]:.2f} s ({worst}); bound {BOUND} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
