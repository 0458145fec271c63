"""A machine's or composite's ``analysis`` key: read, checked against the shipped human references, dumped."""

from __future__ import annotations

import json

from fsmtool.findings import Finding, error, locate, quote
from fsmtool.spec.machine import Analysis
from fsmtool.spec.references import choices
from fsmtool.spec.source import SourceMap

POINTER = "/analysis/reference"


def build_analysis(raw) -> Analysis:
    """The Analysis of schema-valid ``analysis`` data (None or absent: the defaults)."""
    raw = raw if isinstance(raw, dict) else {}
    return Analysis(reference=raw.get("reference"))


def analysis_findings(data, source: SourceMap) -> list[Finding]:
    """An unknown human reference, located, with the choices the shipped data offer."""
    raw = data.get("analysis") if isinstance(data, dict) else None
    name = raw.get("reference") if isinstance(raw, dict) else None
    if not isinstance(name, str):
        return []  # absent, or not a string: the schema says so
    if name in choices():
        return []
    return [error(f"unknown human reference {quote(name)}; available: {', '.join(choices())}",
                  "semantics.unknown-reference", locate(source, POINTER))]


def dump_analysis(analysis: Analysis) -> list[str]:
    """The YAML lines of ``analysis`` (none for the defaults)."""
    if analysis.reference is None:
        return []
    return [f"analysis: {{reference: {json.dumps(analysis.reference)}}}"]  # quoted: never a number
