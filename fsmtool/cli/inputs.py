"""Input files of the CLI verbs: must exist, must load, and must be the kind of file the verb takes."""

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


def read_spec(text: str, accepted: tuple[type, ...], role: str = "file"):
    """The spec of file ``text``, one of ``accepted``; UsageError when missing or of another kind.

    Invalid files raise MachineError with every finding (the CLI prints them all).
    """
    from fsmtool.load import load_file

    path = Path(text)
    check_input(text, role)
    spec = load_file(path)
    if not isinstance(spec, accepted):
        wanted = " or ".join(_KIND_WORDS.get(t.__name__, t.__name__) for t in accepted)
        found = _KIND_WORDS.get(type(spec).__name__, type(spec).__name__)
        raise UsageError(f"'{path}' is a {found} file; a {wanted} file is expected here")
    return spec
