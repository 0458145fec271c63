"""Support polygons from the real sole geometry: box, capsule, sphere, mesh feet against MuJoCo's contacts."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("casadi")

from tests_binding import bound_mapping, machine_head  # noqa: E402

from fsmtool.body import body_of  # noqa: E402
from fsmtool.check.feasibility import check_machine_feasibility  # noqa: E402
from fsmtool.check.feasibility.spatial import posed_data, sole_points  # noqa: E402
from fsmtool.load import load_file  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
BOX = ('<geom name="foot_{s}" type="box" pos="0.0665 0 -0.034125" size="0.133 0.048125 0.034125"\n'
       '                  rgba="{rgba}"/>')
# Each foot replaced by other geoms in the foot body's frame; the sole about as low as the box's (-0.068 m).
FEET = {
    "box": None,
    "two capsules": ('<geom type="capsule" fromto="-0.06 0.025 -0.043 0.19 0.03 -0.043" size="0.025"/>'
                     '<geom type="capsule" fromto="-0.06 -0.025 -0.043 0.19 -0.03 -0.043" size="0.025"/>'),
    "one capsule": '<geom type="capsule" fromto="-0.06 0 -0.043 0.19 0 -0.043" size="0.025"/>',
    "spheres": ('<geom type="sphere" pos="-0.05 0 -0.043" size="0.025"/>'
                '<geom type="sphere" pos="0.18 0.035 -0.043" size="0.025"/>'
                '<geom type="sphere" pos="0.18 -0.035 -0.043" size="0.025"/>'),
    "mesh": '<geom type="mesh" mesh="sole"/>',
}
MESH = ('<asset><mesh name="sole" vertex="-0.07 -0.05 -0.068  0.2 -0.05 -0.068  0.2 0.05 -0.068  '
        '-0.07 0.05 -0.068  -0.05 -0.04 0  0.15 -0.04 0  0.15 0.04 0  -0.05 0.04 0"/></asset>')
STAND = (ROOT / "machines" / "stand3d.yaml").read_text().split("units:", 1)[1]
def _machine(tmp_path: Path, feet: str, **targets) -> Path:
    from fsmtool.body.locate import model_file

    xml = model_file("biped3d").read_text(encoding="utf-8")
    if FEET[feet] is not None:
        for side, rgba in (("l", "0.3 0.3 0.3 1"), ("r", "0.4 0.4 0.4 1")):
            box = BOX.format(s=side, rgba=rgba)
            assert box in xml
            xml = xml.replace(box, FEET[feet])
        xml = xml.replace("<worldbody>", MESH + "\n  <worldbody>", 1)
    for side, span in (("l", "-0.5 0.8"), ("r", "-0.8 0.5")):  # wide enough for a lateral lean of 0.8 rad
        hip = f'<joint name="hip_roll_{side}" type="hinge" axis="1 0 0" range="{span}"/>'
        assert hip in xml
        xml = xml.replace(hip, hip.replace(span, "-1 1"))
    (tmp_path / "feet.xml").write_text(xml, encoding="utf-8")
    body = STAND
    for role, value in targets.items():
        last = "      stance_ankle: 0.02\n"
        body = body.replace(last, f"{last}      {role}: {value}\n")
    path = tmp_path / "feet.yaml"
    head = machine_head("feet", bound_mapping("biped3d", "feet.xml"))  # biped3d's names in feet.xml
    path.write_text(head + "units:" + body, encoding="utf-8")
    return path


def _contacts(biped, side: int) -> np.ndarray:
    """(k, 3) MuJoCo's own contact points of a foot lowered 0.5 mm into the floor, legs in the zero pose."""
    import mujoco

    model = biped.model
    data = posed_data(biped, {})
    lowest = min(float(sole_points(biped, data, s)[:, 2].min()) for s in (0, 1))
    data.qpos[biped.root_z] -= lowest + 5e-4
    mujoco.mj_forward(model, data)
    feet = set(np.flatnonzero(model.geom_bodyid == biped.foot_bodies[side]))
    points = [data.contact.pos[i] for i in range(data.ncon) if {*data.contact.geom[i]} & feet]
    return np.array(points)


@pytest.mark.parametrize("feet", list(FEET))
def test_the_sole_is_where_mujoco_touches_the_floor(tmp_path, feet):
    biped = body_of(load_file(str(_machine(tmp_path, feet)))).biped
    data = posed_data(biped, {})
    for side in (0, 1):
        sole = sole_points(biped, data, side)
        touch = _contacts(biped, side)
        assert len(touch) >= 1 and np.ptp(sole[:, 2]) < 1e-6  # a level sole (a mesh: float32 vertices)
        # MuJoCo's contacts lie midway in the 0.5 mm overlap, at the sole's points
        for a, b in ((sole, touch), (touch, sole)):
            gaps = np.linalg.norm(a[:, None, :2] - b[None, :, :2], axis=2).min(axis=1)
            assert gaps.max() < 1e-3, (feet, sole, touch)


@pytest.mark.parametrize("feet", list(FEET))
def test_a_stand_on_any_feet_passes_and_a_sideways_lean_falls_with_the_polygon(tmp_path, feet):
    assert [f for f in check_machine_feasibility(load_file(str(_machine(tmp_path, feet))))
            if f.rule == "feasibility.com-outside-support"] == []
    leaning = load_file(str(_machine(tmp_path, feet, torso_roll=0.8)))
    rule = "feasibility.com-outside-support"
    (finding,) = [f for f in check_machine_feasibility(leaning) if f.rule == rule]
    assert finding.location.json_path == "/states/0/targets"
    numbers = r"([-+][0-9.]+)"
    found = re.search(rf"CoM at x = {numbers}, y = {numbers} m; support from x = {numbers} to {numbers} m, "
                      rf"y = {numbers} to {numbers} m\); the pose falls (to the left|to the right)$",
                      finding.message)
    assert found, finding.message
    com_y, y_low, y_high = float(found.group(2)), float(found.group(5)), float(found.group(6))
    assert not y_low <= com_y <= y_high
    assert found.group(7) == ("to the left" if com_y > y_high else "to the right")
    gap = float(re.search(r"centre of mass ([0-9.]+) m outside", finding.message).group(1))
    bounding = max(com_y - y_high, y_low - com_y)  # to the bounding box: the polygon is inside it
    assert gap >= bounding - 1.5e-3  # each figure shown to 1 mm
    if feet == "box":  # a level box's face is its bounding box
        assert gap == pytest.approx(bounding, abs=1.5e-3)
