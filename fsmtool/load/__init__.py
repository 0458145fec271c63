"""Reading files into specs: safe YAML with source positions, JSON-Schema checks, every problem a Finding."""

from fsmtool.load.kinds import KINDS, check_data, check_file, load_file
from fsmtool.load.machine import check_machine_data, check_machine_file, dump_machine, load_machine
from fsmtool.load.schema import load_schema, validate_against_schema
from fsmtool.load.yamlsafe import parse_yaml, read_yaml

__all__ = [
    "KINDS",
    "check_data",
    "check_file",
    "load_file",
    "check_machine_data",
    "check_machine_file",
    "dump_machine",
    "load_machine",
    "load_schema",
    "parse_yaml",
    "read_yaml",
    "validate_against_schema",
]
