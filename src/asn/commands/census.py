"""`asn census [...]`: Appendix A's session from every RND state, as a table or JSON.

Over :func:`asn.census.census`, :func:`asn.census.summarize` and
:func:`asn.census.format_census`, with the states' effective number
(:func:`effective_states`).
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence

import numpy as np

from asn.census import APPENDIX_A, census, format_census, summarize
from asn.commands.arguments import cell, states_from
from asn.commands.jobs import add_job_arguments, run_job
from asn.commands.parser import Parser
from asn.experiments.measures import dependence


def parser() -> argparse.ArgumentParser:
    """`asn census`'s arguments."""
    p = Parser(
        prog="asn census",
        description="The outcomes of Appendix A's session from every RND state. "
        "The session: 10 10 10 MOVE-TO, INIT, 2,000 learning steps, then five "
        "frozen runs of 100 steps; the table gives the distribution of its outcomes.",
    )
    add_job_arguments(p)
    p.add_argument("--c", type=cell, default=100, help="C while learning (default 100)")
    p.add_argument("--std", type=cell, default=200, help="STD while learning (default 200)")
    p.add_argument(
        "--runs",
        action="store_true",
        help="with --json, include every run's figures (needs --json)",
    )
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """`asn census [...]`: the census, as a table or JSON; the exit status."""
    p = parser()
    args = p.parse_args(argv)
    if args.runs and not args.json:
        p.error("--runs needs --json: every run's figures go only into the JSON")
    states = states_from(args)
    session = APPENDIX_A.replace(
        learn_steps=args.learn_steps, c=args.c, std=args.std, frozen_steps=args.frozen_steps
    )

    def job(executor, progress):
        result = census(
            states,
            session=session,
            executor=executor,
            workers=args.workers,
            chunk=args.chunk,
            progress=progress,
        )
        summary = summarize(result, session)
        summary["n_effective"] = effective_states(result)
        if args.runs:
            summary["per_run"] = per_run(result)
        return summary, format_census(summary, wide=args.wide)

    return run_job("census", args, job)


def per_run(result: dict) -> dict:
    """Every run's figures, for --runs: its state, payoffs and frozen runs."""
    return {
        "rnd": result["rnd"].tolist(),
        "payoff": result["payoff"].tolist(),
        "frozen_end": result["frozen_end"].tolist(),
        "frozen_period": result["frozen_period"].tolist(),
    }


def effective_states(result: dict) -> dict:
    """How many of the census's states are effectively independent: the
    n_effective of the distance after the last learning checkpoint along
    RND's cycle (:func:`asn.experiments.measures.dependence`)."""
    found = dependence(np.sqrt(result["payoff"][-1]), result["rnd"])
    return {
        "learn_steps": int(result["learn_steps"][-1]),
        "n": found.n,
        "n_effective": round(found.n_effective, 1),
        "lags": found.lags,
    }
