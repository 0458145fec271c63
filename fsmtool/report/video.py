"""Offscreen video of a run: MP4 and GIF rendered from the kept states, camera following the biped."""

from __future__ import annotations

import os
from functools import cache
from pathlib import Path

import numpy as np

from fsmtool.errors import RenderError
from fsmtool.report.files import atomic

WIDTH, HEIGHT = 480, 360  # [px] of the MP4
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


@cache
def _font():
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size=16)  # Pillow >= 10.1: a scalable font
    except TypeError:
        return ImageFont.load_default()


def _label(image: np.ndarray, text: str) -> np.ndarray:
    """The frame with ``text`` (time and FSM state) written white on black in its top-left corner."""
    from PIL import Image, ImageDraw

    picture = Image.fromarray(image)
    draw = ImageDraw.Draw(picture)
    left, top, right, bottom = draw.textbbox((6, 4), text, font=_font())
    draw.rectangle((0, 0, right + 6, bottom + 4), fill=(0, 0, 0))
    draw.text((6, 4), text, fill=(255, 255, 255), font=_font())
    return np.asarray(picture)


def render_frames(model, states: np.ndarray, labels: list[str], *, camera: str, width: int = WIDTH,
                  height: int = HEIGHT):
    """Yield one labelled RGB frame (height, width, 3) per row of ``states`` (qpos of ``model``)."""
    import mujoco

    renderer = _renderer(model, width, height)
    data = mujoco.MjData(model)
    try:
        for qpos, text in zip(states, labels, strict=True):
            data.qpos[:] = qpos
            mujoco.mj_forward(model, data)
            renderer.update_scene(data, camera=camera)
            yield _label(renderer.render(), text)
    finally:
        renderer.close()


def write_video(model, states: np.ndarray, labels: list[str], mp4: Path, gif: Path | None = None,
                *, camera: str, fps: int = FPS, progress=None) -> int:
    """Render ``states`` to ``mp4`` (and a 10 fps half-size ``gif``), each written whole or not at all.

    ``progress(done, total)`` is called after every frame. Returns the number of MP4 frames.
    """
    import imageio.v2 as imageio

    small, count = [], 0
    with atomic(mp4) as mp4_tmp:
        # macro_block_size 8: 480x360 needs no resize; yuv420p plays in every browser
        with imageio.get_writer(mp4_tmp, format="FFMPEG", fps=fps, codec="libx264", quality=7,
                                macro_block_size=8, pixelformat="yuv420p", ffmpeg_log_level="error",
                                output_params=["-preset", "veryfast"]) as writer:
            for i, frame in enumerate(render_frames(model, states, labels, camera=camera)):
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


def frame_labels(frame_times, timeseries: dict, state_names: list[str]) -> list[str]:
    """"t = 1.23 s  state" for each frame, the state looked up in the recorded phases."""
    times = np.asarray(timeseries["time"]) if timeseries else np.zeros(0)
    out = []
    for t in frame_times:
        text = f"t = {t:5.2f} s"
        if times.size:
            i = min(int(np.searchsorted(times, t + 1e-9)) - 1, times.size - 1)
            text += "  " + state_names[int(timeseries["phase"][max(i, 0)])]
        out.append(text)
    return out
