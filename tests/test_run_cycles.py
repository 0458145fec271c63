"""The shipped run's cycles against a count by hand from its recorded contacts (issue 20's must-hold: its
cadence and flight within 5 % of the count), and the walk's alike.

The count is written here from its definition, sample by sample, without the analysis's code or
constants, so that it can catch them. Measured on a 30 s run.yaml (0.5 ms samples): a foot's contact
flickers; the stance's gaps last 0.5-3 ms, the dragging foot after toe-off touches for 1-4 ms every
3-10 ms, a scuff in mid-swing lasts about 7 ms (99.9 % of the touches outside a stance are shorter than
10 ms, the longest 14 ms), and every stance holds 100 ms or more of unbroken contact. So, by hand:

- a touch (unbroken contact) of less than 10 ms is flicker; one starting within 10 ms of a stance is
  that stance's chatter, any other is a foot dragging or scuffing the ground, not standing on it;
- a foot-strike is the first contact of a touch of 10 ms or more after the foot was off the ground
  (no such touch) for longer than 20 ms: short against a running flight (0.1 s or more), longer than
  the gaps of the flicker;
- a stance (strike to its last contact) of less than 50 ms is a bounce, not a stance;
- cadence = 120 / the mean time from a foot's strike to its next; flight = the share of the time with
  neither foot in a stance. Both after the first 2 s (the start from rest).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fsmtool.analysis.gait import analyse
from fsmtool.analysis.series import run_series
from fsmtool.load import load_file
from fsmtool.sim.trial import simulate

MACHINES = Path(__file__).resolve().parents[1] / "machines"
pytestmark = [pytest.mark.slow, pytest.mark.physics]
HAND_FLICKER = 0.010  # [s] the hand count's own numbers (above), not the analysis's
HAND_DEBOUNCE = 0.020  # [s]
HAND_BOUNCE = 0.050  # [s]
SETTLE = 2.0  # [s]


def touches(on) -> list[list[int]]:
    """[first, last + 1] of every unbroken contact, scanning sample by sample."""
    out, start = [], None
    for i, value in enumerate(on):
        if value and start is None:
            start = i
        elif not value and start is not None:
            out.append([start, i])
            start = None
    if start is not None:
        out.append([start, len(on)])
    return out


def stances(on, dt: float) -> list[list[int]]:
    """[strike, last contact + 1] of every stance of one foot, by the definition above."""
    every = touches(on)
    longer = [t for t in every if (t[1] - t[0]) * dt >= HAND_FLICKER - 1e-9]
    flicker = [t for t in every if (t[1] - t[0]) * dt < HAND_FLICKER - 1e-9]
    found: list[list[int]] = []
    for t in longer:
        if found and (t[0] - found[-1][1]) * dt <= HAND_DEBOUNCE + 1e-9:
            found[-1][1] = t[1]  # off the ground no longer than the debounce: the same stance
        else:
            found.append(list(t))
    grown = [list(s) for s in found]
    for a, b in flicker:
        for s, g in zip(found, grown, strict=True):
            if 0 <= (a - s[1]) * dt < HAND_FLICKER - 1e-9:
                g[1] = max(g[1], b)
            if 0 <= (s[0] - b) * dt < HAND_FLICKER - 1e-9:
                g[0] = min(g[0], a)
    return [g for g in grown if (g[1] - g[0]) * dt >= HAND_BOUNCE - 1e-9]


def hand_count(contact: np.ndarray, time: np.ndarray) -> dict:
    dt = float(time[1] - time[0])
    on = np.zeros(contact.shape, bool)
    strides = []
    for side in range(2):
        found = stances(contact[:, side], dt)
        for a, b in found:
            on[a:b, side] = True
        strikes = [time[a] for a, _ in found if time[a] >= SETTLE and a > 0]
        strides += list(np.diff(strikes))
    after = time >= SETTLE
    return {"cadence": 120.0 / float(np.mean(strides)), "strides": len(strides),
            "flight": float((~on[after].any(axis=1)).mean()),
            "double_support": float(on[after].all(axis=1).mean())}


def flicker_and_stances(contact: np.ndarray, time: np.ndarray) -> tuple[np.ndarray, float]:
    """(the duration of every touch that is no stance's, the shortest of the longest unbroken touches of
    the stances) [s], after the first 2 s: what the count's thresholds stand between."""
    dt = float(time[1] - time[0])
    stray, solid = [], []
    for side in range(2):
        found = stances(contact[:, side], dt)
        every = touches(contact[:, side])
        stray += [(b - a) * dt for a, b in every
                  if time[a] >= SETTLE and not any(s[0] <= a < s[1] for s in found)]
        solid += [max(b - a for a, b in every if s[0] <= a < s[1]) * dt
                  for s in found if time[s[0]] >= SETTLE]
    return np.array(stray), min(solid)


@pytest.fixture(scope="module", params=["run", "run_robust"])
def run(request):
    return simulate(load_file(MACHINES / f"{request.param}.yaml"), duration=30.0, record=True)


def test_the_run_agrees_with_the_count_by_hand(run):
    ts = run.timeseries
    contact, time = np.asarray(ts["contact"], bool), np.asarray(ts["time"], float)
    stray, solid = flicker_and_stances(contact, time)
    # measured: 99.9 % of the touches outside a stance are shorter than 10 ms (median 1-1.5 ms, the
    # longest 11-14 ms), and every stance holds 100 ms or more of unbroken contact
    assert np.mean(stray < HAND_FLICKER) > 0.99 and stray.max() < HAND_BOUNCE <= solid
    hand = hand_count(contact, time)
    gait = analyse(run_series(run)).to_metrics()
    assert not run.metrics["fell"]
    assert hand["strides"] >= 40 and hand["flight"] > 0.3  # a run, with flight
    assert gait["cadence_steps_per_min"] == pytest.approx(hand["cadence"], rel=0.05)
    assert gait["flight_share"] == pytest.approx(hand["flight"], rel=0.05)
    assert gait["double_support_share"] < 0.02 and hand["double_support"] < 0.02
    assert gait["kind"] == "run"


def test_the_walk_agrees_with_the_count_by_hand():
    run = simulate(load_file(MACHINES / "walk.yaml"), duration=30.0, record=True)
    contact, time = np.asarray(run.timeseries["contact"], bool), np.asarray(run.timeseries["time"], float)
    hand = hand_count(contact, time)
    gait = analyse(run_series(run)).to_metrics()
    assert hand["flight"] == 0.0 and gait["flight_share"] == 0.0
    assert gait["cadence_steps_per_min"] == pytest.approx(hand["cadence"], rel=0.01)
    assert gait["double_support_share"] == pytest.approx(hand["double_support"], rel=0.05)
    assert gait["kind"] == "walk"
