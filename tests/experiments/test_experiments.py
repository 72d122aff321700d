"""The experiments of "Beyond 1982": library figures against scalar runs and
the census, the commands' tables, reruns, executors, JSON and refusals."""

import json
import math

import numpy as np
import pytest

from asn import Machine
from asn.census import FROZEN_STARTS, TAIL, Session, census
from asn.commands.experiment import main as experiment_main
from asn.core.config import Config
from asn.experiments import actuator, arithmetic, common, goal, representation

OFF_CENTRE = (40, -30, 20)

STATES = [45974, 0, 12345, 65535]


def scalar_goal_run(rnd, network, train_steps, every, tests):
    """The goal experiment's method on one scalar Machine."""
    m = Machine(rnd, c=100, std=200, goal_inputs=(network == "goal inputs"))
    m.r = 13
    m.move_to(10, 10, 10)
    m.init()
    if network == "1982, one goal":
        m.steps(train_steps)
    else:
        for phase, done in enumerate(range(0, train_steps, every)):
            m.set_goal(*goal.goals_for([rnd], 0, phase)[0].tolist())
            m.eval()
            m.traces()
            m.steps(min(every, train_steps - done))
    m.c, m.std = 0, 0
    final = []
    for j in range(tests):
        g = goal.goals_for([rnd], 1, j)[0].tolist()
        m.move_to(*FROZEN_STARTS[j % 5])
        m.set_goal(*g)
        m.eval()
        m.traces()
        m.steps(goal.TEST_STEPS)
        final.append(math.dist(m.position, g))
    return final


# -- the library ---------------------------------------------------------------


@pytest.mark.parametrize("network", goal.NETWORKS)
def test_goal_networks_equal_scalar_machines(network):
    got = goal.run_networks(STATES, network, train_steps=130, every=40, tests=3)
    for k, rnd in enumerate(STATES):
        want = scalar_goal_run(rnd, network, 130, 40, 3)
        assert got["distance"][:, k].tolist() == pytest.approx(want, abs=1e-12)


def test_goals_depend_on_the_state_alone():
    table = goal.goals_for(np.arange(65536), 0, 2)
    assert table.min() == -40 and table.max() == 40
    assert (goal.goals_for([7, 3], 0, 2) == table[[7, 3]]).all()
    assert not (goal.goals_for([7], 0, 2) == goal.goals_for([7], 1, 2)).all()
    assert not (goal.goals_for([7], 0, 2) == goal.goals_for([7], 0, 3)).all()


def test_increment_session_matches_the_census():
    """The 1982 row is the census's session: the same payoffs, independently run."""
    states = [45974, 9, 30000]
    mine = common.sessions([Config()], states, workers=1)[0]
    theirs = census(states, workers=1)
    assert mine["distance"].tolist() == np.sqrt(theirs["payoff"]).tolist()
    assert mine["frozen_distance"].tolist() == np.sqrt(theirs["frozen_payoff"]).tolist()
    assert mine["frozen_period"].tolist() == theirs["frozen_period"].tolist()
    assert mine["frozen_end"].tolist() == theirs["frozen_end"].tolist()
    default = common.run_session(states)  # Config(), goal 0 0 0, no curve
    assert sorted(default) == sorted(mine) and "curve" not in default
    assert all(default[k].tolist() == mine[k].tolist() for k in mine)


def test_results_do_not_depend_on_chunks_or_executor():
    states = common.states(8)
    one = common.sessions([Config()], states, workers=1, curve_every=100)[0]
    many = common.sessions([Config()], states, workers=2, chunk=3, curve_every=100)[0]
    for name in one:
        assert one[name].tolist() == many[name].tolist(), name


def test_off_centre_goal_is_the_goal_of_the_session():
    result = common.run_session([45974], goal=OFF_CENTRE)
    m = Machine(45974)
    m.r = 13
    m.move_to(10, 10, 10)
    m.init()
    m.set_goal(*OFF_CENTRE)
    m.eval()
    m.traces()
    m.steps(1000)
    assert result["distance"][0, 0] == math.dist(m.position, OFF_CENTRE)


@pytest.mark.parametrize(
    "values, want",
    [
        ([1, 2, 3, 4, 10], {"q25": 2.0, "median": 3.0, "q75": 4.0, "mean": 4.0}),
        ([5], {"q25": 5.0, "median": 5.0, "q75": 5.0, "mean": 5.0}),
    ],
)
def test_summary(values, want):
    assert common.summary(values) == want


@pytest.mark.parametrize(
    "periods, want",
    [
        ([1, 1, 2, 0], (0.5, 0.25, 0.0, 0.25)),
        ([3, 7, 1, 1], (0.5, 0.0, 0.5, 0.0)),
    ],
)
def test_outcomes(periods, want):
    got = common.outcomes(periods)
    assert (got["stopped"], got["oscillating"], got["cycle"], got["unsettled"]) == want


def test_options_of_names_only_what_differs_from_1982():
    assert common.options_of(Config()) == {}
    assert common.options_of(Config(actuator="velocity", boxes=5)) == {"actuator": "velocity"}


def test_every_configuration_is_run_and_an_engine_error_reaches_the_caller(monkeypatch):
    def refuse(*args, **options):
        raise TypeError("unexpected keyword")

    monkeypatch.setattr(common, "Batch", refuse)
    with pytest.raises(TypeError):
        common.make_batch([1], Config(arithmetic="float"))
    with pytest.raises(TypeError):
        common.make_batch([1], Config())


def test_goal_run_refuses_non_positive_lengths():
    with pytest.raises(ValueError, match="positive"):
        goal.run(2, every=0)
    with pytest.raises(ValueError, match="network must be one of"):
        goal.network_config("two goals")


# -- the commands ----------------------------------------------------------------

COMMANDS = {
    "goal": (["--train-steps", "120", "--every", "40", "--tests", "2"], 3 + 3),
    "actuator": ([], 2 + 4),
    "arithmetic": ([], 2 + 2),
    "representation": ([], 2 + 2 * len(representation.ENCODINGS) - 1),
}


def _shorten(patch):
    """The commands' tests run a short session (the library's are full)."""
    for module in (actuator, arithmetic):
        patch.setattr(module, "SESSION", Session(learn_steps=(20, 40), frozen_steps=10))
        patch.setattr(module, "CURVE_EVERY", 10)
    patch.setattr(representation, "SESSION", Session(learn_steps=(10, 20, 40), frozen_steps=10))
    patch.setattr(representation, "CURVE_EVERY", 10)


def _quiet(name, extra):
    """The command on 3 states, one worker: (status, stdout, stderr)."""
    import contextlib
    import io

    argv = [name, "--count", "3", "--workers", "1", "--no-progress", *COMMANDS[name][0], *extra]
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = experiment_main(argv)
    return status, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def command_runs(tmp_path_factory):
    """Each command's runs, once per module: plain; again with --json FILE (the
    rerun: its table, then the line for the file, written over an old one);
    and with --json alone (the document on stdout)."""
    done = {}

    def runs(name):
        if name not in done:
            path = tmp_path_factory.mktemp(name) / "out.json"
            path.write_text("old")
            with pytest.MonkeyPatch.context() as patch:
                _shorten(patch)
                done[name] = (_quiet(name, []), _quiet(name, ["--json", str(path)]), path)
                done[name] += (_quiet(name, ["--json"]),)
        return done[name]

    return runs


@pytest.mark.parametrize("name", COMMANDS)
def test_each_command_prints_its_table_and_a_rerun_agrees(name, command_runs):
    (status, first, err), (again, told, err_again), path, _ = command_runs(name)
    assert status == again == 0 and err == err_again == ""
    lines = first.splitlines()
    rows = COMMANDS[name][1]
    assert len(lines) >= rows  # a title, a header and a line per row at least
    assert max(len(line) for line in lines) <= 80
    assert "3 RND states" in lines[0]
    assert told == first + f"wrote {path}\n"  # the rerun's table, then the file's line


@pytest.mark.parametrize("name", COMMANDS)
def test_json_is_written_whole_and_alone(name, command_runs):
    _, (status, _, _), path, (alone, stdout_json, err) = command_runs(name)
    assert status == alone == 0 and err == ""
    document = json.loads(path.read_text())
    assert document["experiment"] == name and document["states"] == 3
    assert [p.name for p in path.parent.iterdir()] == ["out.json"]  # no temporary left
    assert json.loads(stdout_json) == document


def test_the_executor_does_not_change_the_figures(command_runs, monkeypatch, capsys):
    (_, one, _), *_ = command_runs("actuator")
    _shorten(monkeypatch)
    experiment_main(["actuator", "--count", "3", "--workers", "2", "--chunk", "1", "--no-progress"])
    assert capsys.readouterr().out == one


@pytest.mark.parametrize(
    "argv, message",
    [
        (["goal", "--count", "0"], "argument --count: must be 1..65536"),
        (["goal", "--every", "-3"], "argument --every: must be a positive integer"),
        (["goal", "--tests", "101"], "argument --tests: must be 1..100"),
        (["actuator", "--workers", "0"], "argument --workers"),
        (["representation", "--bogus"], "unrecognized arguments: --bogus"),
        (["arithmetic", "--json", "/dev/null/folder/x.json", "--count", "1"], "cannot make the folder"),
        (["actuator", "--plot", "/dev/null/folder", "--count", "1"], "Not a directory"),
        (["nonesuch"], "unknown experiment 'nonesuch'"),
    ],
)
def test_bad_arguments_are_one_line(argv, message, capsys):
    try:
        status = experiment_main(argv)
    except SystemExit as exit:  # argparse's usage errors
        status = exit.code
    _, err = capsys.readouterr()
    assert status == 2
    assert err.count("\n") == 1 and message in err
    assert err.startswith("asn experiment")


def test_progress_counts_machine_steps_to_the_total():
    told = []
    common.sessions(
        [Config()],
        [1, 2, 3],
        session=Session(learn_steps=(9,), frozen_steps=8),
        workers=1,
        chunk=2,
        progress=lambda done, total: told.append((done, total)),
    )
    total = 3 * (9 + 5 * 8)
    assert told == [(2 * 49, total), (total, total)]


def test_states_are_all_or_a_spread_sample():
    assert common.states().tolist() == list(range(65536))
    assert 45974 in common.states(5).tolist() and len(common.states(5)) == 5


@pytest.mark.parametrize(
    "chunk, sizes", [(None, [3000]), (1000, [1000, 1000, 1000]), (1, [1] * 3000)]
)
def test_chunks(chunk, sizes):
    assert [len(c) for c in common.chunks(np.arange(3000), chunk)] == sizes
    assert [len(c) for c in common.chunks(np.arange(5000))] == [4096, 904]  # the census's default


def test_chunks_and_workers_refuse_less_than_one():
    with pytest.raises(ValueError, match="chunk must be at least 1"):
        common.chunks(np.arange(3), 0)
    with pytest.raises(ValueError, match="workers must be at least 1"):
        common.run_tasks([], workers=0)


def test_tasks_go_to_the_executor_given():
    from concurrent.futures import ThreadPoolExecutor

    class Counting(ThreadPoolExecutor):
        submitted = 0

        def submit(self, *args, **kwargs):
            Counting.submitted += 1
            return super().submit(*args, **kwargs)

    session = Session(learn_steps=(9,), frozen_steps=8)
    told = []
    with Counting(2) as pool:
        there = common.sessions(
            [Config()],
            [1, 2, 3],
            session=session,
            chunk=1,
            executor=pool,
            progress=lambda d, t: told.append(t - d),
        )[0]
    here = common.sessions([Config()], [1, 2, 3], session=session, workers=1)[0]
    pooled = common.sessions([Config()], [1, 2, 3], session=session, chunk=2)[0]
    assert Counting.submitted == 3 and sorted(told, reverse=True) == [98, 49, 0]
    assert all(pooled[k].tolist() == here[k].tolist() for k in here)
    assert all(there[k].tolist() == here[k].tolist() for k in here)


# -- public names, documented sessions, the goal at its smallest lengths -----------------
# The goal, actuator, representation and arithmetic experiments: their
# public names, their documented sessions, and the goal experiment at its
# smallest lengths and on states given as a plain tuple, against scalar
# Machines typed word by word (the goals drawn from the seeded generator
# itself, not through asn.experiments.goal).

# -- public names and documented sessions --------------------------------------------

# Appendix A's session: from 10 10 10 with R 13, C 100, STD 200, checkpoints
# 1,000 and 2,000, five frozen runs of 100 steps from the results table's starts;
# the representation experiment's checkpoints 250, 1,000 and 2,000 (README,
# "representation").
APPENDIX = {
    "start": [10, 10, 10],
    "learn_steps": [1000, 2000],
    "c": 100,
    "std": 200,
    "frozen_starts": [[50, 20, -70], [-80, 5, -65], [10, 70, -55], [60, 60, 60], [70, -2, -55]],
    "frozen_steps": 100,
    "r": 13,
}


@pytest.mark.parametrize(
    "module, learn_steps",
    [(actuator, [1000, 2000]), (arithmetic, [1000, 2000]), (representation, [250, 1000, 2000])],
)
def test_each_session_is_the_documented_one(module, learn_steps):
    assert module.SESSION.as_dict() == {**APPENDIX, "learn_steps": learn_steps}


@pytest.mark.parametrize("module", [actuator, arithmetic, representation])
def test_the_curve_lands_on_every_checkpoint(module):
    # learning restarts its count at each checkpoint, so the curve is one
    # point every CURVE_EVERY steps from INIT only if CURVE_EVERY divides them all
    every = module.CURVE_EVERY
    assert every > 0
    assert [n % every for n in module.SESSION.learn_steps] == [0] * len(module.SESSION.learn_steps)


# -- the goal experiment, scalar ------------------------------------------------------------


def seeded_goal(rnd, what, phase):
    """Machine `rnd`'s goal: row `rnd` of 65,536 draws of -40..40 seeded (1982, what, phase)."""
    rows = np.random.default_rng([1982, what, phase]).integers(-40, 41, size=(65536, 3))
    return rows[rnd].tolist()


def last_period(tail):
    for k in range(1, len(tail)):
        if tail[-1 - k] == tail[-1]:
            return k
    return 0


def scalar_goal(rnd, network, train_steps, every, tests):
    """(final distance, start distance, period) of each test, as the words are typed."""
    m = Machine(rnd, c=100, std=200, goal_inputs=(network == "goal inputs"))
    m.r = 13
    m.move_to(10, 10, 10)
    m.init()
    done, phase = 0, 0
    while done < train_steps:
        if network != "1982, one goal":
            m.set_goal(*seeded_goal(rnd, 0, phase))
            m.eval()
            m.traces()
        n = train_steps - done if network == "1982, one goal" else min(every, train_steps - done)
        m.steps(n)
        done, phase = done + n, phase + 1
    m.c, m.std = 0, 0
    out = []
    for j in range(tests):
        g = seeded_goal(rnd, 1, j)
        start = FROZEN_STARTS[j % 5]
        m.move_to(*start)
        m.set_goal(*g)
        m.eval()
        m.traces()
        m.steps(200 - TAIL)
        tail = []
        for _ in range(TAIL):
            m.steps(1)
            tail.append(tuple(m.position))
        out.append((math.dist(tail[-1], g), math.dist(start, g), last_period(tail)))
    return out


@pytest.mark.parametrize("network", goal.NETWORKS)
def test_run_networks_takes_a_tuple_of_states(network):
    got = goal.run_networks((45974, 7), network, train_steps=30, every=12, tests=2)
    assert isinstance(got["rnd"], np.ndarray) and got["rnd"].dtype == np.int64
    assert got["rnd"].tolist() == [45974, 7]
    want = [scalar_goal(rnd, network, 30, 12, 2) for rnd in (45974, 7)]
    assert got["distance"].T.tolist() == [[t[0] for t in w] for w in want]
    assert got["start_distance"].T.tolist() == [[t[1] for t in w] for w in want]
    assert got["period"].T.tolist() == [[t[2] for t in w] for w in want]


def test_goal_run_of_one_step_one_phase_one_test():
    # the smallest lengths run=1 accepts: one learning step, moved every step, one test
    document = goal.run(1, train_steps=1, every=1, tests=1, workers=1, arithmetic="fixed")
    assert (document["train_steps"], document["every"], document["tests"]) == (1, 1, 1)
    rnd = 45974  # the one state of a sample of 1
    assert document["states"] == 1
    for row in document["rows"]:
        [(final, first, p)] = scalar_goal(rnd, row["network"], 1, 1, 1)
        assert row["distance"]["median"] == final
        assert row["within_5"] == float(final <= 5)
        assert row["closer"] == float(final < first)
        assert row["frozen"]["stopped"] == float(p == 1)
    assert document["start_distance"]["median"] == math.dist(
        FROZEN_STARTS[0], seeded_goal(rnd, 1, 0)
    )
