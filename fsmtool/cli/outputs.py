"""Output folders for the CLI verbs (their files are written whole or not at all: report.files)."""

from __future__ import annotations

from pathlib import Path

from fsmtool.errors import UsageError


def prepare_dir(path: str | Path) -> Path:
    """Create the output folder; UsageError if it cannot be (a file stands there, no permission)."""
    out = Path(path)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UsageError(f"cannot create output folder '{out}': {exc.strerror or exc}") from None
    return out
