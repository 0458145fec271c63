"""A machine's or composite's ``analysis`` key, read and dumped (check/reference.py checks the name)."""

from __future__ import annotations

import json

from fsmtool.spec.machine import Analysis


def build_analysis(raw) -> Analysis:
    """The Analysis of schema-valid ``analysis`` data (None or absent: the defaults)."""
    raw = raw if isinstance(raw, dict) else {}
    return Analysis(reference=raw.get("reference"))


def dump_analysis(analysis: Analysis) -> list[str]:
    """The YAML lines of ``analysis`` (none for the defaults)."""
    if analysis.reference is None:
        return []
    return [f"analysis: {{reference: {json.dumps(analysis.reference)}}}"]  # quoted: never a number
