"""Write tests/golden/metrics.json: the metrics of every shipped machine, composite and scenario run.

Run from a checkout whose interpreter is the reference (python tests/golden/make_metrics.py); the test
test_golden_metrics compares today's runs with it, number for number.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from fsmtool.load import load_file  # noqa: E402
from fsmtool.sim.trial import simulate  # noqa: E402

MACHINES = ("stand", "walk", "run", "simbicon_walk", "walk_run")
# scenario -> the machine it is run with (a stand scenario with the stand, every other one with the walk)
SCENARIOS = {"stand-pushes": "stand"}
DROP = ("wall_s",)  # measured, not simulated


def runs():
    for name in MACHINES:
        yield name, load_file(ROOT / "machines" / f"{name}.yaml"), None, None
    for path in sorted((ROOT / "machines" / "scenarios").glob("*.yaml")):
        scenario = load_file(path)
        if any(push.lateral for push in scenario.pushes):
            continue  # sideways pushes are for 3D models; these machines are planar and refuse them
        machine = SCENARIOS.get(path.stem, "walk")
        spec = load_file(ROOT / "machines" / f"{machine}.yaml")
        yield f"{machine}+{path.stem}", spec, scenario, None


def measure() -> dict:
    out = {}
    for label, spec, scenario, _ in runs():
        metrics = simulate(spec, scenario=scenario).metrics
        out[label] = {k: v for k, v in metrics.items() if k not in DROP}
    return out


if __name__ == "__main__":
    target = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).with_name("metrics.json")
    target.write_text(json.dumps(measure(), indent=1, sort_keys=True) + "\n")
    print(f"wrote {target}")
