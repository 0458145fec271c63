"""Input files of the CLI verbs: must exist, must load and pass the checks, and be the kind the verb takes."""

from __future__ import annotations

from pathlib import Path

from fsmtool.errors import UsageError

# What each spec type is called in messages, and how its files start.
_KIND_WORDS = {"Machine": "machine", "Composite": "composite", "Scenario": "scenario"}


def check_input(text: str, role: str = "file") -> None:
    """UsageError unless ``text`` names a regular file (a FIFO, device or folder says what it is)."""
    from fsmtool.findings import quote
    from fsmtool.reading import examine

    problem = examine(text)
    if problem is not None and problem.reason == "missing":
        raise UsageError(f"no such {role}: {quote(text, 200)}")
    if problem is not None and problem.reason == "not-a-file":
        raise UsageError(f"{role} {quote(text, 200)} {problem.message}")


def read_spec(text: str, accepted: tuple[type, ...], role: str = "file", warn: bool = False):
    """The checked spec of file ``text``, one of ``accepted``; UsageError when missing or of another kind.

    Invalid files raise MachineError with every finding (the CLI prints them all); with ``warn`` the
    warnings `fsmtool validate` prints (a duration that looks like milliseconds ...) go to stderr, as
    validate words them, and the file is still used.
    """
    import sys

    from fsmtool.cli.checked import check_file
    from fsmtool.findings import Severity
    from fsmtool.load.loaded import usable

    path = Path(text)
    check_input(text, role)
    spec, findings = check_file(path)
    spec = usable(spec, findings)
    if warn:
        for finding in findings:
            if finding.severity is Severity.WARNING:
                print(finding.render(), file=sys.stderr)
    if not isinstance(spec, accepted):
        wanted = " or ".join(_KIND_WORDS.get(t.__name__, t.__name__) for t in accepted)
        found = _KIND_WORDS.get(type(spec).__name__, type(spec).__name__)
        raise UsageError(f"'{path}' is a {found} file; a {wanted} file is expected here")
    return spec


def read_runnable(text: str, warn: bool = False):
    """The Machine or Composite of file ``text`` (what simulate and view run); ``warn``: its warnings on
    stderr (read_spec)."""
    from fsmtool.spec import Composite, Machine

    return read_spec(text, (Machine, Composite), warn=warn)


def read_scenario(text: str, warn: bool = False):
    """The Scenario of file ``text``; UsageError when it is missing or another kind of file."""
    from fsmtool.spec.scenario import Scenario

    return read_spec(text, (Scenario,), role="scenario file", warn=warn)
