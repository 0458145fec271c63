"""Files loaded, then checked: the one place the loader's specs meet fsmtool.check, for every verb.

The loader (fsmtool.load) returns what it built and its own findings; the checks (fsmtool.check) read
specs. Here a loaded file's machines get their semantic checks (a composite's and a search's machines
too, each at its own lines, and the naming file says at its reference which one is invalid), then a
composite whose machines are valid gets its schedule's checks. Feasibility, which costs seconds, is
run by the verbs that ask for it (validate, simulate, view).
"""

from __future__ import annotations

from fsmtool.check.semantics import check_machine
from fsmtool.findings import Finding, Severity
from fsmtool.load.kinds import load_data, load_path
from fsmtool.load.loaded import Loaded, usable
from fsmtool.load.schema import sort_findings
from fsmtool.spec.composite import Composite


def check_findings(loaded: Loaded) -> tuple[list[Finding], bool]:
    """The checks' findings of ``loaded`` and of the files it names, and whether they leave its spec
    usable (False when a file it names turned out invalid)."""
    findings = []
    if loaded.draft is not None:  # a machine: its semantics, but never at a pointer a schema error holds
        findings += [f for f in check_machine(loaded.draft, loaded.units)
                     if f.location.json_path not in loaded.moot]
    usable_spec = True
    for part in loaded.parts:
        more, part_usable = check_findings(part.loaded)
        findings += more
        if not part.flagged and (not part_usable or any(f.severity is Severity.ERROR for f in more)):
            findings.append(part.invalid)
            usable_spec = False
    if isinstance(loaded.spec, Composite) and usable_spec:  # its machines are valid: now the schedule
        from fsmtool.check.composite import check_composite  # numpy: only a composite needs it

        findings += check_composite(loaded.spec)
    return findings, usable_spec


def checked(loaded: Loaded) -> tuple[object | None, list[Finding]]:
    """The spec of a loaded file (None when it cannot be used) and every finding: the loader's, the
    checks'."""
    more, usable_spec = check_findings(loaded)
    # findings about a named file's content are noise once that file is invalid (a parameter path on a
    # machine whose states are wrong): reported only with it valid
    own = [f for f in loaded.findings if usable_spec or f not in loaded.conditional]
    return (loaded.spec if usable_spec else None), sort_findings([*own, *more])


def check_data(data, source) -> tuple[object | None, list[Finding]]:
    """The spec and every finding of parsed data, by its kind."""
    return checked(load_data(data, source))


def check_file(path) -> tuple[object | None, list[Finding]]:
    """The spec (Machine, Composite ...) of any file and every finding: YAML, schema, semantics."""
    return checked(load_path(path))


def checked_spec(path):
    """The spec of any file when nothing in it is an error; MachineError carrying every error finding."""
    return usable(*check_file(path))
