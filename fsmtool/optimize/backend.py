"""Where a generation's batches run: here (the batched interpreter), or as Ray tasks on a cluster.

A batch is every candidate of a generation in one scenario (scenarios with other terrain are other
MuJoCo models, so each is its own batch). ``run_batch_task`` is the one function both backends run, on
plain inputs, and it returns plain numbers: the same batch gives the same figures wherever it runs.
"""

from __future__ import annotations

import copyreg
import types
from dataclasses import dataclass

import numpy as np

from fsmtool.errors import FsmtoolError, UsageError

BACKENDS = ("local", "ray")
RAY_EXTRA = "pip install 'fsmtool[ray]'"  # the extra that installs Ray


@dataclass(frozen=True)
class BatchTask:
    """Every candidate of a generation in one scenario: what a backend runs."""

    space: object  # a ParamSpace (frozen specs: picklable for Ray, see _register_reducers)
    points: np.ndarray  # (n, dimension)
    scenario: object  # a Scenario; an empty one is level ground
    duration: float  # [s]
    seed: int
    control_dt: float | None = None  # [s]
    naturalness: bool = False  # record the run; measure its naturalness and walk figures (fsmtool.analysis)


def run_batch_task(task: BatchTask) -> list[dict]:
    """Simulate every point of ``task`` as one batch; the figures (objective.figures) of each."""
    from fsmtool.body import body_of
    from fsmtool.optimize.objective import figures
    from fsmtool.sim.params import BatchParams
    from fsmtool.sim.program import compile_program
    from fsmtool.sim.run import RunOptions, run_batch
    from fsmtool.spec.scenario import Scenario

    programs = [compile_program(task.space.machine_at(x)) for x in task.points]
    options = RunOptions(duration=task.duration, control_dt=task.control_dt, seed=task.seed,
                         record=task.naturalness)
    body = body_of(task.space.spec)
    world, biped = None, body.biped
    if task.scenario != Scenario():
        from fsmtool.sim.world import World

        world = World(task.scenario, body, task.duration)
        biped = world.biped
    result = run_batch(programs[0], BatchParams.stack(programs), biped, options, world=world)
    out = [figures(sim) for sim in result.sims]
    if task.naturalness:
        from fsmtool.analysis.gait import batch_naturalness
        from fsmtool.analysis.walk_terms import batch_figures
        from fsmtool.optimize.objective import NOT_FINITE

        walks = batch_figures(result.timeseries, programs[0], biped)
        values = batch_naturalness(result.timeseries, programs[0])
        for run, value, walk in zip(out, values, walks, strict=True):
            run["naturalness"] = float(value)
            run["gait"] = {k: v if np.isfinite(v) else NOT_FINITE for k, v in walk.items()}
    return out


class LocalBackend:
    """Batches one after another in this process (each batch uses every core through MuJoCo's threads)."""

    name = "local"

    def map(self, tasks: list[BatchTask]) -> list[list[dict]]:
        return [run_batch_task(t) for t in tasks]

    def close(self) -> None:
        pass


class RayBackend:
    """Batches as Ray tasks, all of a generation at once; results in the order of the tasks."""

    name = "ray"

    def __init__(self, address: str | None = None, num_cpus: int | None = None) -> None:
        ray = require_ray()
        _register_reducers()
        self.ray, self.started = ray, False
        if not ray.is_initialized():
            try:
                if address:
                    ray.init(address=address, log_to_driver=False)
                else:  # its workers import this very fsmtool, not another one installed
                    ray.init(num_cpus=num_cpus, include_dashboard=False, log_to_driver=False,
                             runtime_env={"env_vars": {"PYTHONPATH": _package_root()}})
            except (ConnectionError, RuntimeError, ValueError) as exc:
                raise FsmtoolError(f"cannot start or reach Ray ({address or 'a local Ray'}): "
                                   f"{str(exc).splitlines()[0][:200]}") from None
            self.started = True
        self.remote = ray.remote(num_cpus=1)(run_batch_task)

    def map(self, tasks: list[BatchTask]) -> list[list[dict]]:
        futures = [self.remote.remote(t) for t in tasks]
        try:
            return self.ray.get(futures)
        except self.ray.exceptions.RayError as exc:
            raise FsmtoolError(f"a Ray task failed: {str(exc).splitlines()[0][:300]}") from None

    def close(self) -> None:
        if self.started:
            self.ray.shutdown()


def require_ray():
    """The ray package, or a clear error naming the extra that installs it."""
    try:
        import ray
    except ImportError:
        raise UsageError(f"--backend ray needs Ray: {RAY_EXTRA}") from None
    return ray


def check_backend(name: str, address: str | None = None) -> None:
    """UsageError for another name, an address without Ray or Ray missing: what ``backend`` would refuse,
    found before anything is written."""
    if name not in BACKENDS:
        raise UsageError(f"unknown backend {name!r}; available: {', '.join(BACKENDS)}")
    if name == "local" and address:
        raise UsageError("--address names a Ray cluster: it goes with --backend ray")
    if name == "ray":
        require_ray()


def backend(name: str, address: str | None = None, num_cpus: int | None = None):
    """The backend called ``name``; UsageError for another name or an address without Ray."""
    check_backend(name, address)
    if name == "local":
        return LocalBackend()
    return RayBackend(address, num_cpus)


def _package_root() -> str:
    """The folder this fsmtool is imported from, first on a local Ray worker's path."""
    import os
    from pathlib import Path

    import fsmtool

    root = str(Path(fsmtool.__file__).resolve().parents[1])
    rest = os.environ.get("PYTHONPATH")
    return f"{root}{os.pathsep}{rest}" if rest else root


def _register_reducers() -> None:
    """Specs freeze their mappings as mappingproxy, which pickle refuses: send them as plain dicts (the
    receiving side rebuilds the proxy). Only fsmtool's own task objects are pickled, by Ray, to its own
    workers; nothing fsmtool reads from a file is ever unpickled."""
    copyreg.pickle(types.MappingProxyType, _proxy)


def _proxy(mapping):
    return types.MappingProxyType, (dict(mapping),)
