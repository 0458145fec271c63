"""The fall rules: when a simulation has fallen, as thresholds, a linear screen and the exact test.

metrics.MetricsAccumulator applies the exact test (fall_of) where the screen fires; the native step
(step.c) runs the same rules from these numbers.
"""

from __future__ import annotations

import numpy as np

from fsmtool.body.bind import hip_lever_bound
from fsmtool.body.biped import Biped
from fsmtool.sim.explain import diverged_details, fall_details
from fsmtool.sim.feedback import Layout
from fsmtool.spec.limits import MAX_TORSO_TILT

# A fall: the hips closer than this to the lower ankle, the torso pitched past this, or any body but a
# foot on the ground. Standing, biped2d's hips are 0.90 m above the ankles; a deep crouch keeps them > 0.6 m.
FALL_HIP_SHARE = 0.5  # [-] of the standing hip-to-ankle height (biped2d: 0.45 of 0.90 m)
FALL_TORSO_PITCH = MAX_TORSO_TILT  # [rad] |torso pitch|, and |roll| on a 3D body


def fall_hip_height(biped: Biped) -> float:
    """[m] the hips closer than this to the lower ankle are a fall (rounded: a model's figure, not noise)."""
    return round(FALL_HIP_SHARE * biped.leg_length, 6)


def fall_rules(biped: Biped, layout: Layout) -> tuple[np.ndarray, np.ndarray]:
    """(width, 8) matrix R and bounds b: a simulation whose row x has x @ R <= b everywhere stands.

    The converse needs the exact test (fall_of): the hip-height rule is on the lower
    ankle, so the linear screen tests the sum of both ankles' gaps, which a fall always brings below
    twice the limit. A non-finite qpos or qvel makes every product NaN, and NaN <= b is false.
    """
    tilts = _tilt_channels(biped)
    rules = np.zeros((layout.width, 1 + 2 * len(tilts) + len(biped.nonfoot_contact)))
    bounds = np.zeros(rules.shape[1])
    ankle_z = layout.sensor + biped.ankle_pos + 2
    rules[ankle_z, 0] = 1.0
    rules[biped.root_z, 0] = -2.0
    # the hips' lowest height over the pitch axis while the pitch rule holds (0 where they sit on it)
    lowest = biped.hip_height - biped.root_z0 + hip_lever_bound(biped, FALL_TORSO_PITCH)
    bounds[0] = 2.0 * (lowest - fall_hip_height(biped))
    for t, ch in enumerate(tilts):  # |pitch| (and on a 3D body |roll|) <= FALL_TORSO_PITCH
        tilt, sign, offset = biped.angle_col[ch], biped.channel_sign[ch], biped.channel_offset[ch]
        # the convention's angle is sign * (qpos - offset)
        rules[tilt, 1 + 2 * t], rules[tilt, 2 + 2 * t] = sign, -sign
        bounds[1 + 2 * t] = FALL_TORSO_PITCH + sign * offset
        bounds[2 + 2 * t] = FALL_TORSO_PITCH - sign * offset
    first = 1 + 2 * len(tilts)
    for k, column in enumerate(biped.nonfoot_contact):
        rules[layout.sensor + column, first + k] = 1.0
    return rules, bounds


def fall_of(biped: Biped, layout: Layout, x: np.ndarray, hip_limit: float) -> tuple[str, dict] | None:
    """The exact fall rules on one simulation's observation row ``x``: the reason and fields of its fall
    (explain.fall_details), or None while it stands; ``hip_limit`` [m] is fall_hip_height's."""
    ankle_z = x[layout.sensor + biped.ankle_pos + 2]
    hip_height = biped.hip_z(x) - ankle_z.min()
    pitch = biped.torso_pitch(x)
    roll = biped.torso_roll(x)
    nonfoot = x[layout.sensor + biped.nonfoot_contact] > 0
    if not np.isfinite(x[:layout.sensor]).all():
        return "diverged: non-finite state", diverged_details()
    if nonfoot.any():
        cause = "body-contact"
    elif hip_height < hip_limit:
        cause = "hips-low"
    elif abs(pitch) > FALL_TORSO_PITCH:
        cause = "torso-pitch"
    elif roll is not None and abs(roll) > FALL_TORSO_PITCH:
        cause = "torso-roll"
    else:
        return None
    bodies = [name for name, on in zip(biped.nonfoot_names, nonfoot, strict=True) if on]
    return fall_details(cause, pitch, float(hip_height), bodies, hip_limit, FALL_TORSO_PITCH, roll)


def _tilt_channels(biped: Biped) -> tuple[int, ...]:
    """The trunk channels whose tilt is a fall: the pitch, and the roll of a 3D body."""
    channels = biped.channel_set
    return (0, channels.index("torso_roll")) if channels.spatial else (0,)
