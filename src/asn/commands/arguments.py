"""The argparse types and options that `asn census`, `asn sweep` and `asn plot` share,
and the general core's options as arguments (from :data:`asn.core.config.OPTIONS`).

Every argument is checked by its argparse type, so that a bad one is a usage
error (one line, status 2) before anything runs. The checks say what was
wrong in words: an empty item in a list, a checkpoint out of order, a value
outside a cell.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from asn.cells import N_STATES
from asn.census import CELL_RANGE, TAIL, parse_ints, parse_states
from asn.census.states import cycle_states
from asn.core.config import OPTIONS, OPTIONS_BY_NAME, Config, Option

Check = Callable[[str], int]


def _integer(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None


def int_from(low: int, high: int | None = None, what: str | None = None) -> Check:
    """An argparse type: an integer in low..high (no upper bound if None)."""
    what = what or (f"{low}..{high}" if high is not None else f"at least {low}")

    def check(text: str) -> int:
        value = _integer(text)
        if value < low or (high is not None and value > high):
            raise argparse.ArgumentTypeError(f"must be {what}, got {text!r}")
        return value

    return check


def list_of(item: Check, increasing: bool = False) -> Callable[[str], list[int]]:
    """An argparse type: comma-separated values, each checked by `item`;
    with `increasing`, each larger than the one before (never reordered)."""

    def check(text: str) -> list[int]:
        try:
            values = parse_ints(text)
        except ValueError as error:
            raise argparse.ArgumentTypeError(str(error)) from None
        values = [item(str(v)) for v in values]
        for before, after in zip(values, values[1:], strict=False):
            if increasing and after <= before:
                raise argparse.ArgumentTypeError(
                    f"must increase, got {before} then {after} in {text!r}"
                )
        return values

    return check


def state_spec(text: str) -> np.ndarray:
    """An argparse type: RND states as "0-1023,45974"."""
    try:
        return parse_states(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


positive_int = int_from(1, what="a positive integer")
rnd_state = int_from(0, N_STATES - 1, what="an RND state, 0..65535")
cell = int_from(*CELL_RANGE, what="a cell, -32768..32767")
cells = list_of(cell)
state_count = int_from(1, N_STATES)
checkpoints = list_of(positive_int, increasing=True)
frozen_steps = int_from(TAIL)


def add_session_arguments(
    parser: argparse.ArgumentParser, *, states: bool = True, workers: bool = True
) -> None:
    """The options that `asn census`, `asn sweep` and `asn plot` share.

    --learn-steps always; --rnds or --count with `states`; --workers with
    `workers`. One place, so that the commands check them alike.
    """
    if states:
        which = parser.add_mutually_exclusive_group()
        which.add_argument(
            "--rnds",
            type=state_spec,
            metavar="SPEC",
            help="RND states to run, e.g. 0-1023,45974 (default: all 65,536)",
        )
        which.add_argument(
            "--count",
            type=state_count,
            metavar="N",
            help="N states spread evenly over 0..65535, 45974 among them",
        )
    parser.add_argument(
        "--learn-steps",
        type=checkpoints,
        metavar="N[,N...]",
        default="1000,2000",
        help="learning checkpoints, increasing; learning runs to the last (default: 1000,2000)",
    )
    if workers:
        parser.add_argument(
            "--workers",
            type=positive_int,
            metavar="N",
            help="local processes (default: every core)",
        )


def states_from(args: argparse.Namespace) -> np.ndarray:
    """The states --rnds or --count name (all 65,536 if neither); a count
    is taken evenly along RND's cycle (:func:`asn.census.states.cycle_states`)."""
    if args.rnds is not None:
        return args.rnds
    if args.count is not None:
        return cycle_states(args.count)
    return np.arange(N_STATES, dtype=np.int64)


# -- the general core's options, from the one table ----------------------------------


def option_value(option: Option) -> Check:
    """An argparse type: an integer the option allows, refused with the configuration's message.

    >>> option_value(OPTIONS_BY_NAME["joints"])("2")
    2
    """

    def check(text: str) -> int:
        value = _integer(text)
        try:
            option.check(value)
        except ValueError as error:
            raise argparse.ArgumentTypeError(str(error)) from None
        return value

    return check


def add_option_arguments(
    parser: argparse.ArgumentParser, names: Sequence[str] | None = None
) -> None:
    """--joints N, --encoder NAME, --goal-inputs, ...: the options `names` (all if None).

    Each is the option's field with `-` for `_`; left out, it is absent
    from :func:`options_from` (the 1982 default, or the command's own).
    """
    group = parser.add_argument_group("the general core's options (asn.core.config)")
    for option in OPTIONS if names is None else [OPTIONS_BY_NAME[n] for n in names]:
        flag = "--" + option.name.replace("_", "-")
        if option.choices:
            group.add_argument(flag, choices=option.choices, help=option.help)
        elif option.kind == "flag":
            group.add_argument(flag, action="store_const", const=True, help=option.help)
        elif option.bounds is not None:
            least, greatest = option.bounds
            group.add_argument(
                flag,
                type=option_value(option),
                metavar="N",
                help=f"{least}..{greatest}: {option.help}",
            )


def options_from(args: argparse.Namespace) -> dict[str, Any]:
    """The options given on the command line, by field name (Config.from_options takes them)."""
    given = {option.name: getattr(args, option.name, None) for option in OPTIONS}
    return {name: value for name, value in given.items() if value is not None}


def config_from(parser: argparse.ArgumentParser, args: argparse.Namespace) -> Config:
    """The configuration the options name; one that cannot be is a usage error (status 2)."""
    try:
        return Config.from_options(**options_from(args))
    except ValueError as error:
        parser.error(str(error))
