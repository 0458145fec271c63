"""The editor's `$schema` line a machine file starts with, right for wherever the file is written.

yaml-language-server reads `# yaml-language-server: $schema=PATH` to check a file as it is edited; a
relative PATH breaks when a file is written somewhere else (`fsmtool new`, an optimiser's best.yaml).
"""

from __future__ import annotations

import os
import re
from importlib import resources
from pathlib import Path

SCHEMA_LINE = re.compile(r"^# yaml-language-server: \$schema=.*$", re.MULTILINE)


def schema_reference(out: Path, schema: str = "machine.schema.json") -> str:
    """The `$schema` path for a file written at ``out``: relative inside the checkout, else absolute."""
    path = Path(str(resources.files("fsmtool").joinpath("schemas"))) / schema
    real = path.resolve()
    checkout = real.parent.parent  # an editable install reads schemas/ at the top of the checkout
    folder = Path(out).resolve().parent
    if (checkout / "pyproject.toml").is_file() and folder.is_relative_to(checkout):
        return Path(os.path.relpath(real, folder)).as_posix()
    return path.as_posix()


def schema_line(out: Path, schema: str = "machine.schema.json") -> str:
    return f"# yaml-language-server: $schema={schema_reference(out, schema)}"


def retarget(text: str, out: Path, schema: str = "machine.schema.json") -> str:
    """``text`` with its first `$schema` line pointing at the schema from ``out`` (none: unchanged)."""
    return SCHEMA_LINE.sub(lambda _: schema_line(out, schema), text, count=1)
