"""Feasibility of a composite: each referenced machine, its ramped durations, and the pose at each switch."""

from __future__ import annotations

from dataclasses import replace

from fsmtool.check.feasibility.machine import check_machine_feasibility, check_switch
from fsmtool.findings import Finding, Severity, locate
from fsmtool.spec.machine import Exit


def _switches_anywhere(segment) -> bool:
    from fsmtool.spec.composite import SwitchRule

    return segment.switch is SwitchRule.IMMEDIATE or any(s.exit is Exit.NEVER for s in segment.machine.states)


def _ramped(segment):
    """The segment's machine with every timeout state at the shortest duration of its ramp, or None."""
    ramp = segment.durations
    if ramp is None:
        return None, None
    shortest = min(ramp.start, ramp.end)
    states = tuple(replace(s, duration=shortest) if s.exit is Exit.TIMEOUT else s
                   for s in segment.machine.states)
    return replace(segment.machine, states=states), shortest


def check_composite(composite) -> list[Finding]:
    """Findings of every machine (once per file), of its shortest ramped durations, and of each switch."""
    findings: list[Finding] = []
    seen: set[str] = set()
    for index, segment in enumerate(composite.segments):
        machine = segment.machine
        key = machine.source.path or segment.path
        plain = []
        if key not in seen:
            seen.add(key)
            plain = check_machine_feasibility(machine)
            findings += plain
        ramped, shortest = _ramped(segment)
        if ramped is not None:
            known = {f.message for f in (plain or check_machine_feasibility(machine))}
            where = locate(composite.source, f"/schedule/{index}/durations")
            for f in check_machine_feasibility(ramped):
                # errors only: the PD view would also need the segment's gain ramp and overrides
                if f.message not in known and f.severity is Severity.ERROR:
                    findings.append(Finding(f.severity, f"segment {index} ('{segment.path}') with durations "
                                            f"ramped to {shortest:g} s: {f.message}", f.rule, where))
    for index in range(len(composite.segments) - 1):
        before, after = composite.segments[index], composite.segments[index + 1]
        findings += check_switch(before.machine, after.machine, pointer=f"/schedule/{index + 1}/machine",
                                 source=composite.source, cycle_end=not _switches_anywhere(before))
    return findings
