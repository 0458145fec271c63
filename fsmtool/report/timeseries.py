"""The recorded time series of a run as timeseries.npz: arrays plus the names that decode them."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fsmtool.report.files import atomic

# What each array holds, for the file's own `readme` entry and docs/report.md.
README = """time [s] (T,); phase (T,) index into state_names; angle, target (T, 7) [rad] in channel order \
(torso and swing hip in the world frame, as their targets); torque (T, 6) [N m] in leg_joints order; \
com, com_vel (T, 3) [m], [m/s]; contact (T, 2) bool, left and right foot on the ground."""


def write_timeseries(path: Path, ts: dict, state_names: list[str], channels: tuple[str, ...]) -> Path:
    """Write ``ts`` (fsmtool.sim.simulate's record) to ``path`` whole or not at all."""
    arrays = {key: np.asarray(value) for key, value in ts.items()}
    arrays["state_names"] = np.array(state_names)
    arrays["channels"] = np.array(channels)
    arrays["leg_joints"] = np.array(channels[1:])
    arrays["readme"] = np.array(README)
    with atomic(path) as tmp, open(tmp, "wb") as handle:
        np.savez_compressed(handle, **arrays)
    return path
