"""`asn --help`: the shell's parser's help, naming every option and every subcommand."""

import pytest

from asn.commands import SUBCOMMANDS, main, subcommand_lines, summary
from asn.commands.shell import parser as shell_parser


def _options(parser):
    return [option for action in parser._actions for option in action.option_strings]


@pytest.fixture(scope="module")
def top_help():
    return shell_parser().format_help()


@pytest.mark.parametrize("word", ["help", "--help", "-h"])
def test_asn_help_is_the_shell_parsers_help(word, capsys, top_help):
    assert main([word]) == 0
    assert capsys.readouterr().out == top_help


def test_asn_shell_help_is_the_shells_own_usage(capsys, top_help):
    with pytest.raises(SystemExit) as exit_info:
        main(["shell", "--help"])
    assert exit_info.value.code == 0
    text = capsys.readouterr().out
    assert text == shell_parser("asn shell").format_help()
    assert text.startswith("usage: asn shell [-h] ") and "subcommands (" not in text
    assert _options(shell_parser("asn shell")) == _options(shell_parser())
    assert "asn FILE [options]" in " ".join(text.split())


@pytest.mark.parametrize("option", _options(shell_parser()))
def test_the_help_lists_every_option_of_the_shell(option, top_help):
    assert f" {option}" in top_help


@pytest.mark.parametrize(
    "option",
    ["-i", "--log", "--original", "--blocks", "--plant", "--rnd", "--strict", "--version"],
)
def test_the_options_the_short_usage_hid(option):
    assert option in _options(shell_parser())


@pytest.mark.parametrize("name", list(SUBCOMMANDS) + ["help"])
def test_the_help_gives_every_subcommand_one_entry(name, top_help):
    entries = [line for line in top_help.splitlines() if line.startswith(f"  {name} ")]
    assert len(entries) == 1


@pytest.mark.parametrize(
    "name, first_words",
    [
        ("replay", "Replay Appendix A's session"),
        ("census", "The outcomes of Appendix A's session from every RND state."),
        ("plot", "Draw figures of a run or of a census"),
        ("plant", "Serve a plant over TCP"),
        ("experiment", 'The experiments of "Beyond 1982".'),  # its docstring: no parser()
        ("shell", "The 1982 ASN FORTH shell."),
    ],
)
def test_each_entry_is_the_first_sentence_of_its_description(name, first_words):
    assert summary(name).startswith(first_words)
    assert summary(name).count(". ") == 0 and summary(name).endswith(".")


def test_the_table_of_subcommands_fits_the_width():
    lines = subcommand_lines(60).splitlines()
    assert max(len(line) for line in lines) <= 60
    assert all(line.startswith("  ") for line in lines)


def test_the_help_says_where_the_history_is(top_help):
    assert "~/.asn_history" in top_help and "ASN_HISTORY" in top_help


@pytest.mark.parametrize("name", ["replay", "census", "sweep", "plot"])
def test_each_subcommands_help_lists_its_options(name, capsys):
    module = __import__(SUBCOMMANDS[name].split(":")[0], fromlist=["parser"])
    with pytest.raises(SystemExit):
        main([name, "--help"])
    out = capsys.readouterr().out
    assert all(option in out for option in _options(module.parser()))


def test_every_entry_starts_its_text_two_spaces_past_the_longest_name():
    names = list(SUBCOMMANDS) + ["help"]
    column = max(len(name) for name in names) + 4
    firsts = [line for line in subcommand_lines().splitlines() if line[2] != " "]
    assert [line[:column].strip() for line in firsts] == names
    assert all(line[column - 1] == " " != line[column] for line in firsts)
    assert max(len(line) for line in subcommand_lines().splitlines()) <= 79


def test_replay_quiet_prints_only_the_score(capsys):
    assert main(["replay", "--quiet"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines == ["", lines[-1]] and lines[-1].startswith("Reproduced 1498 of 1498 ")


@pytest.mark.parametrize(
    "name", ["actuator", "arithmetic", "critic", "goal", "layers", "representation"]
)
def test_arithmetics_help_gives_the_experiments_own_default(name, capsys):
    import importlib
    import inspect

    library = importlib.import_module(f"asn.experiments.{name}")
    default = inspect.signature(library.run).parameters["arithmetic"].default
    with pytest.raises(SystemExit):
        main(["experiment", name, "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert f"float64 or both, side by side (default: {default})" in text


def test_an_experiment_in_fixed_point_only_says_so():
    from asn.commands.experiments.common import arithmetic_default

    def fixed_only(count=None, **job):
        return {}

    assert arithmetic_default(fixed_only) == "this experiment runs in fixed point only"


def test_an_experiment_not_named_points_to_the_docs_for_its_default():
    from asn.commands.experiments.common import arithmetic_default

    assert arithmetic_default(None) == "default: the experiment's own, docs/EXPERIMENTS.md"
