"""The obstacle task (report section 4): one layer of ASN elements against two.

Not a word of the listing. Section 4: "we are considering a two-layered
ASN ... We have preliminary results from experiments employing two-layered
ASN's, including test beds involving a simple type of obstacle avoidance
tasks." :mod:`asn.core.layers` builds the two-layer network (``hidden=H``) and
:func:`asn.core.actuators.block` the obstacle (``obstacle=box``).

The task (:data:`TASK`, "obstacle"): the goal 0 0 0, and a wall the arm
cannot enter, :data:`OBSTACLE` = x in 15..25, y and z in -40..40. Every
start (:data:`STARTS`) lies behind the wall (x > 25, |y|, |z| < 40), so the
straight way to the goal runs into it, and an arm that greedily closes
each joint's error is stopped at the face x = 26 with y and z near 0. To
get round it the arm must first move y or z out past 40, away from the
goal, and only then close x: the control surface changes sign with the
conjunction "behind the wall and inside its span", which one layer of
ramps (a sign of a sum of one-joint terms) cannot draw.

Method. From each RND state, `13 R !`, MOVE-TO the first start, INIT, then
:data:`EPISODES` episodes of :data:`EPISODE_STEPS` learning steps with C
100 and STD 200 (10,000 steps in all, Appendix A's learning); episode e
begins with MOVE-TO start e (the starts in turn). Every row, the control's
and the bound's, is scored by one success measure (:func:`rewarded`): an
episode (or a frozen run) succeeds when the arm is, at some step, in the
rewarded region, every joint within :data:`GOAL_RADIUS` of the goal (the
detour objective's +100); the step it first is there is "how fast". (The
old test, the distance within :data:`RADIUS`, is a ball inside that cube:
the control's greedy runs end in its goal box, 7.2 away, and fail it;
``--wide`` still shows it.) Then `0 C ! 0 STD !` and from each start
:data:`FROZEN_STEPS` noise-free steps: in the region or not, and the
distance left. The networks (:data:`NETWORKS`): one layer (the 1982
network), two layers with H = 4, 8 and 16 hidden elements, one layer and
two (H = 8) with the adaptive critic, and for scale one layer with no
obstacle at all. R is the 1982 immediate reinforcement POLD - P (for the
critic's rows, its R_hat built on that R): a detour is punished step by
step, so nothing here rewards going round except reaching the goal's
neighbourhood by the noise's search, or the critic's prediction.

Under that R no learner goes round: every detour step is punished. The
detour objective (:data:`DETOUR`: the "goal" evaluation, +100 on a step
that ends within :data:`GOAL_RADIUS` of the goal on every joint, -100
outside the workspace, :data:`STEP_COST` = 1 taken off on every other
step) makes a detour pay: the sooner the arm is at the goal, the more it
earns. Its rows run one layer and two, with and without BSA83's ACE of
discount gamma 0.99 (a learner of immediate R cannot see a return), and
one layer with the wall taken away (is it the wall, or the objective?).

The positive control (:func:`run_control`): tabular Q-learning on the same
task and objective, over boxes of :data:`Q_BOX` joint units per joint
(centred on the goal), the 27 moves of the increment actuator (each joint
-1, 0 or +1 times STEPSIZE 1, stopped by the wall as the ASN's arm is,
:func:`asn.core.actuators.block`) each held until the box changes or
:data:`Q_HOLD` steps pass; alpha :data:`Q_ALPHA`, epsilon :data:`Q_EPSILON`,
gamma :data:`Q_GAMMA`, Q starting at 0 (optimistic under the step cost),
ties broken at random from the RND state's seed; the same episodes and
frozen (greedy, no learning) runs. Its alpha, epsilon, gamma and box were
textbook values set before any run; its moves were not: the 27 moves held
up to 10 steps were chosen after a trial run with only the seven
single-joint moves did not get round in 1,500 episodes, so the control
is tuned to succeed (:data:`MOVES`). Its budget is
:data:`CONTROL_EPISODES` episodes, :func:`budget` times the ASN's learning
steps (100 at the defaults), on the first :data:`CONTROL_RUNS` states.

So that the comparison is fair, three kinds of rows run beside the control
on its states (:data:`CONTROL_ROWS`): the ASN at the control's budget (its
episodes, :data:`BUDGET_ROWS`), and the ASN and its ACE on the control's
own state, the conjunctive boxes of :data:`Q_BOX` units per joint as the
ASN's input encoder (``encoder="box-table"`` of :mod:`asn.core.encoders`,
:data:`TABLE_ROWS`), so that representation and budget are separated from
the learner. The table rows run in fixed point only (:data:`TABLE_ARITHMETICS`:
float's S is summed input by input, 10,650 of them, in Python).

The bound (:func:`perfect_steps`): the fewest steps from each start into
the rewarded region round the wall, by a breadth-first search over the
lattice. Each headline share has its Clopper-Pearson interval at the
states' effective number (:func:`asn.experiments.measures.share_evidence`,
the dependence measured along RND's cycle), the frozen distance its
moving-block bootstrap (:func:`asn.experiments.measures.evidence`); the
table and JSON give n and n_effective.

The network is "two layers, each learning by the 1982 rule"
(:mod:`asn.core.layers`): the rule of Barto, Anderson and Sutton 1982
("Synthesis of nonlinear control surfaces by a layered associative search
network", Biol. Cybern. 43) is not built; only its abstract was found.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np

from asn.core.actuators import block
from asn.core.config import Config
from asn.core.evaluation import FAILURE_PAYOFF, GOAL_PAYOFF
from asn.experiments import Experiment
from asn.experiments.common import (
    Task,
    chunks,
    distance,
    make_batch,
    merge,
    run_tasks,
    states,
    summary,
)
from asn.experiments.critic import arithmetics
from asn.experiments.measures import evidence, share_evidence

__all__ = [
    "run",
    "format_table",
    "run_network",
    "network_config",
    "rewarded",
    "budget",
    "NETWORKS",
    "BUDGET_ROWS",
    "TABLE_ROWS",
    "CONTROL_ROWS",
    "TASK",
    "OBSTACLE",
    "STARTS",
    "GOAL",
    "EPISODES",
    "EPISODE_STEPS",
    "RADIUS",
    "FROZEN_STEPS",
]

TASK = "obstacle"
OBSTACLE = ((15, 25), (-40, 40), (-40, 40))
"""The wall: x in 15..25 (eleven units thick), y and z in -40..40."""
GOAL = (0, 0, 0)
STARTS = ((60, 0, 0), (50, 20, -20), (70, -25, 15), (45, 10, 30))
"""Behind the wall; each straight line to the goal crosses the face x = 25
inside the wall's span."""
EPISODES = 20
EPISODE_STEPS = 500
RADIUS = 5.0
"""The old success test's radius (a Euclidean ball), shown by ``--wide``."""
FROZEN_STEPS = 200

GOAL_RADIUS = 5
STEP_COST = 1
DETOUR = {"evaluation": "goal", "goal_radius": GOAL_RADIUS, "step_cost": STEP_COST}
"""The detour objective's options (asn.core.evaluation's "goal" with a step cost)."""
DETOUR_ACE = {"critic": True, "gamma": 99}
"""BSA83's ACE with a discount near 1 (beta 50 and critic_trace 80 its defaults)."""

NETWORKS: dict[str, dict[str, Any]] = {
    "one layer": {"obstacle": OBSTACLE},
    "two layers, H=4": {"obstacle": OBSTACLE, "hidden": 4},
    "two layers, H=8": {"obstacle": OBSTACLE, "hidden": 8},
    "two layers, H=16": {"obstacle": OBSTACLE, "hidden": 16},
    "one layer, critic": {"obstacle": OBSTACLE, "critic": True},
    "two layers, H=8, critic": {"obstacle": OBSTACLE, "hidden": 8, "critic": True},
    "one layer, no obstacle": {},
    "detour, one layer": {"obstacle": OBSTACLE, **DETOUR},
    "detour, one layer, ACE": {"obstacle": OBSTACLE, **DETOUR, **DETOUR_ACE},
    "detour, two layers, H=8, ACE": {"obstacle": OBSTACLE, "hidden": 8, **DETOUR, **DETOUR_ACE},
    "detour, one layer, no wall": {**DETOUR},
}
"""Each network's options (asn.core.config.Config); the critic's with its
defaults (asn.core.evaluation: beta 50, gamma 95, critic_trace 80). Each
runs on every state, :data:`EPISODES` episodes."""

BUDGET_ROWS: dict[str, str] = {
    "Q's budget, one layer": "detour, one layer",
    "Q's budget, H=8, ACE": "detour, two layers, H=8, ACE",
}
"""The ASN at the control's budget: the network of :data:`NETWORKS` each
runs, for as many episodes as the control (``control_episodes``), on the
control's states."""
TABLE_ROWS: dict[str, dict[str, Any]] = {
    "Q's table, one layer": {**NETWORKS["detour, one layer"], "encoder": "box-table"},
    "Q's table, one layer, ACE": {**NETWORKS["detour, one layer, ACE"], "encoder": "box-table"},
}
"""The ASN (and its ACE, which reads the same X) on the control's state as
its inputs: one input per conjunctive box of 10 joint units per joint,
centred on the goal (:func:`q_box`'s boxes); the ASN's episodes, on the
control's states."""
TABLE_ARITHMETICS = ("fixed",)
"""Where the table rows run: float's S is a sum over the 10,650 inputs in
index order, in Python (80 ms a step on two machines against 4 in fixed)."""
CONTROL_ROWS = (*BUDGET_ROWS, *TABLE_ROWS)
"""The rows that run beside the control, on its states."""


def network_config(network: str, arithmetic: str = "fixed") -> Config:
    """The configuration of one of :data:`NETWORKS` or :data:`CONTROL_ROWS`, in `arithmetic`.

    >>> network_config("two layers, H=8").hidden
    8
    >>> network_config("Q's table, one layer").encoder
    'box-table'
    """
    options = NETWORKS.get(BUDGET_ROWS.get(network, network), TABLE_ROWS.get(network))
    if options is None:
        names = (*NETWORKS, *CONTROL_ROWS)
        raise ValueError(f"network must be one of {', '.join(map(repr, names))}, not {network!r}")
    return Config(**options, arithmetic=arithmetic)


def rewarded(positions, goal=GOAL) -> np.ndarray:
    """The success measure: every joint within GOAL_RADIUS of the goal (the
    detour objective's +100 region), positions' joints on the last axis.

    >>> rewarded([(5, -5, 5), (6, 0, 0), (3, 4, 0), (4, 4, 4)]).tolist()
    [True, False, True, True]
    """
    offset = np.asarray(positions, dtype=np.float64) - np.asarray(goal, dtype=np.float64)
    return np.asarray(np.all(np.abs(offset) <= GOAL_RADIUS, axis=-1))


def run_network(
    rnds,
    network: str,
    episodes: int = EPISODES,
    episode_steps: int = EPISODE_STEPS,
    arithmetic: str = "fixed",
) -> dict:
    """Train and test one network on the task; arrays with the machines last.

    "rnd" (M,); "reached" (E, M) whether episode e was in the rewarded
    region (:func:`rewarded`) at some step, "steps" (E, M) the step it
    first was (0 if not), "end" (E, M) the distance at the episode's end,
    "near" (E, M) whether it came within RADIUS; "frozen_reached",
    "frozen_near", "frozen_distance" (S, M) for the noise-free runs from
    each start.
    """
    rnds = np.asarray(rnds, dtype=np.int64).reshape(-1)
    b = make_batch(rnds, network_config(network, arithmetic), start=STARTS[0])
    runs = []
    for e in range(episodes):
        b.move_to(STARTS[e % len(STARTS)])
        runs.append(_episode(b, episode_steps))
    names = ("reached", "steps", "end", "near")
    out = {"rnd": rnds.copy()}
    out.update({name: np.stack([r[k] for r in runs]) for k, name in enumerate(names)})
    out.update(_frozen(b))
    return out


def _episode(b, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """n learning steps: in the region (M,), the first step there (0: never),
    the end distance, within RADIUS."""
    told = b.steps(n, every=1, record=("position", "distance2"))
    region = rewarded(told["position"])
    d = np.sqrt(told["distance2"])
    got = np.asarray(region.any(axis=0))
    first = np.where(got, region.argmax(axis=0) + 1, 0)
    return got, first, d[-1], np.asarray((d <= RADIUS).any(axis=0))


def _frozen(b) -> dict:
    b.c = 0
    b.std = 0
    reached, near, left = [], [], []
    for start in STARTS:
        b.move_to(start)
        told = b.steps(FROZEN_STEPS, every=1, record=("position", "distance2"))
        reached.append(rewarded(told["position"]).any(axis=0))
        near.append((np.sqrt(told["distance2"]) <= RADIUS).any(axis=0))
        left.append(distance(b.position, GOAL))
    return {
        "frozen_reached": np.stack(reached),
        "frozen_near": np.stack(near),
        "frozen_distance": np.stack(left),
    }


# -- the positive control: tabular Q-learning on the detour objective ----------------

CONTROL = "Q-learning (control)"
Q_BOX = 10
"""Joint units per box of the control's table (boxes centred on the goal)."""
Q_HOLD = 10
Q_ALPHA = 0.5
Q_EPSILON = 0.1
Q_GAMMA = 0.99
MOVES = tuple((dx, dy, dz) for dx in (-1, 0, 1) for dy in (-1, 0, 1) for dz in (-1, 0, 1))
"""The increment actuator's 27 moves: Y of -1, 0 or +1 per joint. Chosen
after a trial run: with only the seven single-joint moves the control did
not get round in 1,500 episodes; with these 27, each held up to Q_HOLD
steps, it first did at episode 637. That is tuning of the control."""
CONTROL_EPISODES = 2000
CONTROL_RUNS = 2
"""The control's budget: CONTROL_EPISODES episodes (:func:`budget` times the
ASN's learning steps), on the first CONTROL_RUNS states (one run takes
seconds in Python); the rows of :data:`CONTROL_ROWS` run on the same states."""
QUICK_CONTROL_EPISODES = 40
"""The control's episodes (and the budget rows') under `asn report --quick`."""
_SIDE = 2 * (100 + Q_BOX // 2) // Q_BOX + 1


def budget(episodes: int, episode_steps: int, control_episodes: int) -> dict:
    """The learning steps of the ASN's rows and of the control, and how many
    times the ASN's the control's are.

    >>> budget(20, 500, 2000)
    {'steps': 10000, 'control_steps': 1000000, 'ratio': 100.0}
    """
    steps, control = episodes * episode_steps, control_episodes * episode_steps
    return {"steps": steps, "control_steps": control, "ratio": control / steps}


def detour_payoff(position) -> int:
    """The detour objective's R for a step ending at `position` (asn.core.evaluation)."""
    if rewarded(position):
        return GOAL_PAYOFF
    if any(abs(p) > 100 for p in position):
        return FAILURE_PAYOFF
    return -STEP_COST


def q_box(position) -> int:
    """The control's state: the box of each joint, Q_BOX wide, the goal's centred.

    >>> q_box((0, 0, 0)) == q_box((4, -5, 4)) != q_box((5, 0, 0))
    True
    """
    index = 0
    for p in position:
        b = min(max((p + 100 + Q_BOX // 2) // Q_BOX, 0), _SIDE - 1)
        index = index * _SIDE + b
    return index


class QControl:
    """One run of the control: its table, its generator and its arm."""

    def __init__(self, seed: int):
        self.q = np.zeros((_SIDE**3, len(MOVES)))
        self.rng = np.random.default_rng(seed)
        self.position: tuple = STARTS[0]

    def choose(self, state: int, epsilon: float) -> int:
        """Epsilon-greedy, ties at random."""
        if epsilon and self.rng.random() < epsilon:
            return int(self.rng.integers(len(MOVES)))
        values = self.q[state]
        best = np.flatnonzero(values == values.max())
        return int(best[self.rng.integers(len(best))]) if len(best) > 1 else int(best[0])

    def move(self, action: int) -> int:
        """One step of the arm (the wall stops it as it stops the ASN's); R."""
        moved = tuple(p + d for p, d in zip(self.position, MOVES[action], strict=True))
        self.position, _ = block(OBSTACLE, self.position, moved, (0, 0, 0))
        return detour_payoff(self.position)

    def episode(self, steps: int, learn: bool) -> tuple[bool, int, float, bool]:
        """`steps` steps (learning or greedy): in the rewarded region at some
        step, the first step there, the end distance, within RADIUS at some step."""
        t, first, near = 0, 0, False
        while t < steps:
            state = q_box(self.position)
            action = self.choose(state, Q_EPSILON if learn else 0.0)
            ret, discount, held = 0.0, 1.0, 0
            while t < steps and held < Q_HOLD and q_box(self.position) == state:
                r = self.move(action)
                ret += discount * r
                discount *= Q_GAMMA
                held += 1
                t += 1
                if not first and r == GOAL_PAYOFF:
                    first = t
                near = near or _distance(self.position) <= RADIUS
            if learn:
                after = self.q[q_box(self.position)].max()
                target = ret + discount * after
                self.q[state, action] += Q_ALPHA * (target - self.q[state, action])
        return first > 0, first, _distance(self.position), near


def _distance(position) -> float:
    return float(np.sqrt(sum((p - g) ** 2 for p, g in zip(position, GOAL, strict=True))))


class FastQControl:
    """:class:`QControl` in plain Python numbers: the same table, generator
    calls in the same order and the same float operations, so every run is
    the same to the bit; the wall, R, the box and the distance written out
    for the task's three joints (:func:`block`, :func:`detour_payoff`,
    :func:`q_box`), the table a list of rows."""

    def __init__(self, seed: int):
        self.q = [[0.0] * len(MOVES) for _ in range(_SIDE**3)]
        self.rng = np.random.default_rng(seed)
        self.position: tuple = STARTS[0]

    def choose(self, state: int, epsilon: float) -> int:
        """Epsilon-greedy, ties at random (as :meth:`QControl.choose`)."""
        if epsilon and self.rng.random() < epsilon:
            return int(self.rng.integers(len(MOVES)))
        values = self.q[state]
        top = max(values)
        if values.count(top) == 1:
            return values.index(top)
        best = [i for i, v in enumerate(values) if v == top]
        return best[int(self.rng.integers(len(best)))]

    def episode(self, steps: int, learn: bool) -> tuple[bool, int, float, bool]:
        """As :meth:`QControl.episode`."""
        (lx, hx), (ly, hy), (lz, hz) = OBSTACLE
        gx, gy, gz = GOAL
        x, y, z = self.position
        q, choose, epsilon = self.q, self.choose, Q_EPSILON if learn else 0.0
        ball, side, goal = RADIUS * RADIUS, _SIDE, GOAL_RADIUS
        t, first, near = 0, 0, False
        while t < steps:
            i, x0, x1 = _span(x)
            j, y0, y1 = _span(y)
            k, z0, z1 = _span(z)
            state = (i * side + j) * side + k
            action = choose(state, epsilon)
            dx, dy, dz = MOVES[action]
            ret, discount = 0.0, 1.0
            stop = min(steps, t + Q_HOLD)
            while t < stop and x0 <= x <= x1 and y0 <= y <= y1 and z0 <= z <= z1:
                nx = x + dx
                if lx <= nx <= hx and ly <= y <= hy and lz <= z <= hz:
                    nx = x
                ny = y + dy
                if lx <= nx <= hx and ly <= ny <= hy and lz <= z <= hz:
                    ny = y
                nz = z + dz
                if lx <= nx <= hx and ly <= ny <= hy and lz <= nz <= hz:
                    nz = z
                x, y, z = nx, ny, nz
                if -goal <= x - gx <= goal and -goal <= y - gy <= goal and -goal <= z - gz <= goal:
                    ret += discount * GOAL_PAYOFF
                    first = first or t + 1
                elif -100 <= x <= 100 and -100 <= y <= 100 and -100 <= z <= 100:
                    ret += discount * -STEP_COST
                else:
                    ret += discount * FAILURE_PAYOFF
                discount *= Q_GAMMA
                t += 1
                near = near or (x - gx) ** 2 + (y - gy) ** 2 + (z - gz) ** 2 <= ball
            if learn:
                row = q[state]
                target = ret + discount * max(q[_box3(x, y, z)])
                row[action] += Q_ALPHA * (target - row[action])
        self.position = (x, y, z)
        d = math.sqrt((x - gx) ** 2 + (y - gy) ** 2 + (z - gz) ** 2)
        return first > 0, first, d, near


_EDGE = 100 + Q_BOX // 2
"""Where the first box ends and the last begins, less a box: the boxes
are clipped to the first and last beyond -_EDGE and _EDGE + Q_BOX."""


def _clip(p: int) -> int:
    """The index into :data:`_SPANS` of coordinate `p`."""
    return min(max(p, -_EDGE - 1), _EDGE + Q_BOX) + _EDGE + 1


def _spans() -> tuple[tuple[int, float, float], ...]:
    """For each clipped coordinate, its box and the box's bounds (the end
    boxes unbounded outside)."""
    out = []
    for p in range(-_EDGE - 1, _EDGE + Q_BOX + 1):
        i = min(max((p + _EDGE) // Q_BOX, 0), _SIDE - 1)
        low = -math.inf if i == 0 else i * Q_BOX - _EDGE
        high = math.inf if i == _SIDE - 1 else i * Q_BOX - _EDGE + Q_BOX - 1
        out.append((i, low, high))
    return tuple(out)


_SPANS = _spans()
_INSIDE = dict(zip(range(-_EDGE - 1, _EDGE + Q_BOX + 1), _SPANS, strict=True))


def _span(p: int) -> tuple[int, float, float]:
    """Coordinate `p`'s box and the box's bounds."""
    return _INSIDE.get(p) or _SPANS[_clip(p)]


def _box3(x: int, y: int, z: int) -> int:
    """:func:`q_box` of (x, y, z)."""
    return (_span(x)[0] * _SIDE + _span(y)[0]) * _SIDE + _span(z)[0]


def run_control(
    rnds, episodes: int = EPISODES, episode_steps: int = EPISODE_STEPS, reference: bool = False
) -> dict:
    """The control on the task, one run per RND state (its seed); as
    :func:`run_network`. `reference`: through :class:`QControl` (the same
    figures, slower)."""
    rnds = np.asarray(rnds, dtype=np.int64).reshape(-1)
    kind = QControl if reference else FastQControl
    names = ("reached", "steps", "end", "near")
    frozen_names = ("frozen_reached", None, "frozen_distance", "frozen_near")
    columns: dict[str, list] = {name: [] for name in (*names, *frozen_names) if name}
    for rnd in rnds:
        control = kind(int(rnd))
        runs = []
        for e in range(episodes):
            control.position = STARTS[e % len(STARTS)]
            runs.append(control.episode(episode_steps, learn=True))
        tests = []
        for start in STARTS:
            control.position = start
            tests.append(control.episode(FROZEN_STEPS, learn=False))
        for told, labels in ((runs, names), (tests, frozen_names)):
            for k, name in enumerate(labels):
                if name:
                    columns[name].append([r[k] for r in told])
    out = {name: np.array(a).T.reshape(-1, len(rnds)) for name, a in columns.items()}
    return {"rnd": rnds.copy(), **out}


# -- the bound: the fewest steps round the wall ---------------------------------------


def perfect_steps(starts=STARTS, low: int = -60, high: int = 100) -> list[int]:
    """The fewest increment steps (each joint -1, 0 or +1) from each start
    into the rewarded region (:func:`rewarded`) without entering the wall: a breadth-first
    search over the lattice low..high per joint (-1 if none), ended once
    every start is reached."""
    axis = np.arange(low, high + 1)
    x, y, z = axis[:, None, None], axis[None, :, None], axis[None, None, :]
    wall = np.ones((len(axis),) * 3, bool)
    for coordinate, (lo, hi) in zip((x, y, z), OBSTACLE, strict=True):
        wall &= (lo <= coordinate) & (coordinate <= hi)
    reached = rewarded(np.stack(np.broadcast_arrays(x, y, z), axis=-1))
    steps = np.where(reached, 0, -1)
    at = [tuple(p - low for p in start) for start in starts]
    centre = [g - low for g in GOAL]
    n, open_ = 0, ~wall
    while not all(reached[a] for a in at):
        # what step n + 1 reaches lies within GOAL_RADIUS + n + 1 of the goal on every joint
        near = tuple(
            slice(max(c - GOAL_RADIUS - n - 1, 0), c + GOAL_RADIUS + n + 2) for c in centre
        )
        grown = _dilate(reached[near]) & open_[near]
        fresh = grown & ~reached[near]
        if not fresh.any():
            break
        n += 1
        steps[near][fresh] = n
        reached[near] = grown
    return [int(steps[a]) for a in at]


@functools.cache
def _fewest() -> tuple[int, ...]:
    """:func:`perfect_steps` of :data:`STARTS`, once."""
    return tuple(perfect_steps())


def _dilate(mask: np.ndarray) -> np.ndarray:
    """Every cell within one step (Chebyshev) of a true cell."""
    out = mask.copy()
    for a in range(mask.ndim):
        shifted = out.copy()
        lead = [slice(None)] * mask.ndim
        lag = [slice(None)] * mask.ndim
        lead[a], lag[a] = slice(1, None), slice(None, -1)
        shifted[tuple(lead)] |= out[tuple(lag)]
        shifted[tuple(lag)] |= out[tuple(lead)]
        out = shifted
    return out


# -- the experiment ------------------------------------------------------------------


def run(
    count: int | None = None,
    *,
    episodes: int = EPISODES,
    episode_steps: int = EPISODE_STEPS,
    arithmetic: str = "fixed",
    control: bool = True,
    control_episodes: int | None = None,
    chunk: int | None = None,
    executor=None,
    workers: int | None = None,
    progress=None,
) -> dict:
    """The experiment over `count` states (all 65,536 if None) in each
    arithmetic, with the control (`control_episodes` of its own, default
    :data:`CONTROL_EPISODES`) and the rows beside it (:data:`CONTROL_ROWS`,
    on its states); a JSON-ready document."""
    control_episodes = CONTROL_EPISODES if control_episodes is None else control_episodes
    if episodes < 1 or episode_steps < 1:
        raise ValueError("episodes and episode_steps must be positive")
    if control_episodes < 1:
        raise ValueError("control_episodes must be positive")
    kinds = arithmetics(arithmetic)
    rnds = states(count)
    pieces = chunks(rnds, chunk)
    names = [(name, kind, episodes) for kind in kinds for name in NETWORKS]
    tasks = [
        _task(name, kind, e, episode_steps, piece) for name, kind, e in names for piece in pieces
    ]
    beside = _beside(kinds, episodes, control_episodes) if control else []
    runs = rnds[:CONTROL_RUNS]
    tasks += [_task(name, kind, e, episode_steps, runs) for name, kind, e in beside]
    if control:
        spent = control_episodes * episode_steps + len(STARTS) * FROZEN_STEPS
        control_schedule = (("episodes", control_episodes), ("episode_steps", episode_steps))
        tasks += [
            Task(run_control, control_schedule, runs[k : k + 1], spent) for k in range(len(runs))
        ]
    results = run_tasks(tasks, executor, workers, progress)
    n = len(pieces)
    rows = [
        _row(name, merge(results[k * n : (k + 1) * n]), kind)
        for k, (name, kind, _) in enumerate(names)
    ]
    done = len(names) * n
    document = {
        "experiment": "layers",
        "task": TASK,
        "states": int(len(rnds)),
        "arithmetic": list(kinds),
        "obstacle": [list(pair) for pair in OBSTACLE],
        "goal": list(GOAL),
        "starts": [list(s) for s in STARTS],
        "episodes": episodes,
        "episode_steps": episode_steps,
        "radius": RADIUS,
        "goal_radius": GOAL_RADIUS,
        "success": f"share in the rewarded region (every joint within {GOAL_RADIUS} of the goal)",
        "frozen_steps": FROZEN_STEPS,
        "detour": {**DETOUR, **DETOUR_ACE},
        "bound": _bound(episode_steps),
        "rows": rows,
    }
    if control:
        document["budget"] = budget(episodes, episode_steps, control_episodes)
        document["control_rows"] = [
            _row(name, results[done + k], kind) for k, (name, kind, _) in enumerate(beside)
        ]
        done += len(beside)
        document["control"] = _control_row(merge(results[done:]))
    return document


def _task(name: str, kind: str, episodes: int, episode_steps: int, rnds) -> Task:
    """One network's run on `rnds`, its cost its machine-steps."""
    cost = episodes * episode_steps + len(STARTS) * FROZEN_STEPS
    options = (("network", name), ("episodes", episodes), ("episode_steps", episode_steps))
    return Task(run_network, (*options, ("arithmetic", kind)), rnds, cost)


def _beside(kinds, episodes: int, control_episodes: int) -> list[tuple[str, str, int]]:
    """The rows on the control's states, per arithmetic: (name, arithmetic, episodes)."""
    out = []
    for kind in kinds:
        out += [(name, kind, control_episodes) for name in BUDGET_ROWS]
        if kind in TABLE_ARITHMETICS:
            out += [(name, kind, episodes) for name in TABLE_ROWS]
    return out


def _control_row(result: dict) -> dict:
    """The control's row, its states and the first episode it got round in."""
    got = result["reached"].any(axis=1)
    return {
        **_row(CONTROL, result, None),
        "runs": result["rnd"].tolist(),
        "first_episode": int(got.argmax()) + 1 if got.any() else 0,
    }


def _bound(episode_steps: int) -> dict:
    """The perfect controller: its fewest steps from each start into the
    region, and whether an episode (and a frozen run) is long enough for them."""
    fewest = _fewest()
    return {
        "steps": list(fewest),
        "reached_in_episode": all(0 <= s <= episode_steps for s in fewest),
        "reached_frozen": all(0 <= s <= FROZEN_STEPS for s in fewest),
    }


def _row(name: str, result: dict, arithmetic: str | None = "fixed") -> dict:
    """One row's figures: the shares by the success measure, each with n,
    n_effective and its interval; the frozen distance with its evidence;
    the old within-RADIUS shares beside them."""
    reached, steps, rnds = result["reached"], result["steps"], result["rnd"]
    last = reached[-1]
    fast = steps[-1][last]
    frozen = result["frozen_distance"]
    config = network_config(name) if name != CONTROL else None
    return {
        "network": name,
        "arithmetic": arithmetic,
        "hidden": config.hidden if config else 0,
        "obstacle": config.obstacle is not None if config else True,
        "encoder": config.encoder if config else "q-boxes",
        "built": True,
        "states": int(rnds.size),
        "episodes": int(reached.shape[0]),
        "reached_by_episode": reached.mean(axis=1).tolist(),
        "reached_first": float(reached[0].mean()),
        "reached_last": share_evidence(last, rnds),
        "reached_ever": float(reached.any(axis=0).mean()),
        "reached_runs": [int(reached.sum()), int(reached.size)],
        "steps_last": summary(fast) if fast.size else None,
        "end_last": summary(result["end"][-1]),
        "distance": summary(frozen) | evidence(frozen, rnds),
        "frozen_reached": share_evidence(result["frozen_reached"], rnds),
        "near_last": float(result["near"][-1].mean()),
        "frozen_near": float(result["frozen_near"].mean()),
    }


NAME = 28


def format_table(document: dict, wide: bool = False) -> str:
    """The printed table: per arithmetic, one line per network, then the
    rows on the control's states, the control and the bound, in 80 columns
    (`wide`: first episode, ever, steps, the frozen distance's interval and
    n_eff, and the old within-RADIUS shares too)."""
    box = " ".join(f"{lo}..{hi}" for lo, hi in document["obstacle"])
    lines = [
        f"the obstacle task: {document['states']:,} RND states, wall {box}, goal 0 0 0,",
        f"{document['episodes']} episodes of {document['episode_steps']} learning steps "
        f"from {len(document['starts'])} starts behind it;",
        f"success = in the rewarded region, every joint within {document['goal_radius']} "
        "of the goal",
    ]
    for kind in document["arithmetic"]:
        lines += ["", f"{kind}:", _header(wide)]
        lines += [_line(row, wide) for row in document["rows"] if row["arithmetic"] == kind]
        if "control" in document:
            beside = [row for row in document["control_rows"] if row["arithmetic"] == kind]
            lines += [_line(row, wide) for row in beside]
            lines.append(_line(document["control"], wide))
        lines.append(_bound_line(document, wide))
    lines += _legend(document)
    if "control" in document:
        lines += _control_note(document)
    return "\n".join(lines) + "\n"


def _header(wide: bool) -> str:
    extra = (
        f"{'ep 1':>6}{'ever':>6}{'steps':>7}{'d<=5':>6}{'fr d<=5':>8}{'n_eff':>6}{'95% CI':>15}"
        if wide
        else ""
    )
    return (
        f"{'network':<{NAME}}{'n':>5}{'n_eff':>6}{'last ep':>8}{'95% CI':>10}"
        f"{'frozen':>7}{'95% CI':>10}{'d':>6}{extra}"
    )


def _line(row: dict, wide: bool) -> str:
    last, frozen, d = row["reached_last"], row["frozen_reached"], row["distance"]
    extra = ""
    if wide:
        steps = row["steps_last"]
        fast = f"{steps['median']:>7.0f}" if steps else f"{'-':>7}"
        extra = (
            f"{row['reached_first']:>6.0%}{row['reached_ever']:>6.0%}{fast}"
            f"{row['near_last']:>6.0%}{row['frozen_near']:>8.0%}"
            f"{d['n_effective']:>6.0f}{interval(*d['interval']):>15}"
        )
    return (
        f"{row['network']:<{NAME}}{row['states']:>5}{last['n_effective']:>6.0f}"
        f"{last['share']:>8.0%}{percents(*last['interval']):>10}"
        f"{frozen['share']:>7.0%}{percents(*frozen['interval']):>10}"
        f"{distance_text(d['median']):>6}{extra}"
    )


def percents(low: float, high: float) -> str:
    """A share's interval in whole percent, as [low,high].

    >>> percents(0.0, 0.034), percents(0.158, 1.0)
    ('[0,3]', '[16,100]')
    """
    return f"[{100 * low:.0f},{100 * high:.0f}]"


def distance_text(d: float) -> str:
    """A distance with one decimal, none from 1,000 on.

    >>> distance_text(26.25), distance_text(1234.5)
    ('26.2', '1234')
    """
    return f"{d:.0f}" if d >= 1000 else f"{d:.1f}"


def interval(low: float, high: float) -> str:
    """[low, high] with one decimal, or none past 1,000.

    >>> interval(1.25, 3), interval(12.5, 1234.5)
    ('[1.2, 3.0]', '[12, 1234]')
    """
    if high >= 1000:
        return f"[{low:.0f}, {high:.0f}]"
    return f"[{low:.1f}, {high:.1f}]"


def _bound_line(document: dict, wide: bool) -> str:
    bound = document["bound"]
    every = "100%" if bound["reached_in_episode"] else "-"
    frozen = "100%" if bound["reached_frozen"] else "-"
    extra = f"{every:>6}{every:>6}" if wide else ""
    line = f"{'perfect controller (bound)':<{NAME}}{'':>11}{every:>8}{'':>10}{frozen:>7}"
    return line + (f"{'':>16}{extra}" if wide else "")


def _control_note(document: dict) -> list[str]:
    control, spent = document["control"], document["budget"]
    first = control["first_episode"]
    told = f"episode {first:,}" if first else "none"
    lines = [
        f"Control: {control['episodes']:,} episodes (its last one shown), "
        f"{spent['ratio']:g} times the ASN's learning",
        f"steps ({spent['control_steps']:,} against {spent['steps']:,}), on the first "
        f"{len(control['runs'])} states; the first episode any",
        f"of its runs got round in: {told}. Its 27 moves held up to 10 steps were chosen",
        "after a control of the 7 single-joint moves failed (tuning). Beside it, on its",
        "states: Q's budget = the ASN for as many episodes; Q's table = the ASN with",
        "the control's boxes (10 units per joint, conjunctive) as its inputs, the",
        f"ASN's episodes, in {', '.join(TABLE_ARITHMETICS)} only. Episode-runs in the region:",
    ]
    counted = [*document["control_rows"], control]
    told_runs = [
        f"{row['network']}{'' if row['arithmetic'] is None else ', ' + row['arithmetic']} "
        f"{row['reached_runs'][0]:,}/{row['reached_runs'][1]:,}"
        for row in counted
    ]
    return lines + _wrapped_list(told_runs)


def _wrapped_list(items: list[str]) -> list[str]:
    """Items joined by "; " in lines of at most 80 columns."""
    lines, line = [], ""
    for item in items:
        joined = f"{line}; {item}" if line else item
        if len(joined) > 79 and line:
            lines.append(line + ";")
            line = item
        else:
            line = joined
    return lines + [line + "."]


def _legend(document: dict) -> list[str]:
    fewest = ", ".join(str(s) for s in document["bound"]["steps"])
    detour = document["detour"]
    return [
        "",
        "n: states; last ep: share in the region at some step of the last episode;",
        f"frozen: of the noise-free runs ({document['frozen_steps']} steps at C 0 STD 0 from "
        "each start); d: their",
        "median distance left; CI: Clopper-Pearson at n_eff, the states' effective",
        "number along RND's cycle (n_eff: the last episode's share's; --wide: d's).",
        f"1982 rows: R = POLD - P; detour: +{GOAL_PAYOFF} within {detour['goal_radius']} of "
        f"the goal, -{detour['step_cost']} a step,",
        f"ACE gamma {detour['gamma'] / 100:g}. Bound: the fewest steps round the wall into "
        "the region:",
        f"{fewest}.",
    ]


COUNT = 256  # a sample: both arithmetics of 11 networks, the control and its rows

EXPERIMENT = Experiment(
    "layers",
    "the obstacle, one layer and two",
    "the obstacle task with one and two layers",
    run,
    format_table,
    "layers_figures",
    defaults={
        "count": COUNT,
        "arithmetic": "fixed",  # the page's; `asn experiment layers` alone runs both
        "episodes": EPISODES,
        "episode_steps": EPISODE_STEPS,
    },
    quick={"count": 8, "episodes": 4, "control_episodes": QUICK_CONTROL_EPISODES},
)
