"""What is wrong with a machine's model reference, as located problems (JSON path, message).

Kept apart from the binder so that checking a bundled name imports neither numpy nor mujoco.
"""

from __future__ import annotations

from fsmtool.body.locate import bundled_names, model_file
from fsmtool.errors import ModelError
from fsmtool.spec.model import ModelRef, Physics


def model_problems(model: ModelRef, physics: Physics | None = None) -> list[tuple[str, str]]:
    """Every problem of a model reference as (JSON path in the machine file, message); [] when it binds.

    A bundled name that does not exist, a missing MJCF or package, an MJCF that does not compile, and
    each wrong name, kind, axis, sign or actuator of a binding.
    """
    if isinstance(model, str):
        if model in bundled_names():
            return []
        return [("/model", f"model '{model}' is not bundled; available: {', '.join(bundled_names())}")]
    try:
        path = model_file(model)
    except ModelError as exc:
        return [("/model/package" if model.package and "package" in str(exc) else "/model/mjcf", str(exc))]
    from fsmtool.body import assemble
    from fsmtool.body.bind import load_body
    from fsmtool.body.check import binding_problems

    physics = physics or Physics()
    try:
        spec = assemble.load_spec(str(path))
        assemble.apply_physics(spec, physics)
        assemble.apply_turn(spec, model)
        compiled = assemble.compile_spec(spec, str(path))
    except ModelError as exc:
        return [("/model/mjcf", str(exc))]
    problems = binding_problems(compiled, model)
    if problems:
        return problems
    try:
        load_body(model, physics)
    except ModelError as exc:
        return [("/model", str(exc))]
    return []
