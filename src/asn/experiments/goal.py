"""The moving goal (report section 2.1): goal inputs against the 1982 network.

Not a word of the listing, whose goal is fixed by !GOAL (block 314) and
never seen by the network. Section 2.1: "allow the desired point in space
to be moved, and providing the ASN with an additional vector of signals
indicating its location" (``goal_inputs=True``: the goal encoded by the
same encoder, appended to the inputs).

Method. From each RND state, `13 R !`, `10 10 10 MOVE-TO`, INIT, and
learning with C 100 and STD 200 for `train_steps` steps, in one of three
ways (the arm is never moved by hand while learning):

- "goal inputs": the network with goal inputs; every `every` steps the goal
  moves to a new random point, each joint drawn in -`goal_range` ..
  `goal_range` (:data:`GOAL_RANGE`, -40..40 by default, below; 1..100 may
  be asked, 100 being the workspace's edge) (!GOAL, then EVAL and TRACES,
  so that the first REINF after a move compares two payoffs of the new
  goal);
- "1982, moving goal": the 1982 network, blind to the goal, trained the
  same way (does the goal signal matter, or only the variety of goals?);
- "1982, one goal": the 1982 network trained on INIT's goal 0 0 0, as in
  Appendix A.

Then `0 C ! 0 STD !` and, for each of `tests` unseen goals (random points
from a stream of their own, not the training goals'), MOVE-TO one of the
results table's starts, the goal moved there, `test_steps` STEPS: the
final distance to that goal. Every random point comes from a generator
seeded by (:data:`SEED`, what, phase) and indexed by the machine's RND
state, so a machine's goals do not depend on which chunk or executor ran it.

Fair to the cells and to the task. Goals are drawn in -`goal_range` ..
`goal_range` (default :data:`GOAL_RANGE`, 40): from every test start the
distance to such a goal is at most 173, under the 181 past which P, a sum
of squares in one cell, wraps (181 x 181 = 32,761). The test runs
:data:`TEST_STEPS` (200) steps, more than the largest gap of a joint
(120), so the bound, what a perfect controller reaches from the same start
in the same steps (:func:`asn.experiments.measures.perfect_bound`), is 0 for
every test: that controller, one that knows the goal and steps each joint
towards it, is the positive control. Each network runs in each arithmetic
of `arithmetic` (both by default), each figure with its 95% interval over
the states (the median's by the block bootstrap along RND's cycle, each
share's Clopper-Pearson at the n_effective states), and the networks
compared state by state: the effect, goal inputs' mean distance less the
blind network's, with its paired block-bootstrap interval, and the same
difference bootstrapped over the tests (each test one start and one stream
of goals: :func:`asn.experiments.measures.cluster_difference`), so a claim
that holds over the test goals is resampled by test goal; the paired sign
test's p (which counts the states as independent) beside them.

Beside the networks, in each arithmetic, the goal-only evaluation's
rewarded share (:mod:`asn.experiments.rewarded`: the critic experiment's
"goal only" schedule on Appendix A's learning phase from the same states,
the share of states whose arm ends a step in the +100 region), so that a
goal given only as a reward is read against how often that reward came.
"""

from __future__ import annotations

import numpy as np

from asn.cells import N_STATES
from asn.census import FROZEN_STARTS, TAIL, learn, period
from asn.core.config import RANGE, Config
from asn.experiments import Experiment, rewarded
from asn.experiments.actuator import share_text
from asn.experiments.common import (
    ARITHMETIC_TITLES,
    Task,
    arithmetics,
    chunks,
    distance,
    effect_text,
    effective_text,
    interval_text,
    make_batch,
    merge,
    move_goal,
    noise_line,
    outcomes,
    p_text,
    run_tasks,
    states,
    summary,
    with_noise,
    wrapped,
)
from asn.experiments.measures import (
    cluster_difference,
    cluster_interval,
    evidence,
    paired_difference,
    paired_sign_test,
    perfect_bound,
    share_evidence,
)

__all__ = [
    "run",
    "format_table",
    "run_networks",
    "goals_for",
    "NETWORKS",
    "SEED",
    "TRAIN_STEPS",
    "EVERY",
    "TESTS",
    "TEST_STEPS",
    "GOAL_RANGE",
    "ARITHMETIC",
]

SEED = 1982
TRAIN_STEPS = 10000
EVERY = 500
TESTS = 5
TEST_STEPS = 200
GOAL_RANGE = 40
ARITHMETIC = "both"
_TRAIN, _TEST = 0, 1

NETWORKS = ("goal inputs", "1982, moving goal", "1982, one goal")


def goals_for(rnds, what: int, phase: int, reach: int = GOAL_RANGE) -> np.ndarray:
    """The random goals of machines `rnds` in `phase`: (M, 3) in -reach..reach.

    >>> a = goals_for([5, 7], 0, 3); b = goals_for([7], 0, 3)
    >>> bool((a[1] == b[0]).all()), bool((abs(a) <= 40).all())
    (True, True)
    """
    if not 1 <= reach <= RANGE:
        raise ValueError(f"the goals' range must be 1..{RANGE}, not {reach}")
    table = np.random.default_rng([SEED, what, phase]).integers(
        -reach, reach + 1, size=(N_STATES, 3)
    )
    return table[np.asarray(rnds, dtype=np.int64)]


def run_networks(
    rnds,
    network: str,
    train_steps: int = TRAIN_STEPS,
    every: int = EVERY,
    tests: int = TESTS,
    arithmetic: str = "fixed",
    test_steps: int = TEST_STEPS,
    goal_range: int = GOAL_RANGE,
    noise: str = "lcg",
) -> dict:
    """Train one kind of network (one of :data:`NETWORKS`) in `arithmetic`
    (float drawing `noise`, :mod:`asn.cells.noise`) and test it.

    Returns "rnd" (M,), and for the tests "distance", "start_distance",
    "bound" and "period" (tests, M).
    """
    rnds = np.asarray(rnds, dtype=np.int64).reshape(-1)
    b = make_batch(rnds, with_noise(network_config(network).replace(arithmetic=arithmetic), noise))
    if network == "1982, one goal":
        learn(b, train_steps)
    else:
        _train_moving(b, rnds, train_steps, every, goal_range)
    out = {"rnd": rnds.copy()}
    out.update(_test(b, rnds, tests, test_steps, goal_range))
    return out


def _train_moving(b, rnds, train_steps: int, every: int, reach: int) -> None:
    for phase, done in enumerate(range(0, train_steps, every)):
        move_goal(b, goals_for(rnds, _TRAIN, phase, reach))
        learn(b, min(every, train_steps - done))


def _test(b, rnds, tests: int, test_steps: int, reach: int) -> dict:
    b.c = 0
    b.std = 0
    final, first, bound, periods = [], [], [], []
    for j in range(tests):
        start = FROZEN_STARTS[j % len(FROZEN_STARTS)]
        goal = goals_for(rnds, _TEST, j, reach)
        b.move_to(start)
        move_goal(b, goal)
        first.append(distance(start, goal))
        bound.append(perfect_bound([start], goal, test_steps))
        b.steps(test_steps - TAIL)
        tail = b.steps(TAIL, every=1, record=("position",))["position"]
        final.append(distance(tail[-1], goal))
        periods.append(period(tail))
    return {
        "distance": np.stack(final),
        "start_distance": np.stack(first),
        "bound": np.stack(bound),
        "period": np.stack(periods),
    }


def run(
    count=None,
    *,
    train_steps: int = TRAIN_STEPS,
    every: int = EVERY,
    tests: int = TESTS,
    test_steps: int = TEST_STEPS,
    goal_range: int = GOAL_RANGE,
    arithmetic: str = ARITHMETIC,
    noise: str = "lcg",
    chunk: int | None = None,
    executor=None,
    workers: int | None = None,
    progress=None,
) -> dict:
    """The experiment over `count` states (all 65,536 if None; or a list of states)."""
    if train_steps < 1 or every < 1 or tests < 1:
        raise ValueError("train_steps, every and tests must be positive")
    if test_steps < TAIL:
        raise ValueError(f"test_steps must be at least {TAIL}")
    goals_for([0], _TEST, 0, goal_range)  # the range checked before any run
    rnds = states(count)
    pieces = chunks(rnds, chunk)
    cases = [(a, network) for a in arithmetics(arithmetic) for network in NETWORKS]
    tasks = [
        Task(
            run_networks,
            (
                ("network", network),
                ("train_steps", train_steps),
                ("every", every),
                ("tests", tests),
                ("arithmetic", a),
                ("test_steps", test_steps),
                ("goal_range", goal_range),
                ("noise", noise),
            ),
            piece,
            train_steps + tests * test_steps,
        )
        for a, network in cases
        for piece in pieces
    ]
    kinds = arithmetics(arithmetic)
    tasks += rewarded.rewarded_tasks(pieces, kinds, noise=noise)
    found = run_tasks(tasks, executor, workers, progress)
    results, rewarded_results = found[: len(cases) * len(pieces)], found[len(cases) * len(pieces) :]
    n = len(pieces)
    merged = [merge(results[k * n : (k + 1) * n]) for k in range(len(cases))]
    first = merged[0]
    return {
        "experiment": "goal",
        "states": int(len(rnds)),
        "train_steps": train_steps,
        "every": every,
        "tests": tests,
        "test_steps": test_steps,
        "goal_range": goal_range,
        "arithmetic": arithmetic,
        "noise": noise,
        "start_distance": summary(first["start_distance"]),
        "bound": {
            **summary(first["bound"]),
            "within_5": float((first["bound"] <= 5).mean()),
        },
        "rows": [
            _row(name, result) | {"arithmetic": a}
            for (a, name), result in zip(cases, merged, strict=True)
        ],
        "compared": _compared(cases, merged),
        "goal_only": rewarded.rewarded_document(rewarded_results, kinds),
    }


def _compared(cases, merged) -> list[dict]:
    """In each arithmetic, goal inputs against each blind network, state by
    state (each state's mean distance over its tests): the effect with its
    paired block-bootstrap interval, "over_tests" the same difference
    bootstrapped over the tests, and the sign test's p."""
    out = []
    for a in dict.fromkeys(arithmetic for arithmetic, _ in cases):
        by_name = {name: r for (b, name), r in zip(cases, merged, strict=True) if b == a}
        seeing = by_name["goal inputs"]
        for other in NETWORKS[1:]:
            blind = by_name[other]
            mine, theirs = seeing["distance"].mean(axis=0), blind["distance"].mean(axis=0)
            out.append(
                {
                    "arithmetic": a,
                    "against": other,
                    **paired_difference(mine, theirs, seeing.get("rnd")),
                    "over_tests": cluster_difference(
                        seeing["distance"], blind["distance"], _tests(seeing["distance"])
                    ),
                    "sign_test_p": paired_sign_test(mine, theirs),
                }
            )
    return out


def _tests(d) -> np.ndarray:
    """Each of the (tests, M) distances labelled by its test."""
    return np.broadcast_to(np.arange(np.shape(d)[0])[:, None], np.shape(d))


def network_config(network: str) -> Config:
    """The configuration of one of :data:`NETWORKS`."""
    if network not in NETWORKS:
        raise ValueError(
            f"network must be one of {', '.join(map(repr, NETWORKS))}, not {network!r}"
        )
    return Config(goal_inputs=(network == "goal inputs"))


def _row(name: str, result: dict) -> dict:
    d = result["distance"]
    within = d <= 5
    closer = d < result["start_distance"]
    rnds = result.get("rnd")
    near, nearer = share_evidence(within, rnds), share_evidence(closer, rnds)
    return {
        "network": name,
        "distance": summary(d) | evidence(d, rnds),
        "distance_over_tests": cluster_interval(d, _tests(d), np.median),
        "within_5": float(within.mean()),
        "within_5_interval": near["interval"],
        "within_5_n_effective": near["n_effective"],
        "closer": float(closer.mean()),
        "closer_interval": nearer["interval"],
        "closer_n_effective": nearer["n_effective"],
        "frozen": outcomes(result["period"]),
    }


def format_table(document: dict, wide: bool = False) -> str:
    """The printed table: one line per network (per arithmetic), in 80
    columns (`wide`: the quartiles and the shares' intervals too); then the
    networks compared state by state."""
    lines = wrapped(
        f"the moving goal: {document['states']:,} RND states, "
        f"{document['train_steps']:,} learning steps (goal moved every "
        f"{document['every']}), then {document['tests']} unseen goals each, "
        f"{document.get('test_steps', TEST_STEPS)} steps"
    ).splitlines()
    lines.append(
        f"distance to an unseen goal at the start: median "
        f"{document['start_distance']['median']:.1f}"
    )
    if "bound" in document:
        lines.append(_bound(document["bound"]))
    for a, rows in _groups(document["rows"]):
        if a:
            lines.append(ARITHMETIC_TITLES[a])
        lines.append(_header(wide))
        lines += [_line(row, wide) for row in rows]
    text = "\n".join(lines) + "\n" + _share_lines(document["rows"])
    compared = _compared_lines(document.get("compared", []))
    return text + compared + _goal_only_lines(document) + noise_line(document)


def _share_lines(rows: list[dict]) -> str:
    """Each network's shares (d<=5, closer) with their exact intervals
    (Clopper-Pearson at the n_effective states), a paragraph per arithmetic."""
    rows = [row for row in rows if "within_5_interval" in row]
    lines = ""
    for a, group in _groups(rows):
        told = [
            f"{row['network']} d<=5 {share_text(row['within_5'], row['within_5_interval'])}, "
            f"closer {share_text(row['closer'], row['closer_interval'])}"
            for row in group
        ]
        lines += wrapped(f"shares in {a}, exact 95% intervals at n_eff: " + "; ".join(told))
    return lines


def _goal_only_lines(document: dict) -> str:
    """The goal-only evaluation's rewarded share, where the document has it."""
    if "goal_only" not in document:
        return ""
    return "".join(wrapped(line) for line in rewarded.format_lines(document["goal_only"]))


def _bound(bound: dict) -> str:
    return (
        f"the control, a perfect controller that knows the goal: median "
        f"{bound['median']:.1f}, d<=5 {bound['within_5']:.0%}"
    )


def _groups(rows):
    names = list(dict.fromkeys(row.get("arithmetic", "") for row in rows))
    return [(a, [row for row in rows if row.get("arithmetic", "") == a]) for a in names]


WIDE_COLUMNS = f"{'q25':>7}{'q75':>7}"
SHARE_COLUMNS = f"{'d<=5 95%':>13}{'closer 95%':>13}"


def _header(wide: bool) -> str:
    shares = f"{'95% interval':>17}{'n_eff':>7}{'d<=5':>7}{'closer':>8}{'stopped':>9}"
    if wide:
        return f"{'network':<20}{'median d':>9}" + WIDE_COLUMNS + shares + SHARE_COLUMNS
    return f"{'network':<20}{'median d':>9}" + shares


def _line(row: dict, wide: bool) -> str:
    d = row["distance"]
    line = f"{row['network']:<20}{d['median']:>9.1f}"
    if wide:
        line += f"{d['q25']:>7.1f}{d['q75']:>7.1f}"
    if "interval" in d:
        line += f" {interval_text(*d['interval']):>16}{effective_text(d):>7}"
    line += f"{row['within_5']:>7.0%}{row['closer']:>8.0%}{row['frozen']['stopped']:>9.0%}"
    if wide and "within_5_interval" in row:
        line += f"{_shares(row['within_5_interval']):>13}{_shares(row['closer_interval']):>13}"
    return line


def _shares(pair) -> str:
    return "[" + ", ".join(f"{v:.0%}" for v in pair) + "]"


def _compared_lines(compared: list[dict]) -> str:
    if not compared:
        return ""
    return "".join(wrapped(_compared_text(c)) for c in compared)


def _compared_text(c: dict) -> str:
    """One comparison: the effect first, then over the tests, then p."""
    if "difference" not in c:
        return f"{c['arithmetic']}: goal inputs against {c['against']} {p_text(c['sign_test_p'])}"
    tests = c["over_tests"]
    return (
        f"{c['arithmetic']}, goal inputs less {c['against']} (mean d per state): "
        f"{effect_text(c)}; over the {tests['clusters']} tests "
        f"{interval_text(*tests['interval'])}, lower in {tests['lower_in']} of them; "
        f"sign test {p_text(c['sign_test_p'])}"
    )


COUNT = 4096  # a sample: all 65,536 take well over a minute on two cores

EXPERIMENT = Experiment(
    "goal",
    "the moving goal",
    "the moving goal: goal inputs against the 1982 network",
    run,
    format_table,
    "goal_figures",
    defaults={"count": COUNT, "train_steps": TRAIN_STEPS},
    quick={"count": 16, "train_steps": 2000},
)
