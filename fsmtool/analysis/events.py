"""Gait events (each foot's heel strikes and toe-offs) and the spatio-temporal figures a gait lab reports
(speed, cadence, stride and step length, stance, swing, double support, step width), each beside the human
band of a published reference (fsmtool/analysis/reference.py) where that reference gives one.

Events come from the recorded contacts, cleaned as the gait cycles are (fsmtool/analysis/cycles.py): a
heel strike is a cleaned touch-down, a toe-off the first sample in the air after a contact. The body has no
heel: "heel strike" is the foot's first contact, whatever part of the sole lands.
Pure: numpy only.
"""

from __future__ import annotations

import numpy as np

from fsmtool.analysis.cycles import Cycle, clean_contact, touch_downs
from fsmtool.analysis.series import N_SIDES
from fsmtool.spec.model import SIDE_NAMES

# The figures, each with the reference scalar that is its human band (None: no published counterpart
# under that name) and its unit. stance_percent is the toe-off's timing, swing_percent its complement.
FIGURES = (
    ("speed_mps", "speed_mps", "m/s"),
    ("cadence_steps_per_min", "cadence_steps_per_min", "steps/min"),
    ("stride_length_m", "stride_length_m", "m"),
    ("step_length_m", "step_length_m", "m"),
    ("step_width_m", "step_width_m", "m"),
    ("stance_percent", "toe_off_percent", "%"),
    ("swing_percent", "toe_off_percent", "%"),
    ("toe_off_percent", "toe_off_percent", "%"),
    ("double_support_percent", "double_support_percent", "%"),
    ("flight_percent", None, "%"),
)
LABELS = {"speed_mps": "speed", "cadence_steps_per_min": "cadence", "stride_length_m": "stride length",
          "step_length_m": "step length", "step_width_m": "step width", "stance_percent": "stance",
          "swing_percent": "swing", "toe_off_percent": "toe-off", "double_support_percent": "double support",
          "flight_percent": "flight"}
EVENT_FIGURES = ("cadence_steps_per_min", "toe_off_percent", "double_support_percent")  # the search's


def gait_events(contact: np.ndarray, time: np.ndarray) -> dict:
    """Each foot's heel strikes and toe-offs [s] from the recorded ``contact`` (T, 2) over ``time`` (T,)."""
    dt = float(time[1] - time[0]) if time.size > 1 else 0.0
    out = {}
    for side in range(N_SIDES):
        on = clean_contact(np.asarray(contact)[:, side], dt)
        offs = np.flatnonzero(on[:-1] & ~on[1:]) + 1
        out[SIDE_NAMES[side]] = {"heel_strike_s": np.round(time[touch_downs(on)], 4).tolist(),
                                 "toe_off_s": np.round(time[offs], 4).tolist()}
    return out


def human_band(reference, figure: str) -> dict | None:
    """The human (mean, sd) of ``figure`` in ``reference``'s scalars, or None where it has none."""
    key = dict((f, k) for f, k, _ in FIGURES).get(figure)
    if reference is None or key is None or key not in reference.scalars:
        return None
    mean, sd = reference.scalars[key]
    if figure == "swing_percent":
        mean = 100.0 - mean
    return {"mean": round(float(mean), 4), "sd": round(float(sd), 4)}


def _forward(com: np.ndarray, c: Cycle) -> np.ndarray:
    """The unit horizontal direction the centre of mass travelled over cycle ``c`` (x when it stood)."""
    travel = com[c.end, :2] - com[c.start, :2]
    norm = float(np.hypot(*travel))
    return travel / norm if norm > 1e-9 else np.array([1.0, 0.0])


def foot_placement(cycles: list[Cycle], com: np.ndarray, ankle_at, spatial: bool) -> tuple[list, list]:
    """(step lengths [m], step widths [m]) at each cycle's heel strike: the landing ankle's distance ahead
    of the other ankle along the cycle's travel, and across it (3D bodies; planar: none).
    ``ankle_at(step)`` (2, 3) [m] both ankles' positions at a recorded step."""
    lengths, widths = [], []
    for c in cycles:
        ankles = ankle_at(c.start)
        gap = ankles[c.side, :2] - ankles[1 - c.side, :2]
        ahead = _forward(com, c)
        lengths.append(float(gap @ ahead))
        if spatial:
            widths.append(abs(float(gap[0] * -ahead[1] + gap[1] * ahead[0])))
    return lengths, widths


def _stat(values) -> tuple[float | None, float | None]:
    values = np.asarray(values, float)
    if values.size == 0:
        return None, None
    return float(values.mean()), float(values.std())


def spatiotemporal(cycles: list[Cycle], placement: tuple[list, list] | None, reference) -> dict:
    """The spatio-temporal figures of ``cycles`` (mean, SD over them) with their human bands.

    ``placement``: foot_placement's (step lengths, step widths), None when the foot positions are unknown
    (a run folder); ``reference`` a fsmtool.analysis.reference.Reference or None."""
    stance = [100.0 * c.stance_share for c in cycles]
    per_cycle = {
        "speed_mps": [c.stride_length / c.stride_time for c in cycles if c.stride_time > 0],
        "stride_length_m": [c.stride_length for c in cycles],
        "step_length_m": placement[0] if placement else [],
        "step_width_m": placement[1] if placement else [],
        "stance_percent": stance, "swing_percent": [100.0 - s for s in stance], "toe_off_percent": stance,
        "double_support_percent": [100.0 * c.double_support_share for c in cycles],
        "flight_percent": [100.0 * c.flight_share for c in cycles],
    }
    out = {}
    for figure, _, unit in FIGURES:
        if figure == "cadence_steps_per_min":
            times = [c.stride_time for c in cycles]
            value = 120.0 / float(np.mean(times)) if times else None  # two steps a stride
            sd = value * float(np.std(times) / np.mean(times)) if times else None
        else:
            value, sd = _stat(per_cycle[figure])
        out[figure] = {"mean": None if value is None else round(value, 4),
                       "sd": None if sd is None else round(sd, 4), "unit": unit,
                       "human": human_band(reference, figure)}
    return out


def band_deviation(figures: dict, names=EVENT_FIGURES) -> float:
    """Sum over ``names`` of how many human SDs each figure lies outside its human mean +- 1 SD (0 inside;
    a figure without a band or a value counts 0): the event-band term of the gait search."""
    total = 0.0
    for name in names:
        f = figures.get(name) or {}
        human, value = f.get("human"), f.get("mean")
        if human is None or value is None or human["sd"] <= 0:
            continue
        total += max(0.0, abs(value - human["mean"]) - human["sd"]) / human["sd"]
    return total
