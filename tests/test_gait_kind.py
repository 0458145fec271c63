"""A run's cycles from a flickering contact (a dragging foot, scuffs, chatter) and the gait's kind: a walk
has double support and no flight, a run flight phases."""

from __future__ import annotations

import numpy as np
import pytest

from fsmtool.analysis.cycles import (
    DEBOUNCE,
    FLICKER,
    MIXED,
    RUN,
    WALK,
    clean_contact,
    cut_cycles,
    gait_kind,
    touch_downs,
)
from fsmtool.analysis.gait import analyse
from fsmtool.analysis.series import gait_series
from fsmtool.report.cycles import cycle_figure, gait_section

DT = 0.0005  # [s] the shipped machines' control period: the flicker lives at this scale
STRIDE = 1.0  # [s]


def _set(on: np.ndarray, start: float, end: float) -> None:
    on[int(round(start / DT)):int(round(end / DT))] = True


def _clear(on: np.ndarray, start: float, end: float) -> None:
    on[int(round(start / DT)):int(round(end / DT))] = False


def running_foot(duration: float, shift: float, rng: np.random.Generator) -> np.ndarray:
    """One foot of a run as the shipped run's feet record it: a 0.25 s stance from ``shift`` every STRIDE
    with 0.5-1.5 ms gaps in it, a 3 ms touch 2 ms after toe-off (its chatter), then 30 ms off and 200 ms of
    a dragging foot (1.5-4 ms touches every 3-10 ms), and a 7 ms scuff in mid-swing."""
    on = np.zeros(int(round(duration / DT)), bool)
    for k in np.arange(shift, duration - STRIDE, STRIDE):
        _set(on, k, k + 0.25)
        for t in np.arange(k + 0.01, k + 0.24, 0.02):
            _clear(on, t, t + DT * rng.integers(1, 4))
        _set(on, k + 0.252, k + 0.255)
        t = k + 0.285
        while t < k + 0.485:
            touch = rng.uniform(0.0015, 0.004)
            _set(on, t, t + touch)
            t += touch + rng.uniform(0.003, 0.010)
        _set(on, k + 0.70, k + 0.707)
    return on


def series_of(contact: np.ndarray, segment_switch: float | None = None):
    """A GaitSeries of ``contact`` (T, 2) at DT, moving at 3 m/s; a second segment from ``segment_switch``."""
    time = np.arange(contact.shape[0]) * DT
    phase = np.zeros(time.size, int) if segment_switch is None else (time >= segment_switch).astype(int)
    names = ["run"] if segment_switch is None else ["walk", "run"]
    ts = {"time": time, "phase": phase, "angle": np.zeros((time.size, 7)), "torque": np.ones((time.size, 6)),
          "com": np.stack([3.0 * time, np.zeros_like(time), np.ones_like(time)], axis=1), "contact": contact}
    tables = {"phase_segment": np.arange(len(names)), "segment_names": np.array(names),
              "phase_hip_world": np.zeros((len(names), 2))}
    return gait_series(ts, tables)


def walking_foot(duration: float, shift: float) -> np.ndarray:
    """A walking foot: 0.6 s stance every STRIDE, lifting 3 ms and touching 3 ms more at toe-off."""
    on = np.zeros(int(round(duration / DT)), bool)
    for k in np.arange(shift, duration - STRIDE, STRIDE):
        _set(on, k, k + 0.6)
        _set(on, k + 0.603, k + 0.606)
    return on


def run_contact(duration: float = 8.0, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.stack([running_foot(duration, 0.1, rng), running_foot(duration, 0.6, rng)], axis=1)


def test_the_synthetic_run_flickers_as_the_shipped_one():
    """The case a gap fill gets wrong: the dragging foot's gaps are all shorter than DEBOUNCE, so a gap
    fill alone would make the drag part of the stance (and the run's flight a double support)."""
    foot = run_contact()[:, 0]
    drag = foot[int(round(1.385 / DT)):int(round(1.585 / DT))]
    edges = np.flatnonzero(np.diff(drag.astype(int))) + 1
    gaps = [b - a for a, b in zip(edges[:-1], edges[1:], strict=True) if not drag[a]]
    assert len(gaps) > 15 and max(gaps) * DT < DEBOUNCE


def test_a_dragging_scuffing_foot_lands_once_a_stride():
    on = clean_contact(run_contact()[:, 0], DT)
    downs = touch_downs(on) * DT
    assert downs == pytest.approx(np.arange(0.1, 7.0, STRIDE), abs=1e-9)  # the landings, nothing else
    for k in downs:  # stance up to the end of its toe-off chatter; the drag and the scuff are air
        assert on[int(round(k / DT)):int(round((k + 0.255) / DT))].all()
        assert not on[int(round((k + 0.256) / DT)):int(round((k + STRIDE - 0.001) / DT))].any()


def test_a_run_has_its_flight_and_no_double_support():
    cycles = cut_cycles(series_of(run_contact()))
    assert len(cycles) == 10  # 6 landings a foot: 5 cycles, the first left out
    for c in cycles:
        assert c.stride_time == pytest.approx(STRIDE, abs=DT)
        assert c.stance_share == pytest.approx(0.255, abs=0.002)
        assert c.flight_share == pytest.approx(1.0 - 2 * 0.255, abs=0.003)
        assert c.double_support_share == 0.0
    assert gait_kind(cycles) == RUN


def test_toe_off_chatter_belongs_to_the_stance():
    contact = np.stack([walking_foot(8.0, 0.1), walking_foot(8.0, 0.6)], axis=1)
    cycles = cut_cycles(series_of(contact))
    assert cycles
    for c in cycles:
        assert c.stance_share == pytest.approx(0.606, abs=0.001)  # the last 3 ms touch included
        assert c.double_support_share == pytest.approx(0.212, abs=0.002)
        assert c.flight_share == 0.0
    assert gait_kind(cycles) == WALK


def test_a_touch_far_from_any_stance_is_a_scuff_however_often_it_comes():
    foot = np.zeros(4000, bool)
    for t in np.arange(0.0, 2.0, 0.012):  # an 8 ms touch every 12 ms: never a stance
        _set(foot, t, t + FLICKER - 4 * DT)
    assert not clean_contact(foot, DT)[100:-100].any()  # (a contact at either end is not judged)


def test_kind_of_a_walk_then_a_run():
    walk = np.stack([walking_foot(8.0, 0.1), walking_foot(8.0, 0.6)], axis=1)
    contact = np.concatenate([walk, run_contact(8.0)])
    cycles = cut_cycles(series_of(contact, segment_switch=8.0))
    kinds = {seg: gait_kind([c for c in cycles if c.segment == seg]) for seg in (0, 1)}
    assert kinds == {0: WALK, 1: RUN}
    assert gait_kind(cycles) == MIXED
    assert gait_kind([]) is None


def test_a_run_is_compared_with_no_human_walking():
    figures = analyse(series_of(run_contact())).to_metrics()
    assert figures["kind"] == RUN and figures["flight_share"] > 0.4
    assert figures["naturalness"] is None and figures["human"] is None and figures["reference"] is None
    assert figures["gait_profile_score_deg"] is None and "run" in figures["no_reference"]


def test_a_walk_then_a_run_is_compared_per_segment():
    walk = np.stack([walking_foot(8.0, 0.1), walking_foot(8.0, 0.6)], axis=1)
    metrics = analyse(series_of(np.concatenate([walk, run_contact(8.0)]), segment_switch=8.0)).to_metrics()
    walking, running = metrics["segments"]
    assert (walking["kind"], running["kind"], metrics["kind"]) == (WALK, RUN, MIXED)
    assert walking["naturalness"] is not None and walking["reference"] is not None
    assert running["naturalness"] is None and metrics["naturalness"] is None  # the pool mixes the two
    assert "no_reference" not in walking and metrics["no_reference"]


def test_a_runs_cycle_figure_has_no_human_band(tmp_path):
    for contact, human in ((run_contact(), False),
                           (np.stack([walking_foot(8.0, 0.1), walking_foot(8.0, 0.6)], axis=1), True)):
        analysis = analyse(series_of(contact))
        figures = analysis.to_metrics()
        svg = cycle_figure(analysis.segments[0], figures, tmp_path / "cycles.svg", "t").read_text()
        assert ("human +-1 SD" in svg) is human and ("no human band" in svg) is not human
        assert ("Not compared with human walking" in gait_section(figures, [])) is not human


def test_the_gait_lab_takes_no_reference_for_a_run():
    from fsmtool.analysis.lab import reference_of

    assert reference_of({"kind": RUN}, 2.5) is None and reference_of({"kind": MIXED}, 1.5) is None
    assert reference_of({"kind": WALK}, 1.2) is not None
