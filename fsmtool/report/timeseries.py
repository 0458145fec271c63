"""The recorded time series of a run as timeseries.npz (arrays plus the names that decode them) and as
timeseries.csv (a column per channel, its unit in the header)."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import numpy as np

from fsmtool.body.channels import leg_names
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
    arrays["leg_joints"] = np.array(leg_names(channels))
    arrays["readme"] = np.array(README)
    with atomic(path) as tmp, open(tmp, "wb") as handle:
        np.savez_compressed(handle, **arrays)
    return path


AXES = ("x", "y", "z")


def csv_columns(channels: tuple[str, ...]) -> list[tuple[str, str, list[str]]]:
    """Each recorded array with its unit and the names of its columns."""
    legs, feet = leg_names(channels), ("left", "right")
    return [("angle", "rad", [f"angle_{c}" for c in channels]),
            ("target", "rad", [f"target_{c}" for c in channels]),
            ("torque", "N m", [f"torque_{j}" for j in legs]),
            ("com", "m", [f"com_{a}" for a in AXES]),
            ("com_vel", "m/s", [f"com_vel_{a}" for a in AXES]),
            ("contact", "0/1", [f"contact_{f}" for f in feet])]


def write_csv(path: Path, ts: dict, state_names: list[str], stances: list[str],
              channels: tuple[str, ...]) -> Path:
    """timeseries.csv: a row per control step, a column per channel, "name [unit]" in the header.

    Numbers have 9 significant digits; an empty cell is a NaN (a stance hip has no target of its own).
    """
    columns = csv_columns(channels)
    header = ["time [s]", "state", "stance"] + [f"{name} [{unit}]" for key, unit, names in columns
                                                for name in names]
    phase = np.asarray(ts["phase"], int)
    blocks = [np.asarray(ts[key], float).reshape(len(phase), -1) for key, _, _ in columns]
    values = np.concatenate(blocks, axis=1)
    numbers = ",".join(["%.9g"] * values.shape[1])  # one % per row: fast for long runs
    # each phase's two text cells once, quoted as CSV wants them
    texts = [_cells(name, stance) for name, stance in zip(state_names, stances, strict=True)]
    with atomic(path) as tmp, open(tmp, "w", newline="", encoding="utf-8") as handle:
        csv.writer(handle, lineterminator="\n").writerow(header)
        for t, p, rest in zip(np.asarray(ts["time"], float).tolist(), phase.tolist(), values.tolist(),
                              strict=True):
            # only numbers are in `numbers % rest`: its "nan" can only be a NaN
            handle.write(f"{t:.9g},{texts[p]},{(numbers % tuple(rest)).replace('nan', '')}\n")
    return path


def _cells(*texts: str) -> str:
    """``texts`` as CSV cells joined by commas, quoted where they need it."""
    buffer = io.StringIO()
    csv.writer(buffer, lineterminator="").writerow(texts)
    return buffer.getvalue()
