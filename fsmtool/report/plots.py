"""PNG plots of a recorded run: joints against targets over state bands, COM, torso, contacts, torques.

Every time plot shares one x range (0 to the time simulated), the same margins, the FSM states as bands
in their colours (fsmtool.report.colours) under a strip in the colour of the leg that carries,
perturbations as dashed lines and the fall as a solid red line with its time and direction.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fsmtool.body.channels import leg_names
from fsmtool.report.colours import FALL, LEG, STANCE_COLOUR, state_colours, state_key
from fsmtool.report.files import atomic
from fsmtool.spec.model import SIDE_NAMES

DPI = 100
MAX_POINTS = 4000  # lines are thinned to about this many points: a plot cannot show more
WIDTH = 10  # [in] of every time plot: with MARGINS their time axes line up when stacked on the page
MARGINS = {"left": 0.1, "right": 0.97}  # [-] of the figure width
BAND_ALPHA = 0.25
PAD = 0.015  # [-] of the time range added right of the end, so that a fall's line stays in sight
STRIP = 0.06  # [-] of an axes' height: the strip along its top in the colour of the stance leg
# Every time plot: its file, in the order write_plots draws them and report.html shows them, and the
# caption report.html gives it.
PLOTS = {
    "joints.png": "Joint angles against their targets (FSM states shaded, the stance leg along the top)",
    "com.png": "Centre of mass: forward speed and height (dashed: perturbations)",
    "torso.png": "Torso pitch",
    "contacts.png": "Foot contacts",
    "torques.png": "Joint torques against the actuator limits",
    "sideways.png": "3D: the centre of mass's sideways position and the heading over time (dashed: "
                    "perturbations, each push labelled with where it pushes)",
}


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


def _thin(n: int) -> slice:
    return slice(None, None, max(1, n // MAX_POINTS))


def _save(fig, path: Path) -> Path:
    with atomic(path) as tmp:
        fig.savefig(tmp, dpi=DPI, format="png")
    return path


@dataclass
class Canvas:
    """What every time plot of one run shares: x range, state bands and their legend, perturbations, fall."""

    time: np.ndarray  # [s] (T,)
    keep: slice  # the thinned rows drawn
    bands: list[tuple[float, float, int]]
    labels: list[str]  # legend label per phase
    stances: list[str]  # left | right | both per phase
    colours: list[str]  # colour per phase
    events: list[dict]
    fall: dict | None  # metrics.json's "fall" (time_s, summary) or None
    end: float  # [s] right end of every time axis

    @property
    def t(self) -> np.ndarray:
        return self.time[self.keep]

    def dress(self, axes, *, label_fall: bool = False) -> None:
        """State bands, perturbation lines, the fall line (with its label) and the shared x range."""
        spans: dict[int, list] = {}
        for start, end, phase in self.bands:
            spans.setdefault(phase, []).append((start, end - start))
        stance: dict[str, list] = {}
        for phase, pieces in spans.items():
            axes.broken_barh(pieces, (0, 1), transform=axes.get_xaxis_transform(), lw=0,
                             facecolor=self.colours[phase], alpha=BAND_ALPHA)
            stance.setdefault(self.stances[phase], []).extend(pieces)
        for leg, pieces in stance.items():  # which leg carries: a strip along the top in its colour
            if leg in STANCE_COLOUR:
                axes.broken_barh(pieces, (1 - STRIP, STRIP), transform=axes.get_xaxis_transform(), lw=0,
                                 facecolor=STANCE_COLOUR[leg])
        for event in self.events:
            axes.axvline(event["t"], color="crimson", ls="--", lw=0.8)
        if self.fall is not None:
            axes.axvline(self.fall["time_s"], color=FALL, lw=1.6)
            if label_fall:
                axes.text(self.fall["time_s"], 0.97, f"FELL at {self.fall['time_s']:.2f} s: "
                          f"{self.fall['summary']} ", transform=axes.get_xaxis_transform(), ha="right",
                          va="top", color=FALL, fontsize="small", fontweight="bold",
                          bbox={"facecolor": "white", "edgecolor": FALL, "alpha": 0.85, "pad": 2})
        axes.set_xlim(0.0, self.end)

    def legend(self, fig) -> None:
        """One legend per figure: each state's colour, then the colours of the stance strip."""
        from matplotlib.patches import Patch

        handles, seen = [], set()
        for label, colour in zip(self.labels, self.colours, strict=True):
            if label not in seen:
                seen.add(label)
                handles.append(Patch(facecolor=colour, alpha=0.5, label=label))
        for stance in dict.fromkeys(self.stances):
            if stance in STANCE_COLOUR:
                carries = "both legs carry" if stance == "both" else f"{stance} leg carries"
                handles.append(Patch(facecolor=STANCE_COLOUR[stance], label=f"top strip: {carries}"))
        fig.legend(handles=handles, loc="upper center", ncol=min(len(handles), 6), fontsize="small",
                   title="FSM states (shaded); the strip along the top: the stance leg", frameon=False)


def canvas(ts: dict, labels: list[str], phases, *, events=None, fall=None, end=None) -> Canvas:
    """The shared frame of the time plots of the recorded series ``ts``; ``phases``: program.phases."""
    time, phase = np.asarray(ts["time"], float), np.asarray(ts["phase"])
    last = float(time[-1]) if time.size else 0.0
    right = max(last, end or 0.0, fall["time_s"] if fall else 0.0) or 1.0
    if phases is None:  # no program at hand: colour by label, no stance
        keys, stances = list(labels), [""] * len(labels)
    else:
        keys, stances = [state_key(p.machine, p.state) for p in phases], [p.stance for p in phases]
    palette = state_colours(keys)
    return Canvas(time, _thin(time.size), _bands(phase, time), list(labels), stances,
                  [palette[k] for k in keys], list(events or []), fall, right * (1 + PAD))


def name_axes(ax, name: str, unit: str, note: str = "") -> None:
    """A channel's name (and ``note``) inside the top left of its axes, its unit as the y label: a
    name beside the axis, over three lines, was clipped at the figure's edge ("nip_l") on a 3D body's
    twelve stacked rows."""
    ax.set_ylabel(unit)
    ax.text(0.004, 1 - 1.5 * STRIP, f"{name}{note}", transform=ax.transAxes, ha="left", va="top",
            fontsize="small", bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.8, "pad": 1})


def _figure(height: float, rows: int):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(WIDTH, height))
    axes = fig.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
    return fig, axes


def joints_figure(c: Canvas, ts: dict, channels) -> object:
    fig, axes = _figure(13, len(channels))
    for i, (ax, name) in enumerate(zip(axes, channels, strict=True)):
        c.dress(ax, label_fall=i == 0)
        ax.plot(c.t, ts["angle"][c.keep, i], color="black", lw=1, label="angle")
        ax.plot(c.t, ts["target"][c.keep, i], color="tab:blue", lw=1, ls="--", label="target")
        name_axes(ax, name, "[rad]", " (world)" if name == "torso" else "")
    axes[0].legend(loc="upper right", fontsize="small")
    axes[-1].set_xlabel("time [s]")
    c.legend(fig)
    fig.subplots_adjust(top=0.92, bottom=0.05, **MARGINS)
    return fig


def com_figure(c: Canvas, ts: dict) -> object:
    fig, (speed_ax, height_ax) = _figure(6, 2)
    c.dress(speed_ax, label_fall=True)
    c.dress(height_ax)
    speed_ax.plot(c.t, ts["com_vel"][c.keep, 0], color="black", lw=1)
    speed_ax.set_ylabel("COM forward speed\n[m/s]")
    height_ax.plot(c.t, ts["com"][c.keep, 2], color="black", lw=1)
    height_ax.set_ylabel("COM height [m]")
    height_ax.set_xlabel("time [s]")
    c.legend(fig)
    fig.subplots_adjust(top=0.84, bottom=0.1, **MARGINS)
    return fig


def torso_figure(c: Canvas, ts: dict) -> object:
    fig, (ax,) = _figure(4, 1)
    c.dress(ax, label_fall=True)
    ax.plot(c.t, ts["angle"][c.keep, 0], color="black", lw=1, label="torso pitch")
    ax.plot(c.t, ts["target"][c.keep, 0], color="tab:blue", lw=1, ls="--", label="target")
    ax.set_ylabel("torso pitch [rad]\n(< 0 leans forward)")
    ax.set_xlabel("time [s]")
    ax.legend(loc="upper left", fontsize="small")
    c.legend(fig)
    fig.subplots_adjust(top=0.72, bottom=0.15, **MARGINS)
    return fig


def contacts_figure(c: Canvas, ts: dict) -> object:
    fig, (ax,) = _figure(3.5, 1)
    c.dress(ax, label_fall=True)
    contact = np.asarray(ts["contact"], bool)
    for row, side in enumerate(SIDE_NAMES):
        spans = [(s, e - s) for s, e, on in _bands(contact[:, row].astype(int), c.time) if on]
        ax.broken_barh(spans, (row + 0.2, 0.6), color=LEG[side])
    ax.set_ylim(0, 2)
    ax.set_yticks([0.5, 1.5], ["left foot", "right foot"])
    ax.set_xlabel("time [s]")
    ax.set_title("foot contacts with the ground", fontsize="medium", loc="left")
    c.legend(fig)
    fig.subplots_adjust(top=0.66, bottom=0.15, **MARGINS)
    return fig


def torques_figure(c: Canvas, ts: dict, channels, torque_low, torque_high, at_limit=None) -> object:
    legs = leg_names(channels)
    fig, axes = _figure(10, len(legs))
    for i, (ax, name) in enumerate(zip(axes, legs, strict=True)):
        c.dress(ax, label_fall=i == 0)
        ax.plot(c.t, ts["torque"][c.keep, i], color="black", lw=1)
        for limit in (torque_low[i], torque_high[i]):
            if np.isfinite(limit):
                ax.axhline(limit, color="crimson", lw=1, ls=":")
        share = f": {100 * at_limit[name]:.0f}% at limit" if at_limit and name in at_limit else ""
        name_axes(ax, name, "[N m]", share)
    axes[-1].set_xlabel("time [s]")
    c.legend(fig)
    fig.subplots_adjust(top=0.9, bottom=0.06, **MARGINS)
    return fig


def sideways_figure(c: Canvas, ts: dict, channels) -> object:
    """A 3D run's sideways COM position (left +) and heading over time, each push marked by where it
    pushes: a side push and the excursion it causes, which the sagittal plots cannot show."""
    from fsmtool.perturb import event_words

    fig, (side_ax, heading_ax) = _figure(6, 2)
    c.dress(side_ax, label_fall=True)
    c.dress(heading_ax)
    side_ax.plot(c.t, ts["com"][c.keep, 1], color="black", lw=1)
    side_ax.set_ylabel("COM sideways\n(left +) [m]")
    heading = np.degrees(ts["angle"][c.keep, channels.index("heading")])
    heading_ax.plot(c.t, heading, color="black", lw=1, label="heading")
    heading_ax.plot(c.t, np.degrees(ts["target"][c.keep, channels.index("heading")]), color="tab:blue",
                    lw=1, ls="--", label="target")
    heading_ax.set_ylabel("heading (left +)\n[deg]")
    heading_ax.legend(loc="upper right", fontsize="small")
    heading_ax.set_xlabel("time [s]")
    for event in c.events:  # where each push pushes, beside its line
        if event.get("kind") == "push":
            side_ax.text(event["t"], 0.04, " " + event_words(event, short=True).removeprefix("push "),
                         transform=side_ax.get_xaxis_transform(), rotation=90, va="bottom",
                         fontsize="x-small", color="crimson")
    c.legend(fig)
    fig.subplots_adjust(top=0.84, bottom=0.1, **MARGINS)
    return fig


def write_plots(ts: dict, labels: list[str], out: Path, *, channels: tuple[str, ...], torque_low,
                torque_high, phases=None, events=None, fall=None, end=None, at_limit=None) -> list[Path]:
    """Write every plot of the recorded time series ``ts`` into ``out``; returns the files written.

    ``phases`` (program.phases) give each band its state colour and stance, ``fall`` (metrics.json's)
    the fall's mark, ``end`` [s] the time simulated, ``at_limit`` the share of time at the torque limit.
    """
    c = canvas(ts, labels, phases, events=events, fall=fall, end=end)
    figures = [joints_figure(c, ts, channels), com_figure(c, ts), torso_figure(c, ts), contacts_figure(c, ts),
               torques_figure(c, ts, channels, torque_low, torque_high, at_limit)]  # in PLOTS' order
    if "heading" in channels:  # a 3D body: it moves sideways and turns
        figures.append(sideways_figure(c, ts, channels))
    return [_save(fig, out / name) for name, fig in zip(PLOTS, figures, strict=False)]
