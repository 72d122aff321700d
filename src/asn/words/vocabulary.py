"""The listing's vocabulary bound onto a FORTH interpreter: the ASN at an OK prompt.

Ports the top-level words of blocks 300-319 as words of
:class:`~asn.forth.Forth` over one :class:`~asn.core.machine.Machine`: MOVE-TO,
!GOAL, INIT, STEPS, LONG, SHORT, VERY-SHORT, SHOW-NET, SHOW-STATE,
SHOW-PRMS, TEST, SENSE, CALC-ACT, ACT, EVAL, LEARN-NET, TRACES, ZERO-NET,
REINF, UPDATE-WS, CELLNC, SHOWPOS, HELP (block 319); block 303's RANDOM,
CHOOSE, DIST, GAUSS and block 302's `*E` and `10^`; block 313's CLAMP; the
variables (C STD P POLD R NSTEPS LONGV DEBUG STEPSIZE RND and the
exponents WEXP ... PEXP), constants (NUM-CELLS NUM-INPUTS COLUMNS RANGE
ALL) and array words (@W !W @X !X @S !S @Y !Y @POS !POS @GOAL, and the
hidden layer's @HW !HW @HX !HX @HS !HS @HY !HY); and SAVE
and RESTORE, which the listing did not have. DEBUG's tracing is the
machine's: it writes to the interpreter's output.

Each word calls the machine once; STEPS hands its count to
:meth:`Machine.steps`, so a run is as fast from the prompt as from Python.

>>> import io
>>> f = AsnForth(out=io.StringIO())
>>> f.interpret("SHORT 10 10 10 MOVE-TO SENSE P ? 0 @X .")
>>> f.out.getvalue()
'300 12 '
"""

from __future__ import annotations

import contextlib
import os
import textwrap
from collections.abc import Callable
from contextlib import AbstractContextManager as ContextManager
from typing import Any

from asn.cells import cell, clamp, star_e, ten_pow, ucell
from asn.core import printing
from asn.core.config import OPTIONS, RANGE, Option
from asn.core.machine import VARIABLES, Machine
from asn.core.plant import PlantError
from asn.core.state import StateFileError, read_state
from asn.files import FileWriteError
from asn.forth.interpreter import (
    FileFailure,
    Forth,
    ForthError,
    Interrupted,
    MissingName,
    Run,
    WordError,
    Writer,
)

ProgressFactory = Callable[[], ContextManager[Callable[[int, int], None] | None]]


class IndexOutOfRange(ForthError):
    """An array word's index outside its array."""

    def __init__(self, i: int, size: int):
        super().__init__(f"INDEX {i} OUT OF RANGE 0..{size - 1}")


class PlantFailure(WordError):
    """A PlantError from the plant's driver, as a one-line error of the word."""


class AsnForth(Forth):
    """A FORTH-79 interpreter with the listing's words over one machine.

    `progress` (optional) makes a context manager yielding a
    ``(done, total)`` callback, or None, around each STEPS run: the shell
    sets it to draw a progress bar.
    """

    def __init__(self, machine: Machine | None = None, out: Writer | None = None):
        super().__init__(out=out)
        self.machine = machine if machine is not None else Machine()
        self.machine.out = out  # type: ignore[assignment]
        self.progress: ProgressFactory | None = None
        install(self)
        self.protect()


LISTING = 300  # `300 LOAD` compiles blocks 300-319 (block 300 loads 280)


def original_forth(
    out: Writer | None = None, *, blocks: str | None = None, rnd: int = 45974, r: int = 0
) -> Forth:
    """The FORTH-79 system with the listing itself loaded: `asn --original`.

    Only the FORTH-79 words, then `300 LOAD` (silently: its `280 LOAD`
    redefines VAR CON ARRAY ... and says so), then `rnd RND ! r R !`: the
    listing seeds RND with HERE; 45974 with R 0 is the port's fresh start.
    A blocks file that cannot be used, or a listing that does not load, is a
    ForthError.
    """
    f = Forth(out=None, blocks=blocks)
    f.interpret(f"{LISTING} LOAD {cell(rnd)} RND ! {cell(r)} R !")
    f.protect()
    f.out = out
    return f


def install(f: AsnForth) -> None:
    """Define the ASN vocabulary on `f`, over `f.machine` (RESTORE swaps it)."""
    for name, method in [
        ("INIT", "init"),
        ("LONG", "long"),
        ("SHORT", "short"),
        ("VERY-SHORT", "very_short"),
        ("SHOW-NET", "show_net"),
        ("SHOW-STATE", "show_state"),
        ("SHOW-PRMS", "show_prms"),
        ("TEST", "test"),
        ("SENSE", "sense"),
        ("ACT", "act"),
        ("EVAL", "eval"),
        ("CALC-ACT", "calc_act"),
        ("LEARN-NET", "learn_net"),
        ("TRACES", "traces"),
        ("ZERO-NET", "zero_net"),
        ("REINF", "reinf"),
        ("UPDATE-WS", "update_ws"),
    ]:
        _word(f, name, _method(method), "( -- )")
    _word(f, "HELP", lambda f: f.write(printing.HELP_TEXT), "( -- )")
    joints = lambda: f.machine.config.joints  # noqa: E731  RESTORE swaps the machine
    _word(f, "MOVE-TO", lambda f: f.machine.move_to(*f.pops(joints())), "( j1 .. jn -- )")
    _word(f, "!GOAL", lambda f: f.machine.set_goal(*f.pops(joints())), "( g1 .. gn -- )")
    _word(f, "STEPS", _steps, "( n -- )")
    _word(f, "CELLNC", _cellnc, "( j -- )")
    _word(f, "SHOWPOS", lambda f: f.write(printing.showpos(f.machine.position)), "( -- )")
    _word(f, "RANDOM", lambda f: f.push(f.machine.random.random()), "( -- n )")
    _word(f, "CHOOSE", lambda f: f.push(f.machine.random.choose(f.pop())), "( n -- 0..n-1 )")
    _word(f, "DIST", lambda f: f.push(f.machine.random.dist()), "( -- n )")
    _word(f, "GAUSS", lambda f: f.push(f.machine.random.gauss(f.machine.std)), "( -- n )")
    _word(f, "*E", lambda f: f.push(star_e(*f.pops(5))), "( a b ea eb er -- c )")
    _word(f, "10^", lambda f: f.push(ten_pow(f.pop())), "( n -- 10**n )")
    _word(f, "CLAMP", lambda f: f.push(clamp(f.pop())), "( n -- 0..100 )")
    _word(f, "SAVE", _save, "SAVE NAME ( -- ) write the machine to NAME(.json)")
    _word(f, "RESTORE", _restore, "RESTORE NAME ( -- ) read the machine from NAME(.json)")
    _variables(f)
    _arrays(f)
    _define_options(f)


def _word(f: Forth, name: str, run: Callable[[Any], None], doc: str) -> None:
    """Define an ASN word; a PlantError from its driver becomes a one-line error."""

    def guarded(f: Forth) -> None:
        try:
            run(f)
        except PlantError as e:
            message = str(e).splitlines()[0] if str(e) else type(e).__name__
            raise PlantFailure(f"PLANT ERROR: {message}") from None

    f.define(name, guarded, doc=doc)


def _method(name: str) -> Run:
    return lambda f: getattr(f.machine, name)()  # type: ignore[attr-defined]


def _variables(f: AsnForth) -> None:
    """Blocks 300, 303, 313, 317's variables, living in the machine."""

    def attribute(obj: Callable[[], object], name: str) -> tuple:
        return (lambda: _shown(getattr(obj(), name), 1), lambda v: setattr(obj(), name, v))

    machine = lambda: f.machine  # noqa: E731  RESTORE swaps it
    for name in VARIABLES:
        f.variable(name.upper(), *attribute(machine, name))
    f.variable("STEPSIZE", *attribute(machine, "stepsize"))
    f.variable("RND", lambda: cell(f.machine.rnd), lambda v: setattr(f.machine, "rnd", ucell(v)))
    exps = lambda: f.machine.exps  # noqa: E731
    for name in f.machine.exps.names():
        f.variable(name.upper(), *attribute(exps, name))
    f.constant("NUM-CELLS", lambda: f.machine.network.cells)
    f.constant("NUM-INPUTS", lambda: f.machine.network.inputs)
    f.constant("COLUMNS", lambda: printing.COLUMNS)
    f.constant("RANGE", lambda: RANGE)
    f.constant("ALL", lambda: 0)


def _steps(f: Forth) -> None:
    """n STEPS: Ctrl-C ends the run at a step boundary, then the line."""
    n = f.pop()
    machine = f.machine  # type: ignore[attr-defined]
    factory = f.progress  # type: ignore[attr-defined]
    stopped = []

    def should_stop() -> bool:
        if f.interrupt_requested:
            stopped.append(True)
        return f.interrupt_requested

    with factory() if factory is not None else contextlib.nullcontext() as progress:
        machine.steps(n, should_stop=should_stop, progress=progress)
    if stopped:
        f.interrupt_requested = False
        raise Interrupted(f"INTERRUPTED AT STEP {machine.nsteps}")


def _index(i: int, size: int) -> int:
    if not 0 <= i < size:
        raise IndexOutOfRange(i, size)
    return i


def _cellnc(f: Forth) -> None:
    machine = f.machine  # type: ignore[attr-defined]
    machine.cellnc(_index(f.pop(), machine.network.cells))


def _pushes(n: int) -> Callable[[], int]:
    return lambda: n


def _shown(value: Any, scale: int) -> int:
    """A value as a fetch pushes it: a cell as it is; a float of the float
    variant rounded to a cell of `scale` (P POLD R and positions to units,
    X W S Y to hundredths as SHOW-NET prints them)."""
    return cell(round(value * scale)) if isinstance(value, float) else value


def _stored(f: Forth, value: int, scale: int) -> int | float:
    """A cell as a store puts it: as it is; in the float variant the value
    `_shown` would push it as (hundredths for X W S Y)."""
    return value / scale if f.machine.is_float else value  # type: ignore[attr-defined]


def _arrays(f: AsnForth) -> None:
    """Block 301's and 313's array words (the float variant's shown as cells),
    and the same words of the hidden layer (asn.core.layers): @HW !HW @HX ... !HY."""
    _layer_words(f, "", lambda: f.machine.network)
    _layer_words(f, "H", lambda: _hidden(f))

    def store_pos(f: Forth) -> None:
        value, i = f.pops(2)
        machine = f.machine  # type: ignore[attr-defined]
        machine.store_pos(_index(i, len(machine.last_position)), value)

    joints = lambda: len(f.machine.position)  # noqa: E731
    _word(f, "@POS", _fetch(f, lambda: f.machine.position, joints, 1), "( i -- p )")
    _word(f, "!POS", store_pos, "( n i -- )")
    _word(f, "@GOAL", _fetch(f, lambda: f.machine.goal, joints, 1), "( i -- g )")


def _hidden(f: AsnForth):
    """The machine's hidden layer, or one line when it has none."""
    layer = f.machine.hidden
    if layer is None:
        raise ForthError("NO HIDDEN LAYER (n HIDDEN ! makes one)")
    return layer


def _fetch(f: AsnForth, array: Callable, size: Callable[[], int], scale: int = 100) -> Run:
    return lambda f: f.push(_shown(array()[_index(f.pop(), size())], scale))


def _layer_words(f: AsnForth, prefix: str, layer: Callable) -> None:
    """@W !W @X !X @S !S @Y !Y of `layer()`, each name after its `@` or `!` prefixed."""
    cells, inputs = (lambda: layer().cells), (lambda: layer().inputs)

    def fetch_w(f: Forth) -> None:
        j, i = f.pops(2)
        f.push(_shown(layer().w[_index(j, cells())][_index(i, inputs())], 100))

    def store_w(f: Forth) -> None:
        value, j, i = f.pops(3)
        row: list = layer().w[_index(j, cells())]  # ints, or the float variant's floats
        row[_index(i, inputs())] = _stored(f, value, 100)

    def store(array: Callable, size: Callable[[], int]) -> Run:
        def run(f: Forth) -> None:
            value, i = f.pops(2)
            array()[_index(i, size())] = _stored(f, value, 100)

        return run

    _word(f, f"@{prefix}W", fetch_w, "( j i -- w )")
    _word(f, f"!{prefix}W", store_w, "( n j i -- )")
    for name, array, size, index in (
        ("X", lambda: layer().x, inputs, "i"),
        ("S", lambda: layer().s, cells, "j"),
        ("Y", lambda: layer().y, cells, "j"),
    ):
        low = name.lower()
        _word(f, f"@{prefix}{name}", _fetch(f, array, size), f"( {index} -- {low} )")
        _word(f, f"!{prefix}{name}", store(array, size), f"( n {index} -- )")


# == SAVE and RESTORE: one wording, the user's path ================================
def state_path(name: str) -> str:
    """NAME as SAVE and RESTORE read it: `.json` added when it has no extension.

    >>> state_path("run1"), state_path("runs/a.b/x"), state_path("x.state")
    ('run1.json', 'runs/a.b/x.json', 'x.state')
    """
    return name if "." in name.rsplit("/", 1)[-1] else name + ".json"


def _file_name(f: Forth, word: str) -> str:
    name = f.reader.word()
    if name is None:
        raise MissingName(word)
    if os.path.isdir(name):
        raise FileFailure(word, name, "is a directory, not a file")
    path = state_path(name)
    if os.path.isdir(path):
        raise FileFailure(word, path, "is a directory, not a file")
    f.check_guarded(word, path)
    return path


def _save(f: Forth) -> None:
    """SAVE NAME ( -- ) write the whole machine to NAME (.json added if none)."""
    path = _file_name(f, "SAVE")
    try:
        f.machine.save(path)  # type: ignore[attr-defined]
    except FileWriteError as e:
        raise FileFailure("SAVE", path, e.strerror or "not written") from None
    except (OSError, ValueError) as e:
        raise FileFailure("SAVE", path, _reason(e)) from None
    f.write(f"SAVED {path}\n")


def _restore(f: Forth) -> None:
    """RESTORE NAME ( -- ) replace the machine by the one saved in NAME.

    On a driver's plant (`--plant`) the machine stays on it: the plant is
    moved to the saved position by MOVE-TO, or the file is refused.
    """
    path = _file_name(f, "RESTORE")
    driver = f.machine.driver  # type: ignore[attr-defined]
    f.machine = read_machine(path, out=f.out, plant=driver)  # type: ignore[attr-defined]
    f.write(f"RESTORED {path}\n")


def read_machine(path: str, out: Any | None = None, plant: Any | None = None) -> Machine:
    """The machine saved in `path` (on `plant`, if given); FileFailure naming `path` if not."""
    try:
        return Machine.from_dict(read_state(path), out=out, plant=plant)
    except StateFileError as e:
        raise FileFailure("RESTORE", path, e.reason) from None


def _reason(e: Exception) -> str:
    """An error's reason without the (temporary) file names it may carry."""
    return getattr(e, "strerror", None) or (str(e).splitlines() or [type(e).__name__])[0]


def _define_options(f: AsnForth) -> None:
    """The general core's options as variables (asn.core.config.OPTIONS), 1982 by default.

    `5 JOINTS !`, `BOXES ENCODER !`, `1 GOAL-INPUTS !`, `VELOCITY ACTUATOR !`,
    `FLOAT ARITHMETIC !`, `7 NUM-BOXES !`, `4 HIDDEN !`...: a store rebuilds the machine
    (:meth:`Machine.reconfigured`: a zero network, the rest kept); a refused
    value is one line and changes nothing. A choice (ENCODER, ACTUATOR,
    ARITHMETIC, EVALUATION, CRITIC-KIND, CRITIC-ENCODER) holds the number of
    its value, pushed by the value's constant (RAMPS BOXES TILES, ...); a flag
    (GOAL-INPUTS, CRITIC) holds 0 or 1. `1 CRITIC !` turns the critic on,
    `80 TRACE !` the traces (asn.core.evaluation), and SHOW-NET then ends with
    the critic's V row. HELP-OPTIONS lists them and the obstacle (!OBSTACLE,
    NO-OBSTACLE); MOVE-TO and !GOAL take one value per joint.
    """
    for option in OPTIONS:
        _bind(f, option)
        for i, name in enumerate(option.names):
            if name not in f.words:  # BOXES and TILES: ENCODER's numbers too
                f.constant(name, _pushes(i), doc=f"( -- {i} ) {option.word} {option.choices[i]}")
    _word(f, "HELP-OPTIONS", _help_options, "( -- ) the general core's options")
    _obstacle_words(f)


def _bind(f: AsnForth, option: Option) -> None:
    """The variable of one option: a fetch pushes its number, a store rebuilds the machine."""

    def current() -> int:
        value = getattr(f.machine.config, option.name)
        return option.choices.index(value) if option.choices else int(value)

    def change(n: int) -> None:
        value: Any = n
        if option.choices:
            if not 0 <= n < len(option.choices):
                allowed = ", ".join(f"{c} ({i})" for i, c in enumerate(option.names))
                told = f"{option.word} must be one of {allowed}"
                raise ForthError(f"{option.word} {n} REFUSED: {told}")
            value = option.choices[n]
        elif option.kind == "flag":
            value = bool(n)
        try:
            f.machine = f.machine.reconfigured(**{option.name: value})
        except (ValueError, PlantError) as e:
            raise ForthError(f"{option.word} {n} REFUSED: {_reason(e)}") from None

    f.variable(option.word, current, change, doc="( -- addr ) an option of the general core")


_HELP_WIDTH = 80  # HELP-OPTIONS' lines, as a terminal's
_WORD_COLUMN = 15  # the widest word, CRITIC-ENCODER, and a space


def _help_options(f: AsnForth) -> None:
    """HELP-OPTIONS ( -- ): every option's word, value and meaning, then the obstacle."""
    config = f.machine.config
    lines = ["OPTIONS (n WORD ! changes one, zeroing the network; 1982 defaults):"]
    for option in OPTIONS:
        lines += _help_lines(option, getattr(config, option.name))
    lines += _obstacle_lines(config.obstacle)
    f.write("\n".join(lines) + "\n")


def _help_lines(option: Option, value: Any) -> list[str]:
    """An option's lines of HELP-OPTIONS, wrapped at 80 columns under its meaning."""
    if option.choices:
        shown, width = option.names[option.choices.index(value)], 19
        text = f"one of {' '.join(option.names)}"
    else:
        shown, width = str(int(value)), 6
        text = f"{_allowed(option)}: {option.help}"
    return _wrapped(f"  {option.word:<{_WORD_COLUMN}}{shown:<{width}}", text)


def _allowed(option: Option) -> str:
    """What a number or a flag may be: "1..8", "0 or 1"."""
    if option.bounds is None:
        return "0 or 1"
    least, greatest = option.bounds
    return f"{least}..{greatest}"


def _wrapped(lead: str, text: str) -> list[str]:
    """`lead` then `text`, wrapped at 80 columns, its next lines under its first."""
    indent = " " * len(lead)
    return textwrap.wrap(
        text, _HELP_WIDTH, initial_indent=lead, subsequent_indent=indent, break_on_hyphens=False
    )


def _obstacle_lines(obstacle) -> list[str]:
    """HELP-OPTIONS' lines for the obstacle: its box, or NONE."""
    box = "NONE" if obstacle is None else " ".join(f"{lo} {hi}" for lo, hi in obstacle)
    lead = f"  {'OBSTACLE':<{_WORD_COLUMN}}{box:<18} "
    return _wrapped(lead, "lo1 hi1 .. lon hin !OBSTACLE, or NO-OBSTACLE")


def _obstacle_words(f: AsnForth) -> None:
    """!OBSTACLE ( lo1 hi1 .. lon hin -- ) and NO-OBSTACLE ( -- ): the box ACT cannot enter.

    Each rebuilds the machine as an option's store does
    (:meth:`Machine.reconfigured`); a refused box is one line and changes
    nothing (its values are taken off the stack).
    """

    def store(f: AsnForth) -> None:
        values = f.pops(2 * f.machine.config.joints)
        box = [values[i : i + 2] for i in range(0, len(values), 2)]
        try:
            f.machine = f.machine.reconfigured(obstacle=box)
        except (ValueError, PlantError) as e:
            raise ForthError(f"!OBSTACLE REFUSED: {_reason(e)}") from None

    def clear(f: AsnForth) -> None:
        f.machine = f.machine.reconfigured(obstacle=None)

    _word(f, "!OBSTACLE", store, "( lo1 hi1 .. lon hin -- ) the box ACT cannot enter")
    _word(f, "NO-OBSTACLE", clear, "( -- ) no obstacle (1982)")
