"""`asn experiment layers`: the obstacle task, one layer and two (:mod:`asn.experiments.layers`).

Besides the options every experiment takes: `--episodes`, `--episode-steps`,
`--arithmetic fixed|float|both` (default both), `--wide` and
`--no-control` (leave out the Q-learning control, which runs in Python).
"""

from __future__ import annotations

import argparse

from asn.commands.arguments import int_from
from asn.commands.experiments.common import add_arguments as add_common
from asn.commands.experiments.common import frozen_figure, run_experiment
from asn.commands.experiments.critic import DEFAULT_ARITHMETIC
from asn.experiments import layers

DEFAULT_COUNT = 256  # a sample: both arithmetics of 10 networks and the control


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """`asn experiment layers`' options: the common ones and the episodes."""
    add_common(parser, DEFAULT_COUNT, layers.run)
    parser.add_argument(
        "--episodes",
        type=int_from(1, 1000),
        default=layers.EPISODES,
        metavar="E",
        help=f"learning episodes, 1..1000, each from the next start (default: {layers.EPISODES})",
    )
    parser.add_argument(
        "--episode-steps",
        type=int_from(1, 100000),
        default=layers.EPISODE_STEPS,
        metavar="T",
        help=f"learning steps per episode, 1..100000 (default: {layers.EPISODE_STEPS})",
    )
    parser.add_argument(
        "--no-control",
        dest="control",
        action="store_false",
        help=(
            f"leave out the Q-learning control ({layers.CONTROL_EPISODES:,} episodes "
            f"on the first {layers.CONTROL_RUNS} states, in Python: minutes)"
        ),
    )


def reached_figure(document: dict):
    """The share of states that get round in each episode, one line per row
    (not the control's, of many more episodes), each its own colour, episodes
    as integer ticks, the legend outside the axes."""
    from matplotlib import colormaps
    from matplotlib.figure import Figure
    from matplotlib.ticker import MaxNLocator

    rows = document["rows"]
    fig = Figure(figsize=(8, 4.5), layout="constrained")
    ax = fig.add_subplot()
    palette = colormaps["tab20" if len(rows) <= 20 else "turbo"]
    for k, row in enumerate(rows):
        shares = row["reached_by_episode"]
        colour = palette(k if len(rows) <= 20 else k / max(1, len(rows) - 1))
        ax.plot(
            range(1, len(shares) + 1),
            shares,
            marker="o",
            color=colour,
            linestyle="--" if row.get("arithmetic") == "float" else "-",
            label=_label(row),
        )
    ax.set_ylim(0, 1)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set(
        xlabel=f"episode ({document['episode_steps']} learning steps each)",
        ylabel=f"share within {document['radius']:g} of the goal",
        title=f"the obstacle task, {document['states']:,} RND states",
    )
    ax.legend(fontsize="x-small", loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return fig


def _label(row: dict) -> str:
    """A row's name, with its arithmetic where it has one."""
    kind = row.get("arithmetic")
    return f"{row['network']}, {kind}" if kind else row["network"]


def figures(document: dict) -> dict:
    """The PNGs --plot writes."""
    rows = [{**row, "network": _label(row)} for row in document["rows"]]
    return {
        "layers-reached.png": reached_figure(document),
        "layers-frozen.png": frozen_figure(
            {**document, "rows": rows}, "network", "the obstacle task"
        ),
    }


def run(args: argparse.Namespace) -> int:
    """Run the experiment; the exit status."""
    if args.arithmetic is None:
        args.arithmetic = DEFAULT_ARITHMETIC
    return run_experiment(
        "layers",
        args,
        layers.run,
        layers.format_table,
        figures,
        episodes=args.episodes,
        episode_steps=args.episode_steps,
        control=args.control,
    )
