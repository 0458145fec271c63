"""fsmtool's one exception family: every error a user can cause is an FsmtoolError with a clear message."""

from __future__ import annotations


class FsmtoolError(Exception):
    """Base of every error fsmtool raises on purpose; the CLI prints it without a traceback."""

    exit_code = 1


class UsageError(FsmtoolError):
    """The command line itself is wrong: a missing file, a bad flag value."""

    exit_code = 2


class MachineError(FsmtoolError):
    """A machine, composite or scenario file is invalid; carries every finding."""

    def __init__(self, findings, message: str | None = None):
        self.findings = list(findings)
        first = self.findings[0].render() if self.findings else "invalid file"
        more = len(self.findings) - 1
        super().__init__(message or (first + (f" (and {more} more)" if more > 0 else "")))


class ModelError(FsmtoolError):
    """A machine does not fit its model: an unknown model, joint or actuator."""


class RenderError(FsmtoolError):
    """No offscreen renderer works on this machine."""

