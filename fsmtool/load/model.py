"""The `model` and `physics` keys of a machine file: YAML data -> ModelBinding / Physics, and back."""

from __future__ import annotations

import json
import os
from pathlib import Path

from fsmtool.spec.model import (
    DEFAULT_AXIS_TOLERANCE,
    LEG_PARTS,
    ROOT_PARTS,
    SIDE_NAMES,
    SPATIAL_LEG_PARTS,
    SPATIAL_ROOT_PARTS,
    HeldJoint,
    JointRef,
    LegRef,
    ModelBinding,
    ModelRef,
    Physics,
    Start,
)
from fsmtool.spec.source import SourceMap

DEFAULT_MODEL = "biped2d"


def _joint(raw, scale: float, slide: bool) -> JointRef:
    if isinstance(raw, str):
        return JointRef(raw)
    sign = raw.get("sign")
    # a hinge's offset is an angle (in the file's units); a slide's is a length
    offset = float(raw.get("offset", 0.0)) * (1.0 if slide else scale)
    return JointRef(raw["joint"], None if sign is None else float(sign), offset)


def build_model_ref(raw, source: SourceMap | None, scale: float) -> ModelRef:
    """A bundled name as is; a mapping as a ModelBinding whose paths are relative to the machine file."""
    if raw is None:
        return DEFAULT_MODEL
    if isinstance(raw, str):
        return raw
    free = raw["root"].get("free")  # one free joint instead of the six (the schema allows nothing beside)
    root = () if free else tuple(_joint(raw["root"][part], scale, part != "pitch") for part in ROOT_PARTS)
    # a 3D binding's root and legs add their lateral parts (the schema has them all or none)
    spatial = tuple(_joint(raw["root"][part], scale, part == "lateral") for part in SPATIAL_ROOT_PARTS
                    if part in raw["root"]) or None
    legs = tuple(LegRef(*(_joint(raw["legs"][side][part], scale, False) for part in LEG_PARTS),
                        foot=raw["legs"][side].get("foot"),
                        **{part: _joint(raw["legs"][side][part], scale, False) for part in SPATIAL_LEG_PARTS
                           if part in raw["legs"][side]})
                 for side in SIDE_NAMES)
    # a package's file does not depend on where the machine file is
    base = str(Path(source.path).parent) if source is not None and source.path and not raw.get("package") \
        else "."
    return ModelBinding(mjcf=raw["mjcf"], root=root, legs=legs, package=raw.get("package"), base=base,
                        name=raw.get("name"), spatial_root=spatial if spatial and len(spatial) == 3 else None,
                        torso=raw.get("torso"), free_root=free, **_stated(raw, scale))


def _stated(raw: dict, scale: float) -> dict:
    """The binding's held and passive joints, its start and its axis tolerance, as ModelBinding fields."""
    out: dict = {}
    held = raw.get("held") or []
    if held:  # targets [rad] whatever the file's units: a model's own angle, as MuJoCo has it
        out["held"] = tuple(HeldJoint(h["joint"], float(h.get("target", 0.0)), float(h["kp"]), float(h["kd"]))
                            for h in held)
    if raw.get("passive"):
        out["passive"] = tuple(raw["passive"])
    start = raw.get("start")
    if start:
        height = start.get("height")
        pose = tuple((p["joint"], float(p["angle"])) for p in start.get("pose", []))
        out["start"] = Start(None if height is None else float(height), bool(start.get("on_ground", False)),
                             pose)
    if "axis_tolerance" in raw:
        out["axis_tolerance"] = float(raw["axis_tolerance"])
    if "turn" in raw:  # an angle: in the file's units like a hinge's offset
        out["turn"] = float(raw["turn"]) * scale
    return out


def build_physics(raw) -> Physics:
    raw = raw or {}
    timestep = raw.get("timestep")
    return Physics(timestep=None if timestep is None else float(timestep), integrator=raw.get("integrator"))


def _joint_data(ref: JointRef):
    if ref.sign is None and ref.offset == 0.0:
        return ref.joint
    out: dict = {"joint": ref.joint}
    if ref.sign is not None:
        out["sign"] = int(ref.sign)
    if ref.offset:
        out["offset"] = ref.offset
    return out


def model_data(model: ModelRef, folder: str | None = None):
    """The `model` value of a machine file (radians) for a model reference; a binding's MJCF path is
    rewritten relative to ``folder``, where the file will be written (default: where it was read)."""
    if isinstance(model, str):
        return model
    out: dict = {}
    if model.name:
        out["name"] = model.name
    out["mjcf"] = model.mjcf
    if folder is not None and not model.package:
        out["mjcf"] = Path(os.path.relpath(Path(model.base) / model.mjcf, folder)).as_posix()
    if model.package:
        out["package"] = model.package
    if model.torso:
        out["torso"] = model.torso
    if model.free_root:
        out["root"] = {"free": model.free_root}
    else:
        out["root"] = {part: _joint_data(ref) for part, ref in zip(ROOT_PARTS, model.root, strict=True)}
    if model.spatial_root is not None:
        out["root"].update({part: _joint_data(ref)
                            for part, ref in zip(SPATIAL_ROOT_PARTS, model.spatial_root, strict=True)})
    out["legs"] = {}
    for side, leg in zip(SIDE_NAMES, model.legs, strict=True):
        entry = {part: _joint_data(ref) for part, ref in zip(LEG_PARTS, leg.joints(), strict=True)}
        if leg.spatial_joints():
            entry.update({part: _joint_data(ref)
                          for part, ref in zip(SPATIAL_LEG_PARTS, leg.spatial_joints(), strict=True)})
        if leg.foot:
            entry["foot"] = leg.foot
        out["legs"][side] = entry
    out.update(_stated_data(model))
    return out


def _stated_data(model: ModelBinding) -> dict:
    """The held and passive joints, start and axis tolerance of a binding, as a machine file has them."""
    out: dict = {}
    if model.held:
        out["held"] = [{"joint": h.joint, "target": h.target, "kp": h.kp, "kd": h.kd} for h in model.held]
    if model.passive:
        out["passive"] = list(model.passive)
    if model.start is not None:
        start = model.start
        out["start"] = {"on_ground": True} if start.on_ground else \
            {"height": start.height} if start.height is not None else {}
        if start.pose:
            out["start"]["pose"] = [{"joint": joint, "angle": angle} for joint, angle in start.pose]
    if model.axis_tolerance != DEFAULT_AXIS_TOLERANCE:
        out["axis_tolerance"] = model.axis_tolerance
    if model.turn:
        out["turn"] = model.turn
    return out


def dump_lines(model: ModelRef, physics: Physics, folder: str | None = None) -> list[str]:
    """YAML lines (flow style, JSON-compatible) of the `model` and, when set, `physics` keys."""
    lines = ["model: " + json.dumps(model_data(model, folder))]
    settings = {k: v for k, v in (("timestep", physics.timestep), ("integrator", physics.integrator))
                if v is not None}
    if settings:
        lines.append("physics: " + json.dumps(settings))
    return lines
