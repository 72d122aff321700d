"""What every `asn experiment NAME` shares: its options, running, reporting.

The shared options, in one place: `--count N` or `--rnds SPEC` (census's:
N states spread over 0..65535, or the states named; each experiment states
its default count), `--arithmetic fixed|float|both`, `--wide` (the long
table; the default fits 80 columns), `--json [PATH]` (atomically, through
:mod:`asn.files`), `--plot DIR` (PNG figures, DIR made if missing, each path
printed; needs matplotlib), `--workers W`, `--chunk N`, `--scheduler ADDR`
(a Dask cluster) and `--no-progress`. Running, the Dask client, progress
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
from asn.experiments.common import ARITHMETIC_CHOICES, DEFAULT_CHUNK, states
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
    """The shared options the library function takes: arithmetic, if asked.

    An experiment whose library runs fixed point only refuses a float run.
    """
    arithmetic = getattr(args, "arithmetic", None)
    if arithmetic is None:
        return {}
    if takes(experiment, "arithmetic"):
        return {"arithmetic": arithmetic}
    if arithmetic != "fixed":
        raise JobError(f"--arithmetic {arithmetic}: this experiment runs in fixed point only", 2)
    return {}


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


def run_experiment(
    name: str,
    args: argparse.Namespace,
    experiment: Callable[..., dict],
    table: Callable[..., str],
    figures: Figures | None = None,
    **options,
) -> int:
    """Run experiment(states, executor=, workers=, chunk=, progress=, **options)
    (and arithmetic= where asked); print `table` and each file written, write
    the JSON and the figures; the exit status."""
    label = f"experiment {name}"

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


STYLES = ("-", "--", "-.", ":")


def line_styles(count: int) -> list[tuple[str, str]]:
    """(colour, line style) for `count` lines, every colour distinct: the
    ten default colours, or for more lines the twenty of "tab20", whose
    neighbours (a dark and a light shade of one hue) also differ in style.

    >>> line_styles(2)
    [('C0', '-'), ('C1', '-')]
    """
    if count <= 10:
        return [(f"C{k}", "-") for k in range(count)]
    from matplotlib import colormaps
    from matplotlib.colors import to_hex

    palette = colormaps["tab20"]
    return [(to_hex(palette(k % 20)), STYLES[(k % 2) + 2 * (k // 20 % 2)]) for k in range(count)]


def curves_figure(document: dict, title: str, styles: list[tuple[str, str]] | None = None):
    """The median distance against learning steps, one line per curve (each
    its own colour, or the (colour, line style) of `styles`), with its
    quartiles shaded; the legend outside the axes."""
    from matplotlib.figure import Figure
    from matplotlib.ticker import MaxNLocator

    fig = Figure(figsize=(8, 4.5), layout="constrained")
    ax = fig.add_subplot()
    curves = document["curves"]
    styles = styles or line_styles(len(curves))
    for (name, curve), (colour, style) in zip(curves.items(), styles, strict=True):
        steps = [curve["every"] * (i + 1) for i in range(len(curve["median"]))]
        ax.fill_between(steps, curve["q25"], curve["q75"], color=colour, alpha=0.12)
        ax.plot(steps, curve["median"], color=colour, linestyle=style, label=name)
    ax.set_yscale("symlog", linthresh=1)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set(
        xlabel="learning step",
        ylabel="distance to the goal (median, quartiles)",
        title=f"{title}, {document['states']:,} RND states",
    )
    ax.legend(fontsize="x-small", loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    return fig


def curves_and_frozen(name: str, key: str, title: str) -> Figures:
    """The two PNGs --plot writes for an experiment of learning curves and
    frozen rows: NAME-curves.png (curves_figure) and NAME-frozen.png
    (frozen_figure, each row named by its `key`), both titled `title`."""

    def figures(document: dict) -> dict:
        return {
            f"{name}-curves.png": curves_figure(document, title),
            f"{name}-frozen.png": frozen_figure(document, key, title),
        }

    return figures


def frozen_figure(document: dict, key: str, title: str):
    """Each row's frozen-run distance: median with quartiles as bars."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(8, 4.5), layout="constrained")
    ax = fig.add_subplot()
    rows = document["rows"]
    names = [str(row[key]) + (f" @ {tuple(row['goal'])}" if "goal" in row else "") for row in rows]
    d = [row["frozen_distance"] if "frozen_distance" in row else row["distance"] for row in rows]
    median = [x["median"] for x in d]
    low = [x["median"] - x["q25"] for x in d]
    high = [x["q75"] - x["median"] for x in d]
    ax.barh(range(len(rows)), median, xerr=[low, high], color="C0", alpha=0.7)
    ax.set_yticks(range(len(rows)), names, fontsize="small")
    ax.invert_yaxis()
    ax.set(
        xlabel="final distance, frozen (median; bars: quartiles)",
        title=f"{title}, {document['states']:,} RND states",
    )
    return fig
