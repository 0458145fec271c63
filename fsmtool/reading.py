"""Reading an untrusted file: regular files only, never more than a size limit, never blocking on a pipe.

Below the loader and the body layer, so that both (and whatever reads a run folder or a checkpoint) read
untrusted bytes the same way.
"""

from __future__ import annotations

import errno
import os
import stat
from dataclasses import dataclass

from fsmtool.findings import quote

MAX_BYTES = 1_000_000  # [bytes] the default limit: a machine file is a few kilobytes

# What a path that is not a regular file is, in a message.
_KINDS = (
    (stat.S_ISDIR, "a directory"),
    (stat.S_ISFIFO, "a named pipe (FIFO)"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISSOCK, "a socket"),
)
# open(2) flags: O_NONBLOCK so that a FIFO swapped in after the stat cannot block the open; O_NOCTTY so
# that a terminal never becomes ours.
_FLAGS = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0) | getattr(os, "O_BINARY", 0)
_CHUNK = 1 << 16  # [bytes]


@dataclass(frozen=True)
class Unreadable:
    """Why a path gave no text: ``missing`` (nothing there), ``not-a-file``, ``too-large`` or ``io``."""

    reason: str
    message: str  # completes "FILE ...": "is a directory, not a file"


def kind_of_mode(mode: int) -> str | None:
    """"a directory", "a named pipe (FIFO)" ... for anything but a regular file; None for a file."""
    if stat.S_ISREG(mode):
        return None
    return next((word for test, word in _KINDS if test(mode)), "not a regular file")


def _os_problem(exc: OSError, path) -> Unreadable:
    if exc.errno == errno.ELOOP:
        return Unreadable("not-a-file", "is a symlink loop, not a file")
    if exc.errno in (errno.ENOENT, errno.ENOTDIR):
        if os.path.islink(path):
            return Unreadable("missing", f"is a broken symlink (to {quote(_target(path))})")
        return Unreadable("missing", "does not exist")
    return Unreadable("io", f"cannot be read: {exc.strerror or exc}")


def _target(path) -> str:
    try:
        return os.readlink(path)
    except OSError:
        return "?"


def _too_large(size: int | None, limit: int) -> Unreadable:
    """``size`` None: the file grew past the limit while it was read."""
    what = f"is {size} bytes" if size is not None else f"is more than {limit} bytes"
    return Unreadable("too-large", f"{what}; more than {limit} is refused (a machine file is a few "
                                   "kilobytes)")


def examine(path, limit: int = MAX_BYTES) -> Unreadable | None:
    """Why ``path`` is not a readable regular file within ``limit`` bytes, or None when it looks like one."""
    if "\x00" in os.fspath(path):  # no file has such a name; os.stat would raise ValueError
        return Unreadable("missing", "does not exist (a path cannot hold a NUL character)")
    try:
        st = os.stat(path)
    except OSError as exc:
        return _os_problem(exc, path)
    kind = kind_of_mode(st.st_mode)
    if kind is not None:
        return Unreadable("not-a-file", f"is {kind}, not a file")
    if st.st_size > limit:
        return _too_large(st.st_size, limit)
    return None


def identity(path) -> tuple:
    """What makes two paths the same file (device and inode), or the path itself when it cannot be stat'ed."""
    try:
        st = os.stat(path)
    except (OSError, ValueError):  # ValueError: a NUL in the path
        return ("path", os.fspath(path))
    return ("inode", st.st_dev, st.st_ino)


def read_limited(path, limit: int = MAX_BYTES) -> tuple[bytes | None, Unreadable | None]:
    """(The bytes of regular file ``path``, None) or (None, why not); never reads more than limit + 1 bytes.

    The path is stat'ed before it is opened (a device is never opened), and the open file is checked
    again, so a file swapped for a FIFO or device in between is refused too.
    """
    problem = examine(path, limit)
    if problem is not None:
        return None, problem
    try:
        fd = os.open(path, _FLAGS)
    except OSError as exc:
        return None, _os_problem(exc, path)
    try:
        kind = kind_of_mode(os.fstat(fd).st_mode)
        if kind is not None:
            return None, Unreadable("not-a-file", f"is {kind}, not a file")
        chunks, size = [], 0
        while size <= limit:
            chunk = os.read(fd, min(_CHUNK, limit + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
    except OSError as exc:
        return None, _os_problem(exc, path)
    finally:
        os.close(fd)
    if size > limit:
        return None, _too_large(None, limit)
    return b"".join(chunks), None
