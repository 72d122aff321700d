"""`asn experiment goal`: the moving goal (:mod:`asn.experiments.goal`)."""

from __future__ import annotations

import argparse

from asn.commands.arguments import int_from, positive_int
from asn.commands.experiments.common import add_arguments as add_common
from asn.commands.experiments.common import run_experiment
from asn.experiments import goal

DEFAULT_COUNT = goal.COUNT


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """`asn experiment goal`'s options: the common ones, the training, the tests."""
    add_common(parser, DEFAULT_COUNT, goal.run)
    parser.add_argument(
        "--train-steps",
        type=positive_int,
        default=goal.TRAIN_STEPS,
        metavar="N",
        help=f"learning steps (default: {goal.TRAIN_STEPS:,})",
    )
    parser.add_argument(
        "--every",
        type=positive_int,
        default=goal.EVERY,
        metavar="K",
        help=f"move the goal every K learning steps (default: {goal.EVERY})",
    )
    parser.add_argument(
        "--tests",
        type=int_from(1, 100),
        default=goal.TESTS,
        metavar="T",
        help=f"unseen goals per state, 1..100 (default: {goal.TESTS})",
    )
    parser.add_argument(
        "--test-steps",
        type=int_from(8, 10000),
        default=goal.TEST_STEPS,
        metavar="N",
        help=f"steps of each test approach, 8..10000 (default: {goal.TEST_STEPS})",
    )
    parser.add_argument(
        "--goal-range",
        type=int_from(1, 100),
        default=goal.GOAL_RANGE,
        metavar="G",
        help="goals drawn in -G..G on each joint, 1..100 (default: "
        f"{goal.GOAL_RANGE}, where P stays in a cell from every test start)",
    )


def run(args: argparse.Namespace) -> int:
    """Run the experiment; the exit status."""
    return run_experiment(
        goal.EXPERIMENT,
        args,
        train_steps=args.train_steps,
        every=args.every,
        tests=args.tests,
        test_steps=args.test_steps,
        goal_range=args.goal_range,
    )
