"""Test helpers: a bundled model's binding pointed at another MJCF file, as a ModelBinding or as YAML."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

from fsmtool.body.bind import bundled_binding


def biped2d_at(path: Path):
    """A ModelBinding with biped2d's joint names for the MJCF at ``path``."""
    path = Path(path)
    return replace(bundled_binding("biped2d"), mjcf=path.name, base=str(path.parent), name=None)


def bound_mapping(model: str, mjcf: str, **keys) -> dict:
    """A machine file's `model:` mapping binding the MJCF ``mjcf`` with bundled ``model``'s own names (its
    torso, root and leg joints, feet), ``keys`` added (``package="fsmtool"``)."""
    from fsmtool.load.model import model_data

    data = model_data(bundled_binding(model))
    data.pop("name", None)
    return {**data, "mjcf": mjcf, **keys}


def machine_head(name: str, model: dict) -> str:
    """The head of a machine file named ``name`` bound by the `model:` mapping ``model`` (one flow line)."""
    return f"version: 1\nname: {name}\nmodel: {json.dumps(model)}\n"
