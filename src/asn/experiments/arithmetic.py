"""16-bit fixed point against float64, over the same RND states.

Not a word of the listing, which computes in 16-bit cells with decimal
exponents (block 300: WEXP XEXP SEXP YEXP -2, CEXP -4; block 302's `*E`
truncates and wraps). ``arithmetic="float"`` (:mod:`asn.core.config`, "The
float variant") runs the same algorithm in float64, its noise a normal
variate of GAUSS's mean and deviation, or GAUSS's own draws where the
batch engine takes them from the same RND. Both run Appendix A's session
from the same states; the table gives the distance after 1,000 and 2,000
steps and the frozen runs' outcomes, and, state by state, how often float
ends closer to the goal than fixed point does.
"""

from __future__ import annotations

from asn.census import APPENDIX_A
from asn.core.config import ARITHMETICS, Config
from asn.experiments import Experiment
from asn.experiments.common import (
    arithmetic_difference,
    curve_summary,
    effect_text,
    figure_table,
    in_arithmetics,
    p_text,
    session_summary,
    sessions,
    states,
    summary,
    wrapped,
)
from asn.experiments.measures import paired_difference, paired_sign_test, share_evidence

__all__ = ["run", "format_table", "CURVE_EVERY", "SESSION"]

CURVE_EVERY = 50
SESSION = APPENDIX_A
"""Appendix A's session: learning checkpoints 1,000 and 2,000, five frozen runs."""


def run(count=None, *, arithmetic: str = "both", noise: str = "lcg", **job) -> dict:
    """The experiment over `count` states (all 65,536 if None; or a list of
    states); it compares both arithmetics, so `arithmetic` is "both".
    `noise` is the float runs' (:mod:`asn.cells.noise`); fixed point draws
    the listing's RND."""
    if arithmetic != "both":
        raise ValueError("the arithmetic experiment compares both arithmetics (--arithmetic both)")
    rnds = states(count)
    configs = [config for _, config in in_arithmetics([Config()], "both", noise)]
    fixed, floating = sessions(configs, rnds, session=SESSION, curve_every=CURVE_EVERY, **job)
    rows = [
        {"arithmetic": a, **session_summary(r, SESSION)}
        for a, r in zip(ARITHMETICS, (fixed, floating), strict=True)
    ]
    return {
        "experiment": "arithmetic",
        "states": int(len(rnds)),
        "noise": noise,
        "session": SESSION.as_dict(),
        "rows": rows,
        "paired": paired(fixed, floating),
        "curves": curve_summary(ARITHMETICS, (fixed, floating), CURVE_EVERY),
    }


def paired(fixed: dict, floating: dict) -> dict:
    """State by state: float's distance after learning minus fixed's, and
    the shares of states where float ends closer (with its Clopper-Pearson
    interval at the n_effective states), farther or level."""
    d = floating["distance"][-1] - fixed["distance"][-1]
    learned_p = paired_sign_test(floating["distance"][-1], fixed["distance"][-1])
    frozen = (floating["frozen_distance"] - fixed["frozen_distance"]).mean(axis=0)
    closer = share_evidence(d < 0, fixed.get("rnd"))
    return {
        "learned_difference": summary(d),
        "float_closer": float((d < 0).mean()),
        "float_closer_interval": closer["interval"],
        "float_closer_n_effective": closer["n_effective"],
        "float_farther": float((d > 0).mean()),
        "level": float((d == 0).mean()),
        "frozen_difference": summary(frozen),
        "learned_sign_test_p": learned_p,
        "learned": paired_difference(
            floating["distance"][-1], fixed["distance"][-1], fixed.get("rnd")
        ),
        "frozen": arithmetic_difference(fixed, floating),
    }


def format_table(document: dict, wide: bool = False) -> str:
    """The printed table: one line per arithmetic (80 columns unless
    `wide`), then the paired figures."""
    title = (
        f"fixed point against float64 on Appendix A's task, "
        f"{document['states']:,} RND states (medians)"
    )
    table = figure_table(document, title, "arithmetic", "arithmetic", 12, wide)
    p = document["paired"]
    steps = document["session"]["learn_steps"]
    effect = p.get("learned")
    lead = "" if effect is None else f"float - fixed, mean d@{steps[-1]}: {effect_text(effect)}; "
    if document.get("noise") == "independent":
        lead = "float's noise: a stream per run, fixed's the listing's RND; " + lead
    told = lead + (
        f"state by state after {steps[-1]:,} steps: float closer "
        f"{p['float_closer']:.0%}{_share_interval(p)}, farther {p['float_farther']:.0%}, level "
        f"{p['level']:.0%}; median difference "
        f"{p['learned_difference']['median']:+.2f}"
    )
    if "learned_sign_test_p" in p:
        told += f" (paired sign test {p_text(p['learned_sign_test_p'])})"
    frozen = p.get("frozen")
    if frozen is not None and "difference" in frozen:
        told += f"; fixed - float, mean frozen d: {effect_text(frozen)}"
    return table + wrapped(told)


def _share_interval(paired: dict) -> str:
    """The share closer's exact interval, where the document has it."""
    found = paired.get("float_closer_interval")
    return "" if found is None else " [{:.0%}, {:.0%}]".format(*found)


COUNT = 16384  # a sample: all 65,536 take well over a minute on two cores

EXPERIMENT = Experiment(
    "arithmetic",
    "16-bit cells against float64",
    "16-bit fixed point against float64",
    run,
    format_table,
    "arithmetic_figures",
    defaults={"count": COUNT},
    quick={"count": 64},
)
