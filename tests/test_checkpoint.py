"""optimize's checkpoint of a quick run (issue 9, defects 1 and 11; issue 12): plain JSON of the search
checkpoint's schema, bounded, never code, every evaluation recorded; a resume is the same search or is
refused, naming each setting that differs; a checkpoint of the earlier format is refused in one line."""

from __future__ import annotations

import base64
import json
import os
import pickle
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from fsmtool.cli.main import main
from fsmtool.optimize.record import read_search_checkpoint as read_checkpoint
from fsmtool.optimize.resume import MAX_SEARCH_CHECKPOINT_BYTES
from fsmtool.spec import limits as L

ROOT = Path(__file__).resolve().parents[1]
STAND = str(ROOT / "machines" / "stand.yaml")
SEARCH = ["--method", "cma", "--population", "2", "--duration", "0.2"]


def optimize(out: Path, generations: int, *extra: str) -> int:
    return main(["optimize", STAND, *SEARCH, "--generations", str(generations), "--out", str(out), *extra])


@pytest.fixture(scope="module")
def searched(tmp_path_factory) -> Path:
    """A real search of one generation (CMA-ES, two candidates of 0.2 s)."""
    out = tmp_path_factory.mktemp("searched") / "o"
    assert optimize(out, 1) == 0
    return out


@pytest.fixture
def folder(searched, tmp_path) -> Path:
    copy = tmp_path / "o"
    shutil.copytree(searched, copy)
    return copy


def edit(folder: Path, change) -> bytes:
    """Apply ``change`` to the checkpoint's data (or write what it returns as text); the new bytes."""
    path = folder / "checkpoint.json"
    data = json.loads(path.read_text())
    text = change(data)
    path.write_text(text if isinstance(text, str) else json.dumps(data))
    return path.read_bytes()


@pytest.mark.physics
def test_a_checkpoint_is_plain_json_of_its_schema(searched):
    import jsonschema

    from fsmtool.load.schema import load_schema

    data = json.loads((searched / "checkpoint.json").read_text())
    jsonschema.Draft202012Validator(load_schema("search-checkpoint")).validate(data)
    assert read_checkpoint(searched / "checkpoint.json") == data
    # CMA-ES is resumable from plain numbers: the costs told (one list per generation) and the mean
    assert [len(c) for c in data["state"]["cma"]["costs"]] == [2]
    assert all(isinstance(v, float) for v in data["state"]["cma"]["mean"])
    # every evaluation (the baseline and two candidates) is a record: history.csv survives a resume
    assert [r["evaluation"] for r in data["records"]] == [1, 2, 3]
    assert data["flags"] == {"gain_range": 4.0, "min_speed": None, "scenario": None}
    assert data["files"] == [{"path": STAND, "sha256": data["files"][0]["sha256"]}]


def test_no_module_of_fsmtool_loads_pickles_or_code():
    pattern = re.compile(r"\bimport (pickle|marshal|shelve|dill)\b|\bpickle\.loads?\b|\beval\(|\bexec\(")
    offenders = [str(p) for p in (ROOT / "fsmtool").rglob("*.py") if pattern.search(p.read_text())]
    assert offenders == []


class _Payload:
    """Unpickling this writes a file: the proof that code ran."""

    def __init__(self, marker: str):
        self.marker = marker

    def __reduce__(self):
        return (Path.write_text, (Path(self.marker), "pwned"))


@pytest.mark.physics
def test_a_pickle_in_the_checkpoint_is_refused_and_never_run(folder, tmp_path, capsys):
    marker = tmp_path / "pwned"
    crafted = base64.b64encode(pickle.dumps(_Payload(str(marker)))).decode()
    edit(folder, lambda d: d["state"].__setitem__("cma", crafted))
    assert optimize(folder, 2, "--resume") == 1
    err = capsys.readouterr().err
    assert "'state.cma': expected a mapping" in err and "Traceback" not in err
    assert not marker.exists()


def _set(path: str, value):
    def change(data):
        *parents, last = path.split(".")
        node = data
        for key in parents:
            node = node[int(key)] if key.isdigit() else node[key]
        node[int(last) if last.isdigit() else last] = value
    return change


def _delete(path: str):
    def change(data):
        parent, last = path.rsplit(".", 1)
        del data[parent][last]
    return change


def _shift_mean(data):
    data["state"]["cma"]["mean"][0] += 1e-9


@pytest.mark.physics
@pytest.mark.parametrize(("change", "message"), [
    (lambda d: "[]", "the file: expected a mapping"),
    (lambda d: "", "is not JSON"),
    (lambda d: '{"kind": NaN}', "NaN is not a number a checkpoint holds"),
    (lambda d: "[" * 100_000, "is not JSON"),
    (_delete("state.sigma"), "missing required key 'sigma' in 'state'"),
    (_set("state.best_cost", "0.5"), "'state.best_cost': expected a number, got string '0.5'"),
    (_set("settings.duration", "0.2"), "'settings.duration': expected a number"),
    (_set("state.generation", -1), "'state.generation' must be >= 0; got -1"),
    (_set("state.generation", 5), "5 generations and 3 evaluations, but 1 in 'state.history'"),
    (_set("state.evaluations", 4), "1 generations and 4 evaluations, but 1 in 'state.history' and 3 in"),
    (_set("records.1.values", "x"), "'values' of records[1]: expected a list, got string 'x'"),
    (_set("flags.gain_range", 1e9), "'flags.gain_range' must be <= 100"),
    (_set("state.cma.costs", "garbage"), "'state.cma.costs': expected a list, got string 'garbage'"),
    (_set("state.cma.costs.0", [1.0]), "'cma.costs[0]' has 1 costs, the population is 2"),
    (_set("state.cma.costs.0", [1.0, "x"]), "expected a number, got string 'x'"),
    (_shift_mean, "'cma' does not replay to its saved mean and step size"),
    (_set("state.best_x", [0.0]), "'state.best_x' has 1 values"),
    (_set("state.extra", 1), "unknown key 'extra' in 'state'"),
    (_set("kind", "machine"), "must be search-checkpoint"),
    (_set("kind", "checkpoint"), "is of an earlier fsmtool (kind 'checkpoint')"),
])
def test_a_checkpoint_of_the_wrong_shape_is_one_clear_error(folder, capsys, change, message):
    written = edit(folder, change)
    result = (folder / "result.json").read_bytes()
    assert optimize(folder, 2, "--resume") in (1, 2)  # 2: the earlier format, a usage to change
    err = capsys.readouterr().err
    assert message in err, err
    assert "Traceback" not in err
    # refused before the folder is touched
    assert (folder / "checkpoint.json").read_bytes() == written
    assert (folder / "result.json").read_bytes() == result


def test_an_oversized_or_special_checkpoint_is_refused_unread(tmp_path):
    from fsmtool.errors import FsmtoolError, UsageError

    big = tmp_path / "big.json"
    with open(big, "wb") as handle:
        handle.truncate(MAX_SEARCH_CHECKPOINT_BYTES + 1)  # sparse: no disk used
    with pytest.raises(FsmtoolError, match="larger than"):
        read_checkpoint(big)
    os.mkfifo(tmp_path / "fifo.json")  # no writer: a read would block for ever
    with pytest.raises(FsmtoolError, match=r"is a named pipe \(FIFO\), not a file"):
        read_checkpoint(tmp_path / "fifo.json")
    os.symlink("loop.json", tmp_path / "loop.json")
    with pytest.raises(FsmtoolError, match="is a symlink loop"):
        read_checkpoint(tmp_path / "loop.json")
    with pytest.raises(UsageError, match="nothing to resume"):
        read_checkpoint(tmp_path / "absent.json")


def test_the_largest_search_fits_the_size_limit():
    """The largest checkpoint a search within the limits writes, as the CLI indents it, is read back:
    MAX_EVALUATIONS records of MAX_PARAMETERS values and every term, CMA-ES's told costs, the history of
    MAX_GENERATIONS and a held-out check of MAX_SCENARIOS runs every generation, every number of the
    longest float text."""
    from fsmtool.spec.search import TERMS

    cost = 1.2345678901234567e+100
    run = {"fell": False, "survived_s": cost, "duration_s": cost, "distance_m": cost, "mean_speed_mps": cost,
           "sum_abs_joint_velocity": cost, "naturalness": cost, "cost": cost}
    evaluation = {"cost": cost, "terms": dict.fromkeys(TERMS, cost),
                  "runs": {f"scenarios/held-out-{i:02d}.yaml": run for i in range(L.MAX_SCENARIOS)}}

    def size(generations: int, population: int) -> int:
        record = {"evaluation": L.MAX_EVALUATIONS, "generation": L.MAX_GENERATIONS, "cost": cost,
                  "terms": dict.fromkeys(TERMS, cost), "falls": L.MAX_SCENARIOS,
                  "values": [cost] * L.MAX_PARAMETERS}
        entry = {"generation": L.MAX_GENERATIONS, "evaluations": L.MAX_EVALUATIONS, "best_cost": cost,
                 "generation_best": cost, "generation_median": cost, "sigma": cost}
        check = {"generation": L.MAX_GENERATIONS, "evaluations": L.MAX_EVALUATIONS,
                 "x": [cost] * L.MAX_PARAMETERS, "evaluation": evaluation}
        state = {"cma": {"costs": [[cost] * population] * generations, "mean": [cost] * L.MAX_PARAMETERS},
                 "history": [entry] * generations, "best_x": [cost] * L.MAX_PARAMETERS}
        return len(json.dumps({"state": state, "records": [record] * (generations * population),
                               "heldout": [check] * generations}, indent=2))

    # the text grows by the same amount per generation: measure ten, extrapolate to the limit
    n = L.MAX_EVALUATIONS // L.MAX_GENERATIONS  # the population of the longest search
    largest = size(10, n) + (size(20, n) - size(10, n)) * (L.MAX_GENERATIONS - 10) // 10
    assert largest < 0.8 * MAX_SEARCH_CHECKPOINT_BYTES


def test_the_schema_bounds_the_settings_by_the_limits_module():
    from fsmtool.load.schema import load_schema

    schema = load_schema("search-checkpoint")["properties"]
    settings = schema["settings"]["properties"]
    assert settings["population"]["maximum"] == L.MAX_POPULATION
    assert settings["duration"]["maximum"] == L.MAX_DURATION
    assert settings["sigma"]["maximum"] == L.MAX_SIGMA
    assert settings["seed"]["maximum"] == L.MAX_SEED
    flags = schema["flags"]["properties"]
    assert flags["gain_range"]["maximum"] == L.MAX_GAIN_RANGE
    assert flags["min_speed"]["maximum"] == L.MAX_SPEED
    assert schema["state"]["properties"]["generation"]["maximum"] == L.MAX_GENERATIONS
    assert schema["state"]["properties"]["evaluations"]["maximum"] == L.MAX_EVALUATIONS + 1


SCENARIO = str(ROOT / "machines" / "scenarios" / "stand-pushes.yaml")


@pytest.mark.physics
@pytest.mark.parametrize(("extra", "phrases"), [
    (["--duration", "0.3"], ["--duration 0.2 (this run: 0.3)"]),
    (["--population", "3"], ["--population 2 (this run: 3)"]),
    (["--seed", "1"], ["--seed 0 (this run: 1)"]),
    (["--gain-range", "3"], ["--gain-range 4 (this run: 3)"]),
    (["--sigma", "0.2"], ["--sigma 0.3 (this run: 0.2)"]),
    (["--min-speed", "0.5"], ["--min-speed not given (this run: 0.5)"]),
    (["--method", "local"], ["--method cma (this run: local)"]),
    (["--scenario", SCENARIO], [f"--scenario not given (this run: {SCENARIO})"]),
    (["--seed", "7", "--sigma", "0.1"], ["--sigma 0.3 (this run: 0.1)", "--seed 0 (this run: 7)"]),
])
def test_a_resume_with_other_settings_is_refused_naming_each(folder, capsys, extra, phrases):
    before = (folder / "checkpoint.json").read_bytes()
    assert optimize(folder, 2, "--resume", *extra) == 2
    err = capsys.readouterr().err
    for phrase in phrases:
        assert phrase in err, err
    assert "only --generations may change" in err
    assert (folder / "checkpoint.json").read_bytes() == before


@pytest.mark.physics
def test_a_resume_of_a_changed_machine_is_refused(folder, tmp_path, capsys):
    changed = tmp_path / "stand.yaml"
    changed.write_text(_retuned(Path(STAND).read_text()))
    args = ["optimize", str(changed), *SEARCH, "--generations", "2", "--out", str(folder), "--resume"]
    assert main(args) == 2
    assert "machine file of 'stand' as it was then (it has changed since)" in capsys.readouterr().err


def _retuned(text: str) -> str:
    """The machine with its first kp one higher: another cost landscape, same name and gains."""
    match = re.search(r"kp: *([0-9.]+)", text)
    assert match, "stand.yaml has a kp"
    return text[:match.start(1)] + str(float(match.group(1)) + 1) + text[match.end(1):]


@pytest.mark.physics
def test_a_resumed_search_repeats_an_uninterrupted_one_byte_for_byte(folder, tmp_path):
    straight = tmp_path / "straight"
    assert optimize(straight, 2) == 0
    np.random.seed(12345)  # whatever else draws from numpy's global generator does not matter
    np.random.standard_normal(17)
    assert optimize(folder, 2, "--resume") == 0
    for name in ("checkpoint.json", "best.yaml", "result.json", "history.csv", "report.html"):
        assert (folder / name).read_bytes() == (straight / name).read_bytes(), name
    rows = (folder / "history.csv").read_text().splitlines()
    assert [row.split(",")[0] for row in rows[1:]] == ["1", "2", "3", "4", "5"]  # none lost, none twice


def _every(key: str, value):
    """Set every ``key`` of the checkpoint, however deep, to ``value``."""
    def change(data):
        stack = [data]
        while stack:
            node = stack.pop()
            if isinstance(node, dict):
                for k in node:
                    if k == key:
                        node[k] = value
                    else:
                        stack.append(node[k])
            elif isinstance(node, list):
                stack.extend(node)
    return change


def _folder_state(folder: Path) -> dict:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


@pytest.mark.physics
@pytest.mark.parametrize(("change", "message"), [
    (_set("records.0.terms", {}), "'records[0]' has the terms []"),
    (_every("cost", 1e308), "a cost is at most"),
    (_set("state.generation", 1.0), "'state.generation' must be an integer, got 1.0"),
    (_set("records.1.falls", 1.0), "'records[1].falls' must be an integer, got 1.0"),
    (_set("records.1.values", [1.0]), "'records[1]' has 1 values; the search has 8 parameters"),
    (_set("records.1.cost", 0.001), "its terms weighted add up to"),
    (_set("records.2.evaluation", 2), "'records[2]' is evaluation 2 of generation 1"),
    (_set("records.1.falls", 3), "has 3 falls in 1 training scenario"),
    (_set("state.best_cost", 1e-6), "the lowest cost of the records"),
    (_set("baseline.training.runs", {}), "holds runs of 0 scenario(s), not of the search's 1"),
    (_set("heldout", [{"generation": 1, "evaluations": 3, "x": [0.0] * 8,
                       "evaluation": {"cost": 0.0, "terms": {}, "runs": {}}}]), "has no held-out scenario"),
    (_set("state.cma.mean", [0.0] * 100), "'state.cma.mean' holds 100 entries; this search writes at most 8"),
    (_set("records", [{}] * 5000), "'records' holds 5000 entries; this search writes at most"),
    (_set("terms.0.extra", dict.fromkeys(map(str, range(100)), 1)), "holds 100 keys"),
])
def test_a_checkpoint_within_the_schema_that_no_run_wrote_is_refused_untouched(folder, capsys, change,
                                                                                  message):
    """Hand-edited checkpoints that pass the schema (issue 18, defect 5): refused before the finished
    folder is touched, result.json, report.html and the complete manifest kept."""
    edit(folder, change)
    before = _folder_state(folder)
    assert optimize(folder, 2, "--resume") == 1
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and len(err.splitlines()) == 1, err
    assert _folder_state(folder) == before


@pytest.mark.physics
@pytest.mark.parametrize("extra", [["--address", "127.0.0.1:1"], ["--backend", "ray"]])
def test_a_usage_error_leaves_a_finished_folder_untouched(folder, capsys, monkeypatch, extra):
    """--address without --backend ray, and --backend ray without Ray, are found before the folder is."""
    import sys

    monkeypatch.setitem(sys.modules, "ray", None)  # Ray absent: importing it fails
    before = _folder_state(folder)
    assert optimize(folder, 2, "--resume", *extra) == 2
    err = capsys.readouterr().err
    assert "--address names a Ray cluster" in err or "--backend ray needs Ray" in err, err
    assert _folder_state(folder) == before


@pytest.mark.physics
@pytest.mark.parametrize(("change", "message"), [
    (_set("state.cma.costs", [[1.0, 1.0]] * 1_500_000), "more than this search writes"),  # 3 million costs
    (_set("state.cma.mean", [0] * 1_000_000), "'state.cma.mean' holds 1000000 entries"),
])
def test_a_checkpoint_far_larger_than_the_search_is_refused_from_its_size(folder, capsys, change, message):
    """Issue 18, defect 10: bounded by what this search writes, before it is parsed or walked."""
    path = folder / "checkpoint.json"
    data = json.loads(path.read_text())
    change(data)
    path.write_text(json.dumps(data, separators=(",", ":")))
    assert optimize(folder, 2, "--resume") == 1
    assert message in capsys.readouterr().err


def test_the_size_limit_holds_the_largest_checkpoint_of_a_search():
    """resume.size_limit is no smaller than the largest checkpoint the search writes (every number of the
    longest text, every generation, held-out checks), and far below the limit for any search."""
    from types import SimpleNamespace

    from fsmtool.optimize.resume import size_limit
    from fsmtool.spec.search import TERMS

    cost = -1.2345678901234567e-100
    for population, dim, heldout in ((2, 8, []), (16, 30, ["h.yaml", "h2.yaml"])):
        search = SimpleNamespace(population=population, name="s")
        keys, files = [f"gains.k{i}.kp" for i in range(dim)], [{"path": "m.yaml", "sha256": "0" * 64}]
        generations = min(L.MAX_GENERATIONS, L.MAX_EVALUATIONS // population)
        run = {"fell": False, "survived_s": cost, "duration_s": cost, "distance_m": cost,
               "mean_speed_mps": cost, "sum_abs_joint_velocity": cost, "cost": cost}
        evaluation = {"cost": cost, "terms": dict.fromkeys(TERMS, cost), "runs": {"flat": run}}
        held = {"cost": cost, "terms": dict.fromkeys(TERMS, cost), "runs": dict.fromkeys(heldout, run)}
        record = {"evaluation": 10001, "generation": 1000, "cost": cost, "terms": dict.fromkeys(TERMS, cost),
                  "falls": 1, "values": [cost] * dim}
        data = {"kind": "search-checkpoint", "version": 1, "search": "s", "files": files,
                "settings": {"method": "cma", "generations": 1000, "population": population, "duration": cost,
                             "sigma": cost, "seed": 4294967295, "holdout_every": 1000},
                "flags": {"gain_range": cost, "min_speed": cost,
                          "scenario": {"path": "/" * 200, "sha256": "0"}},
                "keys": keys,
                "terms": [{"name": "distance", "weight": cost, "target": cost, "allowance": cost}],
                "baseline": {"training": evaluation, "heldout": held if heldout else None},
                "state": {"generation": 1000, "evaluations": 10001, "best_x": [cost] * dim, "best_cost": cost,
                          "best_score": evaluation, "sigma": cost,
                          "rng": {"bit_generator": "PCG64", "state": {"state": 2**128 - 1, "inc": 2**128 - 1},
                                  "has_uint32": 1, "uinteger": 2**32 - 1},
                          "cma": {"costs": [[cost] * population] * generations, "mean": [cost] * dim},
                          "history": [{"generation": 1000, "evaluations": 10001, "best_cost": cost,
                                       "generation_best": cost, "generation_median": cost, "sigma": cost}]
                          * generations},
                "records": [record] * (1 + generations * population),
                "heldout": [{"generation": 1000, "evaluations": 10001, "x": [cost] * dim, "evaluation": held}]
                * (generations if heldout else 0)}
        written = len(json.dumps(data, indent=2))
        limit = size_limit(search, keys, files, ["flat"], heldout)
        assert written <= limit < MAX_SEARCH_CHECKPOINT_BYTES


def test_the_files_an_mjcf_names_are_found_as_mujoco_resolves_them(tmp_path):
    """Issue 18, defect 7: a bound MJCF's includes (nested), meshes and textures (through the compiler's
    meshdir/texturedir) are files the search read, hashed into the checkpoint; a name that is no file
    and an XML entity are left to the model's own checks."""
    from fsmtool.optimize.inputs import mjcf_files

    (tmp_path / "meshes").mkdir()
    (tmp_path / "tex").mkdir()
    (tmp_path / "meshes" / "foot.stl").write_bytes(b"solid")
    (tmp_path / "tex" / "skin.png").write_bytes(b"png")
    (tmp_path / "legs.xml").write_text('<mujoco><include file="feet.xml"/></mujoco>')
    (tmp_path / "feet.xml").write_text('<mujoco><asset><mesh file="foot.stl"/>'
                                       '<texture name="t" file="skin.png"/><mesh file="gone.stl"/>'
                                       '</asset></mujoco>')
    top = tmp_path / "top.xml"
    top.write_text('<mujoco><compiler meshdir="meshes" texturedir="tex"/><include file="legs.xml"/></mujoco>')
    assert mjcf_files(top) == [top, tmp_path / "legs.xml", tmp_path / "feet.xml",
                               tmp_path / "meshes" / "foot.stl", tmp_path / "tex" / "skin.png"]
    bomb = tmp_path / "bomb.xml"
    bomb.write_text('<!DOCTYPE m [<!ENTITY a "aaaa">]><mujoco><include file="legs.xml"/></mujoco>')
    assert mjcf_files(bomb) == [bomb]


def test_the_files_hashed_are_the_files_the_survey_examines(tmp_path):
    """One answer to 'which files does this MJCF name' (fsmtool/body/mjcf.py): an include beside the file
    that includes it and a height field through meshdir, both places MuJoCo reads from, are hashed as
    they are surveyed; a FIFO the survey refuses leaves the refusal to the model's own checks."""
    import os

    from fsmtool.body.mjcf import survey
    from fsmtool.errors import ModelError
    from fsmtool.optimize.inputs import mjcf_files

    (tmp_path / "sub").mkdir()
    (tmp_path / "assets").mkdir()
    (tmp_path / "assets" / "ground.png").write_bytes(b"png")
    (tmp_path / "sub" / "legs.xml").write_text('<mujoco><include file="feet.xml"/></mujoco>')
    (tmp_path / "sub" / "feet.xml").write_text('<mujoco><asset><hfield name="h" file="ground.png"/></asset>'
                                               '</mujoco>')
    top = tmp_path / "top.xml"
    top.write_text('<mujoco><compiler meshdir="assets"/><include file="sub/legs.xml"/></mujoco>')
    files = [top, tmp_path / "sub" / "legs.xml", tmp_path / "sub" / "feet.xml",
             tmp_path / "assets" / "ground.png"]
    assert survey(top) == files
    assert mjcf_files(top) == files
    os.mkfifo(tmp_path / "assets" / "pipe.png")
    (tmp_path / "sub" / "feet.xml").write_text('<mujoco><asset><texture name="t" file="pipe.png"/></asset>'
                                               '</mujoco>')
    with pytest.raises(ModelError, match="named pipe"):
        survey(top)
    assert mjcf_files(top) == [top]


@pytest.mark.physics
def test_a_search_file_of_a_bound_model_is_refused_after_its_mjcf_changed(tmp_path, capsys):
    """The search file's own resume (not only a quick run's) compares the model's files."""
    model = tmp_path / "biped.xml"
    model.write_text((ROOT / "fsmtool" / "models" / "biped2d.xml").read_text())
    bound = (ROOT / "tests" / "corpus" / "valid" / "bound_by_path.yaml").read_text()
    (tmp_path / "m.yaml").write_text(bound.replace("../../../fsmtool/models/biped2d.xml", "biped.xml"))
    search = tmp_path / "s.yaml"
    search.write_text("version: 1\nkind: search\nname: s\nmachine: m.yaml\ngenerations: 1\npopulation: 2\n"
                      "duration: 0.2\nparameters:\n  - {path: gains.knee.kp, range: 2}\n")
    out = tmp_path / "o"
    assert main(["optimize", str(search), "--out", str(out)]) == 0
    files = json.loads((out / "checkpoint.json").read_text())["files"]
    assert [Path(f["path"]).name for f in files] == ["s.yaml", "m.yaml", "biped.xml"]
    model.write_text(model.read_text().replace('mass="70"', 'mass="140"'))
    capsys.readouterr()
    assert main(["optimize", str(search), "--out", str(out), "--generations", "2", "--resume"]) == 2
    assert "biped.xml' as it was then (it has changed since)" in capsys.readouterr().err
