"""A progress bar on stderr (stdout stays clean for --json), shown once a job has run for a few seconds."""

from __future__ import annotations

import sys
import time

SHOW_AFTER = 2.0  # [s] of wall time before the bar appears: short runs stay quiet
WIDTH = 30  # characters of the bar
REDRAW = 0.2  # [s] between redraws


class ProgressBar:
    """``bar(done, total)`` redraws "label [#####.....] 12.3/20.0 s"; ``close()`` ends the line."""

    def __init__(self, label: str, *, stream=None, always: bool = False, unit: str = "s") -> None:
        self.stream = stream or sys.stderr
        self.label, self.unit = label, unit
        self.enabled = always or bool(getattr(self.stream, "isatty", lambda: False)())
        self.delay = 0.0 if always else SHOW_AFTER
        self.started = time.perf_counter()
        self.last_draw = -1.0
        self.drawn = False

    def __call__(self, done: float, total: float) -> None:
        if not self.enabled:
            return
        now = time.perf_counter()
        if now - self.started < self.delay or (now - self.last_draw < REDRAW and done < total):
            return
        self.last_draw = now
        share = min(max(done / total, 0.0), 1.0) if total > 0 else 1.0
        filled = int(round(share * WIDTH))
        figures = f"{done:.1f}/{total:.1f} {self.unit}" if self.unit == "s" else f"{done:.0f}/{total:.0f}"
        self.stream.write(f"\r{self.label} [{'#' * filled}{'.' * (WIDTH - filled)}] {figures}")
        self.stream.flush()
        self.drawn = True

    def close(self) -> None:
        if self.drawn:
            self.stream.write("\n")
            self.stream.flush()
            self.drawn = False
