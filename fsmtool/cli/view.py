"""``fsmtool view``: run a machine (in a scenario) live in MuJoCo's viewer, its current state shown."""

from __future__ import annotations

import os
import re
import sys
import time

from fsmtool.errors import FsmtoolError, UsageError

FRAME_RATE = 60  # [1/s] viewer refreshes per second of simulated time
SPACE, BACKSPACE = 32, 259  # GLFW key codes
NO_DISPLAY = ("fsmtool view needs a display, and none is set (DISPLAY and WAYLAND_DISPLAY are empty); "
              "on a headless machine use `fsmtool simulate MACHINE --video` to get report.mp4")


def add_parser(parser) -> None:
    parser.add_argument("file", help="machine or composite YAML file")
    parser.add_argument("--scenario", metavar="FILE", help="scenario YAML: terrain, friction, pushes, balls")
    parser.add_argument("--duration", metavar="S", help="simulated time [s] (default: the scenario's, "
                        "else 10 s for a machine, the schedule's end for a composite)")
    parser.add_argument("--speed", metavar="X", default="1",
                        help="playback speed, 1 = real time (default 1)")


def has_display(environ=os.environ, platform: str = sys.platform) -> bool:
    """Whether an interactive window can open: always on macOS and Windows, with DISPLAY on Linux."""
    if not platform.startswith("linux"):
        return True
    return bool(environ.get("DISPLAY") or environ.get("WAYLAND_DISPLAY"))


def window_problem() -> str | None:
    """Why GLFW (the viewer's window system) cannot start here, in its own words; None when it can."""
    import warnings

    from fsmtool.findings import quote

    try:
        import glfw
    except Exception as exc:  # noqa: BLE001 - a missing or broken GLFW library raises anything
        return f"GLFW cannot be loaded ({type(exc).__name__})"
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")  # GLFW reports through warnings, which would print raw
        try:
            started = glfw.init()
        except Exception as exc:  # noqa: BLE001
            return f"GLFW does not start ({type(exc).__name__})"
    if started:
        return None
    said = [match.group(1) for w in caught if (match := re.search(r"b'(.*)'", str(w.message)))]
    shown = os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY") or ""
    return f"{'; '.join(said) or 'GLFW does not start'} (DISPLAY {quote(shown)})"


class Restart(Exception):
    """The user asked to run again from the start."""


class Closed(Exception):
    """The user closed the viewer window."""


class LivePlayer:
    """An observer for run_batch: shows simulation 0 in a viewer, paced to real time, state written on it.

    ``viewer`` is a mujoco.viewer handle (launch_passive) on ``data``; space pauses, backspace restarts.
    """

    def __init__(self, viewer, model, data, labels: list[str], speed: float = 1.0,
                 clock=time.perf_counter, sleep=time.sleep) -> None:
        self.viewer, self.model, self.data, self.labels = viewer, model, data, labels
        self.speed, self.clock, self.sleep = speed, clock, sleep
        self.paused = self.restart = False
        self.start = clock()
        self.next_frame = 0.0
        self.label = ""

    def key(self, code: int) -> None:
        if code == SPACE:
            self.paused = not self.paused
        elif code == BACKSPACE:
            self.restart = True

    def __call__(self, now: float, phase, sims) -> None:
        if now < self.next_frame:
            return
        self.next_frame = now + 1.0 / FRAME_RATE
        self.label = f"t = {now:5.2f} s  {self.labels[int(phase[0])]}"
        self.show(sims)
        while self.paused and not self.restart:
            pause_began = self.clock()
            self.check()
            self.viewer.sync()
            self.sleep(1.0 / FRAME_RATE)
            self.start += self.clock() - pause_began  # a pause does not count as elapsed time
        self.check()
        ahead = now / self.speed - (self.clock() - self.start)
        if ahead > 0:
            self.sleep(ahead)

    def check(self) -> None:
        if not self.viewer.is_running():
            raise Closed
        if self.restart:
            raise Restart

    def show(self, sims, text: str | None = None) -> None:
        import mujoco

        with self.viewer.lock():
            sims.get_data(0, self.data)
            mujoco.mj_forward(self.model, self.data)
        # set_texts takes the viewer's lock itself: calling it under lock() deadlocks
        self.viewer.set_texts((mujoco.mjtFontScale.mjFONTSCALE_150, mujoco.mjtGridPos.mjGRID_TOPLEFT,
                               "state", text or self.label))
        self.viewer.sync()

    def hold(self, text: str) -> None:
        """After the run: keep the last frame and ``text`` up until the window closes or a restart."""
        import mujoco

        self.viewer.set_texts((mujoco.mjtFontScale.mjFONTSCALE_150, mujoco.mjtGridPos.mjGRID_TOPLEFT,
                               "state", f"{self.label}\n{text}"))
        while True:
            self.check()
            self.viewer.sync()
            self.sleep(1.0 / FRAME_RATE)


def run(args) -> int:
    from fsmtool.cli.inputs import read_runnable, read_scenario
    from fsmtool.cli.options import number, seconds
    from fsmtool.spec.limits import MAX_PLAYBACK_SPEED

    try:
        speed = float(args.speed)
    except ValueError:
        raise UsageError(f"--speed: expected a number, got {args.speed!r}") from None
    speed = number(speed, "--speed", 0.0, MAX_PLAYBACK_SPEED, above_low=True)
    duration = seconds(args.duration, "--duration")
    if not has_display():
        raise FsmtoolError(NO_DISPLAY)
    if os.environ.get("MUJOCO_GL") in ("egl", "osmesa"):
        os.environ.pop("MUJOCO_GL")  # offscreen-only backends: the viewer needs a window (glfw)
    problem = window_problem()
    if problem is not None:  # before "live in the viewer": else GLFW's raw error would follow it
        raise FsmtoolError(f"fsmtool view cannot open a window: {problem}; on a machine without a usable "
                           "display use `fsmtool simulate MACHINE --video` to get report.mp4")
    from fsmtool.report.plots import state_labels
    from fsmtool.sim.trial import Trial

    spec = read_runnable(args.file)
    scenario = read_scenario(args.scenario) if args.scenario is not None else None
    program = Trial(spec, scenario, duration=duration).program
    labels = [f"{label}  (stance {p.stance})"
              for label, p in zip(state_labels(program), program.phases, strict=True)]
    print(f"{spec.name}: live in the viewer (space: pause, backspace: restart, close the window to quit)",
          file=sys.stderr)
    while True:
        try:
            _live(Trial(spec, scenario, duration=duration), labels, speed)
        except Restart:
            continue
        except Closed:
            return 0


def _live(trial, labels, speed: float) -> None:
    """One run of ``trial`` followed live in MuJoCo's viewer (Restart, Closed: the user's keys)."""
    import mujoco
    import mujoco.viewer

    world = trial.world
    data = mujoco.MjData(world.model)
    player = None

    def key(code: int) -> None:
        if player is not None:
            player.key(code)

    try:
        viewer = mujoco.viewer.launch_passive(world.model, data, key_callback=key)
    except Exception as exc:  # noqa: BLE001 - any window-system failure means the same to the user
        raise FsmtoolError(f"cannot open MuJoCo's viewer: {exc}") from None
    with viewer:
        camera = mujoco.mj_name2id(world.model, mujoco.mjtObj.mjOBJ_CAMERA, world.camera)
        if camera >= 0:
            viewer.cam.type, viewer.cam.fixedcamid = mujoco.mjtCamera.mjCAMERA_FIXED, camera
        player = trial.observe = LivePlayer(viewer, world.model, data, labels, speed)
        metrics = trial.simulate().metrics
        status = (f"FELL at {metrics['fall_time_s']:.2f} s: {metrics['fall_reason']}" if metrics["fell"]
                  else f"done: {metrics['distance_m']:.2f} m in {metrics['duration_s']:.1f} s, no fall")
        player.hold(status + "  (backspace: run again)")
