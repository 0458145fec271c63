"""The bundled biped models (MJCF package data): names, paths and joint limits, without importing mujoco."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from functools import cache
from importlib import resources
from pathlib import Path

from fsmtool.errors import ModelError


def list_models() -> list[str]:
    """Names of the bundled models (one MJCF file each), sorted."""
    folder = resources.files("fsmtool.models")
    return sorted(e.name.removesuffix(".xml") for e in folder.iterdir() if e.name.endswith(".xml"))


def model_path(name: str) -> Path:
    """The path of bundled model ``name``'s MJCF file."""
    available = list_models()
    if name not in available:
        raise ModelError(f"model '{name}' is not bundled; available: {', '.join(available)}")
    return Path(str(resources.files("fsmtool.models").joinpath(f"{name}.xml")))


@cache
def joint_limits(name: str) -> dict[str, tuple[float, float]]:
    """Range of every limited hinge or slide joint of model ``name``: joint -> (lo, hi) [rad] or [m].

    Read from the MJCF's own `range` attributes (defaults classes are not followed); hinge ranges are
    converted to radians when the model's compiler says angle="degree" (MuJoCo's default).
    """
    path = model_path(name)
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise ModelError(f"model '{name}' ({path}) is not valid XML: {exc}") from None
    compiler = root.find("compiler")
    degrees = (compiler.get("angle", "degree") if compiler is not None else "degree") == "degree"
    limits: dict[str, tuple[float, float]] = {}
    for joint in root.iter("joint"):
        joint_name, span = joint.get("name"), joint.get("range")
        if joint_name is None or span is None or joint.get("limited") == "false":
            continue
        lo, hi = (float(v) for v in span.split())
        if degrees and joint.get("type", "hinge") in ("hinge", "ball"):
            lo, hi = math.radians(lo), math.radians(hi)
        limits[joint_name] = (lo, hi)
    return limits
