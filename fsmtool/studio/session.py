"""One studio session: the file watched, re-checked and re-run on every save, its edits and their undo.

The session never prints: the server reads ``state`` (a version number and the page's data) and calls
``edit``, ``undo`` and ``push``. Checking is the CLI's chain of load and check, handed in as ``check``
(path -> (spec or None, findings)), so this room imports neither.
"""

from __future__ import annotations

import threading
import time
from pathlib import Path

from fsmtool.errors import FsmtoolError, UsageError
from fsmtool.studio.edit import MAX_UNDO, Knob, knobs, set_number

POLL = 0.1  # [s] between two looks at the watched files' modification times
PUSH_DURATION = 0.1  # [s] of a push the page asks for
MAX_PUSH = 2000.0  # [N] the page's push force at most


class Session:
    """The latest run of ``path`` for the page, kept up to date with the file."""

    def __init__(self, path: str | Path, check, *, duration: float = 10.0, scenario=None,
                 reference: str | None = None) -> None:
        self.path, self.check, self.duration = Path(path), check, duration  # [s]
        self.scenario, self.reference = scenario, reference
        self.pushes: tuple = ()  # the page's pushes, kept across re-runs until cleared
        self.version, self.data = 0, {}
        self.undo_stack: list[str] = []
        self.changed = threading.Condition()
        self._stamp = None
        self._stop = threading.Event()
        self.run_s = None  # [s] the last update's wall time: from a save to the page's data
        self.refresh()

    def refresh(self) -> None:
        """Check and run the file as it is now; a new version for the page."""
        started = time.perf_counter()
        self._stamp = self._mtime()
        data = self._evaluate()
        data["update_s"] = round(time.perf_counter() - started, 3)
        with self.changed:
            self.version += 1
            self.data = {**data, "version": self.version, "file": self.path.name}
            self.run_s = data["update_s"]
            self.changed.notify_all()

    def _evaluate(self) -> dict:
        from fsmtool.load.yamlsafe import read_yaml

        spec, findings = self.check(self.path)
        found = [_finding(f) for f in findings]
        raw, source, _ = read_yaml(self.path)
        knobs_now = knobs(raw, isinstance(raw, dict) and raw.get("units") == "degrees") if spec else []
        self._knobs = {k.pointer: k for k in knobs_now}
        out = {"ok": spec is not None, "findings": found, "knobs": [vars(k) for k in knobs_now],
               "pushes": [{"at": p.at, "force": p.force, "angle": p.angle} for p in self.pushes]}
        if spec is None or not hasattr(spec, "states") and not hasattr(spec, "segments"):
            return {**out, "run": None, "error": None if spec is None else "not a machine or composite"}
        try:
            out["run"] = self._run(spec)
        except FsmtoolError as exc:
            out["run"], out["error"] = None, str(exc)
        return out

    def _run(self, spec) -> dict:
        from dataclasses import replace

        from fsmtool.sim.trial import Trial
        from fsmtool.spec.scenario import Scenario
        from fsmtool.studio.payload import FRAME_RATE, of_run

        scenario = self.scenario or Scenario(name="studio")
        if self.pushes:
            scenario = replace(scenario, pushes=scenario.pushes + self.pushes)
        run = Trial(spec, scenario, duration=self.duration, record=True, frame_rate=FRAME_RATE).simulate()
        return of_run(run, self.reference or spec.analysis.reference)

    def _mtime(self):
        try:
            stat = self.path.stat()
            return stat.st_mtime_ns, stat.st_size
        except OSError:
            return None

    def watch(self) -> None:
        """Re-run whenever the file changes, until ``stop``."""
        while not self._stop.wait(POLL):
            if self._mtime() != self._stamp:
                self.refresh()

    def stop(self) -> None:
        self._stop.set()

    def state(self, since: int, wait: float) -> dict | None:
        """The page's data once its version is above ``since`` (waiting up to ``wait`` [s]); None: none."""
        with self.changed:
            self.changed.wait_for(lambda: self.version > since, timeout=wait)
            return self.data if self.version > since else None

    def edit(self, pointer: str, value: float) -> None:
        """Write ``value`` at ``pointer`` in the file, in place (comments and layout kept)."""
        knob: Knob | None = getattr(self, "_knobs", {}).get(pointer)
        if knob is None:
            raise UsageError(f"{pointer!r} is not a number the studio edits")
        if not knob.low <= value <= knob.high:
            raise UsageError(f"{pointer}: {value!r} is outside {knob.low:g}..{knob.high:g}")
        from fsmtool.load.yamlsafe import read_yaml

        text = self.path.read_text(encoding="utf-8")
        _, source, _ = read_yaml(self.path)
        self._write(set_number(text, source, pointer, knob.value, value), text)

    def undo(self) -> bool:
        """The file as it was before the last edit; False: nothing to undo."""
        if not self.undo_stack:
            return False
        self._write(self.undo_stack.pop(), None)
        return True

    def _write(self, text: str, before: str | None) -> None:
        from fsmtool.report.files import write_atomic

        if before is not None:
            self.undo_stack = (self.undo_stack + [before])[-MAX_UNDO:]
        write_atomic(self.path, text)
        self.refresh()

    def push(self, at: float, force: float, angle: float) -> None:
        """Push the torso at ``at`` [s] with ``force`` [N] along ``angle`` [deg] in the runs from now on."""
        from fsmtool.spec.scenario import Push

        if not (0.0 <= at <= self.duration and abs(force) <= MAX_PUSH and -360.0 <= angle <= 360.0):
            raise UsageError(f"a push at {at!r} s of {force!r} N along {angle!r} deg: the time must be in "
                             f"the run, the force at most {MAX_PUSH:g} N")
        self.pushes = (*self.pushes, Push(at=round(at, 3), force=force, duration=PUSH_DURATION, angle=angle))
        self.refresh()

    def clear_pushes(self) -> None:
        self.pushes = ()
        self.refresh()


def _finding(finding) -> dict:
    location = finding.location
    return {"severity": finding.severity.value, "rule": finding.rule, "message": finding.message,
            "line": getattr(location, "line", None), "column": getattr(location, "column", None)}
