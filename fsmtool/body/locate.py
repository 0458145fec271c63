"""Finding a model's MJCF: a bundled name, a path beside the machine file, or a file of an installed package.

Nothing here imports mujoco or the named package: a package is found with importlib's finder, which
reads no code of it, so a machine file naming a package cannot make fsmtool run that package's code.
"""

from __future__ import annotations

import errno
import importlib.util
from importlib import resources
from pathlib import Path, PurePosixPath

from fsmtool.errors import ModelError
from fsmtool.findings import quote
from fsmtool.spec.limits import MAX_MJCF_BYTES
from fsmtool.spec.model import ModelBinding, ModelRef

# Optional extras that provide the example models' packages, for the message when one is missing.
EXTRAS = {"dm_control": "fsmtool[models]", "gymnasium": "fsmtool[models]"}


def bundled_names() -> list[str]:
    """Names of the bundled models (one MJCF file each), sorted."""
    folder = resources.files("fsmtool.models")
    return sorted(e.name.removesuffix(".xml") for e in folder.iterdir() if e.name.endswith(".xml"))


def bundled_path(name: str) -> Path:
    """The MJCF of bundled model ``name``; ModelError naming the available ones otherwise."""
    available = bundled_names()
    if name not in available:
        raise ModelError(f"model '{name}' is not bundled; available: {', '.join(available)}")
    return Path(str(resources.files("fsmtool.models").joinpath(f"{name}.xml")))


def _relative_parts(text: str, what: str) -> PurePosixPath:
    path = PurePosixPath(text.replace("\\", "/"))
    if path.is_absolute():
        raise ModelError(f"{what} {quote(text)} must be a relative path")
    if not path.parts:
        raise ModelError(f"{what} {quote(text)} names no file")
    return path


def package_root(package: str) -> Path:
    """The folder of installed Python package ``package``, found without importing it."""
    if not package.replace("_", "a").replace(".", "a").isalnum() or package.startswith("."):
        raise ModelError(f"package {quote(package)} is not a Python package name")
    try:
        found = importlib.util.find_spec(package.split(".")[0])
    except (ImportError, ValueError):
        found = None
    if found is None or not found.submodule_search_locations:
        extra = EXTRAS.get(package.split(".")[0])
        hint = f"; install it with: pip install '{extra}'" if extra else ""
        raise ModelError(f"package {quote(package)} is not installed{hint}")
    root = Path(list(found.submodule_search_locations)[0])
    for part in package.split(".")[1:]:
        root = root / part
    return root


def binding_path(binding: ModelBinding) -> Path:
    """The MJCF file a binding names; ModelError when it is missing, or leaves its package's folder."""
    rel = _relative_parts(binding.mjcf, "mjcf path")
    if binding.package:
        root = package_root(binding.package)
        path = root.joinpath(*rel.parts)
        try:
            inside = path.resolve().is_relative_to(root.resolve())
        except (OSError, RuntimeError, ValueError):  # ValueError: a NUL in the path
            inside = False
        if not inside:
            raise ModelError(f"mjcf {quote(binding.mjcf)} is not inside package {quote(binding.package)}")
        where = f"in package {quote(binding.package)} ({root})"
    else:
        path = Path(binding.base).joinpath(*rel.parts)
        where = f"relative to {binding.base}"
    from fsmtool.reading import kind_of_mode  # the words for what is not a file, in one place

    try:
        mode, size = path.stat().st_mode, path.stat().st_size
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise ModelError(f"mjcf {quote(binding.mjcf)} {where} is a symlink loop, not a file") from None
        missing = f"mjcf {quote(binding.mjcf)} not found {where}: no file {quote(str(path))}"
        raise ModelError(missing) from None
    except ValueError:  # a NUL in the path
        raise ModelError(f"mjcf {quote(binding.mjcf)} holds a NUL character") from None
    kind = kind_of_mode(mode)
    if kind is not None:
        raise ModelError(f"mjcf {quote(binding.mjcf)} {where} is {kind}, not a file")
    if size > MAX_MJCF_BYTES:
        raise ModelError(f"mjcf {quote(binding.mjcf)} is {size} bytes; at most {MAX_MJCF_BYTES} are read")
    return path


def model_file(model: ModelRef) -> Path:
    """The MJCF file of a model reference (a bundled name or a binding)."""
    if isinstance(model, str):
        return bundled_path(model)
    return binding_path(model)
