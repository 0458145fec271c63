"""Builds fsmtool's one C extension, the native control step, against the pinned MuJoCo wheel's headers.

Everything else about the package is in pyproject.toml. The extension is optional: if it cannot be built,
the install goes on and fsmtool runs its numpy step (``fsmtool doctor`` says which one is active).
"""

import importlib.util
import os

from setuptools import Extension, setup


def _mujoco_include() -> list[str]:
    """mujoco/include of the MuJoCo wheel in the build environment (pyproject's [build-system] pins it)."""
    spec = importlib.util.find_spec("mujoco")
    if spec is None or not spec.submodule_search_locations:
        return []
    include = os.path.join(list(spec.submodule_search_locations)[0], "include")
    return [include] if os.path.isdir(os.path.join(include, "mujoco")) else []


setup(ext_modules=[Extension(
    "fsmtool.native._step",
    sources=["fsmtool/native/step.c", "fsmtool/native/module.c"],
    depends=["fsmtool/native/step.h"],
    include_dirs=_mujoco_include(),
    extra_compile_args=["-O2", "-std=c11", "-fno-fast-math", "-ffp-contract=off"],
    optional=True,  # a failed build leaves the numpy step, with a warning at run time
)])
