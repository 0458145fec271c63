"""``fsmtool validate FILE...``: every finding of machine (and later composite, scenario) files."""

from __future__ import annotations

import argparse
import os
import sys

from fsmtool.check.finding import Finding, Location, Severity, error
from fsmtool.errors import UsageError


def _check_machine(data, source, args) -> list[Finding]:
    from fsmtool.load.machine import check_machine_data

    machine, findings = check_machine_data(data, source)
    if machine is not None and args.feasibility and not any(f.severity is Severity.ERROR for f in findings):
        # Imported here: the feasibility check builds a casadi model, far too slow for a plain validate.
        from fsmtool.check.feasibility import check_machine_feasibility

        findings = findings + list(check_machine_feasibility(machine))
    return findings


# A file's top-level `kind` (absent: machine) selects its checker: (data, SourceMap, args) -> findings.
CHECKERS = {
    "machine": _check_machine,
}


def add_parser(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("files", nargs="+", metavar="FILE", help="machine files (YAML) to check")
    parser.add_argument("--format", choices=("text", "json"), default="text",
                        help="text: one FILE:LINE:COL line per finding (default); json: for tools")
    parser.add_argument("--no-feasibility", dest="feasibility", action="store_false",
                        help="skip the feasibility check of the key poses (fast: no casadi)")


def check_file(path: str, args) -> list[Finding]:
    """Every finding of one file, whatever its kind."""
    from fsmtool.load.schema import sort_findings, suggest
    from fsmtool.load.yamlsafe import read_yaml

    data, source, findings = read_yaml(path)
    if data is None and findings:
        return findings
    kind = data.get("kind", "machine") if isinstance(data, dict) else "machine"
    checker = CHECKERS.get(kind) if isinstance(kind, str) else None
    if checker is None:
        pos = source.value_position("/kind")
        known = ", ".join(CHECKERS)
        hint = suggest(kind, CHECKERS) if isinstance(kind, str) else ""
        return findings + [error(f"unknown kind {kind!r}; known kinds: {known}{hint}", "schema.enum",
                                 Location(path, pos.line, pos.column, "/kind"))]
    return sort_findings(findings + checker(data, source, args))


def run(args) -> int:
    from fsmtool.report.findings import render_json, render_text

    for path in args.files:
        if not os.path.exists(path):
            raise UsageError(f"no such file: {path}")
        if os.path.isdir(path):
            raise UsageError(f"{path} is a directory, not a file")
    results = [(path, check_file(path, args)) for path in args.files]
    render = render_json if args.format == "json" else render_text
    sys.stdout.write(render(results))
    failed = any(f.severity is Severity.ERROR for _, findings in results for f in findings)
    return 1 if failed else 0
