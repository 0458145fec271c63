"""A search's defaults and the objective's terms as declared: the one home of the loader, engine and CLI.

Stdlib only, like the rest of fsmtool.spec: `fsmtool validate` reads it without numpy. How each term is
computed from a run is fsmtool/optimize/objective.py's (``VALUES``, one entry per term declared here);
schemas/search.schema.json and docs/optimize.md repeat the names and units, and tests/test_limits.py and
tests/test_walk_terms.py hold them to this module.
"""

from __future__ import annotations

from dataclasses import dataclass

DEFAULT_RANGE = 4.0  # [-] a log-scaled parameter without bounds (a gain): within [k0 / 4, 4 k0]
METHODS = ("local", "cma")  # the course project's random local search (the default), CMA-ES
# A search's settings where neither the search file nor the command line states them.
DEFAULTS = {
    "method": METHODS[0],
    "generations": 20,
    "population": 16,  # [candidates per generation] one batch per scenario
    "sigma": 0.3,  # [search units] the initial step; in log-gain units about +-35 %
    "duration": 10.0,  # [s] each evaluation run
    "seed": 0,
    "holdout_every": 5,  # [generations] between held-out checks of the best so far
}
# [m] the drift a stand's `distance` term forgives: a search file's default and the default objective's
DRIFT_ALLOWANCE = 0.1
# [-] the default objective's speed target (no --min-speed, no stated target): this share of the start's
# own mean speed, from a start that stays up
SPEED_SHARE = 0.9

# Where a term's value comes from: the run's plain figures, the recorded run's gait analysis
# (naturalness), or the recorded run's walk figures after WARMUP_S (fsmtool/analysis/walk_terms.py).
FIGURES, RECORDING, WALK = "figures", "recording", "walk"


@dataclass(frozen=True)
class TermKind:
    """One term of the objective as a search file names it, the unit of its value and what it needs."""

    name: str
    unit: str
    source: str = FIGURES  # FIGURES, RECORDING or WALK: the latter two make a search record its runs


# Every term, in the order checkpoints and reports list them (docs/optimize.md says what each measures).
TERM_KINDS = (
    TermKind("seed", "rad"), TermKind("fall", "-"), TermKind("speed", "m/s"), TermKind("distance", "m"),
    TermKind("effort", "rad/s"), TermKind("naturalness", "-", RECORDING), TermKind("lateral", "m"),
    TermKind("heading", "deg"), TermKind("tracking", "deg", WALK), TermKind("cadence", "steps/min", WALK),
    TermKind("toe_off", "%", WALK), TermKind("double_support", "%", WALK), TermKind("push_off", "deg", WALK),
    TermKind("strike_knee", "deg", WALK), TermKind("work", "J/(kg m)", WALK),
    TermKind("angular_momentum", "kg m^2/s", WALK), TermKind("torso", "deg", WALK),
    TermKind("bounce", "m/s^2", WALK),
)
TERMS = tuple(kind.name for kind in TERM_KINDS)
TERM_UNITS = {kind.name: kind.unit for kind in TERM_KINDS}
WALK_TERMS = tuple(kind.name for kind in TERM_KINDS if kind.source == WALK)
RECORDED_TERMS = tuple(kind.name for kind in TERM_KINDS if kind.source != FIGURES)
