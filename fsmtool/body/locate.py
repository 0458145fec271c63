"""Finding a model's MJCF: a bundled name, a path beside the machine file, or a file of an installed package.

Nothing here imports mujoco or the named package: a package is found with importlib's finder, which
reads no code of it, so a machine file naming a package cannot make fsmtool run that package's code.
"""

from __future__ import annotations

import importlib.util
from importlib import resources
from pathlib import Path, PurePosixPath

from fsmtool.errors import ModelError
from fsmtool.spec.model import ModelBinding, ModelRef, model_label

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
    if path.is_absolute() or not path.parts:
        raise ModelError(f"{what} {text!r} must be a relative path")
    return path


def package_root(package: str) -> Path:
    """The folder of installed Python package ``package``, found without importing it."""
    if not package.replace("_", "a").replace(".", "a").isalnum() or package.startswith("."):
        raise ModelError(f"package {package!r} is not a Python package name")
    try:
        found = importlib.util.find_spec(package.split(".")[0])
    except (ImportError, ValueError):
        found = None
    if found is None or not found.submodule_search_locations:
        extra = EXTRAS.get(package.split(".")[0])
        hint = f"; install it with: pip install '{extra}'" if extra else ""
        raise ModelError(f"package {package!r} is not installed{hint}")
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
        except (OSError, RuntimeError):
            inside = False
        if not inside:
            raise ModelError(f"mjcf {binding.mjcf!r} is not inside package {binding.package!r}")
        where = f"in package {binding.package!r} ({root})"
    else:
        path = Path(binding.base).joinpath(*rel.parts)
        where = f"relative to {binding.base}"
    try:
        regular = path.is_file()
    except (OSError, RuntimeError):
        regular = False
    if not regular:
        raise ModelError(f"mjcf {binding.mjcf!r} not found {where}: no file {path}")
    return path


def model_file(model: ModelRef) -> Path:
    """The MJCF file of a model reference (a bundled name or a binding)."""
    if isinstance(model, str):
        return bundled_path(model)
    return binding_path(model)


def describe(model: ModelRef) -> str:
    """A model for messages: its label and, for a binding, where its MJCF comes from."""
    if isinstance(model, str):
        return f"'{model}'"
    origin = f"package {model.package}" if model.package else model.base
    return f"'{model_label(model)}' ({model.mjcf} in {origin})"
