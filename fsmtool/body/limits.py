"""Joint ranges of a bound model per channel, in fsmtool's convention (sign and offset applied).

A bundled model is read from its MJCF's XML (no mujoco import, so `fsmtool validate` starts light);
a binding is compiled, since only MuJoCo knows its defaults classes and includes.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from functools import cache
from pathlib import Path

from fsmtool.body.locate import bundled_path
from fsmtool.body.played import channel_set
from fsmtool.errors import ModelError
from fsmtool.findings import quote
from fsmtool.spec.model import ModelRef, Physics


@cache
def xml_joint_limits(path: Path) -> dict[str, tuple[float, float]]:
    """Range of every limited joint of an MJCF file: joint -> (lo, hi) [rad] or [m].

    Read from the file's own `range` attributes (defaults classes are not followed); hinge ranges are
    converted to radians when the compiler says angle="degree" (MuJoCo's default).
    """
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise ModelError(f"model file {quote(str(path))} is not valid XML: {exc}") from None
    compiler = root.find("compiler")
    degrees = (compiler.get("angle", "degree") if compiler is not None else "degree") == "degree"
    limits: dict[str, tuple[float, float]] = {}
    for joint in root.iter("joint"):
        name, span = joint.get("name"), joint.get("range")
        if name is None or span is None or joint.get("limited") == "false":
            continue
        lo, hi = (float(v) for v in span.split())
        if degrees and joint.get("type", "hinge") in ("hinge", "ball"):
            lo, hi = math.radians(lo), math.radians(hi)
        limits[name] = (lo, hi)
    return limits


def channel_limits(model: ModelRef, physics: Physics) -> dict[str, tuple[str, float, float]]:
    """Leg channel -> (model joint, lo, hi) [rad] in the convention, for every limited leg joint.

    Bundled models name their joints like the channels and follow the convention (sign +1, offset 0).
    """
    channels = channel_set(model)
    if isinstance(model, str):
        raw = xml_joint_limits(bundled_path(model))
        return {ch: (ch, *raw[ch]) for ch in channels.leg_names if ch in raw}
    from fsmtool.body.bind import load_body

    biped = load_body(model, physics).biped
    m, out = biped.model, {}
    for k in channels.legs:
        ch = channels.names[k]
        joint = int(m.dof_jntid[biped.channel_dof[k]])
        if not m.jnt_limited[joint]:
            continue
        sign, offset = biped.channel_sign[k], biped.channel_offset[k]
        a, b = (float(sign * (v - offset)) for v in m.jnt_range[joint])
        out[ch] = (m.joint(joint).name, min(a, b), max(a, b))
    return out
