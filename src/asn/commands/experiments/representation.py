"""`asn experiment representation`: see :mod:`asn.experiments.representation`."""

from __future__ import annotations

import argparse

from asn.commands.experiments.common import add_arguments as add_common
from asn.commands.experiments.common import curves_figure, frozen_figure, run_experiment
from asn.experiments import representation

DEFAULT_COUNT = 1024  # a sample: all 65,536 take well over a minute on two cores


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """`asn experiment representation`'s options: those every experiment takes."""
    add_common(parser, DEFAULT_COUNT, representation.run)


TITLE = "ramps, boxes and tiles"


def styles(document: dict) -> list[tuple[str, str]]:
    """One hue of "tab20" per encoder and size: its dark shade and a solid
    line for C as given, its light shade and a dashed line for C scaled;
    float64 rows dotted."""
    from matplotlib import colormaps
    from matplotlib.colors import to_hex

    palette = colormaps["tab20"]
    encoders = list(dict.fromkeys(row["encoder"] for row in document["rows"]))
    out = []
    for row in document["rows"]:
        scaled = row.get("scale") == "scaled"
        colour = to_hex(palette((2 * encoders.index(row["encoder"]) + scaled) % 20))
        style = ":" if row.get("arithmetic") == "float" else ("--" if scaled else "-")
        out.append((colour, style))
    return out


def figures(document: dict) -> dict:
    """The PNGs --plot writes: representation-curves.png and representation-frozen.png."""
    return {
        "representation-curves.png": curves_figure(document, TITLE, styles(document)),
        "representation-frozen.png": frozen_figure(document, "encoder", TITLE),
    }


def run(args: argparse.Namespace) -> int:
    """Run the experiment; the exit status."""
    return run_experiment(
        "representation", args, representation.run, representation.format_table, figures
    )
