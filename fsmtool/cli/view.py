"""``fsmtool view``: simulate a machine (in a scenario) and play it in MuJoCo's viewer, state shown."""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

from fsmtool.errors import FsmtoolError, UsageError

FRAME_RATE = 60  # [1/s] states kept for playback
NO_DISPLAY = ("fsmtool view needs a display, and none is set (DISPLAY and WAYLAND_DISPLAY are empty); "
              "on a headless machine use `fsmtool simulate MACHINE --video` to get report.mp4")


def add_parser(parser) -> None:
    parser.add_argument("file", help="machine or composite YAML file")
    parser.add_argument("--scenario", metavar="FILE", help="scenario YAML: terrain, friction, pushes, balls")
    parser.add_argument("--duration", metavar="S", help="simulated time [s] (default: the scenario's, "
                        "else 10 s for a machine)")
    parser.add_argument("--speed", metavar="X", default="1",
                        help="playback speed, 1 = real time (default 1)")


def has_display(environ=os.environ, platform: str = sys.platform) -> bool:
    """Whether an interactive window can open: always on macOS and Windows, with DISPLAY on Linux."""
    if not platform.startswith("linux"):
        return True
    return bool(environ.get("DISPLAY") or environ.get("WAYLAND_DISPLAY"))


def run(args) -> int:
    from fsmtool.cli.progress import ProgressBar
    from fsmtool.cli.simulate import _positive, _scenario

    if not has_display():
        raise FsmtoolError(NO_DISPLAY)
    if os.environ.get("MUJOCO_GL") in ("egl", "osmesa"):
        os.environ.pop("MUJOCO_GL")  # offscreen-only backends: the viewer needs a window (glfw)
    from fsmtool.load import load_file
    from fsmtool.report.plots import state_labels
    from fsmtool.sim.simulate import simulate

    path = Path(args.file)
    if not path.is_file():
        raise UsageError(f"no such file: '{path}'")
    speed = _positive(args.speed)
    duration = _positive(args.duration) if args.duration is not None else None
    spec = load_file(path)
    scenario = _scenario(args.scenario) if args.scenario is not None else None
    bar = ProgressBar("simulating")
    try:
        result = simulate(spec, duration=duration, scenario=scenario, record=True, frame_rate=FRAME_RATE,
                          progress=bar)
    finally:
        bar.close()
    from fsmtool.report.video import frame_labels

    names = [f"{label}  (stance {p.stance})" for label, p in
             zip(state_labels(result.program), result.program.phases, strict=True)]
    labels = frame_labels(result.world.frame_times, result.timeseries, names)
    status = "FELL at {:.2f} s: {}".format(result.metrics["fall_time_s"], result.metrics["fall_reason"]) \
        if result.metrics["fell"] else "no fall"
    print(f"{spec.name}: {status}; playing {len(labels) / FRAME_RATE:.1f} s in the viewer "
          "(space: pause, backspace: restart, close the window to quit)", file=sys.stderr)
    play(result.world.model, result.world.frames, labels, speed)
    return 0


def play(model, frames, labels: list[str], speed: float) -> None:
    """Play the kept states in mujoco.viewer at ``speed`` times real time, looping, until it is closed."""
    import mujoco
    import mujoco.viewer

    data = mujoco.MjData(model)
    control = {"paused": False, "restart": False}

    def key(code: int) -> None:
        if code == 32:  # space
            control["paused"] = not control["paused"]
        elif code == 259:  # backspace
            control["restart"] = True

    try:
        viewer = mujoco.viewer.launch_passive(model, data, key_callback=key)
    except Exception as exc:  # noqa: BLE001 - any window-system failure means the same to the user
        raise FsmtoolError(f"cannot open MuJoCo's viewer: {exc}") from None
    camera = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, "follow")
    with viewer:
        if camera >= 0:
            viewer.cam.type, viewer.cam.fixedcamid = mujoco.mjtCamera.mjCAMERA_FIXED, camera
        index, clock = 0, time.perf_counter()
        while viewer.is_running():
            if control["restart"]:
                index, clock, control["restart"] = 0, time.perf_counter(), False
            if not control["paused"]:
                index = int((time.perf_counter() - clock) * FRAME_RATE * speed) % len(frames)
            else:
                clock = time.perf_counter() - index / (FRAME_RATE * speed)
            with viewer.lock():
                data.qpos[:] = frames[index]
                mujoco.mj_forward(model, data)
                viewer.set_texts((mujoco.mjtFontScale.mjFONTSCALE_150, mujoco.mjtGridPos.mjGRID_TOPLEFT,
                                  "state", labels[index]))
            viewer.sync()
            time.sleep(1.0 / FRAME_RATE)
