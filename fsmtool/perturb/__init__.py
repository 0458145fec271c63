"""Perturbation kinds, one module each, and the registry every other room reads them through.

A kind's module holds its scenario key's meaning (``KEY``, ``semantics`` for what the schema cannot say,
``parse`` into the Scenario's fields), its effect on a run (``effect(scenario, arena, log)``, an
Effect or None), the kind of the events it records (``EVENT``) and its words for them (``words``). The
room imports only spec and findings (mujoco lazily, inside effects): the loader, the world, the
reports and the CLI all read the kinds from ``KINDS``. A new kind is a module and one line below.
"""

from __future__ import annotations

from fsmtool.findings import printable
from fsmtool.perturb import ball, noise, probe, push, terrain, treadmill

# The order effects edit the model, start, and act at each control step.
KINDS = (noise, terrain, treadmill, push, ball, probe)


def semantics(data: dict, source) -> list:
    """Every kind's findings of schema-valid scenario data."""
    return [f for kind in KINDS if hasattr(kind, "semantics") for f in kind.semantics(data, source)]


def scenario_fields(data: dict) -> dict:
    """The Scenario keyword arguments every kind parses from schema-valid data."""
    fields: dict = {}
    for kind in KINDS:
        for key, value in kind.parse(data).items():
            fields[key] = fields.get(key, ()) + value if key == "more" else value
    return fields


def fits(scenario, model: str, planar: bool) -> list:
    """Every kind's findings of ``scenario`` on model ``model`` (its label; ``planar``: no sideways dof)."""
    return [f for kind in KINDS if hasattr(kind, "fits") for f in kind.fits(scenario, model, planar)]


def event_words(event: dict, short: bool = False) -> str:
    """An event as the summary (``short``) or the report says it, by the kind that recorded it."""
    for kind in KINDS:
        if kind.EVENT is not None and kind.EVENT == event.get("kind"):
            return kind.words(event, short)
    return printable(f"{event.get('kind')!s:.40}")  # a kind no module records: from a crafted file


def conditions(scenario) -> list[str]:
    """The words of every registered kind that is a condition of the whole run (a treadmill)."""
    return [kind.describe(scenario.get(kind.KEY)) for kind in KINDS
            if hasattr(kind, "describe") and scenario.get(kind.KEY) is not None]
