"""A second process for part of a report: started before the simulation so that its imports (numpy,
matplotlib) run on the other core meanwhile, then given one job (a module-level function and its
arguments) while this process draws the rest.

The simulation is one thread; a report is most of a 20 s run's wall time, so on two cores part of it
goes here. Jobs and outcomes go as pickles over the worker's own pipes: both ends are this fsmtool,
nothing read from a file is ever unpickled. A job's exception comes back and is raised in the caller as
it was (an OSError stays an OSError, so a full disk is still one error line naming the folder); a worker
that dies is a RenderError. The worker ignores Ctrl-C (the caller handles it and ends the worker), ends
when its stdin closes and writes only through fsmtool.report.files, so an interrupted job leaves no
half-written file (and whatever it wrote is in the caller's staging folder, which goes with the run).
"""

from __future__ import annotations

import os
import pickle
from pathlib import Path

from fsmtool.errors import RenderError

# what every job imports: loaded while the caller simulates
WARM = ("numpy", "matplotlib.figure", "matplotlib.backends.backend_agg", "fsmtool.report.bundle")


def serve() -> None:
    """The worker: import WARM, then run each pickled (function, args) from stdin and pickle back its
    outcome on the stdout it was given (anything else printed goes to stderr)."""
    import importlib
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the caller handles Ctrl-C and ends this process
    channel = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)
    source = os.fdopen(os.dup(0), "rb")
    for name in WARM:
        importlib.import_module(name)
    while True:
        try:
            function, args = pickle.load(source)
        except (EOFError, OSError):  # the caller has gone
            return
        try:
            outcome = (True, function(*args))
        except Exception as exc:  # noqa: BLE001 - every failure goes back to the caller, raised there
            outcome = (False, exc)
        try:
            data = pickle.dumps(outcome)
        except (pickle.PicklingError, TypeError, AttributeError):
            data = pickle.dumps((False, RenderError(f"the report's worker failed: {outcome[1]}")))
        try:
            channel.write(data)
            channel.flush()
        except OSError:
            return


class Inline:
    """The same interface, run in this process: one core, or no worker wanted."""

    def submit(self, function, *args) -> None:
        self._outcome = function(*args)

    def result(self):
        return self._outcome

    def close(self) -> None:
        pass


class Worker:
    """One worker process (a fresh interpreter: safe with the simulation's threads about, and it never
    runs the caller's main module); ``submit`` a job, ``result`` waits for it, ``close`` ends it."""

    def __init__(self) -> None:
        import subprocess
        import sys
        import tempfile

        import fsmtool

        env = dict(os.environ)
        home = str(Path(fsmtool.__file__).resolve().parents[1])  # this fsmtool, wherever it was imported
        env["PYTHONPATH"] = os.pathsep.join(p for p in (home, env.get("PYTHONPATH")) if p)
        self._errors = tempfile.TemporaryFile()
        self._process = subprocess.Popen(
            [sys.executable, "-c", "from fsmtool.report.worker import serve; serve()"],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=self._errors, env=env)
        self._sending = None
        self._busy = False

    def submit(self, function, *args) -> None:
        """Hand the job over; a thread sends it, so the caller goes on while the worker still imports."""
        import threading

        self._busy = True
        data = pickle.dumps((function, args), protocol=pickle.HIGHEST_PROTOCOL)
        self._sending = threading.Thread(target=self._send, args=(data,), daemon=True)
        self._sending.start()

    def _send(self, data: bytes) -> None:
        try:
            self._process.stdin.write(data)
            self._process.stdin.flush()
        except OSError:  # the worker has gone: result() says so
            pass

    def result(self):
        """The job's return value; its exception raised here, or RenderError if the worker died."""
        self._sending.join()
        try:
            ok, value = pickle.load(self._process.stdout)
        except (EOFError, OSError, pickle.UnpicklingError):
            raise RenderError(f"the process drawing part of the report ended unexpectedly "
                              f"({self._last_words()}); nothing of the report was kept") from None
        self._busy = False
        if not ok:
            raise value
        return value

    def _last_words(self) -> str:
        code = self._process.wait(timeout=5.0)
        self._errors.seek(0)
        lines = self._errors.read().decode("utf-8", "replace").strip().splitlines()
        return f"exit code {code}" + (f": {lines[-1]}" if lines else "")

    def close(self) -> None:
        """End the worker: at once if it is still busy (its files go with the staging folder)."""
        if self._busy:
            self._process.terminate()
        for pipe in (self._process.stdin, self._process.stdout):
            try:
                pipe.close()
            except OSError:
                pass
        try:
            self._process.wait(timeout=2.0)
        except Exception:  # noqa: BLE001 - subprocess.TimeoutExpired: it is killed
            self._process.kill()
            self._process.wait()
        self._errors.close()


def cores() -> int:
    """The cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def worker() -> Worker | Inline:
    """A Worker where a second core is free to run it, else the job runs inline: on a machine already
    busy (load average over its cores less one) a second process gains no wall time and costs its imports
    (about 0.7 s of CPU)."""
    n = cores()
    busy = os.getloadavg()[0] > n - 1 if hasattr(os, "getloadavg") else False
    return Worker() if n > 1 and not busy else Inline()
