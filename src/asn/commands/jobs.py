"""Running a census or sweep from the command line: Dask, progress, JSON.

A job that cannot start or finish (no Dask, a scheduler out of reach, a
JSON file that cannot be written) prints one line, `asn census: ...`, with
status 2 when the arguments are to blame and 1 otherwise. The Dask client is
made here, and only its executor goes to the library
(:func:`asn.census.census`).

Every command that writes files chooses alike: a missing folder is made
(:func:`make_folder`), and each path written is printed on a line of its
own on stdout once it is written (:func:`say_written`). Ports no FORTH word.
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import json
import os
import sys
from collections.abc import Callable, Iterator
from concurrent.futures import Executor
from pathlib import Path

from asn.census import DEFAULT_CHUNK, TAIL
from asn.commands.arguments import add_session_arguments, frozen_steps, positive_int
from asn.files import FileWriteError, atomic_write_text, writable_target
from asn.progress import Progress

CONNECT_TIMEOUT = 5.0  # seconds to reach a Dask scheduler

Job = Callable[[Executor | None, Progress], tuple[dict, str]]
"""job(executor, progress) -> (the JSON document, the table)."""


class JobError(Exception):
    """A job that cannot start or finish: a one-line message and an exit status."""

    def __init__(self, message: str, status: int = 1):
        super().__init__(message)
        self.status = status


def add_job_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of `asn census` and `asn sweep`: the session's, and how to run."""
    add_session_arguments(parser)
    parser.add_argument(
        "--frozen-steps",
        type=frozen_steps,
        default=100,
        metavar="N",
        help=f"steps of each frozen run (default: 100; at least {TAIL})",
    )
    parser.add_argument(
        "--wide",
        action="store_true",
        help="one line per row, wider than 80 columns (the default tables fit 80)",
    )
    add_run_arguments(parser, DEFAULT_CHUNK)


def add_run_arguments(parser: argparse.ArgumentParser, chunk: int) -> None:
    """How any census-like job runs: tasks of `chunk` states, where, and its output."""
    parser.add_argument(
        "--chunk",
        type=positive_int,
        default=chunk,
        metavar="N",
        help=f"RND states per task (default: {chunk})",
    )
    parser.add_argument(
        "--scheduler", metavar="ADDRESS", help="run on a Dask distributed cluster (needs asn[dask])"
    )
    parser.add_argument(
        "--json",
        nargs="?",
        const="-",
        metavar="PATH",
        help="write the results as JSON to PATH (atomically), or to stdout with no PATH",
    )
    parser.add_argument(
        "--no-progress", action="store_true", help="no progress bar, even on a terminal"
    )


def run_job(name: str, args: argparse.Namespace, job: Job, unit: str = "machine-steps") -> int:
    """Run job(executor, progress), its bar counting in `unit`, report it; the exit status."""
    try:
        check_json_target(args.json)
        with executor_for(args.scheduler) as executor, progress_bar(args, name, unit) as bar:
            document, table = job(executor, bar)
        _report(args, document, table)
    except JobError as error:
        sys.stderr.write(f"asn {name}: {error}\n")
        return error.status
    return 0


def progress_bar(args: argparse.Namespace, label: str, unit: str = "machine-steps") -> Progress:
    """The job's bar, counting in `unit`: on a terminal, unless --no-progress."""
    bar = Progress(label, unit=unit)
    if getattr(args, "no_progress", False):
        bar.enabled = False
    return bar


@contextlib.contextmanager
def executor_for(address: str | None) -> Iterator[Executor | None]:
    """The Dask executor for --scheduler ADDRESS, or None without one."""
    if not address:
        yield None
        return
    try:
        from distributed import Client
    except ImportError:
        raise JobError("dask is not installed: pip install 'asn[dask]'", 2) from None
    # A Client that failed to start is freed by the garbage collector, and its
    # finaliser stops its event loop under a lock; run inside the next Client's
    # start (two jobs in one process), it deadlocks. Collect it first.
    gc.collect()
    try:
        client = Client(address, timeout=CONNECT_TIMEOUT)
    except ValueError as error:
        raise JobError(f"bad scheduler address {address!r}: {error}", 2) from None
    except OSError as error:  # TimeoutError among them
        raise JobError(f"cannot reach the scheduler at {address}: {error}") from None
    try:
        yield client.get_executor()
    except OSError as error:  # the cluster went away
        raise JobError(f"lost the scheduler at {address}: {error}") from None
    finally:
        client.close()


def make_folder(folder: str | os.PathLike, named: str) -> Path:
    """`folder`, made with its parents if it is missing; a JobError if it cannot be.

    `named` is how the message names it: `make_folder(out, f"--out {out}")`
    fails with "--out p is a file, not a folder" (status 2) or "cannot make
    the folder p/q: Not a directory" (status 2), as any bad argument.
    """
    path = Path(folder)
    if path.exists() and not path.is_dir():
        raise JobError(f"{named} is a file, not a folder", 2)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise JobError(f"cannot make the folder {folder}: {reason(error)}", 2) from None
    return path


def say_written(path: str | os.PathLike) -> None:
    """Tell that `path` was written, as every command tells it: `wrote PATH` on stdout."""
    sys.stdout.write(f"wrote {path}\n")


def check_json_target(path: str | None) -> None:
    """Fail before the run, not after it, if --json PATH cannot be written."""
    if path and path != "-":
        check_output(path)


def check_output(path: str | os.PathLike) -> Path:
    """Before the work: `path` can be written, its folder made if missing.

    A JobError (status 2) names `path` for a folder that cannot be made or
    written, and for a target a write would refuse (a folder, a FIFO or a
    device, a read-only file: :func:`asn.files.writable_target`).
    """
    target = Path(path)
    folder = make_folder(target.parent, f"cannot write {path}: {target.parent}")
    try:
        writable_target(target)
    except FileWriteError as error:
        raise JobError(str(error), 2) from None
    if not os.access(folder, os.W_OK | os.X_OK):
        raise JobError(f"cannot write {path}: the folder {folder} is not writable", 2)
    return target


def _report(args: argparse.Namespace, document: dict, table: str) -> None:
    if args.json == "-":
        sys.stdout.write(json.dumps(document, indent=1) + "\n")
        return
    sys.stdout.write(table)
    if args.json:
        try:
            atomic_write_text(args.json, json.dumps(document, indent=1) + "\n")
        except OSError as error:
            raise JobError(f"cannot write {args.json}: {reason(error)}") from None
        say_written(args.json)


def reason(error: OSError) -> str:
    """An OS error in words: its strerror, never the errno or a file name."""
    return error.strerror or type(error).__name__
