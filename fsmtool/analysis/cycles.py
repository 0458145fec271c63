"""Gait cycles: touch-down to touch-down of the same foot, cut per segment, with each cycle's figures, and
what kind of gait they make (a walk or a run).

A foot's recorded contact flickers: a running foot that drags after toe-off touches the ground for 1-4 ms
every 3-10 ms, a swinging foot scuffs it for about 7 ms, a stance has gaps of 0.5-3 ms (measured on the
shipped run and walks, docs/gait-analysis.md). ``clean_contact`` turns it into stances:

- a touch shorter than FLICKER is flicker. One that starts within FLICKER of a stance (before its first
  or after its last longer touch) is that stance's edge chatter and belongs to it; any other is a dragging
  or scuffing foot and counts as air;
- gaps of up to DEBOUNCE between longer touches are chatter within one stance; a longer gap is the foot
  off the ground;
- a stance shorter than MIN_STANCE is a bounce or a scuff, not a stance, and counts as air;
- a gap shorter than MIN_SWING between two stances is the foot lifting within one stance, not a swing:
  dm_control's walker's flat capsule foot hops 1 mm off the ground for 27 ms as its stance ankle turns
  toe up, and lands again before the other foot does (the hop would cut each stride in two, and the
  27 ms with no foot down read as a run's flight).

A touch-down is the first contact of a stance, a toe-off the first sample in the air after it. These are
the analysis's own thresholds: metrics.json's ``steps`` keeps its own rule (fsmtool/sim/strikes.py), which
counts a scuff after 50 ms in the air as a step. A cycle belongs to a segment when it starts and ends in
it; a leg's first cycle in a segment is left out, since it starts from rest or from the previous machine's
gait. A cycle with more than MIN_FLIGHT with no foot down has a flight phase: it is a running cycle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.analysis.series import N_SIDES, GaitSeries

N_POINTS = 101  # samples of a normalised cycle: 0, 1, ..., 100 % of the cycle
# [s] a touch shorter than this is flicker: 99.9 % of the shipped runs' touches outside a stance are
# (median 1-1.5 ms, the longest 14 ms, which MIN_STANCE then leaves out); each of their stances holds 100 ms
# or more of unbroken contact
FLICKER = 0.010
# [s] a longer gap between two touches of a foot is the foot off the ground: longer than the gaps in a
# stance (0.5-3 ms, up to 20 ms where a flicker touch is left out), short against a run's flight (0.1 s)
DEBOUNCE = 0.020
MIN_STANCE = 0.05  # [s] a shorter stance is a bounce or a scuff (a running stance is about 0.25 s)
# [s] a foot off the ground for less than this between two stances has not swung: a swing lasts 0.3 s or
# more in human walking and running and 0.33-0.8 s on the shipped gaits; a foot that lifts within a stance
# (dm_walker: 27 ms, 1 mm) is down again well within it. Not a run's flight: that is both feet at once
MIN_SWING = 0.1
MIN_FLIGHT = 0.02  # [s] a cycle with more than this with no foot on the ground has a flight phase
# [-] a gait is a walk (a run) when at least this share of its cycles are walking (running) cycles
KIND_SHARE = 0.8
WALK, RUN, MIXED = "walk", "run", "mixed"  # the kinds of gait (gait_kind)


@dataclass(frozen=True)
class Cycle:
    """One gait cycle of one leg: sample indices into the series and its figures."""

    side: int  # 0 left, 1 right
    segment: int
    start: int  # index of the touch-down
    toe_off: int  # index of the first sample in the air
    end: int  # index of the next touch-down of the same foot
    stride_time: float  # [s]
    stride_length: float  # [m] forward travel of the centre of mass over the cycle
    stance_share: float  # [-] of the cycle with this foot on the ground
    double_support_share: float  # [-] of the cycle with both feet on the ground
    flight_share: float  # [-] of the cycle with no foot on the ground


def _runs(on: np.ndarray, value: bool) -> list[tuple[int, int]]:
    """(start, end) of every run of ``value`` with the other value on both sides (end exclusive)."""
    edges = np.diff(on.astype(np.int8))
    starts = np.flatnonzero(edges == (1 if value else -1)) + 1
    ends = np.flatnonzero(edges == (-1 if value else 1)) + 1
    return [(int(a), int(ends[k])) for a in starts if (k := np.searchsorted(ends, a)) < ends.size]


def _shorter(n: int, seconds: float, dt: float) -> bool:
    """Whether ``n`` samples of ``dt`` [s] last less than ``seconds`` [s] (an exact multiple does not)."""
    return n * dt < seconds - 1e-9


def clean_contact(contact: np.ndarray, dt: float) -> np.ndarray:
    """(T,) one foot's stances from its recorded contact (T,) at ``dt`` [s]: flicker, chatter, scuffs and
    lifts within a stance sorted out by FLICKER, DEBOUNCE, MIN_STANCE and MIN_SWING (the module's
    docstring)."""
    raw = np.asarray(contact, bool)
    on = raw.copy()
    if on.size < 2 or dt <= 0:
        return on
    flicker = [(a, b) for a, b in _runs(raw, True) if _shorter(b - a, FLICKER, dt)]
    for a, b in flicker:
        on[a:b] = False
    for a, b in _runs(on, False):
        if (b - a) * dt <= DEBOUNCE + 1e-9:  # a gap of DEBOUNCE itself is still chatter
            on[a:b] = True
    # each flicker touch is judged against the stances of the longer touches, not against other flicker
    index = np.arange(on.size)
    last = np.maximum.accumulate(np.where(on, index, -1))  # the last stance sample at or before each one
    first = np.minimum.accumulate(np.where(on, index, on.size)[::-1])[::-1]  # the first at or after
    for a, b in flicker:
        if last[a - 1] >= 0 and _shorter(a - last[a - 1] - 1, FLICKER, dt):
            on[last[a - 1]:b] = True  # it starts just after a stance ends: the stance's toe-off chatter
        if first[b] < on.size and _shorter(first[b] - b, FLICKER, dt):
            on[a:first[b]] = True  # it ends just before a stance starts: its touch-down chatter
    for a, b in _runs(on, True):
        if _shorter(b - a, MIN_STANCE, dt):
            on[a:b] = False
    for a, b in _runs(on, False):
        if _shorter(b - a, MIN_SWING, dt):  # a lift within one stance, not a swing
            on[a:b] = True
    return on


def touch_downs(on: np.ndarray) -> np.ndarray:
    """Indices where a cleaned contact series goes from air to ground."""
    return np.flatnonzero(~on[:-1] & on[1:]) + 1


def cut_cycles(series: GaitSeries) -> list[Cycle]:
    """Every steady cycle of both legs, in time order per leg."""
    dt = series.dt
    on = np.stack([clean_contact(series.contact[:, s], dt) for s in range(N_SIDES)], axis=1)
    both, neither = on.all(axis=1), ~on.any(axis=1)
    cycles = []
    for side in range(N_SIDES):
        strikes = touch_downs(on[:, side])
        seen: set[int] = set()
        for start, end in zip(strikes[:-1], strikes[1:], strict=True):
            seg = series.segment[start]
            if series.segment[end] != seg or (series.segment[start:end] != seg).any():
                continue
            if seg not in seen:  # the first cycle of a leg in a segment is a start-up
                seen.add(int(seg))
                continue
            toe_off = start + int(np.argmin(on[start:end, side]))
            span = end - start
            cycles.append(Cycle(
                side=side, segment=int(seg), start=int(start), toe_off=int(toe_off), end=int(end),
                stride_time=float(series.time[end] - series.time[start]),
                stride_length=float(series.com_x[end] - series.com_x[start]),
                stance_share=float((toe_off - start) / span),
                double_support_share=float(both[start:end].mean()),
                flight_share=float(neither[start:end].mean())))
    return cycles


def normalised(values: np.ndarray, cycles: list[Cycle]) -> np.ndarray:
    """(n_cycles, N_POINTS, ...) of ``values`` (T, ..., 2): each cycle's own leg over 0..100 % of it."""
    grid = np.linspace(0.0, 1.0, N_POINTS)
    out = []
    for c in cycles:
        part = values[c.start:c.end + 1, ..., c.side]  # the next touch-down closes the cycle: 100 %
        where = np.linspace(0.0, 1.0, part.shape[0])
        flat = part.reshape(part.shape[0], -1)
        out.append(np.stack([np.interp(grid, where, col) for col in flat.T], axis=1).reshape(
            (N_POINTS, *part.shape[1:])))
    return np.array(out).reshape((len(cycles), N_POINTS, *values.shape[1:-1]))


def steps(series: GaitSeries, cycles: list[Cycle]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(step times [s], landing foot, segment) of every step within a steady cycle: a touch-down of one
    foot to the next touch-down of the other."""
    end_of = {(c.side, c.start): c.end for c in cycles}
    start_of = {(c.side, c.end): c.start for c in cycles}
    marks = sorted(set(end_of) | set(start_of), key=lambda m: (m[1], m[0]))
    times, sides, segments = [], [], []
    for (side_a, a), (side_b, b) in zip(marks[:-1], marks[1:], strict=False):
        inside = end_of.get((side_a, a), -1) >= b or start_of.get((side_b, b), b + 1) <= a
        if side_a != side_b and inside:
            times.append(series.time[b] - series.time[a])
            sides.append(side_b)
            segments.append(series.segment[b])
    return np.asarray(times, float), np.asarray(sides, int), np.asarray(segments, int)


def runs_in(cycle: Cycle) -> bool:
    """Whether ``cycle`` has a flight phase (more than MIN_FLIGHT with no foot on the ground): a running
    cycle. A walking one has none (and, unlike a run, double support)."""
    return cycle.flight_share * cycle.stride_time > MIN_FLIGHT


def gait_kind(cycles: list[Cycle]) -> str | None:
    """WALK or RUN when at least KIND_SHARE of ``cycles`` walk or run, MIXED otherwise, None without one."""
    if not cycles:
        return None
    running = float(np.mean([runs_in(c) for c in cycles]))
    if running >= KIND_SHARE:
        return RUN
    return WALK if 1.0 - running >= KIND_SHARE else MIXED
