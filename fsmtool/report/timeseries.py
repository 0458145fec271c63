"""The recorded time series of a run as timeseries.npz (arrays plus the names that decode them) and as
timeseries.csv (a column per channel, its unit in the header)."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import numpy as np

from fsmtool.body.channels import leg_names
from fsmtool.report.files import atomic
from fsmtool.report.fixed import fits, fixed_cells, text_cell, text_cells
from fsmtool.spec.model import SIDE_NAMES

# What each array holds, for the file's own `readme` entry and docs/report.md.
README = """time [s] (T,); phase (T,) index into state_names; angle, target (T, 7) [rad] in channel order \
(torso and swing hip in the world frame, as their targets); torque (T, 6) [N m] in leg_joints order; \
com, com_vel (T, 3) [m], [m/s]; contact (T, 2) bool, left and right foot on the ground."""


def write_timeseries(path: Path, ts: dict, state_names: list[str], channels: tuple[str, ...]) -> Path:
    """Write ``ts`` (fsmtool.sim.trial's record) to ``path`` whole or not at all."""
    arrays = {key: np.asarray(value) for key, value in ts.items()}
    arrays["state_names"] = np.array(state_names)
    arrays["channels"] = np.array(channels)
    arrays["leg_joints"] = np.array(leg_names(channels))
    arrays["readme"] = np.array(README)
    with atomic(path) as tmp, open(tmp, "wb") as handle:
        np.savez_compressed(handle, **arrays)
    return path


AXES = ("x", "y", "z")


# decimals of each unit in timeseries.csv: 1 us, 1 urad, 1 um, 1 um/s, 1 mN m (the npz keeps every digit)
DECIMALS = {"s": 6, "rad": 6, "m": 6, "m/s": 6, "N m": 3, "0/1": 0}
BLOCK = 4096  # rows formatted at once: about 15 MB of numpy scratch


def csv_columns(channels: tuple[str, ...]) -> list[tuple[str, str, list[str]]]:
    """Each recorded array with its unit and the names of its columns."""
    legs, feet = leg_names(channels), SIDE_NAMES
    return [("angle", "rad", [f"angle_{c}" for c in channels]),
            ("target", "rad", [f"target_{c}" for c in channels]),
            ("torque", "N m", [f"torque_{j}" for j in legs]),
            ("com", "m", [f"com_{a}" for a in AXES]),
            ("com_vel", "m/s", [f"com_vel_{a}" for a in AXES]),
            ("contact", "0/1", [f"contact_{f}" for f in feet])]


def write_csv(path: Path, ts: dict, state_names: list[str], stances: list[str],
              channels: tuple[str, ...]) -> Path:
    """timeseries.csv: a row per control step, a column per channel, "name [unit]" in the header.

    Numbers are fixed-point to their unit's DECIMALS (trailing zeros dropped); an empty cell is a NaN (a
    stance hip has no target of its own).
    """
    columns = csv_columns(channels)
    header = ["time [s]", "state", "stance"] + [f"{name} [{unit}]" for key, unit, names in columns
                                                for name in names]
    phase = np.asarray(ts["phase"], int)
    time = np.asarray(ts["time"], float).reshape(-1, 1)
    values = np.concatenate([np.asarray(ts[key], float).reshape(len(phase), -1) for key, _, _ in columns],
                            axis=1)
    decimals = np.array([DECIMALS[unit] for _, unit, names in columns for _ in names])
    separators = b"," * (values.shape[1] - 1) + b"\n"
    # each phase's two text cells once, quoted as CSV wants them, the comma before the numbers included
    texts = text_cells([f"{_cells(n, s)},".encode() for n, s in zip(state_names, stances, strict=True)])
    with atomic(path) as tmp, open(tmp, "wb") as handle:
        handle.write((",".join(_cells(h) for h in header) + "\n").encode())
        for start in range(0, len(phase), BLOCK):
            rows = slice(start, start + BLOCK)
            if fits(time[rows]) and fits(values[rows]):
                t = fixed_cells(time[rows], np.array([DECIMALS["s"]]), b",")
                number = fixed_cells(values[rows], decimals, separators)
                text = (texts[0][phase[rows]], texts[1][phase[rows]])
                parts = [np.concatenate(part, axis=1) for part in zip(t, text, number, strict=True)]
                handle.write(parts[0][parts[1]].tobytes())
            else:  # a number too large for fixed point (a blown-up run): these rows as %.9g
                handle.write(_fallback(time[rows, 0], phase[rows], values[rows], state_names, stances))
    return path


def _fallback(time, phase, values, state_names, stances) -> bytes:
    """Rows as ``%.9g`` text, one % per row (only numbers are in it, so its "nan" can only be a NaN)."""
    numbers = ",".join(["%.9g"] * values.shape[1])
    texts = [_cells(name, stance) for name, stance in zip(state_names, stances, strict=True)]
    rows = zip(time.tolist(), phase.tolist(), values.tolist(), strict=True)
    return "".join(f"{t:.9g},{texts[p]},{(numbers % tuple(rest)).replace('nan', '')}\n"
                   for t, p, rest in rows).encode()


def _cells(*texts: str) -> str:
    """``texts`` as CSV cells joined by commas, quoted where they need it, each made safe (text_cell: no
    control character, no formula)."""
    buffer = io.StringIO()
    csv.writer(buffer, lineterminator="").writerow([text_cell(t) for t in texts])
    return buffer.getvalue()
