"""The studio's update time (issue 23: <= 1 s on 2 cores): from a save of walk.yaml (10 s shown) to the
page's new data, and from a slider's edit to it, measured in one run on this machine:
    python benchmarks/bench_studio.py
"""

from __future__ import annotations

import shutil
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

BOUND = 1.0  # [s] issue 23
REPEATS = 5


def main() -> int:
    from fsmtool.cli.checked import check_file
    from fsmtool.studio.session import Session

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "walk.yaml"
        shutil.copy(ROOT / "machines" / "walk.yaml", path)
        path.write_text(path.read_text().replace("model: ../", "model: "))
        session = Session(path, check_file, duration=10.0)
        threading.Thread(target=session.watch, daemon=True).start()
        saves, edits = [], []
        for i in range(REPEATS):
            start, version = time.perf_counter(), session.version
            path.write_text(path.read_text() + f"\n# save {i}\n")
            session.state(version, 30.0)
            saves.append(time.perf_counter() - start)
            knob = session.data["knobs"][0]
            start = time.perf_counter()
            session.edit(knob["pointer"], knob["value"] * (1.01 if i % 2 else 0.99))
            edits.append(time.perf_counter() - start)
        session.stop()
    save, edit = statistics.median(saves), statistics.median(edits)
    print(f"walk.yaml, 10 s shown: save -> new data {save:.2f} s, slider edit -> new data {edit:.2f} s "
          f"(medians of {REPEATS}; bound {BOUND} s); the run itself {session.run_s:.2f} s of the last")
    return 0 if max(save, edit) <= BOUND else 1


if __name__ == "__main__":
    raise SystemExit(main())
