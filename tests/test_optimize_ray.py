"""optimize on Ray (issue 18, defect 1): without --address a private local Ray whatever RAY_ADDRESS names,
the cluster a run uses said, an address where nothing listens refused at once, a failed task's cause shown
without colour codes, and a backend that fails mid-search pointing at --resume."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from fsmtool.cli.main import main
from fsmtool.errors import FsmtoolError

ROOT = Path(__file__).resolve().parents[1]
STAND = str(ROOT / "machines" / "stand.yaml")
QUICK = ["--population", "2", "--duration", "0.2"]


def _task():
    from fsmtool.load import load_file
    from fsmtool.optimize.backend import BatchTask
    from fsmtool.optimize.quick import gain_parameters
    from fsmtool.optimize.space import ParamSpace
    from fsmtool.spec.scenario import Scenario

    machine = load_file(STAND)
    space = ParamSpace.of(machine, gain_parameters(machine))
    return BatchTask(space, np.zeros((1, space.dimension)), Scenario(), 0.05, 0)


class Elsewhere:
    """A task's part of a module only this process imports (tests/ is on no Ray worker's path)."""


@pytest.mark.slow
def test_without_an_address_a_private_local_ray_starts_whatever_ray_address_names(monkeypatch):
    """RAY_ADDRESS (like Ray's current-cluster file in the temporary folder, anyone's to write) names
    another cluster: fsmtool starts its own (ray.init would have joined that one), says so, runs there."""
    pytest.importorskip("ray", reason="Ray is the optional extra fsmtool[ray]")
    import ray

    from fsmtool.optimize.backend import RayBackend, run_batch_task

    monkeypatch.setenv("RAY_ADDRESS", "127.0.0.1:1")  # another cluster's address (here: nothing at all)
    backend = RayBackend(num_cpus=1)
    try:
        assert backend.started and "a private local Ray" in backend.where()
        assert not ray.get_runtime_context().gcs_address.endswith(":1")
        task = _task()
        assert backend.map([task]) == [run_batch_task(task)]
        with pytest.raises(FsmtoolError) as failed:  # a task that fails in the worker: its cause, plainly
            backend.map([replace(task, space=None)])
        message = str(failed.value)
        assert message.startswith("a Ray task failed on node ") and "\x1b" not in message, message
        assert "ray::" not in message and "Error" in message and "\n" not in message
        with pytest.raises(FsmtoolError) as failed:  # a module the worker cannot import, as on a node
            backend.map([replace(task, space=Elsewhere())])  # without fsmtool: named, not Ray's banner
        message = str(failed.value)
        assert "ModuleNotFoundError" in message and "test_optimize_ray" in message, message
        assert "\x1b" not in message and "\n" not in message and "ray::" not in message
    finally:
        backend.close()


def test_an_address_where_nothing_listens_is_refused_at_once(tmp_path, capsys):
    """Ray retries a HOST:PORT where nothing listens for ever (with RAY_AUTH_MODE=disabled); fsmtool
    gives up after CONNECT_TIMEOUT with one line, before the folder is made."""
    pytest.importorskip("ray", reason="Ray is the optional extra fsmtool[ray]")
    out = tmp_path / "o"
    args = ["optimize", STAND, *QUICK, "--generations", "1", "--out", str(out), "--backend", "ray",
            "--address", "127.0.0.1:1"]
    assert main(args) == 1
    err = capsys.readouterr().err
    assert "cannot reach Ray at 127.0.0.1:1: nothing answers there" in err and len(err.splitlines()) == 1
    assert not out.exists()
    assert main([*args[:-1], "no-port-here"]) == 2
    assert "is not HOST:PORT, ray://HOST:PORT or auto" in capsys.readouterr().err


def test_ray_failures_are_worded_by_their_cause():
    """A node without fsmtool fails with ModuleNotFoundError in a task Ray prints as
    ``ray::run_batch_task()`` in colour codes: the message names the cause and the node."""
    from fsmtool.optimize.backend import ray_failure

    class TaskError(Exception):
        pass

    exc = TaskError("\x1b[36mray::run_batch_task()\x1b[39m (pid=7, ip=10.0.0.2)\n  File \"x\"\n"
                    "ModuleNotFoundError: No module named 'fsmtool'")
    exc.ip, exc.cause = "10.0.0.2", ModuleNotFoundError("No module named 'fsmtool'")
    assert ray_failure(exc) == " on node 10.0.0.2: ModuleNotFoundError: No module named 'fsmtool'"
    exc.cause = None
    assert ray_failure(exc) == " on node 10.0.0.2: TaskError: ModuleNotFoundError: No module named 'fsmtool'"
    lost = ConnectionError("GCS \x1b[31mlost\x1b[0m\nretrying")
    assert ray_failure(lost) == ": ConnectionError: retrying"


@pytest.mark.physics
def test_a_backend_lost_mid_search_says_the_checkpoint_resumes(tmp_path, monkeypatch, capsys):
    """A lost head or node stops the search with one line saying that --resume continues it; the
    checkpoint holds every finished generation and resumes."""
    from fsmtool.optimize import backend as backends

    class Lost(backends.LocalBackend):
        calls = 0

        def map(self, tasks):
            Lost.calls += 1
            if Lost.calls == 3:  # the baseline, generation 1, then the head is gone
                raise backends.BackendError("a Ray task failed: ConnectionError: the head is gone")
            return super().map(tasks)

    monkeypatch.setattr(backends, "backend", lambda name, address=None, num_cpus=None: Lost())
    out = tmp_path / "o"
    args = ["optimize", STAND, *QUICK, "--generations", "3", "--out", str(out)]
    assert main(args) == 1
    err = capsys.readouterr().err.splitlines()[-1]
    assert err.endswith(f"every finished generation is saved in '{out / 'checkpoint.json'}': continue with "
                        "--resume (and the same options)"), err
    assert json.loads((out / "checkpoint.json").read_text())["state"]["generation"] == 1
    monkeypatch.setattr(backends, "backend", lambda *args, **kwargs: backends.LocalBackend())
    assert main([*args, "--resume"]) == 0
    assert json.loads((out / "checkpoint.json").read_text())["state"]["generation"] == 3


def test_a_generation_is_split_across_the_cpus_and_reassembled_in_order():
    """Tasks sized to the cluster: 4 CPUs for 2 scenario batches of 5 candidates are 4 pieces, each
    batch's points contiguous and in order; the figures of a split batch are those of the whole one."""
    from fsmtool.optimize.backend import run_batch_task, split_tasks

    task = _task()
    points = np.vstack([task.points] * 5)[:5]
    points = points + np.linspace(0.0, 0.2, 5)[:, None]
    whole = replace(task, points=points)
    pieces = split_tasks([whole, whole], 4)
    assert [index for index, _ in pieces] == [0, 0, 1, 1]
    assert np.array_equal(np.vstack([p.points for i, p in pieces if i == 0]), points)
    assert len(split_tasks([replace(task, points=points[:1])], 8)) == 1  # never more pieces than points
    joined = [f for i, p in pieces if i == 0 for f in run_batch_task(p)]
    assert joined == run_batch_task(whole)


def test_ray_runs_the_pieces_and_names_the_nodes(monkeypatch):
    pytest.importorskip("ray", reason="Ray is the optional extra fsmtool[ray]")
    from fsmtool.optimize.backend import LocalBackend, RayBackend

    task = _task()
    points = np.vstack([task.points] * 3) + np.linspace(0.0, 0.1, 3)[:, None]
    tasks = [replace(task, points=points)]
    backend = RayBackend(num_cpus=2)
    try:
        assert backend.map(tasks) == LocalBackend().map(tasks)
        assert len(backend.nodes) == 1 and backend.nodes[0].split("/")[0].count(".") == 3
    finally:
        backend.close()


@pytest.mark.slow
def test_a_quick_search_on_two_nodes_uses_both_and_finds_the_local_best(tmp_path):
    """A two-node Ray cluster on this machine (ray.cluster_utils, one CPU each): the generation's pieces
    run on both nodes, and the search's best is the local one, number for number."""
    pytest.importorskip("ray", reason="Ray is the optional extra fsmtool[ray]")
    from ray.cluster_utils import Cluster

    from fsmtool.optimize.backend import LocalBackend, RayBackend

    cluster = Cluster(initialize_head=True, head_node_args={"num_cpus": 1})
    cluster.add_node(num_cpus=1)
    task = _task()
    tasks = [replace(task, points=np.vstack([task.points] * 4) + np.linspace(0.0, 0.3, 4)[:, None],
                     duration=0.5)]
    try:
        backend = RayBackend(address=cluster.address)
        try:
            assert backend.map(tasks) == LocalBackend().map(tasks)
            assert len(backend.nodes) == 2, backend.nodes
        finally:
            backend.close()
    finally:
        cluster.shutdown()
