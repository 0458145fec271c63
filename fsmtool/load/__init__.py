"""Reading files into specs: safe YAML with source positions, JSON-Schema checks, every problem a Finding.

Loading is not checking: fsmtool.check reads the specs loaded here, and fsmtool/cli/checked.py chains
the two. The names below load on first use, so that a module needing one of them (a schema, say) imports
only the module that holds it.
"""

from __future__ import annotations

_LAZY = {
    "KINDS": "fsmtool.load.kinds", "load_data": "fsmtool.load.kinds", "load_path": "fsmtool.load.kinds",
    "load_file": "fsmtool.load.kinds", "Loaded": "fsmtool.load.loaded",
    "load_machine_data": "fsmtool.load.machine", "dump_machine": "fsmtool.load.machine",
    "load_machine": "fsmtool.load.machine", "load_schema": "fsmtool.load.schema",
    "validate_against_schema": "fsmtool.load.schema", "parse_yaml": "fsmtool.load.yamlsafe",
    "read_yaml": "fsmtool.load.yamlsafe",
}


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'fsmtool.load' has no attribute {name!r}")


__all__ = sorted(_LAZY)
