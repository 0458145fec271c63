"""Search files (kind: search): YAML -> schema -> the machine and scenarios they name -> Search spec.

The machine and scenario files are read like a composite's segments (relative to the search file, their
findings at their own lines, a finding at the search file's line naming the one that failed, the
machine's semantics checked above, by fsmtool/cli/checked.py, like a composite's machines); every
parameter path is resolved on the machine, its bounds checked against the start value and the kind's
own bounds (fsmtool/spec/limits.py).
"""

from __future__ import annotations

import math
from pathlib import Path

from fsmtool.findings import Finding, Severity, error, locate, quote
from fsmtool.load.loaded import Loaded, Part, part_of
from fsmtool.load.named import NAMED_KINDS, kind_of
from fsmtool.load.schema import sort_findings, validate_against_schema
from fsmtool.load.yamlsafe import read_yaml
from fsmtool.perturb.draws import DISTRIBUTIONS
from fsmtool.reading import examine
from fsmtool.spec import limits as L
from fsmtool.spec.composite import Composite
from fsmtool.spec.machine import Machine
from fsmtool.spec.scenario import Scenario
from fsmtool.spec.search import (
    DEFAULT_RANGE,
    TERMS,
    Parameter,
    PathError,
    Scale,
    ScenarioDraw,
    ScenarioRef,
    Search,
    Term,
    default_scale,
    expand,
    limits_of,
    value_at,
)
from fsmtool.spec.settings import DEFAULTS, DRIFT_ALLOWANCE
from fsmtool.spec.source import SourceMap

SCHEMA = "search"
FLAT = "flat"  # a scenario entry meaning level ground and no perturbation


def load_search_data(data, source: SourceMap) -> Loaded:
    """Schema, the files it names, parameter paths and bounds; the Search when nothing is wrong so far.

    The machine (or composite) it names is handed to the checks as a part, like a composite's machines.
    """
    findings = validate_against_schema(data, SCHEMA, source)
    if any(f.rule != "schema.unknown-key" for f in findings):
        return Loaded(None, tuple(findings))
    base = Path(source.path).parent if source.path else Path.cwd()
    parts: list[Part] = []
    machine = _referenced(base, data["machine"], source, "/machine", ("machine", "composite"),
                          findings, parts)
    sets = data.get("scenarios") or {}
    training = _scenarios(base, sets.get("training") or [FLAT], source, "/scenarios/training",
                          findings, parts)
    heldout = _scenarios(base, sets.get("heldout") or [], source, "/scenarios/heldout", findings, parts)
    for which, refs in (("training", training), ("heldout", heldout)):
        total = sum(getattr(ref, "count", 1) for ref in refs)
        if total > L.MAX_SET_SCENARIOS:
            findings.append(error(f"the {which} set makes {total} scenarios (its files and draws); at most "
                                  f"{L.MAX_SET_SCENARIOS}", "search.too-many-scenarios",
                                  locate(source, f"/scenarios/{which}")))
    found: list[Finding] = []  # about the machine's numbers: moot if its checks find it invalid
    parameters = _parameters(machine, data.get("parameters") or [], source, found) if machine else ()
    findings += found
    terms = _terms(data.get("objective") or {}, source, findings)
    settings = {k: data.get(k, v) for k, v in DEFAULTS.items()}
    if settings["generations"] * settings["population"] > L.MAX_EVALUATIONS:
        total = settings["generations"] * settings["population"]
        findings.append(error(f"generations x population is {total} evaluations; at most {L.MAX_EVALUATIONS}",
                              "search.too-many-evaluations",
                              locate(source, "/generations" if "generations" in data else "")))
    if any(f.severity is Severity.ERROR for f in findings) or machine is None:
        return Loaded(None, tuple(sort_findings(findings)), parts=tuple(parts), conditional=tuple(found))
    search = Search(name=data["name"], machine_path=data["machine"], machine=machine, parameters=parameters,
                    terms=terms, training=training, heldout=heldout, description=data.get("description", ""),
                    version=data["version"], source=source, quantile=_quantile(data.get("aggregate", "mean")),
                    **{k: settings[k] for k in DEFAULTS})
    return Loaded(search, tuple(sort_findings(findings)), parts=tuple(parts), conditional=tuple(found))


def _quantile(aggregate) -> float | None:
    """None for the mean of the scenarios' costs, else the quantile asked (the schema bounds it)."""
    return None if aggregate == "mean" else float(aggregate)


def _referenced(base: Path, written: str, source: SourceMap, pointer: str, kinds: tuple[str, ...],
                findings: list[Finding], parts: list[Part]):
    """The spec of a file the search names (its part added to ``parts``), or None with a finding at
    ``pointer`` saying why not."""
    path, where, named = base / written, locate(source, pointer), f"file {quote(written)}"
    problem = examine(path)
    if problem is not None:
        findings.append(error(f"{named} {problem.message}", "search.unreadable-file", where))
        return None
    data, file_source, parse_findings = read_yaml(path)
    expected = f"a {' or '.join(kinds)} file"
    if data is None:
        findings.extend(parse_findings)
        findings.append(error(f"{named} cannot be read as YAML (see its own findings); {expected} is "
                              "expected here", "search.wrong-kind", where))
        return None
    # Another file's content is not quoted (composite.py does the same): what it holds is said in words.
    what = _not_of_kind(data, kinds)
    if what is not None:
        findings.append(error(f"{named} {what}", "search.wrong-kind", where))
        return None
    findings.extend(parse_findings)
    invalid = error(f"{named} is invalid (its errors are listed at its own lines)", "search.invalid-file",
                    where)
    part = part_of(NAMED_KINDS[kind_of(data)](data, file_source), invalid, findings)
    parts.append(part)
    return part.spec


def _not_of_kind(data, kinds: tuple[str, ...]) -> str | None:
    """Why parsed ``data`` is none of ``kinds`` (a file of another kind, not a mapping, a mapping that is
    no machine), in words that quote nothing of it; None when it is one."""
    from fsmtool.load.composite import _kind_of_value

    expected = " or ".join(kinds)
    if not isinstance(data, dict):
        return f"is not a {expected} file: it holds {_kind_of_value(data)}, not a mapping"
    kind = kind_of(data)
    if "kind" not in data and "states" not in data:
        return f"is not a {expected} file: it holds a mapping without 'kind' or 'states'"
    if kind in kinds:
        return None
    known = isinstance(kind, str) and (kind in NAMED_KINDS or kind == SCHEMA)
    other = f"a {kind} file" if known else "of an unknown kind"
    return f"is {other}; a {expected} file is expected here"


def _scenarios(base: Path, entries: list, source: SourceMap, pointer: str,
               findings: list[Finding], parts: list[Part]) -> tuple:
    out = []
    for index, written in enumerate(entries):
        if isinstance(written, dict):
            drawn = _draw(written, source, f"{pointer}/{index}", findings)
            if drawn is not None:
                out.append(ScenarioDraw(f"{written['draw']}[{index}]", int(written["count"]), drawn))
            continue
        if written == FLAT:
            out.append(ScenarioRef(FLAT, Scenario()))
            continue
        scenario = _referenced(base, written, source, f"{pointer}/{index}", ("scenario",), findings, parts)
        if scenario is not None:
            out.append(ScenarioRef(written, scenario))
    return tuple(out)


# Each drawn kind's own keys (a key of the other kind is a finding), and its ranges as (low, high) pairs.
DRAW_KEYS = {"courses": ("drop", "step", "slope", "spacing"),
             "pushes": ("impulse", "at", "duration", "directions")}
RANGES = ("spacing", "impulse", "at")


def _draw(raw: dict, source: SourceMap, at: str, findings: list[Finding]):
    """The distribution of a drawn entry (schema-valid), or None with its findings."""
    kind, before = raw["draw"], len(findings)
    for key in raw:
        if key not in ("draw", "count", *DRAW_KEYS[kind]):
            findings.append(error(f"'{key}' is not a key of a drawn {kind} entry; it takes "
                                  f"{', '.join(DRAW_KEYS[kind])}", "search.draw-key",
                                  locate(source, f"{at}/{key}", at_key=True)))
    for key in RANGES:
        if key in raw and raw[key][0] > raw[key][1]:
            findings.append(error(f"'{key}' [{raw[key][0]:g}, {raw[key][1]:g}]: the low end is above the "
                                  "high end", "search.draw-range", locate(source, f"{at}/{key}")))
    if len(findings) > before:
        return None
    given = {k: tuple(float(v) for v in raw[k]) if k in RANGES else raw[k]
             for k in DRAW_KEYS[kind] if k in raw}
    return DISTRIBUTIONS[kind](**given)


def _parameters(spec: Machine | Composite, entries: list[dict], source: SourceMap,
                findings: list[Finding]) -> tuple[Parameter, ...]:
    out: dict[str, Parameter] = {}
    for index, raw in enumerate(entries):
        at = f"/parameters/{index}"
        try:
            paths = expand(spec, raw["path"])
        except PathError as exc:
            findings.append(error(f"parameter {quote(raw['path'])}: {exc}", "search.unknown-path",
                                  locate(source, f"{at}/path")))
            continue
        for path in paths:
            if path in out:
                findings.append(error(f"parameter {quote(path)} is searched twice", "search.duplicate-path",
                                      locate(source, f"{at}/path")))
                continue
            parameter = _parameter(spec, path, raw, source, at, findings)
            if parameter is not None:
                out[path] = parameter
    if len(out) > L.MAX_PARAMETERS:
        findings.append(error(f"the parameters name {len(out)} numbers; at most {L.MAX_PARAMETERS}",
                              "search.too-many-parameters", locate(source, "/parameters")))
    return tuple(out.values())




def _parameter(spec, path: str, raw: dict, source: SourceMap, at: str, findings: list[Finding]):
    """One resolved parameter, or None with a finding saying what is wrong with its bounds."""
    start = value_at(spec, path)
    scale = Scale(raw["scale"]) if "scale" in raw else default_scale(path)
    floor, ceiling = limits_of(path)
    name = quote(path)

    def bad(message: str, key: str) -> None:
        findings.append(error(f"parameter {name}: {message}", "search.bounds", locate(source, f"{at}/{key}")))

    if "low" in raw:
        low, high = float(raw["low"]), float(raw["high"])
        for key, value in (("low", low), ("high", high)):
            if not floor <= value <= ceiling:
                bad(f"{key} {value:g} is outside the bounds of its kind, {floor:g} to {ceiling:g}", key)
                return None
    elif "range" in raw or (scale is Scale.LOG and "spread" not in raw):
        if scale is not Scale.LOG:
            bad("'range' is a factor, for a log-scaled parameter; give 'spread' or low and high", "range")
            return None
        factor = float(raw.get("range", DEFAULT_RANGE))
        low, high = max(start / factor, floor), min(start * factor, ceiling)
    elif "spread" in raw:
        low, high = max(start - raw["spread"], floor), min(start + raw["spread"], ceiling)
    else:
        bad("give its bounds: low and high, or spread", "path")
        return None
    if scale is Scale.LOG and not (low > 0 and start > 0):
        bad(f"a log scale needs positive values (start {start:g}, low {low:g}); a factor of 0 stays 0",
            "path")
        return None
    if not (low < high and low <= start <= high) or not math.isfinite(start):
        bad(f"the machine's value {start:g} must lie within low {low:g} < high {high:g}",
            "low" if "low" in raw else "path")
        return None
    return Parameter(path, start, low, high, scale)


def _terms(raw: dict, source: SourceMap, findings: list[Finding]) -> tuple[Term, ...]:
    out = []
    # only the schema's terms: an unknown key (a finding already) is ignored, whatever it holds
    for name, value in ((k, v) for k, v in raw.items() if k in TERMS):
        entry = value if isinstance(value, dict) else {"weight": value}
        if name == "speed" and "target" not in entry:
            findings.append(error("term 'speed' needs its target [m/s], the mean speed to reach: "
                                  "speed: {weight: 200, target: 1.0}", "search.speed-target",
                                  locate(source, f"/objective/{name}")))
            continue
        out.append(Term(name, float(entry["weight"]), target=entry.get("target"),
                        allowance=float(entry.get("allowance", DRIFT_ALLOWANCE))))
    return tuple(out)

