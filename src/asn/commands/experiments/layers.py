"""`asn experiment layers`: the obstacle task, one layer and two (:mod:`asn.experiments.layers`).

Besides the options every experiment takes: `--episodes`, `--episode-steps`,
`--arithmetic fixed|float|both` (default both), `--wide`,
`--control-episodes` (the Q-learning control's own) and `--no-control`
(leave out the control and the rows beside it: the ASN at its budget and on
its box table, which run on its states).
"""

from __future__ import annotations

import argparse

from asn.commands.arguments import int_from
from asn.commands.experiments.common import add_arguments as add_common
from asn.commands.experiments.common import run_experiment
from asn.commands.experiments.critic import DEFAULT_ARITHMETIC
from asn.experiments import layers

DEFAULT_COUNT = layers.COUNT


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
        "--control-episodes",
        type=int_from(1, 100000),
        default=None,
        metavar="E",
        help=(
            f"the Q-learning control's episodes, 1..100000 (default: {layers.CONTROL_EPISODES:,})"
        ),
    )
    parser.add_argument(
        "--no-control",
        dest="control",
        action="store_false",
        help=(
            f"leave out the Q-learning control ({layers.CONTROL_EPISODES:,} episodes "
            f"on the first {layers.CONTROL_RUNS} states, in Python) and the rows beside it"
        ),
    )


def run(args: argparse.Namespace) -> int:
    """Run the experiment; the exit status."""
    if args.arithmetic is None:
        args.arithmetic = DEFAULT_ARITHMETIC
    return run_experiment(
        layers.EXPERIMENT,
        args,
        episodes=args.episodes,
        episode_steps=args.episode_steps,
        control=args.control,
        control_episodes=args.control_episodes,
    )
