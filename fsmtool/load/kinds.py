"""Files of every kind: the top-level `kind` (absent: machine) selects the loader that builds the spec.

Loading is not checking: a loaded file's semantics, schedule and the files it names are checked by
fsmtool/cli/checked.py, which chains fsmtool.check after these.
"""

from __future__ import annotations

from fsmtool.findings import Location, error, quote
from fsmtool.load.loaded import Loaded, usable
from fsmtool.load.named import NAMED_KINDS, kind_of
from fsmtool.load.schema import suggest
from fsmtool.load.search import load_search_data
from fsmtool.load.yamlsafe import read_yaml

# kind -> loader(data, SourceMap) -> Loaded: the kinds a file may name, and search files.
KINDS = {**NAMED_KINDS, "search": load_search_data}


def load_data(data, source) -> Loaded:
    """Parsed data loaded by its kind: its spec and the loader's findings."""
    kind = kind_of(data)
    loader = KINDS.get(kind) if isinstance(kind, str) else None
    if loader is None:
        pos = source.value_position("/kind")
        hint = suggest(kind, KINDS) if isinstance(kind, str) else ""
        location = Location(source.path or "<data>", pos.line if pos else None, pos.column if pos else None,
                            "/kind")
        return Loaded(None, (error(f"unknown kind {quote(kind)}; known kinds: {', '.join(KINDS)}{hint}",
                                   "schema.enum", location),))
    return loader(data, source)


def load_path(path) -> Loaded:
    """Any file (Machine, Composite ...) loaded: YAML, then its kind's loader."""
    data, source, findings = read_yaml(path)
    if data is None and findings:
        return Loaded(None, tuple(findings))
    return load_data(data, source).after(findings)


def load_file(path):
    """The spec of any file (by its kind) as loaded, not checked; MachineError carrying every error
    finding of loading it."""
    loaded = load_path(path)
    return usable(loaded.spec, loaded.findings)
