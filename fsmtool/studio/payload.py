"""What the studio page shows of one run, as plain JSON: the body's geoms frame by frame, the states, the
channels against their targets, the gait cycle against the human band, the findings and the knobs."""

from __future__ import annotations

import numpy as np

FRAME_RATE = 30.0  # [1/s] frames of the motion sent to the page
DIGITS = 4  # decimals kept: 0.1 mm and 1e-4 of a rotation, finer than a screen shows
DRAWN = {2: "sphere", 3: "capsule", 4: "ellipsoid", 5: "cylinder", 6: "box"}  # mjtGeom -> the page's name


def clean(values: np.ndarray) -> list:
    """``values`` rounded, as lists, a non-finite number as None (JSON has no NaN)."""
    rounded = np.round(np.asarray(values, float), DIGITS)
    if np.isfinite(rounded).all():
        return rounded.tolist()
    return np.where(np.isfinite(rounded), rounded, None).tolist()


def geoms(model) -> tuple[list[int], list[dict]]:
    """The geoms the page draws (every solid one; planes are the ground line), with their shape."""
    ids, out = [], []
    for g in range(model.ngeom):
        kind = DRAWN.get(int(model.geom_type[g]))
        if kind is None or model.geom_rgba[g][3] == 0:
            continue
        ids.append(g)
        out.append({"type": kind, "size": [round(float(v), DIGITS) for v in model.geom_size[g]],
                    "rgba": [round(float(v), 3) for v in model.geom_rgba[g]]})
    return ids, out


def frames(model, qpos: np.ndarray, ids: list[int]) -> list[list[float]]:
    """Per frame, each drawn geom's world position (3) and orientation matrix (9), flat."""
    import mujoco

    data = mujoco.MjData(model)
    out = []
    for row in qpos:
        data.qpos[:] = row
        mujoco.mj_kinematics(model, data)
        both = np.concatenate([data.geom_xpos[ids], data.geom_xmat[ids]], axis=1)
        out.append(clean(both.ravel()))
    return out


def channels(run, times: np.ndarray) -> dict:
    """The channels' angles and targets [rad] at the frame times, and the state shown at each."""
    ts = run.timeseries
    rows = np.clip(np.searchsorted(ts["time"], times), 0, len(ts["time"]) - 1)
    return {"names": list(run.program.channel_set.names),
            "angle": clean(ts["angle"][rows]), "target": clean(ts["target"][rows]),
            "phase": ts["phase"][rows].astype(int).tolist(),
            "labels": [f"{p.state} ({p.stance})" for p in run.program.phases]}


def gait(run, reference: str | None) -> dict | None:
    """The mean cycle of thigh, knee and ankle [deg] against the human band (mean, sd), or None."""
    from fsmtool.analysis.cycles import N_POINTS
    from fsmtool.analysis.gait import analyse
    from fsmtool.analysis.normative import SAGITTAL, clinical_cycles, human_band
    from fsmtool.analysis.reference import choose
    from fsmtool.analysis.series import run_series

    analysis = analyse(run_series(run), reference=reference)
    part = next((p for p in analysis.segments if len(p.cycles)), None)
    if part is None or part.trunk is None:
        return None
    percent = np.linspace(0.0, 100.0, N_POINTS)
    sides = np.array([c.side for c in part.cycles])
    curves = clinical_cycles(part.angle, part.trunk, part.spatial, sides)
    ref = choose(reference, run.metrics.get("mean_speed_mps"))
    out = {"percent": percent.tolist(), "reference": ref.key, "variables": {}}
    for name in SAGITTAL:
        mean, sd = human_band(name, percent, ref)
        out["variables"][name] = {"mean": clean(curves[name].mean(axis=0)), "human": clean(mean),
                                  "sd": clean(sd)}
    return out


def of_run(run, reference: str | None = None) -> dict:
    """The page's data of one recorded run with a film (fsmtool.sim.trial.SimulationRun)."""
    model = run.world.model
    ids, shapes = geoms(model)
    times = np.asarray(run.film.frame_times)
    metrics = run.metrics
    return {"spatial": bool(run.program.channel_set.spatial), "times": clean(times),
            "geoms": shapes, "frames": frames(model, np.asarray(run.film.frames), ids),
            "channels": channels(run, times), "gait": gait(run, reference),
            "metrics": {k: metrics.get(k) for k in ("fell", "fall_time_s", "fall_reason", "distance_m",
                                                   "mean_speed_mps", "steps", "duration_s")}}
