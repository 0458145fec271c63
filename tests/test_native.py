"""The native control step against the numpy step: same events at the same steps, trajectories within 1e-9,
on every shipped machine and scenario; bad tables refused; the process-wide callback owned and given back."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np
import pytest

from fsmtool import native
from fsmtool.body import body_of
from fsmtool.errors import FsmtoolError
from fsmtool.load import load_file
from fsmtool.sim.observers import Film
from fsmtool.sim.params import BatchParams
from fsmtool.sim.program import compile_program
from fsmtool.sim.setup import RunOptions
from fsmtool.sim.trial import run_batch, simulate
from fsmtool.sim.world import World
from fsmtool.spec.scenario import Scenario

ROOT = Path(__file__).resolve().parents[1]
MACHINES = sorted(p for p in (ROOT / "machines").rglob("*.yaml")
                  if p.parent.name not in ("scenarios", "searches"))
SCENARIOS = sorted((ROOT / "machines" / "scenarios").glob("*.yaml"))
TOLERANCE = 1e-9
# The C step sums the law's products in its own order, numpy's BLAS (with FMA) in another: 1e-16 apart,
# amplified by 20 s of stiff contact. Worst shipped case measured: gymnasium's Walker2d standing 20 s (RK4,
# gear 100), effort 0.6948 rad apart by 1.1e-9 rad (1.5e-9 relative), angles by 6e-10 rad.
FIGURE_ABS = 2e-9
needs_native = pytest.mark.skipif(not native.status()[0], reason="the numpy step is forced or not built")


def test_the_native_step_is_built_and_active_unless_turned_off(monkeypatch):
    """CI runs the suite on the native step: a build that failed would silently test numpy only."""
    monkeypatch.delenv(native.ENV, raising=False)
    active, line = native.status()
    assert active, line
    monkeypatch.setenv(native.ENV, "0")
    assert native.status() == (False, f"numpy step ({native.ENV}=0)")


def _both(monkeypatch, fn):
    out = {}
    for env in ("0", "1"):
        monkeypatch.setenv(native.ENV, env)
        out[env] = fn()
    return out["0"], out["1"]


def _close(a, b, path="") -> list[str]:
    """Every difference between two results: exact for counts, flags, names, times; floats within 1e-9."""
    if isinstance(a, dict):
        if sorted(a) != sorted(b):
            return [f"{path}: keys {sorted(a)} != {sorted(b)}"]
        return [d for k in a if k != "wall_s" for d in _close(a[k], b[k], f"{path}.{k}")]
    if isinstance(a, list | tuple):
        if len(a) != len(b):
            return [f"{path}: {len(a)} entries != {len(b)}"]
        return [d for i, (x, y) in enumerate(zip(a, b, strict=True)) for d in _close(x, y, f"{path}[{i}]")]
    if isinstance(a, float) and isinstance(b, float):
        if math.isclose(a, b, rel_tol=TOLERANCE, abs_tol=FIGURE_ABS) or (math.isnan(a) and math.isnan(b)):
            return []
    elif a == b:
        return []
    return [f"{path}: {a!r} != {b!r}"]


def _torque_tolerance(program) -> float:
    """[N m] the law's answer to a 1e-9 difference of state: the stiffest gain times 1e-9 rad."""
    return TOLERANCE * max(1.0, float(program.kp.max()), float(program.kd.max()))


def _same_series(numpy_run, native_run) -> None:
    a, b = numpy_run.timeseries, native_run.timeseries
    assert sorted(a) == sorted(b)
    for key in ("time", "phase", "contact"):
        assert np.array_equal(a[key], b[key]), key
    for key in ("angle", "target", "com", "com_vel", "torque"):
        assert a[key].shape == b[key].shape, key
        atol = _torque_tolerance(numpy_run.program) if key == "torque" else TOLERANCE
        assert np.allclose(a[key], b[key], rtol=0, atol=atol, equal_nan=True), key


@needs_native
@pytest.mark.slow
@pytest.mark.physics
@pytest.mark.parametrize("path", MACHINES, ids=lambda p: str(p.relative_to(ROOT / "machines")))
def test_every_shipped_machine_runs_alike_on_both_steps(monkeypatch, path):
    spec = load_file(path)
    numpy_run, native_run = _both(monkeypatch, lambda: simulate(spec, record=True))
    assert not _close(numpy_run.metrics, native_run.metrics)
    assert numpy_run.metrics["timeline"] == native_run.metrics["timeline"]  # the same transitions
    _same_series(numpy_run, native_run)


def _machine_for(scenario: Path) -> Path:
    """The stand's scenarios with the stand, the others with the walk; sideways pushes on the 3D ones."""
    lateral = any(push.lateral for push in load_file(scenario).pushes)
    stand = scenario.name.startswith("stand")
    name = ("stand3d" if stand else "walk3d") if lateral else ("stand" if stand else "walk")
    return ROOT / "machines" / f"{name}.yaml"


@needs_native
@pytest.mark.slow
@pytest.mark.physics
@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_every_shipped_scenario_runs_alike_on_both_steps(monkeypatch, path):
    spec, scenario = load_file(_machine_for(path)), load_file(path)
    if any(push.lateral for push in scenario.pushes) and not body_of(spec).binding.spatial:
        pytest.skip(f"{path.name} pushes sideways: for 3D models; {_machine_for(path).name}'s is planar")

    def run():
        result = simulate(spec, scenario=scenario, record=True, frame_rate=30.0)
        return result, np.array(result.film.frames)

    (numpy_run, numpy_frames), (native_run, native_frames) = _both(monkeypatch, run)
    assert not _close(numpy_run.metrics, native_run.metrics)
    assert numpy_run.metrics["perturbations"] == native_run.metrics["perturbations"]
    _same_series(numpy_run, native_run)
    assert numpy_frames.shape == native_frames.shape
    assert np.allclose(numpy_frames, native_frames, rtol=0, atol=TOLERANCE)


@needs_native
@pytest.mark.physics
def test_a_batch_with_falls_at_different_steps_runs_alike_on_both_steps(monkeypatch):
    """Candidates of a search: most fall, each at its own step, with its own reason."""
    spec = load_file(ROOT / "machines" / "walk.yaml")
    program, world = compile_program(spec), World(Scenario(), body_of(spec), 3.0)
    params = BatchParams.repeat(program, 6)
    rng = np.random.default_rng(1)
    params.kp *= rng.uniform(0.3, 1.6, params.kp.shape)
    params.kd *= rng.uniform(0.3, 1.6, params.kd.shape)
    options = RunOptions(duration=3.0, nthread=2, record=True)
    numpy_batch, native_batch = _both(monkeypatch, lambda: run_batch(program, params, world, options))
    falls = [s.fall_time_s for s in numpy_batch.sims]
    assert sum(t is not None for t in falls) >= 3 and len(set(falls)) >= 3
    for a, b in zip(numpy_batch.sims, native_batch.sims, strict=True):
        assert not _close(a.to_dict(), b.to_dict())
    for key, series in numpy_batch.timeseries.items():
        other = native_batch.timeseries[key]
        atol = _torque_tolerance(program) * 2 if key == "torque" else TOLERANCE  # gains up to 1.6x
        assert np.allclose(series, other, rtol=0, atol=atol, equal_nan=True), key


@needs_native
@pytest.mark.physics
@pytest.mark.parametrize("side", [90.0, -90.0])
def test_a_3d_body_falling_sideways_falls_alike_on_both_steps(monkeypatch, side):
    """The C step's exact fall rules include a 3D body's roll: a walk3d pushed hard from the side."""
    from fsmtool.spec.scenario import Push, Scenario

    spec = load_file(ROOT / "machines" / "walk3d.yaml")
    program, body = compile_program(spec), body_of(spec)
    params = BatchParams.repeat(program, 2)
    params.kp[1] *= 0.8  # a second candidate, falling at another step
    scenario = Scenario(pushes=(Push(at=1.0, force=600.0, duration=0.2, angle=side),))

    def run():
        world = World(scenario, body, 4.0)
        return run_batch(program, params, world, RunOptions(duration=4.0, nthread=2))

    numpy_batch, native_batch = _both(monkeypatch, run)
    assert all(s.fell for s in numpy_batch.sims)
    assert ("left" if side > 0 else "right") in {s.fall["direction"] for s in numpy_batch.sims}
    for a, b in zip(numpy_batch.sims, native_batch.sims, strict=True):
        assert not _close(a.to_dict(), b.to_dict())


@needs_native
@pytest.mark.physics
def test_a_fallen_simulation_is_left_where_it_fell_on_both_steps(monkeypatch):
    """The C step keeps a fallen simulation's state at its fall (the batch steps it on to the chunk's end):
    the video's second after the fall starts from there on both steps."""

    spec = load_file(ROOT / "machines" / "walk.yaml")
    program, body = compile_program(spec), body_of(spec)
    params = BatchParams.repeat(program, 1)
    params.kp *= 0.3  # falls at 1.15 s, within the first chunk of control steps

    def run():
        film = Film(30.0)
        world = World(Scenario(), body, 3.0, [film])
        batch = run_batch(program, params, world, RunOptions(duration=3.0, nthread=2))
        assert film.play_after_fall() > 0
        return batch, np.array(film.frames)

    (numpy_batch, numpy_frames), (native_batch, native_frames) = _both(monkeypatch, run)
    assert numpy_batch.sims[0].fell
    for a, b in zip(numpy_batch.sims, native_batch.sims, strict=True):
        assert not _close(a.to_dict(), b.to_dict())
    assert numpy_frames.shape == native_frames.shape
    assert np.allclose(numpy_frames, native_frames, rtol=0, atol=TOLERANCE)


@needs_native
@pytest.mark.physics
def test_coarser_control_and_another_model_run_alike_on_both_steps(monkeypatch):
    """1 ms control on biped2d, and dm_control's walker (actuators not in channel order, signs folded)."""
    cases = [(ROOT / "machines" / "walk.yaml", 0.001)]
    if (ROOT / "machines" / "dm_walker" / "stand.yaml").exists():
        pytest.importorskip("dm_control")
        cases.append((ROOT / "machines" / "dm_walker" / "stand.yaml", None))
    for path, control_dt in cases:
        spec = load_file(path)
        def run(spec=spec, control_dt=control_dt):
            return simulate(spec, duration=3.0, control_dt=control_dt, record=True)

        numpy_run, native_run = _both(monkeypatch, run)
        assert not _close(numpy_run.metrics, native_run.metrics), path
        _same_series(numpy_run, native_run)


def _walk():
    spec = load_file(ROOT / "machines" / "walk.yaml")
    return compile_program(spec), World(Scenario(), body_of(spec), 0.1)


@needs_native
@pytest.mark.parametrize("damage", ["nan gain", "successor out of range", "segment out of range"])
def test_a_bad_table_is_refused_before_stepping_and_the_callback_given_back(monkeypatch, damage):
    monkeypatch.setenv(native.ENV, "1")
    program, world = _walk()
    params = BatchParams.repeat(program, 2)
    if damage == "nan gain":
        params.kp[1, 0, 3] = np.nan
    elif damage == "successor out of range":
        program = replace(program, successor=np.full_like(program.successor, program.n_phase + 5))
    else:
        program = replace(program, segment=np.full_like(program.segment, -1), seg_first=program.seg_first)
    with pytest.raises(FsmtoolError, match="native step refuses"):
        run_batch(program, params, world, RunOptions(duration=0.1))
    assert mujoco.get_mjcb_control() is None
    ok = run_batch(_walk()[0], BatchParams.repeat(_walk()[0], 1), world, RunOptions(duration=0.05))
    assert ok.sims[0].physics_steps == 100  # the next run owns the callback again


@needs_native
def test_the_callback_is_removed_after_a_run_and_someone_elses_is_left_alone(monkeypatch):
    monkeypatch.setenv(native.ENV, "1")
    program, world = _walk()
    params = BatchParams.repeat(program, 1)
    run_batch(program, params, world, RunOptions(duration=0.05))
    assert mujoco.get_mjcb_control() is None
    import ctypes

    from fsmtool.native import _step

    # another C controller (a batch refuses Python ones): here the extension's own function, unarmed
    mujoco.set_mjcb_control(ctypes.CDLL(_step.__file__).fsmtool_control)
    try:
        result = run_batch(program, params, world, RunOptions(duration=0.05))  # the numpy step runs
        assert result.sims[0].physics_steps == 100
        assert mujoco.get_mjcb_control() is not None
    finally:
        mujoco.set_mjcb_control(None)


def test_without_the_extension_the_numpy_step_runs_with_one_warning(monkeypatch):
    monkeypatch.delenv(native.ENV, raising=False)
    monkeypatch.setattr(native, "_module", None)
    monkeypatch.setattr(native, "_error", "the C extension is not available (test)")
    monkeypatch.setattr(native, "_warned", False)
    assert native.status() == (False, "numpy step: the C extension is not available (test)")
    program, world = _walk()
    with pytest.warns(RuntimeWarning, match="numpy step"):
        first = run_batch(program, BatchParams.repeat(program, 1), world, RunOptions(duration=0.05))
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        run_batch(program, BatchParams.repeat(program, 1), world, RunOptions(duration=0.05))
    assert first.sims[0].physics_steps == 100


def test_doctor_says_which_step_runs(monkeypatch, capsys):
    from fsmtool.cli.main import main

    monkeypatch.setenv(native.ENV, "0")
    assert main(["doctor"]) == 0
    assert "control step: numpy step (FSMTOOL_NATIVE=0)" in capsys.readouterr().out
    monkeypatch.delenv(native.ENV)
    assert main(["doctor", "--json"]) == 0
    assert f'"native_step": {str(native.status()[0]).lower()}' in capsys.readouterr().out
