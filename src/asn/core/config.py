"""One configuration of the general ASN core, the 1982 program by default.

Block 300 fixes the 1982 network: `3 CON NUM-CELLS 6 CON NUM-INPUTS`, and
block 313's SENSE and ACT fix how positions become inputs and actions
become motion. The report's section 2.1 and section 4 name what its authors
meant to vary next; :class:`Config` holds those choices, validated once,
here, so that the machine, the batch engine and SAVE files agree on them.

>>> Config().is_1982, Config().inputs, Config().cells
(True, 6, 3)
>>> c = Config.from_options(joints=2, encoder="boxes", boxes=4, goal_inputs=True)
>>> c.inputs, c.is_1982
(16, False)
>>> Config.from_options(joints=9)
Traceback (most recent call last):
...
ValueError: joints must be an integer in 1..8, not 9

The options (every one defaults to 1982)
----------------------------------------
- ``joints`` (1..8, default 3): linear joints; one output cell per joint.
- ``encoder``: ``"ramps"`` (block 313's SENSE: two clamped ramps per joint),
  ``"boxes"`` (``boxes`` intervals per joint, 1..200) or ``"tiles"``
  (``tilings`` offset tilings of ``tiles`` tiles per joint, 1..100 and
  1..200). :mod:`asn.core.encoders` defines each exactly.
- ``goal_inputs`` (default False): the goal encoded by the same encoder and
  appended to the inputs (section 2.1's moving goal).
- ``actuator``: ``"increment"`` (block 313's ACT), ``"variable"`` (the step
  is the activation S + noise times STEPSIZE, clamped to ``max_step``
  joint units, 1..100), ``"velocity"`` or ``"acceleration"`` (y sets the
  joint velocity, or changes it, clamped to ``speed_limit`` joint units a
  step, 1..100). :mod:`asn.core.actuators` defines each exactly. With the last
  two the plant carries a velocity, and the inputs end with two ramps per
  joint over -speed_limit..speed_limit (:func:`asn.core.encoders.velocity_ramps`).
- ``arithmetic``: ``"fixed"`` (the listing's 16-bit cells) or ``"float"``
  (the same algorithm in float64; see "The float variant" below).
- ``evaluation`` (:mod:`asn.core.evaluation` defines each exactly): what R the
  step's learning gets, in payoff units (PEXP 0), from P = EVAL:
  ``"every-step"`` (block 306's REINF: R = POLD - P after every step);
  ``"every"`` (the payoff is read only on the steps whose NSTEPS, read as
  unsigned, is a multiple of ``eval_every``, 2..1000: there R = POLD - P
  and TRACES sets POLD = P; on the other steps R = 0 and POLD keeps the
  last reading); ``"goal"`` (R = +100 on a step that ends within
  ``goal_radius`` joint units, 0..100, of the goal on every joint; -100 on
  a step that ends outside the workspace -RANGE..RANGE on any joint; else
  0; nothing resets, the arm goes on from where it is); ``"delayed"`` (the
  1982 R of a step arrives ``delay`` steps later, 1..100; 0 before, and
  ZERO-NET empties the queue).
- ``trace`` (0..99 hundredths, default 0): the eligibility trace of
  Barto, Sutton and Anderson 1983's ASE with decay delta = trace/100;
  0 is the 1982 rule itself (UPDATE-WS unchanged).
- ``critic`` (default False): BSA83's adaptive critic element supplies
  R = r + gamma*p(t) - p(t-1) at every step, r the evaluation's R; its
  ``beta`` (0..100 hundredths, 50), ``gamma`` (0..100, 95) and
  ``critic_trace`` (lambda, 0..99, 80) are BSA83's 0.5, 0.95 and 0.8.
  :mod:`asn.core.evaluation` gives the fixed-point cells and their exponents.
- ``critic_kind`` (default ``"ace"``, BSA83's): ``"payoff"`` is section 4's
  critic, which learns to predict P at the readings and stands in for it
  between them; it needs ``critic=True`` and ``evaluation`` "every-step"
  or "every". ``critic_encoder`` (default ``"inputs"``, the ASN's X):
  ``"boxes"``, ``"tiles"`` or ``"quadratic"`` (u^2/10, u and 1.00 per
  joint, in which P is linear; the critic's only, refused as ``encoder``)
  of the positions, sized by ``boxes``, ``tilings`` and ``tiles``; only the
  payoff critic has its own.
- ``step_cost`` (0..100, default 0): R on a step of the "goal" evaluation
  that ends neither at the goal nor outside is -step_cost.
- ``noise`` (default ``"lcg"``, the listing's): where the float variant's
  DIST comes from. ``"lcg"`` is block 303's, from RND; ``"independent"``
  is a stream per run keyed by the RND the machine is made with
  (:mod:`asn.cells.noise`: the same sum of eight `100 CHOOSE`, RND moving
  as ever), so that runs from different states share no noise. It needs
  ``arithmetic="float"``.

An impossible combination raises ValueError with one line naming the
argument and its allowed values; so does a configuration whose input count
does not fit in a cell (NUM-INPUTS is a FORTH constant, one cell).

The hidden layer and the obstacle
---------------------------------
- ``hidden`` (0..32, default 0): H ASN elements between the encoded inputs
  and the output cells (:mod:`asn.core.layers`). The output layer then has H
  inputs, the hidden elements' outputs Y (-1.00, 0, 1.00 as cells); it
  does not see X. ``cells`` stays the output layer's NUM-CELLS (one per
  joint, the rows of W and of a SAVE file's "w"); :attr:`Config.elements`
  counts the hidden elements too, and :attr:`Config.output_inputs` is the
  output layer's input count.
- ``obstacle`` (default None): a closed box of joint positions the arm
  cannot enter, one (lo, hi) pair of cells per joint, lo <= hi (given as
  lists in JSON). :func:`asn.core.actuators.block` says exactly how an ACT into
  it is stopped; EVAL is unchanged.
- A hidden layer goes with every ``evaluation`` schedule and the critic
  (the schedule's R, or the critic's R_hat, drives both layers'
  UPDATE-WS; the critic reads the encoded inputs, the hidden layer's X),
  and with ``trace`` (each layer has its own traces, asn.core.evaluation's rule
  on its own X and Y). The obstacle goes with every option.

>>> Config(hidden=4, obstacle=[[20, 30], [-40, 40], [-40, 40]]).to_dict()["obstacle"]
[[20, 30], [-40, 40], [-40, 40]]
>>> Config(joints=1, obstacle=[(5, 1)])
Traceback (most recent call last):
...
ValueError: obstacle must be None or 1 pairs (lo, hi) of cells with lo <= hi, not [(5, 1)]

The float variant (``arithmetic="float"``)
------------------------------------------
Every cell c with decimal exponent e (block 300: WEXP XEXP SEXP YEXP -2,
CEXP -4, PEXP 0) becomes the float64 value c * 10**e, and every `*E`
(block 302: ``a b ea eb er *E``, which rescales a*b from exponent ea+eb to
er by `*/`, `*` or `10^ * *`, truncating and wrapping) becomes the plain
product A*B of the two values: no truncation, no 16-bit wrap. So:

- SENSE: x = min(max(0.25 - p/75, 0), 1) and min(max(0.25 + p/75, 0), 1)
  (`p -100 75 */ 25 +` is p * -4/3 hundredths plus 0.25); boxes and tiles:
  the same intervals, on values 1.0 and 1/tilings
  (:func:`asn.core.encoders.encode_float`).
- CELLNC: S_j = sum_i w_ji * x_i (`W X WEXP XEXP SEXP *E`), and
  y_j = sign(S_j + noise) as 1.0, 0.0 or -1.0 (YEXP's `10^` is 1.0).
- GAUSS (block 303) is `DIST 400 - 122 100 */ STD @ 100 */` in SEXP
  hundredths, DIST the sum of eight `100 CHOOSE`. Its value is
  g = (DIST - 400) * 1.22 * STD / 10**4 in S's units: mean
  -4 * 1.22 * STD / 10**4 (-0.0976 at STD 200; a draw averages 49.5, not
  50) and deviation sqrt(8 * (100**2 - 1) / 12) * 1.22 * STD / 10**4
  (1.9922 at STD 200). The float noise is a normal variate of exactly
  that mean and deviation; where the same draws are wanted, the float
  variant may instead take the same DIST from the same RND and form g
  without the two truncations.
- UPDATE-WS: w_ji += x_i * y_j * r * c with r = POLD - P (PEXP 0: the
  payoff itself) and c = C / 10**4 (CEXP -4); weights are floats, never
  scaled or wrapped.
- EVAL: P = sum (p_i - g_i)**2 in float64, never wrapped.
- ACT (:func:`asn.core.actuators.act_float`): the same motions without
  truncation or wrap; with "increment", "velocity" and "acceleration" the
  positions stay integers (y is -1, 0 or 1), with "variable" they do not.
- C and STD, the goal and STEPSIZE stay the machine's cells; only the
  algorithm's values become floats.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields
from numbers import Integral
from typing import Any

from asn.cells.noise import NOISE_SOURCES
from asn.core.actuators import ACTUATOR_FORMS
from asn.core.encoders import ENCODER_FORMS, RANGE

__all__ = [
    "Config",
    "Option",
    "OPTIONS",
    "OPTIONS_BY_NAME",
    "ENCODERS",
    "ACTUATORS",
    "ARITHMETICS",
    "EVALUATIONS",
    "NOISES",
    "MAX_JOINTS",
    "RANGE",
    "CELL_MIN",
    "CELL_MAX",
]

ENCODERS = tuple(name for name, form in ENCODER_FORMS.items() if not form.critic_only)
"""The ASN's encoders ("ramps", "boxes", "tiles"): asn.core.encoders' table."""
ACTUATORS = tuple(ACTUATOR_FORMS)  # increment, variable, velocity, acceleration
ARITHMETICS = ("fixed", "float")
EVALUATIONS = ("every-step", "every", "goal", "delayed")
CRITIC_KINDS = ("ace", "payoff")
CRITIC_ENCODERS = ("inputs", "boxes", "tiles", "quadratic")
NOISES = tuple(NOISE_SOURCES)  # ("lcg", "independent"): asn.cells.noise's table
PREDICTED_EVALUATIONS = ("every-step", "every")
"""The schedules the payoff critic goes with: those whose readings are P."""
MAX_JOINTS = 8
MAX_HIDDEN = 32

CELL_MIN, CELL_MAX = -32768, 32767


@dataclass(frozen=True)
class Option:
    """One option of :class:`Config`: its field, its shell word, its values, its help.

    An integer option has ``bounds`` (least, greatest); a choice has
    ``choices`` (the field's values) and ``names`` (the shell's constants
    pushing their numbers 0, 1, ...); a flag has neither and is True or
    False. The shell's words (:mod:`asn.words.vocabulary`), HELP-OPTIONS and
    the commands' arguments (:mod:`asn.commands.arguments`) are made from
    :data:`OPTIONS`; :meth:`check` is the configuration's own test.

    >>> OPTIONS_BY_NAME["joints"].kind, OPTIONS_BY_NAME["critic"].kind
    ('int', 'flag')
    >>> OPTIONS_BY_NAME["step_cost"].check(101)
    Traceback (most recent call last):
    ...
    ValueError: step_cost must be an integer in 0..100, not 101
    """

    name: str
    word: str
    help: str
    bounds: tuple[int, int] | None = None
    choices: tuple[str, ...] = ()
    names: tuple[str, ...] = ()

    @property
    def kind(self) -> str:
        """ "int", "choice" or "flag"."""
        return "int" if self.bounds else "choice" if self.choices else "flag"

    def check(self, value: Any) -> None:
        """ValueError, one line naming the option and what it allows, unless `value` is one."""
        if self.bounds:
            _check_int(self.name, value, *self.bounds)
        elif self.choices:
            _check_choice(self.name, value, self.choices)
        elif not isinstance(value, bool):
            raise ValueError(f"{self.name} must be True or False, not {value!r}")


def _int(name: str, word: str, least: int, greatest: int, help: str) -> Option:
    return Option(name, word, help, bounds=(least, greatest))


def _choice(name: str, choices: tuple[str, ...], help: str, names: str = "") -> Option:
    """A choice whose word is its name in capitals (critic_kind: CRITIC-KIND) and
    whose constants are `names` (words apart) or else its choices in capitals."""
    words = tuple(names.split()) or tuple(_capitals(choice) for choice in choices)
    return Option(name, _capitals(name), help, choices=choices, names=words)


def _capitals(name: str) -> str:
    return name.upper().replace("_", "-")


OPTIONS: tuple[Option, ...] = (
    _int("joints", "JOINTS", 1, MAX_JOINTS, "linear joints, one cell each"),
    _int("boxes", "NUM-BOXES", 1, 2 * RANGE, "intervals per joint (BOXES)"),
    _int("tilings", "NUM-TILINGS", 1, 100, "offset tilings (TILES)"),
    _int("tiles", "NUM-TILES", 1, 2 * RANGE, "tiles per tiling (TILES)"),
    _int("max_step", "MAX-STEP", 1, RANGE, "joint units a step at most (VARIABLE-INCREMENT)"),
    _int("speed_limit", "SPEED-LIMIT", 1, RANGE, "joint units a step (VELOCITY, ACCELERATION)"),
    Option("goal_inputs", "GOAL-INPUTS", "the goal appended to the inputs"),
    _int("eval_every", "EVAL-EVERY", 2, 1000, "the payoff read every K steps (EVERY-K)"),
    _int("goal_radius", "GOAL-RADIUS", 0, RANGE, "the goal region, joint units (AT-GOAL)"),
    _int("delay", "DELAY", 1, 100, "steps R arrives late (DELAYED)"),
    _int("trace", "TRACE", 0, 99, "eligibility decay, hundredths (0: the 1982 rule)"),
    Option("critic", "CRITIC", "the adaptive critic's R (BSA83)"),
    _int("beta", "BETA", 0, 100, "the critic's learning rate, hundredths"),
    _int("gamma", "GAMMA", 0, 100, "the critic's discount, hundredths"),
    _int("critic_trace", "CRITIC-TRACE", 0, 99, "the critic's input trace decay, hundredths"),
    _int("hidden", "HIDDEN", 0, MAX_HIDDEN, "hidden ASN elements under the output cells"),
    _int("step_cost", "STEP-COST", 0, 100, "-R of an AT-GOAL step neither at the goal nor out"),
    _choice("encoder", ENCODERS, "how a position becomes inputs"),
    _choice(
        "actuator",
        ACTUATORS,
        "how the outputs move the arm",
        "INCREMENT VARIABLE-INCREMENT VELOCITY ACCELERATION",
    ),
    _choice("arithmetic", ARITHMETICS, "16-bit cells or float64"),
    _choice(
        "evaluation", EVALUATIONS, "what R a step learns from", "EVERY-STEP EVERY-K AT-GOAL DELAYED"
    ),
    _choice("critic_kind", CRITIC_KINDS, "BSA83's ACE, or the payoff critic (with the critic on)"),
    _choice(
        "critic_encoder",
        CRITIC_ENCODERS,
        "the payoff critic's inputs: the ASN's, or its own coding",
    ),
    _choice("noise", NOISES, "float's DIST: the listing's RND, or a stream per run"),
)
"""Every option but the obstacle (a box, set by !OBSTACLE), in HELP-OPTIONS' order."""

OPTIONS_BY_NAME = {option.name: option for option in OPTIONS}
_CHECK_ORDER = tuple(o for kind in ("int", "choice", "flag") for o in OPTIONS if o.kind == kind)


@dataclass(frozen=True)
class Config:
    """The general core's options; ``Config()`` is the 1982 program.

    Sizes (``boxes``, ``tilings``, ``tiles``, ``max_step``,
    ``speed_limit``) are in cells and joint units; each matters only to the
    encoder or actuator that names it.
    """

    joints: int = 3
    encoder: str = "ramps"
    boxes: int = 5
    tilings: int = 4
    tiles: int = 5
    goal_inputs: bool = False
    actuator: str = "increment"
    max_step: int = 10
    speed_limit: int = 4
    arithmetic: str = "fixed"
    # what R the step learns from: the schedule, the traces, the critic
    evaluation: str = "every-step"
    eval_every: int = 10
    goal_radius: int = 5
    delay: int = 1
    trace: int = 0
    critic: bool = False
    beta: int = 50
    gamma: int = 95
    critic_trace: int = 80
    # the hidden layer, the obstacle
    hidden: int = 0
    obstacle: tuple[tuple[int, int], ...] | None = None
    # the payoff critic, the step cost
    critic_kind: str = "ace"
    critic_encoder: str = "inputs"
    step_cost: int = 0
    noise: str = "lcg"

    def __post_init__(self):
        self._check()
        self._check_layers()
        self._check_critic()
        if self.noise != "lcg" and self.arithmetic != "float":
            raise ValueError(f"noise {self.noise!r} needs arithmetic 'float'")

    # -- validation, in one place -----------------------------------------
    def _check(self) -> None:
        for option in _CHECK_ORDER:
            value = getattr(self, option.name)
            option.check(value)
            if option.bounds:
                object.__setattr__(self, option.name, int(value))  # numpy ints too
        if self.inputs > CELL_MAX:
            raise ValueError(
                f"{self.encoder} of this size needs {self.inputs} inputs, "
                f"which does not fit in a cell (at most {CELL_MAX})"
            )

    def _check_layers(self) -> None:
        """``obstacle`` None or one (lo, hi) cell pair per joint (``hidden`` is in OPTIONS)."""
        if self.obstacle is not None:
            object.__setattr__(self, "obstacle", _box(self.obstacle, self.joints))

    def _check_critic(self) -> None:
        """The payoff critic needs the critic and a schedule of P readings;
        an own encoder is the payoff critic's."""
        if self.critic_kind == "payoff" and not self.critic:
            raise ValueError("critic_kind 'payoff' needs critic=True")
        if self.critic_kind == "payoff" and self.evaluation not in PREDICTED_EVALUATIONS:
            names = ", ".join(repr(e) for e in PREDICTED_EVALUATIONS)
            told = f"not {self.evaluation!r}"
            raise ValueError(f"critic_kind 'payoff' needs evaluation {names}, {told}")
        if self.critic_encoder != "inputs" and self.critic_kind != "payoff":
            raise ValueError(f"critic_encoder {self.critic_encoder!r} needs critic_kind 'payoff'")

    # -- construction -----------------------------------------------------
    @classmethod
    def from_options(cls, **options: Any) -> Config:
        """The configuration named by keyword options, as Machine(**options) takes them."""
        _check_names(options)
        return cls(**options)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Config:
        """The configuration of a SAVE file: known keys only, types strict.

        A key left out takes its 1982 default, so files written before an
        option existed still load.
        """
        if not isinstance(data, Mapping):
            raise ValueError(f"a configuration must be a mapping, not {type(data).__name__}")
        _check_names(data)
        return cls(**dict(data))

    def to_dict(self) -> dict[str, Any]:
        """Every option by name, JSON-ready (ints, strings, bools, the box as lists)."""
        data = dataclasses.asdict(self)
        if self.obstacle is not None:
            data["obstacle"] = [list(pair) for pair in self.obstacle]
        return data

    def replace(self, **options: Any) -> Config:
        """A copy with some options changed (validated again)."""
        _check_names(options)
        return dataclasses.replace(self, **options)

    # -- what the machine needs to know -----------------------------------
    @property
    def is_1982(self) -> bool:
        """Behaves as the 1982 program (sizes of unused encoders and actuators aside)."""
        return not self.learns_otherwise and all(
            getattr(self, name) == getattr(_LISTING, name) for name in _LISTING_FIELDS
        )

    @property
    def learns_otherwise(self) -> bool:
        """Another evaluation, traces or the critic: not block 306's REINF and UPDATE-WS."""
        return self.evaluation != "every-step" or self.trace != 0 or self.critic

    @property
    def has_velocity(self) -> bool:
        """The plant carries a velocity per joint, and the encoder sees it."""
        return ACTUATOR_FORMS[self.actuator].velocity

    @property
    def inputs_per_joint(self) -> int:
        """Inputs the position encoder gives one joint."""
        return ENCODER_FORMS[self.encoder].size(self)

    @property
    def position_inputs(self) -> int:
        """Inputs encoding the joint positions (the first ones)."""
        return self.joints * self.inputs_per_joint

    @property
    def goal_input_count(self) -> int:
        """Inputs encoding the goal (after the position's; 0 without goal_inputs)."""
        return self.position_inputs if self.goal_inputs else 0

    @property
    def velocity_inputs(self) -> int:
        """Inputs encoding the joint velocities (the last ones; 0 without velocity)."""
        return 2 * self.joints if self.has_velocity else 0

    @property
    def inputs(self) -> int:
        """NUM-INPUTS: position, then goal, then velocity inputs."""
        return self.position_inputs + self.goal_input_count + self.velocity_inputs

    @property
    def critic_coding(self) -> Config | None:
        """The payoff critic's own encoder (positions only), or None: the ASN's X."""
        if self.critic_encoder == "inputs":
            return None
        sizes = {name: getattr(self, name) for name in _CODING_SIZES}
        if not ENCODER_FORMS[self.critic_encoder].critic_only:
            return Config(encoder=self.critic_encoder, **sizes)
        coding = Config(**sizes)  # a critic-only coding is no ASN's encoder: set, not checked
        object.__setattr__(coding, "encoder", self.critic_encoder)
        return coding

    @property
    def critic_inputs(self) -> int:
        """The critic's inputs (the length of v): 0 without the critic."""
        if not self.critic:
            return 0
        coding = self.critic_coding
        return self.inputs if coding is None else coding.inputs

    @property
    def cells(self) -> int:
        """NUM-CELLS: one output cell per joint (the output layer's; see :attr:`elements`)."""
        return self.joints

    @property
    def elements(self) -> int:
        """Every ASN element: the ``hidden`` ones and the output cells."""
        return self.hidden + self.cells

    @property
    def output_inputs(self) -> int:
        """The output layer's inputs: the hidden outputs, or (no hidden layer) X."""
        return self.hidden if self.hidden else self.inputs

    def joint_values(self, name: str, values: Sequence[Any]) -> tuple[int, ...]:
        """values as one cell per joint, or ValueError naming `name`.

        For a goal or a start: exactly ``joints`` integers in -32768..32767.

        >>> Config(joints=2).joint_values("goal", (3, -4))
        (3, -4)
        """
        allowed = f"{name} must be {self.joints} integers in {CELL_MIN}..{CELL_MAX}"
        try:
            items = tuple(values)
        except TypeError:
            raise ValueError(f"{allowed}, not {values!r}") from None
        if len(items) != self.joints or not all(_is_int(v) for v in items):
            raise ValueError(f"{allowed}, not {values!r}")
        cells = tuple(int(v) for v in items)
        if not all(CELL_MIN <= v <= CELL_MAX for v in cells):
            raise ValueError(f"{allowed}, not {values!r}")
        return cells


_NAMES = tuple(f.name for f in fields(Config))
_CODING_SIZES = ("joints", "boxes", "tilings", "tiles", "arithmetic")
"""The options a payoff critic's own coding keeps (asn.core.encoders reads them)."""


def _check_names(options: Mapping[str, Any]) -> None:
    for name in options:
        if name not in _NAMES:
            raise ValueError(f"unknown option {name!r}: the options are {', '.join(_NAMES)}")


def _box(value: Any, joints: int) -> tuple[tuple[int, int], ...]:
    """An obstacle as a tuple of (lo, hi) cells, lo <= hi, one pair per joint."""
    allowed = f"obstacle must be None or {joints} pairs (lo, hi) of cells with lo <= hi"
    try:
        pairs = tuple(tuple(pair) for pair in value)
    except TypeError:
        raise ValueError(f"{allowed}, not {value!r}") from None
    ok = len(pairs) == joints and all(
        len(pair) == 2
        and all(_is_int(v) and CELL_MIN <= v <= CELL_MAX for v in pair)
        and pair[0] <= pair[1]
        for pair in pairs
    )
    if not ok:
        raise ValueError(f"{allowed}, not {value!r}")
    return tuple((int(lo), int(hi)) for lo, hi in pairs)


def _is_int(value: Any) -> bool:
    return isinstance(value, Integral) and not isinstance(value, bool)


def _check_int(name: str, value: Any, least: int, greatest: int) -> None:
    if not _is_int(value) or not least <= value <= greatest:
        raise ValueError(f"{name} must be an integer in {least}..{greatest}, not {value!r}")


def _check_choice(name: str, value: Any, allowed: Sequence[str]) -> None:
    if not isinstance(value, str) or value not in allowed:
        names = ", ".join(repr(a) for a in allowed)
        raise ValueError(f"{name} must be one of {names}, not {value!r}")


_LISTING = Config()
_LISTING_FIELDS = (
    "joints",
    "encoder",
    "goal_inputs",
    "actuator",
    "arithmetic",
    "hidden",
    "obstacle",
    "noise",
)
"""The options whose defaults are the 1982 program (the others size or tune an option)."""
