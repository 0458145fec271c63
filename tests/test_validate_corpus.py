"""The corpus: valid machines pass, invalid ones give their golden diagnostics, YAML-suite cases fail."""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

from fsmtool.cli.main import main

ROOT = Path(__file__).resolve().parent.parent
CORPUS = Path(__file__).resolve().parent / "corpus"
VALID = sorted((CORPUS / "valid").glob("*.yaml"))
INVALID = sorted((CORPUS / "invalid").glob("*.yaml"))
SUITE = sorted((CORPUS / "yaml-test-suite").glob("*/*.yaml"))
# Set FSMTOOL_UPDATE_GOLDEN=1 to rewrite the .expected files (then review the diff).
UPDATE = os.environ.get("FSMTOOL_UPDATE_GOLDEN") == "1"


def _validate(path: Path, capsys, monkeypatch) -> tuple[int, str, str]:
    monkeypatch.chdir(ROOT)  # findings name files as given: relative to the repository root
    rc = main(["validate", "--no-feasibility", str(path.relative_to(ROOT))])
    out, err = capsys.readouterr()
    return rc, out, err


def test_corpus_is_there():
    assert len(VALID) >= 4 and len(INVALID) >= 15
    assert len(SUITE) == 402


@pytest.mark.parametrize("path", VALID, ids=lambda p: p.stem)
def test_valid_machine_passes(path, capsys, monkeypatch):
    rc, out, err = _validate(path, capsys, monkeypatch)
    assert (rc, err) == (0, ""), out
    assert out.startswith(f"{path.relative_to(ROOT)}: ok\n")


@pytest.mark.parametrize("path", INVALID, ids=lambda p: p.stem)
def test_invalid_machine_gives_golden_diagnostics(path, capsys, monkeypatch):
    rc, out, err = _validate(path, capsys, monkeypatch)
    golden = path.with_suffix(".expected")
    if UPDATE:
        golden.write_text(out, encoding="utf-8")
    assert rc == 1
    assert err == ""
    assert out == golden.read_text(encoding="utf-8")


@pytest.mark.parametrize("path", INVALID, ids=lambda p: p.stem)
def test_every_finding_is_located(path, capsys, monkeypatch):
    _, out, _ = _validate(path, capsys, monkeypatch)
    findings = out.splitlines()[:-1]
    assert findings
    rel = re.escape(str(path.relative_to(ROOT)))
    for line in findings:
        assert re.match(rel + r":\d+:\d+: error: .+ \[(yaml|schema|semantics)\.[a-z-]+\]$", line), line


def test_yaml_test_suite_is_refused_cleanly(capsys, monkeypatch):
    """Every case of the YAML test suite (valid YAML or not) is no machine: exit 1, located, no traceback."""
    monkeypatch.chdir(ROOT)
    failures = []
    for path in SUITE:
        rel = str(path.relative_to(ROOT))
        try:
            rc = main(["validate", "--no-feasibility", rel])
        except BaseException as exc:  # noqa: BLE001 - any escape is a failure of this test
            failures.append(f"{rel}: raised {exc!r}")
            continue
        out, err = capsys.readouterr()
        if rc != 1 or err or not re.search(re.escape(rel) + r":\d+:\d+: error: ", out):
            failures.append(f"{rel}: exit {rc}, stdout {out[:200]!r}, stderr {err[:200]!r}")
    assert not failures, "\n".join(failures[:20])
