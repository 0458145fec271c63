"""What simulate prints of a run: its metrics in a few human lines, every figure it lacks shown as '-'.

A figure is null in metrics.json where the run left it non-finite (a run that diverged at once has no
distance, speed or effort; a gait whose curves do not vary has no r), and metrics.json may also be read
back from a folder: every number is therefore formatted through ``figure``, never assumed present.
"""

from __future__ import annotations

import math
import numbers
from pathlib import Path

UNKNOWN = "-"  # how a figure the run did not give is shown (compare's summary shows it so too)


def figure(value, form: str, unit: str = "", scale: float = 1.0) -> str:
    """``value`` times ``scale`` in format ``form`` ('.2f') with ``unit`` (' m'), or UNKNOWN where it is
    null, not a number or not finite."""
    number = _number(value, scale)
    return UNKNOWN if number is None else f"{number:{form}}{unit}"


def _number(value, scale: float = 1.0) -> float | None:
    """``value`` times ``scale`` when it is a finite number (numpy's too, no bool), else None."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        return None
    try:
        number = value * scale
        return number if math.isfinite(number) else None
    except OverflowError:  # an integer beyond a float's range
        return None


def summary(metrics: dict, out: Path, report: bool = False) -> str:
    """A few human lines: did it stand (and for how long), how far and fast, how it moved."""
    from fsmtool.findings import printable

    m = metrics
    lines = [
        _head(m),
        f"  distance {figure(m.get('distance_m'), '.2f', ' m')}, mean speed "
        f"{figure(m.get('mean_speed_mps'), '.2f', ' m/s')}, {figure(m.get('steps'), '.0f')} steps, flight "
        f"{figure(m.get('flight_fraction'), '.0f', '%', 100)} of the time",
        f"  sum |joint velocity| {figure(m.get('sum_abs_joint_velocity'), '.1f', ' rad')}, "
        f"{figure(m.get('physics_steps'), '.0f')} physics steps in "
        f"{figure(m.get('wall_s'), '.1f', ' s')} wall",
    ]
    if "lateral_distance_m" in m:  # a 3D body
        lines.insert(2, f"  sideways {figure(m['lateral_distance_m'], '+.2f', ' m')} "
                        f"({figure(m.get('lateral_speed_mps'), '+.2f', ' m/s')}, left +), heading drift "
                        f"{figure(m.get('heading_drift_deg'), '+.1f', ' deg')} (left +)")
    lines += [_segment_line(seg) for seg in m.get("segments") or []]
    lines += [_event_line(event) for event in m.get("perturbations") or []]
    lines += _human_line(m.get("gait")) + _limit_line(m.get("torque_at_limit"))
    lines.append(f"  metrics: {out / 'metrics.json'}")
    if report:
        lines.append(f"  report: {out / 'report.html'}")
    # names (machine, state, a model's bodies) and the folder are the user's: each line printed escaped,
    # so none can end a line, forge an `error:` line or send a terminal an escape sequence
    return "\n".join(printable(line) for line in lines)


def _head(m: dict) -> str:
    """Whether and when it fell, and how much time was simulated."""
    if not m["fell"]:
        return f"{m['machine']}: {figure(m.get('simulated_s'), '.1f', ' s')} simulated, no fall"
    fall = m.get("fall") or {}
    where = f", in {fall['state']} (stance {fall['stance']})" if fall.get("state") else ""
    return (f"{m['machine']}: FELL at {figure(m.get('fall_time_s'), '.2f', ' s')} of "
            f"{figure(m.get('duration_s'), '.1f', ' s')} asked ({m.get('fall_reason')}){where}; "
            f"{figure(m.get('simulated_s'), '.2f', ' s')} simulated")


def _segment_line(seg: dict) -> str:
    """A composite segment's span, machine, distance, speed and flight."""
    return (f"  {figure(seg.get('t_start'), '6.2f')}-{figure(seg.get('t_end'), '6.2f')} s  "
            f"{seg['machine']:<12} {figure(seg.get('distance_m'), '6.2f')} m  "
            f"{figure(seg.get('mean_speed_mps'), '5.2f')} m/s  "
            f"flight {figure(seg.get('flight_fraction'), '.0f', '%', 100)}")


def _event_line(event: dict) -> str:
    """A perturbation event (in its kind's short words, fsmtool/perturb) and whether the biped was up 2 s
    later."""
    from fsmtool.perturb import event_words

    up = {True: "still up 2 s later", False: "DOWN within 2 s",
          None: "run ended within 2 s"}[event["up_2s_later"]]
    what = event_words(event, short=True)
    return f"  {figure(event.get('t'), '6.2f')} s  {what:<24} {up}"


def _human_line(gait) -> list[str]:
    """The gait against its human reference in one line (none without a report or a reference)."""
    if not isinstance(gait, dict) or not gait.get("reference") or not gait.get("human"):
        return []
    human = gait["human"]
    shapes = ", ".join(f"{v} r {figure((human[v] or {}).get('r'), '.2f')}" for v in ("thigh", "knee", "ankle")
                       if v in human)
    return [f"  gait against {gait['reference']['key']}: Gait Profile Score "
            f"{figure(gait.get('gait_profile_score_sagittal_deg'), '.1f', ' deg')} (sagittal; {shapes}), "
            f"naturalness {figure(gait.get('naturalness'), '.2f')}"]


def _limit_line(shares) -> list[str]:
    """A warning naming the joints at their torque limit more than LIMIT_SHARE_WARN of the time."""
    from fsmtool.sim.explain import LIMIT_SHARE_WARN

    high = {j: s for j, s in (shares or {}).items() if (_number(s) or 0.0) > LIMIT_SHARE_WARN}
    if not high:
        return []
    listed = ", ".join(f"{joint} {100 * share:.0f}%" for joint, share in high.items())
    return [f"  warning: at the torque limit more than {100 * LIMIT_SHARE_WARN:.0f}% of the time: {listed}"]
