"""Where a generation's batches run: here (the batched interpreter), or as Ray tasks on a cluster.

A batch is every candidate of a generation in one scenario (scenarios with other terrain are other
MuJoCo models, so each is its own batch). ``run_batch_task`` is the one function both backends run, on
plain inputs, and it returns plain numbers: the same batch gives the same figures wherever it runs.
"""

from __future__ import annotations

import copyreg
import re
import types
from dataclasses import dataclass

import numpy as np

from fsmtool.errors import FsmtoolError, UsageError
from fsmtool.findings import printable

BACKENDS = ("local", "ray")
RAY_EXTRA = "pip install 'fsmtool[ray]'"  # the extra that installs Ray
CONNECT_TIMEOUT = 5.0  # [s] for a Ray head at HOST:PORT to accept a connection before fsmtool gives up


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
    from fsmtool.optimize.objective import figures
    from fsmtool.sim.trial import Trial

    trial = Trial(task.space.spec, task.scenario, seed=task.seed, control_dt=task.control_dt,
                  duration=task.duration, record=task.naturalness)
    result = trial.run_specs([task.space.machine_at(x) for x in task.points])
    programs, biped = [trial.program], trial.biped
    out = [figures(sim) for sim in result.sims]
    if task.naturalness:
        from fsmtool.analysis.gait import batch_naturalness
        from fsmtool.analysis.walk_terms import batch_figures
        from fsmtool.optimize.objective import NOT_FINITE

        reference = task.space.spec.analysis.reference  # the machine's (composite's) choice; None: default
        walks = batch_figures(result.timeseries, programs[0], biped, reference)
        values = batch_naturalness(result.timeseries, programs[0], reference)
        for run, value, walk in zip(out, values, walks, strict=True):
            run["naturalness"] = float(value)
            run["gait"] = {k: v if np.isfinite(v) else NOT_FINITE for k, v in walk.items()}
    return out


def split_tasks(tasks: list[BatchTask], cpus: int) -> list[tuple[int, BatchTask]]:
    """(index of its task, piece) of every task cut into contiguous pieces of its points, about ``cpus``
    pieces in all: each task gets its share of the CPUs, at least one piece, at most one per point."""
    from dataclasses import replace

    share = max(1, -(-cpus // max(1, len(tasks))))  # ceil(cpus / tasks)
    pieces = []
    for index, task in enumerate(tasks):
        for points in np.array_split(task.points, min(share, len(task.points))):
            pieces.append((index, replace(task, points=points)))
    return pieces


def _run_on_node(task: BatchTask) -> tuple[str, list[dict]]:
    """run_batch_task on a Ray worker, with the node it ran on: its address and the start of its id (two
    nodes of one machine share an address)."""
    import ray

    node = f"{ray.util.get_node_ip_address()}/{ray.get_runtime_context().get_node_id()[:8]}"
    return node, run_batch_task(task)


class LocalBackend:
    """Batches one after another in this process (each batch uses every core through MuJoCo's threads)."""

    name = "local"

    def map(self, tasks: list[BatchTask]) -> list[list[dict]]:
        return [run_batch_task(t) for t in tasks]

    def close(self) -> None:
        pass


class BackendError(FsmtoolError):
    """A batch that could not be run where it was sent (a Ray task or node failed): the search stops,
    its checkpoint holding every finished generation."""


class RayBackend:
    """Batches as Ray tasks, all of a generation at once; results in the order of the tasks.

    Without an address it starts a private local Ray (``address="local"``), never one that RAY_ADDRESS
    or Ray's current-cluster file in the temporary folder names: that file is anyone's to write, and a
    cluster runs fsmtool's tasks and sends back pickles (docs/security.md).
    """

    name = "ray"

    def __init__(self, address: str | None = None, num_cpus: int | None = None) -> None:
        ray = require_ray()
        _register_reducers()
        self.ray, self.started, self.address = ray, False, address
        if not ray.is_initialized():
            if address and "://" not in address and address != "auto":
                _reachable(address)  # Ray retries an address where nothing listens for ever
            try:
                if address:
                    ray.init(address=address, log_to_driver=False)
                else:  # its workers import this very fsmtool, not another one installed
                    ray.init(address="local", num_cpus=num_cpus, include_dashboard=False, log_to_driver=False,
                             runtime_env={"env_vars": {"PYTHONPATH": _package_root()}})
            except (ConnectionError, RuntimeError, ValueError) as exc:
                raise FsmtoolError(f"cannot start or reach Ray ({printable(address or 'a local Ray')}): "
                                   f"{_first_line(str(exc), 200)}") from None
            self.started = True
        self.remote = ray.remote(num_cpus=1)(_run_on_node)
        self.nodes: list[str] = []  # the nodes the last generation's tasks ran on

    def where(self) -> str:
        """Which cluster the batches go to, for the CLI to say: a private local Ray or the one named."""
        try:
            cpus = int(self.ray.cluster_resources().get("CPU", 0))
            nodes = sum(1 for n in self.ray.nodes() if n.get("Alive"))
            gcs = self.ray.get_runtime_context().gcs_address if self.address else None
        except Exception:  # noqa: BLE001 - Ray Client may not answer these: the address alone then
            cpus, nodes, gcs = None, None, None
        size = f"{nodes} node(s), {cpus} CPUs" if cpus is not None else "its size unknown"
        if not self.address:
            return f"a private local Ray started for this search ({size})"
        return (f"the Ray cluster at {printable(str(gcs or self.address))} (--address "
                f"{printable(self.address)}; {size})")

    def map(self, tasks: list[BatchTask]) -> list[list[dict]]:
        """Each task split into as many Ray tasks as the cluster has CPUs to share among them (a
        simulation's figures do not depend on the batch it ran in, so the split changes no number)."""
        pieces = split_tasks(tasks, self._cpus())
        futures = [self.remote.remote(piece) for _, piece in pieces]
        try:
            done = self.ray.get(futures)
        except (self.ray.exceptions.RayError, ConnectionError) as exc:
            raise BackendError(f"a Ray task failed{ray_failure(exc)}") from None
        self.nodes = sorted({node for node, _ in done})
        out: list[list[dict]] = [[] for _ in tasks]
        for (index, _), (_, figures) in zip(pieces, done, strict=True):
            out[index].extend(figures)
        return out

    def _cpus(self) -> int:
        try:
            return max(1, int(self.ray.cluster_resources().get("CPU", 1)))
        except Exception:  # noqa: BLE001 - Ray Client may not answer: one task per batch then
            return 1

    def close(self) -> None:
        if self.started:
            self.ray.shutdown()


_ANSI = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]|\x1b\][^\x07\x1b]*(?:\x07|\x1b\\)?")


def _first_line(text: str, limit: int) -> str:
    """The first line of a message of Ray's with its colour codes removed, escaped, cut at ``limit``."""
    lines = [line for line in _ANSI.sub("", text).splitlines() if line.strip()]
    return printable(lines[0][:limit]) if lines else ""


def ray_failure(exc) -> str:
    """': CAUSE on node IP' for a failed task: the exception the task raised (a node without fsmtool:
    ModuleNotFoundError) rather than Ray's first line (``ray::run_batch_task()`` in colour codes)."""
    cause = getattr(exc, "cause", None)
    for _ in range(3):  # Ray's own wrappers (RaySystemError of a module a worker cannot import) hold it
        if isinstance(cause, BaseException) and cause.args and isinstance(cause.args[0], BaseException):
            cause = cause.args[0]
    if isinstance(cause, BaseException) and not isinstance(cause, type(exc)):
        text = f"{type(cause).__name__}: {_first_line(str(cause), 240)}"
    else:
        lines = [line for line in _ANSI.sub("", str(exc)).splitlines()
                 if line.strip() and not line.strip().startswith("ray::")]
        text = f"{type(exc).__name__}: {printable(lines[-1].strip()[:240])}" if lines else type(exc).__name__
    # the node: Ray's first line says it, "ray::run_batch_task() (pid=7, ip=10.0.0.2)"
    found = re.search(r"\bip=([0-9A-Fa-f.:]+)", _ANSI.sub("", str(exc)))
    node = getattr(exc, "ip", None) or (found and found.group(1))
    return f" on node {printable(str(node))}: {text}" if node else f": {text}"


def _reachable(address: str, timeout: float = CONNECT_TIMEOUT) -> None:
    """FsmtoolError unless something answers at HOST:PORT within ``timeout`` [s]."""
    import socket

    host, _, port = address.rpartition(":")
    if not host or not port.isdigit():
        raise UsageError(f"--address {printable(address)} is not HOST:PORT, ray://HOST:PORT or auto")
    try:
        from ray._private.services import resolve_ip_for_localhost  # what Ray itself will connect to

        host = resolve_ip_for_localhost(host.strip("[]"))
    except Exception:  # noqa: BLE001 - a private helper of Ray's: the address as given then
        host = host.strip("[]")
    try:
        socket.create_connection((host, int(port)), timeout=timeout).close()
    except (OSError, ValueError, OverflowError) as exc:
        raise FsmtoolError(f"cannot reach Ray at {printable(address)}: nothing answers there within "
                           f"{timeout:g} s ({exc.strerror or exc if isinstance(exc, OSError) else exc}); "
                           "start the head with 'ray start --head', or give its address") from None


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
