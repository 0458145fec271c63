"""The model files a search reads beside its YAML: a bound MJCF and every file it names, for the digests.

A resume must read the same bytes of every file the search read (record.files_read). Besides the search,
machine, segment and scenario files, a machine bound to an MJCF (`model: {mjcf: ...}`) makes MuJoCo read
that file, its `<include>`s and the assets they name (meshes, textures, height fields, skins, attached
models): a mass doubled in the XML is another search. The bundled models are fsmtool's own package data,
like its code, and are not listed. Files are found the way MuJoCo resolves them (relative to the top
model's folder, assets through `<compiler meshdir/texturedir/assetdir>`), read bounded, never followed
past MAX_MODEL_FILES; a name that is no regular file is left to the model's own checks.
"""

from __future__ import annotations

from pathlib import Path
from xml.parsers import expat

from fsmtool.spec.limits import MAX_MJCF_BYTES

MAX_MODEL_FILES = 200  # files one model names (a biped has 1; dm_control's dog about 60 meshes)
_XML = {"include", "model"}  # a named file that is MJCF itself: its own names count too
_DIRS = {"mesh": "meshdir", "skin": "meshdir", "hfield": "texturedir", "texture": "texturedir"}


def model_files(spec) -> list[Path]:
    """Every file the MJCF bindings of ``spec`` (a machine, or a composite's machines) make MuJoCo read."""
    from fsmtool.spec.composite import Composite
    from fsmtool.spec.model import ModelBinding

    machines = [s.machine for s in spec.segments] if isinstance(spec, Composite) else [spec]
    out: list[Path] = []
    for machine in machines:
        if isinstance(machine.model, ModelBinding):
            from fsmtool.body.locate import binding_path

            for path in mjcf_files(binding_path(machine.model)):
                if path not in out:
                    out.append(path)
    return out


def mjcf_files(top: Path) -> list[Path]:
    """``top`` and the files it names, includes first searched for names of their own."""
    found, queue, dirs = [top], [top], {}
    while queue:
        path = queue.pop(0)
        for tag, attrs in _elements(path):
            if tag == "compiler":
                dirs.update({k: v for k, v in attrs.items() if k in ("meshdir", "texturedir", "assetdir")})
            for key, value in attrs.items():
                if not key.startswith("file") or not value:
                    continue
                folder = dirs.get(_DIRS.get(tag, ""), dirs.get("assetdir", "")) if tag not in _XML else ""
                named = top.parent / folder / value
                if named not in found and named.is_file() and len(found) < MAX_MODEL_FILES:
                    found.append(named)
                    if tag in _XML:
                        queue.append(named)
    return found


def _elements(path: Path) -> list[tuple[str, dict]]:
    """(tag, attributes) of every element of the XML at ``path``; none when it is unreadable or no XML
    (the model's own checks say why when it is loaded)."""
    from fsmtool.load.reading import read_limited

    data, problem = read_limited(path, MAX_MJCF_BYTES)
    out: list[tuple[str, dict]] = []
    if problem is not None:
        return out
    parser = expat.ParserCreate()
    parser.StartElementHandler = lambda tag, attrs: out.append((tag, attrs))
    parser.EntityDeclHandler = _no_entities
    try:
        parser.Parse(data, True)
    except (expat.ExpatError, ValueError):
        pass
    return out


def _no_entities(*_args) -> None:
    """An XML entity (a billion laughs) stops the read: MuJoCo's parser refuses a model with one anyway."""
    raise ValueError("an MJCF declares no entities")
