"""Output files written whole or not at all: to a hidden temporary name beside them, then renamed."""

from __future__ import annotations

import json
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path


def temporary_name(name: str) -> str:
    """The hidden name ``atomic`` writes file ``name`` under before renaming it (".metrics.tmp.json")."""
    path = Path(name)
    return f".{path.stem}.tmp{path.suffix}"


@contextmanager
def atomic(path: Path) -> Iterator[Path]:
    """Yield a temporary path (same folder and suffix) to write; on success it replaces ``path``.

    A crash, an interruption or an error while writing leaves the old file (or none), never half of one.
    """
    path = Path(path)
    tmp = path.with_name(temporary_name(path.name))
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def write_atomic(path: Path, data: bytes | str) -> Path:
    """Write ``data`` to ``path`` whole or not at all."""
    with atomic(path) as tmp:
        Path(tmp).write_bytes(data.encode() if isinstance(data, str) else data)
    return Path(path)


def write_json(path: Path, value) -> Path:
    return write_atomic(path, json.dumps(value, indent=2, allow_nan=False) + "\n")
