"""Reading untrusted files (fsmtool/reading.py): regular files only, never past the limit, no block."""

from __future__ import annotations

import os

from fsmtool import reading
from fsmtool.reading import examine, identity, read_limited


def test_a_regular_file_is_read_whole(tmp_path):
    path = tmp_path / "m.yaml"
    path.write_bytes(b"a: 1\n")
    assert read_limited(path) == (b"a: 1\n", None)


def test_what_is_not_a_file_says_what_it_is(tmp_path):
    os.mkfifo(tmp_path / "pipe")
    os.symlink("loop", tmp_path / "loop")
    os.symlink("gone", tmp_path / "broken")
    (tmp_path / "dir").mkdir()
    cases = {"pipe": ("not-a-file", "a named pipe (FIFO)"), "loop": ("not-a-file", "symlink loop"),
             "dir": ("not-a-file", "a directory"), "broken": ("missing", "broken symlink"),
             "nothing": ("missing", "does not exist"), "x\0y": ("missing", "NUL")}
    for name, (reason, words) in cases.items():
        data, problem = read_limited(tmp_path / name)
        assert data is None and problem.reason == reason and words in problem.message, (name, problem)
    assert read_limited("/dev/zero")[1].message == "is a character device, not a file"


def test_a_large_file_is_refused_from_its_size(tmp_path):
    path = tmp_path / "big"
    with open(path, "wb") as f:
        f.truncate(3_000_000_000)  # sparse: no disk used, and no byte of it is read
    assert examine(path).message.startswith("is 3000000000 bytes; more than 1000000 is refused")
    path.write_bytes(b"x" * 100)
    assert read_limited(path, limit=10)[1].reason == "too-large"


def test_never_more_than_the_limit_plus_one_byte_is_read(tmp_path, monkeypatch):
    # A file that grows after its size was checked: the read itself stops at limit + 1 bytes.
    path = tmp_path / "growing"
    path.write_bytes(b"x" * 1000)
    monkeypatch.setattr(reading, "examine", lambda p, limit: None)
    reads = []
    real_read = os.read
    monkeypatch.setattr(reading.os, "read", lambda fd, n: reads.append(n) or real_read(fd, n))
    data, problem = read_limited(path, limit=10)
    assert data is None and problem.message.startswith("is more than 10 bytes")
    assert sum(reads) == 11


def test_identity_survives_a_symlink_loop(tmp_path):
    os.symlink("loop", tmp_path / "loop")
    (tmp_path / "a").write_text("x")
    os.symlink("a", tmp_path / "b")
    assert identity(tmp_path / "loop") == ("path", str(tmp_path / "loop"))
    assert identity(tmp_path / "a") == identity(tmp_path / "b")
