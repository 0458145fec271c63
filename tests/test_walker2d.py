"""gymnasium's Walker2d bound by name: its stand and walk validate, the stand stands, the walk walks."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

pytest.importorskip("gymnasium")
pytest.importorskip("mujoco")

from fsmtool.body import body_of  # noqa: E402
from fsmtool.cli.main import main  # noqa: E402
from fsmtool.load import dump_machine, load_machine  # noqa: E402
from fsmtool.sim.trial import simulate  # noqa: E402

MACHINES = Path(__file__).resolve().parent.parent / "machines" / "walker2d"
STAND, WALK = MACHINES / "stand.yaml", MACHINES / "walk.yaml"
# Measured (deterministic runs): the walk goes 33.6 m in 20 s, the stand's centre of mass moves 6 cm
# forward into its pose in the first second and then stays. The floors sit below those figures.
WALK_FLOOR = 30.0  # [m] in 20 s
STAND_DRIFT = 0.1  # [m] in 20 s


@pytest.mark.parametrize("path", [STAND, WALK], ids=["stand", "walk"])
def test_validates_with_feasibility(path, capsys):
    assert main(["validate", str(path)]) == 0
    out = capsys.readouterr().out
    assert "0 errors" in out


def test_binding_signs_and_legs():
    """rooty turns about +y (sign -1), every leg hinge about -y (+1); 'left' is Walker2d's *_left leg."""
    biped = body_of(load_machine(STAND)).biped
    assert biped.channel_sign.tolist() == [-1.0] + [1.0] * 6
    model = biped.model
    names = [model.joint(int(model.dof_jntid[d])).name for d in biped.channel_dof]
    assert names == ["rooty", "thigh_left_joint", "thigh_joint", "leg_left_joint", "leg_joint",
                     "foot_left_joint", "foot_joint"]
    assert biped.torque_high.tolist() == pytest.approx([100.0] * 6)  # gear 100 on ctrl -1..1


def test_dump_keeps_numpy_floats_loadable(tmp_path):
    """A machine built with numpy numbers (as a search does) dumps to a file that loads back equal."""
    import numpy as np

    machine = load_machine(WALK)
    lift = machine.states[0]
    targets = {k: np.float64(v) for k, v in lift.targets.items()}
    changed = dataclasses.replace(machine, states=(dataclasses.replace(lift, targets=targets),
                                                   *machine.states[1:]))
    path = tmp_path / "walk.yaml"
    path.write_text(dump_machine(changed, str(tmp_path)))
    assert dict(load_machine(path).states[0].targets) == dict(lift.targets)


@pytest.mark.slow
def test_stand_stands_20s():
    m = simulate(load_machine(STAND), duration=20.0).metrics
    assert not m["fell"], m["fall_reason"]
    assert abs(m["distance_m"]) < STAND_DRIFT


@pytest.mark.slow
def test_walk_walks_forward_20s():
    m = simulate(load_machine(WALK), duration=20.0).metrics
    assert not m["fell"], m["fall_reason"]
    assert m["distance_m"] >= WALK_FLOOR
    assert m["mean_speed_mps"] > 0
    assert m["steps"] >= 40
