"""Every printed format of the listing, shared by the library and the shell.

Ports block 304 (`.N`, `.NROW`), blocks 310-311 (`SHOW-NET`, `SHOWPOS`,
`SHOW-STATE`, `SHOW-PRMS`), the LONG-mode lines of blocks 305, 306, 313 and
317, the DEBUG traces of blocks 302 and 305 (`TYPES`, `D1`), and block 319
(`HELP`). Functions return strings; callers write them where they like.

>>> dot(-5) + dot(300)
'-5 300 '
>>> dot_n(-100, -2, 5) + dot_n(100, -2, 5)
'-1.00 1.00'
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from asn.cells import cell, do_count

COLUMNS = 7  # block 310's COLUMNS: the SHOW-NET field width
MAX_NUMBER_CHARS = 64
"""The longest text `.N` prints for one number; longer ones print as `nEexp`."""
ACTION_COLUMNS = 5  # CALC-ACT's `.NROW` field width (block 305)


def dot(n: int) -> str:
    """FORTH `.` ( n -- ): the number and one space. `?` is `@ .`."""
    return f"{n} "


def dot_n(n: int, exp: int, cols: int) -> str:
    """Block 304's `.N`: n with decimal exponent exp, right-aligned in cols.

    A negative exponent puts |exp| digits after a point, a positive one
    appends exp zeros; `#S` always leaves at least one digit before it.

    >>> [dot_n(n, -2, 7) for n in (0, 5, -6, 642)]
    ['   0.00', '   0.05', '  -0.06', '   6.42']
    >>> dot_n(-21, 0, 3), dot_n(7, 2, 1), dot_n(-32768, -2, 0)
    ('-21', '700', '-327.68')

    Not in the listing: a number whose text would pass MAX_NUMBER_CHARS
    (only an exponent beyond about +-57 does that) prints as its cell and
    exponent instead, exactly and short:

    >>> dot_n(5, 32767, 7), dot_n(-642, -100, 10)
    ('5E32767', ' -642E-100')
    """
    if _length(n, exp) > MAX_NUMBER_CHARS:
        return f"{n}E{exp}".rjust(cols)
    digits = str(abs(n))
    if exp < 0:
        places = do_count(cell(abs(exp)))  # `ABS 0 DO # LOOP`: once at least
        digits = digits.rjust(places + 1, "0")
        digits = digits[:-places] + "." + digits[-places:]
    elif exp > 0:
        digits += "0" * exp
    text = ("-" if n < 0 else "") + digits
    return text.rjust(cols)


def _length(n: int, exp: int) -> int:
    """How many characters `.N` would print for n (sign, digits, point)."""
    digits = len(str(abs(n)))
    if exp < 0:
        places = do_count(cell(abs(exp)))
        digits = max(digits, places + 1) + 1
    elif exp > 0:
        digits += exp
    return digits + (n < 0)


def dot_nrow(values: Iterable[int], exp: int, cols: int) -> str:
    """Block 304's `.NROW`: each value by `.N`, glued together."""
    return "".join(dot_n(v, exp, cols) for v in values)


def showpos(position: Sequence[int]) -> str:
    """Block 310's SHOWPOS: the three joints, each by `.`."""
    return "".join(dot(p) for p in position)


def show_prms(c: int, std: int) -> str:
    """Block 311's SHOW-PRMS: `C= 100 STD= 200`."""
    return f"C= {dot(c)}STD= {dot(std)}\n"


_INPUT_LABELS = {0: "X", 2: "Y", 4: "Z"}


def show_net(x, w, s, y, exps, labels: dict[int, str] | None = None) -> str:
    """Block 310's SHOW-NET: one row per input, then the S and Y rows.

    `w` is indexed w[j][i] (cell j, input i); row i lists w[0][i]..w[n][i].
    `exps` maps 'x', 'w', 's', 'y' to their exponents. `labels` names
    input rows (default X, Y and Z at rows 0, 2 and 4, as the listing).
    """
    lines = []
    margin = " " * (COLUMNS + 3)
    for i, xi in enumerate(x):
        label = (_INPUT_LABELS if labels is None else labels).get(i, " ")
        weights = dot_nrow((wj[i] for wj in w), exps["w"], COLUMNS)
        lines.append(f"{label}{dot_n(xi, exps['x'], COLUMNS)}  {weights}\n")
    lines.append("\n")
    lines.append(margin + dot_nrow(s, exps["s"], COLUMNS) + "\n")
    lines.append(margin + dot_nrow(y, exps["y"], COLUMNS) + "\n")
    gap = " " * (COLUMNS - 2)
    lines.append(margin + " " * (COLUMNS - 3) + "DX" + gap + "DY" + gap + "DZ\n")
    return "".join(lines)


def critic_row(v: Sequence[int], vexp: int) -> str:
    r"""SHOW-NET's extension with the critic on: its weights v_i, one per input.

    Not in the listing; printed after SHOW-NET's table, aligned with its
    weights, in its field width (v in payoff units: VEXP 0).

    >>> critic_row([12, -3], 0)
    'V              12     -3\n'
    """
    return "V" + " " * (COLUMNS + 2) + dot_nrow(v, vexp, COLUMNS) + "\n"


HIDDEN_LINE = "HIDDEN LAYER\n"


def show_hidden(x, w, s, y, exps) -> str:
    """SHOW-NET's hidden layer (not in the listing): block 310's table for it.

    The title line, then as :func:`show_net` one row per input X with the
    hidden elements' weights, S and Y, under the names H1..Hn. The output
    layer's table follows it, its input rows labelled H (the hidden Y).

    >>> exps = {"x": -2, "w": -2, "s": -2, "y": -2}
    >>> print(show_hidden([25, 25], [[10, -20]], [-5], [-100], exps))
    HIDDEN LAYER
    X   0.25     0.10
        0.25    -0.20
    <BLANKLINE>
                -0.05
                -1.00
                   H1
    <BLANKLINE>
    """
    table = show_net(x, w, s, y, exps).splitlines(keepends=True)[:-1]
    names = "".join(f"H{j + 1}".rjust(COLUMNS) for j in range(len(s)))
    return HIDDEN_LINE + "".join(table) + " " * (COLUMNS + 3) + names + "\n"


HIDDEN_LABELS = dict.fromkeys(range(32), "H")
"""The output layer's input rows under a hidden layer: each a hidden Y."""


def step_line(nsteps: int, position: Sequence[int]) -> str:
    """SHOW-STATE's first line (block 310)."""
    return f"STEP NUMBER {dot(nsteps)}POSITION = {showpos(position)}\n"


def payoff_line(p: int, pold: int, r: int) -> str:
    """SHOW-STATE's LONG-mode payoff line (block 310)."""
    return f"PAYOFF= {dot(p)}OLD PAYOFF= {dot(pold)}REINFORCEMENT= {dot(r)}\n"


def very_short_line(nsteps: int, position: Sequence[int]) -> str:
    """The line STEPS prints after a VERY-SHORT run (block 317): no `=`."""
    return f"STEP NUMBER {dot(nsteps)}POSITION {showpos(position)}\n"


def sense_line(position: Sequence[int]) -> str:
    """SENSE in LONG mode (block 313)."""
    return f"SENSES RETURNED POSITION {showpos(position)}\n"


def action_line(y: Sequence[int], yexp: int) -> str:
    """CALC-ACT in LONG mode (block 305): five columns, so values glue."""
    return "NETWORK GENERATED THE ACTION (DX,DY,DZ)= " + dot_nrow(y, yexp, ACTION_COLUMNS) + "\n"


def act_from(position: Sequence[int]) -> str:
    """ACT in LONG mode, before the move (block 313)."""
    return f"ARM MOVED FROM POSITION {showpos(position)}TO "


def act_to(position: Sequence[int]) -> str:
    """ACT in LONG mode, after the move (block 313)."""
    return f"{showpos(position)}\n"


def eval_line(p: int) -> str:
    """EVAL in LONG mode (block 313)."""
    return f"DISTANCE ENCODER RETURNED {dot(p)}\n"


def learn_line(r: int) -> str:
    """LEARN-NET in LONG mode (block 306)."""
    return f"NETWORK WEIGHTS UPDATED USING REINFORCEMENT OF {dot(r)}\n"


GOAL_LINE = "GOAL IS 0 0 0 \n"  # INIT, block 317


def types(a: int, b: int, ea: int, eb: int, er: int) -> str:
    """Block 302's TYPES under DEBUG: a new line, then the `*E` operands."""
    return "\n" + "".join(dot(v) for v in (a, b, ea, eb, er))


def d1(value: int) -> str:
    """Block 305's D1 under DEBUG: `." = " DUP .`."""
    return f"= {dot(value)}"


_HELP_LINES = (
    "MOVE-TO MOVES ARM TO GIVEN POSITION (X Y Z MOVE-TO) ",
    "INIT RESETS THE NETWORK VARS TO ZERO (INIT) ",
    "STEPS RUNS THE EXPERIMENT FOR N STEPS (N STEPS) ",
    "LONG SHOW ALL DETAILS OF EACH STEP (LONG) ",
    "SHORT JUST SHOW POSITION AT EACH STEP (SHORT) ",
    "VERY-SHORT SHOW NOTHING AT EACH STEP (VERY-SHORT) ",
    "SHOW-NET DISPLAYS CURRENT STATE OF NET (SHOW-NET) ",
    "TEST FIND THE EQUILIBRIUM POSITION OF THE NET (TEST) ",
)

HELP_TEXT = (
    "\n" + " " * 10 + "AVAILABLE COMMANDS:\n" + "".join(line + "\n" for line in _HELP_LINES) + "\n"
)
"""Block 319's HELP, with the listing's single spaces."""
