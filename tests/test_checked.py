"""Load, then check (fsmtool/cli/checked.py): the loader reports only its own findings, and every verb that
runs a spec refuses one whose checks fail, with the findings fsmtool validate prints."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from fsmtool.cli.checked import check_file, checked_spec
from fsmtool.cli.main import main
from fsmtool.errors import MachineError
from fsmtool.load import load_path
from fsmtool.spec import Composite

ROOT = Path(__file__).resolve().parent.parent
STAND = (ROOT / "machines" / "stand.yaml").read_text(encoding="utf-8")
UNKNOWN_NEXT = "semantics.unknown-successor"


def _files(tmp_path: Path) -> dict[str, Path]:
    """A machine whose only fault is semantic (its state's successor names no state), and files naming it."""
    bad = STAND.replace("name: stand\n", "name: bad\n", 1).replace("    exit: never ",
                                                                     "    next: nowhere\n    exit: never ", 1)
    assert bad != STAND and "next: nowhere" in bad
    files = {"stand.yaml": STAND, "bad.yaml": bad,
             "composite.yaml": "version: 1\nkind: composite\nname: c\nschedule:\n"
                               "  - {machine: stand.yaml, until: 1}\n  - {machine: bad.yaml}\n",
             "search.yaml": "version: 1\nkind: search\nname: s\nmachine: bad.yaml\nparameters:\n"
                            "  - {path: gains.torso.kp, range: 2}\nobjective: {fall: 1}\n"}
    for name, text in files.items():
        (tmp_path / name).write_text(text, encoding="utf-8")
    return {Path(name).stem: tmp_path / name for name in files}


def test_the_loader_builds_what_the_checks_refuse(tmp_path):
    paths = _files(tmp_path)
    loaded = load_path(paths["bad"])
    assert loaded.spec is not None and loaded.findings == ()
    composite = load_path(paths["composite"])
    assert isinstance(composite.spec, Composite) and composite.findings == ()
    assert [part.loaded.spec.name for part in composite.parts] == ["stand", "bad"]
    spec, findings = check_file(paths["bad"])
    assert spec is not None and [f.rule for f in findings] == [UNKNOWN_NEXT]


@pytest.mark.parametrize("name, at_reference", [("composite", "composite.invalid-machine"),
                                                ("search", "search.invalid-file")])
def test_a_file_naming_a_machine_that_fails_its_checks_is_refused_at_the_reference(tmp_path, name,
                                                                                   at_reference):
    path = _files(tmp_path)[name]
    spec, findings = check_file(path)
    assert spec is None
    assert sorted(f.rule for f in findings) == sorted([at_reference, UNKNOWN_NEXT])
    [reference] = [f for f in findings if f.rule == at_reference]
    assert reference.location.file == str(path) and "'bad.yaml' is invalid" in reference.message
    with pytest.raises(MachineError):
        checked_spec(path)


def test_a_search_says_nothing_of_its_paths_on_a_machine_that_fails_its_checks(tmp_path):
    """A parameter path is resolved on the machine by the loader; on an invalid machine it is noise, as
    before loading and checking were two steps."""
    text = _files(tmp_path)["search"].read_text(encoding="utf-8").replace("gains.torso.kp", "gains.elbow.kp")
    expected = {"stand": ["search.unknown-path"], "bad": ["search.invalid-file", UNKNOWN_NEXT]}
    for machine, rules in expected.items():
        path = tmp_path / f"on-{machine}.yaml"
        path.write_text(text.replace("machine: bad.yaml", f"machine: {machine}.yaml"), encoding="utf-8")
        assert "search.unknown-path" in {f.rule for f in load_path(path).findings}
        assert sorted(f.rule for f in check_file(path)[1]) == sorted(rules)


@pytest.mark.parametrize("argv", [["simulate", "--no-feasibility", "--no-report", "{bad}"],
                                  ["simulate", "--no-feasibility", "--no-report", "{composite}"],
                                  ["optimize", "{search}"]])
def test_the_verbs_refuse_what_validate_refuses(tmp_path, monkeypatch, capsys, argv):
    paths = _files(tmp_path)
    monkeypatch.chdir(tmp_path)  # any output folder would go here; none may be made
    rc = main([a.format(**{k: str(p) for k, p in paths.items()}) for a in argv])
    err = capsys.readouterr().err
    assert rc == 1 and UNKNOWN_NEXT in err and "the file is invalid" in err
    assert not (tmp_path / "runs").exists()
    assert main(["validate", "--no-feasibility", str(paths["bad"])]) == 1
    assert UNKNOWN_NEXT in capsys.readouterr().out


def test_loading_a_bound_model_reads_no_mjcf_and_runs_no_check():
    """The review's first finding: loading a machine bound to a model compiled its MJCF through the checks."""
    code = ("import sys\nfrom fsmtool.load import load_file\n"
            f"machine = load_file({str(ROOT / 'machines' / 'dm_walker' / 'walk.yaml')!r})\n"
            "assert machine.model.mjcf is not None\n"
            "heavy = ('mujoco', 'fsmtool.body', 'fsmtool.check')\n"
            "print(sorted(m for m in sys.modules if m.startswith(heavy)))\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert (proc.returncode, proc.stdout.strip()) == (0, "[]"), proc.stderr
