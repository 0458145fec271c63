"""Line charts as SVG text, without matplotlib: a grid of axes of lines, bands and bars, ticks, a legend.

compare.html's two plots and the report's gait figures are drawn here: importing matplotlib and its fixed
cost per axes would cost them more than everything else they do (docs/performance.md). A browser draws
the text and lines; the file holds at most MAX_POINTS points a line.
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
AXES_TITLE = 20  # [px] above an axes with a title of its own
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
    ylim: tuple[float, float] | None = None
    ylabel: str = ""
    xlabel: str = ""
    title: str = ""
    xticks: bool = True  # tick labels under the axes (False where the axes below share its x)
    yticks: tuple = ()  # (value, label) pairs instead of round numbers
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

    def lines(self, x, ys, colour_, width=1.0, opacity=1.0) -> None:
        """Many lines over one ``x`` (a row of ``ys`` each) in one style: one SVG path."""
        x, ys = np.asarray(x, float), np.atleast_2d(np.asarray(ys, float))
        if ys.size:
            step = max(1, x.size // MAX_POINTS)
            style = (colour(colour_), width, "", opacity)
            self.items.append(("lines", x[::step], ys[:, ::step], None, style))

    def bars(self, x, on, low: float, high: float, colour_) -> None:
        """Filled boxes from ``low`` to ``high`` over each run of samples where ``on`` holds (a step plot)."""
        x, on = np.asarray(x, float), np.asarray(on, bool)
        edges = np.flatnonzero(np.diff(np.concatenate([[False], on, [False]]).astype(np.int8)))
        mids = np.concatenate([[x[0]], 0.5 * (x[1:] + x[:-1]), [x[-1]]]) if x.size else x
        self.items.append(("bars", mids[edges[0::2]], mids[edges[1::2]], (low, high), (colour(colour_),)))

    def vline(self, x: float, colour_, width=1.0, dash="") -> None:
        self.items.append(("vline", x, None, None, (colour(colour_), width, dash, 1.0)))

    def limits(self) -> tuple[tuple[float, float], tuple[float, float]]:
        drawn = [item for item in self.items if item[0] in ("line", "band", "lines") and item[1].size]
        xs = [v for _, x, *_ in drawn for v in (np.nanmin(x), np.nanmax(x))]
        ys = [v for _, _, y, y2, _ in drawn for part in (y, y2)
              if part is not None and np.isfinite(part).any() for v in (np.nanmin(part), np.nanmax(part))]
        xlim = self.xlim or ((min(xs), max(xs)) if xs else (0.0, 1.0))
        if self.ylim:
            return xlim, self.ylim
        low, high = (min(ys), max(ys)) if ys else (0.0, 1.0)
        pad = 0.05 * (high - low) or 0.5
        return xlim, (low - pad, high + pad)


def _points(x, y, sx, sy) -> str:
    keep = np.isfinite(x) & np.isfinite(y)
    xy = np.column_stack([sx(x[keep]), sy(y[keep])]).ravel().tolist()
    return ("%.1f,%.1f " * (len(xy) // 2) % tuple(xy)).rstrip()  # one % for the whole line: fast


def _runs(x, y) -> list[slice]:
    """The stretches of a line between its NaNs: a NaN breaks the line, as in matplotlib."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], np.isfinite(x) & np.isfinite(y), [0]]).astype(int)))
    return [slice(a, b) for a, b in zip(edges[0::2], edges[1::2], strict=True)]


def _text(x, y, text, *, anchor="start", size=FONT, weight="normal", rotate=False, fill="#222") -> str:
    turn = f' transform="rotate(-90 {x:.1f} {y:.1f})"' if rotate else ""
    lines = str(text).split("\n")
    spans = "".join(f'<tspan x="{x:.1f}" dy="{0 if i == 0 else 1.2 * size:.1f}">{html.escape(t)}</tspan>'
                    for i, t in enumerate(lines))  # rotated, the next line goes right
    return (f'<text x="{x:.1f}" y="{y:.1f}" font-size="{size}" text-anchor="{anchor}" '
            f'font-weight="{weight}" fill="{fill}"{turn}>{spans}</text>')


def _item(item, sx, sy, top: float, h: float) -> str:
    """One drawn item of an axes as SVG, in pixels through ``sx``, ``sy``."""
    kind, x, y, y2, style = item
    if kind == "band":
        pts = _points(np.concatenate([x, x[::-1]]), np.concatenate([y, y2[::-1]]), sx, sy)
        return f'<polygon points="{pts}" fill="{style[0]}" fill-opacity="{style[1]}"/>'
    if kind == "bars":
        low, high = float(sy(y2[1])), float(sy(y2[0]))
        return "".join(f'<rect x="{a:.1f}" y="{low:.1f}" width="{b - a:.1f}" height="{high - low:.1f}" '
                       f'fill="{style[0]}"/>' for a, b in zip(sx(x).tolist(), sx(y).tolist(), strict=True))
    c, width, dash, opacity = style
    stroke = f'fill="none" stroke="{c}" stroke-width="{width}" stroke-opacity="{opacity}"'
    stroke += f' stroke-dasharray="{dash}"' if dash else ""
    if kind == "vline":
        px = float(sx(x))
        return f'<line x1="{px:.1f}" x2="{px:.1f}" y1="{top:.1f}" y2="{top + h:.1f}" {stroke}/>'
    runs = [(x, row, part) for row in (y if kind == "lines" else [y]) for part in _runs(x, row)]
    if kind == "line" and len(runs) <= 1:
        return f'<polyline points="{_points(x, y, sx, sy)}" {stroke}/>'
    d = "".join(f"M{_points(xs[part], row[part], sx, sy)}" for xs, row, part in runs)
    return f'<path d="{d}" {stroke}/>'


class Chart:
    """Axes in a grid of ``columns``, filled row by row, a title over them; ``svg()`` is the file's text."""

    def __init__(self, width: float, title: str = "", columns: int = 1) -> None:
        self.width, self.title, self.columns, self.axes = width, title, columns, []

    def add(self, height: float, **kw) -> Axes:
        self.axes.append(Axes(height, **kw))
        return self.axes[-1]

    def _rows(self) -> list[list[Axes]]:
        return [self.axes[i:i + self.columns] for i in range(0, len(self.axes), self.columns)]

    def svg(self) -> str:
        top = TOP + 8 * self.title.count("\n") if self.title else 16
        rows = [(row, AXES_TITLE if any(a.title for a in row) else 0,
                 max(a.height for a in row), 18 if any(a.xlabel for a in row) else 0) for row in self._rows()]
        height = top + sum(title + h + label + GAP for _, title, h, label in rows) - GAP + BOTTOM
        parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.width}" height="{height:.0f}" '
                 f'viewBox="0 0 {self.width} {height:.0f}" font-family="sans-serif">',
                 f'<rect width="{self.width}" height="{height:.0f}" fill="white"/>']
        if self.title:
            parts.append(_text(self.width / 2, 22, self.title, anchor="middle", size=FONT + 1))
        y, cell = top, self.width / self.columns
        for r, (row, title, h, label) in enumerate(rows):
            for c, ax in enumerate(row):
                parts.append(self._panel(ax, c * cell, cell, y + title, r * self.columns + c))
            y += title + h + label + GAP
        parts.append("</svg>\n")
        return "\n".join(parts)

    def _panel(self, ax: Axes, origin: float, cell: float, top: float, k: int) -> str:
        """Axes ``k`` in the cell from x = ``origin`` [px], ``cell`` wide, its frame from ``top`` down."""
        (x0, x1), (y0, y1) = ax.limits()
        left, w, h = origin + LEFT, cell - LEFT - RIGHT, ax.height
        sx = lambda v: left + (np.asarray(v, float) - x0) / ((x1 - x0) or 1.0) * w  # noqa: E731
        sy = lambda v: top + h - (np.asarray(v, float) - y0) / ((y1 - y0) or 1.0) * h  # noqa: E731
        clip = f"clip{k}"
        out = [f'<clipPath id="{clip}"><rect x="{left:.1f}" y="{top:.1f}" width="{w:.1f}" height="{h}"/>'
               f'</clipPath>', f'<g clip-path="url(#{clip})">']
        out += [_item(item, sx, sy, top, h) for item in ax.items]
        out.append("</g>")
        out.append(f'<rect x="{left:.1f}" y="{top:.1f}" width="{w:.1f}" height="{h}" fill="none" '
                   'stroke="#444"/>')
        for v in nice_ticks(x0, x1, max(3, min(10, int(w // 60)))):
            px = float(sx(v))
            out.append(f'<line x1="{px:.1f}" x2="{px:.1f}" y1="{top + h:.1f}" y2="{top + h + 4:.1f}" '
                       f'stroke="#444"/>')
            if ax.xticks:
                out.append(_text(px, top + h + 4 + FONT, _label(v), anchor="middle", size=FONT - 1))
        yticks = ax.yticks or [(v, _label(v)) for v in nice_ticks(y0, y1, max(3, int(h // 30)))]
        for v, text in yticks:
            py = float(sy(v))
            out.append(f'<line x1="{left - 4:.1f}" x2="{left:.1f}" y1="{py:.1f}" y2="{py:.1f}" '
                       'stroke="#444"/>')
            out.append(_text(left - 6, py + 4, text, anchor="end", size=FONT - 1))
        if ax.title:
            out.append(_text(left + w / 2, top - 7, ax.title, anchor="middle"))
        if ax.ylabel:
            out.append(_text(origin + 18, top + h / 2, ax.ylabel, anchor="middle", rotate=True))
        if ax.xlabel:
            out.append(_text(left + w / 2, top + h + 16 + 1.4 * FONT, ax.xlabel, anchor="middle"))
        out.append(self._legend(ax, left, top, w))
        return "\n".join(out)

    @staticmethod
    def _legend(ax: Axes, left: float, top: float, w: float) -> str:
        if not ax.legend:
            return ""
        size = FONT - 1
        box_w = 34 + CHAR * size * max(len(label) for label, *_ in ax.legend)
        x, y = left + w - box_w - 6, top + 6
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
