"""A search's report: progress.png (cost of every evaluation, best so far) and report.html (the changed
parameters before and after, baseline and best on the training and held-out sets)."""

from __future__ import annotations

import html
from pathlib import Path

from fsmtool.report.files import atomic, write_atomic

DPI = 100
PROGRESS = "progress.png"  # the search's plot, beside report.html, which shows it


def write_progress(path: Path, records: list[dict], heldout: list[dict]) -> Path:
    """progress.png: every evaluation's cost (log scale when it spans decades) and the best so far."""
    from matplotlib.figure import Figure

    x = [r["evaluation"] for r in records]
    cost = [r["cost"] for r in records]
    best, low = [], float("inf")
    for c in cost:
        low = min(low, c)
        best.append(low)
    fig = Figure(figsize=(8, 4))
    ax = fig.add_subplot(1, 1, 1)
    ax.scatter(x, cost, s=8, color="0.6", label="evaluation")
    ax.step(x, best, where="post", color="C0", label="best so far (training)")
    if heldout:
        ax.plot([h["evaluations"] for h in heldout], [h["evaluation"]["cost"] for h in heldout], "o-",
                color="C3", label="best so far on the held-out set")
    positive = [c for c in cost if c > 0]
    if positive and max(positive) > 100 * min(positive):
        ax.set_yscale("log")
    ax.set_xlabel("evaluation")
    ax.set_ylabel("cost")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right")
    fig.tight_layout()
    with atomic(path) as tmp:
        fig.savefig(tmp, dpi=DPI, format="png")
    return path


def _cell(value) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    return html.escape(str(value))


def _table(head: list[str], rows: list[list]) -> str:
    top = "".join(f"<th>{html.escape(h)}</th>" for h in head)
    body = "".join("<tr>" + "".join(f"<td>{_cell(v)}</td>" for v in row) + "</tr>" for row in rows)
    return f"<table><tr>{top}</tr>{body}</table>"


def comparison_rows(result: dict) -> list[list]:
    """Baseline and best on each set: cost, falls, mean speed and each term."""
    rows = []
    for which in ("training", "heldout"):
        base, best = result["baseline"].get(which), result["best"].get(which)
        if not base or not best:
            continue
        rows.append([which, "cost", base["cost"], best["cost"]])
        rows.append([which, "falls", f"{base['falls']}/{base['runs']}", f"{best['falls']}/{best['runs']}"])
        rows.append([which, "mean speed [m/s]", base["mean_speed_mps"], best["mean_speed_mps"]])
        rows += [[which, f"term {k}", v, best["terms"].get(k)] for k, v in base["terms"].items()]
    return rows


def write_report(path: Path, result: dict) -> Path:
    """report.html of a search (result.json's content, as tables, and progress.png)."""
    changes = [[c["parameter"], c["before"], c["after"]] for c in result["changes"]]
    scenarios = [[which, s["label"], s["baseline"]["fell"], s["best"]["fell"],
                  s["baseline"]["mean_speed_mps"], s["best"]["mean_speed_mps"]]
                 for which in ("training", "heldout") for s in result["scenarios"].get(which, [])]
    page = f"""<!doctype html>
<html><head><meta charset="utf-8"><title>search {html.escape(result['search'])}</title>
<style>body{{font-family:sans-serif;max-width:60em;margin:2em auto}}table{{border-collapse:collapse}}
td,th{{border:1px solid #ccc;padding:.2em .6em;text-align:right}}th{{background:#eee}}</style></head><body>
<h1>Search {html.escape(result['search'])}: {html.escape(result['machine'])} &rarr;
{html.escape(result['best_machine'])}</h1>
<p>{result['evaluations']} evaluations in {result['generations']} generations
({html.escape(result['method'])}, seed {result['seed']}); the best machine is <code>best.yaml</code>,
every evaluation in
<code>history.csv</code>.</p>
<h2>Baseline and best</h2>
{_table(["set", "figure", "baseline", "best"], comparison_rows(result))}
<h2>Per scenario</h2>
{_table(["set", "scenario", "baseline fell", "best fell", "baseline speed", "best speed"], scenarios)}
<h2>Changed parameters</h2>
{_table(["parameter", "before", "after"], changes)}
<h2>Progress</h2>
<img src="{PROGRESS}" alt="cost against evaluations">
</body></html>
"""
    return write_atomic(path, page)
