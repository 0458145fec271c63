"""Checks of a scenario against the model it runs on: what the file alone cannot tell."""

from __future__ import annotations

from fsmtool.findings import Finding, error, locate, quote
from fsmtool.spec.scenario import Scenario


def check_scenario_fits(scenario: Scenario, model: str, planar: bool) -> list[Finding]:
    """Every finding of ``scenario`` on model ``model`` (its label); ``planar``: it cannot move along y."""
    findings = []
    source = scenario.source
    for i, push in enumerate(scenario.pushes):
        if planar and push.lateral:
            # point at the key that turned the push, whichever the file used
            key = "angle" if f"/pushes/{i}/angle" in source.values else "direction"
            findings.append(error(
                f"push {i + 1} has a sideways component (angle {push.angle:g} deg) but model "
                f"{quote(model)} is planar: it has no lateral degree of freedom (no root slide along y), "
                "so it cannot be pushed sideways; push forward or backward, or run a 3D model",
                "scenario.push-planar", locate(source, f"/pushes/{i}/{key}", at_key=True)))
    return findings
