"""The search: parameters by path, objectives as terms, local search and CMA-ES, resumable checkpoints."""

from fsmtool.optimize.search import Generation, SearchConfig, SearchState, search
from fsmtool.optimize.space import ParamSpace

__all__ = ["Generation", "ParamSpace", "SearchConfig", "SearchState", "search"]
