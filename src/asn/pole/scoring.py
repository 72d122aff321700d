"""How a pole run is scored: BSA83's run cap and its padding, the bins of Figure 4.

Ports no FORTH block.  Barto, Sutton and Anderson 1983, p. 843: "Runs
consisted of 100 trials unless the run's duration exceeded 500 000 time
steps (approximately 2.8 h of simulated real time), in which case the run
was terminated."  The cap is on the run's total steps, not on one trial.
The interrupted trial and the trials that never ran are filled in as the
paper fills them: "If the duration of the trial that was underway when the
run was interrupted was less than the duration of the immediately preceding
(and therefore complete) trial, then we assigned to fictitious remaining
trials the duration of that preceding trial.  Otherwise, we assigned to
fictitious remaining trials the duration of the last trial when it was
interrupted."  We read the interrupted trial as one of those filled in (the
paper's reason, "to prevent any short interrupted trials from producing
deceptively low averages", applies to it first), so each of them counts
``max(steps it ran, the preceding trial)``.  Figures 4 and 5 plot "a single
point ... for each bin of five trials giving the number of time steps until
failure averaged over those five trials" (:func:`bins`).

The second measure, :func:`trial_reaching`, is the older reading: the first
trial that lasts the cap by itself (a trial of 500,000 steps), which a run
may reach long after its total passed 500,000 steps.

>>> run_capped([200_000, 250_000, 100_000], trials=5)
([200000, 250000, 250000, 250000, 250000], 3)
>>> run_capped([30, 40, 50], trials=3)
([30, 40, 50], None)
>>> bins([[1, 2, 3, 4, 5, 10, 20, 30, 40, 50]]).tolist()
[[3.0, 30.0]]
>>> trial_reaching([10, 500_000, 500_000], 500_000)
2
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

RUN_CAP = 500_000
"""BSA83's cap on a run's duration, in time steps of 0.02 s."""

TRIALS = 100
"""BSA83's trials a run."""

GYM_STEPS = 500
"""Gymnasium's CartPole-v1 truncation (its registered max_episode_steps)."""

BIN = 5
"""Figure 4's trials a point."""


def run_capped(
    lengths: Sequence[int], trials: int = TRIALS, cap: int = RUN_CAP
) -> tuple[list[int], int | None]:
    """A run's `trials` trial lengths as BSA83 score them, and the trial the cap interrupted.

    `lengths` are the run's trials as simulated, in order, each until its
    failure; they must be known until the run's total passes `cap` (a
    simulation that stops a run when one trial reaches `cap` steps gives
    them).  The run stops after its cap-th step: the trial under way then,
    and every later trial, count max(the steps it ran, the trial before it).
    The trial number is None when the run ran all its trials.
    """
    scored: list[int] = []
    total = 0
    for length in lengths[:trials]:
        if total + length > cap:
            ran = cap - total
            filled = max([ran, *scored[-1:]])  # and the trial before, where there is one
            interrupted = len(scored) + 1
            return scored + [filled] * (trials - len(scored)), interrupted
        scored.append(int(length))
        total += length
    if len(scored) < trials:
        raise ValueError(f"a run of {len(scored)} trials under the cap cannot give {trials}")
    return scored, None


def bins(lengths, width: int = BIN) -> np.ndarray:
    """Each run's mean over consecutive bins of `width` trials (a last, shorter bin if any)."""
    rows = np.atleast_2d(np.asarray(lengths, dtype=float))
    starts = range(0, rows.shape[1], width)
    return np.stack([rows[:, s : s + width].mean(axis=1) for s in starts], axis=1)


def trial_reaching(lengths: Sequence[int], cap: int) -> int | None:
    """The first trial (from 1) that lasted `cap` steps, or None."""
    for number, length in enumerate(lengths, start=1):
        if length >= cap:
            return number
    return None
