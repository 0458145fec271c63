"""Renderers of findings: one `FILE:LINE:COL: severity: message [rule]` line each, or JSON for tools."""

from __future__ import annotations

import json
from collections.abc import Iterable

from fsmtool.findings import Finding, Severity

JSON_FORMAT_VERSION = 1


def count(findings: Iterable[Finding]) -> tuple[int, int]:
    """(errors, warnings)."""
    findings = list(findings)
    errors = sum(f.severity is Severity.ERROR for f in findings)
    return errors, len(findings) - errors


def _plural(n: int, word: str) -> str:
    return f"{n} {word}" + ("" if n == 1 else "s")


def render_text(results: list[tuple[str, list[Finding]]]) -> str:
    """Text report of (file, findings) pairs: the findings, "FILE: ok" for a clean file, a summary line."""
    lines: list[str] = []
    total_errors = total_warnings = 0
    for file, findings in results:
        errors, warnings = count(findings)
        total_errors, total_warnings = total_errors + errors, total_warnings + warnings
        lines += [f.render() for f in findings]
        if not findings:
            lines.append(f"{file}: ok")
    lines.append(f"{_plural(len(results), 'file')} checked: {_plural(total_errors, 'error')}, "
                 f"{_plural(total_warnings, 'warning')}")
    return "\n".join(lines) + "\n"


def render_json(results: list[tuple[str, list[Finding]]]) -> str:
    """JSON report: format_version, valid, errors, warnings, files: [{file, valid, findings: [...]}]."""
    files = []
    for file, findings in results:
        errors, _ = count(findings)
        files.append({"file": file, "valid": errors == 0, "findings": [f.to_dict() for f in findings]})
    errors, warnings = count(f for _, fs in results for f in fs)
    document = {"format_version": JSON_FORMAT_VERSION, "valid": errors == 0, "errors": errors,
                "warnings": warnings, "files": files}
    return json.dumps(document, indent=2) + "\n"
