"""The body layer: binding any planar MJCF by role map, signs, offsets, gears, sensors and physics."""

from __future__ import annotations

import ast
import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from tests_binding import biped2d_at

from fsmtool.body import load_body
from fsmtool.body.limits import channel_limits
from fsmtool.body.locate import bundled_path
from fsmtool.body.problems import model_problems
from fsmtool.errors import ModelError
from fsmtool.load import load_file
from fsmtool.sim.trial import simulate
from fsmtool.spec.model import JointRef, Physics

ROOT = Path(__file__).resolve().parent.parent
WALK = ROOT / "machines" / "walk.yaml"


def _copy(tmp_path: Path, edit) -> Path:
    """A copy of biped2d's MJCF changed by ``edit(text) -> text``."""
    text = bundled_path("biped2d").read_text(encoding="utf-8")
    changed = edit(text)
    assert changed != text
    path = tmp_path / "variant.xml"
    path.write_text(changed, encoding="utf-8")
    return path


def _walk_on(model, seconds: float = 3.0) -> dict:
    return simulate(replace(load_file(WALK), model=model), duration=seconds).metrics


def _close(a: dict, b: dict) -> None:
    assert a["fell"] == b["fell"] and a["steps"] == b["steps"]
    assert a["distance_m"] == pytest.approx(b["distance_m"], abs=1e-6)
    assert [e["state"] for e in a["timeline"]] == [e["state"] for e in b["timeline"]]


def test_bundled_model_is_left_as_it_is():
    """biped2d has every sensor fsmtool reads: nothing is added, so its runs are those of its MJCF."""
    import mujoco

    body = load_body("biped2d")
    plain = mujoco.MjModel.from_xml_path(str(bundled_path("biped2d")))
    assert body.model.nsensor == plain.nsensor and body.model.nsite == plain.nsite
    assert body.camera == "follow"
    assert body.biped.nonfoot_names == ("torso", "thigh_l", "shank_l", "thigh_r", "shank_r")


@pytest.mark.physics
def test_flipped_hinge_axes_take_the_same_targets(tmp_path):
    """Leg hinges turning about +y (ranges mirrored) get sign -1 from their axis and walk the same walk."""
    def flip(text: str) -> str:
        for joint, span in (("hip", "-2.2 1.2"), ("knee", "0 2.6"), ("ankle", "-0.9 0.9")):
            for side in "lr":
                text = text.replace(f'name="{joint}_{side}" type="hinge" axis="0 -1 0" range=',
                                    f'name="{joint}_{side}" type="hinge" axis="0 1 0" range_was=')
                text = re.sub(f'(name="{joint}_{side}" type="hinge" axis="0 1 0" )range_was="[^"]*"',
                              rf'\1range="{span}"', text)
        return text

    binding = biped2d_at(_copy(tmp_path, flip))
    assert list(load_body(binding).biped.channel_sign) == [1, -1, -1, -1, -1, -1, -1]
    # the model's mirrored ranges read, through the sign, as biped2d's (what validate holds targets to)
    ranges = {ch: (lo, hi) for ch, (_, lo, hi) in channel_limits(binding, Physics()).items()}
    assert ranges == {ch: (lo, hi) for ch, (_, lo, hi) in channel_limits("biped2d", Physics()).items()}
    _close(_walk_on(binding), _walk_on("biped2d"))


@pytest.mark.physics
def test_offset_and_gear_are_undone(tmp_path):
    """Knees whose zero is 0.3 rad (MuJoCo's ref) and motors with gear 4 walk like biped2d when bound
    with offset 0.3 and read through the gear."""
    def edit(text: str) -> str:
        for side in "lr":
            text = text.replace(f'name="knee_{side}" type="hinge" axis="0 -1 0" range="-2.6 0"',
                                f'name="knee_{side}" type="hinge" axis="0 -1 0" range="-2.3 0.3" ref="0.3"')
            text = text.replace(f'<motor name="knee_{side}" joint="knee_{side}" ctrlrange="-500 500"/>',
                                f'<motor name="knee_{side}" joint="knee_{side}" gear="4" '
                                'ctrlrange="-125 125"/>')
        return text

    base = biped2d_at(_copy(tmp_path, edit))
    legs = tuple(replace(leg, knee=JointRef(leg.knee.joint, offset=0.3)) for leg in base.legs)
    binding = replace(base, legs=legs)
    biped = load_body(binding).biped
    knee = channel_limits(binding, Physics())["knee_l"]
    assert knee[0] == "knee_l" and knee[1:] == pytest.approx((-2.6, 0.0), abs=1e-12)  # after the offset
    assert biped.ctrl_per_torque[2:4].tolist() == [0.25, 0.25]
    assert biped.torque_low[2:4].tolist() == [-500, -500] and biped.torque_high[2:4].tolist() == [500, 500]
    _close(_walk_on(binding), _walk_on("biped2d"))


def test_a_model_without_sensors_gets_them(tmp_path):
    """Sensors fsmtool needs are added (contacts against the world, centre of mass, ankle positions)."""
    path = _copy(tmp_path, lambda t: re.sub(r"<sensor>.*</sensor>", "", t, flags=re.S))
    body = load_body(biped2d_at(path))
    names = [body.model.sensor(i).name for i in range(body.model.nsensor)]
    assert "fsmtool_contact_foot_l" in names and "fsmtool_com" in names and "fsmtool_ankle_ankle_r" in names
    assert len(body.biped.nonfoot_names) == 5


def test_physics_override_reaches_the_model():
    body = load_body("biped2d", Physics(timestep=0.001, integrator="RK4"))
    import mujoco

    assert body.biped.timestep == 0.001
    assert int(body.model.opt.integrator) == int(mujoco.mjtIntegrator.mjINT_RK4)
    assert load_body("biped2d").biped.timestep == 0.0005  # the default is the model's own


def test_position_actuators_are_refused(tmp_path):
    motor = '<motor name="knee_l" joint="knee_l" ctrlrange="-500 500"/>'
    servo = '<position name="knee_l" joint="knee_l" kp="100" ctrlrange="-1 1"/>'
    path = _copy(tmp_path, lambda t: t.replace(motor, servo))
    [(pointer, message)] = model_problems(biped2d_at(path))
    assert pointer == "/model/legs/left/knee/joint"
    assert "'knee_l'" in message and "not a torque motor" in message
    with pytest.raises(ModelError, match="not a torque motor"):
        load_body(biped2d_at(path))


def test_problems_name_what_is_wrong():
    base = biped2d_at(bundled_path("biped2d"))
    swapped = replace(base, root=(JointRef("root_z"), JointRef("root_z"), JointRef("root_pitch")))
    problems = dict(model_problems(swapped))
    assert "slides along [0.0, 0.0, 1.0]" in problems["/model/root/forward/joint"]
    assert "bound twice" in problems["/model/root/up/joint"]
    hinge_root = replace(base, root=(JointRef("root_x"), JointRef("hip_l"), JointRef("root_pitch")))
    assert "must be a slide; it is a hinge" in dict(model_problems(hinge_root))["/model/root/up/joint"]
    assert model_problems("biped9d") == [
        ("/model", "model 'biped9d' is not bundled; available: biped2d, biped3d, biped3d_free")]


def _modules_outside_the_body_layer():
    for path in sorted((ROOT / "fsmtool").rglob("*.py")):
        if "body" not in path.relative_to(ROOT / "fsmtool").parts:
            yield path


def _model_joint_names() -> set[str]:
    names = {"root_x", "root_z", "root_pitch", "rootx", "rootz", "rooty"}
    text = bundled_path("biped2d").read_text(encoding="utf-8")
    names |= set(re.findall(r'<joint name="([^"]+)"', text))
    names |= {f"{s}_{j}" for s in ("left", "right") for j in ("hip", "knee", "ankle")}
    names |= {f"{part}{side}_joint" for part in ("thigh", "leg", "foot") for side in ("", "_left")}
    return names


def test_nothing_above_the_body_layer_names_channels_or_joints():
    """No module outside fsmtool/body imports the channel list or spells a model's joint name."""
    joints = _model_joint_names()
    offenders = []
    for path in _modules_outside_the_body_layer():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        documented = {id(n.body[0].value) for n in ast.walk(tree)  # docstrings describe, they do not bind
                      if isinstance(n, ast.Module | ast.FunctionDef | ast.ClassDef) and ast.get_docstring(n)}
        for node in ast.walk(tree):
            if id(node) in documented:
                continue
            if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("fsmtool.body"):
                offenders += [f"{path.name} imports {a.name}" for a in node.names
                              if a.name in ("CHANNELS", "LEG_CHANNELS", "SIDES")]
            if isinstance(node, ast.Constant) and isinstance(node.value, str):
                offenders += [f"{path.name}:{node.lineno} says {word!r}"
                              for word in re.findall(r"[A-Za-z_]+", node.value) if word in joints]
    assert not offenders, offenders


def test_channel_arrays_are_the_convention(tmp_path):
    biped = load_body("biped2d").biped
    qpos = np.zeros((1, biped.model.nq))
    qpos[0, biped.channel_qpos] = np.arange(7)
    assert biped.angles(qpos).tolist() == [list(range(7))]


def test_scenarios_push_body_parts_whatever_the_model_calls_them():
    """The scenario schema's push bodies are the body layer's parts; on dm_control's walker 'thigh_l' is
    the body its left hip moves (left_thigh)."""
    pytest.importorskip("dm_control")
    from fsmtool.body import body_of
    from fsmtool.body.channels import BODY_PARTS
    from fsmtool.load import load_schema
    from fsmtool.sim.world import World
    from fsmtool.spec.scenario import Push, Scenario

    enum = load_schema("scenario")["definitions"]["push"]["properties"]["body"]["enum"]
    assert tuple(enum) == BODY_PARTS
    body = body_of(load_file(ROOT / "machines" / "dm_walker" / "stand.yaml"))
    world = World(Scenario(pushes=(Push(at=1.0, force=50.0, body="thigh_l"),)), body, 2.0)
    (_, _, body_id, force, _), = world.effects[0].table  # the push effect's (start, end, body, force, i)
    assert world.model.body(body_id).name == "left_thigh" and force == 50.0
    assert load_body("biped2d").biped.part_bodies == {
        name: load_body("biped2d").model.body(name).id for name in BODY_PARTS}


def test_a_target_beyond_a_bound_joint_names_the_models_joint():
    """validate holds targets to the bound model's ranges and names its joint beside the channel."""
    pytest.importorskip("dm_control")
    from fsmtool.check.semantics import check_machine

    stand = load_file(ROOT / "machines" / "dm_walker" / "stand.yaml")
    bent = replace(stand, states=(replace(stand.states[0], targets={**stand.states[0].targets,
                                                                     "stance_knee": 0.5}),))
    messages = [f.message for f in check_machine(bent) if f.rule == "semantics.joint-limit"]
    assert messages and "joint 'left_knee' (knee_l)" in messages[0] and "[-2.61799, 0] rad" in messages[0]
