"""The search loop: batches of candidate gains evaluated together, one generation at a time.

`local` is the course project's method (random local search from the best known configuration, kept
if it does better), with a step size that adapts to success; `cma` is CMA-ES (the `cma` package).
Every generation is yielded with a resumable SearchState, so the caller can checkpoint it: no work is
lost to an interruption.
"""

from __future__ import annotations

import base64
import pickle
from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np

from fsmtool.errors import FsmtoolError
from fsmtool.optimize.objective import Objective, Score
from fsmtool.optimize.space import GainSpace

METHODS = ("local", "cma")
SUCCESS_GROWTH, FAILURE_SHRINK, MIN_SIGMA = 1.25, 0.85, 0.02  # local search step-size rule


@dataclass(frozen=True)
class SearchConfig:
    """How to search."""

    method: str = "local"
    generations: int = 20
    population: int = 16  # candidates per generation, simulated as one batch
    sigma: float = 0.3  # initial step, in log-gain units (0.3: about +-35 %)
    duration: float = 10.0  # [s] each evaluation run
    seed: int = 0
    control_dt: float | None = None  # [s]
    scenario: object | None = None  # a Scenario every candidate runs in (pushes, terrain); None: flat

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise FsmtoolError(f"unknown method {self.method!r}; available: {', '.join(METHODS)}")
        for name in ("generations", "population"):
            if getattr(self, name) < 1:
                raise FsmtoolError(f"{name} must be at least 1, got {getattr(self, name)}")
        if not self.sigma > 0 or not self.duration > 0:
            raise FsmtoolError(f"sigma and duration must be > 0, got {self.sigma} and {self.duration}")


@dataclass
class SearchState:
    """Everything needed to resume: the best point so far, the step, the random state, the history."""

    generation: int = 0
    evaluations: int = 0
    best_x: list[float] = field(default_factory=list)
    best_cost: float = float("inf")
    best_score: dict = field(default_factory=dict)
    sigma: float = 0.3
    rng: dict = field(default_factory=dict)
    cma: str = ""  # base64 pickle of the CMA-ES object
    history: list[dict] = field(default_factory=list)

    def to_dict(self) -> dict:
        return dict(self.__dict__)

    @classmethod
    def from_dict(cls, raw: dict) -> SearchState:
        return cls(**raw)


@dataclass(frozen=True)
class Generation:
    """What one generation did."""

    index: int
    costs: np.ndarray
    improved: bool
    state: SearchState
    best_score: Score


def simulate_points(space: GainSpace, points: np.ndarray, config: SearchConfig, biped) -> list:
    """Simulate every point of (n, dim) as one batch; the SimResult of each."""
    from fsmtool.sim.params import BatchParams
    from fsmtool.sim.program import compile_program
    from fsmtool.sim.run import RunOptions, run_batch

    programs = [compile_program(space.machine_at(x)) for x in points]
    options = RunOptions(duration=config.duration, control_dt=config.control_dt, seed=config.seed)
    world = None
    if config.scenario is not None:
        from fsmtool.sim.world import World

        # every candidate meets the same pushes, balls and terrain: robustness is part of the score
        world = World(config.scenario, space.machine.model, config.duration)
        biped = world.biped
    return run_batch(programs[0], BatchParams.stack(programs), biped, options, world=world).sims


def evaluate(space: GainSpace, points: np.ndarray, objective: Objective, config: SearchConfig,
             biped) -> list[Score]:
    """Simulate every point of (n, dim) as one batch and score it."""
    return [objective.score(sim) for sim in simulate_points(space, points, config, biped)]


def start_state(space: GainSpace, baseline: Score, config: SearchConfig) -> SearchState:
    """A fresh search from the machine's own gains, whose score is the one to beat."""
    return SearchState(best_x=[0.0] * space.dimension, best_cost=baseline.cost,
                       best_score=baseline.__dict__, sigma=config.sigma, evaluations=1)


def search(space: GainSpace, objective: Objective, config: SearchConfig, biped,
           state: SearchState | None = None, evaluator=evaluate) -> Iterator[Generation]:
    """Run generations until config.generations are done, yielding each (resuming from ``state``).

    ``evaluator(space, points, objective, config, biped) -> list[Score]`` is the simulation by default.
    """
    state = state or SearchState(best_x=[0.0] * space.dimension, sigma=config.sigma)
    if len(state.best_x) != space.dimension:
        raise FsmtoolError(f"the search state has {len(state.best_x)} gains, the machine "
                           f"{space.dimension}; it belongs to another machine")
    rng = np.random.default_rng(config.seed)
    if state.rng:
        rng.bit_generator.state = state.rng
    es = _cma(space, config, state) if config.method == "cma" else None
    while state.generation < config.generations:
        best = np.array(state.best_x)
        if es is not None:
            points = np.array(es.ask())
        else:
            steps = rng.standard_normal((config.population, space.dimension))
            points = space.clip(best + state.sigma * steps)
        scores = evaluator(space, points, objective, config, biped)
        costs = np.array([s.cost for s in scores])
        winner = int(np.argmin(costs))
        improved = bool(costs[winner] < state.best_cost)
        if improved:
            state.best_x = [float(v) for v in points[winner]]
            state.best_cost = float(costs[winner])
            state.best_score = scores[winner].__dict__
        if es is not None:
            es.tell(list(points), list(costs))
            state.sigma = float(es.sigma)
            state.cma = base64.b64encode(es.pickle_dumps()).decode()
        else:
            grow = SUCCESS_GROWTH if improved else FAILURE_SHRINK
            state.sigma = max(MIN_SIGMA, state.sigma * grow)
        state.generation += 1
        state.evaluations += len(points)
        state.rng = rng.bit_generator.state
        state.history.append({"generation": state.generation, "evaluations": state.evaluations,
                              "best_cost": state.best_cost, "generation_best": float(costs[winner]),
                              "generation_median": float(np.median(costs)), "sigma": state.sigma})
        yield Generation(state.generation, costs, improved, state, Score(**state.best_score))


def _cma(space: GainSpace, config: SearchConfig, state: SearchState):
    import cma

    if state.cma:
        # The checkpoint is this tool's own file, written by the run being resumed.
        return pickle.loads(base64.b64decode(state.cma))
    options = {"popsize": config.population, "seed": config.seed + 1, "verbose": -9,
               "bounds": [-space.bound, space.bound]}
    return cma.CMAEvolutionStrategy(np.zeros(space.dimension), config.sigma, options)
