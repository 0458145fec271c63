"""A simulate run folder read back: its manifest, metrics.json and timeseries.npz, bounded and checked.

Everything read here may come from anywhere: each file is a regular file within a size limit (read with
fsmtool/reading.py), the npz is never unpickled, every array's size is checked from its header
before numpy allocates it, and the arrays gait analysis indexes with are checked against each other.
"""

from __future__ import annotations

import io
import json
import os
import re
import struct
import zipfile
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fsmtool.body.channels import LEG_KINDS, channel, leg_names
from fsmtool.errors import UsageError
from fsmtool.findings import excerpt, printable, quote
from fsmtool.load.scalars import MAX_INT_DIGITS
from fsmtool.reading import read_limited
from fsmtool.spec import limits as L

MANIFEST = "fsmtool-run.json"  # fsmtool/cli/outputs.py writes it (not imported: that module is the CLI's)
MAX_JSON_BYTES = 64 * 1024 * 1024  # [bytes] a metrics.json; an hour's timeline is about 2 MB
MAX_NPZ_BYTES = 2 * 1024 ** 3  # [bytes] timeseries.npz: an hour at 0.5 ms is about 1 GB compressed
MAX_ARRAY_BYTES = 4 * 1024 ** 3  # [bytes] all its arrays unpacked (about 1.6 GB for that hour)
# The arrays gait analysis and compare read, with their column counts (None: one-dimensional; "channels":
# one a channel, "legs": one a leg channel, as the recorded channel names say: a 3D body has more).
NEEDED = {"time": None, "phase": None, "angle": "channels", "torque": "legs", "com": 3, "com_vel": 3,
          "contact": 2, "channels": None, "phase_segment": None, "phase_hip_world": 2, "segment_names": None}
# What each array holds: numbers within +-L.MAX_RECORDED ("real"), indices ("index"), names ("names"),
# foot contacts (booleans or 0/1). Nothing else is read: a `V8` or a string where numbers belong is refused.
KINDS = {"time": "real", "phase": "index", "angle": "real", "torque": "real", "com": "real",
         "com_vel": "real", "contact": "contact", "channels": "names", "phase_segment": "index",
         "phase_hip_world": "real", "segment_names": "names"}
# metrics.json's fields that compare reads: (required, what it must be, its bound); any other is not read.
# A dotted key is a field of an object, checked where its parents are objects. Of the gait compare reads
# the record of its reference (the key: whose curves to score it against again); its figures (human,
# scores, spatio-temporal) compare computes again from timeseries.npz, which is checked below.
METRICS = {"machine": (True, "name", None), "fell": (True, "bool", None),
           "simulated_s": (True, "number", (0.0, L.MAX_DURATION)),
           "kind": (False, ("machine", "composite"), None), "model": (False, "text", None),
           "mean_speed_mps": (False, "number", (-L.MAX_RUN_SPEED, L.MAX_RUN_SPEED)),
           "distance_m": (False, "number", (-L.MAX_RUN_DISTANCE, L.MAX_RUN_DISTANCE)),
           "sum_abs_joint_velocity": (False, "number", (0.0, L.MAX_RUN_EFFORT)),
           "gait": (False, "object", None), "gait.reference": (False, "object", None),
           "gait.reference.key": (True, "reference", None), "gait.reference.title": (False, "title", None)}
MAX_TITLE_LENGTH = 300  # [characters] of a reference's title (the shipped ones have at most 112)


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


def _no_constant(word: str):
    raise ValueError(f"{word} is not a JSON number")


def _integer(text: str) -> int:
    """An integer of the file, refused beyond the YAML reader's digits (Python refuses 4300 only)."""
    if len(text.lstrip("-")) > MAX_INT_DIGITS:
        raise ValueError(f"an integer of {len(text.lstrip('-'))} digits; at most {MAX_INT_DIGITS} are read")
    return int(text)


def _json(path: Path, shown: str) -> dict:
    try:
        value = json.loads(_read(path, MAX_JSON_BYTES, shown).decode("utf-8"), parse_constant=_no_constant,
                           parse_int=_integer)
    except (UnicodeDecodeError, ValueError) as exc:  # JSONDecodeError, NaN, too many digits
        raise UsageError(f"'{shown}' is not JSON ({printable(str(exc))[:200]})") from None
    except RecursionError:
        raise UsageError(f"'{shown}' is not JSON (nested deeper than the JSON reader goes)") from None
    if not isinstance(value, dict):
        raise UsageError(f"'{shown}' is not a JSON object")
    return value


def _shown(value) -> str:
    """A value of a file in a message: quoted and cut if a string or a number, its type otherwise."""
    if isinstance(value, bool) or value is None:
        return json.dumps(value)
    if isinstance(value, list | dict):
        return "a list" if isinstance(value, list) else "an object"
    if isinstance(value, str):
        return quote(value)
    shown, cut = excerpt(repr(value))
    return f"{shown}... ({len(repr(value))} digits)" if cut else shown


def _field_problem(value, want, bound) -> str | None:
    """What is wrong with one field of metrics.json, or None."""
    if want == "bool" and not isinstance(value, bool):
        return "must be true or false"
    if want == "number" and not L.finite_within(value, *bound):
        return f"must be a number from {bound[0]:g} to {bound[1]:g}"
    if want == "name" and not (isinstance(value, str) and re.search(L.NAME_PATTERN, value)):
        return "must be a plain name (1-64 letters, digits, '_', '.' or '-')"
    if want == "text" and not (isinstance(value, str) and 0 < len(value) <= L.MAX_NAME_LENGTH
                               and value.isprintable()):
        return f"must be a line of at most {L.MAX_NAME_LENGTH} printable characters"
    if want == "title" and not (isinstance(value, str) and 0 < len(value) <= MAX_TITLE_LENGTH
                                and value.isprintable()):
        return f"must be a line of at most {MAX_TITLE_LENGTH} printable characters"
    if want == "object" and not isinstance(value, dict):
        return "must be an object"
    if want == "reference":
        from fsmtool.analysis.reference import reference_keys

        if not (isinstance(value, str) and value in reference_keys()):
            return f"must be a shipped reference's key ({', '.join(reference_keys())})"
    if isinstance(want, tuple) and value not in want:
        return "must be " + " or ".join(f"'{w}'" for w in want)
    return None


def _field(metrics: dict, key: str) -> dict | None:
    """The object that holds the dotted ``key``'s field, or None where an object on the way is missing
    or null (a run without a gait; a run's gait not scored: reference null)."""
    node = metrics
    for part in key.split(".")[:-1]:
        node = node.get(part) if isinstance(node, dict) else None
    return node if isinstance(node, dict) else None


def check_metrics(metrics: dict, shown: str) -> dict:
    """``metrics`` (a run's metrics.json) when every field compare reads has its type and range."""
    for key, (required, want, bound) in METRICS.items():
        holder, name = _field(metrics, key), key.rsplit(".", 1)[-1]
        value = holder.get(name) if holder is not None else None
        if holder is None or name not in holder or (value is None and not required):
            if required and holder is not None and name not in holder:
                raise UsageError(f"'{shown}' lacks '{key}': it was written by an older fsmtool or by hand; "
                                 "simulate the machine again")
            continue
        problem = _field_problem(value, want, bound)
        if problem:
            raise UsageError(f"'{shown}': '{key}' {problem}, got {_shown(value)}")
    return metrics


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


def _members(data: bytes) -> None:
    """Refuse an archive of more than L.MAX_NPZ_MEMBERS members from its end-of-directory records alone,
    before zipfile walks (and numpy parses) the directory: the count and the directory's size both."""
    end = data.rfind(b"PK\x05\x06", max(0, len(data) - 22 - 0xFFFF))
    if end < 0 or end + 22 > len(data):
        raise ValueError("it is not a zip archive")
    *_, count, size, _, _ = struct.unpack("<4s4H2LH", data[end:end + 22])
    locator = data[max(0, end - 20):end]
    if locator[:4] == b"PK\x06\x07":  # a zip64 end record, whose figures zipfile takes instead
        at = struct.unpack("<4sLQL", locator)[2]
        for record in (data[max(0, end - 76):end - 20], data[at:at + 56]):  # before the locator, or where
            if len(record) == 56 and record[:4] == b"PK\x06\x06":      # it says: zipfile versions differ
                fields = struct.unpack("<4sQ2H2L4Q", record)  # entries here and in all, directory size
                count, size = max(count, *fields[6:8]), max(size, fields[8])
    if count > L.MAX_NPZ_MEMBERS or size > L.MAX_NPZ_MEMBERS * 1024:
        raise ValueError(f"it has {count} members in a directory of {size} bytes; a run writes "
                         f"at most {L.MAX_NPZ_MEMBERS}")


def _npz(path: Path, shown: str) -> dict[str, np.ndarray]:
    data = _read(path, MAX_NPZ_BYTES, shown)
    try:
        _members(data)
        with zipfile.ZipFile(io.BytesIO(data)) as archive:
            total = 0
            for info in archive.infolist():
                if info.compress_type not in (zipfile.ZIP_STORED, zipfile.ZIP_DEFLATED) or info.flag_bits & 1:
                    raise ValueError(f"member {quote(info.filename)} is encrypted or compressed otherwise "
                                     "than numpy writes (stored or deflated)")
                with archive.open(info) as member:
                    shape, dtype = _header(member, info.filename, shown)
                total += int(np.prod(shape, dtype=object)) * dtype.itemsize
                if total > MAX_ARRAY_BYTES:
                    raise ValueError(f"its arrays unpack to more than {MAX_ARRAY_BYTES} bytes")
        with np.load(io.BytesIO(data), allow_pickle=False) as npz:
            return {k: npz[k] for k in npz.files if k in NEEDED}
    except (ValueError, OSError, zipfile.BadZipFile, EOFError, struct.error, zlib.error,
            NotImplementedError, RuntimeError) as exc:
        raise UsageError(f"'{shown}' is not a readable timeseries.npz: {printable(str(exc))[:200]}") from None


def _kind_problem(value: np.ndarray, kind: str) -> str | None:
    """What is wrong with the values of one array of kind ``kind`` (KINDS), or None."""
    if kind == "names":
        if value.dtype.kind != "U" or not all(re.search(L.NAME_PATTERN, n) for n in value.ravel().tolist()):
            return "must hold plain names (1-64 letters, digits, '_', '.' or '-')"
    elif kind == "contact":
        if value.dtype.kind not in "biu" or (value.size and not np.isin(value, (0, 1)).all()):
            return "must hold booleans"
    elif value.dtype.kind not in "iu" + ("f" if kind == "real" else ""):
        return f"must hold {'numbers' if kind == 'real' else 'integers'}, not {value.dtype.str}"
    elif kind == "real" and value.size and not (np.isfinite(value).all()
                                                and np.abs(value).max() <= L.MAX_RECORDED):
        return f"must hold finite numbers within +-{L.MAX_RECORDED:g}"
    return None


def _check_kinds(arrays: dict, shown: str) -> None:
    """Each array holds what a recording holds (KINDS); time runs forward within MAX_DURATION."""
    for key, kind in KINDS.items():
        problem = _kind_problem(arrays[key], kind)
        if problem:
            raise UsageError(f"'{shown}': array '{key}' {problem}")
    time = arrays["time"]
    if time.ndim == 1 and time.size and (time.min() < 0 or time.max() > L.MAX_DURATION
                                         or (np.diff(time) <= 0).any()):
        raise UsageError(f"'{shown}': array 'time' must run forward from 0 to at most {L.MAX_DURATION:g} s")


def _check_arrays(arrays: dict, shown: str) -> None:
    missing = [k for k in NEEDED if k not in arrays]
    if missing:
        raise UsageError(f"'{shown}' lacks {', '.join(missing)}: it was written by an older fsmtool; "
                         "simulate the machine again")
    _check_kinds(arrays, shown)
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


def _present(path: Path) -> bool:
    """Whether anything is at ``path``: a symlink loop or a broken link is (reading it says what it is)."""
    return os.path.lexists(path)


def read_run(folder: str | Path) -> RunFolder:
    """The run in ``folder`` (a `fsmtool simulate --out` folder with its report); UsageError otherwise."""
    path, name = Path(folder), printable(str(folder))  # a message never prints a control character
    if not path.is_dir():
        raise UsageError(f"'{name}' is not a folder; compare reads run folders "
                         "(fsmtool simulate --out DIR)")
    if not _present(path / MANIFEST):
        raise UsageError(f"'{name}' is not an fsmtool run folder: it has no {MANIFEST} "
                         "(fsmtool simulate --out DIR writes one)")
    manifest = _json(path / MANIFEST, f"{name}/{MANIFEST}")
    verb = manifest.get("verb")
    if verb != "simulate":
        hint = f"; simulate its best machine: fsmtool simulate {name}/best.yaml --out DIR" \
            if verb == "optimize" else ""
        raise UsageError(f"'{name}' is a folder of 'fsmtool {excerpt(str(verb))[0]}', not of a "
                         f"simulation{hint}")
    metrics = check_metrics(_json(path / "metrics.json", f"{name}/metrics.json"), f"{name}/metrics.json")
    if not _present(path / "timeseries.npz"):
        raise UsageError(f"'{name}' holds no timeseries.npz: it was simulated with --no-report; "
                         "simulate it again without --no-report")
    arrays = _npz(path / "timeseries.npz", f"{name}/timeseries.npz")
    _check_arrays(arrays, f"{name}/timeseries.npz")
    return RunFolder(path, metrics, arrays)
