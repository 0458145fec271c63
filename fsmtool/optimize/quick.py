"""A quick run (`fsmtool optimize MACHINE.yaml --flags`) as a Search: one engine, one set of outputs.

The flags make the search a search file with only ``machine:`` would be: every kp and kd of the default
table within ``--gain-range`` (log scale), the default objective (``--min-speed`` as the speed target),
``--scenario`` (or flat ground) as the training set, no held-out set. What the search file would have
stated and a checkpoint must hold to refuse another search is kept as its ``flags``.
"""

from __future__ import annotations

from pathlib import Path

from fsmtool.errors import UsageError
from fsmtool.spec.machine import ALL_GAIN_KEYS
from fsmtool.spec.scenario import Scenario
from fsmtool.spec.search import DEFAULT_RANGE, Parameter, Scale, ScenarioRef, Search, limits_of, value_at

FLAT = "flat"  # the training set of a run without --scenario: level ground, nothing happens
# The flags a search file states otherwise: a resume's message names them, and a search file refuses them.
FLAG_NAMES = {"gain_range": "--gain-range", "min_speed": "--min-speed", "scenario": "--scenario"}


def gain_parameters(machine, gain_range: float = DEFAULT_RANGE) -> tuple[Parameter, ...]:
    """Every kp and kd of the default gain table within a factor ``gain_range``; a gain of 0 is refused
    with its name (a factor of 0 stays 0)."""
    paths = [f"gains.{k}.{p}" for k in machine.gains for p in ("kp", "kd") if k in ALL_GAIN_KEYS]
    zero = [path for path in paths if value_at(machine, path) <= 0]
    if zero:
        raise UsageError(f"cannot search gains that are 0 (a factor of 0 stays 0): {', '.join(zero)}")
    out = []
    for path in paths:
        start, (floor, ceiling) = value_at(machine, path), limits_of(path)
        out.append(Parameter(path, start, max(start / gain_range, floor), min(start * gain_range, ceiling),
                             Scale.LOG))
    return tuple(out)


def quick_search(machine, machine_file: str, *, method: str, generations: int, population: int,
                 duration: float, sigma: float, seed: int, gain_range: float,
                 scenario: Scenario | None = None, scenario_file: str | None = None) -> Search:
    """The Search the flags describe (``machine`` read from ``machine_file``)."""
    training = (ScenarioRef(scenario_file, scenario),) if scenario is not None else \
        (ScenarioRef(FLAT, Scenario()),)
    return Search(name=machine.name, machine_path=str(machine_file), machine=machine,
                  parameters=gain_parameters(machine, gain_range), terms=(), training=training,
                  method=method, generations=generations, population=population, sigma=sigma,
                  duration=duration, seed=seed)


def flags_of(gain_range: float, min_speed: float | None, scenario_file: str | None) -> dict:
    """The checkpoint's ``flags``: what a search file would state, a resume repeats."""
    from fsmtool.optimize.checkpoint import file_digest

    where = None
    if scenario_file is not None:
        where = {"path": str(Path(scenario_file).resolve()), "sha256": file_digest(scenario_file)}
    return {"gain_range": gain_range, "min_speed": min_speed, "scenario": where}


def flag_mismatches(saved: dict, files: list[dict], name: str, flags: dict) -> list[str]:
    """How a quick run's checkpoint ``saved`` differs from this one's machine and flags, one phrase each."""
    from fsmtool.findings import quote
    from fsmtool.optimize.checkpoint import shown

    out = []
    if saved["search"] != name:
        out.append(f"machine {quote(saved['search'])} (this run: {quote(name)})")
    elif saved["files"][:1] and saved["files"][0]["sha256"] != files[0]["sha256"]:
        out.append(f"machine file of {quote(name)} as it was then (it has changed since)")
    old_flags = saved["flags"]
    for key, flag in FLAG_NAMES.items():
        old, new = old_flags[key], flags[key]
        if key != "scenario":
            if old != new:
                out.append(f"{flag} {shown(old)} (this run: {shown(new)})")
        elif old and new and old["sha256"] != new["sha256"]:
            what = "the same file, changed since" if old["path"] == new["path"] else quote(new["path"])
            out.append(f"{flag} {quote(old['path'])} as it was then (this run: {what})")
        elif bool(old) != bool(new):
            out.append(f"{flag} {shown(old and old['path'])} (this run: {shown(new and new['path'])})")
    return out
