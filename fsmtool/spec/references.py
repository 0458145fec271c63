"""The shipped human gait references' names (families and keys), read from the data files themselves.

The data (fsmtool/analysis/data/, rebuilt by tools/build_reference.py) are the one home of which
references exist: this module reads them with the standard library only, so that the checks
(fsmtool/check/reference.py: a machine's ``analysis: {reference: ...}``) and the gait analysis
(fsmtool/analysis/reference.py, which builds the curves from the same documents) read one list, low
enough for both, without the checks importing the gait analysis above them.
"""

from __future__ import annotations

import json
from functools import lru_cache
from importlib import resources

FILES = ("pinzone2014.json", "schwartz2008.json")  # one family each
FOLDER = ("analysis", "data")  # where they lie inside the fsmtool package


@lru_cache(maxsize=1)
def documents() -> tuple[dict, ...]:
    """Every shipped reference file, parsed once (read, never changed, by the gait analysis too)."""
    folder = resources.files("fsmtool").joinpath(*FOLDER)
    return tuple(json.loads(folder.joinpath(name).read_text(encoding="utf-8")) for name in FILES)


def families() -> tuple[str, ...]:
    """The reference families (a family of one reference has the reference's key as its name)."""
    return tuple(doc["family"] for doc in documents())


def reference_keys() -> tuple[str, ...]:
    """Every reference's key, family by family, bands from slow to fast."""
    return tuple(item["key"] for doc in documents() for item in doc["references"])


def choices() -> tuple[str, ...]:
    """What a machine's ``analysis: {reference: ...}`` or ``--reference`` may name: a family or a key."""
    return tuple(dict.fromkeys(families() + reference_keys()))
