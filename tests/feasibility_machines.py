"""Machines built directly as spec objects for the feasibility tests (no loader needed)."""

from __future__ import annotations

from fsmtool.spec.machine import Exit, Gains, Machine, Stance, State

GAINS = {"torso": Gains(300, 30), "hip": Gains(300, 30), "knee": Gains(300, 30), "ankle": Gains(300, 30)}
STAND_GAINS = {**GAINS, "ankle": Gains(1000, 100)}


def simbicon_walk(**changes) -> Machine:
    """SIMBICON's published 2D walk (Yin et al. 2007, table 1), half a cycle, mirrored."""
    states = (
        State("swing", 0.3, Exit.TIMEOUT, Stance.LEFT,
              {"torso": 0.0, "swing_hip": 0.5, "swing_knee": -1.1, "swing_ankle": 0.6,
               "stance_knee": -0.05, "stance_ankle": 0.0}),
        State("contact", 0.6, Exit.SWING_CONTACT, Stance.LEFT,
              {"torso": 0.0, "swing_hip": -0.1, "swing_knee": -0.05, "swing_ankle": 0.15,
               "stance_knee": -0.1, "stance_ankle": 0.2}),
    )
    return Machine("simbicon_walk", states, GAINS, symmetric=True, **changes)


def stand(**targets) -> Machine:
    """A held double-support pose."""
    pose = {"torso": 0.0, "stance_knee": -0.05, "stance_ankle": 0.0, **targets}
    return Machine("stand", (State("stand", 1.0, Exit.NEVER, Stance.BOTH, pose),), STAND_GAINS)
