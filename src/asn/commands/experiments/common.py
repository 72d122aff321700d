"""What every `asn experiment NAME` shares: its options, running, reporting.

The shared options, in one place: `--count N` or `--rnds SPEC` (census's:
N states spread over 0..65535, or the states named; each experiment states
its default count), `--arithmetic fixed|float|both`, `--noise
lcg|independent` (the float runs' noise: the listing's RND, or a stream per
run, :mod:`asn.cells.noise`; offered where the library's run takes `noise`),
`--wide` (the long table; the default fits 80 columns), `--json [PATH]`
(atomically, through :mod:`asn.files`), `--plot DIR` (PNG figures, DIR made
if missing, each path printed; needs matplotlib), `--workers W`, `--chunk
N`, `--scheduler ADDR` (a Dask cluster) and `--no-progress`. Running, the Dask client, progress
and the JSON are :mod:`asn.commands.jobs`'; a bad option, or a figure that
cannot be written, is one line on stderr.
"""

from __future__ import annotations

import argparse
import inspect
import os
import sys
from collections.abc import Callable
from pathlib import Path

from asn.commands.arguments import positive_int, state_count, state_spec
from asn.commands.jobs import JobError, add_run_arguments, make_folder, run_job
from asn.experiments import Experiment
from asn.experiments.common import ARITHMETIC_CHOICES, DEFAULT_CHUNK, NOISES, states
from asn.files import FileWriteError

Figures = Callable[[dict], dict]
"""figures(document) -> {file name: matplotlib Figure}."""


def add_arguments(
    parser: argparse.ArgumentParser, default_count: int | None, experiment: Callable | None = None
) -> None:
    """The options every experiment takes; `default_count` None is all 65,536;
    `experiment` (the library's run) gives --arithmetic's default in its help."""
    add_state_arguments(parser, default_count)
    add_arithmetic_argument(parser, experiment)
    add_noise_argument(parser, experiment)
    parser.add_argument(
        "--workers", type=positive_int, metavar="W", help="local processes (default: every core)"
    )
    add_run_arguments(parser, DEFAULT_CHUNK)
    add_output_arguments(parser)


def add_state_arguments(parser: argparse.ArgumentParser, default_count: int | None) -> None:
    """--count N or --rnds SPEC, as `asn census` takes them."""
    told = "all 65,536" if default_count is None else f"{default_count:,}"
    which = parser.add_mutually_exclusive_group()
    which.add_argument(
        "--count",
        type=state_count,
        default=default_count,
        metavar="N",
        help=f"N RND states spread over 0..65535, 45974 among them (default: {told})",
    )
    which.add_argument(
        "--rnds", type=state_spec, metavar="SPEC", help="RND states to run, e.g. 0-1023,45974"
    )


def add_arithmetic_argument(
    parser: argparse.ArgumentParser, experiment: Callable | None = None
) -> None:
    """--arithmetic fixed|float|both (the experiment's default when not given)."""
    parser.add_argument(
        "--arithmetic",
        choices=ARITHMETIC_CHOICES,
        help=f"16-bit cells, float64 or both, side by side ({arithmetic_default(experiment)})",
    )


def add_noise_argument(parser: argparse.ArgumentParser, experiment: Callable | None) -> None:
    """--noise lcg|independent, where the library's `experiment` takes `noise`."""
    if experiment is None or not takes(experiment, "noise"):
        return
    parser.add_argument(
        "--noise",
        choices=NOISES,
        help="float's noise: the listing's RND, or a stream per run (default: lcg)",
    )


def arithmetic_default(experiment: Callable | None) -> str:
    """--arithmetic's default as its help says it: the `arithmetic` parameter's
    default of the library's `experiment`, or that it runs in fixed point only."""
    if experiment is None:
        return "default: the experiment's own, docs/EXPERIMENTS.md"
    parameter = inspect.signature(experiment).parameters.get("arithmetic")
    if parameter is None:
        return "this experiment runs in fixed point only"
    return f"default: {parameter.default}"


def add_output_arguments(parser: argparse.ArgumentParser) -> None:
    """--wide and --plot DIR."""
    parser.add_argument(
        "--wide", action="store_true", help="the long table (the default fits 80 columns)"
    )
    parser.add_argument(
        "--plot", metavar="DIR", help="write PNG figures into DIR (made if missing)"
    )


def states_of(args: argparse.Namespace):
    """What the library's run(count) takes: the --rnds states, or the --count."""
    rnds = getattr(args, "rnds", None)
    return rnds if rnds is not None else args.count


def takes(function: Callable, name: str) -> bool:
    """Whether `function` has a parameter called `name`."""
    return name in inspect.signature(function).parameters


def shared_options(args: argparse.Namespace, experiment: Callable) -> dict:
    """The shared options the library function takes: arithmetic and noise, if asked.

    An experiment whose library runs fixed point only refuses a float run.
    """
    return {**_arithmetic_option(args, experiment), **_noise_option(args, experiment)}


def _arithmetic_option(args: argparse.Namespace, experiment: Callable) -> dict:
    arithmetic = getattr(args, "arithmetic", None)
    if arithmetic is None:
        return {}
    if takes(experiment, "arithmetic"):
        return {"arithmetic": arithmetic}
    if arithmetic != "fixed":
        raise JobError(f"--arithmetic {arithmetic}: this experiment runs in fixed point only", 2)
    return {}


def _noise_option(args: argparse.Namespace, experiment: Callable) -> dict:
    """{"noise": ...} when --noise is given (it is offered only where the library takes it)."""
    noise = getattr(args, "noise", None)
    return {} if noise is None else {"noise": noise}


def table_of(table: Callable[..., str], document: dict, args: argparse.Namespace) -> str:
    """The printed table, the long form with --wide where the table has one."""
    if getattr(args, "wide", False) and takes(table, "wide"):
        return table(document, wide=True)
    return table(document)


def in_states(progress: Callable[[int, int], None], count: int):
    """A progress function told machine-steps that tells `progress` states:
    the share of the work done, as states of the `count` each condition runs."""

    def tell(done: int, total: int) -> None:
        progress(done * count // max(1, total), count)

    return tell


def run_experiment(record: Experiment, args: argparse.Namespace, **options) -> int:
    """Run the record's run(states, executor=, workers=, chunk=, progress=,
    **options) (and arithmetic= where asked); print its table and each file
    written, write the JSON and the figures; the exit status."""
    experiment, table, figures = record.run, record.table, figures_of(record)
    label = f"experiment {record.name}"

    def job(executor, progress):
        _check_plot(args.plot)
        chosen = states_of(args)
        extra = shared_options(args, experiment)
        try:
            document = experiment(
                chosen,
                executor=executor,
                workers=args.workers,
                chunk=args.chunk,
                progress=in_states(progress, len(states(chosen))),
                **extra,
                **options,
            )
        except ValueError as error:
            raise JobError(str(error)) from None
        written = []
        if args.plot and figures is not None:
            written = _write_figures(args.plot, figures(document))
        return document, table_of(table, document, args) + _told(written, args)

    return run_job(label, args, job, unit="states")


def _told(paths: list[Path], args: argparse.Namespace) -> str:
    """A line "wrote PATH" for each file, after the table (on stderr when the
    JSON goes to stdout)."""
    lines = "".join(f"wrote {path}\n" for path in paths)
    if getattr(args, "json", None) == "-":
        sys.stderr.write(lines)
        return ""
    return lines


def _check_plot(folder: str | None) -> None:
    """Before the run: the folder exists (made if missing) and is writable,
    and matplotlib is installed."""
    if not folder:
        return
    make_folder(folder, f"--plot {folder}")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise JobError(f"cannot write figures into {folder}: not writable", 2)
    from asn.plots import MissingExtra, check_matplotlib

    try:
        check_matplotlib()
    except MissingExtra as error:
        raise JobError(str(error), 2) from None


def _write_figures(folder: str, figures: dict) -> list[Path]:
    from asn.plots import save_png

    written = []
    for file_name, fig in figures.items():
        path = Path(folder) / file_name
        try:
            save_png(fig, path)
        except FileWriteError as error:
            raise JobError(str(error)) from None
        written.append(path)
    return written


def figures_of(record: Experiment) -> Figures | None:
    """The experiment's figures: its :mod:`asn.plots` function (None if it has none)."""
    if not record.figures:
        return None

    def figures(document: dict) -> dict:
        from asn import plots

        return getattr(plots, record.figures)(document)

    return figures
