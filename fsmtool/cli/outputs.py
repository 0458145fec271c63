"""Output folders the CLI verbs own: what is in one is all of one run, and nothing else is ever deleted.

simulate builds its files in a fresh hidden sibling of the folder and swaps it in at the end (RunFolder),
so a killed or failed run leaves the folder as it was. optimize keeps its checkpoint in place, resumable
(claim_in_place). Either replaces a folder only when it holds nothing but files fsmtool writes: a folder
with anything else in it is refused, never wiped. MANIFEST names the run a folder holds.
"""

from __future__ import annotations

import os
import re
import secrets
import shutil
import stat
from contextlib import contextmanager
from pathlib import Path

from fsmtool import __version__
from fsmtool.errors import FsmtoolError, UsageError
from fsmtool.optimize.checkpoint import CHECKPOINT
from fsmtool.report.files import temporary_name, write_json
from fsmtool.report.search import PROGRESS

RUNS = Path("runs")  # where a run goes without --out: runs/<name>
MANIFEST = "fsmtool-run.json"
# What a search's folder holds (fsmtool/cli/search.py writes it), and what a resume keeps of it.
SEARCH_FILES = (CHECKPOINT, "best.yaml", "result.json", "history.csv", PROGRESS, "report.html")
SEARCH_KEPT = (CHECKPOINT, "best.yaml", "history.csv", PROGRESS)
_STAGING = ".fsmtool-"  # hidden siblings: .<folder>.fsmtool-<pid>-<random> (new), ...-old-... (replaced)
# The file fsmtool puts in every hidden sibling it makes: a stale sibling is removed only when it holds
# this marker and nothing but files fsmtool writes (a user's folder of that name is never touched).
MARKER = ".fsmtool-staging"
_OLD_RUN = "run"  # in an ...-old-... sibling: the replaced run folder


def default_out(name: str, suffix: str = "") -> Path:
    """runs/<name><suffix> for a spec's name, made a single safe folder name that stays inside runs/."""
    safe = re.sub(r"\.{2,}", "_", re.sub(r"[^A-Za-z0-9_.-]+", "_", name)).lstrip("._-")[:64] or "unnamed"
    out = RUNS / f"{safe}{suffix}"
    # belt and braces: the name is one plain component, and runs/<name> must not be a link out of runs/
    if Path(os.path.realpath(out)).parent != Path(os.path.realpath(RUNS)):
        raise UsageError(f"the default output folder '{out}' leads out of '{RUNS}/'; choose one with --out")
    return out


@contextmanager
def write_errors(what: Path):
    """Any OSError while writing the outputs is one clear error (exit 1) naming the folder."""
    try:
        yield
    except OSError as exc:
        raise FsmtoolError(f"cannot write output folder '{what}': {exc.strerror or exc}") from None


def _real(path: str | Path) -> Path:
    out = Path(os.path.realpath(path))  # a symlinked folder: its target is the run folder
    if out.parent == out:
        raise UsageError(f"'{path}' cannot be an output folder: fsmtool replaces its output folder")
    cwd = Path.cwd().resolve()
    if cwd == out or out in cwd.parents:
        raise UsageError(f"'{path}' holds the current folder: fsmtool replaces its output folder; "
                         "name a folder inside it")
    return out


def _ours(name: str, outputs: tuple[str, ...]) -> bool:
    """A name fsmtool writes in a run folder (the marker too: a run killed just after its swap leaves it)."""
    return name in (MANIFEST, MARKER) or name in outputs or \
        name in {temporary_name(o) for o in (*outputs, MANIFEST)}


def check_replaceable(out: Path, outputs: tuple[str, ...], shown: str | Path) -> None:
    """UsageError unless ``out`` is absent, empty, or holds only regular files named in ``outputs``."""
    try:
        info = os.lstat(out)
    except FileNotFoundError:
        return
    except OSError as exc:
        raise UsageError(f"cannot use output folder '{shown}': {exc.strerror or exc}") from None
    if not stat.S_ISDIR(info.st_mode):
        raise UsageError(f"cannot create output folder '{shown}': a file is in the way")
    try:
        entries = list(os.scandir(out))
    except OSError as exc:
        raise UsageError(f"cannot use output folder '{shown}': {exc.strerror or exc}") from None
    foreign = sorted(e.name for e in entries
                     if not (_ours(e.name, outputs) and e.is_file(follow_symlinks=False)))
    if foreign:
        listed = ", ".join(f"'{n}'" for n in foreign[:3]) + (" ..." if len(foreign) > 3 else "")
        if _a_search(foreign):  # fsmtool's own files, of another verb: say so (issue 18, defect 11)
            raise UsageError(f"output folder '{shown}' holds a search of fsmtool optimize ({listed}); it is "
                             "not replaced (its checkpoint resumes with --resume): choose another --out")
        raise UsageError(f"output folder '{shown}' holds files fsmtool did not write ({listed}); it is "
                         "not replaced: choose another --out, or empty it")


def _a_search(names: list[str]) -> bool:
    """Whether ``names`` are all files a search writes (SEARCH_FILES) or their temporaries."""
    return all(_ours(n, SEARCH_FILES) for n in names)


def manifest(verb: str, name: str, files, *, complete: bool = True, **extra) -> dict:
    return {"fsmtool": __version__, "verb": verb, "name": name, "complete": complete,
            "files": sorted(files), **extra}


class RunFolder:
    """A run's files built in a fresh hidden sibling of ``out`` and swapped in whole by ``commit``.

    Made before the run, so an unwritable place is found before any simulation; ``discard`` (always
    call it, in a ``finally``) removes what an unfinished run built.
    """

    def __init__(self, out: str | Path, outputs: tuple[str, ...]) -> None:
        self.shown, self.outputs = Path(out), outputs
        self.out = _real(out)
        check_replaceable(self.out, outputs, self.shown)
        try:
            self.out.parent.mkdir(parents=True, exist_ok=True)
            _remove_stale(self.out, outputs)
            self.staging = _sibling(self.out, "")
        except OSError as exc:
            raise UsageError(f"cannot create output folder '{self.shown}': {exc.strerror or exc}") from None
        if self.out.exists() and not os.access(self.out, os.W_OK | os.X_OK):
            self.discard()
            raise UsageError(f"cannot replace output folder '{self.shown}': no permission to write in it")

    def commit(self, record: dict) -> None:
        """Write the manifest and put the built folder in place of ``out`` (raises OSError)."""
        write_json(self.staging / MANIFEST, record)
        check_replaceable(self.out, self.outputs, self.shown)  # still ours: nothing appeared meanwhile
        old = None
        if self.out.exists() and any(self.out.iterdir()):
            old = _sibling(self.out, "old-")
            os.replace(self.out, old / _OLD_RUN)
        os.replace(self.staging, self.out)  # an empty folder is replaced in one step
        self.staging = None
        os.unlink(self.out / MARKER)
        if old is not None:
            _remove_known(old / _OLD_RUN, self.outputs)
            os.unlink(old / MARKER)
            os.rmdir(old)

    def discard(self) -> None:
        if self.staging is not None:
            shutil.rmtree(self.staging, ignore_errors=True)
            self.staging = None


def _sibling(out: Path, kind: str) -> Path:
    """A new hidden folder beside ``out`` (mode as the umask says, like any folder of the user's), marked
    as fsmtool's by MARKER."""
    path = out.with_name(f".{out.name}{_STAGING}{kind}{os.getpid()}-{secrets.token_hex(4)}")
    os.mkdir(path)
    with open(path / MARKER, "x", encoding="utf-8") as f:
        f.write("a hidden folder of a fsmtool run; removed by the next run into the folder beside it\n")
    return path


def _remove_known(folder: Path, outputs: tuple[str, ...]) -> None:
    """Remove a replaced run's files (names fsmtool writes) and then the folder; anything else stays."""
    for entry in os.scandir(folder):
        if _ours(entry.name, outputs) and entry.is_file(follow_symlinks=False):
            os.unlink(entry.path)
    os.rmdir(folder)


def _remove_stale(out: Path, outputs: tuple[str, ...]) -> None:
    """Hidden siblings left by runs into ``out`` that were killed (their process is gone).

    Only a folder of exactly fsmtool's name that holds its MARKER and nothing but files a run writes (an
    ...-old-... one also the replaced run folder, holding only such files) is removed; anything else is
    left whole, and a sweep that fails is left for the next run.
    """
    pattern = re.compile(re.escape(f".{out.name}{_STAGING}") + r"(old-)?(\d{1,10})-[0-9a-f]{8}")
    for entry in os.scandir(out.parent):
        match = pattern.fullmatch(entry.name)
        if not match or not entry.is_dir(follow_symlinks=False) or _alive(int(match.group(2))):
            continue
        folder = Path(entry.path)
        inner = _OLD_RUN if match.group(1) else None
        try:
            if not os.path.isfile(folder / MARKER) or not _only_ours(folder, outputs, inner):
                continue
            if inner is not None and os.path.lexists(folder / inner):
                if not _only_ours(folder / inner, outputs, None):
                    continue
                _remove_known(folder / inner, outputs)
            _remove_known(folder, outputs)
        except OSError:
            continue


def _only_ours(folder: Path, outputs: tuple[str, ...], inner: str | None) -> bool:
    """Whether ``folder`` holds only regular files fsmtool writes (and a real folder named ``inner``)."""
    for e in os.scandir(folder):
        if e.name == inner and e.is_dir(follow_symlinks=False):
            continue
        if not (_ours(e.name, outputs) and e.is_file(follow_symlinks=False)):
            return False
    return True


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError):
        return True
    return True


def claim_in_place(out: str | Path, outputs: tuple[str, ...], keep: tuple[str, ...], record: dict) -> Path:
    """``out`` made this verb's folder in place (optimize: its checkpoint stays resumable).

    The folder must be absent, empty or hold only ``outputs``; the outputs not in ``keep`` and any
    hidden temporary a killed run left are removed, and the manifest marks the folder incomplete until
    the verb rewrites it. Before any simulation, so an unwritable folder is found first.
    """
    real = _real(out)
    check_replaceable(real, outputs, out)
    try:
        real.mkdir(parents=True, exist_ok=True)
        for entry in os.scandir(real):
            if entry.name not in keep and entry.name != MANIFEST and entry.is_file(follow_symlinks=False):
                os.unlink(entry.path)
        write_json(real / MANIFEST, record)
    except OSError as exc:
        raise UsageError(f"cannot write in output folder '{out}': {exc.strerror or exc}") from None
    return Path(out)

