"""What counts as a foot strike, for the run's metrics and for the gait analysis alike.

Kept in a module of its own so that reading a run folder back (fsmtool compare) does not import the
interpreter for one number.
"""

from __future__ import annotations

# A foot strike counts when a foot lands after this long in the air: heel-toe chatter is not a step.
STRIKE_MIN_AIRTIME = 0.05  # [s]
