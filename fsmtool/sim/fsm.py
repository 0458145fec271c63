"""The FSM of every simulation in a batch at once: state clocks, exits, schedules and ramps on arrays."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fsmtool.sim.program import SWITCH_IMMEDIATE, Program

EXIT_TIMEOUT, EXIT_SWING_CONTACT, EXIT_NEVER = 0, 1, 2


@dataclass
class Clocks:
    """Per-simulation FSM state: current phase, time in it, and whether the swing foot has lifted."""

    phase: np.ndarray  # (n,) int
    time_in_phase: np.ndarray  # (n,) [s]
    swing_lifted: np.ndarray  # (n,) bool: the swing foot was off the ground at some point this phase
    segment_start: np.ndarray  # (n,) [s] when the current segment took over

    @classmethod
    def start(cls, program: Program, n_sim: int) -> Clocks:
        return cls(
            phase=np.full(n_sim, program.seg_first[0], dtype=int),
            time_in_phase=np.zeros(n_sim),
            swing_lifted=np.zeros(n_sim, bool),
            segment_start=np.zeros(n_sim),
        )


def segment_progress(program: Program, clocks: Clocks, time: float) -> np.ndarray:
    """(n,) fraction of the current segment's nominal span elapsed, in [0, 1]; ramps follow it."""
    seg = program.segment[clocks.phase]
    span = program.seg_end[seg] - clocks.segment_start
    with np.errstate(invalid="ignore", divide="ignore"):
        frac = (time - clocks.segment_start) / span
    return np.clip(np.nan_to_num(frac, nan=0.0, posinf=0.0), 0.0, 1.0)


def ramp(values: np.ndarray, progress: np.ndarray) -> np.ndarray:
    """Linear interpolation of (n, 2) from/to pairs at progress (n,)."""
    return values[:, 0] + (values[:, 1] - values[:, 0]) * progress


def current_durations(program: Program, durations: np.ndarray, clocks: Clocks,
                      progress: np.ndarray) -> np.ndarray:
    """(n,) [s] each simulation's current phase duration, with its segment's ramp where one applies."""
    rows = np.arange(len(clocks.phase))
    base = durations[rows, clocks.phase]
    seg_ramp = program.seg_duration_ramp[program.segment[clocks.phase]]
    ramped = ~np.isnan(seg_ramp[:, 0]) & (program.exit[clocks.phase] == EXIT_TIMEOUT)
    return np.where(ramped, ramp(np.nan_to_num(seg_ramp), progress), base)


def advance(program: Program, clocks: Clocks, time: float, dt: float, swing_contact: np.ndarray,
            durations: np.ndarray, active: np.ndarray) -> np.ndarray:
    """Advance the clocks by dt at ``time``; returns the (n,) mask of simulations that changed phase.

    ``durations`` (n,) are the current phases' durations, ``swing_contact`` (n,) whether each swing foot
    touches the ground now. A swing_contact exit fires on touch-down: contact after the foot has been
    off the ground in this phase, or when the duration runs out.
    """
    phase = clocks.phase
    clocks.time_in_phase += dt
    clocks.swing_lifted |= ~swing_contact
    exit_code = program.exit[phase]
    elapsed = clocks.time_in_phase >= durations - 1e-9
    fire = np.where(exit_code == EXIT_TIMEOUT, elapsed,
                    (exit_code == EXIT_SWING_CONTACT)
                    & (elapsed | (swing_contact & clocks.swing_lifted)))
    seg = program.segment[phase]
    last = len(program.seg_end) - 1
    due = (time >= program.seg_end[seg] - 1e-9) & (seg < last)
    # Leave a segment only where poses are close: at the end of a cycle, unless the segment says
    # immediate; a held pose (exit never) has no cycle to finish.
    switch = due & ((program.seg_switch[seg] == SWITCH_IMMEDIATE) | (exit_code == EXIT_NEVER)
                    | (fire & program.cycle_end[phase]))
    next_seg = np.minimum(seg + 1, last)
    new_phase = np.where(switch, program.seg_first[next_seg],
                         np.where(fire, program.successor[phase], phase))
    changed = (new_phase != phase) | fire | switch
    changed &= active
    clocks.phase = np.where(changed, new_phase, phase)
    clocks.time_in_phase[changed] = 0.0
    clocks.swing_lifted[changed] = False
    clocks.segment_start = np.where(switch & active, time, clocks.segment_start)
    return changed
