"""The body layer: finding, compiling and binding a planar biped model, and how a machine is played on it.

Above this layer nothing names a model's joints: the interpreter, the checks and the reports see the
seven convention channels (torso, then hip, knee, ankle of each leg) through a Biped. The package
imports no numpy or mujoco until a body is bound, so `fsmtool validate` of a bundled model stays light.
"""

from __future__ import annotations

from fsmtool.errors import ModelError

_LAZY = {"Biped": "fsmtool.body.biped", "Body": "fsmtool.body.bind", "load_body": "fsmtool.body.bind"}


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'fsmtool.body' has no attribute {name!r}")


def body_of(spec):
    """The Body a machine or composite runs on; a composite's machines must share model and physics."""
    from fsmtool.body.bind import load_body
    from fsmtool.spec.model import model_label

    machines = [spec] if not hasattr(spec, "segments") else [s.machine for s in spec.segments]
    keys = {(m.model, m.physics) for m in machines}
    if len(keys) != 1:
        labels = sorted({model_label(model) for model, _ in keys})
        raise ModelError(f"{spec.name!r} mixes models or physics settings ({', '.join(labels)}); "
                         "one run has one body")
    model, physics = keys.pop()
    return load_body(model, physics)


__all__ = ["Biped", "Body", "ModelError", "body_of", "load_body"]
