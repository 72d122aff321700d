"""asn.files: every file the project writes, atomically, through links, never over a read-only one.

Tables of targets (a plain file, a symlink, a read-only file, a FIFO, a
folder) and what a write does to each; temporaries a killed writer left
behind, removed by the next write of the same file and only those; the
growing file of `--log`, line by line, renamed at the end.
"""

import os
import signal
import subprocess
import sys
import time

import pytest

from asn.files import (
    STALE_AGE,
    FileWriteError,
    GrowingFile,
    atomic_write_bytes,
    atomic_write_text,
    remove_stale_temporaries,
)


def _dead_pid():
    done = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"],
        capture_output=True,
        text=True,
        check=True,
    )
    return int(done.stdout)


# == targets ==========================================================================
def test_a_symlink_is_written_through_to_its_target(tmp_path):
    real = tmp_path / "real.json"
    real.write_text("old")
    link = tmp_path / "link.json"
    link.symlink_to(real)
    atomic_write_text(link, "new")
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert real.read_text() == "new"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.json", "real.json"]


def test_a_dangling_symlink_makes_its_target(tmp_path):
    link = tmp_path / "link.json"
    link.symlink_to(tmp_path / "sub" / "made.json")
    (tmp_path / "sub").mkdir()
    atomic_write_text(link, "made")
    assert link.is_symlink() and (tmp_path / "sub" / "made.json").read_text() == "made"


def test_a_relative_symlink_in_another_folder(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    (tmp_path / "b" / "t.json").write_text("old")
    (tmp_path / "a" / "l.json").symlink_to("../b/t.json")
    atomic_write_text(tmp_path / "a" / "l.json", "new")
    assert (tmp_path / "b" / "t.json").read_text() == "new"
    assert (tmp_path / "a" / "l.json").is_symlink()


REFUSED = [
    # (what the target is, how to make it, the reason)
    ("read-only", lambda p: (p.write_text("keep"), p.chmod(0o444)), "it is read-only"),
    ("no write bit at all", lambda p: (p.write_text("keep"), p.chmod(0o000)), "it is read-only"),
    ("read and execute", lambda p: (p.write_text("keep"), p.chmod(0o555)), "it is read-only"),
    ("a FIFO", lambda p: os.mkfifo(p), "it is not a regular file"),
    ("a folder", lambda p: p.mkdir(), "it is a folder"),
]


@pytest.mark.parametrize("what, make, reason", REFUSED, ids=[r[0] for r in REFUSED])
@pytest.mark.parametrize("through_link", [False, True])
def test_a_target_that_is_not_a_writable_file_is_refused_and_kept(
    tmp_path, what, make, reason, through_link
):
    target = tmp_path / "t.json"
    make(target)
    before = os.stat(target)
    path = target
    if through_link:
        path = tmp_path / "link.json"
        path.symlink_to(target)
    with pytest.raises(FileWriteError) as info:
        atomic_write_bytes(path, b"new")
    assert str(info.value) == f"cannot write {path}: {reason}"
    after = os.stat(target)
    assert (after.st_ino, after.st_mode, after.st_mtime_ns) == (
        before.st_ino,
        before.st_mode,
        before.st_mtime_ns,
    )
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


def test_a_writable_file_keeps_its_inode_mode_and_gets_the_data(tmp_path):
    target = tmp_path / "t.json"
    target.write_text("old")
    target.chmod(0o751)
    atomic_write_bytes(target, b"new")
    assert target.read_bytes() == b"new" and target.stat().st_mode & 0o7777 == 0o751


# == temporaries left behind ==========================================================
@pytest.fixture
def alive():
    """The PID of a running process of the test's own (a writer still at work)."""
    sleeper = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(120)"])
    yield sleeper.pid
    assert sleeper.poll() is None  # asked whether it runs, never signalled
    sleeper.kill()
    sleeper.wait()


def test_the_temporaries_a_killed_writer_left_are_removed_by_the_next_write(tmp_path, alive):
    dead = _dead_pid()
    old = time.time() - STALE_AGE - 5
    names = {
        f".m.json.{dead}.abcd_123.tmp": "removed",  # its writer is gone
        ".m.json.zyxw9876.tmp": "removed",  # no writer named, and old
        ".m.json.newer000.tmp": "kept",  # no writer named, and recent
        f".m.json.{alive}.abcdefgh.tmp": "kept",  # its writer runs
        f".m.json.{os.getpid()}.abcdefgh.tmp": "kept",  # this process's
        f".m.json.x.{dead}.abcdefgh.tmp": "kept",  # the temporary of m.json.x
        f".m.{dead}.abcdefgh.tmp": "kept",  # the temporary of m
        f".m.json.{dead}.abcdefg.tmp": "kept",  # not a temporary's name
        f"m.json.{dead}.abcdefgh.tmp": "kept",
    }
    for name in names:
        (tmp_path / name).write_text("half")
    os.utime(tmp_path / ".m.json.zyxw9876.tmp", (old, old))
    atomic_write_text(tmp_path / "m.json", "whole")
    left = sorted(p.name for p in tmp_path.iterdir())
    assert left == sorted(["m.json"] + [n for n, fate in names.items() if fate == "kept"])


def test_removing_reports_the_names_and_ignores_a_missing_folder(tmp_path):
    dead = _dead_pid()
    (tmp_path / f".a.{dead}.abcdefgh.tmp").write_text("")
    assert remove_stale_temporaries(tmp_path / "a") == [f".a.{dead}.abcdefgh.tmp"]
    assert remove_stale_temporaries(tmp_path / "nowhere" / "a") == []


KILLED_WRITER = """
import os, sys, time
from asn import files
def hang(*args):
    print("writing", flush=True)
    time.sleep(60)
os.replace = hang
files.atomic_write_text(sys.argv[1], "new")
"""


def test_a_writer_killed_mid_write_leaves_the_old_file_and_the_next_write_cleans_up(tmp_path):
    target = tmp_path / "m.json"
    target.write_text("old")
    writer = subprocess.Popen(
        [sys.executable, "-c", KILLED_WRITER, str(target)], stdout=subprocess.PIPE, text=True
    )
    assert writer.stdout.readline() == "writing\n"
    writer.send_signal(signal.SIGKILL)
    writer.wait()
    temporaries = [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")]
    assert len(temporaries) == 1 and temporaries[0].startswith(f".m.json.{writer.pid}.")
    assert target.read_text() == "old"
    atomic_write_text(target, "newer")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.json"]
    assert target.read_text() == "newer"


# == the growing file =================================================================
def test_a_growing_file_has_each_line_at_once_and_its_name_at_close(tmp_path):
    target = tmp_path / "s.log"
    target.write_text("the last session's")
    log = GrowingFile(target)
    part = tmp_path / "s.log.part"
    log.write("OK 1 ")
    assert part.read_text() == ""
    log.write(".\n1 OK")
    assert part.read_text() == "OK 1 .\n"
    assert target.read_text() == "the last session's"
    log.write(" \u00e9")
    log.close()
    assert target.read_text() == "OK 1 .\n1 OK \u00e9"
    assert not part.exists()
    log.close()  # a second close does nothing
    assert target.read_text() == "OK 1 .\n1 OK \u00e9"


def test_a_growing_file_goes_through_a_symlink(tmp_path):
    (tmp_path / "logs").mkdir()
    link = tmp_path / "s.log"
    link.symlink_to(tmp_path / "logs" / "real.log")
    log = GrowingFile(link)
    log.write("line\n")
    assert (tmp_path / "logs" / "real.log.part").read_text() == "line\n"
    log.close()
    assert link.is_symlink() and (tmp_path / "logs" / "real.log").read_text() == "line\n"


def test_a_growing_file_never_takes_an_existing_part(tmp_path):
    part = tmp_path / "s.log.part"
    part.write_text("a killed session's lines\n")
    with pytest.raises(FileWriteError) as info:
        GrowingFile(tmp_path / "s.log")
    assert str(info.value) == (
        f"cannot write {tmp_path / 's.log'}: {part} is there (another session's, or a killed one's)"
    )
    assert part.read_text() == "a killed session's lines\n"


@pytest.mark.parametrize("what, make, reason", REFUSED, ids=[r[0] for r in REFUSED])
def test_a_growing_file_refuses_what_a_write_refuses(tmp_path, what, make, reason):
    make(tmp_path / "s.log")
    with pytest.raises(FileWriteError, match=f": {reason}$"):
        GrowingFile(tmp_path / "s.log")
    assert not (tmp_path / "s.log.part").exists()


def test_a_growing_file_in_no_folder_is_refused(tmp_path):
    with pytest.raises(FileWriteError) as info:
        GrowingFile(tmp_path / "no" / "s.log")
    assert str(info.value) == f"cannot write {tmp_path / 'no' / 's.log'}: No such file or directory"


def test_a_discarded_growing_file_leaves_its_target_as_it_was(tmp_path):
    target = tmp_path / "s.log"
    target.write_text("the last session's")
    log = GrowingFile(target)
    log.write("a line\n")
    log.discard()
    log.discard()  # a second discard does nothing
    log.close()  # nor a close after it
    assert target.read_text() == "the last session's"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.log"]


def test_another_users_running_writer_keeps_its_temporary(tmp_path, monkeypatch):
    def not_ours(pid, signum):
        raise PermissionError(1, "Operation not permitted")

    (tmp_path / ".a.12345.abcdefgh.tmp").write_text("")
    monkeypatch.setattr(os, "kill", not_ours)
    assert remove_stale_temporaries(tmp_path / "a") == []
    assert (tmp_path / ".a.12345.abcdefgh.tmp").exists()


def test_a_growing_file_keeps_the_callers_path(tmp_path):
    log = GrowingFile(str(tmp_path / "s.log"))
    assert log.path == str(tmp_path / "s.log") and log.part == tmp_path / "s.log.part"
    log.discard()


def test_a_growing_file_gets_the_usual_mode(tmp_path):
    umask = os.umask(0o022)
    try:
        log = GrowingFile(tmp_path / "s.log")
        log.close()
    finally:
        os.umask(umask)
    assert (tmp_path / "s.log").stat().st_mode & 0o7777 == 0o644


def test_a_growing_file_leaves_no_descriptor_open(tmp_path):
    before = len(os.listdir("/proc/self/fd"))
    for name in ("a", "b"):
        GrowingFile(tmp_path / f"{name}.log").close()
        GrowingFile(tmp_path / f"{name}.log").discard()
    assert len(os.listdir("/proc/self/fd")) == before


def test_a_growing_file_that_cannot_be_written_says_so(tmp_path, monkeypatch):
    log = GrowingFile(tmp_path / "s.log")

    def full(fd, data):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "write", full)
    with pytest.raises(FileWriteError) as info:
        log.write("a line\n")
    assert str(info.value) == f"cannot write {tmp_path / 's.log'}: No space left on device"
    monkeypatch.undo()
    log.discard()


def test_a_growing_file_that_cannot_be_renamed_says_so_and_keeps_its_part(tmp_path, monkeypatch):
    log = GrowingFile(tmp_path / "s.log")
    log.write("a line\n")

    def refused(*args):
        raise OSError(30, "Read-only file system")

    monkeypatch.setattr(os, "replace", refused)
    with pytest.raises(FileWriteError, match="s.log: Read-only file system$"):
        log.close()
    assert (tmp_path / "s.log.part").read_text() == "a line\n"


def test_ctrl_c_during_an_atomic_write_leaves_no_temporary_and_the_old_file(tmp_path, monkeypatch):
    path = tmp_path / "m.json"
    path.write_text("old")

    def interrupted(fd):
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "fsync", interrupted)
    with pytest.raises(KeyboardInterrupt):
        atomic_write_text(path, "new")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.json"]
    assert path.read_text() == "old"
