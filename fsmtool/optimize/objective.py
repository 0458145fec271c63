"""What a search minimises: named terms with weights (the course project's measure among them); by default
the effort measure guarded against falls and stalls."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.sim.metrics import SimResult

# Weights that make the guards dominate: any fall costs more than any effort saving, and so does
# walking slower than asked. (Optimising effort alone makes winners fall or walk in place.)
FALL_WEIGHT = 1000.0  # [-] per fraction of the run not survived
SPEED_WEIGHT = 200.0  # [s/m] per m/s below the minimum speed
DRIFT_WEIGHT = 200.0  # [1/m] per metre of drift beyond the allowance, for machines that stay put
DRIFT_ALLOWANCE = 0.1  # [m]


# -- the objective: named terms with weights ----------------------------------------------------------
# What each term measures, per evaluation run, and its unit (docs/optimize.md).
TERM_UNITS = {"seed": "rad", "fall": "-", "speed": "m/s", "distance": "m", "effort": "rad/s",
              "naturalness": "-", "lateral": "m", "heading": "deg",
              # walking like a human (fsmtool/analysis/walk_terms.py, after its WARMUP_S)
              "tracking": "deg", "cadence": "steps/min", "toe_off": "%", "double_support": "%",
              "push_off": "deg", "strike_knee": "deg", "work": "J/(kg m)", "angular_momentum": "kg m^2/s",
              "torso": "deg", "bounce": "m/s^2"}
# The terms computed from a recording of the run: a search with one records its runs (docs/optimize.md).
WALK_TERMS = ("tracking", "cadence", "toe_off", "double_support", "push_off", "strike_knee", "work",
              "angular_momentum", "torso", "bounce")
RECORDED_TERMS = ("naturalness", *WALK_TERMS)
SPATIAL_FIGURES = ("lateral_distance_m", "heading_drift_deg")  # metrics of a 3D body's runs
# A term that came out nan, inf or larger (a blown-up run) counts this much, never nan: so a cost is
# bounded (fsmtool/optimize/resume.py MAX_COST) and every figure of a search is finite.
NOT_FINITE = 1e6
STAND_SPEED = 0.2  # [m/s] a start slower than this on average is a stand: it must keep standing
SPEED_SHARE = 0.9  # [-] the default target: 90 % of the start's own speed (only from a start that stays up)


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


def term_value(term, run: dict, duration: float) -> float:
    """The value of ``term`` (fsmtool.spec.search.Term) for one run's figures, before its weight."""
    survived = max(run["survived_s"], 1e-6)
    if term.name == "seed":  # the course project's measure, unchanged: sum |joint angular velocity|
        value = run["sum_abs_joint_velocity"]
    elif term.name == "effort":  # the same per second survived: a fall does not make it smaller
        value = run["sum_abs_joint_velocity"] / survived
    elif term.name == "fall":
        value = 1.0 - min(run["survived_s"] / duration, 1.0) if run["fell"] else 0.0
    elif term.name == "speed":
        value = max(0.0, term.target - run["mean_speed_mps"])
    elif term.name == "distance":
        value = max(0.0, abs(run["distance_m"]) - term.allowance)
    elif term.name == "lateral":  # a 3D body's sideways travel of the centre of mass, either way
        value = abs(run.get("lateral_distance_m", 0.0))
    elif term.name == "heading":  # a 3D body's heading at the end against its start, either way
        value = abs(run.get("heading_drift_deg", 0.0))
    elif term.name == "naturalness" and "naturalness" in run:  # 0: like the normative human curves
        value = 1.0 - run["naturalness"]
    elif term.name in WALK_TERMS and "gait" in run:
        value = walk_term(term.name, run["gait"])
    else:
        from fsmtool.errors import FsmtoolError

        raise FsmtoolError(f"term {term.name!r} cannot be computed by this fsmtool (see docs/optimize.md)")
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


def evaluate_terms(terms, runs: dict[str, dict], duration: float) -> Evaluation:
    """cost = mean over the scenarios of sum(weight * term); ``runs``: scenario -> figures."""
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
    return Evaluation(float(np.mean(costs)) if costs else 0.0,
                      {k: float(np.mean(v)) for k, v in values.items()}, per_scenario)


# How a search file states a speed target (a quick run says --min-speed instead).
ASK_TARGET = "state the speed to reach (objective: speed: {weight: 200, target: MPS} in a search file)"


def default_terms(baseline_runs: dict[str, dict], gait: bool, target: float | None = None,
                  ask: str = ASK_TARGET) -> tuple:
    """The default objective as terms: effort + 1000 fall + 200 speed (or drift) shortfall.

    The speed target is ``target`` when given, else 90 % of the start's mean speed; from a start that
    falls (its speed says nothing) a gait needs a stated target: UsageError saying so, and ``ask`` how.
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
