"""The search loop: batches of candidate points evaluated together, one generation at a time.

`local` is the course project's method (random local search from the best known configuration, kept
if it does better), with a step size that adapts to success; `cma` is CMA-ES (the `cma` package).
Every generation is yielded with a resumable SearchState of plain numbers, so the caller can checkpoint
it as JSON: no work is lost to an interruption, and no code is ever loaded from a checkpoint.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np

from fsmtool.errors import FsmtoolError, UsageError
from fsmtool.spec.limits import MAX_DURATION, MAX_GENERATIONS, MAX_POPULATION, MAX_SEED, MAX_SIGMA
from fsmtool.spec.settings import DEFAULTS, METHODS

SUCCESS_GROWTH, FAILURE_SHRINK, MIN_SIGMA = 1.25, 0.85, 0.02  # local search step-size rule


@dataclass(frozen=True)
class SearchConfig:
    """How to search."""

    method: str = DEFAULTS["method"]
    generations: int = DEFAULTS["generations"]
    population: int = DEFAULTS["population"]  # candidates per generation, simulated as one batch
    sigma: float = DEFAULTS["sigma"]  # [search units] initial step
    duration: float = DEFAULTS["duration"]  # [s] each evaluation run
    seed: int = DEFAULTS["seed"]
    control_dt: float | None = None  # [s]
    scenario: object | None = None  # a Scenario every candidate runs in (pushes, terrain); None: flat

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise FsmtoolError(f"unknown method {self.method!r}; available: {', '.join(METHODS)}")
        for name, high in (("generations", MAX_GENERATIONS), ("population", MAX_POPULATION),
                           ("seed", MAX_SEED)):
            value, low = getattr(self, name), 0 if name == "seed" else 1
            if not isinstance(value, int) or not low <= value <= high:
                raise FsmtoolError(f"{name} must be an integer from {low} to {high}, got {value!r}")
        for name, high in (("sigma", MAX_SIGMA), ("duration", MAX_DURATION)):
            value = getattr(self, name)
            if not isinstance(value, int | float) or not (math.isfinite(value) and 0 < value <= high):
                raise FsmtoolError(f"{name} must be a number > 0 and <= {high:g}, got {value!r}")


@dataclass
class SearchState:
    """Everything needed to resume, as plain numbers: the best point, the step, the random state, history.

    ``rng`` is the local search's numpy PCG64 state (plain integers). ``cma`` holds the costs told to
    CMA-ES each generation and the mean they led to: resuming builds a new optimiser from the seed and
    replays them (CMA-ES's sampling is deterministic given its seed), then checks it reached that mean.
    """

    generation: int = 0
    evaluations: int = 0
    best_x: list[float] = field(default_factory=list)
    best_cost: float = float("inf")
    best_score: dict = field(default_factory=dict)
    sigma: float = 0.3
    rng: dict = field(default_factory=dict)
    cma: dict = field(default_factory=dict)  # {"costs": [[cost per candidate] per generation], "mean": [...]}
    history: list[dict] = field(default_factory=list)

    def to_dict(self) -> dict:
        return dict(self.__dict__)

    @classmethod
    def from_dict(cls, raw: dict) -> SearchState:
        """The state of a checkpoint's ``state`` (already checked against its schema)."""
        return cls(**raw)


@dataclass(frozen=True)
class Generation:
    """What one generation did."""

    index: int
    costs: np.ndarray
    improved: bool
    state: SearchState
    best_score: object  # the score class's rebuilt best (engine: an Evaluation)
    points: np.ndarray | None = None  # (population, dimension) the candidates of this generation
    scores: list | None = None  # the score of each candidate


def simulate_points(space, points: np.ndarray, config: SearchConfig) -> list:
    """Simulate every point of (n, dim) of ``space`` as one batch; the SimResult of each (benchmarks).

    Every candidate meets the same pushes, balls and terrain: robustness is part of the score."""
    from fsmtool.sim.trial import Trial

    trial = Trial(space.machine, config.scenario, seed=config.seed, control_dt=config.control_dt,
                  duration=config.duration)
    return trial.run_specs([space.machine_at(x) for x in points]).sims


def search(space, config: SearchConfig, state: SearchState | None = None, *, evaluator,
           score_class) -> Iterator[Generation]:
    """Run generations until config.generations are done, yielding each (resuming from ``state``).

    ``evaluator(points) -> list of scores`` scores a generation (the
    engine's runs every candidate on every training scenario); a score has a ``cost`` and is kept as its
    ``to_dict()`` (or ``__dict__``), rebuilt by ``score_class``.
    """
    state = state or SearchState(best_x=[0.0] * space.dimension, sigma=config.sigma)
    rng, es = restore(space, config, state)
    while state.generation < config.generations:
        best = np.array(state.best_x)
        if es is not None:
            points = np.array(es.ask())
        else:
            steps = rng.standard_normal((config.population, space.dimension))
            points = space.clip(best + state.sigma * steps)
        scores = evaluator(points)
        costs = np.array([s.cost for s in scores])
        winner = int(np.argmin(costs))
        improved = bool(costs[winner] < state.best_cost)
        if improved:
            state.best_x = [float(v) for v in points[winner]]
            state.best_cost = float(costs[winner])
            state.best_score = _plain(scores[winner])
        if es is not None:
            es.tell(list(points), [float(c) for c in costs])
            state.sigma = float(es.sigma)
            told = state.cma.get("costs", [])
            state.cma = {"costs": [*told, [float(c) for c in costs]], "mean": [float(v) for v in es.mean]}
        else:
            grow = SUCCESS_GROWTH if improved else FAILURE_SHRINK
            state.sigma = min(MAX_SIGMA, max(MIN_SIGMA, state.sigma * grow))
            state.rng = rng.bit_generator.state
        state.generation += 1
        state.evaluations += len(points)
        state.history.append({"generation": state.generation, "evaluations": state.evaluations,
                              "best_cost": state.best_cost, "generation_best": float(costs[winner]),
                              "generation_median": float(np.median(costs)), "sigma": state.sigma})
        yield Generation(state.generation, costs, improved, state, score_class(**state.best_score), points,
                         scores)


def _plain(score) -> dict:
    return score.to_dict() if hasattr(score, "to_dict") else dict(score.__dict__)


def restore(space, config: SearchConfig, state: SearchState):
    """(rng, CMA-ES or None) as ``state`` left them; FsmtoolError naming the part that does not fit."""
    if len(state.best_x) != space.dimension:
        raise FsmtoolError(f"the search state has {len(state.best_x)} values, the search "
                           f"{space.dimension} parameters; it belongs to another search")
    rng = np.random.default_rng(config.seed)
    if state.rng:
        try:
            rng.bit_generator.state = state.rng
        except (TypeError, ValueError, KeyError) as exc:
            raise FsmtoolError(f"search state 'rng' is not a numpy PCG64 state: {exc}") from None
    return rng, _cma(space, config, state) if config.method == "cma" else None


def _cma(space, config: SearchConfig, state: SearchState):
    """A CMA-ES optimiser in the state ``state`` left it: built from the seed, its generations replayed."""
    told = state.cma.get("costs", [])
    if len(told) != state.generation:
        raise FsmtoolError(f"search state 'cma.costs' has {len(told)} generations, its 'generation' "
                           f"is {state.generation}")
    for index, costs in enumerate(told):  # checked before cma is imported (seconds: scipy, matplotlib)
        if len(costs) != config.population:
            raise FsmtoolError(f"search state 'cma.costs[{index}]' has {len(costs)} costs, the "
                               f"population is {config.population}")
    cma = require_cma()

    # Its own random generator (not numpy's global one, which anything may draw from): the same seed
    # gives the same samples in this process and in a resumed one.
    normal = np.random.default_rng(config.seed + 1).standard_normal
    options = {"popsize": config.population, "seed": float("nan"), "verbose": -9,
               "bounds": space.cma_bounds(), "randn": lambda lam, n: normal((lam, n))}
    es = cma.CMAEvolutionStrategy(np.zeros(space.dimension), config.sigma, options)
    for costs in told:
        es.tell(es.ask(), [float(c) for c in costs])
    if told and ([float(v) for v in es.mean] != state.cma.get("mean") or float(es.sigma) != state.sigma):
        raise FsmtoolError("search state 'cma' does not replay to its saved mean and step size: "
                           f"it was edited, or written by another version of cma (this is {cma.__version__})")
    return es


CMA_MISSING = "--method cma needs the cma package: pip install 'fsmtool[optimize]' (or pip install cma)"


def require_cma(*, import_it: bool = True):
    """The cma package, or a clear error naming the extra that installs it; ``import_it=False`` only looks
    (importing cma takes seconds: scipy and matplotlib)."""
    import importlib.util

    if importlib.util.find_spec("cma") is None:
        raise UsageError(CMA_MISSING)
    if not import_it:
        return None
    try:
        import cma
    except ImportError as exc:
        raise UsageError(f"{CMA_MISSING}: importing it failed ({exc})") from None
    return cma
