"""What a search minimises: named terms with weights (the course project's measure among them); by default
the effort measure guarded against falls and stalls."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.sim.metrics import SimResult
from fsmtool.spec.settings import DRIFT_ALLOWANCE, RECORDING, SPEED_SHARE, TERM_KINDS, WALK, WALK_TERMS

# Weights that make the guards dominate: any fall costs more than any effort saving, and so does
# walking slower than asked. (Optimising effort alone makes winners fall or walk in place.)
FALL_WEIGHT = 1000.0  # [-] per fraction of the run not survived
SPEED_WEIGHT = 200.0  # [s/m] per m/s below the minimum speed
DRIFT_WEIGHT = 200.0  # [1/m] per metre of drift beyond the allowance (DRIFT_ALLOWANCE), for a stand

# -- the objective: named terms with weights (declared, with units, in fsmtool/spec/settings.py) --------
KINDS = {kind.name: kind for kind in TERM_KINDS}
SPATIAL_FIGURES = ("lateral_distance_m", "heading_drift_deg")  # metrics of a 3D body's runs
# A term that came out nan, inf or larger (a blown-up run) counts this much, never nan: so a cost is
# bounded (fsmtool/optimize/resume.py MAX_COST) and every figure of a search is finite.
NOT_FINITE = 1e6
STAND_SPEED = 0.2  # [m/s] a start slower than this on average is a stand: it must keep standing


def figures(result: SimResult) -> dict:
    """The plain numbers of a run every term is computed from (what a backend sends back)."""
    survived = result.fall_time_s if result.fell else result.duration_s
    return {"fell": bool(result.fell), "survived_s": float(survived or 0.0),
            "duration_s": float(result.duration_s), "distance_m": float(result.distance_m),
            "mean_speed_mps": float(result.mean_speed_mps),
            "sum_abs_joint_velocity": float(result.sum_abs_joint_velocity),
            # a 3D body's sideways travel and heading drift (absent on a planar body: their terms are 0)
            **{key: float(getattr(result, key)) for key in SPATIAL_FIGURES
               if getattr(result, key) is not None}}


def _survived(run: dict) -> float:
    return max(run["survived_s"], 1e-6)  # [s] never 0: effort is per second survived


# How each declared term (fsmtool/spec/settings.py TERM_KINDS) is computed from one run's figures (see
# ``figures``; a recorded run's also hold "naturalness" and "gait"), ``term`` (its target, allowance) and
# the run's duration [s], before its weight.
VALUES = {
    # the course project's measure, unchanged: sum |joint angular velocity|
    "seed": lambda term, run, duration: run["sum_abs_joint_velocity"],
    "fall": lambda term, run, duration: 1.0 - min(run["survived_s"] / duration, 1.0) if run["fell"] else 0.0,
    "speed": lambda term, run, duration: max(0.0, term.target - run["mean_speed_mps"]),
    "distance": lambda term, run, duration: max(0.0, abs(run["distance_m"]) - term.allowance),
    # the same per second survived: a fall does not make it smaller
    "effort": lambda term, run, duration: run["sum_abs_joint_velocity"] / _survived(run),
    "naturalness": lambda term, run, duration: 1.0 - run["naturalness"],  # 0: like the normative curves
    # a 3D body's sideways travel of the centre of mass, and its heading at the end, either way
    "lateral": lambda term, run, duration: abs(run.get("lateral_distance_m", 0.0)),
    "heading": lambda term, run, duration: abs(run.get("heading_drift_deg", 0.0)),
    **{name: lambda term, run, duration: walk_term(term.name, run["gait"]) for name in WALK_TERMS},
}
# What a run's figures must hold for a term of each source (the recorded run's analyses)
NEEDS = {RECORDING: "naturalness", WALK: "gait"}


def term_value(term, run: dict, duration: float) -> float:
    """The value of ``term`` (fsmtool.spec.search.Term) for one run's figures, before its weight."""
    kind = KINDS.get(term.name)
    needed = NEEDS.get(kind.source) if kind is not None else None
    if kind is None or (needed is not None and needed not in run):
        from fsmtool.errors import FsmtoolError

        raise FsmtoolError(f"term {term.name!r} cannot be computed by this fsmtool (see docs/optimize.md)")
    value = VALUES[term.name](term, run, duration)
    return float(min(value, NOT_FINITE)) if np.isfinite(value) else NOT_FINITE


def walk_term(name: str, gait: dict) -> float:
    """A walking term's value from a run's walk figures (fsmtool.analysis.walk_terms.run_figures): the
    Gait Profile Score [deg], how far an event lies outside its human band, how far push-off or the knee at
    heel strike falls short of its bound [deg], or the figure itself (work, momentum, sway, bounce)."""
    from fsmtool.analysis import walk_terms as W

    if name == "tracking":
        return gait["gps"]
    if name in W.HUMAN_BANDS:
        return W.outside(gait[name], W.HUMAN_BANDS[name])
    if name == "push_off":  # plantarflexion (negative) at least PUSH_OFF_DEG in the push-off window
        return max(0.0, gait["push_off"] - W.PUSH_OFF_DEG)
    if name == "strike_knee":
        return max(0.0, gait["strike_knee"] - W.STRIKE_KNEE_DEG)
    return gait[name]


@dataclass(frozen=True)
class Evaluation:
    """A candidate's cost over a set of scenarios, each term's mean value, and the runs' figures."""

    cost: float
    terms: dict  # term name -> mean over the scenarios, before weighting
    runs: dict  # scenario -> figures (see ``figures``) and that scenario's cost

    def to_dict(self) -> dict:
        runs = {k: dict(v) for k, v in self.runs.items()}
        return {"cost": self.cost, "terms": dict(self.terms), "runs": runs}

    @property
    def falls(self) -> int:
        return sum(bool(r["fell"]) for r in self.runs.values())

    @property
    def mean_speed(self) -> float:
        return float(np.mean([r["mean_speed_mps"] for r in self.runs.values()])) if self.runs else 0.0


def evaluate_terms(terms, runs: dict[str, dict], duration: float,
                   quantile: float | None = None) -> Evaluation:
    """cost = mean (or the ``quantile``) over the scenarios of sum(weight * term); ``runs``: scenario ->
    figures. Each term's figure is its mean over the scenarios."""
    per_scenario = {}
    values: dict[str, list[float]] = {t.name: [] for t in terms}
    for scenario, run in runs.items():
        cost = 0.0
        for term in terms:
            value = term_value(term, run, duration)
            values[term.name].append(value)
            cost += term.weight * value
        # the walk figures feed the terms only: the terms keep them (a checkpoint stores the runs' figures)
        per_scenario[scenario] = {**{k: v for k, v in run.items() if k != "gait"}, "cost": float(cost)}
    costs = [r["cost"] for r in per_scenario.values()]
    summary = (np.mean(costs) if quantile is None else np.quantile(costs, quantile)) if costs else 0.0
    return Evaluation(float(summary),
                      {k: float(np.mean(v)) for k, v in values.items()}, per_scenario)


# How a search file states a speed target (a quick run says --min-speed instead).
ASK_TARGET = "state the speed to reach (objective: speed: {weight: 200, target: MPS} in a search file)"


def default_terms(baseline_runs: dict[str, dict], gait: bool, target: float | None = None,
                  ask: str = ASK_TARGET) -> tuple:
    """The default objective as terms: effort + 1000 fall + 200 speed (or drift) shortfall.

    The speed target is ``target`` when given, else SPEED_SHARE of the start's mean speed; from a start
    that falls (its speed says nothing) a gait needs a stated target: UsageError saying so, and ``ask`` how.
    """
    from fsmtool.errors import UsageError
    from fsmtool.spec.search import Term

    speed = float(np.mean([r["mean_speed_mps"] for r in baseline_runs.values()]))
    fell = any(r["fell"] for r in baseline_runs.values())
    base = (Term("effort", 1.0), Term("fall", FALL_WEIGHT))
    if target is not None:
        return (*base, Term("speed", SPEED_WEIGHT, target=float(target)))
    if fell and gait:
        raise UsageError(f"the starting machine falls (its mean speed {speed:.2f} m/s is no floor to keep): "
                         f"{ask}")
    if speed > STAND_SPEED and not fell:
        return (*base, Term("speed", SPEED_WEIGHT, target=SPEED_SHARE * speed))
    return (*base, Term("distance", DRIFT_WEIGHT, allowance=DRIFT_ALLOWANCE))
