"""Writing files atomically: every file the project writes goes through here.

Not in the listing (it ports no block or word). A temporary file in the
target's folder is written, flushed to disk and renamed over the target, so
a crash leaves either the old file or the new one, never half of one. Every
failure to write is one :class:`FileWriteError`, worded `cannot write PATH:
REASON` with the caller's path, never the temporary file's name.

The target is the file a symlink names (the link stays a link); a target
that is read-only, a folder or not a regular file (a FIFO, a device) is
refused and left as it is. A write first removes the temporaries a killed
writer of the same file left behind (`.NAME.PID.XXXXXXXX.tmp` whose PID no
longer runs, and the older `.NAME.XXXXXXXX.tmp` once a minute old).

:func:`same_file` tells whether two names are one file (links included,
or one path once resolved when the file is not there yet).

:class:`GrowingFile` is the other way to write a file: line by line as a
session goes (the shell's `--log`), into `NAME.part`, renamed over NAME
when it is closed; a killed writer leaves `NAME.part` with every line it
wrote.
"""

from __future__ import annotations

import contextlib
import os
import re
import stat
import tempfile
import time
from pathlib import Path

STALE_AGE = 60.0
"""Seconds after which a temporary file that names no writer counts as left behind."""


def same_file(a: str | os.PathLike, b: str | os.PathLike) -> bool:
    """Whether `a` and `b` name one file: the same inode when both exist (a
    link, a hard link), else the same path once symlinks are resolved (a
    file not made yet)."""
    try:
        return os.path.samefile(a, b)
    except (OSError, ValueError):
        return os.path.realpath(a) == os.path.realpath(b)


class FileWriteError(OSError):
    """A file could not be written: `cannot write PATH: REASON`, one line.

    An OSError, so callers that catch OSError still do; `filename` is the
    caller's path and `strerror` the reason.
    """

    def __init__(self, path: str | os.PathLike, reason: str, errno: int | None = None):
        super().__init__(errno, reason)
        self.filename = os.fspath(path)

    def __str__(self) -> str:
        return f"cannot write {self.filename}: {self.strerror}"


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write `data` to `path` atomically; on any failure the target is untouched.

    Raises :class:`FileWriteError` naming `path` for every OS failure.
    """
    try:
        _write_replacing(path, data)
    except FileWriteError:
        raise
    except OSError as e:
        raise FileWriteError(path, _reason(e), e.errno) from None


def atomic_write_text(path: str | os.PathLike, text: str) -> None:
    """Write `text` as UTF-8 to `path` atomically."""
    atomic_write_bytes(path, text.encode("utf-8"))


def _reason(e: OSError) -> str:
    """The OS's words for the failure, without any file name."""
    return e.strerror or str(e) or type(e).__name__


def _write_replacing(path: str | os.PathLike, data: bytes) -> None:
    target = writable_target(path)
    remove_stale_temporaries(target)
    mode = _mode_for(target)
    fd, tmp = tempfile.mkstemp(
        prefix=f".{target.name}.{os.getpid()}.", suffix=".tmp", dir=target.parent
    )
    try:
        os.fchmod(fd, mode)
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def writable_target(path: str | os.PathLike) -> Path:
    """The file a write of `path` replaces (through symlinks), or FileWriteError.

    A folder, a file that is not a regular one and a read-only file (no
    write permission bit, or none for this user) are refused.
    """
    target = Path(os.path.realpath(path))
    try:
        info = os.stat(target)
    except FileNotFoundError:
        return target
    if stat.S_ISDIR(info.st_mode):
        raise FileWriteError(path, "it is a folder")
    if not stat.S_ISREG(info.st_mode):
        raise FileWriteError(path, "it is not a regular file")
    if not info.st_mode & 0o222 or not os.access(target, os.W_OK):
        raise FileWriteError(path, "it is read-only")
    return target


def _mode_for(target: Path) -> int:
    """The target's own mode if it exists, else what open() would give it."""
    try:
        return target.stat().st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def remove_stale_temporaries(target: Path) -> list[str]:
    """Remove the temporaries of `target` that killed writers left; their names."""
    pattern = re.compile(rf"\.{re.escape(target.name)}\.(?:(\d+)\.)?[a-z0-9_]{{8}}\.tmp")
    try:
        names = os.listdir(target.parent)
    except OSError:
        return []
    removed = []
    for name in names:
        match = pattern.fullmatch(name)
        if match and _left_behind(target.parent / name, match.group(1)):
            with contextlib.suppress(OSError):
                os.unlink(target.parent / name)
                removed.append(name)
    return removed


def _left_behind(temporary: Path, pid: str | None) -> bool:
    """A temporary whose writer is gone: its PID runs no more (or, named by none, it is old)."""
    if pid is None:
        try:
            return time.time() - temporary.stat().st_mtime > STALE_AGE
        except OSError:
            return False
    if int(pid) == os.getpid():
        return False
    try:
        os.kill(int(pid), 0)
    except ProcessLookupError:
        return True
    except OSError:  # another user's process: running
        return False
    return False


class GrowingFile:
    """A file written as it goes: `NAME.part`, renamed over NAME by :meth:`close`.

    Opening makes `NAME.part` (never an existing one: that is another
    session's, or a killed one's, left for its owner) after the checks of
    :func:`writable_target`; every complete line written is in the file at
    once (flushed, not synced). FileWriteError, naming `path`, for anything
    that cannot be done.
    """

    def __init__(self, path: str | os.PathLike):
        self.path = os.fspath(path)
        self.target = writable_target(path)
        self.part = self.target.with_name(self.target.name + ".part")
        self._pending = ""
        try:
            self._fd: int | None = os.open(
                self.part, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_APPEND, 0o666
            )
        except FileExistsError:
            raise FileWriteError(
                path, f"{self.part} is there (another session's, or a killed one's)"
            ) from None
        except OSError as e:
            raise FileWriteError(path, _reason(e), e.errno) from None

    def write(self, text: str) -> None:
        """Add `text`; what ends a line goes to the file now."""
        head, newline, tail = (self._pending + text).rpartition("\n")
        self._pending = tail
        if newline:
            self._append(head + newline)

    def _append(self, text: str) -> None:
        data = text.encode("utf-8", errors="replace")
        try:
            while data and self._fd is not None:
                data = data[os.write(self._fd, data) :]
        except OSError as e:
            raise FileWriteError(self.path, _reason(e), e.errno) from None

    def discard(self) -> None:
        """Remove `NAME.part` and leave NAME as it was (nothing was run)."""
        if self._fd is None:
            return
        fd, self._fd = self._fd, None
        os.close(fd)
        with contextlib.suppress(OSError):
            os.unlink(self.part)

    def close(self, *, keep_part: bool = False) -> None:
        """Write the rest and rename `NAME.part` over NAME (with `keep_part`,
        leave it `NAME.part`, NAME untouched); FileWriteError if not."""
        if self._fd is None:
            return
        try:
            self._append(self._pending)
            self._pending = ""
        finally:
            fd, self._fd = self._fd, None
            os.close(fd)
        if keep_part:
            return
        try:
            os.replace(self.part, self.target)
        except OSError as e:
            raise FileWriteError(self.path, _reason(e), e.errno) from None
