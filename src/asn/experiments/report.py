"""One page of every experiment: what `asn report` runs and writes.

Not a word of the listing. Each experiment of "Beyond 1982" is a
:class:`Section`: its library call with the sizes bound, the function that
prints its table, the command line that reproduces it alone, and the files
its figures go to. :func:`run_sections` runs them in turn or side by side
(each on a thread of its own, their tasks sharing one executor), timing
each (an experiment that cannot run here, the gantry without MuJoCo say,
is a section that says why), the outcomes in the sections' order either
way; :func:`page` writes the one self-contained Markdown
page: the command line, the package version, each section's table (with
its intervals, control and bound, as the experiment prints them), figures
and time.

>>> s = Section("twice", "two of each", lambda: {"n": 2}, lambda d: f"n = {d['n']}\\n", "asn x")
>>> [o.table for o in run_sections([s], clock=iter([0.0, 1.5]).__next__)]
['n = 2\\n']
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

__all__ = ["Section", "Outcome", "run_sections", "page"]

Clock = Callable[[], float]


@dataclass(frozen=True)
class Section:
    """One experiment of the page.

    `run()` returns its JSON document, `table(document)` the printed table;
    `command` is the `asn` command line that reproduces it alone; `skip`, if
    not empty, says why it does not run here (and it is not run).
    """

    name: str
    title: str
    run: Callable[[], dict]
    table: Callable[[dict], str]
    command: str
    skip: str = ""


@dataclass
class Outcome:
    """A section as run: its document and table, its time in seconds, why it
    did not run (`skipped`) or failed (`failed`), and the figures written."""

    section: Section
    document: dict | None = None
    table: str = ""
    seconds: float = 0.0
    skipped: str = ""
    failed: str = ""
    figures: list[str] = field(default_factory=list)


def run_sections(
    sections: Sequence[Section],
    clock: Clock | None = None,
    progress: Callable[[int, int], None] | None = None,
    side_by_side: bool = False,
) -> list[Outcome]:
    """Each section run and timed (its run, not the formatting of its
    table), in turn or `side_by_side`, the outcomes in the order of
    `sections`; `progress(done, total)` counts sections as they end. An
    extra not installed (ImportError) skips its section, saying why; an
    error of one section (ValueError, OSError, RuntimeError) is written in
    its place; the others still run."""
    import time

    now = clock or time.monotonic
    if side_by_side:
        return _side_by_side(sections, now, progress)
    out = []
    for k, section in enumerate(sections):
        out.append(_run_one(section, now))
        if progress is not None:
            progress(k + 1, len(sections))
    return out


def _side_by_side(
    sections: Sequence[Section], now: Clock, progress: Callable[[int, int], None] | None
) -> list[Outcome]:
    """Each section on a thread of its own (daemon threads: Ctrl-C does not
    wait for them); the outcomes in the order of `sections`."""
    import queue
    import threading

    ended: queue.Queue[tuple[int, Outcome | BaseException]] = queue.Queue()

    def one(k: int, section: Section) -> None:
        try:
            ended.put((k, _run_one(section, now)))
        except BaseException as error:  # handed to the caller's thread, raised there
            ended.put((k, error))

    for k, section in enumerate(sections):
        threading.Thread(target=one, args=(k, section), daemon=True).start()
    out: list[Outcome | None] = [None] * len(sections)
    for done in range(1, len(sections) + 1):
        k, outcome = ended.get()
        if isinstance(outcome, BaseException):
            raise outcome
        out[k] = outcome
        if progress is not None:
            progress(done, len(sections))
    return [o for o in out if o is not None]


def _run_one(section: Section, now: Clock) -> Outcome:
    if section.skip:
        return Outcome(section, skipped=section.skip)
    start = now()
    try:
        document = section.run()
    except ImportError as error:  # an extra not installed: the section says which
        return Outcome(section, seconds=now() - start, skipped=str(error).rstrip("."))
    except (ValueError, OSError, RuntimeError) as error:
        return Outcome(section, seconds=now() - start, failed=f"{type(error).__name__}: {error}")
    seconds = now() - start
    return Outcome(section, document, section.table(document), seconds)


def page(
    outcomes: Sequence[Outcome],
    *,
    command_line: str,
    version: str,
    quick: bool,
    note: str = "",
    wall: float | None = None,
) -> str:
    """The Markdown page: a heading with the command line, the version and
    the total time (the sections' times added, or the `wall` time of
    sections run side by side), then a section per experiment."""
    if wall is None:
        total = _seconds(sum(o.seconds for o in outcomes))
    else:
        total = f"{_seconds(wall)} (the sections side by side, each timed on its own clock)"
    lines = [
        "# The laboratory's answers: every experiment of Beyond 1982",
        "",
        f"- command: `{command_line}`",
        f"- package version: {version}",
        f"- total time: {total}",
    ]
    if quick:
        lines.append(
            "- **quick run**: small counts, so the intervals are wide; each section's"
            " command line reproduces it, and without `--quick` each runs at its default size"
        )
    if note:
        lines.append(f"- {note}")
    for outcome in outcomes:
        lines += ["", *_section(outcome)]
    return "\n".join(lines) + "\n"


def _section(outcome: Outcome) -> list[str]:
    s = outcome.section
    lines = [f"## {s.name}: {s.title}", ""]
    if outcome.skipped:
        return lines + [f"Not run: {outcome.skipped}."]
    if outcome.failed:
        return lines + [f"Failed: {outcome.failed}", "", f"Command: `{s.command}`"]
    lines += ["```text", outcome.table.rstrip("\n"), "```", ""]
    lines += [f"![{name}]({name})" for name in outcome.figures]
    if outcome.figures:
        lines.append("")
    lines.append(f"Time: {_seconds(outcome.seconds)}. Reproduce: `{s.command}`")
    return lines


def _seconds(seconds: float) -> str:
    """A duration as "12.3 s" (under a minute once rounded to tenths) or
    "4 min 05 s" (rounded to whole seconds).

    >>> _seconds(12.34), _seconds(59.96), _seconds(60.6), _seconds(245)
    ('12.3 s', '1 min 00 s', '1 min 01 s', '4 min 05 s')
    """
    if round(seconds, 1) < 60:
        return f"{seconds:.1f} s"
    minutes, rest = divmod(int(round(seconds)), 60)
    return f"{minutes} min {rest:02d} s"
