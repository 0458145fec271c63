"""A machine's or composite's human reference (``analysis: {reference: ...}``) among those fsmtool ships.

The names come from the reference data themselves (fsmtool/spec/references.py), so this check never
imports the gait analysis that reads their curves.
"""

from __future__ import annotations

from fsmtool.findings import Finding, error, locate, quote
from fsmtool.spec.references import choices

POINTER = "/analysis/reference"


def check_reference(spec) -> list[Finding]:
    """An unknown human reference of a Machine or Composite, located, with the choices the data offer."""
    name = spec.analysis.reference
    if not isinstance(name, str) or name in choices():
        return []  # absent (the default reference), or a shipped one
    return [error(f"unknown human reference {quote(name)}; available: {', '.join(choices())}",
                  "semantics.unknown-reference", locate(spec.source, POINTER))]
