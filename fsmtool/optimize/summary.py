"""What a search found, as data: result.json (baseline and best on both sets, the changed parameters)
and the description best.yaml carries."""

from __future__ import annotations

import numpy as np

from fsmtool.optimize.engine import RunState, SearchRun, labels


def figures_of(evaluation: dict | None) -> dict | None:
    """cost, each term, falls of runs and mean speed of an Evaluation's dict."""
    if not evaluation:
        return None
    runs = evaluation["runs"].values()
    return {"cost": evaluation["cost"], "terms": evaluation["terms"],
            "falls": sum(bool(r["fell"]) for r in runs), "runs": len(runs),
            "mean_speed_mps": float(np.mean([r["mean_speed_mps"] for r in runs])) if runs else 0.0}


def changes(run: SearchRun, best_x) -> list[dict]:
    """The parameters whose value the search changed: before and after."""
    after = run.space.describe(best_x)
    return [{"parameter": p.path, "before": p.start, "after": after[p.path]}
            for p in run.space.parameters if after[p.path] != p.start]


def result_of(run: SearchRun, state: RunState, best_machine: str, flags: dict | None = None) -> dict:
    """result.json; ``flags`` (quick.flags_of) for a quick run of a machine file, None for a search file."""
    search, best = run.search, state.search
    last = state.heldout[-1] if state.heldout else None
    heldout = last["evaluation"] if last and last["x"] == best.best_x else None  # of this very best
    per_set = {}
    for which, refs, base, top in (("training", search.training, state.baseline["training"], best.best_score),
                                   ("heldout", search.heldout, state.baseline["heldout"], heldout)):
        if base and top:
            per_set[which] = [{"label": label, "baseline": base["runs"][label], "best": top["runs"][label]}
                              for label in labels(refs)]
    return {"search": search.name, "machine": search.machine.name, "best_machine": best_machine,
            "flags": flags, "method": search.method, "seed": search.seed, "duration": search.duration,
            "evaluations": best.evaluations,
            "generations": best.generation, "terms": state.terms,
            "baseline": {"training": figures_of(state.baseline["training"]),
                         "heldout": figures_of(state.baseline["heldout"])},
            "best": {"training": figures_of(best.best_score), "heldout": figures_of(heldout)},
            "changes": changes(run, best.best_x), "scenarios": per_set,
            "heldout_history": [{"generation": h["generation"], "evaluations": h["evaluations"],
                                 **figures_of(h["evaluation"])} for h in state.heldout]}


def description_of(original: str, result: dict) -> str:
    """The original's first sentence, then what the search measured (old figures are not kept)."""
    first = original.split(". ")[0].strip().rstrip(".")
    how = f"search '{result['search']}', " if result.get("flags") is None else ""
    parts = [f"{first}." if first else "",
             f"Found by fsmtool optimize ({how}{result['method']}, {result['evaluations']} evaluations of "
             f"{result['duration']:g} s, seed {result['seed']}) from '{result['machine']}'."]
    for which in ("training", "heldout"):
        base, best = result["baseline"][which], result["best"][which]
        if base and best:
            names = ", ".join(s["label"] for s in result["scenarios"][which])
            parts.append(f"{which.capitalize()} set ({names}): cost {base['cost']:.4g} -> "
                         f"{best['cost']:.4g}, falls {base['falls']}/{base['runs']} -> "
                         f"{best['falls']}/{best['runs']}, mean speed "
                         f"{base['mean_speed_mps']:.2f} -> {best['mean_speed_mps']:.2f} m/s.")
    return " ".join(p for p in parts if p)
