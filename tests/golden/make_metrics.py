"""Record tests/golden/metrics.json: the metrics of every shipped machine, composite and scenario run.

Regenerate with ``python tests/golden/make_metrics.py`` from the repository root. It records on the numpy
step (FSMTOOL_NATIVE=0, the bit-for-bit reference) and only the runs not yet recorded: a recorded entry is
the reference and is kept as it stands, figures added to the metrics since included, so that a new
machine or scenario never rewrites an old figure. ``--rewrite`` records every run afresh, for a change
that is meant to move figures (say so in the commit). tests/test_golden.py compares today's runs with it.
"""

from __future__ import annotations

import json
import os
import sys
from functools import cache
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from fsmtool.load import load_file  # noqa: E402
from fsmtool.spec.composite import Composite  # noqa: E402
from fsmtool.spec.machine import Machine  # noqa: E402

GOLDEN = Path(__file__).with_name("metrics.json")
MACHINES = ROOT / "machines"
# scenario -> the machine it is run with; a planar scenario not named here runs with the walk, one with
# sideways pushes (3D models only: a planar machine refuses it) with walk3d
SCENARIOS = {"stand-pushes": "stand", "stand3d-pushes": "stand3d", "stand3d-side-pushes-1s": "stand3d_firm",
             "humanoid-stand-pushes": "dm_humanoid/stand", "humanoid-side-pushes": "dm_humanoid/walk"}
DROP = ("wall_s",)  # measured, not simulated


def label_of(path: Path) -> str:
    """A machine's label: its path under machines/ without '.yaml' ('walk', 'dm_walker/walk')."""
    return path.relative_to(MACHINES).with_suffix("").as_posix()


@cache
def cases() -> dict[str, tuple[Path, Path | None]]:
    """label -> (machine file, scenario file or None) for every run recorded: each shipped machine and
    composite at its natural duration, each shipped scenario with the machine it is for."""
    out: dict[str, tuple[Path, Path | None]] = {}
    for path in sorted(MACHINES.rglob("*.yaml")):
        if isinstance(load_file(path), Machine | Composite):
            out[label_of(path)] = (path, None)
    for path in sorted((MACHINES / "scenarios").glob("*.yaml")):
        lateral = any(push.lateral for push in load_file(path).pushes)
        machine = SCENARIOS.get(path.stem, "walk3d" if lateral else "walk")
        out[f"{machine}+{path.stem}"] = (MACHINES / f"{machine}.yaml", path)
    return out


def package_of(label: str) -> str | None:
    """The Python package a run's model is read from (dm_control, gymnasium), None for a bundled model."""
    spec = load_file(cases()[label][0])
    return getattr(getattr(spec, "model", None), "package", None)


def measure_one(label: str) -> dict:
    """The metrics of the run ``label`` on the step the environment selects, as JSON would give them."""
    from fsmtool.sim.trial import simulate

    machine, scenario = cases()[label]
    metrics = simulate(load_file(machine), scenario=load_file(scenario) if scenario else None).metrics
    return json.loads(json.dumps({k: v for k, v in metrics.items() if k not in DROP}, sort_keys=True))


def record(rewrite: bool = False) -> list[str]:
    """Write metrics.json on the numpy step; returns the labels recorded now."""
    os.environ["FSMTOOL_NATIVE"] = "0"  # the numpy step: the reference every other step is held to
    golden = {} if rewrite or not GOLDEN.exists() else json.loads(GOLDEN.read_text(encoding="utf-8"))
    new = [label for label in cases() if label not in golden]
    for label in new:
        golden[label] = measure_one(label)
    GOLDEN.write_text(json.dumps(golden, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    return new


if __name__ == "__main__":
    recorded = record(rewrite="--rewrite" in sys.argv[1:])
    print(f"wrote {GOLDEN}: recorded {', '.join(recorded) or 'nothing new'}")
