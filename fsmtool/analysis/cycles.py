"""Gait cycles: touch-down to touch-down of the same foot, cut per segment, with each cycle's figures.

A touch-down is a foot landing after at least STRIKE_MIN_AIRTIME in the air (the rule of metrics.json's
``steps``): shorter gaps in a foot's contact are heel-toe chatter and count as contact. A contact shorter
than MIN_STANCE between two swings is a bounce or a scuff, not a stance, and counts as air (``steps``
counts it). A cycle belongs
to a segment when it starts and ends in it; a leg's first cycle in a segment is left out, since it
starts from rest or from the previous machine's gait.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.analysis.series import N_SIDES, GaitSeries
from fsmtool.sim.strikes import STRIKE_MIN_AIRTIME

N_POINTS = 101  # samples of a normalised cycle: 0, 1, ..., 100 % of the cycle
MIN_STANCE = 0.05  # [s] a shorter contact is a bounce (measured: the shipped run's feet bounce for 6 ms)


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


def clean_contact(contact: np.ndarray, dt: float, min_air: float = STRIKE_MIN_AIRTIME,
                  min_stance: float = MIN_STANCE) -> np.ndarray:
    """(T,) contact of one foot: gaps shorter than ``min_air`` [s] filled in, then contacts shorter than
    ``min_stance`` [s] between two swings taken out."""
    on = np.asarray(contact, bool).copy()
    if on.size < 2 or dt <= 0:
        return on
    for start, end in _runs(on, False):
        if (end - start) * dt < min_air - 1e-9:
            on[start:end] = True
    for start, end in _runs(on, True):
        if (end - start) * dt < min_stance - 1e-9:
            on[start:end] = False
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
