"""An MJCF surveyed before MuJoCo parses it: every file it names, its size in elements, no XML entities.

MuJoCo's parser reads what an MJCF includes (`<include file>`, meshes, textures, height fields, skins,
attached models) on its own, and takes time superlinear in the elements it builds. So before it runs,
fsmtool reads the MJCF and its includes itself, bounded (fsmtool/reading.py: regular files only,
never blocking), refuses any file the MJCF names that is a FIFO, a device, a directory or too large,
and counts the elements MuJoCo would build (a `<replicate count>` multiplies what it holds). The files it
finds are the one answer to "which files does this MJCF make MuJoCo read": a search hashes them for its
resume (fsmtool/optimize/inputs.py).
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from xml.parsers import expat

from fsmtool.errors import ModelError
from fsmtool.findings import quote
from fsmtool.spec.limits import MAX_MJCF_BYTES

# Elements an MJCF builds (a <replicate count> multiplies what it holds): dm_control's dog, the largest
# model of the libraries fsmtool binds, has 878; MuJoCo's parse time grows faster than the count (10 000
# bodies: 5 s to parse, 100 s to validate), so 5000 keeps a model's validation to about a second.
MAX_MJCF_ELEMENTS = 5000
MAX_MJCF_DEPTH = 100  # nesting levels of an MJCF's elements: a biped is about 10, the dog 33
# Bodies and joints: feasibility's symbolic model grows faster than their number (90 more than biped2d's
# double its time; 1600 more take over 10 minutes). dm_control's CMU humanoid has 31 bodies and 62 joints.
MAX_MJCF_BODIES = 100
MAX_MJCF_JOINTS = 100
_BODIES = {"body": "bodies", "composite": "bodies", "flexcomp": "bodies", "joint": "joints",
           "freejoint": "joints"}
_BOUNDS = {"elements": MAX_MJCF_ELEMENTS, "bodies": MAX_MJCF_BODIES, "joints": MAX_MJCF_JOINTS}

_DIRS = ("assetdir", "meshdir", "texturedir")  # <compiler> folders asset files are relative to
_MULTIPLY = {"replicate", "composite", "flexcomp"}  # elements whose `count` repeats what they build
_INCLUDED = {"include"}  # a file whose elements are part of the model
_MODELS = {"model"}  # an asset that is a whole MJCF (for <attach>): surveyed like an include


class _Survey:
    """The running totals of one model's survey (its files, bytes and weighted element count)."""

    def __init__(self, top: Path) -> None:
        self.top, self.folder = top, top.parent
        self.counts = dict.fromkeys(_BOUNDS, 0)  # weighted: what MuJoCo would build
        self.bytes, self.seen = 0, set()
        self.dirs: dict[str, str] = {}
        self.files: dict[Path, None] = {}  # every file MuJoCo may read, in the order named (a set)

    def fail(self, what: str) -> ModelError:
        """'model PATH <what>': what completes the sentence ("names the file 'x', which is ...")."""
        return ModelError(f"model {quote(str(self.top))} {what}")

    def add(self, what: str, n: int) -> None:
        self.counts[what] += n
        if self.counts[what] > _BOUNDS[what]:
            raise self.fail(f"builds more than {_BOUNDS[what]} {what}, more than fsmtool binds (a biped has "
                            "a few dozen bodies and joints; a <replicate> counts each copy)")

    def read(self, path: Path, named: str | None) -> bytes:
        from fsmtool.reading import read_limited

        data, problem = read_limited(path, MAX_MJCF_BYTES - self.bytes)
        if problem is not None:
            what = f"is more than {MAX_MJCF_BYTES} bytes with what it includes" \
                if problem.reason == "too-large" else problem.message
            raise self.fail(what if named is None else f"includes {quote(named)}, which {what}")
        self.bytes += len(data)
        return data

    def parse(self, path: Path, weight: int, named: str | None = None) -> None:
        key = os.path.realpath(path)
        if key in self.seen:  # MuJoCo refuses a file included twice; one survey of it is enough
            return
        self.seen.add(key)
        self.files[path] = None
        data = self.read(path, named)
        parser = expat.ParserCreate()
        stack: list[int] = [weight]  # each open element's weight: the product of the counts around it
        files: list[tuple[str, str, int]] = []

        def start(tag: str, attrs: dict) -> None:
            w = stack[-1]
            self.add("elements", w)
            if tag in _BODIES:
                self.add(_BODIES[tag], w * (_count(attrs.get("count")) if tag in _MULTIPLY else 1))
            if len(stack) > MAX_MJCF_DEPTH:
                raise self.fail(f"nests elements deeper than {MAX_MJCF_DEPTH} levels")
            if tag == "compiler":
                self.dirs.update({k: attrs[k] for k in _DIRS if k in attrs})
            for key, value in attrs.items():
                if key.startswith("file"):
                    files.append((tag, value, w))
            stack.append(w * _count(attrs.get("count")) if tag in _MULTIPLY else w)

        def entity(*_args) -> None:
            raise self.fail("declares XML entities (<!ENTITY>): MuJoCo does not expand them, so an MJCF "
                            "has none")

        parser.StartElementHandler = start
        parser.EndElementHandler = lambda tag: stack.pop()
        parser.EntityDeclHandler = entity
        try:
            parser.Parse(data, True)
        except expat.ExpatError as exc:
            where = "" if named is None else f" (in {quote(named)})"
            raise self.fail(f"is not well-formed XML{where}: {expat.ErrorString(exc.code)} at line "
                            f"{exc.lineno}") from None
        for tag, value, w in files:
            self.named(tag, value, w, path.parent)

    def named(self, tag: str, value: str, weight: int, here: Path) -> None:
        """A file the MJCF names: refused when it is not a regular file or too large; an include (or an
        attached model) is surveyed too. Every folder MuJoCo may look in is tried (the naming file's, the
        top file's, the <compiler> folders); a file in none is left to MuJoCo's own message."""
        from fsmtool.reading import examine

        if "\x00" in value or not value:
            raise self.fail(f"names the file {quote(value)} in its <{tag}>, which is no file name")
        folders = [here, self.folder, *(self.folder / self.dirs[d] for d in _DIRS if d in self.dirs)]
        for folder in dict.fromkeys(folders):
            path = folder / value
            if not os.path.lexists(path):
                continue
            problem = examine(path, MAX_MJCF_BYTES)
            if problem is not None:
                what = f"is more than {MAX_MJCF_BYTES} bytes" if problem.reason == "too-large" \
                    else problem.message
                raise self.fail(f"names the file {quote(value)} in its <{tag}>, which {what}")
            if tag in _INCLUDED or tag in _MODELS:
                self.parse(path, weight, value)
            else:
                self.files[path] = None


def _count(text: str | None) -> int:
    """A `count` attribute's product ("3" or "4 4 1"); a count that is not whole numbers counts once."""
    try:
        numbers = [int(word) for word in (text or "1").split()]
    except ValueError:
        return 1
    return max(1, math.prod(max(0, n) for n in numbers)) if numbers else 1


def survey(path: str | Path) -> list[Path]:
    """The MJCF at ``path`` and every file it names that MuJoCo may read (its includes, surveyed in turn,
    and the assets they name, in each folder MuJoCo may look in), in the order named; ModelError when one
    of them is not what fsmtool lets MuJoCo read."""
    top = Path(path)
    found = _Survey(top)
    found.parse(top, 1)
    return list(found.files)
