"""Line charts as SVG text, without matplotlib: stacked axes of lines and bands, ticks, labels, a legend.

compare.html's two plots are drawn here: a compare is a verb of its own, and importing matplotlib alone
would cost it more than everything else it does (docs/performance.md). A browser draws the text and
lines; the file holds at most MAX_POINTS points a line.
"""

from __future__ import annotations

import html
import math
from dataclasses import dataclass, field

import numpy as np

MAX_POINTS = 1500  # points of a line: the plots are about 1000 px wide
FONT = 12  # [px] text size
LEFT, RIGHT, GAP = 78, 16, 30  # [px] margins left and right of the axes, gap between stacked axes
TOP = 56  # [px] above the first axes: the title
BOTTOM = 44  # [px] below the last axes: its x label
CHAR = 0.56  # [-] of FONT: a character's mean width, to size the legend's box


def colour(c) -> str:
    """An SVG colour from a name or an RGB(A) tuple of floats in 0..1."""
    if isinstance(c, str):
        return c
    return "#" + "".join(f"{round(255 * float(v)):02x}" for v in c[:3])


def nice_ticks(low: float, high: float, most: int = 6) -> list[float]:
    """Round tick values (1, 2 or 5 times a power of ten apart) covering low..high, at most ``most``."""
    span = high - low
    if not math.isfinite(span) or span <= 0:
        return [low]
    raw = span / most
    power = 10 ** math.floor(math.log10(raw))
    step = next(k * power for k in (1, 2, 5, 10) if k * power >= raw)
    first = math.ceil(low / step - 1e-9) * step
    return [round(first + i * step, 12) for i in range(int((high - first) / step + 1e-9) + 1)]


def _label(value: float) -> str:
    return f"{value:.10g}" if abs(value) >= 1e-9 else "0"


@dataclass
class Axes:
    """One panel: what is drawn in data units, turned into SVG by Chart."""

    height: float  # [px]
    xlim: tuple[float, float] | None = None
    ylabel: str = ""
    xlabel: str = ""
    items: list = field(default_factory=list)  # (kind, x, y, y2, style)
    legend: list = field(default_factory=list)  # (label, colour, dash, kind)

    def line(self, x, y, colour_, width=1.0, dash="", label=None, opacity=1.0) -> None:
        x, y = np.asarray(x, float), np.asarray(y, float)
        step = max(1, x.size // MAX_POINTS)
        self.items.append(("line", x[::step], y[::step], None, (colour(colour_), width, dash, opacity)))
        if label:
            self.legend.append((label, colour(colour_), dash, "line"))

    def band(self, x, low, high, colour_, opacity=0.2, label=None) -> None:
        x, low, high = (np.asarray(v, float) for v in (x, low, high))
        step = max(1, x.size // MAX_POINTS)
        self.items.append(("band", x[::step], low[::step], high[::step], (colour(colour_), opacity)))
        if label:
            self.legend.append((label, colour(colour_), "", "band"))

    def vline(self, x: float, colour_, width=1.0, dash="") -> None:
        self.items.append(("vline", x, None, None, (colour(colour_), width, dash, 1.0)))

    def limits(self) -> tuple[tuple[float, float], tuple[float, float]]:
        xs = [v for kind, x, *_ in self.items if kind != "vline" for v in (np.nanmin(x), np.nanmax(x))]
        ys = [v for kind, _, y, y2, _ in self.items if kind != "vline"
              for part in (y, y2) if part is not None and np.isfinite(part).any()
              for v in (np.nanmin(part), np.nanmax(part))]
        xlim = self.xlim or ((min(xs), max(xs)) if xs else (0.0, 1.0))
        low, high = (min(ys), max(ys)) if ys else (0.0, 1.0)
        pad = 0.05 * (high - low) or 0.5
        return xlim, (low - pad, high + pad)


def _points(x, y, sx, sy) -> str:
    keep = np.isfinite(x) & np.isfinite(y)
    return " ".join(f"{a:.1f},{b:.1f}" for a, b in zip(sx(x[keep]), sy(y[keep]), strict=True))


def _text(x, y, text, *, anchor="start", size=FONT, weight="normal", rotate=False, fill="#222") -> str:
    turn = f' transform="rotate(-90 {x:.1f} {y:.1f})"' if rotate else ""
    lines = str(text).split("\n")
    spans = "".join(f'<tspan x="{x:.1f}" dy="{0 if i == 0 else 1.2 * size:.1f}">{html.escape(t)}</tspan>'
                    for i, t in enumerate(lines))  # rotated, the next line goes right
    return (f'<text x="{x:.1f}" y="{y:.1f}" font-size="{size}" text-anchor="{anchor}" '
            f'font-weight="{weight}" fill="{fill}"{turn}>{spans}</text>')


class Chart:
    """Axes stacked one above the other, a title over them; ``svg()`` is the file's text."""

    def __init__(self, width: float, title: str = "") -> None:
        self.width, self.title, self.axes = width, title, []

    def add(self, height: float, **kw) -> Axes:
        self.axes.append(Axes(height, **kw))
        return self.axes[-1]

    def svg(self) -> str:
        titles = self.title.count("\n") + 1 if self.title else 0
        top = TOP if titles else 16
        height = top + sum(a.height + GAP + (18 if a.xlabel else 0) for a in self.axes) - GAP + BOTTOM
        parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.width}" height="{height:.0f}" '
                 f'viewBox="0 0 {self.width} {height:.0f}" font-family="sans-serif">',
                 f'<rect width="{self.width}" height="{height:.0f}" fill="white"/>']
        if self.title:
            parts.append(_text(self.width / 2, 22, self.title, anchor="middle", size=FONT + 1))
        y = top
        for k, ax in enumerate(self.axes):
            parts.append(self._panel(ax, y, k))
            y += ax.height + GAP + (18 if ax.xlabel else 0)
        parts.append("</svg>\n")
        return "\n".join(parts)

    def _panel(self, ax: Axes, top: float, k: int) -> str:
        (x0, x1), (y0, y1) = ax.limits()
        w, h = self.width - LEFT - RIGHT, ax.height
        sx = lambda v: LEFT + (np.asarray(v, float) - x0) / ((x1 - x0) or 1.0) * w  # noqa: E731
        sy = lambda v: top + h - (np.asarray(v, float) - y0) / ((y1 - y0) or 1.0) * h  # noqa: E731
        clip = f"clip{k}"
        out = [f'<clipPath id="{clip}"><rect x="{LEFT}" y="{top:.1f}" width="{w}" height="{h}"/></clipPath>',
               f'<g clip-path="url(#{clip})">']
        for kind, x, y_, y2, style in ax.items:
            if kind == "band":
                pts = _points(np.concatenate([x, x[::-1]]), np.concatenate([y_, y2[::-1]]), sx, sy)
                out.append(f'<polygon points="{pts}" fill="{style[0]}" fill-opacity="{style[1]}"/>')
            else:
                c, width, dash, opacity = style
                dashing = f' stroke-dasharray="{dash}"' if dash else ""
                if kind == "vline":
                    out.append(f'<line x1="{float(sx(x)):.1f}" x2="{float(sx(x)):.1f}" y1="{top:.1f}" '
                               f'y2="{top + h:.1f}" stroke="{c}" stroke-width="{width}"{dashing}/>')
                else:
                    out.append(f'<polyline points="{_points(x, y_, sx, sy)}" fill="none" stroke="{c}" '
                               f'stroke-width="{width}" stroke-opacity="{opacity}"{dashing}/>')
        out.append("</g>")
        out.append(f'<rect x="{LEFT}" y="{top:.1f}" width="{w}" height="{h}" fill="none" stroke="#444"/>')
        for v in nice_ticks(x0, x1, 10):
            px = float(sx(v))
            out.append(f'<line x1="{px:.1f}" x2="{px:.1f}" y1="{top + h:.1f}" y2="{top + h + 4:.1f}" '
                       f'stroke="#444"/>')
            out.append(_text(px, top + h + 4 + FONT, _label(v), anchor="middle", size=FONT - 1))
        for v in nice_ticks(y0, y1, max(3, int(h // 30))):
            py = float(sy(v))
            out.append(f'<line x1="{LEFT - 4}" x2="{LEFT}" y1="{py:.1f}" y2="{py:.1f}" stroke="#444"/>')
            out.append(_text(LEFT - 6, py + 4, _label(v), anchor="end", size=FONT - 1))
        if ax.ylabel:
            out.append(_text(18, top + h / 2, ax.ylabel, anchor="middle", rotate=True))
        if ax.xlabel:
            out.append(_text(LEFT + w / 2, top + h + 16 + 1.4 * FONT, ax.xlabel, anchor="middle"))
        out.append(self._legend(ax, top, w))
        return "\n".join(out)

    @staticmethod
    def _legend(ax: Axes, top: float, w: float) -> str:
        if not ax.legend:
            return ""
        size = FONT - 1
        box_w = 34 + CHAR * size * max(len(label) for label, *_ in ax.legend)
        x, y = LEFT + w - box_w - 6, top + 6
        box_h = 4 + 1.4 * size * len(ax.legend)
        out = [f'<rect x="{x:.1f}" y="{y:.1f}" width="{box_w:.1f}" height="{box_h:.1f}" fill="white" '
               'fill-opacity="0.85" stroke="#ccc"/>']
        for i, (label, c, dash, kind) in enumerate(ax.legend):
            row = y + 2 + 1.4 * size * (i + 0.5)
            if kind == "band":
                out.append(f'<rect x="{x + 4:.1f}" y="{row - 4:.1f}" width="22" height="8" fill="{c}" '
                           'fill-opacity="0.4"/>')
            else:
                dashing = f' stroke-dasharray="{dash}"' if dash else ""
                out.append(f'<line x1="{x + 4:.1f}" x2="{x + 26:.1f}" y1="{row:.1f}" y2="{row:.1f}" '
                           f'stroke="{c}" stroke-width="2"{dashing}/>')
            out.append(_text(x + 30, row + 4, label, size=size))
        return "\n".join(out)
