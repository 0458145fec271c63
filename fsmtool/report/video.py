"""Offscreen video of a run: MP4 and GIF rendered from the kept states, camera following the biped."""

from __future__ import annotations

import os
from functools import cache
from pathlib import Path

import numpy as np

from fsmtool.errors import RenderError
from fsmtool.report.files import atomic

WIDTH, HEIGHT = 480, 360  # [px] of the MP4 by default
# [px] the sizes --video-size accepts: even (yuv420p halves the colour planes), at least a thumbnail, at
# most full HD (a software-rendered frame costs about its pixel count)
MIN_SIZE, MAX_SIZE = (64, 48), (1920, 1080)
FPS = 30  # [1/s]
GIF_EVERY = 3  # every third frame (10 fps) at half size keeps the GIF small
HEADLESS_BACKENDS = ("egl", "osmesa")
KNOWN_BACKENDS = ("egl", "osmesa", "glfw")


def choose_gl(environ=os.environ) -> str:
    """Pick MUJOCO_GL before mujoco is imported: the user's choice, glfw with a display, else egl or osmesa.

    Returns the backend chosen (and sets it in ``environ``); RenderError when the user's is unknown.
    """
    chosen = environ.get("MUJOCO_GL", "").strip().lower()
    if chosen:
        if chosen not in KNOWN_BACKENDS:
            raise RenderError(f"MUJOCO_GL={chosen!r} is not a renderer MuJoCo knows; use one of "
                              f"{', '.join(KNOWN_BACKENDS)} (or unset it to let fsmtool choose)")
        return chosen
    if environ.get("DISPLAY") or environ.get("WAYLAND_DISPLAY"):
        return "glfw"
    import ctypes.util

    libraries = {"egl": "EGL", "osmesa": "OSMesa"}
    chosen = next((b for b in HEADLESS_BACKENDS if ctypes.util.find_library(libraries[b])), "egl")
    environ["MUJOCO_GL"] = chosen
    return chosen


def _hint() -> str:
    return ("Install software EGL (libegl1, libegl-mesa0) or OSMesa (libosmesa6) and set MUJOCO_GL=egl or "
            "osmesa before mujoco is first imported, or run with a display")


def import_mujoco():
    """Import mujoco (which loads its OpenGL backend at import); RenderError when that backend fails."""
    backend = os.environ.get("MUJOCO_GL", "(unset)")
    try:
        import mujoco
    except Exception as exc:  # noqa: BLE001 - a broken GL backend raises anything from ImportError up
        raise RenderError(f"no offscreen renderer works here (MUJOCO_GL={backend}): mujoco cannot load it "
                          f"({type(exc).__name__}: {exc}). {_hint()}") from None
    return mujoco


def _renderer(model, width: int, height: int):
    """An offscreen mujoco.Renderer with shadows, reflections and multisampling off (software rendering
    is about 5 times faster without the first two and twice as fast again without the last)."""
    mujoco = import_mujoco()
    backend = os.environ.get("MUJOCO_GL", "(unset)")
    model.vis.quality.offsamples = 0  # visual only: the physics never reads it
    try:
        renderer = mujoco.Renderer(model, height, width)
    except Exception as exc:  # noqa: BLE001 - every GL failure means the same to the user
        size = (int(model.vis.global_.offwidth), int(model.vis.global_.offheight))
        if (width, height) != (32, 32) and _small_renders():  # the renderer works: the buffer is the fault
            raise RenderError(f"cannot make the model's offscreen buffer of {size[0]} x {size[1]} px "
                              f"(MUJOCO_GL={backend}: {exc}); a video is at most {MAX_SIZE[0]} x "
                              f"{MAX_SIZE[1]} px") from None
        raise RenderError(f"no offscreen renderer works here (MUJOCO_GL={backend}): {exc}. {_hint()}") \
            from None
    renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
    renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
    return renderer


def check_renderer() -> None:
    """RenderError now, with its clear message, when no offscreen renderer works here."""
    mujoco = import_mujoco()

    model = mujoco.MjModel.from_xml_string("<mujoco><worldbody><geom size='1'/></worldbody></mujoco>")
    _renderer(model, 32, 32).close()


def _small_renders() -> bool:
    """Whether a 32 x 32 px render of a one-geom model works here (then a failure is the model's)."""
    try:
        check_renderer()
    except RenderError:
        return False
    return True


@cache
def _font():
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size=16)  # Pillow >= 10.1: a scalable font
    except TypeError:
        return ImageFont.load_default()


def _label(image: np.ndarray, text: str, alert: str | None = None) -> np.ndarray:
    """The frame with ``text`` (time and FSM state) white on black in its top-left corner, and ``alert``
    (the fall) white on the fall's red below it."""
    from PIL import Image, ImageDraw

    from fsmtool.report.colours import FALL, rgba

    picture = Image.fromarray(image)
    draw = ImageDraw.Draw(picture)
    left, top, right, bottom = draw.textbbox((6, 4), text, font=_font())
    draw.rectangle((0, 0, right + 6, bottom + 4), fill=(0, 0, 0))
    draw.text((6, 4), text, fill=(255, 255, 255), font=_font())
    if alert:
        red = tuple(int(255 * c) for c in rgba(FALL)[:3])
        _, _, right, low = draw.textbbox((6, bottom + 8), alert, font=_font())
        draw.rectangle((0, bottom + 4, right + 6, low + 4), fill=red)
        draw.text((6, bottom + 8), alert, fill=(255, 255, 255), font=_font())
    return np.asarray(picture)


def render_frames(model, states: np.ndarray, labels: list, *, camera, width: int = WIDTH,
                  height: int = HEIGHT, decorate=None):
    """Yield one labelled RGB frame (height, width, 3) per row of ``states`` (qpos of ``model``).

    ``camera``: a camera's name in ``model``, or ``camera(data)`` giving each frame's (fsmtool.report.scene
    camera_of). A label is a text or a (text, alert) pair; ``decorate(i, scene, data)`` may add geoms to
    frame i's scene.
    """
    import mujoco

    renderer = _renderer(model, width, height)
    data = mujoco.MjData(model)
    try:
        for i, (qpos, label) in enumerate(zip(states, labels, strict=True)):
            text, alert = (label, None) if isinstance(label, str) else label
            data.qpos[:] = qpos
            mujoco.mj_forward(model, data)
            renderer.update_scene(data, camera=camera(data) if callable(camera) else camera)
            if decorate is not None:
                decorate(i, renderer.scene, data)
            yield _label(renderer.render(), text, alert)
    finally:
        renderer.close()


def write_video(model, states: np.ndarray, labels: list, mp4: Path, gif: Path | None = None,
                *, camera, fps: int = FPS, progress=None, size: tuple[int, int] = (WIDTH, HEIGHT),
                decorate=None) -> int:
    """Render ``states`` to ``mp4`` (and a 10 fps half-size ``gif``), each written whole or not at all.

    ``size`` is (width, height) [px]; ``progress(done, total)`` is called after every frame;
    ``decorate`` as in render_frames. Returns the number of MP4 frames.
    """
    import imageio.v2 as imageio

    small, count = [], 0
    with atomic(mp4) as mp4_tmp:
        # macro_block_size 2: any even size (check_size) needs no resize; yuv420p plays in every browser
        with imageio.get_writer(mp4_tmp, format="FFMPEG", fps=fps, codec="libx264", quality=7,
                                macro_block_size=2, pixelformat="yuv420p", ffmpeg_log_level="error",
                                output_params=["-preset", "veryfast"]) as writer:
            for i, frame in enumerate(render_frames(model, states, labels, camera=camera, width=size[0],
                                                    height=size[1], decorate=decorate)):
                writer.append_data(frame)
                count += 1
                if progress is not None:
                    progress(count, len(labels))
                if gif is not None and i % GIF_EVERY == 0:
                    small.append(frame[::2, ::2])
        if gif is not None:
            with atomic(gif) as gif_tmp:
                imageio.mimsave(gif_tmp, small, format="GIF", duration=1000 * GIF_EVERY / fps, loop=0)
    return count


def frame_labels(frame_times, timeseries: dict, state_names: list[str], fall: dict | None = None,
                 after_fall: int | None = None) -> list:
    """"t = 1.23 s  state" for each frame, the state looked up in the recorded phases.

    From the fall on (``fall``: metrics.json's) a frame's label is a (text, alert) pair, the alert
    "FELL at 3.42 s: torso pitched forward"; frames from index ``after_fall`` on (World.play_after_fall)
    say they are after the fall instead of naming a state.
    """
    times = np.asarray(timeseries["time"]) if timeseries else np.zeros(0)
    alert = f"FELL at {fall['time_s']:.2f} s: {fall['summary']}" if fall else None
    out = []
    for k, t in enumerate(frame_times):
        text = f"t = {t:5.2f} s"
        if after_fall is not None and k >= after_fall:
            text += "  after the fall (motors off)"
        elif times.size:
            i = min(int(np.searchsorted(times, t + 1e-9)) - 1, times.size - 1)
            text += "  " + state_names[int(timeseries["phase"][max(i, 0)])]
        out.append((text, alert) if alert and t >= fall["time_s"] - 1e-9 else text)
    return out


def check_size(width: int, height: int) -> None:
    """RenderError unless (width, height) [px] is even and within MIN_SIZE..MAX_SIZE."""
    for name, value, low, high in (("width", width, MIN_SIZE[0], MAX_SIZE[0]),
                                   ("height", height, MIN_SIZE[1], MAX_SIZE[1])):
        if not low <= value <= high or value % 2:
            raise RenderError(f"video {name} {value} px: an even number from {low} to {high} is needed")


def write_run_video(run, labels: list[str], mp4: Path, gif: Path | None, *, size=(WIDTH, HEIGHT),
                    progress=None, camera: str = "side") -> int:
    """The video of a recorded ``run`` kept with a frame rate: legs coloured, pushes as arrows, the fall
    labelled, the second after a fall included (fsmtool.sim.observers.Film.play_after_fall), seen by
    ``camera`` (fsmtool.report.scene.CAMERAS)."""
    from fsmtool.report.scene import add_push_arrows, camera_of, render_model

    check_size(*size)
    world, film, metrics = run.world, run.film, run.metrics
    names = [f"{label}, stance {p.stance}" for label, p in zip(labels, run.program.phases, strict=True)]
    text = frame_labels(film.frame_times, run.timeseries, names, metrics.get("fall"), film.after_fall)
    times = list(film.frame_times)

    def decorate(i, scene, data):
        add_push_arrows(scene, data, world.pushes_at(times[i]))

    model = render_model(world.model, run.biped, *size)
    view = camera_of(camera, world.camera, int(run.biped.root_body))
    return write_video(model, np.asarray(film.frames), text, mp4, gif, camera=view,
                       progress=progress, size=size, decorate=decorate)
