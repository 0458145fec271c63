"""What a new user hit on the way (issue 11C): simulate warns about what validate refuses for feasibility,
values in the wrong unit are flagged with the likely one, and `fsmtool new` writes a machine that
validates wherever it is written."""

from __future__ import annotations

import re
from pathlib import Path

from fsmtool.cli.checked import check_file
from fsmtool.cli.main import main
from fsmtool.findings import Severity

ROOT = Path(__file__).resolve().parent.parent
STAND = ROOT / "machines" / "stand.yaml"
WALK = ROOT / "machines" / "walk.yaml"


def _edited(tmp_path: Path, source: Path, old: str, new: str, name: str = "m.yaml") -> Path:
    text = source.read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / name
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return path


def _line_of(path: Path, needle: str) -> int:
    return next(n for n, line in enumerate(path.read_text().splitlines(), 1) if needle in line)


# -- simulate warns about feasibility ---------------------------------------------------------------------

def test_simulate_warns_with_the_findings_validate_refuses_and_still_runs(tmp_path, capsys):
    leaning = _edited(tmp_path, STAND, "stance_ankle: 0.02", "stance_ankle: 0.6")
    assert main(["validate", str(leaning)]) == 1
    refused = [line for line in capsys.readouterr().out.splitlines() if ": error: " in line]
    assert refused and all("[feasibility." in line for line in refused)
    rc = main(["simulate", str(leaning), "--duration", "0.2", "--no-report", "--out", str(tmp_path / "out")])
    out, err = capsys.readouterr()
    assert rc == 0 and (tmp_path / "out" / "metrics.json").is_file()
    assert "fsmtool validate refuses this file" in err and "--no-feasibility" in err
    # the very findings of validate, located the same, as warnings
    assert [line.replace(": error: ", ": warning: ", 1) for line in refused] == err.splitlines()[1:]
    assert re.match(re.escape(str(leaning)) + r":\d+:\d+: warning: .*falls forward", err.splitlines()[1])
    assert "warning" not in out  # stdout keeps the summary (or --json) only


def test_no_feasibility_skips_the_check_and_a_feasible_machine_prints_no_warning(tmp_path, capsys):
    leaning = _edited(tmp_path, STAND, "stance_ankle: 0.02", "stance_ankle: 0.6")
    assert main(["simulate", str(leaning), "--duration", "0.2", "--no-report", "--no-feasibility",
                 "--out", str(tmp_path / "a")]) == 0
    assert capsys.readouterr().err == ""
    assert main(["simulate", str(STAND), "--duration", "0.2", "--no-report",
                 "--out", str(tmp_path / "b")]) == 0
    assert capsys.readouterr().err == ""


# -- values in the wrong unit -------------------------------------------------------------------------------

def _units_findings(path: Path):
    _, findings = check_file(path)
    return [f for f in findings if f.rule == "semantics.unit"]


def test_a_duration_in_milliseconds_is_a_located_warning_with_the_seconds(tmp_path):
    path = _edited(tmp_path, WALK, "duration: 0.3", "duration: 300")
    (finding,) = _units_findings(path)
    assert finding.severity is Severity.WARNING
    assert (finding.location.line, finding.location.json_path) == (_line_of(path, "duration: 300"),
                                                                   "/states/0/duration")
    assert "300 s" in finding.message and "milliseconds" in finding.message
    assert "duration: 0.3" in finding.message
    assert main(["validate", "--no-feasibility", str(path)]) == 0  # a warning, not an error


def test_radian_sized_targets_in_a_degrees_file_are_flagged_at_the_largest(tmp_path):
    path = _edited(tmp_path, WALK, "units: radians", "units: degrees")
    (finding,) = _units_findings(path)
    assert finding.severity is Severity.WARNING
    assert "looks like radians" in finding.message and "units: radians" in finding.message
    largest = max(((i, r, abs(v)) for i, s in enumerate(_walk_targets()) for r, v in s.items()),
                  key=lambda t: t[2])
    assert finding.location.json_path == f"/states/{largest[0]}/targets/{largest[1]}"
    assert finding.location.line is not None


def _walk_targets():
    from fsmtool.load import load_file

    return [s.targets for s in load_file(WALK).states]


def test_plausible_values_give_no_unit_warning(tmp_path):
    assert _units_findings(WALK) == [] and _units_findings(STAND) == []
    degrees = tmp_path / "deg.yaml"  # the walk converted to degrees, as an author would write it
    text = WALK.read_text(encoding="utf-8").replace("units: radians", "units: degrees")
    roles = "torso|swing_hip|swing_knee|swing_ankle|stance_knee|stance_ankle"
    targets = re.compile(rf"^(\s+)({roles}): (-?[0-9.]+)", re.MULTILINE)
    converted = targets.sub(lambda m: f"{m[1]}{m[2]}: {float(m[3]) * 57.29578:.2f}", text)
    assert converted != text
    degrees.write_text(converted, encoding="utf-8")
    _, findings = check_file(degrees)
    assert not [f for f in findings if f.severity is Severity.ERROR], findings
    assert _units_findings(degrees) == []
    # a held pose never uses its duration, and a stand's small angles are plausible in either unit
    stand = _edited(tmp_path, STAND, "units: radians", "units: degrees", "stand.yaml")
    assert _units_findings(stand) == []


# -- fsmtool new -------------------------------------------------------------------------------------------

def _schema_line(path: Path) -> str:
    first = path.read_text(encoding="utf-8").splitlines()[0]
    assert first.startswith("# yaml-language-server: $schema="), first
    return first.split("$schema=", 1)[1]


def test_new_writes_a_valid_machine_named_as_asked(tmp_path, monkeypatch, capsys):
    from fsmtool.load import load_file

    monkeypatch.chdir(tmp_path)
    assert main(["new", "my_walk"]) == 0
    written = tmp_path / "my_walk.yaml"
    assert "my_walk.yaml" in capsys.readouterr().out
    machine = load_file(written)
    assert machine.name == "my_walk"
    assert [s.targets for s in machine.states] == _walk_targets()  # the walk's key poses, unchanged
    assert main(["validate", "--no-feasibility", str(written)]) == 0


def test_new_outside_the_checkout_points_at_the_installed_schema(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["new", "s", "--from", "stand", "--out", "nowhere/s.yaml"]) == 2  # no such folder
    (tmp_path / "sub").mkdir()
    assert main(["new", "s", "--from", "stand", "--out", "sub"]) == 0  # a folder: NAME.yaml in it
    schema = Path(_schema_line(tmp_path / "sub" / "s.yaml"))
    assert schema.is_absolute() and schema.name == "machine.schema.json"
    assert schema.resolve() == (ROOT / "schemas" / "machine.schema.json").resolve()


def test_new_inside_the_checkout_has_a_relative_schema_path_that_resolves(tmp_path):
    import tempfile

    target = (ROOT / "schemas" / "machine.schema.json").resolve()
    with tempfile.TemporaryDirectory(dir=ROOT, prefix=".fsmtool-new-test-") as folder:
        for where in (Path(folder), Path(folder) / "deeper"):
            where.mkdir(exist_ok=True)
            out = where / "w.yaml"
            assert main(["new", "w", "--from", "run", "--out", str(out)]) == 0
            reference = _schema_line(out)
            assert not Path(reference).is_absolute() and reference.startswith("../")
            assert (out.parent / reference).resolve() == target
            assert main(["validate", "--no-feasibility", str(out)]) == 0


def test_new_refuses_to_overwrite_and_bad_names_and_unknown_templates(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    existing = tmp_path / "mine.yaml"
    existing.write_text("keep me\n")
    assert main(["new", "mine"]) == 2
    assert "exists" in capsys.readouterr().err and existing.read_text() == "keep me\n"
    for name in ("../up", "a b", ".hidden", "x" * 65, "a..b"):
        assert main(["new", name]) == 2, name
        assert "machine name" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == [existing]
    assert main(["new", "x", "--from", "sprint"]) == 2
    err = capsys.readouterr().err
    assert "no shipped machine 'sprint'" in err and "walk" in err and "walk_run" not in err  # no composite


def test_new_quotes_a_name_yaml_would_read_as_a_number(tmp_path, monkeypatch):
    from fsmtool.load import load_file

    monkeypatch.chdir(tmp_path)
    for name in ("true", "123", "1e3"):
        assert main(["new", name, "--from", "stand"]) == 0
        assert load_file(tmp_path / f"{name}.yaml").name == name


def test_the_readme_set_up_keeps_its_two_commands_and_ci_runs_the_test_one():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    main_job = "python -m pip install -e . && fsmtool simulate machines/walk_run.yaml --out runs/walk_run"
    tests = 'python -m pip install -e ".[test]" && python -m pytest -n 2'
    assert main_job in readme and tests in readme
    assert tests in ci.splitlines()
    set_up = readme.split("## Set-up", 1)[1].split("\n## ", 1)[0]
    assert "python3 -m venv .venv && . .venv/bin/activate" in set_up and "| the test suite" in set_up


def test_simulate_prints_the_unit_warnings_validate_prints(tmp_path, capsys):
    path = _edited(tmp_path, WALK, "duration: 0.3", "duration: 300")
    assert main(["validate", "--no-feasibility", str(path)]) == 0
    warned = [line for line in capsys.readouterr().out.splitlines() if ": warning: " in line]
    assert warned and all("[semantics.unit]" in line for line in warned)
    rc = main(["simulate", str(path), "--duration", "0.2", "--no-report", "--no-feasibility",
               "--out", str(tmp_path / "out")])
    out, err = capsys.readouterr()
    assert rc == 0 and err.splitlines() == warned  # the same lines, located the same, on stderr
    assert "warning" not in out


def test_new_replaces_the_templates_description_with_one_of_its_own(tmp_path):
    from fsmtool.load import load_file

    out = tmp_path / "mine.yaml"
    assert main(["new", "mine", "--from", "walk3d", "--out", str(out)]) == 0
    text, template = out.read_text(encoding="utf-8"), load_file(ROOT / "machines" / "walk3d.yaml")
    machine = load_file(out)
    assert machine.description.startswith("mine: started from fsmtool's walk3d by `fsmtool new`")
    assert template.description not in text and template.description[:40] not in text
    assert "on the 3D biped: the planar walk" not in text  # the template's opening comments are gone
    assert [s.targets for s in machine.states] == [s.targets for s in template.states]
    assert main(["validate", "--no-feasibility", str(out)]) == 0
