"""The options table (asn.core.config.OPTIONS) at the OK prompt: every option's word.

Each option is set from the shell and read back by its word, and a value
out of range is refused with the configuration's own message, the machine
unchanged. The rows come from the table, so a new option is covered here
the moment it is added (and fails here until it can be set).
"""

import io

import pytest

from asn.core.config import OPTIONS, OPTIONS_BY_NAME, Config
from asn.forth.errors import ForthError
from asn.words.vocabulary import AsnForth

# what an option needs set first (the payoff critic needs the critic, its own
# encoder needs the payoff critic)
NEEDS = {
    "critic_kind": "1 CRITIC !",
    "critic_encoder": "1 CRITIC ! 1 CRITIC-KIND !",
    "noise": "FLOAT ARITHMETIC !",
}


def shell(line: str = "") -> AsnForth:
    f = AsnForth(out=io.StringIO())
    f.interpret(line)
    f.out.seek(0)
    f.out.truncate()
    return f


def settable(option) -> list[tuple[int, object]]:
    """(n stored, the config's value) for every value worth a row: both bounds, each choice."""
    if option.choices:
        return list(enumerate(option.choices))
    if option.kind == "flag":
        return [(0, False), (1, True), (-7, True)]
    least, greatest = option.bounds
    return [(least, least), (greatest, greatest)]


ROWS = [(option, n, value) for option in OPTIONS for n, value in settable(option)]


@pytest.mark.parametrize("option, n, value", ROWS, ids=[f"{o.word}={n}" for o, n, _ in ROWS])
def test_every_option_is_set_from_the_shell_and_read_back(option, n, value):
    f = shell(NEEDS.get(option.name, ""))
    f.interpret(f"{n} {option.word} ! {option.word} ?")
    assert getattr(f.machine.config, option.name) == value
    shown = option.choices.index(value) if option.choices else int(value)
    assert f.out.getvalue() == f"{shown} "


def refused(option) -> list[tuple[int, str]]:
    """(n, the message) of each value just outside what the option allows."""
    if option.choices:
        allowed = ", ".join(f"{c} ({i})" for i, c in enumerate(option.names))
        message = f"{option.word} must be one of {allowed}"
        return [(len(option.choices), message), (-1, message)]
    if option.kind == "flag":
        return []
    out = []
    for n in (option.bounds[0] - 1, option.bounds[1] + 1):
        with pytest.raises(ValueError) as told:
            Config(**{option.name: n})  # the configuration's own refusal
        out.append((n, str(told.value)))
    return out


BAD = [(option, n, message) for option in OPTIONS for n, message in refused(option)]


@pytest.mark.parametrize("option, n, message", BAD, ids=[f"{o.word}={n}" for o, n, _ in BAD])
def test_a_value_out_of_range_is_refused_with_the_configs_message(option, n, message):
    f = shell(NEEDS.get(option.name, ""))
    before = f.machine.config
    with pytest.raises(ForthError) as told:
        f.interpret(f"{n} {option.word} !")
    assert str(told.value) == f"{option.word} {n} REFUSED: {message}"
    assert f.machine.config == before


def test_every_integer_option_is_refused_by_the_config_as_by_its_option():
    for option in OPTIONS:
        if option.bounds:
            bad = option.bounds[1] + 1
            with pytest.raises(ValueError) as by_config:
                Config(**{option.name: bad})
            with pytest.raises(ValueError) as by_option:
                option.check(bad)
            assert str(by_config.value) == str(by_option.value)


def test_the_three_that_had_drifted_are_words():
    f = shell("1 CRITIC ! PAYOFF CRITIC-KIND ! TILES CRITIC-ENCODER ! 9 STEP-COST !")
    config = f.machine.config
    assert (config.critic_kind, config.critic_encoder, config.step_cost) == ("payoff", "tiles", 9)
    with pytest.raises(ForthError, match="^CRITIC-KIND 1 REFUSED: critic_kind 'payoff' needs"):
        shell("PAYOFF CRITIC-KIND !")


def test_a_constant_two_options_share_pushes_the_same_number_for_both():
    f = shell()
    for option in OPTIONS:
        for i, name in enumerate(option.names):
            f.interpret(f"{name} .")
            assert f.out.getvalue() == f"{i} ", (option.word, name)
            f.out.seek(0)
            f.out.truncate()


def test_every_config_field_but_the_obstacle_is_an_option():
    from dataclasses import fields

    names = [field.name for field in fields(Config)]
    assert sorted(OPTIONS_BY_NAME) == sorted(n for n in names if n != "obstacle")
    assert len({o.word for o in OPTIONS}) == len(OPTIONS)


HELP_AT_1982 = """\
OPTIONS (n WORD ! changes one, zeroing the network; 1982 defaults):
  JOINTS         3     1..8: linear joints, one cell each
  NUM-BOXES      5     1..200: intervals per joint (BOXES)
  NUM-TILINGS    4     1..100: offset tilings (TILES)
  NUM-TILES      5     1..200: tiles per tiling (TILES)
  MAX-STEP       10    1..100: joint units a step at most (VARIABLE-INCREMENT)
  SPEED-LIMIT    4     1..100: joint units a step (VELOCITY, ACCELERATION)
  GOAL-INPUTS    0     0 or 1: the goal appended to the inputs
  EVAL-EVERY     10    2..1000: the payoff read every K steps (EVERY-K)
  GOAL-RADIUS    5     0..100: the goal region, joint units (AT-GOAL)
  DELAY          1     1..100: steps R arrives late (DELAYED)
  TRACE          0     0..99: eligibility decay, hundredths (0: the 1982 rule)
  CRITIC         0     0 or 1: the adaptive critic's R (BSA83)
  BETA           50    0..100: the critic's learning rate, hundredths
  GAMMA          95    0..100: the critic's discount, hundredths
  CRITIC-TRACE   80    0..99: the critic's input trace decay, hundredths
  HIDDEN         0     0..32: hidden ASN elements under the output cells
  STEP-COST      0     0..100: -R of an AT-GOAL step neither at the goal nor out
  ENCODER        RAMPS              one of RAMPS BOXES TILES BOX-TABLE
  ACTUATOR       INCREMENT          one of INCREMENT VARIABLE-INCREMENT VELOCITY
                                    ACCELERATION
  ARITHMETIC     FIXED              one of FIXED FLOAT
  EVALUATION     EVERY-STEP         one of EVERY-STEP EVERY-K AT-GOAL DELAYED
  CRITIC-KIND    ACE                one of ACE PAYOFF
  CRITIC-ENCODER INPUTS             one of INPUTS BOXES TILES QUADRATIC
  NOISE          LCG                one of LCG INDEPENDENT
  OBSTACLE       NONE               lo1 hi1 .. lon hin !OBSTACLE, or NO-OBSTACLE
"""


def test_help_options_at_1982():
    f = AsnForth(out=io.StringIO())
    f.interpret("HELP-OPTIONS")
    assert f.out.getvalue() == HELP_AT_1982


def test_help_options_shows_the_values_in_80_columns():
    f = shell("1 CRITIC ! PAYOFF CRITIC-KIND ! BOXES CRITIC-ENCODER ! VELOCITY ACTUATOR !")
    f.interpret("12 STEP-COST ! 20 30 -40 40 -40 40 !OBSTACLE HELP-OPTIONS")
    lines = f.out.getvalue().splitlines()
    assert max(len(line) for line in lines) <= 80
    for line in (
        "  STEP-COST      12    0..100: -R of an AT-GOAL step neither at the goal nor out",
        "  CRITIC         1     0 or 1: the adaptive critic's R (BSA83)",
        "  CRITIC-KIND    PAYOFF             one of ACE PAYOFF",
        "  CRITIC-ENCODER BOXES              one of INPUTS BOXES TILES QUADRATIC",
        "  ACTUATOR       VELOCITY           one of INCREMENT VARIABLE-INCREMENT VELOCITY",
    ):
        assert line in lines
    assert lines[-2:] == [
        "  OBSTACLE       20 30 -40 40 -40 40 lo1 hi1 .. lon hin !OBSTACLE, or",
        "                                     NO-OBSTACLE",
    ]


def test_the_config_checks_integers_then_choices_then_flags():
    # two bad values: the message names the first kind in that order
    cases = [
        ({"encoder": "cubes", "joints": 9}, "joints must be an integer in 1..8, not 9"),
        ({"critic": 2, "actuator": "jet"}, "actuator must be one of 'increment', "),
        ({"goal_inputs": 1, "step_cost": -1}, "step_cost must be an integer in 0..100, not -1"),
    ]
    for options, message in cases:
        with pytest.raises(ValueError) as told:
            Config(**options)
        assert str(told.value).startswith(message)
