"""A search file's search: every candidate on every training scenario, the best re-run on held-out ones.

It drives the loop of search.py (local search or CMA-ES, resumable from plain numbers) with an evaluator
that sends one batch per training scenario to a backend (backend.py) and scores the figures with the
search's terms (objective.py). Every evaluation is kept as a record (parameters, each term, cost), and
the best so far is re-run on the held-out set every ``holdout_every`` generations and at the end. The
whole RunState is plain data: the caller checkpoints it after every generation.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np

from fsmtool.optimize.backend import BatchTask
from fsmtool.optimize.objective import ASK_TARGET, Evaluation, default_terms, evaluate_terms
from fsmtool.optimize.search import SearchConfig, SearchState, search
from fsmtool.optimize.space import ParamSpace
from fsmtool.spec.composite import Composite
from fsmtool.spec.machine import Exit
from fsmtool.spec.search import Parameter, Search, Term
from fsmtool.spec.settings import RECORDED_TERMS


@dataclass
class RunState:
    """Everything a resume needs, as plain data (the checkpoint's ``state``, ``terms``, ...)."""

    search: SearchState
    terms: list[dict]  # the objective's terms as resolved at the start (a default target is fixed then)
    baseline: dict  # {"training": Evaluation dict, "heldout": Evaluation dict or None}
    records: list[dict] = field(default_factory=list)  # one per evaluation, the baseline first
    heldout: list[dict] = field(default_factory=list)  # the best so far on the held-out set, when checked


def parameters_of(search: Search) -> tuple[Parameter, ...]:
    """The search's parameters; none given: every default gain within a factor of 4 (a quick run's)."""
    if search.parameters or isinstance(search.machine, Composite):
        return search.parameters
    from fsmtool.optimize.quick import gain_parameters

    return gain_parameters(search.machine)


def is_gait(spec) -> bool:
    """Whether the spec moves on its own (a state that ends): its default target is a speed, not a stand."""
    machines = [s.machine for s in spec.segments] if isinstance(spec, Composite) else [spec]
    return any(state.exit is not Exit.NEVER for m in machines for state in m.states)


HELD_OUT_STREAM = 2**31 - 1  # the held-out set's draws: a stream no generation index reaches


def drawn(refs, seed: int, stream: int) -> list:
    """``refs`` with each drawn entry made into its scenarios: draw k of entry i from the seed sequence
    (seed, stream, i, k); ``stream`` is the generation (0: the start) or HELD_OUT_STREAM."""
    from fsmtool.spec.search import ScenarioDraw, ScenarioRef

    out = []
    for index, ref in enumerate(refs):
        if not isinstance(ref, ScenarioDraw):
            out.append(ref)
            continue
        for k in range(ref.count):
            name = f"{ref.path}#{k + 1}"
            out.append(ScenarioRef(name, ref.distribution.draw((seed, stream, index, k), name)))
    return out


def _named_draws(draw) -> list:
    """Stand-ins named as ``drawn`` names the draws of ``draw`` (labels need the names only)."""
    from fsmtool.spec.scenario import Scenario
    from fsmtool.spec.search import ScenarioRef

    return [ScenarioRef(f"{draw.path}#{k + 1}", Scenario()) for k in range(draw.count)]


def _check_draws(search) -> None:
    """UsageError for drawn pushes from the side on a planar body (it has no sideways freedom)."""
    from fsmtool.body import body_of
    from fsmtool.errors import UsageError
    from fsmtool.perturb.draws import PushDistribution
    from fsmtool.spec.search import ScenarioDraw

    sideways = [ref.path for ref in (*search.training, *search.heldout) if isinstance(ref, ScenarioDraw)
                and isinstance(ref.distribution, PushDistribution) and ref.distribution.directions > 2]
    if sideways and not body_of(search.machine).binding.spatial:
        raise UsageError(f"drawn pushes {', '.join(sideways)} come from the side (directions > 2) but the "
                         "machine's model is planar; give directions: 1 or 2")


def labels(refs) -> list[str]:
    """One key per scenario of a set: its path as written (a drawn entry's k-th draw: ``courses[0]#k``, the
    same names every generation), made unique."""
    from fsmtool.spec.search import ScenarioDraw

    out: list[str] = []
    refs = [r for ref in refs for r in (_named_draws(ref) if isinstance(ref, ScenarioDraw) else (ref,))]
    for ref in refs:
        label, n = ref.path, 2
        while label in out:
            label, n = f"{ref.path}#{n}", n + 1
        out.append(label)
    return out


class SearchRun:
    """One search: its space, config and backend; ``start()`` then ``generations(state)``."""

    def __init__(self, search: Search, backend, control_dt: float | None = None, target: float | None = None,
                 ask: str = ASK_TARGET):
        # target [m/s]: the default objective's speed target (a quick run's --min-speed); ask: how to give
        # one, when the start falls and has none
        self.search, self.backend, self.control_dt = search, backend, control_dt
        self.target, self.ask = target, ask
        self.space = ParamSpace.of(search.machine, parameters_of(search))
        self.config = SearchConfig(search.method, search.generations, search.population, search.sigma,
                                   search.duration, search.seed, control_dt)
        self.heldout = drawn(search.heldout, search.seed, HELD_OUT_STREAM)  # drawn once, never trained on
        _check_draws(search)

    def training(self, generation: int) -> list:
        """The training set of ``generation`` (0: the start's): its drawn entries drawn afresh."""
        return drawn(self.search.training, self.search.seed, generation)

    def run_set(self, points: np.ndarray, refs) -> list[dict[str, dict]]:
        """The figures of every point on every scenario of ``refs``: [{label: figures}] per point."""
        natural = any(t.name in RECORDED_TERMS for t in self.search.terms)
        tasks = [BatchTask(self.space, np.asarray(points, float), ref.scenario, self.search.duration,
                           self.search.seed, self.control_dt, natural) for ref in refs]
        results = self.backend.map(tasks)
        names = labels(refs)
        return [{name: result[i] for name, result in zip(names, results, strict=True)}
                for i in range(len(points))]

    def score_set(self, points: np.ndarray, refs, terms: tuple[Term, ...]) -> list[Evaluation]:
        return [evaluate_terms(terms, runs, self.search.duration, self.search.quantile)
                for runs in self.run_set(points, refs)]

    def start(self) -> RunState:
        """The start's score on both sets (the terms fixed from it when defaulted); evaluation 1."""
        zero = np.zeros((1, self.space.dimension))
        [runs] = self.run_set(zero, self.training(0))
        terms = self.search.terms or default_terms(runs, is_gait(self.search.machine), self.target,
                                                        self.ask)
        training = evaluate_terms(terms, runs, self.search.duration, self.search.quantile)
        heldout = self.score_set(zero, self.heldout, terms)[0] if self.heldout else None
        state = SearchState(best_x=[0.0] * self.space.dimension, best_cost=training.cost,
                            best_score=training.to_dict(), sigma=self.search.sigma, evaluations=1)
        run = RunState(state, [term_dict(t) for t in terms],
                       {"training": training.to_dict(), "heldout": heldout and heldout.to_dict()})
        run.records.append(self.record(0, 1, zero[0], training))
        return run

    def record(self, generation: int, evaluation: int, x, score: Evaluation) -> dict:
        return {"evaluation": evaluation, "generation": generation, "cost": score.cost,
                "terms": dict(score.terms), "falls": score.falls,
                "values": [float(v) for v in self.space.values(x)]}

    def generations(self, run: RunState) -> Iterator[tuple[object, RunState]]:
        """Each generation to come, with the RunState after it (records and held-out checks added)."""
        terms = tuple(Term(**t) for t in run.terms)

        def evaluator(points):
            # the generation about to be scored (search() counts it once its scores are in)
            return self.score_set(points, self.training(run.search.generation + 1), terms)

        for generation in search(self.space, self.config, run.search, evaluator=evaluator,
                                 score_class=_evaluation):
            first = generation.state.evaluations - len(generation.points) + 1
            for i, (x, score) in enumerate(zip(generation.points, generation.scores, strict=True)):
                run.records.append(self.record(generation.index, first + i, x, score))
            if self.heldout and (generation.index % self.search.holdout_every == 0
                                        or generation.index == self.config.generations):
                self.check_heldout(run, terms)
            yield generation, run

    def check_heldout(self, run: RunState, terms) -> None:
        """Re-run the best so far on the held-out set (reused when it has not changed since)."""
        state = run.search
        last = run.heldout[-1] if run.heldout else None
        if last is not None and last["x"] == state.best_x:
            score = last["evaluation"]
        else:
            score = self.score_set(np.array([state.best_x]), self.heldout, terms)[0].to_dict()
        run.heldout.append({"generation": state.generation, "evaluations": state.evaluations,
                            "x": list(state.best_x), "evaluation": score})


def _evaluation(**raw) -> Evaluation:
    return Evaluation(raw["cost"], raw["terms"], raw["runs"])


def term_dict(term: Term) -> dict:
    return {"name": term.name, "weight": term.weight, "target": term.target, "allowance": term.allowance}
