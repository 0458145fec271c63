"""Output files written whole or not at all: a crash or a bad argument never leaves half a file."""

from __future__ import annotations

import json
import os
import tempfile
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


def write_atomic(path: Path, data: bytes | str) -> Path:
    """Write to a temporary file beside ``path`` and rename it into place."""
    payload = data.encode() if isinstance(data, str) else data
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(payload)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def write_json(path: Path, value) -> Path:
    return write_atomic(path, json.dumps(value, indent=2, allow_nan=False) + "\n")
