"""Infrequent evaluation, eligibility traces and the adaptive critic.

Ports no FORTH block: block 306's REINF (R = POLD - P after every step)
and UPDATE-WS (w_ji += x_i * y_j * R * C) are the 1982 special case of the
three options of section 4 of the report, "an evaluation was available
after every movement" being what it proposed to drop. :class:`Learning` is
the machine's part of them; :mod:`asn.batch.general` repeats its arithmetic
over arrays. The 1982 configuration never builds one (the machine runs
block 306 as before).

The schedules (``evaluation``; R in payoff units, PEXP 0)
----------------------------------------------------------
EVAL still computes P after every step (it is shown and recorded); the
schedule decides what reaches R:

- ``"every-step"``: R = POLD - P (block 306), TRACES after every step.
- ``"every"``: a step is a reading when NSTEPS (after STEPS' increment,
  read as unsigned 0..65535) is a multiple of ``eval_every``. On a reading
  R = POLD - P and TRACES sets POLD = P; on any other step R = 0 and POLD
  keeps the last reading. MOVE-TO and INIT read as always (POLD = P).
- ``"goal"``: R = GOAL_PAYOFF (+100) if the step ends with every joint
  within ``goal_radius`` joint units of the goal (|p_i - g_i| <= radius,
  unwrapped); else FAILURE_PAYOFF (-100) if any joint ends outside
  -RANGE..RANGE; else -``step_cost`` (0 by default). Nothing resets: the
  arm goes on from where it is.
  TRACES after every step (POLD = P, unused).
- ``"delayed"``: the 1982 R = POLD - P of step t is R at step t + delay;
  the first ``delay`` steps after ZERO-NET get 0. The queue holds ``delay``
  cells, oldest first.

In fixed arithmetic R is a cell (POLD - P wrapped, as REINF's `-`); in the
float variant a float64, the same values without wrap.

The eligibility traces (``trace`` = delta in hundredths, 1..99)
---------------------------------------------------------------
The ASE of Barto, Sutton and Anderson 1983 ("Neuronlike adaptive elements
that can solve difficult learning control problems", IEEE Trans. SMC-13,
834-846): the weights learn from a decaying record of y*x instead of the
step's own y*x, so that a reinforcement also credits earlier actions::

    e_ji(t) = delta * e_ji(t-1) + (1 - delta) * y_j(t) * x_i(t)
    w_ji   += e_ji(t) * R(t) * C

(delta 0 gives block 306's rule; ``trace=0`` runs block 306 itself). In
fixed arithmetic e is a cell of exponent EEXP -4 (x*y <= 1.00 is at most
10000) and each step is one `*/` that truncates toward zero and wraps, as
a FORTH `*/` would::

    e  = e delta 100 */  +  x y * (100 - delta) 100 */      exponent -4
    dw = e R 100 */  C 10000 */                              exponent -2 (W's)

The adaptive critic (``critic=True``)
-------------------------------------
BSA83's ACE (see :mod:`asn.pole.ace`, its pole version): a prediction
p = v . x and the internal reinforcement R_hat = r + gamma*p(t) - p(t-1),
r being the schedule's R, used by UPDATE-WS in place of R (R holds R_hat).
In a step, x(t) is SENSE's input and x(t+1) the inputs of the position
(and velocity) ACT has just computed, encoded as SENSE will encode them;
p(t-1) = v . x(t) and p(t) = v . x(t+1) are both read with the weights of
now, as BSA83's program does. Then, in :class:`asn.pole.ace.Critic`'s order::

    xbar_i += (1 - lam) * x_i(t)
    R_hat   = r + gamma * (v . x(t+1)) - v . x(t)
    v_i    += beta * R_hat * xbar_i
    xbar_i *= lam

with beta, gamma and lam = ``beta``, ``gamma``, ``critic_trace`` / 100.
Fixed arithmetic: v is a cell of exponent VEXP 0 (payoff units), p and
R_hat cells of PEXP 0, xbar a cell of exponent -4::

    p     = sum_i v_i x_i 100 */            each term truncated, wrapped +
    R_hat = r  p gamma 100 */ +  p(t-1) -   wrapped
    v_i   = v_i + (xbar_i beta 100 */) R_hat 10000 */
    xbar_i = xbar_i + x_i (100 - lam) *,  after: xbar_i lam 100 */

The payoff critic (``critic_kind="payoff"``)
--------------------------------------------
Section 4's "additional element that learns to predict an evaluation for
each state": p = v . x as above, x the inputs of the position ACT has
left (the ASN's X, or ``critic_encoder``'s boxes or tiles of it). After
the schedule's R::

    reading:  v_i += beta (P - p) x_i / |x|^2     R, POLD: the schedule's
    else:     R = POLD - p,  POLD = p            v unchanged

so a reading moves the prediction of its state by beta of its error, and
between readings the prediction stands in for P (TRACES then sets POLD =
P at the next reading). Fixed arithmetic: ``step = P p - beta 100 */``
(wrapped), N = the wrapped sum of `x_i x_i 100 */` (at least 1), v_i =
v_i + `step x_i N */`; the float variant divides by sum x_i**2. xbar is
kept at zero.

Every cell wraps to 16 bits as FORTH's would: a v near 32767 turns
negative, and so does a p of inputs whose terms sum past 32767. A step of
v smaller than one payoff unit truncates to 0 (the float variant keeps
it). The exponents are these whatever WEXP..PEXP are set to. The float
variant computes the same formulas in float64, sums in index order.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from asn.cells import add, cell, mul, star_slash, sub, ucell
from asn.core.config import RANGE, Config

__all__ = ["Learning", "GOAL_PAYOFF", "FAILURE_PAYOFF", "VEXP", "reads"]

GOAL_PAYOFF = 100
"""R on a step that ends at the goal ("goal" evaluation), payoff units."""
FAILURE_PAYOFF = -100
"""R on a step that ends outside the workspace ("goal" evaluation)."""
VEXP = 0
"""The exponent of the critic's weights (SHOW-NET's V row prints them so)."""


def reads(config: Config, nsteps: int) -> bool:
    """Is step NSTEPS a reading of the payoff? Always, but with "every".

    >>> c = Config(evaluation="every", eval_every=3)
    >>> [reads(c, n) for n in (1, 2, 3, 6, -32768)]
    [False, False, True, True, False]
    """
    return config.evaluation != "every" or ucell(nsteps) % config.eval_every == 0


def at_goal(config: Config, position: Sequence, goal: Sequence) -> bool:
    """Every joint within goal_radius of the goal (unwrapped)."""
    radius = config.goal_radius
    return all(abs(p - g) <= radius for p, g in zip(position, goal, strict=True))


def outside(position: Sequence) -> bool:
    """Some joint outside the workspace -RANGE..RANGE."""
    return any(abs(p) > RANGE for p in position)


class Learning:
    """The state and the arithmetic of one machine's schedule, traces and critic.

    ``e`` (cells x the output layer's inputs), ``he`` (the hidden layer's
    traces, hidden x inputs, with a hidden layer), ``v`` and ``xbar``
    (inputs) and ``queue`` (``delay`` values, oldest first) are lists:
    cells, or floats in the float variant. Only the parts the configuration
    uses are kept.
    """

    def __init__(self, config: Config):
        self.config = config
        self.float = config.arithmetic == "float"
        self.zero()

    # -- state ---------------------------------------------------------------
    def zero(self) -> None:
        """ZERO-NET's share: traces, critic weights and the queue to zero."""
        config, zero = self.config, (0.0 if self.float else 0)
        # cells, or floats in the float variant
        self.e: list[list[Any]] = _traces(config, config.cells, config.output_inputs, zero)
        self.he: list[list[Any]] = _traces(config, config.hidden, config.inputs, zero)
        self.v: list[Any] = [zero] * config.critic_inputs
        self.xbar: list[Any] = [zero] * config.critic_inputs
        self.queue: list[Any] = [zero] * config.delay if config.evaluation == "delayed" else []

    def snapshot(self) -> tuple:
        e, he = ([row[:] for row in rows] for rows in (self.e, self.he))
        return (e, self.v[:], self.xbar[:], self.queue[:], he)

    def restore(self, saved: tuple) -> None:
        self.e, self.v, self.xbar, self.queue, self.he = saved

    def to_dict(self) -> dict[str, Any]:
        """The state as JSON lists (the parts in use; copies); "he" only
        with a hidden layer and traces."""
        e, v, xbar, queue, he = self.snapshot()
        data = {"e": e, "v": v, "xbar": xbar, "queue": queue}
        if self.config.hidden and self.config.trace:
            data["he"] = he
        return data

    def load(self, data: dict[str, Any]) -> None:
        """Take the fields :meth:`to_dict` gave (already checked)."""
        self.e = [list(row) for row in data["e"]]
        self.he = [list(row) for row in data.get("he", [])]
        self.v, self.xbar, self.queue = (list(data[k]) for k in ("v", "xbar", "queue"))

    # -- REINF -----------------------------------------------------------------
    def reinforcement(self, p, pold, nsteps: int, position: Sequence, goal: Sequence):
        """The schedule's R for this step (see the module's docstring)."""
        config = self.config
        change = (pold - p) if self.float else sub(pold, p)
        kind, zero = config.evaluation, (0.0 if self.float else 0)
        if kind == "every-step":
            return change
        if kind == "every":
            return change if reads(config, nsteps) else zero
        if kind == "goal":
            if at_goal(config, position, goal):
                return zero + GOAL_PAYOFF
            if outside(position):
                return zero + FAILURE_PAYOFF
            return zero - config.step_cost
        arrived = self.queue[0]
        self.queue = self.queue[1:] + [change]
        return arrived

    def criticize(self, r, x: Sequence, x_next: Sequence):
        """The critic's step from x(t) to x(t+1) with reinforcement r: R_hat."""
        if self.float:
            return self._criticize_float(r, x, x_next)
        config = self.config
        lam = config.critic_trace
        self.xbar = [cell(b + mul(100 - lam, xi)) for b, xi in zip(self.xbar, x, strict=True)]
        old_p = self.predict(x)
        p = self.predict(x_next)
        r_hat = sub(add(r, star_slash(p, config.gamma, 100)), old_p)
        self.v = [
            cell(vi + star_slash(star_slash(b, config.beta, 100), r_hat, 10000))
            for vi, b in zip(self.v, self.xbar, strict=True)
        ]
        self.xbar = [star_slash(b, lam, 100) for b in self.xbar]
        return r_hat

    def stand_in(self, r, p, pold, reading: bool, x_next: Sequence):
        """The payoff critic's step: (R, POLD) after it (see the module's docstring).

        On a reading v learns toward P and R, POLD stay the schedule's; on
        any other step the prediction stands in for P: R = POLD - P_hat and
        POLD = P_hat.
        """
        if reading:
            self.learn_payoff(p, x_next)
            return r, pold
        estimate = self.predict(x_next)
        change = (pold - estimate) if self.float else sub(pold, estimate)
        return change, estimate

    def learn_payoff(self, p, x: Sequence) -> None:
        """v += beta (P - v . x) x / |x|^2: a reading moves the prediction of
        x by beta of its error (in fixed, |x|^2 = N, the sum of `x x 100 */`)."""
        error = (p - self.predict(x)) if self.float else sub(p, self.predict(x))
        if self.float:
            step = self.config.beta / 100 * error / _dot(x, x)
            self.v = [vi + step * xi for vi, xi in zip(self.v, x, strict=True)]
            return
        step, norm = star_slash(error, self.config.beta, 100), norm_cells(x)
        self.v = [add(vi, star_slash(step, xi, norm)) for vi, xi in zip(self.v, x, strict=True)]

    def predict(self, x: Sequence):
        """p = v . x: in fixed, the wrapped sum of `v x 100 */`."""
        if self.float:
            return _dot(self.v, x)
        total = 0
        for vi, xi in zip(self.v, x, strict=True):
            total = add(total, star_slash(vi, xi, 100))
        return total

    def _criticize_float(self, r: float, x: Sequence, x_next: Sequence) -> float:
        config = self.config
        beta, gamma, lam = config.beta / 100, config.gamma / 100, config.critic_trace / 100
        self.xbar = [b + (1.0 - lam) * xi for b, xi in zip(self.xbar, x, strict=True)]
        old_p = self.predict(x)
        p = self.predict(x_next)
        r_hat = r + gamma * p - old_p
        step = beta * r_hat
        self.v = [vi + step * b for vi, b in zip(self.v, self.xbar, strict=True)]
        self.xbar = [b * lam for b in self.xbar]
        return r_hat

    # -- UPDATE-WS with traces -------------------------------------------------
    def update_ws(
        self, w: list, x: Sequence, y: Sequence, r, c: int, e: list | None = None
    ) -> None:
        """e = delta e + (1 - delta) y x, then w += e R C (in place); `e` is
        the output layer's traces unless given (the hidden layer's ``he``)."""
        delta = self.config.trace
        e = self.e if e is None else e
        if self.float:
            d, rate = delta / 100, c / 10**4
            for wj, ej, yj in zip(w, e, y, strict=True):
                for i, xi in enumerate(x):
                    ej[i] = d * ej[i] + (1.0 - d) * (xi * yj)
                    wj[i] += ej[i] * r * rate
            return
        for wj, ej, yj in zip(w, e, y, strict=True):
            for i, xi in enumerate(x):
                fresh = star_slash(mul(xi, yj), 100 - delta, 100)
                ej[i] = add(star_slash(ej[i], delta, 100), fresh)
                wj[i] = add(wj[i], star_slash(star_slash(ej[i], r, 100), c, 10000))


def norm_cells(x: Sequence[int]) -> int:
    """N = the wrapped sum of `x x 100 */`, at least 1: |x|^2 in hundredths.

    >>> norm_cells([100, 0, 100, 0, 0, 100]), norm_cells([25] * 12), norm_cells([0, 9])
    (300, 72, 1)
    """
    total = 0
    for xi in x:
        total = add(total, star_slash(xi, xi, 100))
    return max(total, 1)


def _traces(config: Config, rows: int, columns: int, zero) -> list[list[Any]]:
    """A layer's traces, rows x columns of `zero`; none without ``trace``."""
    return [[zero] * columns for _ in range(rows)] if config.trace else []


def _dot(v: Sequence[float], x: Sequence[float]) -> float:
    """v . x in index order, from the first term (as the batch sums)."""
    total = v[0] * x[0]
    for vi, xi in zip(v[1:], x[1:], strict=True):
        total = total + vi * xi
    return total
