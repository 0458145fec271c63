"""The hostile corpus: each folder of tests/hostile/ is one attack run as `python -m fsmtool` (see README)."""

from __future__ import annotations

import io
import os
import re
import shutil
import signal
import stat
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
import yaml

HOSTILE = Path(__file__).resolve().parent / "hostile"
ROOT = HOSTILE.parent.parent
CASES = sorted(p for p in HOSTILE.iterdir() if (p / "case.yaml").is_file())
KEYS = {"description", "args", "exit", "stdout", "stderr", "not_stdout", "not_stderr", "output_lines",
        "rule", "line", "findings", "timeout", "setup", "outputs", "forbid_writes_outside", "exists",
        "absent", "slow", "env"}
# [s] hang detection: a case still running after this is killed and fails. The bound (an answer
# under 5 s on 2 cores) is a speed figure, measured by benchmarks/bench_hostile.py, not asserted here: a
# timed assertion would fail on a busy shared machine.
DEFAULT_TIMEOUT = 30.0
# Where a case runs: SANDBOX/up/up/CASE, so that a path climbing out of the case ("../../x") still lands
# in the sandbox, where the write check sees it.
DEPTH = ("up1", "up2")


def _immutable(path: Path, on: bool) -> None:
    """chattr +i/-i: the one read-only marker root cannot write through (chmod binds only other users)."""
    subprocess.run(["chattr", "+i" if on else "-i", str(path)], check=False, capture_output=True)


def _setup(entries, cwd: Path, undo: list) -> None:
    """Make the case's named fixtures inside ``cwd`` (see tests/hostile/README.md for the list)."""
    for entry in entries or []:
        (kind, arg), = entry.items()
        if kind == "fifo":
            os.mkfifo(cwd / arg)
        elif kind == "symlink_loop":  # NAME -> NAME.loop -> NAME
            os.symlink(f"{arg}.loop", cwd / arg)
            os.symlink(arg, cwd / f"{arg}.loop")
        elif kind == "sparse":
            with open(cwd / arg["name"], "wb") as f:
                f.truncate(int(arg["size"]))
        elif kind == "readonly_dir":
            (cwd / arg).mkdir(parents=True, exist_ok=True)
            os.chmod(cwd / arg, 0o555)
            if os.geteuid() == 0:
                _immutable(cwd / arg, True)
                undo.append(lambda p=cwd / arg: _immutable(p, False))
        elif kind in ("devzero_link", "devfull_link"):
            os.symlink("/dev/zero" if kind == "devzero_link" else "/dev/full", cwd / arg)
        elif kind == "symlink":
            os.symlink(arg["target"], cwd / arg["name"])
        elif kind == "directory":
            (cwd / arg).mkdir(parents=True, exist_ok=True)
        elif kind == "npz_members":  # a zip of `count` members, each an empty .npy array
            empty = io.BytesIO()
            np.lib.format.write_array(empty, np.zeros(0))
            with zipfile.ZipFile(cwd / arg["name"], "w") as archive:
                for i in range(int(arg["count"])):
                    archive.writestr(f"m{i}.npy", empty.getvalue())
        else:
            raise ValueError(f"unknown setup fixture {kind!r}")


def _snapshot(root: Path) -> dict[str, tuple]:
    """Every path under ``root`` (symlinks not followed) with what would show a write to it."""
    out = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for name in dirnames + filenames:
            path = Path(dirpath) / name
            st = path.lstat()
            if stat.S_ISREG(st.st_mode):
                out[str(path.relative_to(root))] = ("file", st.st_size, st.st_mtime_ns)
            else:
                out[str(path.relative_to(root))] = ("other", stat.S_IFMT(st.st_mode))
    return out


def _written_outside(before: dict, after: dict, allowed: list[str]) -> list[str]:
    changed = [p for p in after if before.get(p) != after[p]] + [p for p in before if p not in after]
    return sorted(p for p in changed
                  if not any(p == a or p.startswith(a.rstrip("/") + "/") for a in allowed))


def _run(args: list[str], cwd: Path, home: Path, timeout: float,
         extra_env: dict | None = None) -> tuple[int | None, str, str]:
    env = dict(os.environ, HOME=str(home), MPLCONFIGDIR=str(home / "mpl"), TMPDIR=str(home),
               PYTHONPATH=str(ROOT), PYTHONDONTWRITEBYTECODE="1", MUJOCO_GL="egl")
    for key, value in (extra_env or {}).items():  # a case's `env`: null removes the variable
        if value is None:
            env.pop(key, None)
        else:
            env[key] = str(value)
    proc = subprocess.Popen([sys.executable, "-m", "fsmtool", *map(str, args)], cwd=cwd, env=env,
                            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout)
        rc = proc.returncode
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, err = proc.communicate()
        rc = None
    # bytes decoded by hand: text mode would turn a raw "\r" into "\n" and hide it
    return rc, out.decode("utf-8", "replace"), err.decode("utf-8", "replace")


def _has_finding(output: str, rule: str | None, line: str | None) -> bool:
    """A line of ``output`` naming ``rule`` ([rule]) and starting at ``line`` (FILE:LINE:) when given."""
    for text in output.splitlines():
        text = text.strip()
        if rule is not None and f"[{rule}]" not in text and f'"rule": "{rule}"' not in text:
            continue
        if line is not None and not text.startswith(f"{line}:"):
            continue
        return True
    return False


def _params():
    for case in CASES:
        spec = yaml.safe_load((case / "case.yaml").read_text(encoding="utf-8"))
        marks = [pytest.mark.slow] if spec.get("slow") else []
        yield pytest.param(case, spec, id=case.name, marks=marks)


def test_case_folders_are_named_by_defect():
    """Each folder is NN-slug: NN the defect of issue 9 it attacks (several cases may share a defect)."""
    assert CASES
    for case in CASES:
        assert re.fullmatch(r"[0-9]{2}-[a-z0-9-]+", case.name), case.name


def test_every_defect_has_a_case():
    """Issue 9 lists 14 defects; each stays fixed in at least one case."""
    assert {int(case.name[:2]) for case in CASES} >= set(range(1, 15))


def place(case: Path, tmp: Path) -> tuple[Path, Path, Path]:
    """(sandbox, the case's folder in it, an empty home) under ``tmp``: where a case runs."""
    sandbox, home = tmp / "sandbox", tmp / "home"
    cwd = sandbox.joinpath(*DEPTH, case.name)
    shutil.copytree(case, cwd, symlinks=True, ignore=shutil.ignore_patterns("case.yaml"))
    home.mkdir()
    return sandbox, cwd, home


@pytest.mark.parametrize(("case", "spec"), list(_params()))
def test_hostile_case(case: Path, spec: dict, tmp_path: Path):
    unknown = set(spec) - KEYS
    assert not unknown, f"{case.name}/case.yaml: unknown keys {sorted(unknown)}"
    sandbox, cwd, home = place(case, tmp_path)
    undo: list = []
    try:
        _setup(spec.get("setup"), cwd, undo)
        before = _snapshot(sandbox)
        rc, out, err = _run(spec["args"], cwd, home, float(spec.get("timeout", DEFAULT_TIMEOUT)),
                            spec.get("env"))
        after = _snapshot(sandbox)
    finally:
        for step in undo:
            step()
    shown = f"\n--- exit {rc}\n--- stdout\n{out}\n--- stderr\n{err}"
    assert rc is not None, f"no answer within {spec.get('timeout', DEFAULT_TIMEOUT)} s{shown}"
    assert "Traceback" not in err and "Traceback" not in out, shown
    assert rc == spec["exit"], shown
    for key, stream in (("stdout", out), ("stderr", err)):
        for text in spec.get(key, []):
            assert text in stream, f"{key} lacks {text!r}{shown}"
        for text in spec.get(f"not_{key}", []):
            assert text not in stream, f"{key} holds {text!r}{shown}"
    if "output_lines" in spec:
        assert len((out + err).splitlines()) == spec["output_lines"], shown
    wanted = list(spec.get("findings", []))
    if "rule" in spec or "line" in spec:
        wanted.append({"rule": spec.get("rule"), "line": spec.get("line")})
    for finding in wanted:
        assert _has_finding(out + err, finding.get("rule"), finding.get("line")), f"no {finding}{shown}"
    if spec.get("forbid_writes_outside", True):
        allowed = [str(Path(*DEPTH, case.name, o)) for o in spec.get("outputs", [])]
        written = _written_outside(before, after, allowed)
        assert not written, f"written outside {allowed or 'nothing'}: {written}{shown}"
    for path in spec.get("exists", []):
        assert (cwd / path).exists(), f"{path} is missing{shown}"
    for path in spec.get("absent", []):
        assert not (cwd / path).exists(), f"{path} exists{shown}"
