"""Feasibility of one machine and of a switch between two: static pose checks, transition NLPs, the PD view.

Heavy modules (casadi, mujoco) load on the first call, never at import.
"""

from __future__ import annotations

from collections.abc import Iterable

from fsmtool.findings import Finding, Severity, locate
from fsmtool.spec.machine import Machine
from fsmtool.spec.model import is_spatial


def check_machine_feasibility(machine: Machine) -> list[Finding]:
    """Every feasibility finding of one machine: static pose checks, transition NLPs, the PD view."""
    from fsmtool.body.played import Phase
    from fsmtool.body.played import transitions as phases
    from fsmtool.check.feasibility.checks import check_transition
    from fsmtool.check.feasibility.engine import engine_for
    from fsmtool.check.feasibility.limits import limits_for
    from fsmtool.check.feasibility.pd import check_pd
    from fsmtool.check.feasibility.static import check_pose
    from fsmtool.errors import ModelError

    limits, findings = limits_for(machine)
    if findings or not machine.states:
        return findings
    if is_spatial(machine.model):  # a 3D body: the static checks on its own kinematics (spatial.py)
        from fsmtool.check.feasibility.spatial import check_spatial_poses

        return check_spatial_poses(machine, limits) + _gain_findings(machine)
    try:
        engine = engine_for(machine.model, machine.physics)
    except ModelError as exc:
        return [Finding(Severity.ERROR, str(exc), "feasibility.model", locate(machine.source, "/model"))]
    findings += _gain_findings(machine)
    pairs = phases(machine)
    holdable = {}
    for index, state in enumerate(machine.states):
        pose_findings, ok = check_pose(engine, machine, Phase(index, state, state.stance), limits)
        findings += pose_findings
        holdable[index] = ok
    for src, dst in pairs:
        if not (holdable[src.index] and holdable[dst.index]):
            continue  # a pose that cannot be held even at rest has been reported; its NLP has no answer
        moves = check_transition(engine, machine, src, dst, limits)
        findings += moves
        if not moves:
            findings += check_pd(engine, machine, src, dst)
    return findings


def check_spatial_transitions(machine: Machine) -> list[Finding]:
    """The transition NLPs of a machine on a 3D body, one foot planted (spatial_dynamics.py).

    Not yet part of check_machine_feasibility (docs/feasibility.md, "A 3D body", says why): a
    12-joint NLP costs seconds where the budget is 3 s, and the shipped draft natural_walk3d asks
    transitions the same rule refuses in the plane.
    """
    from fsmtool.body.played import transitions as phases
    from fsmtool.check.feasibility.checks import check_transition
    from fsmtool.check.feasibility.engine import engine_for
    from fsmtool.check.feasibility.limits import limits_for
    from fsmtool.errors import ModelError

    limits, findings = limits_for(machine)
    if findings or not machine.states or not is_spatial(machine.model):
        return findings
    try:
        engine = engine_for(machine.model, machine.physics)
        return [finding for src, dst in phases(machine)
                for finding in check_transition(engine, machine, src, dst, limits)]
    except ModelError as exc:
        return [Finding(Severity.ERROR, str(exc), "feasibility.model", locate(machine.source, "/model"))]


def _gain_findings(machine: Machine) -> list[Finding]:
    """The gains the model's timestep and motors cannot carry (gains.py), on any body."""
    from fsmtool.check.feasibility.gains import check_gains
    from fsmtool.errors import ModelError

    try:
        return check_gains(machine)
    except ModelError:
        return []  # a model that cannot be bound is reported by the checks that need it first


def check_switch(before: Machine, after: Machine, from_state: str | None = None,
                 pointer: str | None = None, source=None, *, cycle_end: bool = False) -> list[Finding]:
    """Findings of switching from ``before`` into ``after``'s initial state (played as written).

    From ``from_state`` (as written), else from every phase of ``before`` (mirrored ones too), or, with
    ``cycle_end``, from the phases that complete its cycle. The motion goes from the old key pose to the
    new one within the new state's duration. ``pointer`` and ``source`` (a composite's SourceMap) place
    the findings in the composite file; by default they point at ``after``'s initial state.
    """
    from dataclasses import replace

    from fsmtool.body.played import Phase, all_phases
    from fsmtool.check.feasibility.checks import check_transition
    from fsmtool.check.feasibility.engine import engine_for
    from fsmtool.check.feasibility.limits import limits_for
    from fsmtool.errors import ModelError

    limits, findings = limits_for(after)
    if findings or is_spatial(after.model):  # a 3D switch: the machines' own static checks only
        return findings
    try:
        engine = engine_for(after.model, after.physics)
    except ModelError:
        return []  # reported by the machine's own check
    j = after.state_index(after.initial_state)
    dst = Phase(j, after.states[j], after.states[j].stance)
    if from_state is not None:
        i = before.state_index(from_state)
        sources = [Phase(i, before.states[i], before.states[i].stance)]
    else:
        sources = [src for src, ends in all_phases(before) if ends or not cycle_end]
    target = after if source is None else replace(after, source=source)
    out = []
    for src in sources:
        for finding in check_transition(engine, target, src, dst, limits, pointer, switch=True):
            origin = f"from {before.name!r} state {src.label}"
            message = finding.message.replace(f"from {src.label}", origin, 1)
            out.append(Finding(finding.severity, f"switch to {after.name!r}: {message}", finding.rule,
                               finding.location))
    return out


def check_switch_poses(switches: Iterable[tuple[Machine, Machine, str | None]], *, source=None,
                       pointers: Iterable[str] | None = None) -> list[Finding]:
    """Findings of a list of switches: each (machine before, machine after, state left or None)."""
    switches = list(switches)
    pointers = list(pointers) if pointers is not None else [None] * len(switches)
    findings: list[Finding] = []
    for (before, after, from_state), pointer in zip(switches, pointers, strict=True):
        findings += check_switch(before, after, from_state, pointer, source)
    return findings
