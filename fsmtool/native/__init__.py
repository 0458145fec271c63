"""The native control step: which step runs (C callback or numpy), why, and the one owner of mjcb_control.

The C extension ``fsmtool.native._step`` is built at install time (setup.py). If it is missing or does not
load, or FSMTOOL_NATIVE=0 is set, every run takes the numpy step; the first run says so once, as a warning.
"""

from __future__ import annotations

import os
import threading
import warnings

ENV = "FSMTOOL_NATIVE"  # "0": always the numpy step (CI runs the suite both ways)

_lock = threading.Lock()  # mjcb_control is process-global: one run owns it at a time
_warned = False
_module = None
_error: str | None = None


def _load():
    global _module, _error
    if _module is None and _error is None:
        try:
            from fsmtool.native import _step
        except ImportError as exc:  # not built (no compiler at install time) or not loadable
            _error = f"the C extension is not available ({exc})"
        else:
            _module = _step
    return _module


def disabled_by_env() -> bool:
    return os.environ.get(ENV, "").strip() in ("0", "false", "no", "off")


def status() -> tuple[bool, str]:
    """(native step active, one line saying which step runs and why)."""
    if disabled_by_env():
        return False, f"numpy step ({ENV}=0)"
    if _load() is None:
        return False, f"numpy step: {_error}"
    return True, f"native step (C control callback, {_module.__file__})"


def module():
    """The loaded extension, or None (with one warning per process) when the numpy step must run."""
    global _warned
    active, line = status()
    if active:
        return _module
    if not _warned and not disabled_by_env():
        _warned = True
        warnings.warn(f"fsmtool runs the {line}; runs are slower but give the same results",
                      RuntimeWarning, stacklevel=3)
    return None


def acquire() -> bool:
    """Take the process's control callback for one run; False if another run holds it."""
    return _lock.acquire(blocking=False)


def release() -> None:
    _lock.release()
