"""The general batch's shapes: how many machines its arguments make, the
checks of MOVE-TO and !GOAL, and a store of weights broadcast to every
machine, each against the Machine the batch's machine k must be."""

import numpy as np
import pytest

from asn import Machine
from asn.batch import Batch

OPTIONS = {"encoder": "boxes", "boxes": 4}
STARTS = [[10, -20, 30], [-40, 50, -60]]


def machine(rnd, start=(0, 0, 0), goal=(0, 0, 0)):
    m = Machine(rnd, **OPTIONS)
    m.set_goal(*goal)
    m.move_to(*start)
    return m


@pytest.mark.parametrize(
    ("rnd", "start", "goal", "n"),
    [
        (7, STARTS, None, 2),  # the count from the starts
        (7, None, STARTS, 2),  # from the goals
        (7, STARTS[0], None, 1),  # all scalars: one machine
        ([7, 8, 9], STARTS[0], STARTS[1], 3),
        (7, STARTS, STARTS[::-1], 2),
    ],
)
def test_the_machine_count_and_each_machine(rnd, start, goal, n):
    b = Batch(rnd, start, goal, **OPTIONS)
    assert len(b) == n
    rnds = np.broadcast_to(rnd, (n,))
    starts = np.broadcast_to(np.zeros(3, int) if start is None else start, (n, 3))
    goals = np.broadcast_to(np.zeros(3, int) if goal is None else goal, (n, 3))
    b.init()
    b.steps(5)
    for k in range(n):
        m = machine(int(rnds[k]), tuple(starts[k]), tuple(goals[k]))
        m.init()
        m.steps(5)
        assert b.position[k].tolist() == list(m.position)
        assert b.goal[k].tolist() == list(m.goal)
        assert (b.weights[k] == m.weights).all()


@pytest.mark.parametrize(
    ("rnd", "start", "goal", "message"),
    [
        ([1, 2, 3], STARTS, None, "disagree on the number of machines: [2, 3]"),
        (7, STARTS, [[0, 0, 0]] * 3, "disagree on the number of machines: [2, 3]"),
        ([[1, 2]], None, None, "scalars or one value per machine"),
        (7, [[STARTS]], None, "start must have shape (3,) or (N, 3)"),
        (7, [1, 2], None, "start must have shape (3,) or (N, 3), got (2,)"),
        (7, None, [1, 2, 3, 4], "goal must have shape (3,) or (N, 3), got (4,)"),
    ],
)
def test_impossible_shapes_are_refused(rnd, start, goal, message):
    with pytest.raises(
        ValueError,
        match=message.replace("(", r"\(")
        .replace(")", r"\)")
        .replace("[", r"\[")
        .replace("]", r"\]"),
    ):
        Batch(rnd, start, goal, **OPTIONS)


@pytest.mark.parametrize("bad", [[1, 2], [[1, 2, 3]] * 3, [[[1, 2, 3]]]])
def test_move_to_and_set_goal_refuse_a_wrong_shape_and_change_nothing(bad):
    b = Batch([1, 2], STARTS, STARTS[::-1], **OPTIONS)
    before = (b.position.copy(), b.goal.copy(), b.payoff.copy())
    with pytest.raises(ValueError, match="must have shape"):
        b.move_to(bad)
    with pytest.raises(ValueError, match="must have shape"):
        b.set_goal(bad)
    after = (b.position, b.goal, b.payoff)
    assert all((x == y).all() for x, y in zip(before, after, strict=True))


def test_move_to_and_set_goal_wrap_as_machine():
    b = Batch([1, 2], (0, 0, 0), **OPTIONS)
    b.set_goal([[40000, 0, -1], [0, 65537, 0]])
    b.move_to([[-40000, 1, 2], [3, 4, 70000]])
    for k, (goal, start) in enumerate(
        [((40000, 0, -1), (-40000, 1, 2)), ((0, 65537, 0), (3, 4, 70000))]
    ):
        m = machine(k + 1, start, goal)
        assert b.goal[k].tolist() == list(m.goal) and b.position[k].tolist() == list(m.position)
        assert b.payoff[k] == m.p
    assert b.goal[0, 0] == 40000 - 65536 and b.position[1, 2] == 70000 - 65536


def test_one_weight_matrix_goes_to_every_machine_wrapped():
    b = Batch([1, 2, 3], STARTS[0], **OPTIONS)
    cells, inputs = b.weights.shape[1:]
    w = np.arange(cells * inputs).reshape(cells, inputs) * 3000 - 20000  # some past a cell
    b.weights = w
    m = machine(1, STARTS[0])
    m.weights = w
    for k in range(3):
        assert (b.weights[k] == m.weights).all()
    assert b.weights.max() < 32768 and (b.weights[0] != w).any()


def test_a_weight_matrix_per_machine():
    b = Batch([1, 2], STARTS[0], **OPTIONS)
    cells, inputs = b.weights.shape[1:]
    w = np.stack([np.full((cells, inputs), 5), np.full((cells, inputs), -5)])
    b.weights = w
    assert (b.weights == w).all()
    with pytest.raises(ValueError):
        b.weights = np.zeros((cells + 1, inputs))


@pytest.mark.parametrize("options", [{}, OPTIONS])
def test_more_rows_than_machines_is_one_line_for_either_batch(options):
    from asn.batch import Batch

    b = Batch([1, 2], STARTS, **options)
    before = b.position.copy()
    with pytest.raises(
        ValueError, match=r"^positions must have shape \(3,\) or \(2, 3\), got \(3, 3\)$"
    ):
        b.move_to([[1, 2, 3]] * 3)
    with pytest.raises(
        ValueError, match=r"^goals must have shape \(3,\) or \(2, 3\), got \(1, 3\)$"
    ):
        b.set_goal([[1, 2, 3]])
    assert (b.position == before).all()


def test_a_chunk_below_one_is_refused():
    with pytest.raises(ValueError, match="^chunk must be at least 1$"):
        Batch([1, 2], STARTS, chunk=0, **OPTIONS)
    assert len(Batch([1, 2], STARTS, chunk=1, **OPTIONS)) == 2


@pytest.mark.parametrize(
    ("options", "shapes"),
    [
        (
            OPTIONS,
            {
                "eligibility": (2, 0, 12),
                "critic_weights": (2, 0),
                "queue": (2, 0),
                "hidden_weights": (2, 0, 12),
                "hidden_x": (2, 0),
            },
        ),
        (
            {**OPTIONS, "trace": 50, "critic": True, "evaluation": "delayed", "delay": 3},
            {
                "eligibility": (2, 3, 12),
                "critic_weights": (2, 12),
                "queue": (2, 3),
                "hidden_weights": (2, 0, 12),
                "hidden_x": (2, 0),
            },
        ),
        (
            {**OPTIONS, "evaluation": "every"},
            {"eligibility": (2, 0, 12), "critic_weights": (2, 0), "queue": (2, 0)},
        ),
        (
            {**OPTIONS, "hidden": 2},
            {"hidden_weights": (2, 2, 12), "hidden_x": (2, 12), "weights": (2, 3, 2)},
        ),
    ],
)
def test_the_learning_and_hidden_arrays_are_there_only_when_configured(options, shapes):
    b = Batch([1, 2], STARTS, **options)
    for name, shape in shapes.items():
        assert getattr(b, name).shape == shape, name


def test_zero_net_zeroes_both_layers_and_the_learned_state():
    options = {**OPTIONS, "trace": 50, "critic": True, "evaluation": "delayed", "delay": 2}
    b = Batch([1, 2], STARTS, **options)
    b.init()
    b.steps(30)
    layered = Batch([1, 2], STARTS, **{**OPTIONS, "hidden": 2})
    layered.init()
    layered.steps(30)
    assert b.weights.any() and b.eligibility.any() and b.critic_weights.any()
    assert layered.hidden_weights.any() and b.nsteps == 30
    for each in (b, layered):
        each.zero_net()
    for name in (
        "weights",
        "x",
        "s",
        "y",
        "eligibility",
        "critic_weights",
        "critic_traces",
        "queue",
    ):
        assert not getattr(b, name).any(), name
    for name in ("hidden_weights", "hidden_x", "hidden_s", "hidden_y", "weights"):
        assert not getattr(layered, name).any(), name
    assert b.nsteps == 0 and (b.position == np.array(b.position)).all()


def test_move_to_leaves_the_arm_at_rest():
    options = {**OPTIONS, "actuator": "velocity"}
    b = Batch([1, 2], STARTS, **options)
    b.init()
    b.steps(10)
    assert b.velocity.any()
    b.move_to(STARTS[0])
    m = Machine(1, **options)
    m.init()
    m.steps(10)
    m.move_to(*STARTS[0])
    assert not b.velocity.any() and list(m.velocity) == [0, 0, 0]


def test_steps_records_nothing_unless_asked():
    b = Batch([1, 2], STARTS, **OPTIONS)
    assert b.steps(4) is None
    out = b.steps(4, every=2)
    assert out["payoff"].shape == (2, 2)


def test_a_per_machine_value_must_be_one_dimensional():
    b = Batch([1, 2], STARTS, **OPTIONS)
    with pytest.raises(
        ValueError, match=r"^expected a scalar or one value per machine, got \(1, 2\)$"
    ):
        b.c = [[1, 2]]
    assert b.c.tolist() == [100, 100]


@pytest.mark.parametrize("options", [{}, OPTIONS])
@pytest.mark.parametrize(
    ("every", "record", "message"),
    [
        (-1, ("payoff",), r"^every must be positive$"),
        (-2, ("payoff",), r"^every must be positive$"),
        (1, ("payoff", "speed"), r"^cannot record \['speed'\]; choose from \("),
    ],
)
def test_a_recording_that_cannot_be_is_refused_before_a_step(options, every, record, message):
    from asn.batch import Batch

    b = Batch([1, 2], STARTS, **options)
    with pytest.raises(ValueError, match=message):
        b.steps(5, every=every, record=record)
    assert b.nsteps == 0 and (b.position == np.array(STARTS)).all()
