"""The body layer: finding, compiling and binding a planar biped model, and how a machine is played on it.

Above this layer nothing names a model's joints: the interpreter, the checks and the reports see the
seven convention channels (torso, then hip, knee, ankle of each leg) through a Biped.
"""

from fsmtool.body.bind import Body, load_body
from fsmtool.body.biped import Biped
from fsmtool.errors import ModelError


def body_of(spec) -> Body:
    """The Body a machine or composite runs on; a composite's machines must share model and physics."""
    machines = [spec] if not hasattr(spec, "segments") else [s.machine for s in spec.segments]
    keys = {(m.model, m.physics) for m in machines}
    if len(keys) != 1:
        from fsmtool.spec.model import model_label

        labels = sorted({model_label(m) for m, _ in keys})
        raise ModelError(f"{spec.name!r} mixes models or physics settings ({', '.join(labels)}); "
                         "one run has one body")
    model, physics = keys.pop()
    return load_body(model, physics)


__all__ = ["Biped", "Body", "ModelError", "body_of", "load_body"]
