"""``fsmtool validate FILE...``: every finding of machine (and composite, scenario) files, text or JSON."""

from __future__ import annotations

import argparse
import sys

from fsmtool.findings import Finding, Severity


def add_parser(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("files", nargs="+", metavar="FILE", help="machine files (YAML) to check")
    parser.add_argument("--format", choices=("text", "json"), default="text",
                        help="text: one FILE:LINE:COL line per finding (default); json: for tools")
    parser.add_argument("--no-feasibility", dest="feasibility", action="store_false",
                        help="skip the feasibility check of the key poses (fast: no casadi)")


def _machine_feasibility(machine) -> list[Finding]:
    # Imported here: the feasibility check builds a casadi model, far too slow for a plain validate.
    from fsmtool.check.feasibility import check_machine_feasibility

    return list(check_machine_feasibility(machine))


def _composite_feasibility(composite) -> list[Finding]:
    from fsmtool.check.feasibility import check_composite_feasibility

    return list(check_composite_feasibility(composite))


# Spec type name -> feasibility checker, run once a file has no error finding.
FEASIBILITY = {
    "Machine": _machine_feasibility,
    "Composite": _composite_feasibility,
}


def check_file(path: str, feasibility: bool = True) -> list[Finding]:
    """Every finding of one file, whatever its kind (see fsmtool.load.kinds.KINDS)."""
    from fsmtool.cli.checked import check_file as check_any

    spec, findings = check_any(path)
    checker = FEASIBILITY.get(type(spec).__name__)
    if feasibility and checker and not any(f.severity is Severity.ERROR for f in findings):
        findings = findings + checker(spec)
    return findings


def run(args) -> int:
    from fsmtool.cli.inputs import check_input
    from fsmtool.report.findings import render_json, render_text

    for path in args.files:
        check_input(path)
    results = [(path, check_file(path, args.feasibility)) for path in args.files]
    render = render_json if args.format == "json" else render_text
    sys.stdout.write(render(results))
    failed = any(f.severity is Severity.ERROR for _, findings in results for f in findings)
    return 1 if failed else 0
