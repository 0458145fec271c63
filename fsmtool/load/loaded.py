"""What loading one file gave: its spec, the loader's own findings, and what the checks still have to read.

The loader never runs a check (fsmtool/check/ sits above it): it hands over the Machine it built (also
one built with placeholders, whose spec is withheld), the pointers whose semantic findings would only
repeat a schema error, and the files this one names. fsmtool/cli/checked.py runs the checks on them.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from fsmtool.errors import MachineError
from fsmtool.findings import Finding, Severity
from fsmtool.load.schema import sort_findings
from fsmtool.spec.machine import Machine


@dataclass(frozen=True)
class Part:
    """A file another file names (a composite's machine, a search's machine or scenario), as loaded."""

    loaded: Loaded
    invalid: Finding  # what the naming file says at its reference when this file is invalid
    flagged: bool  # the loader has said it already: the file has errors of its own

    @property
    def spec(self):
        """The part's spec for the naming file to build with, or None when the loader found it invalid."""
        return None if self.flagged else self.loaded.spec


@dataclass(frozen=True)
class Loaded:
    """One file as loaded (and, through ``parts``, the files it names).

    ``draft`` is a machine file's Machine as built, placeholders and all: what the semantic checks read,
    also when ``spec`` is withheld. ``moot`` holds the pointers where a semantic finding would only
    repeat a schema finding (a placeholder's number, a misspelt duration). ``conditional`` holds those of
    ``findings`` that are about a file it names (a search's parameters, resolved on its machine): they
    stand only if that file passes its checks.
    """

    spec: object | None  # Machine, Composite, Scenario, Search; None when the file cannot be used
    findings: tuple[Finding, ...]  # the loader's: YAML, schema, the files it names, the analysis reference
    draft: Machine | None = None
    units: str = "radians"  # the machine file's `units` (the Machine holds radians whatever it said)
    moot: frozenset[str] = frozenset()
    parts: tuple[Part, ...] = ()
    conditional: tuple[Finding, ...] = ()

    @property
    def errors(self) -> list[Finding]:
        return [f for f in self.findings if f.severity is Severity.ERROR]

    def after(self, reading: list[Finding]) -> Loaded:
        """This, with the findings of reading the file (its YAML warnings) before it, all sorted."""
        return replace(self, findings=tuple(sort_findings([*reading, *self.findings])))


def part_of(loaded: Loaded, invalid: Finding, findings: list[Finding]) -> Part:
    """``loaded`` as a part of the file naming it, its findings added to that file's ``findings``; with
    ``invalid`` too, now, when the part has errors of its own (else the checks add it if they find some)."""
    findings.extend(loaded.findings)
    flagged = loaded.spec is None or bool(loaded.errors)
    if flagged:
        findings.append(invalid)
    return Part(loaded, invalid, flagged)


def usable(spec, findings) -> object:
    """``spec`` when it exists and no finding is an error; else MachineError carrying every error."""
    errors = [f for f in findings if f.severity is Severity.ERROR]
    if errors or spec is None:
        raise MachineError(errors)
    return spec
