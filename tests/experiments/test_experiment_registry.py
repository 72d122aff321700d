"""The experiment registry drives `asn experiment NAME --help`, the list of
`asn experiment`, and `asn report --quick`: every record, and nothing else."""

import dataclasses
import importlib
import json
import shlex
from concurrent.futures import Executor, Future

import pytest

from asn.census import Session
from asn.commands import experiment, report
from asn.commands.parser import Parser
from asn.experiments import Experiment, actuator, arithmetic, critic, representation
from asn.experiments.registry import EXPERIMENTS, named

NAMES = [record.name for record in EXPERIMENTS]

TINY = {
    "goal": {"count": 1, "train_steps": 20},
    "representation": {"count": 1},
    "critic": {"count": 1},
    "actuator": {"count": 1},
    "arithmetic": {"count": 1},
    "layers": {"count": 1, "episodes": 1, "episode_steps": 20, "control_episodes": 2},
    "pole": {"runs": 1, "trials": 2, "cap": 50},
    "gantry": {"count": 1, "settle": 0.1, "learn_steps": "10,20", "frozen_steps": 8},
}
"""Sizes smaller than --quick's, each a size of the record."""


def test_an_experiment_runs_here_unless_it_says_why_not():
    record = Experiment("x", "the x", "what x measures", dict, str)
    assert record.available() == "" and record.figures == "" and record.sizes(True) == {}


def test_the_registry_is_every_library_module_with_a_record_once():
    assert len(set(NAMES)) == len(NAMES) == 8
    for record in EXPERIMENTS:
        module = importlib.import_module(f"asn.experiments.{record.name}")
        assert module.EXPERIMENT is record and isinstance(record, Experiment)
        assert named(record.name) is record
    assert named("nonesuch") is None


@pytest.mark.parametrize("record", EXPERIMENTS, ids=NAMES)
def test_each_record_is_complete(record):
    assert record.title and record.about and record.defaults and record.quick
    assert set(record.defaults) | set(record.quick) >= set(TINY[record.name])
    assert record.sizes(True) == {**record.defaults, **record.quick}
    assert record.sizes() == record.sizes(False) == dict(record.defaults) != record.sizes(True)
    assert isinstance(record.available(), str)
    with pytest.raises(dataclasses.FrozenInstanceError):
        record.name = "other"  # type: ignore[misc]
    if record.figures:
        pytest.importorskip("matplotlib")
        from asn import plots

        assert record.figures in plots.__all__ and callable(getattr(plots, record.figures))


@pytest.mark.parametrize("record", EXPERIMENTS, ids=NAMES)
def test_experiment_name_help_is_the_records(record, capsys):
    with pytest.raises(SystemExit) as done:
        experiment.main([record.name, "--help"])
    assert done.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith(f"usage: asn experiment {record.name} ")
    assert record.about in " ".join(out.split())
    for key in {**record.defaults, **record.quick}:
        assert f"--{key.replace('_', '-')}" in out


@pytest.mark.parametrize("record", EXPERIMENTS, ids=NAMES)
@pytest.mark.parametrize("quick", [False, True])
def test_each_sections_command_line_is_one_its_command_takes(record, quick):
    section = report.section(record, quick)
    words = shlex.split(section.command)
    assert words[:3] == ["asn", "experiment", record.name]
    parser = Parser(prog=f"asn experiment {record.name}")
    importlib.import_module(f"asn.commands.experiments.{record.name}").add_arguments(parser)
    args = vars(parser.parse_args(words[3:]))
    for key, value in record.sizes(quick).items():
        told = args["count" if key == "runs" else key]
        assert _written(told) == str(value)


def _written(value) -> str:
    """A parsed option as its command line writes it (a list as N,N)."""
    if isinstance(value, (list, tuple)):
        return ",".join(str(v) for v in value)
    return str(value)


def test_the_list_of_experiment_is_the_registrys(capsys):
    assert experiment.main(["--help"]) == 0
    lines = capsys.readouterr().out.splitlines()[2:]
    assert lines == [f"  {e.name:<15} {e.about}" for e in EXPERIMENTS]
    assert experiment.main(["nonesuch"]) == 2
    assert capsys.readouterr().err == (
        f"asn experiment: unknown experiment 'nonesuch' (one of {', '.join(NAMES)})\n"
    )


def test_the_report_has_a_section_per_record_in_its_order():
    assert [s.name for s in report.build_sections(True)] == NAMES
    assert [s.title for s in report.build_sections(False)] == [e.title for e in EXPERIMENTS]


@pytest.fixture(scope="module")
def quick_report(tmp_path_factory):
    """`asn report --quick` once, every record at its TINY sizes (side by side)."""
    return _quick_report(tmp_path_factory)


@pytest.fixture(scope="module")
def in_order_report(tmp_path_factory):
    """The same, each section after the other."""
    return _quick_report(tmp_path_factory, "--in-order")


def _quick_report(tmp_path_factory, *extra):
    pytest.importorskip("matplotlib")
    patch = pytest.MonkeyPatch()
    tiny = tuple(dataclasses.replace(e, quick=TINY[e.name]) for e in EXPERIMENTS)
    patch.setattr(report, "EXPERIMENTS", tiny)
    patch.setattr(report, "RECORDS", {e.name: e for e in tiny})
    for module in (actuator, arithmetic, critic, representation):
        patch.setattr(module, "SESSION", Session(learn_steps=(10, 20), frozen_steps=8))
        patch.setattr(module, "CURVE_EVERY", 10)
    out = tmp_path_factory.mktemp("report") / "new" / "report"
    import contextlib
    import io

    told, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(told), contextlib.redirect_stderr(err):
        status = report.main(["--out", str(out), "--quick", "--no-progress", *extra])
    patch.undo()
    return status, out, told.getvalue(), err.getvalue(), (out / "report.md").read_text()


def test_the_quick_report_runs(quick_report):
    status, out, told, err, text = quick_report
    assert status == 0 and err == ""
    assert text.startswith("# The laboratory's answers")
    assert "- command: `asn report --out " in text and "- **quick run**" in text
    assert told.endswith(f"wrote {out / 'report.md'}\n")
    assert [line[3:].split(":")[0] for line in text.splitlines() if line.startswith("## ")] == NAMES


def _timeless(text: str) -> list[str]:
    """The page's lines, its times taken out."""
    import re

    lines = text.splitlines()
    return [
        "- total time"
        if line.startswith("- total time: ")
        else re.sub(r"^Time: .*? s\. ", "", line)
        for line in lines
    ]


def test_side_by_side_and_in_order_the_page_is_the_same_but_for_its_times(
    quick_report, in_order_report
):
    (status, out, told, err, text), (again, other, told_again, err_again, in_order) = (
        quick_report,
        in_order_report,
    )
    assert status == again == 0 and err == err_again == ""
    assert _timeless(text.replace(str(out), "OUT")) == _timeless(
        in_order.replace(str(other), "OUT")
    )
    assert told.replace(str(out), "OUT") == told_again.replace(str(other), "OUT")
    assert "(the sections side by side, each timed on its own clock)" in text
    assert "side by side" not in in_order
    for record in EXPERIMENTS:
        if not record.available():
            name = f"{record.name}.json"
            assert (out / name).read_text() == (other / name).read_text()


@pytest.mark.parametrize("record", EXPERIMENTS, ids=NAMES)
def test_the_quick_report_has_the_records_section(record, quick_report):
    _, out, told, _, text = quick_report
    heading = f"## {record.name}: {record.title}\n"
    assert heading in text
    body = text.split(heading)[1].split("\n## ")[0]
    if record.available():
        assert f"Not run: {record.available()}." in body
        return
    document = json.loads((out / f"{record.name}.json").read_text())
    assert f"wrote {out / (record.name + '.json')}\n" in told
    assert record.table(document).rstrip("\n") in body
    command = report._command(record.name, {**record.defaults, **TINY[record.name]})
    assert f"Reproduce: `{command}`" in body
    if record.figures:
        from asn import plots

        for name in getattr(plots, record.figures)(document):
            assert (out / name).stat().st_size > 0 and f"![{name}]({name})" in body
            assert f"wrote {out / name}\n" in told
    else:
        assert "![" not in body


def test_the_gantrys_sizes_reach_its_session(quick_report):
    _, out, _, _, _ = quick_report
    if named("gantry").available():
        pytest.skip(named("gantry").available())
    document = json.loads((out / "gantry.json").read_text())
    assert [entry["settle"] for entry in document["gantry"]] == [0.1]
    assert document["rnds"] == [45974] and document["session"]["learn_steps"] == [10, 20]
    assert document["session"]["frozen_steps"] == 8


def test_the_gantry_without_its_module_says_what_to_install(monkeypatch):
    import sys

    from asn.experiments import gantry

    monkeypatch.setitem(sys.modules, "asn.plants.gantry", None)
    assert gantry.available() == "MuJoCo is not installed (pip install 'asn[gantry]')"


class _Inline(Executor):
    """An executor that runs each task as it is submitted, counting them."""

    def __init__(self):
        self.submitted = 0

    def submit(self, fn, /, *args, **kwargs):
        self.submitted += 1
        future = Future()
        future.set_result(fn(*args, **kwargs))
        return future


def test_a_section_runs_on_the_reports_executor_where_its_run_takes_one(monkeypatch):
    monkeypatch.setattr(arithmetic, "SESSION", Session(learn_steps=(10, 20), frozen_steps=8))
    monkeypatch.setattr(arithmetic, "CURVE_EVERY", 10)
    executor = _Inline()
    record = dataclasses.replace(arithmetic.EXPERIMENT, quick={"count": 2})
    document = report.section(record, True, executor).run()
    assert executor.submitted == 2 and document["states"] == 2  # a task per arithmetic
    pole = dataclasses.replace(named("pole"), quick=TINY["pole"])
    assert report.section(pole, True, executor).run()["runs"] == 1 and executor.submitted == 2
