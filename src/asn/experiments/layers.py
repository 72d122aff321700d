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
begins with MOVE-TO start e (the starts in turn). In each episode the arm
"gets round" when its distance to the goal first falls to :data:`RADIUS`
or less, and the step of that is "how fast". Then `0 C ! 0 STD !` and
from each start :data:`FROZEN_STEPS` noise-free steps: got round or not,
and the distance left. The networks (:data:`NETWORKS`): one layer (the
1982 network), two layers with H = 4, 8 and 16 hidden elements, one
layer and two (H = 8) with the adaptive critic, and for scale one layer
with no obstacle at all. R is the 1982 immediate reinforcement POLD - P
(for the critic's rows, its R_hat built on that R): a detour is punished
step by step, so nothing here rewards going round except reaching the
goal's neighbourhood by the noise's search, or the critic's prediction.

Under that R no learner goes round: every detour step is punished. The
detour objective (:data:`DETOUR`: the "goal" evaluation, +100 on a step
that ends within :data:`GOAL_RADIUS` of the goal on every joint, -100
outside the workspace, :data:`STEP_COST` = 1 taken off on every other
step) makes a detour pay: the sooner the arm is at the goal, the more it
earns. Its rows run one layer and two, with and without BSA83's ACE of
discount gamma 0.99 (a learner of immediate R cannot see a return).

The positive control (:func:`run_control`): tabular Q-learning on the same
task and objective, over boxes of :data:`Q_BOX` joint units per joint
(centred on the goal), the 27 moves of the increment actuator (each joint
-1, 0 or +1 times STEPSIZE 1, stopped by the wall as the ASN's arm is,
:func:`asn.core.actuators.block`) each held until the box changes or
:data:`Q_HOLD` steps pass; alpha :data:`Q_ALPHA`, epsilon :data:`Q_EPSILON`,
gamma :data:`Q_GAMMA`, Q starting at 0 (optimistic under the step cost),
ties broken at random from the RND state's seed; the same episodes and
frozen (greedy, no learning) runs. Its values are textbook ones, set
before any run. The bound (:func:`perfect_steps`): the fewest steps from
each start to within :data:`RADIUS` of the goal round the wall, by a
breadth-first search over the lattice.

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
from asn.experiments.measures import bootstrap_interval

__all__ = [
    "run",
    "format_table",
    "run_network",
    "network_config",
    "NETWORKS",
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
}
"""Each network's options (asn.core.config.Config); the critic's with its
defaults (asn.core.evaluation: beta 50, gamma 95, critic_trace 80)."""


def network_config(network: str, arithmetic: str = "fixed") -> Config:
    """The configuration of one of :data:`NETWORKS`, in `arithmetic`.

    >>> network_config("two layers, H=8").hidden
    8
    """
    if network not in NETWORKS:
        raise ValueError(
            f"network must be one of {', '.join(map(repr, NETWORKS))}, not {network!r}"
        )
    return Config(**NETWORKS[network], arithmetic=arithmetic)


def run_network(
    rnds,
    network: str,
    episodes: int = EPISODES,
    episode_steps: int = EPISODE_STEPS,
    arithmetic: str = "fixed",
) -> dict:
    """Train and test one network on the task; arrays with the machines last.

    "rnd" (M,); "reached" (E, M) whether episode e got within RADIUS,
    "steps" (E, M) the step it first did (0 if not), "end" (E, M) the
    distance at the episode's end; "frozen_reached", "frozen_distance"
    (S, M) for the noise-free runs from each start.
    """
    rnds = np.asarray(rnds, dtype=np.int64).reshape(-1)
    b = make_batch(rnds, network_config(network, arithmetic), start=STARTS[0])
    reached, steps, end = [], [], []
    for e in range(episodes):
        b.move_to(STARTS[e % len(STARTS)])
        got, first, last = _episode(b, episode_steps)
        reached.append(got)
        steps.append(first)
        end.append(last)
    out = {
        "rnd": rnds.copy(),
        "reached": np.stack(reached),
        "steps": np.stack(steps),
        "end": np.stack(end),
    }
    out.update(_frozen(b))
    return out


def _episode(b, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """n learning steps: reached (M,), first step within RADIUS (0: never), end distance."""
    d = np.sqrt(b.steps(n, every=1, record=("distance2",))["distance2"])
    near = d <= RADIUS
    got = near.any(axis=0)
    first = np.where(got, near.argmax(axis=0) + 1, 0)
    return got, first, d[-1]


def _frozen(b) -> dict:
    b.c = 0
    b.std = 0
    reached, left = [], []
    for start in STARTS:
        b.move_to(start)
        d = np.sqrt(b.steps(FROZEN_STEPS, every=1, record=("distance2",))["distance2"])
        reached.append((d <= RADIUS).any(axis=0))
        left.append(distance(b.position, GOAL))
    return {"frozen_reached": np.stack(reached), "frozen_distance": np.stack(left)}


# -- the positive control: tabular Q-learning on the detour objective ----------------

CONTROL = "Q-learning (control)"
Q_BOX = 10
"""Joint units per box of the control's table (boxes centred on the goal)."""
Q_HOLD = 10
Q_ALPHA = 0.5
Q_EPSILON = 0.1
Q_GAMMA = 0.99
MOVES = tuple((dx, dy, dz) for dx in (-1, 0, 1) for dy in (-1, 0, 1) for dz in (-1, 0, 1))
"""The increment actuator's 27 moves: Y of -1, 0 or +1 per joint (with only
the seven single-joint moves a trial run did not get round in 1,500
episodes; with these 27 it first did at episode 637)."""
CONTROL_EPISODES = 2000
CONTROL_RUNS = 2
"""The control's budget: 200 times the ASN's 10,000 steps, on the first
CONTROL_RUNS states (one run takes seconds in Python)."""
QUICK_CONTROL_EPISODES = 200
"""The control's episodes under `asn report --quick`."""
_SIDE = 2 * (100 + Q_BOX // 2) // Q_BOX + 1


def detour_payoff(position) -> int:
    """The detour objective's R for a step ending at `position` (asn.core.evaluation)."""
    if all(abs(p - g) <= GOAL_RADIUS for p, g in zip(position, GOAL, strict=True)):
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

    def episode(self, steps: int, learn: bool) -> tuple[bool, int, float]:
        """`steps` steps (learning or greedy): reached, the first step within RADIUS, end d."""
        t, first = 0, 0
        while t < steps:
            state = q_box(self.position)
            action = self.choose(state, Q_EPSILON if learn else 0.0)
            ret, discount, held = 0.0, 1.0, 0
            while t < steps and held < Q_HOLD and q_box(self.position) == state:
                ret += discount * self.move(action)
                discount *= Q_GAMMA
                held += 1
                t += 1
                if not first and _distance(self.position) <= RADIUS:
                    first = t
            if learn:
                after = self.q[q_box(self.position)].max()
                target = ret + discount * after
                self.q[state, action] += Q_ALPHA * (target - self.q[state, action])
        return first > 0, first, _distance(self.position)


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

    def episode(self, steps: int, learn: bool) -> tuple[bool, int, float]:
        """As :meth:`QControl.episode`."""
        (lx, hx), (ly, hy), (lz, hz) = OBSTACLE
        gx, gy, gz = GOAL
        x, y, z = self.position
        q, choose, epsilon = self.q, self.choose, Q_EPSILON if learn else 0.0
        near, side, goal = RADIUS * RADIUS, _SIDE, GOAL_RADIUS
        t, first = 0, 0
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
                elif -100 <= x <= 100 and -100 <= y <= 100 and -100 <= z <= 100:
                    ret += discount * -STEP_COST
                else:
                    ret += discount * FAILURE_PAYOFF
                discount *= Q_GAMMA
                t += 1
                if not first and (x - gx) ** 2 + (y - gy) ** 2 + (z - gz) ** 2 <= near:
                    first = t
            if learn:
                row = q[state]
                target = ret + discount * max(q[_box3(x, y, z)])
                row[action] += Q_ALPHA * (target - row[action])
        self.position = (x, y, z)
        return first > 0, first, math.sqrt((x - gx) ** 2 + (y - gy) ** 2 + (z - gz) ** 2)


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
    reached, steps, end, frozen_reached, frozen_distance = [], [], [], [], []
    for rnd in rnds:
        control = kind(int(rnd))
        runs = []
        for e in range(episodes):
            control.position = STARTS[e % len(STARTS)]
            runs.append(control.episode(episode_steps, learn=True))
        reached.append([r[0] for r in runs])
        steps.append([r[1] for r in runs])
        end.append([r[2] for r in runs])
        tests = []
        for start in STARTS:
            control.position = start
            tests.append(control.episode(FROZEN_STEPS, learn=False))
        frozen_reached.append([r[0] for r in tests])
        frozen_distance.append([r[2] for r in tests])
    arrays = (reached, steps, end, frozen_reached, frozen_distance)
    names = ("reached", "steps", "end", "frozen_reached", "frozen_distance")
    out = {
        name: np.array(a).T.reshape(-1, len(rnds)) for name, a in zip(names, arrays, strict=True)
    }
    return {"rnd": rnds.copy(), **out}


# -- the bound: the fewest steps round the wall ---------------------------------------


def perfect_steps(starts=STARTS, low: int = -60, high: int = 100) -> list[int]:
    """The fewest increment steps (each joint -1, 0 or +1) from each start to
    within RADIUS of the goal without entering the wall: a breadth-first
    search over the lattice low..high per joint (-1 if none), ended once
    every start is reached."""
    axis = np.arange(low, high + 1)
    x, y, z = axis[:, None, None], axis[None, :, None], axis[None, None, :]
    wall = np.ones((len(axis),) * 3, bool)
    for coordinate, (lo, hi) in zip((x, y, z), OBSTACLE, strict=True):
        wall &= (lo <= coordinate) & (coordinate <= hi)
    reached = (x - GOAL[0]) ** 2 + (y - GOAL[1]) ** 2 + (z - GOAL[2]) ** 2 <= RADIUS**2
    steps = np.where(reached, 0, -1)
    at = [tuple(p - low for p in start) for start in starts]
    centre = [g - low for g in GOAL]
    n, open_ = 0, ~wall
    while not all(reached[a] for a in at):
        # what step n + 1 reaches lies within RADIUS + n + 1 of the goal on every joint
        near = tuple(
            slice(max(c - int(RADIUS) - n - 1, 0), c + int(RADIUS) + n + 2) for c in centre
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
    :data:`CONTROL_EPISODES`); a JSON-ready document."""
    control_episodes = CONTROL_EPISODES if control_episodes is None else control_episodes
    if episodes < 1 or episode_steps < 1:
        raise ValueError("episodes and episode_steps must be positive")
    if control_episodes < 1:
        raise ValueError("control_episodes must be positive")
    kinds = arithmetics(arithmetic)
    rnds = states(count)
    pieces = chunks(rnds, chunk)
    cost = episodes * episode_steps + len(STARTS) * FROZEN_STEPS
    schedule = (("episodes", episodes), ("episode_steps", episode_steps))
    names = [(name, kind) for kind in kinds for name in NETWORKS]
    tasks = [
        Task(run_network, (("network", name), *schedule, ("arithmetic", kind)), piece, cost)
        for name, kind in names
        for piece in pieces
    ]
    if control:
        runs = rnds[:CONTROL_RUNS]
        spent = control_episodes * episode_steps + len(STARTS) * FROZEN_STEPS
        control_schedule = (("episodes", control_episodes), ("episode_steps", episode_steps))
        tasks += [
            Task(run_control, control_schedule, runs[k : k + 1], spent) for k in range(len(runs))
        ]
    results = run_tasks(tasks, executor, workers, progress)
    n = len(pieces)
    rows = [
        _row(name, merge(results[k * n : (k + 1) * n]), kind)
        for k, (name, kind) in enumerate(names)
    ]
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
        "frozen_steps": FROZEN_STEPS,
        "detour": {**DETOUR, **DETOUR_ACE},
        "bound": _bound(episode_steps),
        "rows": rows,
    }
    if control:
        document["control"] = _control_row(merge(results[len(names) * n :]), control_episodes)
    return document


def _control_row(result: dict, episodes: int) -> dict:
    """The control's row, its budget, its states and the first episode it got round in."""
    got = result["reached"].any(axis=1)
    return {
        **_row(CONTROL, result, None),
        "episodes": episodes,
        "runs": result["rnd"].tolist(),
        "first_episode": int(got.argmax()) + 1 if got.any() else 0,
    }


def _bound(episode_steps: int) -> dict:
    """The perfect controller: its fewest steps from each start, and whether
    an episode (and a frozen run) is long enough for them."""
    fewest = _fewest()
    return {
        "steps": list(fewest),
        "reached_in_episode": all(0 <= s <= episode_steps for s in fewest),
        "reached_frozen": all(0 <= s <= FROZEN_STEPS for s in fewest),
    }


def _row(name: str, result: dict, arithmetic: str | None = "fixed") -> dict:
    reached, steps = result["reached"], result["steps"]
    last = reached[-1]
    fast = steps[-1][last]
    frozen = result["frozen_distance"]
    config = network_config(name) if name in NETWORKS else None
    return {
        "network": name,
        "arithmetic": arithmetic,
        "hidden": config.hidden if config else 0,
        "obstacle": config.obstacle is not None if config else True,
        "built": True,
        "reached_by_episode": reached.mean(axis=1).tolist(),
        "reached_first": float(reached[0].mean()),
        "reached_last": float(last.mean()),
        "reached_last_interval": bootstrap_interval(last, np.mean),
        "reached_ever": float(reached.any(axis=0).mean()),
        "steps_last": summary(fast) if fast.size else None,
        "end_last": summary(result["end"][-1]),
        "distance": summary(frozen),
        "distance_interval": _columns_interval(frozen),
        "frozen_reached": float(result["frozen_reached"].mean()),
    }


def _columns_interval(values: np.ndarray) -> tuple[float, float]:
    """The median's interval, resampling the states (the last axis)."""
    columns = np.arange(values.shape[-1])
    return bootstrap_interval(columns, lambda pick: float(np.median(values[:, pick.astype(int)])))


NAME = 29


def format_table(document: dict, wide: bool = False) -> str:
    """The printed table: per arithmetic, one line per network, the control
    and the bound, in 80 columns (`wide`: first episode, ever, steps, end d too)."""
    box = " ".join(f"{lo}..{hi}" for lo, hi in document["obstacle"])
    lines = [
        f"the obstacle task: {document['states']:,} RND states, wall {box}, goal 0 0 0,",
        f"{document['episodes']} episodes of {document['episode_steps']} learning steps "
        f"from {len(document['starts'])} starts behind it;",
        f"got round = within {document['radius']:g} of the goal",
    ]
    for kind in document["arithmetic"]:
        lines += ["", f"{kind}:", _header(wide)]
        lines += [_line(row, wide) for row in document["rows"] if row["arithmetic"] == kind]
        if "control" in document:
            lines.append(_line(document["control"], wide))
        lines.append(_bound_line(document, wide))
    lines += _legend(document)
    if "control" in document:
        lines += _control_note(document["control"])
    return "\n".join(lines) + "\n"


def _header(wide: bool) -> str:
    extra = f"{'ep 1':>6}{'ever':>6}{'steps':>7}{'end d':>7}" if wide else ""
    return (
        f"{'network':<{NAME}}{extra}{'last ep':>8}{'95% CI':>12}{'frozen':>7}"
        f"{'frozen d':>9}{'95% CI':>15}"
    )


def _line(row: dict, wide: bool) -> str:
    low, high = row["reached_last_interval"]
    shown = f"[{low:.0%},{high:.0%}]"
    d_low, d_high = row["distance_interval"]
    extra = ""
    if wide:
        steps = row["steps_last"]
        fast = f"{steps['median']:>7.0f}" if steps else f"{'-':>7}"
        extra = (
            f"{row['reached_first']:>6.0%}{row['reached_ever']:>6.0%}{fast}"
            f"{row['end_last']['median']:>7.1f}"
        )
    return (
        f"{row['network']:<{NAME}}{extra}{row['reached_last']:>8.0%}{shown:>12}"
        f"{row['frozen_reached']:>7.0%}{row['distance']['median']:>9.1f}"
        f"{interval(d_low, d_high):>15}"
    )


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
    extra = f"{every:>6}{every:>6}{'':>7}{'':>7}" if wide else ""
    return f"{'perfect controller (bound)':<{NAME}}{extra}{every:>8}{'':>12}{frozen:>7}"


def _control_note(control: dict) -> list[str]:
    first = control["first_episode"]
    told = f"episode {first:,}" if first else "none"
    return [
        f"Control: {control['episodes']:,} episodes (its last one shown), on the first "
        f"{len(control['runs'])} states;",
        f"the first episode any of its runs got round in: {told}.",
    ]


def _legend(document: dict) -> list[str]:
    fewest = ", ".join(str(s) for s in document["bound"]["steps"])
    detour = document["detour"]
    return [
        "",
        "last ep: share of states within the radius during the last episode; frozen:",
        f"of the noise-free runs ({document['frozen_steps']} steps at C 0 STD 0 from each "
        "start); frozen d:",
        "their median distance left; CI: 95% bootstrap over the states.",
        f"1982 rows: R = POLD - P; detour: +{GOAL_PAYOFF} within {detour['goal_radius']} of "
        f"the goal, -{detour['step_cost']} a step,",
        f"ACE gamma {detour['gamma'] / 100:g}. Bound: the fewest steps round the wall from "
        "each start:",
        f"{fewest}.",
    ]


COUNT = 256  # a sample: both arithmetics of 10 networks and the control

EXPERIMENT = Experiment(
    "layers",
    "the obstacle, one layer and two",
    "the obstacle task with one and two layers",
    run,
    format_table,
    "layers_figures",
    defaults={"count": COUNT, "episodes": EPISODES, "episode_steps": EPISODE_STEPS},
    quick={"count": 8, "episodes": 4, "control_episodes": QUICK_CONTROL_EPISODES},
)
