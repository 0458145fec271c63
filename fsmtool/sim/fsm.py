"""The FSM of every simulation in a batch at once: state clocks, exits, schedules and ramps on arrays.

Everything that depends on the phase (duration, exit kind, which foot ends the swing, when the segment
is due) is gathered into per-simulation rows when a simulation enters a phase. Between events the step
loop needs only ``now < wake`` per simulation; exits are then worked out for the simulations concerned.
A swing_contact exit fires on a touch-down, which is a change of foot contact: the loop detects those
anyway (metrics count strikes), and hands the landings to ``touch_downs``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.sim.program import SWITCH_IMMEDIATE, Program

EXIT_TIMEOUT, EXIT_SWING_CONTACT, EXIT_NEVER = 0, 1, 2
# Time comparisons allow this much rounding: a 0.3 s state at 0.5 ms steps ends after 600 steps.
TIME_TOLERANCE = 1e-9  # [s]
# touch_index points into an (n, 3) array of landings whose third column is always False: a phase that
# does not end on touch-down reads that column, so one gather serves every simulation.
FEET_COLUMNS = 3
NO_FOOT = 2
_NONE = np.zeros(0, dtype=np.intp)


@dataclass
class Clocks:
    """Per-simulation FSM state, and the rows of the current phase it needs each step."""

    phase: np.ndarray  # (n,) int
    entry_time: np.ndarray  # (n,) [s] when the current phase was entered
    entry_step: np.ndarray  # (n,) control step at which it was entered; -1: at the start
    segment_start: np.ndarray  # (n,) [s] when the current segment took over
    duration: np.ndarray  # (n,) [s] current phase duration (ramped where the segment ramps it)
    deadline: np.ndarray  # (n,) [s] when the phase times out; inf: never
    due_time: np.ndarray  # (n,) [s] when the current segment's time is up; inf: the last segment
    wake: np.ndarray  # (n,) [s] the earlier of deadline and due_time: nothing happens before, but touch
    touch_index: np.ndarray  # (n,) flat index into an (n, FEET_COLUMNS) landings array

    @classmethod
    def start(cls, program: Program, durations: np.ndarray) -> Clocks:
        """Every simulation at the first segment's initial phase; durations (n, P) [s] per simulation."""
        n = durations.shape[0]
        clocks = cls(
            phase=np.full(n, program.seg_first[0], dtype=np.intp),
            entry_time=np.zeros(n),
            entry_step=np.full(n, -1),
            segment_start=np.zeros(n),
            duration=np.zeros(n),
            deadline=np.zeros(n),
            due_time=np.zeros(n),
            wake=np.zeros(n),
            touch_index=np.zeros(n, dtype=np.intp),
        )
        enter(program, clocks, durations, np.arange(n), 0.0)
        return clocks


def time_in_phase(clocks: Clocks, time: float) -> np.ndarray:
    """(n,) [s] time since each simulation entered its phase."""
    return time - clocks.entry_time


def has_ramps(program: Program) -> bool:
    """True if any segment ramps durations or gains: then ramps are evaluated every control step."""
    return bool(np.isfinite(program.seg_duration_ramp).any() or (program.seg_gain_ramp != 1.0).any())


def segment_progress(program: Program, clocks: Clocks, time: float, rows=slice(None)) -> np.ndarray:
    """Fraction of the current segment's nominal span elapsed at ``time``, in [0, 1]; ramps follow it.

    A segment without an end (the last one, or a plain machine) has progress 0.
    """
    seg = program.segment[clocks.phase[rows]]
    start = clocks.segment_start[rows]
    span = program.seg_end[seg] - start
    frac = (time - start) / np.where(span > 0, span, np.inf)
    return np.minimum(np.maximum(frac, 0.0), 1.0)


def ramp(values: np.ndarray, progress: np.ndarray) -> np.ndarray:
    """Linear interpolation of (n, 2) from/to pairs at progress (n,)."""
    return values[:, 0] + (values[:, 1] - values[:, 0]) * progress


def current_durations(program: Program, durations: np.ndarray, clocks: Clocks,
                      progress: np.ndarray, rows=slice(None)) -> np.ndarray:
    """[s] each simulation's current phase duration, with its segment's ramp where one applies.

    ``durations`` (n, P) are the per-simulation phase durations; a segment's duration ramp replaces the
    duration of its timeout states.
    """
    sims = np.arange(len(clocks.phase))[rows]
    phase = clocks.phase[rows]
    base = durations[sims, phase]
    seg_ramp = program.seg_duration_ramp[program.segment[phase]]
    ramped = np.isfinite(seg_ramp[:, 0]) & (program.exit[phase] == EXIT_TIMEOUT)
    if not ramped.any():
        return base
    return np.where(ramped, ramp(np.where(ramped[:, None], seg_ramp, 0.0), progress), base)


def gain_scale(program: Program, clocks: Clocks, progress: np.ndarray) -> np.ndarray:
    """(n,) [-] factor on every gain from the current segment's gain ramp."""
    return ramp(program.seg_gain_ramp[program.segment[clocks.phase]], progress)


def _set_duration(program: Program, clocks: Clocks, rows, duration: np.ndarray) -> None:
    """Store the current durations of ``rows`` and the deadlines they imply (none for held poses)."""
    clocks.duration[rows] = duration
    timed = program.exit[clocks.phase[rows]] != EXIT_NEVER
    clocks.deadline[rows] = np.where(timed, clocks.entry_time[rows] + duration - TIME_TOLERANCE, np.inf)
    clocks.wake[rows] = np.minimum(clocks.deadline[rows], clocks.due_time[rows])


def enter(program: Program, clocks: Clocks, durations: np.ndarray, rows: np.ndarray, time: float) -> None:
    """Gather the rows of the phases that simulations ``rows`` have just entered (at ``time``)."""
    phase = clocks.phase[rows]
    seg = program.segment[phase]
    last = len(program.seg_end) - 1
    clocks.due_time[rows] = np.where(seg < last, program.seg_end[seg] - TIME_TOLERANCE, np.inf)
    progress = segment_progress(program, clocks, time, rows)
    _set_duration(program, clocks, rows, current_durations(program, durations, clocks, progress, rows))
    clocks.touch_index[rows] = rows * FEET_COLUMNS + touch_foot(program)[phase]


def touch_foot(program: Program) -> np.ndarray:
    """(P,) the foot whose touch-down ends each phase (0 left, 1 right), NO_FOOT where none does."""
    swing = program.swing_side
    return np.where((program.exit == EXIT_SWING_CONTACT) & (swing >= 0), swing, NO_FOOT)


def tables(program: Program) -> dict[str, np.ndarray]:
    """The FSM's rules as per-phase and per-segment tables: what ``enter`` and ``advance`` look up.

    The native step (fsmtool/native) runs its exits and switches on exactly these, so both steps read
    one definition: a phase times out if ``timed``, ends on a touch-down of ``touch_foot``, goes to
    ``successor``; a due segment switches (to the next segment's ``seg_first``) at once where
    ``seg_immediate`` or ``never``, else when an exit of a ``cycle_end`` phase fires; ``ramped`` phases
    take their duration from the segment's ramp.
    """
    seg = program.segment
    return {
        "successor": program.successor, "segment": seg, "touch_foot": touch_foot(program),
        "timed": program.exit != EXIT_NEVER, "never": program.exit == EXIT_NEVER,
        "cycle_end": program.cycle_end,
        "ramped": np.isfinite(program.seg_duration_ramp[seg, 0]) & (program.exit == EXIT_TIMEOUT),
        "seg_end": program.seg_end, "seg_immediate": program.seg_switch == SWITCH_IMMEDIATE,
        "seg_first": program.seg_first, "seg_duration_ramp": program.seg_duration_ramp,
        "seg_gain_ramp": program.seg_gain_ramp,
    }


def touch_downs(clocks: Clocks, landed: np.ndarray, step: int) -> np.ndarray:
    """(n,) bool: the swing foot of a swing_contact phase touched down at control step ``step``.

    ``landed`` (n, 2) marks the feet on the ground now that were off it at the previous control step. A
    touch-down counts once the foot has been seen off the ground in this phase: the landing comes two or
    more control steps after the phase was entered.
    """
    padded = np.zeros((len(landed), FEET_COLUMNS), bool)
    padded[:, :2] = landed
    return padded.take(clocks.touch_index) & (step >= clocks.entry_step + 2)


def advance(program: Program, clocks: Clocks, durations: np.ndarray, step: int, time: float,
            touched: np.ndarray | None, active: np.ndarray) -> np.ndarray:
    """Fire the exits and switches due at control step ``step`` (``time``); returns the changed sims.

    ``touched`` (n,) bool are the touch-downs at this step (``touch_downs``), or None if no foot changed
    contact. ``durations`` (n, P) [s] are the per-simulation phase durations, read for the phases
    entered. Inactive simulations never change.
    """
    events = time >= clocks.wake
    if touched is not None:
        events |= touched
    rows = np.flatnonzero(events & active)
    if not len(rows):
        return _NONE
    phase = clocks.phase[rows]
    fired = time >= clocks.deadline[rows]
    if touched is not None:
        fired |= touched[rows]
    seg = program.segment[phase]
    due = time >= clocks.due_time[rows]
    # Leave a segment only where poses are close: at the end of a cycle, unless the segment says
    # immediate; a held pose (exit never) has no cycle to finish.
    switch = due & ((program.seg_switch[seg] == SWITCH_IMMEDIATE) | (program.exit[phase] == EXIT_NEVER)
                    | (fired & program.cycle_end[phase]))
    changed = fired | switch
    rows, phase, seg, switch = rows[changed], phase[changed], seg[changed], switch[changed]
    if not len(rows):
        return _NONE
    next_seg = np.minimum(seg + 1, len(program.seg_end) - 1)
    clocks.phase[rows] = np.where(switch, program.seg_first[next_seg], program.successor[phase])
    clocks.entry_time[rows] = time
    clocks.entry_step[rows] = step
    clocks.segment_start[rows[switch]] = time
    enter(program, clocks, durations, rows, time)
    return rows


def refresh_ramps(program: Program, clocks: Clocks, durations: np.ndarray, time: float) -> np.ndarray:
    """Re-evaluate ramped durations at ``time``; returns (n,) segment progress for the gain ramp."""
    progress = segment_progress(program, clocks, time)
    _set_duration(program, clocks, slice(None), current_durations(program, durations, clocks, progress))
    return progress


def freeze(clocks: Clocks, rows: np.ndarray) -> None:
    """Simulations ``rows`` stopped: their clocks raise no more events (they are never stepped again)."""
    clocks.deadline[rows] = np.inf
    clocks.due_time[rows] = np.inf
    clocks.wake[rows] = np.inf
    clocks.touch_index[rows] = rows * FEET_COLUMNS + NO_FOOT
