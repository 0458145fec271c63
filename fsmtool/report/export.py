"""simulate --export: the run's motion written for other tools, each format by its module (glTF, BVH) or
here (OpenSim's .mot, a table of angles), every file whole or not at all."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fsmtool.errors import UsageError
from fsmtool.report.bvh import bvh_text, token
from fsmtool.report.files import write_atomic
from fsmtool.report.gltf import gltf_text
from fsmtool.report.motion import Motion, motion_of

# format -> the file it writes
EXPORT_FILES = {"gltf": "motion.gltf", "bvh": "motion.bvh", "mot": "motion.mot"}


def hinges(motion: Motion) -> list[int]:
    """Every hinge joint of the biped's bodies, in the model's order."""
    import mujoco

    return [j for b in motion.bodies for j in motion.joints(b)
            if motion.model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE]


def mot_text(motion: Motion, name: str) -> str:
    """OpenSim's motion file: its header, then ``time`` and each hinge's angle [deg] per frame."""
    joints = hinges(motion)
    names = [token(motion.model.joint(j).name or f"joint{j}") for j in joints]
    angles = np.degrees(np.stack([motion.angle(j) for j in joints], axis=1)) if joints else \
        np.zeros((motion.time.size, 0))
    lines = [name, "version=1", f"nRows={motion.time.size}", f"nColumns={len(joints) + 1}", "inDegrees=yes",
             "endheader", "\t".join(["time", *names])]
    lines += ["\t".join([f"{t:.6f}", *(f"{a:.6f}" for a in row)]) for t, row in zip(motion.time, angles,
                                                                                     strict=True)]
    return "\n".join(lines) + "\n"


def export_formats(text: str) -> tuple[str, ...]:
    """The formats of ``--export gltf,bvh,mot``; UsageError naming an unknown one and the choices."""
    formats = tuple(dict.fromkeys(part.strip().lower() for part in text.split(",") if part.strip()))
    unknown = [f for f in formats if f not in EXPORT_FILES]
    if unknown or not formats:
        raise UsageError(f"--export {text!r}: {'no format given' if not formats else repr(unknown[0])}; "
                         f"give one or more of {', '.join(EXPORT_FILES)}, comma-separated")
    return formats


def write_exports(run, out: Path, formats, name: str) -> list[Path]:
    """Write the motion of recorded ``run`` into ``out`` in each of ``formats`` (EXPORT_FILES' keys)."""
    motion = motion_of(run)
    writers = {"gltf": lambda: gltf_text(motion, name), "bvh": lambda: bvh_text(motion),
               "mot": lambda: mot_text(motion, name)}
    return [write_atomic(out / EXPORT_FILES[f], writers[f]()) for f in formats]
