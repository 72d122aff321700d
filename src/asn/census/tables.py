"""The census and sweep summaries as text tables for the terminal.

Not in the listing. Tables read :func:`asn.census.summarize`'s plain-JSON
summaries only, so a summary read back from a JSON file prints the same.
Shares of runs are percentages with one decimal; a share above zero never
prints as 0.0% (:func:`share`).

Every table fits :data:`WIDTH` columns by default: the reference run's
figures and the most common ends of the frozen runs go to tables of their
own, and the prose is wrapped. With ``wide=True`` the reference run and the
ends are columns of the main tables, one line per row (108 columns for
Appendix A's census).
"""

from __future__ import annotations

import textwrap

from asn.census.session import TAIL
from asn.census.statistics import QUANTILES, quantile_name

WIDTH = 80
"""The columns of a standard terminal, which the default tables fit."""


def format_census(summary: dict, wide: bool = False) -> str:
    """The census as tables for the terminal: within 80 columns, or `wide`."""
    if wide:
        return _wide_census(summary)
    s = summary["session"]
    runs = summary["runs"]
    lines = _prose(
        f"ASN census: {runs:,} RND state{'s' if runs != 1 else ''}{_effective(summary)}, "
        f"C {s['c']}, STD {s['std']}, {s['learn_steps'][-1]:,} learning steps "
        f"from {position(s['start'])}; distance: Euclidean, to the goal 0 0 0 "
        "(square root of the exact payoff)"
    )
    lines += [""] + _learn_lines(summary, wide=False) + _reference_lines(summary)
    lines += [""] + _prose(
        f"frozen runs: 0 C ! 0 STD !, {s['frozen_steps']} STEPS from each start; "
        f"period from the last {TAIL} positions"
    )
    lines += [""] + _frozen_lines(summary, wide=False) + [""] + _ends_lines(summary)
    if summary["frozen"] and "appendix_a_end" in summary["frozen"][0]:
        lines += [""] + _narrow_appendix_lines(summary)
    return "\n".join(lines) + "\n"


def _effective(summary: dict) -> str:
    """ " (N effective)" where the summary has the states' n_effective."""
    found = summary.get("n_effective")
    return "" if found is None else f" ({found['n_effective']:,.0f} effective)"


def _prose(text: str) -> list[str]:
    return textwrap.wrap(text, WIDTH)


def _reference_lines(summary: dict) -> list[str]:
    """The reference run after each checkpoint: its distance, percentile and position."""
    ref = summary["reference"]
    if ref is None:
        return []
    lines = ["", f"rnd {ref}: distance (percentile) and position"]
    for entry in summary["learn"]:
        r = entry["reference_run"]
        lines.append(
            f"{entry['steps']:>7}  {r['distance']:.2f} ({r['percentile']:.1f}%) "
            f"at {position(r['position'])}"
        )
    return lines


def _ends_lines(summary: dict) -> list[str]:
    """The most common ends of each start's frozen runs, as many as fit."""
    runs = summary["runs"]
    lines = [f"{'start':<13}most common ends"]
    for entry in summary["frozen"]:
        row = f"{position(entry['start']):<13}"
        for k, e in enumerate(entry["ends"][:3]):
            item = (", " if k else "") + f"{position(e['position'])} {share(e['count'], runs)}"
            if len(row + item) > WIDTH:
                break
            row += item
        lines.append(row)
    return lines


def _narrow_appendix_lines(summary: dict) -> list[str]:
    runs, ref = summary["runs"], summary["reference"]
    lines = _prose(
        "Appendix A's printed ends, the runs that end there"
        + (f", and where rnd {ref} ends:" if ref is not None else ":")
    )
    head = f"{'start':<13}{'printed':<11}{'ended there':<17}"
    lines.append((head + (f"rnd {ref}" if ref is not None else "")).rstrip())
    for entry in summary["frozen"]:
        row = (
            f"{position(entry['start']):<13}{position(entry['appendix_a_end']):<11}"
            f"{count(entry['runs_ending_there'], runs):<17}"
        )
        if "reference_run" in entry:
            r = entry["reference_run"]
            row += f"{position(r['end'])}, {period_name(r['period'])}"
        lines.append(row.rstrip())
    return lines


def _wide_census(summary: dict) -> str:
    """The census in one table per phase, a line per row (up to 108 columns)."""
    s = summary["session"]
    runs = summary["runs"]
    lines = [
        f"ASN census: {runs:,} RND state{'s' if runs != 1 else ''}{_effective(summary)}, "
        f"C {s['c']}, STD {s['std']}, {s['learn_steps'][-1]:,} learning steps "
        f"from {position(s['start'])}",
        "distance: Euclidean, to the goal 0 0 0 (square root of the exact payoff)",
        "",
    ]
    lines += _learn_lines(summary)
    lines += [
        "",
        f"frozen runs: 0 C ! 0 STD !, {s['frozen_steps']} STEPS from each start; "
        f"period from the last {TAIL} positions",
        "",
    ]
    lines += _frozen_lines(summary)
    if summary["frozen"] and "appendix_a_end" in summary["frozen"][0]:
        lines += [""] + _appendix_lines(summary)
    return "\n".join(lines) + "\n"


def _learn_lines(summary: dict, wide: bool = True) -> list[str]:
    runs, ref = summary["runs"], summary["reference"]
    head = (
        f"{'after':>7} " + "".join(f"{quantile_name(q):>8}" for q in QUANTILES) + f"{'at goal':>9}"
    )
    if not wide:
        ref = None
    if ref is not None:
        head += f"   rnd {ref}: distance (percentile)"
    lines = [head]
    for entry in summary["learn"]:
        q = entry["distance_quantiles"]
        row = f"{entry['steps']:>7} " + "".join(f"{v:8.2f}" for v in q.values())
        row += f"{share(entry['at_goal'], runs):>9}"
        if ref is not None and "reference_run" in entry:
            r = entry["reference_run"]
            row += f"   {r['distance']:.2f} ({r['percentile']:.1f}%) at {position(r['position'])}"
        lines.append(row)
    return lines


def _frozen_lines(summary: dict, wide: bool = True) -> list[str]:
    runs = summary["runs"]
    lines = [
        f"{'start':<13}{'stopped':>9}{'oscill.':>9}{'cycle':>7}{'unsett.':>9}"
        f"{'median d':>10}" + ("   most common ends" if wide else "")
    ]
    for entry in summary["frozen"]:
        ends = ", ".join(
            f"{position(e['position'])} {share(e['count'], runs)}" for e in entry["ends"][:3]
        )
        row = (
            f"{position(entry['start']):<13}{share(entry['stopped'], runs):>9}"
            f"{share(entry['oscillating'], runs):>9}"
            f"{share(entry['cycle'], runs):>7}"
            f"{share(entry['unsettled'], runs):>9}"
            f"{entry['distance_quantiles']['median']:10.2f}"
        )
        lines.append(row + (f"   {ends}" if wide else ""))
    return lines


def _appendix_lines(summary: dict) -> list[str]:
    runs, ref = summary["runs"], summary["reference"]
    lines = [
        "Appendix A's printed ends, the runs that end there"
        + (f", and where rnd {ref} ends:" if ref is not None else ":")
    ]
    for entry in summary["frozen"]:
        row = (
            f"{position(entry['start']):<13}printed "
            f"{position(entry['appendix_a_end']):<10}"
            f"ended there: {count(entry['runs_ending_there'], runs):<14}"
        )
        if "reference_run" in entry:
            r = entry["reference_run"]
            row += f"rnd {ref}: {position(r['end'])}, {period_name(r['period'])}"
        lines.append(row)
    return lines


def format_sweep(summaries: list[dict], wide: bool = False) -> str:
    """A sweep as a table: one line per (C, STD); narrower columns unless `wide`."""
    if not summaries:
        return ""
    first = summaries[0]
    steps = [e["steps"] for e in first["learn"]]
    ref = first["reference"]
    title = (
        f"ASN sweep: {first['runs']:,} RND states per point; "
        "distance: Euclidean, to the goal (median over runs)"
    )
    note = (
        "stopped/oscill./other: shares of all frozen runs; AppA end: share "
        "ending where Appendix A's run ends"
    )
    w = SWEEP_WIDE if wide else SWEEP_NARROW
    head = f"{'C':>6}{'STD':>6}" + "".join(f"{'d@' + str(n):>{w['d']}}" for n in steps)
    head += f"{'stopped':>{w['share']}}{'oscill.':>{w['share']}}{'other':>8}{'AppA end':>10}"
    if ref is not None:
        head += f"{'rnd ' + str(ref) + ' d':>{w['ref']}}"
    lines = ([title] if wide else _prose(title)) + ["", head]
    lines += [_sweep_row(summary, ref, w) for summary in summaries]
    lines += [""] + ([note] if wide else _prose(note))
    return "\n".join(lines) + "\n"


SWEEP_WIDE = {"d": 9, "share": 9, "ref": 14}
SWEEP_NARROW = {"d": 8, "share": 8, "ref": 12}
"""The sweep's column widths: two checkpoints fit 80 columns narrow (74), 80 wide."""


def _sweep_row(summary: dict, ref, w: dict) -> str:
    frozen = summary["frozen"]
    runs = summary["runs"] * max(1, len(frozen))
    p = summary["session"]
    row = f"{p['c']:>6}{p['std']:>6}"
    row += "".join(f"{e['distance_quantiles']['median']:{w['d']}.2f}" for e in summary["learn"])
    stopped = sum(e["stopped"] for e in frozen)
    oscillating = sum(e["oscillating"] for e in frozen)
    other = sum(e["cycle"] + e["unsettled"] for e in frozen)
    there = "-"
    if "appendix_a_end" in frozen[0]:
        there = share(sum(e["runs_ending_there"] for e in frozen), runs)
    row += f"{share(stopped, runs):>{w['share']}}{share(oscillating, runs):>{w['share']}}"
    row += f"{share(other, runs):>8}{there:>10}"
    if ref is not None:  # (then every entry has its reference_run)
        row += f"{summary['learn'][-1]['reference_run']['distance']:{w['ref']}.2f}"
    return row


def period_name(period: int) -> str:
    """A frozen run's period in words.

    >>> [period_name(k) for k in (0, 1, 2, 3)]
    ['unsettled', 'stopped', 'oscillating', 'cycle of 3']
    """
    return {0: "unsettled", 1: "stopped", 2: "oscillating"}.get(period, f"cycle of {period}")


def share(count: int, runs: int) -> str:
    """A count as a percentage of runs; never 0.0% for a count above zero.

    >>> share(1, 3), share(1, 65536), share(0, 7)
    ('33.3%', '<0.1%', '0.0%')
    """
    percent = 100.0 * count / runs
    if 0 < percent < 0.05:
        return "<0.1%"
    return f"{percent:.1f}%"


def count(n: int, runs: int) -> str:
    """A count and its share: "1,234 (1.9%)"."""
    return f"{n:,} ({share(n, runs)})"


def position(values) -> str:
    """A position as the listing prints one: "0 2 -3"."""
    return " ".join(str(int(v)) for v in values)
