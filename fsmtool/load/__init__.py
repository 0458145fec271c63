"""Reading files into specs: safe YAML with source positions, JSON-Schema checks, every problem a Finding.

The names below load on first use, so that a module needing one helper (a bounded read) does not import
the YAML and JSON-Schema code with it.
"""

from __future__ import annotations

_LAZY = {
    "KINDS": "fsmtool.load.kinds", "check_data": "fsmtool.load.kinds", "check_file": "fsmtool.load.kinds",
    "load_file": "fsmtool.load.kinds", "check_machine_data": "fsmtool.load.machine",
    "check_machine_file": "fsmtool.load.machine", "dump_machine": "fsmtool.load.machine",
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
