"""The model files a search reads beside its YAML: a bound MJCF and every file it names, for the digests.

A resume must read the same bytes of every file the search read (record.files_read). Besides the search,
machine, segment and scenario files, a machine bound to an MJCF (`model: {mjcf: ...}`) makes MuJoCo read
that file, its `<include>`s and the assets they name (meshes, textures, height fields, skins, attached
models): a mass doubled in the XML is another search. Which files those are is the body layer's survey's
answer (fsmtool/body/mjcf.py, every folder MuJoCo may look in), so the files hashed are the files
surveyed. The bundled models are fsmtool's own package data, like its code, and are not listed.
"""

from __future__ import annotations

from pathlib import Path

from fsmtool.errors import ModelError

MAX_MODEL_FILES = 200  # files hashed of one model (a biped has 1; dm_control's dog about 60 meshes)


def model_files(spec) -> list[Path]:
    """Every file the MJCF bindings of ``spec`` (a machine, or a composite's machines) make MuJoCo read."""
    from fsmtool.body.locate import binding_path
    from fsmtool.spec.composite import Composite
    from fsmtool.spec.model import ModelBinding

    machines = [s.machine for s in spec.segments] if isinstance(spec, Composite) else [spec]
    out: list[Path] = []
    for machine in machines:
        if isinstance(machine.model, ModelBinding):
            out += [path for path in mjcf_files(binding_path(machine.model)) if path not in out]
    return out


def mjcf_files(top: Path) -> list[Path]:
    """``top`` and the files it names, as the survey finds them, at most MAX_MODEL_FILES; only ``top`` for
    an MJCF the survey refuses (the model's own checks refuse it, located at `model:`, before any run)."""
    from fsmtool.body.mjcf import survey

    try:
        return survey(top)[:MAX_MODEL_FILES]
    except ModelError:
        return [top]
