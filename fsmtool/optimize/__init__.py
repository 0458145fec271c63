"""Gain search: objectives, the course project's random local search and CMA-ES, with checkpoints."""

from fsmtool.optimize.objective import Objective, Score
from fsmtool.optimize.search import Generation, SearchConfig, SearchState, search, start_state
from fsmtool.optimize.space import GainSpace

__all__ = [
    "GainSpace", "Generation", "Objective", "Score", "SearchConfig", "SearchState", "search", "start_state",
]
