"""The general core's options as command-line arguments, made from asn.core.config.OPTIONS.

Every option is an argument (a new one too), its values are the
configuration's, and a value it refuses is a usage error with the
configuration's message.
"""

import argparse

import pytest

from asn.commands.arguments import add_option_arguments, config_from, options_from
from asn.core.config import OPTIONS, Config


def parser(names=None) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="asn test", exit_on_error=False)
    add_option_arguments(p, names)
    return p


def given(option) -> tuple[list[str], object]:
    """Arguments setting `option` to a value not its default, and that value."""
    flag = "--" + option.name.replace("_", "-")
    if option.choices:
        return [flag, option.choices[-1]], option.choices[-1]
    if option.kind == "flag":
        return [flag], True
    return [flag, str(option.bounds[1])], option.bounds[1]


@pytest.mark.parametrize("option", OPTIONS, ids=[o.name for o in OPTIONS])
def test_every_option_is_an_argument(option):
    argv, value = given(option)
    assert options_from(parser().parse_args(argv)) == {option.name: value}


def test_no_arguments_is_the_1982_configuration():
    p = parser()
    assert options_from(p.parse_args([])) == {}
    assert config_from(p, p.parse_args([])) == Config()


@pytest.mark.parametrize("option", [o for o in OPTIONS if o.bounds], ids=lambda o: o.name)
def test_a_value_out_of_range_is_a_usage_error_with_the_configs_message(option, capsys):
    bad = option.bounds[1] + 1
    with pytest.raises(ValueError) as told:
        Config(**{option.name: bad})
    p = argparse.ArgumentParser(prog="asn test")
    add_option_arguments(p)
    with pytest.raises(SystemExit) as stopped:
        p.parse_args(["--" + option.name.replace("_", "-"), str(bad)])
    assert stopped.value.code == 2
    assert str(told.value) in capsys.readouterr().err


def test_a_choice_not_offered_is_a_usage_error(capsys):
    p = argparse.ArgumentParser(prog="asn test")
    add_option_arguments(p, ["encoder"])
    with pytest.raises(SystemExit):
        p.parse_args(["--encoder", "cubes"])
    assert "invalid choice: 'cubes'" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        p.parse_args(["--joints", "2"])  # only the options named


def test_an_impossible_combination_is_a_usage_error(capsys):
    p = argparse.ArgumentParser(prog="asn test")
    add_option_arguments(p)
    args = p.parse_args(["--critic-kind", "payoff"])
    with pytest.raises(SystemExit) as stopped:
        config_from(p, args)
    assert stopped.value.code == 2
    assert "critic_kind 'payoff' needs critic=True" in capsys.readouterr().err
    both = p.parse_args(["--critic", "--critic-kind", "payoff", "--step-cost", "3"])
    assert config_from(p, both) == Config(critic=True, critic_kind="payoff", step_cost=3)


def test_asn_sweep_takes_every_option_but_joints():
    from asn.commands import sweep

    actions = {a.dest for a in sweep.parser()._actions}
    assert {o.name for o in OPTIONS} - actions == {"joints"}


SWEEP = ["--count", "2", "--learn-steps", "10", "--frozen-steps", "8", "--c", "100", "--std", "200"]


def test_asn_sweep_runs_the_configuration_its_options_name(tmp_path):
    import json

    from asn.commands import sweep

    documents = {}
    for name, extra in (("1982", []), ("boxes", ["--encoder", "boxes", "--boxes", "7"])):
        path = tmp_path / f"{name}.json"
        argv = [*SWEEP, "--workers", "1", "--no-progress", "--json", str(path), *extra]
        assert sweep.main(argv) == 0
        documents[name] = json.loads(path.read_text())
    session = documents["boxes"]["points"][0]["session"]
    assert session["config"] == Config(encoder="boxes", boxes=7).to_dict()
    assert "config" not in documents["1982"]["points"][0]["session"]
    learned = [documents[n]["points"][0]["learn"] for n in documents]
    assert learned[0] != learned[1]


def test_asn_sweep_refuses_an_impossible_combination(capsys):
    from asn.commands import sweep

    with pytest.raises(SystemExit) as stopped:
        sweep.main([*SWEEP, "--critic-kind", "payoff"])
    assert stopped.value.code == 2
    assert "critic_kind 'payoff' needs critic=True" in capsys.readouterr().err


def test_the_help_names_each_options_values_and_meaning():
    import re

    wrapped = re.sub(r"-\s+", "-", parser().format_help())  # argparse breaks after a hyphen
    text = " ".join(wrapped.split())
    for option in OPTIONS:
        flag = "--" + option.name.replace("_", "-")
        if option.bounds:
            least, greatest = option.bounds
            assert f"{flag} N {least}..{greatest}: {option.help}" in text
        elif option.choices:
            assert f"{flag} {{{','.join(option.choices)}}} {option.help}" in text
        else:
            assert f"{flag} {option.help}" in text
