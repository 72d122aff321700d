"""`asn report --out DIR [--quick] [--scheduler ADDR] [--in-order]`: every experiment, one page.

Over :mod:`asn.experiments.report`: each experiment of "Beyond 1982" (the
records of :data:`asn.experiments.registry.EXPERIMENTS`) runs through its
library function (at its record's default sizes, or with --quick at its
small ones, said in the page), and DIR gets report.md, each experiment's
JSON and its PNG figures (matplotlib permitting), every file written
atomically and its path printed. The
tables and figures are the ones `asn experiment NAME` prints and writes;
this module only binds the sizes. The sections run side by side, their
tasks on one executor (a process pool of every core, or the cluster's),
or with --in-order one after another, each on its own pool; the page is the
same either way but for its times. A progress bar (experiments done) on a
terminal, nothing elsewhere.
"""

from __future__ import annotations

import argparse
import contextlib
import inspect
import json
import shlex
import sys
import time
from collections.abc import Iterator, Sequence
from concurrent.futures import Executor, ProcessPoolExecutor
from pathlib import Path

from asn.commands.experiments.common import figures_of
from asn.commands.jobs import JobError, executor_for, reason
from asn.commands.parser import Parser
from asn.experiments import Experiment
from asn.experiments.registry import EXPERIMENTS
from asn.experiments.report import Outcome, Section, page, run_sections
from asn.files import atomic_write_text
from asn.progress import Progress


def parser() -> argparse.ArgumentParser:
    """The options of `asn report`."""
    p = Parser(prog="asn report", description="every experiment of Beyond 1982, one page")
    p.add_argument("--out", required=True, metavar="DIR", help="the folder (made if missing)")
    p.add_argument(
        "--quick", action="store_true", help="small counts: minutes, not hours (said in the page)"
    )
    p.add_argument(
        "--scheduler", metavar="ADDRESS", help="run on a Dask distributed cluster (needs asn[dask])"
    )
    p.add_argument(
        "--in-order",
        action="store_true",
        help="one experiment after another, not side by side (the same page, slower)",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar, even on a terminal")
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Run the report; the exit status."""
    args = parser().parse_args(argv)
    try:
        folder = _folder(args.out)
        with executor_for(args.scheduler) as executor, _shared(executor, args) as shared:
            start = time.monotonic()
            outcomes = _run(args, shared)
            wall = None if args.in_order else time.monotonic() - start
        _write(folder, outcomes, args, wall)
    except JobError as error:
        sys.stderr.write(f"asn report: {error}\n")
        return error.status
    return 0


def _folder(text: str) -> Path:
    from asn.commands.jobs import make_folder

    return make_folder(text, f"--out {text}")


@contextlib.contextmanager
def _shared(executor: Executor | None, args: argparse.Namespace) -> Iterator[Executor | None]:
    """The executor the sections' tasks share: the cluster's, or side by side
    without one a process pool of every core (in order: none, each
    experiment makes its own)."""
    if executor is not None or args.in_order:
        yield executor
        return
    from asn.census.runners import _terminate, worker_count

    pool = ProcessPoolExecutor(max_workers=worker_count(None))
    try:
        pool.submit(int).result()  # the workers start now, before the sections' threads
        yield pool
    except KeyboardInterrupt:  # Ctrl-C: the tasks running are dropped, not waited for
        _terminate(pool)
        raise
    finally:
        pool.shutdown(cancel_futures=True)


def _run(args: argparse.Namespace, executor) -> list[Outcome]:
    sections = build_sections(args.quick, executor)
    bar = Progress("report, experiments")
    if args.no_progress:
        bar.enabled = False
    with bar:
        outcomes = run_sections(sections, progress=bar, side_by_side=not args.in_order)
    for outcome in outcomes:
        if outcome.failed:
            sys.stderr.write(f"asn report: {outcome.section.name}: {outcome.failed}\n")
    return outcomes


def _write(
    folder: Path, outcomes: list[Outcome], args: argparse.Namespace, wall: float | None = None
) -> None:
    note = _figures(folder, outcomes)
    for outcome in outcomes:
        if outcome.document is not None:
            _save(folder / f"{outcome.section.name}.json", json.dumps(outcome.document, indent=1))
    text = page(
        outcomes,
        command_line=_command_line(args),
        version=_version(),
        quick=args.quick,
        note=note,
        wall=wall,
    )
    _save(folder / "report.md", text)


def _command_line(args: argparse.Namespace) -> str:
    words = ["asn", "report", "--out", args.out]
    words += ["--quick"] if args.quick else []
    words += ["--scheduler", args.scheduler] if args.scheduler else []
    return shlex.join(words)


def _version() -> str:
    from asn import __version__

    return __version__


def _save(path: Path, text: str) -> None:
    try:
        atomic_write_text(path, text if text.endswith("\n") else text + "\n")
    except OSError as error:
        raise JobError(f"cannot write {path}: {reason(error)}") from None
    sys.stdout.write(f"wrote {path}\n")


def _figures(folder: Path, outcomes: list[Outcome]) -> str:
    """Each run section's PNGs into `folder`; a note for the page when
    matplotlib is not installed."""
    from asn.plots import MissingExtra, check_matplotlib, save_png

    try:
        check_matplotlib()
    except MissingExtra as error:
        return f"no figures: {error}"
    for outcome in outcomes:
        figures = figures_of(RECORDS[outcome.section.name])
        if outcome.document is None or figures is None:
            continue
        for name, fig in figures(outcome.document).items():
            try:
                path = save_png(fig, folder / name)
            except OSError as error:
                raise JobError(f"cannot write {folder / name}: {reason(error)}") from None
            sys.stdout.write(f"wrote {path}\n")
            outcome.figures.append(name)
    return ""


# -- the sections: each experiment's record, its sizes bound ---------------------------


def build_sections(quick: bool, executor=None) -> list[Section]:
    """Every experiment of the registry as a section, at the quick sizes or the defaults."""
    return [section(record, quick, executor) for record in EXPERIMENTS]


def section(record: Experiment, quick: bool, executor=None) -> Section:
    """One experiment's section: its run with the sizes bound (and the
    cluster, where its run takes one), its table, its command line."""
    sizes = record.sizes(quick)
    job = _job(executor) if _takes_executor(record.run) else {}
    return Section(
        record.name,
        record.title,
        lambda: record.run(**sizes, **job),
        record.table,
        _command(record.name, sizes),
        skip=record.available(),
    )


def _takes_executor(run) -> bool:
    """Whether `run` takes executor= (by name, or among its **keywords)."""
    parameters = inspect.signature(run).parameters.values()
    return any(p.name == "executor" or p.kind is p.VAR_KEYWORD for p in parameters)


def _job(executor) -> dict:
    return {"executor": executor, "workers": None} if executor is not None else {}


def _command(name: str, sizes: dict) -> str:
    words = ["asn", "experiment", name]
    for key, value in sizes.items():
        words += [f"--{key.replace('_', '-')}", str(value)]
    return shlex.join(words)


RECORDS = {record.name: record for record in EXPERIMENTS}
"""Each experiment's record by its name (a section's)."""
