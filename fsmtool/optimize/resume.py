"""A checkpoint read back for a resume is checked whole before the search's folder is touched.

Its size and the length of each of its lists are bounded by what this very search can write (its
parameters, population, scenarios), so that a million-entry list is refused in milliseconds rather than
parsed and schema-checked for seconds; after the schema, every part must agree with the search and
with the others (record numbers, term names, costs that are the weighted sums of their terms, the
history), so that nothing a resume then writes (history.csv, best.yaml, result.json, the plot) can
fail on what the checkpoint holds.
"""

from __future__ import annotations

import json
import math

from fsmtool.errors import FsmtoolError
from fsmtool.optimize.objective import NOT_FINITE
from fsmtool.spec import limits as L
from fsmtool.spec.search import TERMS

# A term is at most NOT_FINITE (a larger or non-finite value counts that much, objective.term_value), so a
# cost is at most every term at its largest weight: a checkpoint's larger cost was never written by a run.
MAX_COST = len(TERMS) * L.MAX_WEIGHT * NOT_FINITE
_NUMBER = -1.2345678901234567e-100  # the longest text a float has in JSON
_FIGURES = ("survived_s", "duration_s", "distance_m", "mean_speed_mps", "sum_abs_joint_velocity",
            "naturalness", "lateral_distance_m", "heading_drift_deg", "cost")
# The largest search within the limits (MAX_EVALUATIONS records of MAX_PARAMETERS values, a held-out
# check of MAX_SCENARIOS runs every one of MAX_GENERATIONS generations, every number 23 characters,
# indented) writes about 35 MiB; tests/test_checkpoint.py builds it.
MAX_SEARCH_CHECKPOINT_BYTES = 64 * 2**20  # [bytes]
MAX_KEYS = 64  # entries of any mapping of a checkpoint (the largest, a set's runs, holds MAX_SCENARIOS)
MAX_FILES = 256  # files a search reads: the search, machine, segments, scenarios, models
SLACK = 64 * 1024  # [bytes] for what the estimate below leaves out (long strings escaped, settings)


def _generations(population: int) -> int:
    """The most generations a checkpoint of this population holds (any --generations may resume it)."""
    return min(L.MAX_GENERATIONS, L.MAX_EVALUATIONS // population)


def _size(value) -> int:
    return len(json.dumps(value, indent=2))


def _step(wrap, item) -> int:
    """The bytes one more ``item`` adds to a list at the depth ``wrap`` puts it (indented as written)."""
    return _size(wrap([item, item])) - _size(wrap([item]))


def _evaluation(labels: list[str]) -> dict:
    # a run's figures, and room for as many more (a recorded run's gait figures)
    run = {"fell": False, **dict.fromkeys(_FIGURES, _NUMBER),
           "more": dict.fromkeys(map(str, range(32)), _NUMBER)}
    return {"cost": _NUMBER, "terms": dict.fromkeys(TERMS, _NUMBER), "runs": dict.fromkeys(labels, run)}


def size_limit(search, keys: list[str], files: list[dict], training: list[str], heldout: list[str]) -> int:
    """[bytes] the largest checkpoint this search writes (every number of the longest text), capped by the
    limit for any search: a larger file is refused before it is parsed."""
    dim, population = len(keys), search.population
    generations = _generations(population)
    records = min(L.MAX_EVALUATIONS, generations * population) + 1
    record = {"evaluation": records, "generation": generations, "cost": _NUMBER,
              "terms": dict.fromkeys(TERMS, _NUMBER), "falls": L.MAX_SCENARIOS, "values": [_NUMBER] * dim}
    entry = {"generation": generations, "evaluations": records, **dict.fromkeys(
        ("best_cost", "generation_best", "generation_median", "sigma"), _NUMBER)}
    check = {"generation": generations, "evaluations": records, "x": [_NUMBER] * dim,
             "evaluation": _evaluation(heldout)}
    fixed = {"files": files, "keys": keys, "search": search.name,
             "terms": [{"name": "naturalness", "weight": _NUMBER, "target": _NUMBER, "allowance": _NUMBER}
                       for _ in TERMS],
             "baseline": {"training": _evaluation(training), "heldout": _evaluation(heldout)},
             "state": {"best_x": [_NUMBER] * dim, "best_score": _evaluation(training),
                       "rng": {"state": {"state": 2**128 - 1, "inc": 2**128 - 1}, "uinteger": 2**32 - 1},
                       "cma": {"mean": [_NUMBER] * dim}}}
    total = (_size(fixed) + SLACK + records * _step(lambda x: {"records": x}, record)
             + generations * _step(lambda x: {"state": {"history": x}}, entry)
             + generations * _step(lambda x: {"state": {"cma": {"costs": x}}}, [_NUMBER] * population)
             + (generations * _step(lambda x: {"heldout": x}, check) if heldout else 0))
    return min(total, MAX_SEARCH_CHECKPOINT_BYTES)


def list_bounds(search, dimension: int) -> dict[tuple, int]:
    """The most entries each list of a checkpoint of this search holds, by its path ('*': any index)."""
    population = search.population
    generations = _generations(population)
    records = min(L.MAX_EVALUATIONS, generations * population) + 1
    return {("files",): MAX_FILES, ("keys",): dimension, ("terms",): len(TERMS),
            ("state", "best_x"): dimension, ("state", "cma", "costs"): generations,
            ("state", "cma", "costs", "*"): population, ("state", "cma", "mean"): dimension,
            ("state", "history"): generations, ("records",): records, ("records", "*", "values"): dimension,
            ("heldout",): generations, ("heldout", "*", "x"): dimension}


def check_lengths(raw, bounds: dict[tuple, int], path) -> None:
    """FsmtoolError at the first list longer than ``bounds`` allows (MAX_KEYS for a list not named there,
    the schema refuses it anyway) or mapping of more than MAX_KEYS keys: a look at the parsed JSON,
    top-down, before anything walks every entry."""
    stack = [((), raw)]
    while stack:
        where, node = stack.pop()
        if isinstance(node, dict):
            if len(node) > MAX_KEYS:
                raise FsmtoolError(f"checkpoint '{path}': {_dotted(where)} holds {len(node)} keys; a "
                                   f"checkpoint's mapping holds at most {MAX_KEYS}")
            stack.extend(((*where, k), v) for k, v in node.items())
        elif isinstance(node, list):
            shape = tuple("*" if isinstance(step, int) else step for step in where)
            bound = bounds.get(shape, MAX_KEYS)
            if len(node) > bound:
                raise FsmtoolError(f"checkpoint '{path}': {_dotted(where)} holds {len(node)} entries; this "
                                   f"search writes at most {bound}")
            stack.extend(((*where, i), v) for i, v in enumerate(node))
        if len(where) > 12:  # a checkpoint is 8 levels deep
            raise FsmtoolError(f"checkpoint '{path}': nested deeper than a checkpoint is")


def _dotted(where: tuple) -> str:
    from fsmtool.findings import quote

    text = "".join(f"[{s}]" if isinstance(s, int) else f".{s}" for s in where).lstrip(".")
    return quote(text) if text else "the file"


def check_run(run, search, dimension: int, training: list[str], heldout: list[str], path) -> None:
    """FsmtoolError naming the first part of checked checkpoint data (a RunState) that disagrees with
    the search or with another part: what a run of this search cannot have written."""
    state, population = run.search, search.population

    def bad(message: str) -> None:
        raise FsmtoolError(f"checkpoint '{path}': {message}; it was edited, or is of another search")

    names = [t["name"] for t in run.terms]
    if len(set(names)) != len(names):
        bad(f"'terms' names a term twice ({', '.join(names)})")
    weights = {t["name"]: t["weight"] for t in run.terms}
    summed = search.quantile is None  # a mean's cost is its terms' weighted sum; a quantile's is not
    if state.evaluations != 1 + state.generation * population:
        bad(f"{state.evaluations} evaluations are not 1 + {state.generation} generations x population "
            f"{population}")
    for i, record in enumerate(run.records):
        where = f"'records[{i}]'"
        generation = 0 if i == 0 else (i - 1) // population + 1
        if record["evaluation"] != i + 1 or record["generation"] != generation:
            bad(f"{where} is evaluation {record['evaluation']} of generation {record['generation']}, in "
                f"its place evaluation {i + 1} of generation {generation}")
        if len(record["values"]) != dimension:
            bad(f"{where} has {len(record['values'])} values; the search has {dimension} parameters")
        if record["falls"] > len(training):
            bad(f"{where} has {record['falls']} falls in {len(training)} training scenario(s)")
        _check_cost(bad, where, record, weights, summed)
    evaluations = [("'baseline.training'", run.baseline["training"], training),
                   ("'state.best_score'", state.best_score, training)]
    if (run.baseline["heldout"] is None) != (not heldout):
        bad(f"'baseline.heldout' is {'absent' if heldout else 'given'}; the search has {len(heldout)} "
            "held-out scenario(s)")
    if heldout:
        evaluations.append(("'baseline.heldout'", run.baseline["heldout"], heldout))
    elif run.heldout:
        bad("'heldout' holds checks; the search has no held-out scenario")
    for i, check in enumerate(run.heldout):
        if len(check["x"]) != dimension or check["generation"] > state.generation:
            bad(f"'heldout[{i}]' is a point of {len(check['x'])} values at generation {check['generation']}")
        evaluations.append((f"'heldout[{i}].evaluation'", check["evaluation"], heldout))
    for where, evaluation, labels in evaluations:
        if sorted(evaluation["runs"]) != sorted(labels):
            bad(f"{where} holds runs of {len(evaluation['runs'])} scenario(s), not of the search's "
                f"{len(labels)}")
        _check_cost(bad, where, evaluation, weights, summed)
        for figures in evaluation["runs"].values():
            if figures["cost"] > MAX_COST:
                bad(f"{where} costs {figures['cost']!r} on one scenario; a cost is at most {MAX_COST:g}")
    _check_state(bad, run, population)


def _check_cost(bad, where: str, scored: dict, weights: dict, summed: bool = True) -> None:
    """A record's or evaluation's cost: within MAX_COST, of exactly the search's terms, and (``summed``:
    a mean over the scenarios) their weighted sum."""
    if sorted(scored["terms"]) != sorted(weights):
        bad(f"{where} has the terms {sorted(scored['terms'])}, the search {sorted(weights)}")
    cost = scored["cost"]
    if cost > MAX_COST:
        bad(f"{where} costs {cost!r}; a cost is at most {MAX_COST:g}")
    total = sum(weights[name] * value for name, value in scored["terms"].items())
    if summed and not math.isclose(cost, total, rel_tol=1e-9, abs_tol=1e-9):
        bad(f"{where} costs {cost!r}, its terms weighted add up to {total!r}")


def _check_state(bad, run, population: int) -> None:
    """The search state against its own history and the records."""
    state = run.search
    for i, entry in enumerate(state.history):
        if entry["generation"] != i + 1 or entry["evaluations"] != 1 + (i + 1) * population:
            bad(f"'state.history[{i}]' is generation {entry['generation']} after {entry['evaluations']} "
                f"evaluations, in its place generation {i + 1} after {1 + (i + 1) * population}")
        if max(entry["best_cost"], entry["generation_best"], entry["generation_median"]) > MAX_COST:
            bad(f"'state.history[{i}]' holds a cost above {MAX_COST:g}")
    lowest = min(r["cost"] for r in run.records)
    if state.best_cost != lowest or state.best_score["cost"] != lowest:
        bad(f"'state.best_cost' is {state.best_cost!r}, the lowest cost of the records {lowest!r}")
    if state.history and state.history[-1]["best_cost"] != state.best_cost:
        bad(f"'state.history' ends at best cost {state.history[-1]['best_cost']!r}, 'state.best_cost' is "
            f"{state.best_cost!r}")
    if state.cma and len(state.cma["mean"]) != len(state.best_x):
        bad(f"'state.cma.mean' has {len(state.cma['mean'])} values, 'state.best_x' {len(state.best_x)}")
    if not state.cma and state.generation and not L.MAX_SIGMA >= state.sigma > 0:
        bad(f"'state.sigma' is {state.sigma!r}; the local search's step is at most {L.MAX_SIGMA:g}")
