"""Seeded mutation fuzz of every shipped machine, composite and scenario: no traceback, no hang, every
finding located, and a validated mutant simulates without a crash (FSMTOOL_FUZZ=2000 for a long run)."""

from __future__ import annotations

import json
import math
import os
import random
import shutil
import signal
import time
from pathlib import Path

import pytest
import yaml

from fsmtool.errors import FsmtoolError
from fsmtool.findings import Severity
from fsmtool.load import check_file, parse_yaml
from fsmtool.spec import limits as L

ROOT = Path(__file__).resolve().parent.parent
SHIPPED = sorted(p for p in (ROOT / "machines").rglob("*.yaml"))
MUTANTS = int(os.environ.get("FSMTOOL_FUZZ", "300"))  # mutants validated
SIMULATIONS = 100 if "FSMTOOL_FUZZ" in os.environ else 4  # validated mutants simulated at most
FEASIBILITY = 20 if "FSMTOOL_FUZZ" in os.environ else 2  # of those machines, feasibility-checked at most
SEED = 20261216
CHECK_SECONDS = 5  # a mutant's validation may take at most this (a hang fails the mutant)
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
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, CHECK_SECONDS)
    try:
        return check_file(path)
    except FsmtoolError as exc:  # a clear error is a valid answer
        return None, [exc]
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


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
    start = time.perf_counter()
    for index in range(count):
        origin, text = mutant(index)
        folder = tmp / f"m{index}"
        folder.mkdir()
        path = _place(folder, origin, text)
        figures["mutants"] += 1
        try:
            spec, findings = _check(path)
        except Hang:
            failures.append(f"mutant {index} ({origin.name}): validation hung over {CHECK_SECONDS} s")
            continue
        except Exception as exc:  # noqa: BLE001 - a traceback is exactly what this test looks for
            failures.append(f"mutant {index} ({origin.name}): {type(exc).__name__}: {exc}")
            continue
        failures += [f"mutant {index} ({origin.name}): {p}" for p in _problems(findings)]
        valid = spec is not None and not any(getattr(f, "severity", None) is Severity.ERROR
                                             for f in findings)
        if valid:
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
    figures["seconds"] = round(time.perf_counter() - start, 1)
    print(f"fuzz: {figures}")
    assert not failures, "\n".join(failures[:30]) + f"\n({len(failures)} failures; figures {figures})"
    return figures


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
    from fsmtool.sim.simulate import simulate
    from fsmtool.spec.machine import Machine
    from fsmtool.spec.scenario import Scenario

    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, SIM_SECONDS)
    try:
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
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
    return None


@pytest.mark.slow
def test_fuzz_simulation(tmp_path):
    """Validated mutants run (SIM_DURATION each): no exception but FsmtoolError, finite metrics."""
    figures = run_fuzz(tmp_path, MUTANTS, SIMULATIONS, on_valid=_simulate_spec)
    print(f"fuzz: feasibility checks of {len(_FEASIBILITY_RUNS)} specs")
    assert figures["simulated"] == min(SIMULATIONS, figures["validated"])
