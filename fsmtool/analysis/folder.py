"""A simulate run folder read back: its manifest, metrics.json and timeseries.npz, bounded and checked.

Everything read here may come from anywhere: each file is a regular file within a size limit (read with
fsmtool/load/reading.py), the npz is never unpickled, every array's size is checked from its header
before numpy allocates it, and the arrays gait analysis indexes with are checked against each other.
"""

from __future__ import annotations

import io
import json
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fsmtool.body.channels import LEG_KINDS, channel, leg_names
from fsmtool.errors import UsageError
from fsmtool.load.reading import read_limited

MANIFEST = "fsmtool-run.json"  # fsmtool/cli/outputs.py writes it (not imported: that module is the CLI's)
MAX_JSON_BYTES = 64 * 1024 * 1024  # [bytes] a metrics.json; an hour's timeline is about 2 MB
MAX_NPZ_BYTES = 2 * 1024 ** 3  # [bytes] timeseries.npz: an hour at 0.5 ms is about 1 GB compressed
MAX_ARRAY_BYTES = 4 * 1024 ** 3  # [bytes] all its arrays unpacked (about 1.6 GB for that hour)
# The arrays gait analysis and compare read, with their column counts (None: one-dimensional; "channels":
# one a channel, "legs": one a leg channel, as the recorded channel names say: a 3D body has more).
NEEDED = {"time": None, "phase": None, "angle": "channels", "torque": "legs", "com": 3, "com_vel": 3,
          "contact": 2, "channels": None, "phase_segment": None, "phase_hip_world": 2, "segment_names": None}


@dataclass(frozen=True)
class RunFolder:
    """What compare needs of one run folder."""

    path: Path
    metrics: dict
    arrays: dict[str, np.ndarray]


def _read(path: Path, limit: int, shown: str) -> bytes:
    data, problem = read_limited(path, limit)
    if problem is None:
        return data
    if problem.reason == "too-large":
        raise UsageError(f"'{shown}' is larger than {limit} bytes; fsmtool reads no larger run file")
    raise UsageError(f"'{shown}' {problem.message}")


def _json(path: Path, shown: str) -> dict:
    try:
        value = json.loads(_read(path, MAX_JSON_BYTES, shown).decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise UsageError(f"'{shown}' is not JSON ({exc})") from None
    if not isinstance(value, dict):
        raise UsageError(f"'{shown}' is not a JSON object")
    return value


def _header(member, name: str, shown: str) -> tuple[tuple, np.dtype]:
    """(shape, dtype) from a .npy member's header, read before its data."""
    version = np.lib.format.read_magic(member)
    read = {(1, 0): np.lib.format.read_array_header_1_0, (2, 0): np.lib.format.read_array_header_2_0}
    if version not in read:
        raise ValueError(f"array '{name}' has npy format {version}")
    shape, _, dtype = read[version](member, max_header_size=10_000)
    if dtype.hasobject:
        raise ValueError(f"array '{name}' holds Python objects (fsmtool never unpickles)")
    return shape, dtype


def _npz(path: Path, shown: str) -> dict[str, np.ndarray]:
    data = _read(path, MAX_NPZ_BYTES, shown)
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as archive:
            total = 0
            for info in archive.infolist():
                with archive.open(info) as member:
                    shape, dtype = _header(member, info.filename, shown)
                total += int(np.prod(shape, dtype=object)) * dtype.itemsize
                if total > MAX_ARRAY_BYTES:
                    raise ValueError(f"its arrays unpack to more than {MAX_ARRAY_BYTES} bytes")
        with np.load(io.BytesIO(data), allow_pickle=False) as npz:
            return {k: npz[k] for k in npz.files if k in NEEDED}
    except (ValueError, OSError, zipfile.BadZipFile, EOFError) as exc:
        raise UsageError(f"'{shown}' is not a readable timeseries.npz: {exc}") from None


def _check_arrays(arrays: dict, shown: str) -> None:
    missing = [k for k in NEEDED if k not in arrays]
    if missing:
        raise UsageError(f"'{shown}' lacks {', '.join(missing)}: it was written by an older fsmtool; "
                         "simulate the machine again")
    steps = arrays["time"].shape[0] if arrays["time"].ndim == 1 else -1
    if steps < 2:
        raise UsageError(f"'{shown}' records {max(steps, 0)} control steps; a run has at least two")
    names = tuple(str(c) for c in arrays["channels"].tolist()) if arrays["channels"].ndim == 1 else ()
    if len(names) <= channel(LEG_KINDS[-1], 1):  # the sagittal channels gait analysis reads by index
        raise UsageError(f"'{shown}' records the channels {list(names)}, fewer than a biped has")
    counts = {"channels": len(names), "legs": len(leg_names(names))}
    for key, columns in NEEDED.items():
        columns = counts.get(columns, columns)
        value = arrays[key]
        rows = steps if key in ("time", "phase", "angle", "torque", "com", "com_vel", "contact") else None
        if (columns is None and value.ndim != 1) or (columns is not None and value.shape[1:] != (columns,)) \
                or (rows is not None and value.shape[0] != rows):
            raise UsageError(f"'{shown}': array '{key}' has shape {value.shape}, not that of a recording")
    n_phase, n_seg = arrays["phase_segment"].shape[0], arrays["segment_names"].shape[0]
    if arrays["phase_hip_world"].shape[0] != n_phase:
        raise UsageError(f"'{shown}': phase_hip_world has {arrays['phase_hip_world'].shape[0]} phases, "
                         f"phase_segment {n_phase}")
    for key, bound in (("phase", n_phase), ("phase_segment", n_seg)):
        value = arrays[key]
        if value.dtype.kind not in "iu" or (value.size and (value.min() < 0 or value.max() >= bound)):
            raise UsageError(f"'{shown}': array '{key}' holds indices outside 0..{bound - 1}")


def read_run(folder: str | Path) -> RunFolder:
    """The run in ``folder`` (a `fsmtool simulate --out` folder with its report); UsageError otherwise."""
    path = Path(folder)
    if not path.is_dir():
        raise UsageError(f"'{folder}' is not a folder; compare reads run folders "
                         "(fsmtool simulate --out DIR)")
    if not (path / MANIFEST).exists():
        raise UsageError(f"'{folder}' is not an fsmtool run folder: it has no {MANIFEST} "
                         "(fsmtool simulate --out DIR writes one)")
    manifest = _json(path / MANIFEST, f"{folder}/{MANIFEST}")
    verb = manifest.get("verb")
    if verb != "simulate":
        hint = f"; simulate its best machine: fsmtool simulate {folder}/best.yaml --out DIR" \
            if verb == "optimize" else ""
        raise UsageError(f"'{folder}' is a folder of 'fsmtool {verb}', not of a simulation{hint}")
    if not (path / "timeseries.npz").exists():
        raise UsageError(f"'{folder}' holds no timeseries.npz: it was simulated with --no-report; "
                         "simulate it again without --no-report")
    metrics = _json(path / "metrics.json", f"{folder}/metrics.json")
    arrays = _npz(path / "timeseries.npz", f"{folder}/timeseries.npz")
    _check_arrays(arrays, f"{folder}/timeseries.npz")
    return RunFolder(path, metrics, arrays)
