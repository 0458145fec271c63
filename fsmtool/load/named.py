"""The kinds of file another file may name (a search's machine or composite and scenarios), and how each
is loaded; the top-level `kind` (absent: machine) says which a file is.

Below fsmtool/load/kinds.py, which adds the search files themselves, so that a search file's loader
(search.py) reads the files it names without importing the module that dispatches to it.
"""

from __future__ import annotations

from fsmtool.load.composite import load_composite_data
from fsmtool.load.machine import load_machine_data
from fsmtool.load.scenario import load_scenario_data

# kind -> loader(data, SourceMap) -> Loaded
NAMED_KINDS = {
    "machine": load_machine_data,
    "composite": load_composite_data,
    "scenario": load_scenario_data,
}
DEFAULT_KIND = "machine"


def kind_of(data) -> object:
    """The `kind` a parsed file declares (DEFAULT_KIND when it says nothing)."""
    return data.get("kind", DEFAULT_KIND) if isinstance(data, dict) else DEFAULT_KIND
