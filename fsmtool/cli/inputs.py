"""Input files of the CLI verbs: must exist, must load, and must be the kind of file the verb takes."""

from __future__ import annotations

from pathlib import Path

from fsmtool.errors import UsageError

# What each spec type is called in messages, and how its files start.
_KIND_WORDS = {"Machine": "machine", "Composite": "composite", "Scenario": "scenario"}


def read_spec(text: str, accepted: tuple[type, ...], role: str = "file"):
    """The spec of file ``text``, one of ``accepted``; UsageError when missing or of another kind.

    Invalid files raise MachineError with every finding (the CLI prints them all).
    """
    from fsmtool.load import load_file

    path = Path(text)
    if not path.is_file():
        raise UsageError(f"no such {role}: '{path}'")
    spec = load_file(path)
    if not isinstance(spec, accepted):
        wanted = " or ".join(_KIND_WORDS.get(t.__name__, t.__name__) for t in accepted)
        found = _KIND_WORDS.get(type(spec).__name__, type(spec).__name__)
        raise UsageError(f"'{path}' is a {found} file; a {wanted} file is expected here")
    return spec
