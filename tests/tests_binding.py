"""Test helper: biped2d's binding pointed at another MJCF file (a modified copy of biped2d)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from fsmtool.body.bind import bundled_binding


def biped2d_at(path: Path):
    """A ModelBinding with biped2d's joint names for the MJCF at ``path``."""
    path = Path(path)
    return replace(bundled_binding("biped2d"), mjcf=path.name, base=str(path.parent), name=None)
