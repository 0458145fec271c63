"""Seeded mutation fuzz of every shipped machine, composite and scenario: no traceback, no hang, every
finding located, and a validated mutant simulates without a crash (FSMTOOL_FUZZ=2000 for a long run); and
of a run folder as compare reads it (one clean refusal line or a clean comparison)."""

from __future__ import annotations

import json
import math
import os
import random
import re
import shutil
import signal
import time
from contextlib import contextmanager
from pathlib import Path

import pytest
import yaml

from fsmtool.cli.checked import check_file
from fsmtool.errors import FsmtoolError
from fsmtool.findings import Severity
from fsmtool.load import parse_yaml
from fsmtool.spec import limits as L

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = sorted(p for p in (ROOT / "machines").rglob("*.yaml"))
MUTANTS = int(os.environ.get("FSMTOOL_FUZZ", "300"))  # mutants validated
SIMULATIONS = 100 if "FSMTOOL_FUZZ" in os.environ else 4  # validated mutants simulated at most
FEASIBILITY = 20 if "FSMTOOL_FUZZ" in os.environ else 2  # of those machines, feasibility-checked at most
SEED = 20261216
# [s] hang detection: a mutant still validating after this fails. The answer bound (5 s on 2 quiet
# cores) is a speed figure, measured by benchmarks/bench_hostile.py, not asserted here: on a loaded shared
# machine a legitimate 2 s validation (a model replicating 1000 geoms) has taken over 5 s of wall time.
CHECK_SECONDS = 30
SIM_DURATION = 2.0  # [s] simulated time of each simulated mutant
SIM_SECONDS = 60  # wall-clock limit of one such simulation

EXTREME_NUMBERS = (0, -1, 1e308, -1e308, 1e-300, -1e-300, math.inf, -math.inf, math.nan, 10**30, 2**63,
                   -(10**18), 0.5, 3600.0001, 10001)
# Numbers at the bounds themselves (fsmtool/spec/limits.py): valid, so they reach the checks and the run.
BOUNDARY_NUMBERS = (L.MIN_TIME, L.MAX_DURATION, L.MAX_KP, L.MAX_KD, L.MAX_PUSH_FORCE, -L.MAX_PUSH_FORCE,
                    L.MAX_ANGLE, -L.MAX_ANGLE, L.MAX_BALANCE, L.MIN_GAIN_SCALE, L.MAX_GAIN_SCALE, 0.0, 1e-300,
                    L.MIN_FRICTION, L.MAX_START_NOISE, L.MAX_BALL_MASS, L.MAX_BALL_SPEED)
HOSTILE_STRINGS = ("", "a\nb", "x\x00y", "\u202eevil", "ünïcødé ✓", "a" * 500, "../../escaped",
                   "/tmp/x/victim", "machine.yaml:1:1: error: forged", "\r\n\x1b[2K", "..", " ")
HOSTILE_PATHS = ("../../../../../../../../../../etc/passwd", "/dev/zero", ".", "missing.yaml",
                 "machine.yaml/", "composite.yaml", "/proc/self/status", "x" * 300)
TEXT_INSERTS = ("\n", "\x00", "\t", ": ", "&a ", "*a", "*b ", "!!python/object:os.system ", "{", "[", '"',
                "'", "- ", "<<: *a\n", "? ", "%YAML 1.1\n", "---\n", "\u2028", "\ufeff", "0x" + "f" * 200,
                "9" * 120, "1e999", ".nan", "~", "!!binary ", "!include x ")


class Hang(Exception):
    """A mutant ran past its time limit."""


def _alarm(signum, frame):
    raise Hang


@contextmanager
def _time_limit(seconds: float = CHECK_SECONDS):
    """Raise Hang in the block once ``seconds`` of wall-clock time have passed."""
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _clock() -> tuple[float, float]:
    """(wall, CPU) time now: a fuzz's start, for _finish."""
    return time.perf_counter(), time.process_time()


def _finish(label: str, failures: list[str], figures: dict, start: tuple[float, float]) -> dict:
    """``figures`` with the wall and CPU seconds since ``start``, printed; fails naming the first 30."""
    figures["seconds"] = round(time.perf_counter() - start[0], 1)
    figures["cpu_seconds"] = round(time.process_time() - start[1], 1)
    print(f"{label}: {figures}")
    assert not failures, "\n".join(failures[:30]) + f"\n({len(failures)} failures; {figures})"
    return figures


def _kind(data) -> str:
    return data.get("kind", "machine") if isinstance(data, dict) else "machine"


def _bases() -> list[tuple[Path, str, object]]:
    out = []
    for path in SHIPPED:
        text = path.read_text(encoding="utf-8")
        data, _, _ = parse_yaml(text, str(path))
        out.append((path, text, data))
    return out


# -- data-level mutations ------------------------------------------------------------------------------
def _slots(node, path=()):
    """(path, value) of every node of parsed data."""
    yield path, node
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _slots(v, (*path, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _slots(v, (*path, i))


def _replace(data, path, value):
    if not path:
        return value
    node = data
    for step in path[:-1]:
        node = node[step]
    node[path[-1]] = value
    return data


def _mutate_value(rng: random.Random, value, key):
    if key == "machine" and isinstance(value, str) and rng.random() < 0.6:
        return rng.choice(HOSTILE_PATHS)
    if isinstance(value, bool):
        return rng.choice([not value, "yes", 1, None])
    if isinstance(value, (int, float)):
        if rng.random() < 0.5:
            return rng.choice(BOUNDARY_NUMBERS)
        return rng.choice(EXTREME_NUMBERS + (str(value), [value], {"v": value}, None, True))
    if isinstance(value, str):
        return rng.choice(HOSTILE_STRINGS + (value * 2, value.upper(), value[:-1], 1, None, [value]))
    if isinstance(value, list):
        choice = rng.randrange(5)
        if choice == 0:
            return []
        if choice == 1 and value:
            return value + [value[rng.randrange(len(value))]] * rng.randint(1, 3)
        if choice == 2:
            return list(reversed(value))
        if choice == 3:
            return {"0": value}
        return "a list no more"
    if isinstance(value, dict):
        choice = rng.randrange(5)
        keys = list(value)
        if choice == 0 and keys:
            value.pop(rng.choice(keys))
            return value
        if choice == 1 and keys:
            k = rng.choice(keys)
            value[k[:-1] + "x" if k else "x"] = value.pop(k)
            return value
        if choice == 2:
            return [value]
        if choice == 3:
            value[rng.choice(HOSTILE_STRINGS) or "extra"] = rng.choice(EXTREME_NUMBERS)
            return value
        return {}
    return rng.choice(EXTREME_NUMBERS + HOSTILE_STRINGS)


def _deep(value, depth: int):
    for _ in range(depth):
        value = [value]
    return value


def _data_mutant(rng: random.Random, data) -> str:
    data = json.loads(json.dumps(data))  # a deep copy (shipped data is plain JSON-able)
    for _ in range(rng.randint(1, 3)):
        slots = list(_slots(data))
        path, value = rng.choice(slots)
        key = path[-1] if path else None
        new = _deep(value, rng.choice((70, 200))) if rng.random() < 0.03 else _mutate_value(rng, value, key)
        data = _replace(data, path, new)
    try:
        return yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=10**6)
    except RecursionError:  # PyYAML's writer recurses per level; JSON (a YAML subset) goes deeper
        return json.dumps(data, ensure_ascii=False)


# -- text-level mutations ------------------------------------------------------------------------------
def _text_mutant(rng: random.Random, text: str) -> str:
    lines = text.splitlines(keepends=True)
    for _ in range(rng.randint(1, 3)):
        choice = rng.randrange(7)
        i = rng.randrange(len(lines)) if lines else 0
        if choice == 0 and lines:
            del lines[i]
        elif choice == 1 and lines:
            lines.insert(i, lines[i] * rng.randint(1, 3))
        elif choice == 2 and lines:
            j = rng.randrange(len(lines))
            lines[i], lines[j] = lines[j], lines[i]
        elif choice == 3 and lines:
            at = rng.randrange(len(lines[i]) + 1)
            lines[i] = lines[i][:at] + rng.choice(TEXT_INSERTS) + lines[i][at:]
        elif choice == 4 and lines:
            lines[i] = " " * rng.randint(1, 5) + lines[i] if rng.random() < 0.5 else lines[i].lstrip()
        elif choice == 5:
            joined = "".join(lines)
            lines = [joined[:rng.randrange(len(joined) + 1)]]
        elif lines:
            words = lines[i].split(" ")
            k = rng.randrange(len(words))
            words[k] = repr(rng.choice(EXTREME_NUMBERS)) if rng.random() < 0.5 else rng.choice(TEXT_INSERTS)
            lines[i] = " ".join(words)
    return "".join(lines)


def mutant(index: int) -> tuple[Path, str]:
    """(the shipped file it comes from, the text) of mutant ``index``: the same for the same index."""
    rng = random.Random(SEED * 100_003 + index)
    bases = _bases_cached()
    path, text, data = bases[index % len(bases)]
    if data is None or rng.random() < 0.4:
        return path, _text_mutant(rng, text)
    return path, _data_mutant(rng, data)


_BASES: list = []


def _bases_cached():
    if not _BASES:
        _BASES.extend(_bases())
    return _BASES


def _place(folder: Path, origin: Path, text: str) -> Path:
    """The mutant written where its origin was, with the files a composite's segments name beside it."""
    for sibling in origin.parent.glob("*.yaml"):
        shutil.copy(sibling, folder / sibling.name)
    target = folder / origin.name
    target.write_text(text, encoding="utf-8", errors="surrogatepass")
    return target


def _check(path: Path):
    """check_file under a time limit: (spec, findings); a Hang or any non-fsmtool exception propagates."""
    try:
        with _time_limit():
            return check_file(path)
    except FsmtoolError as exc:  # a clear error is a valid answer
        return None, [exc]


def _validated(path: Path, who: str) -> tuple[object, list, str | None]:
    """(spec, findings, None) of validating ``path`` in-process, or (None, [], the failure of ``who``) when
    the validation hung or raised anything but fsmtool's own errors."""
    try:
        return (*_check(path), None)
    except Hang:
        return None, [], f"{who}: validation hung over {CHECK_SECONDS} s"
    except Exception as exc:  # noqa: BLE001 - a traceback is exactly what these tests look for
        return None, [], f"{who}: {type(exc).__name__}: {exc}"


def _valid(spec, findings) -> bool:
    """A spec came out and no finding is an error."""
    return spec is not None and not any(getattr(f, "severity", None) is Severity.ERROR for f in findings)


def _problems(findings) -> list[str]:
    """What is wrong with the findings themselves: an unlocated one, one that spans lines."""
    out = []
    for f in findings:
        if isinstance(f, FsmtoolError):
            if "\n" in str(f):
                out.append(f"an error message spans lines: {str(f)!r}")
            continue
        if f.location.line is None or f.location.column is None:
            out.append(f"unlocated finding: {f.render()}")
        if "\n" in f.render() or "\r" in f.render():
            out.append(f"a finding spans lines: {f.render()!r}")
    return out


def run_fuzz(tmp: Path, count: int, simulate_at_most: int, on_valid=None) -> dict:
    """Validate ``count`` mutants (and hand up to ``simulate_at_most`` valid ones to ``on_valid``)."""
    failures, figures = [], {"mutants": 0, "validated": 0, "simulated": 0}
    start = _clock()
    for index in range(count):
        origin, text = mutant(index)
        folder = tmp / f"m{index}"
        folder.mkdir()
        path = _place(folder, origin, text)
        figures["mutants"] += 1
        spec, findings, failure = _validated(path, f"mutant {index} ({origin.name})")
        if failure:
            failures.append(failure)
            continue
        failures += [f"mutant {index} ({origin.name}): {p}" for p in _problems(findings)]
        if _valid(spec, findings):
            figures["validated"] += 1
            kind = f"valid {type(spec).__name__.lower()}s"
            figures[kind] = figures.get(kind, 0) + 1
            if on_valid is not None and figures["simulated"] < simulate_at_most:
                figures["simulated"] += 1
                kind = f"simulated {type(spec).__name__.lower()}s"
                figures[kind] = figures.get(kind, 0) + 1
                problem = on_valid(spec)
                if problem:
                    failures.append(f"mutant {index} ({origin.name}): {problem}")
        shutil.rmtree(folder)
    return _finish("fuzz", failures, figures, start)


def test_mutants_are_different_and_repeatable():
    assert mutant(7) == mutant(7)
    assert len({mutant(i)[1] for i in range(50)}) > 45
    assert {mutant(i)[0] for i in range(len(SHIPPED))} == set(SHIPPED)


def test_fuzz_validation(tmp_path):
    figures = run_fuzz(tmp_path, MUTANTS, 0)
    assert figures["mutants"] == MUTANTS and figures["validated"] > 0


_FEASIBILITY_RUNS: list = []


def _feasibility(spec) -> None:
    """validate's feasibility check of a machine or composite (a crash there is a traceback of validate)."""
    from fsmtool.cli.validate import FEASIBILITY as CHECKERS

    checker = CHECKERS.get(type(spec).__name__)
    if checker is not None and len(_FEASIBILITY_RUNS) < FEASIBILITY:
        _FEASIBILITY_RUNS.append(type(spec).__name__)
        checker(spec)


def _simulate_spec(spec) -> str | None:
    """Why the feasibility check or the simulation of a validated spec is not fine, or None."""
    from fsmtool.sim.trial import simulate
    from fsmtool.spec.machine import Machine
    from fsmtool.spec.scenario import Scenario

    try:
        with _time_limit(SIM_SECONDS):
            _feasibility(spec)
            if isinstance(spec, Scenario):
                from fsmtool.load import load_file

                machine = load_file(ROOT / "machines" / "stand.yaml")
                run = simulate(machine, duration=SIM_DURATION, scenario=spec)
            else:
                kind = "machine" if isinstance(spec, Machine) else "composite"
                run = simulate(spec, duration=SIM_DURATION)
                assert run.metrics["kind"] == kind
            json.dumps(run.metrics, allow_nan=False)  # finite figures: a blow-up is a fall, not a nan
    except Hang:
        return f"feasibility or simulation hung over {SIM_SECONDS} s"
    except FsmtoolError:
        return None
    except Exception as exc:  # noqa: BLE001
        return f"feasibility or simulation raised {type(exc).__name__}: {exc}"
    return None


@pytest.mark.slow
def test_fuzz_simulation(tmp_path):
    """Validated mutants run (SIM_DURATION each): no exception but FsmtoolError, finite metrics."""
    figures = run_fuzz(tmp_path, MUTANTS, SIMULATIONS, on_valid=_simulate_spec)
    print(f"fuzz: feasibility checks of {len(_FEASIBILITY_RUNS)} specs")
    assert figures["simulated"] == min(SIMULATIONS, figures["validated"])


# -- run folders read by compare (issue 18 #2) ---------------------------------------------------------
FOLDER_MUTANTS = 300  # mutants of a run folder in the fast lane; the slow test runs 2000
FOLDER_MUTANTS_SLOW = 2000
CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f]")  # raw control characters but \t, \n
NPZ_EDITS = ("nan", "inf", "1e308", "void", "text", "int8", "object", "rows", "columns", "scalar", "drop",
             "names", "extra", "reverse")


def _gait_block() -> dict:
    """metrics.json's gait as the report writes it for a walk: its reference's record, the human figures,
    the Gait Profile and Variable Scores and the spatio-temporal figures with their human bands."""
    from fsmtool.analysis.reference import DEFAULT_REFERENCE, reference

    ref = reference(DEFAULT_REFERENCE)
    human = {v: {"r": 0.9, "rms_deg": 12.5, "score": 0.48} for v in ("thigh", "knee", "ankle")}
    band = {"mean": 1.19, "sd": 0.17}
    return {"cycles": {"left": 2, "right": 2}, "kind": "walk", "stride_length_m": {"mean": 1.2, "sd": 0.01},
            "stride_time_s": {"mean": 1.0, "sd": 0.0}, "cadence_steps_per_min": 120.0,
            "toe_off_percent": {"left": 60.0, "right": 60.0}, "double_support_share": 0.2,
            "flight_share": 0.0, "reference": ref.describe(), "human": human, "naturalness": 0.48,
            "gait_variable_scores_deg": {v: {"left": 12.5, "right": 12.5} for v in human},
            "gait_profile_score_deg": 12.5, "gait_profile_score_sagittal_deg": 12.5,
            "spatiotemporal": {"speed_mps": {"mean": 1.2, "sd": 0.0, "unit": "m/s", "human": band},
                               "step_width_m": {"mean": None, "sd": None, "unit": "m", "human": None}}}


def _run_base(tmp: Path) -> dict:
    """The files of a small run folder, as bytes: a synthetic 3 s walk of 1 s strides at 1.2 m/s, written
    as simulate writes it (legs swinging sinusoidally, each foot down 60 % of its stride)."""
    import numpy as np

    from fsmtool.body.channels import channel_labels, leg_names
    from fsmtool.cli.outputs import MANIFEST, manifest
    from fsmtool.report.timeseries import write_timeseries

    channels = channel_labels()
    time_ = np.arange(0.0, 3.0, 0.01)  # [s]
    cycle = np.mod(np.stack([time_, time_ - 0.5], axis=1), 1.0)  # left, right
    contact = cycle < 0.6
    angle = 0.2 * np.sin(2 * np.pi * np.repeat(cycle, 4, axis=1)[:, :len(channels)])  # [rad]
    com = np.stack([1.2 * time_, 0 * time_, 1.0 + 0.01 * np.sin(4 * np.pi * time_)], axis=1)  # [m]
    ts = {"time": time_, "phase": (~contact[:, 0]).astype(int), "angle": angle, "target": angle,
          "torque": np.zeros((time_.size, len(leg_names(channels)))), "com": com,
          "com_vel": np.gradient(com, time_, axis=0), "contact": contact,
          "phase_segment": np.zeros(2, int), "phase_hip_world": np.zeros((2, 2)),
          "segment_names": np.array(["walk"])}
    write_timeseries(tmp / "timeseries.npz", ts, ["lift", "reach"], channels)
    metrics = {"machine": "walk", "kind": "machine", "model": "biped2d", "fell": False, "duration_s": 3.0,
               "simulated_s": 3.0, "distance_m": 3.6, "mean_speed_mps": 1.2, "sum_abs_joint_velocity": 90.0,
               "fall": None, "timeline": [{"t": 0.0, "machine": "walk", "state": "lift", "stance": "left"}],
               "gait": _gait_block()}
    files = {"timeseries.npz": (tmp / "timeseries.npz").read_bytes(),
             "metrics.json": json.dumps(metrics).encode(),
             MANIFEST: json.dumps(manifest("simulate", "walk", ["metrics.json", "timeseries.npz"])).encode()}
    (tmp / "timeseries.npz").unlink()
    return files


def _npz_edit(rng: random.Random, data: bytes) -> bytes:
    """timeseries.npz with one array edited (or its zip bytes damaged)."""
    import io

    import numpy as np

    if rng.random() < 0.15:  # damaged bytes: flipped, cut or padded
        raw = bytearray(data)
        for _ in range(rng.randint(1, 20)):
            raw[rng.randrange(len(raw))] = rng.randrange(256)
        return bytes(raw[:rng.randrange(len(raw))] if rng.random() < 0.3 else raw)
    with np.load(io.BytesIO(data)) as npz:
        arrays = {k: npz[k] for k in npz.files}
    key, edit = rng.choice(sorted(arrays)), rng.choice(NPZ_EDITS)
    value = arrays[key]
    floats = value.astype(float) if value.dtype.kind in "fiub" else np.zeros(value.shape)
    arrays[key] = {
        "nan": lambda: np.where(np.arange(floats.size).reshape(floats.shape) % 7 == 0, np.nan, floats),
        "inf": lambda: np.full_like(floats, rng.choice((np.inf, -np.inf))),
        "1e308": lambda: floats * 0 + 1e308, "void": lambda: value.view(f"V{value.itemsize}"),
        "text": lambda: value.astype(str), "int8": lambda: floats.astype(np.int8),
        "object": lambda: np.array([object()] * 3, dtype=object),
        "rows": lambda: value[:rng.randint(0, 3)] if value.ndim else value,
        "columns": lambda: floats.reshape(floats.shape[0], -1)[:, :1] if floats.ndim else floats,
        "scalar": lambda: np.array(1.0), "drop": lambda: None,
        "names": lambda: np.array([rng.choice(HOSTILE_STRINGS) or "x"] * max(value.size, 1)),
        "extra": lambda: value, "reverse": lambda: value[::-1].copy() if value.ndim else value,
    }[edit]()
    if arrays[key] is None:
        del arrays[key]
    if edit == "extra":
        arrays.update({f"extra{i}": np.zeros(0) for i in range(rng.choice((1, 60)))})
    buffer = io.BytesIO()
    np.savez_compressed(buffer, **arrays)
    return buffer.getvalue()


def _json_edit(rng: random.Random, data: bytes) -> bytes:
    """A JSON file with values replaced (data level) or its text damaged."""
    if rng.random() < 0.3:
        text = data.decode()
        at = rng.randrange(len(text) + 1)
        insert = rng.choice(TEXT_INSERTS + ("NaN", "Infinity", "9" * 5000, "[" * 50_000, "\\ud800", "1e400"))
        return (text[:at] + insert + text[at:]).encode("utf-8", "surrogatepass")
    value = json.loads(data)
    for _ in range(rng.randint(1, 3)):
        path, old = rng.choice(list(_slots(value)))
        new = _mutate_value(rng, json.loads(json.dumps(old)), path[-1] if path else None)
        value = _replace(value, path, new)
    return json.dumps(value, ensure_ascii=rng.random() < 0.5).encode("utf-8", "surrogatepass")


def folder_mutant(base: dict, index: int) -> dict:
    """The files of run-folder mutant ``index`` (the same for the same index): one to three files edited."""
    from fsmtool.cli.outputs import MANIFEST

    rng = random.Random(SEED * 7919 + index)
    files = dict(base)
    for name in rng.sample(sorted(files), rng.randint(1, 2)):
        if name == "timeseries.npz":
            files[name] = _npz_edit(rng, files[name])
        elif rng.random() < 0.1:
            files[name] = None  # missing
        else:
            files[name] = _json_edit(rng, files[name])
    if rng.random() < 0.05:
        files[MANIFEST] = json.dumps({"verb": rng.choice(HOSTILE_STRINGS + ("optimize",))}).encode()
    return files


def _compare_problem(folder: Path, out: Path | None) -> tuple[str, str | None]:
    """(refused or compared, what is wrong with compare's answer on ``folder`` or None): the folder read
    twice, as `compare RUN RUN`; the page written into ``out`` unless it is None."""
    from fsmtool.analysis.folder import read_run
    from fsmtool.cli.compare import summary
    from fsmtool.errors import UsageError
    from fsmtool.report.compare import entries, write_compare

    try:
        run = read_run(folder)
    except UsageError as exc:
        text = f"fsmtool compare: error: {exc}"
        clean = not CONTROL.search(text) and "\n" not in text
        return "refused", None if clean else f"refusal not one clean line: {text[:300]!r}"
    items = entries([run, run])
    text = summary(items, out or folder)
    if CONTROL.search(text) or len(text.splitlines()) != 3:
        return "compared", f"summary not clean: {text[:300]!r}"
    json.dumps([e.figures for e in items], allow_nan=False)  # every figure finite or None
    if out is not None:
        out.mkdir()
        for path in write_compare(items, out):
            if path.suffix in (".html", ".svg") and CONTROL.search(path.read_text(encoding="utf-8")):
                return "compared", f"{path.name} holds a control character"
    return "compared", None


def run_folder_fuzz(tmp: Path, count: int, write_every: int = 10) -> dict:
    """``count`` run-folder mutants read as compare reads them; every ``write_every``-th page written."""
    base = _run_base(tmp)
    failures, figures = [], {"mutants": count, "refused": 0, "compared": 0}
    start = _clock()
    for index in range(count):
        folder = tmp / f"r{index}"
        folder.mkdir()
        for name, data in folder_mutant(base, index).items():
            if data is not None:
                (folder / name).write_bytes(data)
        out = tmp / f"o{index}" if index % write_every == 0 else None
        try:
            answer, problem = _compare_problem(folder, out)
            figures[answer] += 1
        except Exception as exc:  # noqa: BLE001 - a traceback is what this test looks for
            problem = f"{type(exc).__name__}: {str(exc)[:300]}"
        if problem:
            failures.append(f"run-folder mutant {index}: {problem}")
        shutil.rmtree(folder)
        if out is not None and out.exists():
            shutil.rmtree(out)
    return _finish("run-folder fuzz", failures, figures, start)


def test_run_folder_mutants_are_different_and_repeatable(tmp_path):
    base = _run_base(tmp_path)
    assert folder_mutant(base, 3) == folder_mutant(base, 3)
    shown = [json.dumps({k: v and v.hex() for k, v in folder_mutant(base, i).items()}) for i in range(40)]
    assert len(set(shown)) > 35


def test_fuzz_run_folders(tmp_path):
    """Mutated run folders: compare refuses each in one clean line or compares it cleanly, no traceback."""
    figures = run_folder_fuzz(tmp_path, FOLDER_MUTANTS)
    assert figures["refused"] > 0 and figures["compared"] > 0


@pytest.mark.slow
def test_fuzz_run_folders_long(tmp_path):
    figures = run_folder_fuzz(tmp_path, FOLDER_MUTANTS_SLOW)
    assert figures["refused"] > 0 and figures["compared"] > 0


# -- checkpoints and search files (issue 18: resumes and search files) ---------------------------------
SEARCH_MUTANTS = 200  # mutants of each kind (checkpoint, search file) in the fast lane; slow: 2000
SEARCH_MUTANTS_SLOW = 2000
SEARCH_PATHS = ("states.*.*", "*.*.*", "*", "states.*.targets.*.*", "gains", "states.li.ft.duration",
                "states..duration", "schedule.99.gains.knee.kp", "states.*.gains.*.kd", "balance.*",
                "states.*.balance.*", ".", "gains.*.*." * 30, "states.\x1b[2J.duration", "states.*.duration")
CHECKPOINT_NUMBERS = (0, -1, 1e308, 1.0, 2.0, 1e-300, 10**30, 2**63, 0.5, 10001, 1e6, 8e12)


# Finished quick runs of the hostile corpus's stand machine (one generation of two, 0.2 s): their
# checkpoints are the fuzz's bases, so no search runs here (the fast lane).
CHECKPOINT_BASES = {"local": "18-05-address-without-ray", "cma": "11-resume-other-settings"}


def _checkpoint_setups(tmp: Path) -> list[dict]:
    """What a resume checks a checkpoint against (the search its options build, the files it reads, by
    the paths the checkpoint names them), and the checkpoint's data to mutate, for each base."""
    from fsmtool.load import load_file
    from fsmtool.optimize.engine import SearchRun
    from fsmtool.optimize.quick import flags_of, quick_search
    from fsmtool.optimize.record import files_read

    out, here = [], Path.cwd()
    for method, case in CHECKPOINT_BASES.items():
        folder = ROOT / "tests" / "hostile" / case
        os.chdir(folder)  # the checkpoint names machine.yaml as the command line gave it, from here
        try:
            search = quick_search(load_file("machine.yaml"), "machine.yaml", method=method, generations=2,
                                  population=2, duration=0.2, sigma=0.3, seed=0, gain_range=4.0)
            files = files_read(search, None)
        finally:
            os.chdir(here)
        out.append({"search": search, "runner": SearchRun(search, None), "files": files,
                    "flags": flags_of(4.0, None, None),
                    "data": json.loads((folder / "o" / "checkpoint.json").read_text())})
    return out


def checkpoint_mutant(setups: list[dict], index: int) -> tuple[int, str]:
    """(which setup, the checkpoint text) of mutant ``index``: data-level or text-level, repeatable."""
    rng = random.Random(SEED * 7919 + index)
    which = index % len(setups)
    data = json.loads(json.dumps(setups[which]["data"]))
    if rng.random() < 0.25:
        return which, _text_mutant(rng, json.dumps(data, indent=2))
    for _ in range(rng.randint(1, 3)):
        path, value = rng.choice(list(_slots(data)))
        key = path[-1] if path else None
        if isinstance(value, (int, float)) and not isinstance(value, bool) and rng.random() < 0.5:
            new = rng.choice(CHECKPOINT_NUMBERS)
        elif isinstance(value, list) and value and rng.random() < 0.3:
            new = value * rng.choice((2, 50, 2000))  # longer than the search holds
        else:
            new = _mutate_value(rng, value, key)
        data = _replace(data, path, new)
    return which, json.dumps(data, allow_nan=True)


def _resume_problem(setup: dict, path: Path, seconds: float = CHECK_SECONDS) -> tuple[str, str | None]:
    """('refused' or 'resumed', what is wrong or None): the resume's checks, then, for a checkpoint they
    take, everything a resume writes from it (history.csv, result.json, best.yaml's header) in memory."""
    from fsmtool.cli.search import _result, _resume
    from fsmtool.errors import MachineError
    from fsmtool.optimize.record import checkpoint_data, history_csv

    search, runner = setup["search"], setup["runner"]
    keys = runner.space.keys
    try:
        with _time_limit(seconds):
            run = _resume(path, search, setup["files"], keys, runner, setup["flags"])
            history_csv(keys, run.terms, run.records)
            json.dumps(checkpoint_data(search, setup["files"], keys, run, setup["flags"]), allow_nan=False)
            json.dumps(_result(runner, run, setup["flags"]), allow_nan=False)
            f"{run.search.generation:d} {run.search.best_cost:.4g}"  # noqa: B018 - best.yaml's header
        return "resumed", None
    except MachineError as exc:
        lines = [f.render() for f in exc.findings]
        bad = [line for line in lines if CONTROL.search(line) or "\n" in line]
        return "refused", f"a finding with a control character: {bad[0]!r}" if bad else None
    except FsmtoolError as exc:
        text = str(exc)
        clean = not CONTROL.search(text) and "\n" not in text
        return "refused", None if clean else f"not one clean line: {text[:300]!r}"
    except Hang:
        return "hung", f"the resume's checks took over {seconds} s"
    except Exception as exc:  # noqa: BLE001 - a traceback is exactly what this test looks for
        return "crashed", f"{type(exc).__name__}: {str(exc)[:300]}"


def run_checkpoint_fuzz(tmp: Path, count: int) -> dict:
    setups = _checkpoint_setups(tmp)
    failures, figures = [], {"mutants": 0, "refused": 0, "resumed": 0}
    start = _clock()
    path = tmp / "checkpoint.json"
    # Each base resumed once with time to spare: the first CMA-ES resume imports cma (scipy.stats; 5 s of
    # wall time cold at load 7), which is no hang of the checks, and a Hang inside an import leaves
    # matplotlib half-imported ("KeyError: 'Rectangle:kwdoc'" in every later mutant).
    for setup in setups:
        path.write_text(json.dumps(setup["data"]), encoding="utf-8")
        assert _resume_problem(setup, path, SIM_SECONDS) == ("resumed", None)
    for index in range(count):
        which, text = checkpoint_mutant(setups, index)
        path.write_text(text, encoding="utf-8", errors="surrogatepass")
        outcome, problem = _resume_problem(setups[which], path)
        figures["mutants"] += 1
        figures[outcome] = figures.get(outcome, 0) + 1
        if problem:
            failures.append(f"checkpoint mutant {index}: {problem}")
    return _finish("checkpoint fuzz", failures, figures, start)


def test_fuzz_checkpoints(tmp_path):
    """Mutated checkpoints of a finished search: each resume is refused in one clean line (exit 1 or 2 on
    the command line) or taken, and then everything a resume writes from it can be made."""
    figures = run_checkpoint_fuzz(tmp_path, SEARCH_MUTANTS)
    assert figures["refused"] > 0 and figures["resumed"] > 0


@pytest.mark.slow
def test_fuzz_checkpoints_long(tmp_path):
    figures = run_checkpoint_fuzz(tmp_path, SEARCH_MUTANTS_SLOW)
    assert figures["refused"] > 0 and figures["resumed"] > 0


SEARCH_FILES = sorted((ROOT / "machines" / "searches").glob("*.yaml"))


def search_mutant(index: int) -> tuple[Path, str]:
    """(the shipped search file it comes from, the text) of search-file mutant ``index``."""
    rng = random.Random(SEED * 104_729 + index)
    origin = SEARCH_FILES[index % len(SEARCH_FILES)]
    text = origin.read_text(encoding="utf-8")
    if rng.random() < 0.3:
        return origin, _text_mutant(rng, text)
    data = json.loads(json.dumps(yaml.safe_load(text)))
    for _ in range(rng.randint(1, 3)):
        path, value = rng.choice(list(_slots(data)))
        key = path[-1] if path else None
        if key == "path" and rng.random() < 0.6:
            new = rng.choice(SEARCH_PATHS)
        else:
            new = _mutate_value(rng, value, key)
        data = _replace(data, path, new)
    return origin, yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=10**6)


def _search_tree(tmp: Path) -> Path:
    """machines/ as a search file sees it, in ``tmp`` (machines copied, the scenarios linked): the folder a
    mutant is written in, beside the shipped search files."""
    tree = tmp / "machines"
    (tree / "searches").mkdir(parents=True)
    for path in (ROOT / "machines").glob("*.yaml"):
        shutil.copy(path, tree / path.name)
    for path in SEARCH_FILES:
        shutil.copy(path, tree / "searches" / path.name)
    for name in ("scenarios",):
        os.symlink(ROOT / "machines" / name, tree / name)
        os.symlink(ROOT / "machines" / "searches" / name, tree / "searches" / name)
    return tree / "searches"


def run_search_fuzz(tmp: Path, count: int) -> dict:
    """Validate ``count`` search-file mutants; a valid one must build its search space (a resume's start)."""
    from fsmtool.optimize.engine import SearchRun
    from fsmtool.spec.search import Search

    folder = _search_tree(tmp)
    failures, figures = [], {"mutants": 0, "valid searches": 0, "spaces built": 0}
    start = _clock()
    for index in range(count):
        origin, text = search_mutant(index)
        path = folder / f"mutant-{origin.name}"
        path.write_text(text, encoding="utf-8", errors="surrogatepass")
        figures["mutants"] += 1
        spec, findings, failure = _validated(path, f"search mutant {index} ({origin.name})")
        if failure:
            failures.append(failure)
            continue
        problems = _problems(findings) + [f"a control character: {f.render()!r}" for f in findings
                                          if not isinstance(f, FsmtoolError) and CONTROL.search(f.render())]
        failures += [f"search mutant {index} ({origin.name}): {p}" for p in problems]
        if isinstance(spec, Search) and _valid(spec, findings):
            figures["valid searches"] += 1
            try:
                space = SearchRun(spec, None).space
                zero = space.values([0.0] * space.dimension)
                assert [float(v) for v in zero] == [float(f"{p.start:.5g}") for p in space.parameters]
                space.machine_at([0.0] * space.dimension)
                figures["spaces built"] += 1
            except FsmtoolError:
                pass
            except Exception as exc:  # noqa: BLE001
                failures.append(f"search mutant {index} ({origin.name}): its space: {type(exc).__name__}: "
                                f"{exc}")
    return _finish("search-file fuzz", failures, figures, start)


def test_fuzz_search_files(tmp_path):
    """Mutated shipped search files (parameter paths among them): located one-line findings without a
    control character, or a valid search whose space builds and starts at the machine's own values."""
    figures = run_search_fuzz(tmp_path, SEARCH_MUTANTS)
    assert figures["valid searches"] > 0


@pytest.mark.slow
def test_fuzz_search_files_long(tmp_path):
    figures = run_search_fuzz(tmp_path, SEARCH_MUTANTS_SLOW)
    assert figures["valid searches"] > 0


# -- MJCF bindings: mutated model XML and `model:` mappings (issue 18) -------------------------------------
# Each mutant is a machine bound to a copy of a bundled MJCF, one or both mutated; validation must give a
# result or a clear error within CHECK_SECONDS, every message on one line with no raw control character.
MJCF_MUTANTS = int(os.environ.get("FSMTOOL_FUZZ", "200"))  # fast lane; the slow test runs 2000
MJCF_SLOW_MUTANTS = max(2000, MJCF_MUTANTS)
MJCF_SIMULATED = 20  # valid mutants the slow test also simulates (SIM_DURATION each); the fast one 3
# No FIFO or /dev/zero here: in-process, a regression would block or fill memory instead of failing; the
# hostile corpus (18-09-*) runs those in a subprocess with a timeout.
MJCF_BASES = ("biped2d", "biped3d")
ATTRIBUTE_VALUES = ("0", "-1", "1e308", "-1e308", "inf", "-inf", "nan", "1e-300", "", "1 2 3 4 5 6 7 8 9 10",
                    "abc", "1e999", "0x10", "\x01", "\u202e1", "9" * 400, "a" * 5000, "0 0 0", "-0.001")
# The model's own physics: what issue 18 found unbounded (a timestep of 0, a mass of inf)
PHYSICAL_ATTRIBUTES = ("timestep", "gravity", "mass", "diaginertia", "armature", "gear", "offwidth")
XML_INSERTS = ('<include file="model.xml"/>', '<include file="machine.yaml"/>',
               '<include file="missing.xml"/>', '<include file="."/>',
               '<include file="../../../../etc/passwd"/>',
               '<!DOCTYPE mujoco [<!ENTITY a "aaaaaaaaaa">]>', '&a;', '<option timestep="0"/>',
               '<option timestep="10"/>', '<option gravity="0 0 1e300"/>', '<option integrator="RK4"/>',
               '<replicate count="1000" offset="1 0 0"><geom size="0.1"/></replicate>',
               '<body><joint type="free"/><geom size="0.1"/></body>', '<body name="torso"/>',
               '<global offwidth="100000" offheight="100000"/>', '<mesh name="m" file="."/>',
               "<" * 3, "]]>", "<![CDATA[", "\x00", "\x1b[2J", "<!--", "-->", '"', "'", "&", "<a>" * 120)
BINDING_VALUES = ("", "nope", "root_x", "hip_l", "knee_r", "torso", "world", "\n", "\x1b[2J", "a" * 300, 1,
                  None, [], {}, {"joint": "hip_l", "sign": -1}, {"joint": "knee_l", "offset": 1e308},
                  {"joint": "ankle_l", "sign": 0}, "../model.xml", "/dev/zero", "/proc/self/status",
                  "model.xml/", ".", "os", "fsmtool", "sys.path", "1bad")


def _mjcf_base(name: str) -> tuple[str, str]:
    """(the machine text bound explicitly to model.xml, the MJCF text) of a bundled model."""
    from tests_binding import bound_mapping

    from fsmtool.body.locate import bundled_path

    machine = ROOT / "machines" / ("stand3d.yaml" if name == "biped3d" else "stand.yaml")
    data, _, _ = parse_yaml(machine.read_text(encoding="utf-8"), str(machine))
    data["model"] = bound_mapping(name, "model.xml")
    return json.dumps(data), bundled_path(name).read_text(encoding="utf-8")


def _xml_mutant(rng: random.Random, text: str) -> str:
    import re

    for _ in range(rng.randint(1, 3)):
        choice = rng.randrange(5)
        attrs = list(re.finditer(r'(\w+)="([^"]*)"', text))
        if choice <= 1 and attrs:  # an attribute's value: at the bounds and beyond, physics' most often
            named = rng.choice(PHYSICAL_ATTRIBUTES)  # one of these in half the cases, evenly
            physical = [m for m in attrs if m.group(1) == named]
            m = rng.choice(physical if physical and rng.random() < 0.5 else attrs)
            text = text[:m.start(2)] + rng.choice(ATTRIBUTE_VALUES) + text[m.end(2):]
        elif choice == 2:  # an element or a piece of markup somewhere
            at = rng.choice([m.end() for m in re.finditer(">", text)] or [0])
            text = text[:at] + rng.choice(XML_INSERTS) + text[at:]
        elif choice == 3:  # a line removed or repeated
            lines = text.splitlines(keepends=True)
            i = rng.randrange(len(lines))
            lines[i:i + 1] = [] if rng.random() < 0.5 else [lines[i]] * rng.randint(2, 40)
            text = "".join(lines)
        else:  # cut short
            text = text[:rng.randrange(len(text) + 1)]
    return text


def _binding_mutant(rng: random.Random, machine: str) -> str:
    data = json.loads(machine)
    slots = [(path, value) for path, value in _slots(data["model"], ("model",)) if path[1:]]
    for _ in range(rng.randint(1, 2)):
        path, value = rng.choice(slots)
        # a fresh copy: a list or mapping of BINDING_VALUES placed twice would become one object
        new = json.loads(json.dumps(rng.choice(BINDING_VALUES))) if rng.random() < 0.7 else \
            _mutate_value(rng, json.loads(json.dumps(value)), path[-1])
        try:
            _replace(data, path, new)
        except (KeyError, IndexError, TypeError):  # a slot an earlier mutation replaced
            pass
    return json.dumps(data)


def mjcf_mutant(index: int) -> tuple[str, str, str]:
    """(base model, machine text, MJCF text) of MJCF mutant ``index``: the same for the same index."""
    rng = random.Random(SEED * 7919 + index)
    name = MJCF_BASES[index % len(MJCF_BASES)]
    machine, xml = _MJCF_CACHE.get(name) or _MJCF_CACHE.setdefault(name, _mjcf_base(name))
    kind = rng.randrange(3)  # the XML, the binding, or both
    if kind != 1:
        xml = _xml_mutant(rng, xml)
    if kind != 0:
        machine = _binding_mutant(rng, machine)
    return name, machine, xml


_MJCF_CACHE: dict = {}


def _raw_control(text: str) -> bool:
    """Whether ``text`` holds a control character other than newline and tab (a message must not)."""
    return any((ord(c) < 32 and c not in "\n\t") or ord(c) == 127 for c in text)


def _mjcf_problems(index: int, spec, findings) -> list[str]:
    out = [f"mjcf mutant {index}: {p}" for p in _problems(findings)]
    for f in findings:
        text = str(f) if isinstance(f, FsmtoolError) else f.render()
        if _raw_control(text):
            out.append(f"mjcf mutant {index}: a raw control character in {text!r}")
    return out


def run_mjcf_fuzz(tmp: Path, count: int, simulate_at_most: int, capfd) -> dict:
    """Validate ``count`` MJCF mutants in-process; simulate up to ``simulate_at_most`` valid ones."""
    failures, figures = [], {"mutants": 0, "valid": 0, "simulated": 0}
    start = _clock()
    for index in range(count):
        name, machine, xml = mjcf_mutant(index)
        folder = tmp / f"x{index}"
        folder.mkdir()
        (folder / "model.xml").write_text(xml, encoding="utf-8", errors="surrogatepass")
        path = folder / "machine.yaml"
        path.write_text(machine, encoding="utf-8")
        figures["mutants"] += 1
        spec, findings, failure = _validated(path, f"mjcf mutant {index} ({name})")
        if failure:
            failures.append(failure)
            continue
        failures += _mjcf_problems(index, spec, findings)
        if _valid(spec, findings):
            figures["valid"] += 1
            if figures["simulated"] < simulate_at_most:
                figures["simulated"] += 1
                problem = _simulate_spec(spec)
                if problem:
                    failures.append(f"mjcf mutant {index} ({name}): {problem}")
        shutil.rmtree(folder)
    printed = capfd.readouterr()
    if _raw_control(printed.out + printed.err):  # MuJoCo's own printing included (fd level)
        failures.append(f"raw control characters printed: {(printed.out + printed.err)[:300]!r}")
    return _finish("mjcf fuzz", failures, figures, start)


def test_mjcf_mutants_are_different_and_repeatable():
    assert mjcf_mutant(5) == mjcf_mutant(5)
    assert len({mjcf_mutant(i)[1:] for i in range(40)}) > 36
    assert {mjcf_mutant(i)[0] for i in range(4)} == set(MJCF_BASES)


def test_mjcf_fuzz_validation(tmp_path, capfd):
    """A few hundred mutated MJCF bindings validate in-process: a result or one clear error each."""
    figures = run_mjcf_fuzz(tmp_path, MJCF_MUTANTS, 3, capfd)
    assert figures["mutants"] == MJCF_MUTANTS and 0 < figures["valid"] < MJCF_MUTANTS


@pytest.mark.slow
def test_mjcf_fuzz_2000(tmp_path, capfd):
    """2000 MJCF mutants, the first valid ones also simulated (finite metrics, a fall at worst)."""
    figures = run_mjcf_fuzz(tmp_path, MJCF_SLOW_MUTANTS, MJCF_SIMULATED, capfd)
    assert figures["simulated"] == min(MJCF_SIMULATED, figures["valid"])
