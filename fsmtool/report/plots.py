"""PNG plots of a recorded run: joints against targets over state bands, COM, torso, contacts, torques."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fsmtool.report.files import atomic

DPI = 100
MAX_POINTS = 4000  # lines are thinned to about this many points: a plot cannot show more


def state_labels(program) -> list[str]:
    """A legend label per phase: "machine/state" for a composite, "state" for one machine."""
    machines = {p.machine for p in program.phases}
    return [(f"{p.machine}/{p.state}" if len(machines) > 1 else p.state) for p in program.phases]


def _bands(phase: np.ndarray, time: np.ndarray) -> list[tuple[float, float, int]]:
    """(start [s], end [s], phase) of every stretch of constant phase."""
    if phase.size == 0:
        return []
    cuts = np.flatnonzero(np.diff(phase)) + 1
    starts = np.concatenate([[0], cuts])
    ends = np.concatenate([cuts, [phase.size - 1]])
    return [(float(time[s]), float(time[e]), int(phase[s])) for s, e in zip(starts, ends, strict=True)]


def _shade(axes, bands, labels: list[str], colours: dict[str, tuple]) -> None:
    """Each state's stretches as one collection of full-height bands (one artist per state: fast)."""
    spans: dict[str, list] = {}
    for start, end, phase in bands:
        spans.setdefault(labels[phase], []).append((start, end - start))
    for name, pieces in spans.items():
        axes.broken_barh(pieces, (0, 1), transform=axes.get_xaxis_transform(), color=colours[name],
                         alpha=0.25, lw=0)


def _colours(labels: list[str]) -> dict[str, tuple]:
    from matplotlib import colormaps

    cmap = colormaps["tab10"]
    return {name: cmap(i % 10) for i, name in enumerate(dict.fromkeys(labels))}


def _thin(n: int) -> slice:
    return slice(None, None, max(1, n // MAX_POINTS))


def _save(fig, path: Path) -> Path:
    with atomic(path) as tmp:
        fig.savefig(tmp, dpi=DPI, format="png")
    return path


def _state_legend(fig, colours: dict[str, tuple]) -> None:
    from matplotlib.patches import Patch

    handles = [Patch(color=c, alpha=0.4, label=name) for name, c in colours.items()]
    fig.legend(handles=handles, loc="upper center", ncol=min(len(handles), 6), fontsize="small",
               title="FSM states (shaded)", frameon=False)


def _marks(axes, events) -> None:
    """A dashed vertical line at every push or ball."""
    for event in events or []:
        axes.axvline(event["t"], color="crimson", ls="--", lw=0.8)


def write_plots(ts: dict, labels: list[str], out: Path, *, channels: tuple[str, ...], torque_low,
                torque_high, events=None) -> list[Path]:
    """Write every plot of the recorded time series ``ts`` into ``out``; returns the files written."""
    from matplotlib.figure import Figure

    time, phase = np.asarray(ts["time"]), np.asarray(ts["phase"])
    keep = _thin(time.size)
    t = time[keep]
    bands = _bands(phase, time)
    colours = _colours(labels)
    written = []

    fig = Figure(figsize=(10, 13))
    axes = fig.subplots(len(channels), 1, sharex=True)
    for i, (ax, name) in enumerate(zip(axes, channels, strict=True)):
        _shade(ax, bands, labels, colours)
        ax.plot(t, ts["angle"][keep, i], color="black", lw=1, label="angle")
        ax.plot(t, ts["target"][keep, i], color="tab:blue", lw=1, ls="--", label="target")
        frame = " (world)" if name == "torso" else ""
        ax.set_ylabel(f"{name}{frame}\n[rad]")
    axes[0].legend(loc="upper right", fontsize="small")
    axes[-1].set_xlabel("time [s]")
    _state_legend(fig, colours)
    fig.subplots_adjust(top=0.93, bottom=0.05, left=0.1, right=0.97)
    written.append(_save(fig, out / "joints.png"))

    fig = Figure(figsize=(10, 6))
    speed_ax, height_ax = fig.subplots(2, 1, sharex=True)
    for ax in (speed_ax, height_ax):
        _shade(ax, bands, labels, colours)
        _marks(ax, events)
    speed_ax.plot(t, ts["com_vel"][keep, 0], color="black", lw=1)
    speed_ax.set_ylabel("COM forward speed\n[m/s]")
    height_ax.plot(t, ts["com"][keep, 2], color="black", lw=1)
    height_ax.set_ylabel("COM height [m]")
    height_ax.set_xlabel("time [s]")
    _state_legend(fig, colours)
    fig.subplots_adjust(top=0.88, bottom=0.1, left=0.1, right=0.97)
    written.append(_save(fig, out / "com.png"))

    fig = Figure(figsize=(10, 3.5))
    ax = fig.subplots()
    _shade(ax, bands, labels, colours)
    _marks(ax, events)
    ax.plot(t, ts["angle"][keep, 0], color="black", lw=1, label="torso pitch")
    ax.plot(t, ts["target"][keep, 0], color="tab:blue", lw=1, ls="--", label="target")
    ax.set_ylabel("torso pitch [rad]\n(< 0 leans forward)")
    ax.set_xlabel("time [s]")
    ax.legend(loc="upper right", fontsize="small")
    fig.subplots_adjust(top=0.95, bottom=0.18, left=0.1, right=0.97)
    written.append(_save(fig, out / "torso.png"))

    fig = Figure(figsize=(10, 2.5))
    ax = fig.subplots()
    contact = np.asarray(ts["contact"], bool)
    for row in range(2):
        spans = [(s, e - s) for s, e, on in _bands(contact[:, row].astype(int), time) if on]
        ax.broken_barh(spans, (row + 0.1, 0.8), color=("tab:green", "tab:orange")[row])
    ax.set_yticks([0.5, 1.5], ["left foot", "right foot"])
    ax.set_xlim(time[0] if time.size else 0, time[-1] if time.size else 1)
    ax.set_xlabel("time [s]")
    ax.set_title("foot contacts with the ground", fontsize="medium")
    fig.subplots_adjust(top=0.85, bottom=0.22, left=0.12, right=0.97)
    written.append(_save(fig, out / "contacts.png"))

    fig = Figure(figsize=(10, 10))
    axes = fig.subplots(len(channels) - 1, 1, sharex=True)
    for i, (ax, name) in enumerate(zip(axes, channels[1:], strict=True)):
        _shade(ax, bands, labels, colours)
        ax.plot(t, ts["torque"][keep, i], color="black", lw=1)
        for limit in (torque_low[i], torque_high[i]):
            ax.axhline(limit, color="crimson", lw=1, ls=":")
        ax.set_ylabel(f"{name}\n[N m]")
    axes[0].set_title("joint torque against the actuator limit (dotted)", fontsize="medium")
    axes[-1].set_xlabel("time [s]")
    _state_legend(fig, colours)
    fig.subplots_adjust(top=0.9, bottom=0.06, left=0.1, right=0.97)
    written.append(_save(fig, out / "torques.png"))
    return written
