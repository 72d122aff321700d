"""`asn report`: the sections run in turn and timed, the page they make,
the command lines they carry (the command itself on a tiny configuration:
tests/experiments/test_experiment_registry.py)."""

import pytest

from asn.commands import report as command
from asn.experiments.report import Outcome, Section, page, run_sections


def _section(name, run, skip=""):
    return Section(name, f"the {name}", run, lambda d: f"{name}: {d['n']}\n", f"asn x {name}", skip)


def _boom():
    raise ValueError("no such thing")


def test_sections_run_in_turn_timed_skipped_and_failed():
    clock = iter([0.0, 2.5, 10.0, 10.25]).__next__
    told = []
    outcomes = run_sections(
        [
            _section("a", lambda: {"n": 1}),
            _section("b", lambda: {"n": 2}, skip="MuJoCo is not installed"),
            _section("c", _boom),
        ],
        clock=clock,
        progress=lambda done, total: told.append((done, total)),
    )
    assert [(o.table, o.seconds, o.skipped, o.failed) for o in outcomes] == [
        ("a: 1\n", 2.5, "", ""),
        ("", 0.0, "MuJoCo is not installed", ""),
        ("", 0.25, "", "ValueError: no such thing"),
    ]
    assert outcomes[0].document == {"n": 1} and outcomes[2].document is None
    assert told == [(1, 3), (2, 3), (3, 3)]


def test_the_page():
    a = _section("a", lambda: {"n": 1})
    outcomes = [
        Outcome(a, {"n": 1}, "a: 1\n", 75.0, figures=["a.png"]),
        Outcome(_section("b", None), skipped="MuJoCo is not installed"),
        Outcome(_section("c", None), seconds=1.0, failed="ValueError: no"),
    ]
    text = page(outcomes, command_line="asn report --out r --quick", version="9.9", quick=True)
    assert text == (
        "# The laboratory's answers: every experiment of Beyond 1982\n"
        "\n"
        "- command: `asn report --out r --quick`\n"
        "- package version: 9.9\n"
        "- total time: 1 min 16 s\n"
        "- **quick run**: small counts, so the intervals are wide; each section's command"
        " line reproduces it, and without `--quick` each runs at its default size\n"
        "\n"
        "## a: the a\n"
        "\n"
        "```text\n"
        "a: 1\n"
        "```\n"
        "\n"
        "![a.png](a.png)\n"
        "\n"
        "Time: 1 min 15 s. Reproduce: `asn x a`\n"
        "\n"
        "## b: the b\n"
        "\n"
        "Not run: MuJoCo is not installed.\n"
        "\n"
        "## c: the c\n"
        "\n"
        "Failed: ValueError: no\n"
        "\n"
        "Command: `asn x c`\n"
    )
    full = page(outcomes[:1], command_line="asn report --out r", version="9.9", quick=False)
    assert "quick run" not in full and "- total time: 1 min 15 s\n" in full


def test_the_sections_carry_each_experiments_command():
    sections = command.build_sections(True)
    assert sections[0].command == "asn experiment goal --count 16 --train-steps 2000"
    full = command.build_sections(False)
    assert full[0].command == "asn experiment goal --count 4096 --train-steps 10000"
    assert full[3].command == "asn experiment actuator --count 16384"
    assert full[5].command == (  # the arithmetic the page runs, where the command alone runs both
        "asn experiment layers --count 256 --arithmetic fixed --episodes 20 --episode-steps 500"
    )
    assert full[6].command == "asn experiment pole --runs 10 --trials 100 --cap 500000"
    assert sections[7].command == (
        "asn experiment gantry --count 1 --settle 0.1 --learn-steps 100,200 --frozen-steps 20"
    )


def test_a_folder_that_cannot_be_made_is_one_line(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("")
    assert command.main(["--out", str(blocker / "r"), "--quick"]) == 2
    assert (
        capsys.readouterr().err
        == f"asn report: cannot make the folder {blocker / 'r'}: Not a directory\n"
    )


def test_report_is_a_subcommand(capsys):
    from asn.commands import SUBCOMMANDS

    assert SUBCOMMANDS["report"] == "asn.commands.report:main"


def _missing_extra():
    raise ModuleNotFoundError("MuJoCo is not installed (pip install 'asn[gantry]')")


def test_a_missing_extra_skips_its_section_saying_why_and_the_others_run():
    outcomes = run_sections(
        [_section("a", _missing_extra), _section("b", lambda: {"n": 2})],
        clock=iter([10.0, 11.0, 11.0, 13.0]).__next__,
    )
    assert [(o.skipped, o.failed, o.table, o.seconds) for o in outcomes] == [
        ("MuJoCo is not installed (pip install 'asn[gantry]')", "", "", 1.0),
        ("", "", "b: 2\n", 2.0),
    ]
    text = page(outcomes, command_line="c", version="1", quick=False)
    assert "## a: the a\n\nNot run: MuJoCo is not installed (pip install 'asn[gantry]').\n" in text


def test_a_sections_time_is_its_run_not_its_tables():
    ticks = iter([0.0, 2.0, 50.0, 51.0]).__next__

    def table(document):
        ticks()  # formatting the table takes the clock from 2 s to 50 s
        return "t\n"

    section = Section("a", "the a", lambda: {"n": 1}, table, "asn x a")
    (outcome,) = run_sections([section], clock=ticks)
    assert outcome.seconds == 2.0 and outcome.table == "t\n"


def test_a_section_is_timed_from_its_own_start():
    # the clock reads 100 s before the section and 103.5 s after: 3.5 s, not 203.5
    clock = iter([100.0, 103.5]).__next__
    (outcome,) = run_sections([_section("a", lambda: {"n": 1})], clock=clock)
    assert outcome.seconds == 3.5


def test_the_page_carries_its_note():
    text = page([], command_line="asn report", version="1", quick=False, note="gantry skipped")
    assert "- gantry skipped\n" in text and "quick run" not in text
    assert "- gantry" not in page([], command_line="asn report", version="1", quick=False)


@pytest.mark.parametrize(
    "seconds, shown",
    [
        (0.04, "0.0 s"),
        (12.34, "12.3 s"),
        (59.94, "59.9 s"),
        (60, "1 min 00 s"),
        (59.96, "1 min 00 s"),
        (60.4, "1 min 00 s"),
        (60.6, "1 min 01 s"),
        (61, "1 min 01 s"),
        (119.5, "2 min 00 s"),
        (245, "4 min 05 s"),
        (3600, "60 min 00 s"),
    ],
)
def test_durations_on_the_page(seconds, shown):
    a = _section("a", lambda: {"n": 1})
    text = page(
        [Outcome(a, {"n": 1}, "a: 1\n", seconds)], command_line="c", version="1", quick=False
    )
    assert f"- total time: {shown}\n" in text and f"Time: {shown}. Reproduce" in text


# -- side by side ------------------------------------------------------------------------


def _meeting(barrier, n):
    """A section that ends only when the other one waiting on `barrier` has begun."""

    def run():
        barrier.wait()
        return {"n": n}

    return run


def test_side_by_side_the_sections_run_at_once_and_come_back_in_their_order():
    import threading

    def sections(timeout):
        barrier = threading.Barrier(2, timeout=timeout)
        return [
            _section("a", _meeting(barrier, 1)),
            _section("b", lambda: {"n": 2}, skip="MuJoCo is not installed"),
            _section("c", _boom),
            _section("d", _meeting(barrier, 4)),
        ]

    told = []
    outcomes = run_sections(sections(10), progress=lambda *t: told.append(t), side_by_side=True)
    assert [(o.section.name, o.table, o.skipped, o.failed) for o in outcomes] == [
        ("a", "a: 1\n", "", ""),
        ("b", "", "MuJoCo is not installed", ""),
        ("c", "", "", "ValueError: no such thing"),
        ("d", "d: 4\n", "", ""),
    ]
    assert told == [(1, 4), (2, 4), (3, 4), (4, 4)]
    in_turn = run_sections(sections(0.1))  # a waits for d, which has not begun: it fails
    assert in_turn[0].failed.startswith("BrokenBarrierError")


def test_side_by_side_an_unexpected_error_reaches_the_caller():
    def broken():
        raise TypeError("a bug")

    with pytest.raises(TypeError, match="a bug"):
        run_sections([_section("a", lambda: {"n": 1}), _section("b", broken)], side_by_side=True)


def test_the_page_of_sections_side_by_side_gives_the_wall_time():
    outcomes = [Outcome(_section("a", None), {"n": 1}, "a: 1\n", 75.0)]
    text = page(outcomes, command_line="asn report --out r", version="9.9", quick=False, wall=50)
    assert "- total time: 50.0 s (the sections side by side, each timed on its own clock)\n" in (
        text
    )
    assert "Time: 1 min 15 s." in text
