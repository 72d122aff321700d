"""A 3D printer or CNC machine as the arm: Marlin's and GRBL's G-code.

Not in the listing; it implements block 313-314's plant words on a
three-linear-joint Cartesian machine most people own. A joint unit is
`mm` millimetres along X, Y or Z from `origin` (the middle of `box` unless
stated); SENSE rounds the reported position to joint units; EVAL is the
listing's distance encoder (sum of `DUP 1 */` squares in 16-bit cells,
as the simulated arm's) computed from the reported position and the goal.

Safety: every move's target is checked against `box` (millimetres, in
the coordinates the firmware reports) before anything is sent, and a
move out of it is refused; moves are absolute (G90), each G1 naming all
three axes' targets, so no position report, right or wrong, can carry
the carriage past the box; every move carries a feed rate no faster than
`feed`, itself capped at FEED_CAP; only G1 is sent (never G0's rapid
rate). A move has one deadline, `move_timeout`, fixed as it starts.
Ctrl-C while the driver waits, and any fault in a move or a position
report (an error, no reply in time, a reply that cannot be read, a
position outside the box, a position after a move more than `tolerance`
mm from the one commanded), sends the firmware's stop (Marlin M410; GRBL
`!` then Ctrl-X), after which the driver refuses every word until it is
connected afresh: a late reply is never read as a later command's.

Marlin: `M114` until an `ok` (the board may be booting), `G21` (only
with INCH_MODE_SUPPORT; a stock build's `Unknown command` is harmless,
its units being millimetres), `G90` absolute moves, `M400` to wait for
the planner to empty (probed at connect), `G1 ... F`, `M114` for the
position (`X:.. Y:.. Z:.. E:..`). Replies `ok`; `echo:busy: processing`
while busy; `Error:...` and, after connecting, `echo:Unknown command`
are faults. A build without a command the driver needs is refused at
connect in one line naming it (MARLIN_CODES).
GRBL: a soft reset (Ctrl-X) on connect and its `Grbl X.Xx` greeting,
`G21 G90`, `G1 ... F`, `G4 P0` to wait, the `?` status report
(`<Idle|MPos:x,y,z|...>`, or 0.9's `<Idle,MPos:x,y,z,...>`). Replies
`ok`/`error:N`; `ALARM:N` and the Alarm state are faults (the driver never
unlocks: home or `$X` the machine yourself).
"""

from __future__ import annotations

import math
import re
import signal
import threading
import time
from collections.abc import Sequence
from contextlib import contextmanager
from typing import Any

from asn.cells import add, cell, star_slash, sub
from asn.core.plant import Joints, PlantError, axis_cells
from asn.plants.remote.links import LineTooLong, Link, LinkError, LinkTimeout, SerialLink

FEED_CAP = 3000.0
"""mm/min: the fastest feed the driver will ever send."""
FEED = 600.0
"""mm/min: the default feed rate of every move."""
TIMEOUT = 5.0
"""Seconds to wait for an `ok` (or a status report) to a quick command."""
MOVE_TIMEOUT = 60.0
"""Seconds a move may take before the driver stops the machine and gives up."""
TOLERANCE = 0.01
"""mm: how far a position reported after a move may be from the one
commanded (Marlin reports two decimals; GRBL its steps, within half a step
on a machine of 50 or more steps per mm)."""
MAX_SECONDS = 86400.0
"""The longest `timeout`, `move_timeout` or `quiet` (a day): more is a typo."""
MAX_MM = 1000.0
"""The largest joint unit, `mm`, in millimetres."""
MAX_BAUD = 10_000_000
GCODE_LINE = 256
"""The longest line a firmware may send (Marlin's banner lines are long)."""
QUIET = 0.2
"""Seconds without a line that mean the firmware has finished its banner
(option `quiet`)."""
AXES = "XYZ"

Box = tuple[tuple[float, float], tuple[float, float], tuple[float, float]]


class _Interrupted(Exception):
    pass


class UnknownCommand(PlantError):
    """The firmware answered `Unknown command` (Marlin) to a line."""


MARLIN_CODES = {
    # code: (what the driver uses it for, the Marlin option it needs, needed)
    "M114": ("the position report", "", True),
    "G21": ("millimetre units", "INCH_MODE_SUPPORT", False),
    "G90": ("absolute moves", "", True),
    "M400": ("waiting for a move to finish", "", True),
}
"""What the driver sends Marlin at connect (Marlin's gcode.h: G20/G21
"Requires INCH_MODE_SUPPORT"; M114, G90/G91, M400 and M410 have no
option). An optional code a build lacks is tolerated; a needed one is
refused in one line naming it and the option that enables it."""


NUMBER = r"-?\d{1,6}(?:\.\d{1,4})?"
"""A number in a position report: digits, at most one point, no exponent."""


class Firmware:
    """How one firmware's commands, replies and stop look."""

    name = ""
    stop_text = ""
    wait_command = ""

    def __init__(self, io: GcodeIO):
        self.io = io

    def start(self) -> None: ...

    def position(self) -> tuple[float, ...]:
        raise NotImplementedError

    def stop(self) -> None: ...

    def move(self, target: Sequence[float], feed: float) -> None:
        """One absolute G1 and the wait for it, both within the move's one deadline."""
        deadline = time.monotonic() + self.io.move_timeout
        words = " ".join(f"{a}{_mm(t)}" for a, t in zip(AXES, target, strict=False))
        self.io.command(f"G1 {words} F{_mm(feed)}", deadline=deadline)
        self.io.command(self.wait_command, timeout=self.io.move_timeout, deadline=deadline)


class Marlin(Firmware):
    name = "marlin"
    stop_text = "M410 quick stop"
    wait_command = "M400"
    _POSITION = re.compile(rf"X:({NUMBER}) Y:({NUMBER}) Z:({NUMBER})(?: |$)")

    def start(self) -> None:
        self.io.settle()
        self._probe("M114", lambda: self.io.sync("M114"))
        for code in ("G21", "G90", "M400"):
            self._probe(code, lambda code=code: self.io.command(code))

    def _probe(self, code: str, send) -> None:
        """Send one of MARLIN_CODES; tolerate an optional one the build lacks."""
        use, option, needed = MARLIN_CODES[code]
        try:
            send()
        except UnknownCommand:
            if not needed:
                return
            enable = f"build Marlin with {option}" if option else "every Marlin build has it"
            raise PlantError(
                f"{self.io.url}: this firmware does not know {code} ({use}), "
                f"which the driver needs: {enable}"
            ) from None

    def position(self) -> tuple[float, ...]:
        for line in self.io.command("M114"):
            if line.startswith("X:"):
                found = self._POSITION.match(line)
                if not found:
                    raise PlantError(f"{self.io.url}: unreadable position report {line[:40]!r}")
                return tuple(float(v) for v in found.groups())  # NUMBER: always a float
        raise PlantError(f"{self.io.url}: M114 gave no X: Y: Z: position")

    def stop(self) -> None:
        self.io.send(b"M410\n")


class Grbl(Firmware):
    name = "grbl"
    stop_text = "! feed hold and Ctrl-X reset"
    wait_command = "G4 P0"
    _STATUS = re.compile(
        rf"<([A-Za-z]+)(?::\d)?[|,](?:MPos|WPos):({NUMBER}),({NUMBER}),({NUMBER})[|,>]"
    )

    def start(self) -> None:
        self.io.settle()
        self.io.send(b"\x18")
        self.io.expect(lambda line: line.startswith("Grbl "), "the Grbl greeting")
        self.io.settle()
        state, _ = self.status()
        if state == "Alarm":
            raise PlantError(
                f"{self.io.url}: GRBL is in the Alarm state: home ($H) "
                "or unlock ($X) the machine yourself, then connect again"
            )
        self.io.command("G21 G90")

    def status(self) -> tuple[str, tuple[float, ...]]:
        self.io.send(b"?")
        line = self.io.expect(lambda text: text.startswith("<"), "a ? status report")
        found = self._STATUS.match(line)
        if not found:
            raise PlantError(f"{self.io.url}: unreadable status report {line[:40]!r}")
        state, *values = found.groups()
        return state, tuple(float(v) for v in values)

    def position(self) -> tuple[float, ...]:
        state, position = self.status()
        if state not in ("Idle", "Run", "Jog"):
            raise PlantError(f"{self.io.url}: GRBL is in the {state} state")
        return position

    def stop(self) -> None:
        self.io.send(b"!")
        time.sleep(0.2)  # decelerate: a reset mid-motion loses position
        self.io.send(b"\x18")


FIRMWARES = {"marlin": Marlin, "grbl": Grbl}


class GcodeIO:
    """Lines to and from the firmware: `ok`, errors, busy, alarms."""

    def __init__(
        self, link: Link, url: str, timeout: float, move_timeout: float, quiet: float = QUIET
    ):
        self.link, self.url, self.quiet = link, url, quiet
        self.timeout, self.move_timeout = timeout, move_timeout
        self.sent: list[str] = []
        self.interrupted = False
        self.firmware = ""

    def send(self, data: bytes) -> None:
        try:
            self.link.send(data)
        except LinkError as e:
            raise PlantError(f"{self.url}: {e}") from None

    def readline(self, timeout: float) -> str | None:
        """The next line, stripped; None if none came within `timeout`.

        Waits in short slices so that an interrupt is seen promptly."""
        deadline = time.monotonic() + timeout
        while True:
            if self.interrupted:
                raise _Interrupted()
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return None
            try:
                raw = self.link.readline(min(remaining, 0.1))
            except LinkTimeout:
                continue
            except LinkError as e:
                raise PlantError(f"{self.url}: {e}") from None
            return raw.decode("ascii", "replace").strip()

    def settle(self) -> None:
        """Read and drop whatever the firmware says until it is quiet."""
        deadline = time.monotonic() + self.timeout
        while time.monotonic() < deadline:
            try:
                self.link.readline(self.quiet)
            except LinkTimeout:
                if not self.link.pending():
                    return
            except LinkError as e:
                if not isinstance(e, LineTooLong):
                    raise PlantError(f"{self.url}: {e}") from None
                self.link.skip_line(self.quiet)

    def sync(self, command: str) -> None:
        """Send `command` until an `ok` comes (a board may still be booting)."""
        deadline = time.monotonic() + self.timeout
        tries = 0
        while True:
            tries += 1
            self.send(f"{command}\n".encode("ascii"))
            try:
                self.expect(
                    lambda line: line == "ok" or line.startswith("ok "),
                    f"ok to {command}",
                    timeout=1.0,
                )
                break
            except PlantError as e:
                if "no ok" not in str(e):  # a fault, not silence
                    raise
                if time.monotonic() > deadline:
                    raise PlantError(
                        f"{self.url}: no ok to {command} within "
                        f"{self.timeout:g} s: is it a {self.firmware}?"
                    ) from None
        if tries > 1:
            self.settle()  # the other tries' oks may still come

    def command(
        self, text: str, timeout: float | None = None, deadline: float | None = None
    ) -> list[str]:
        """Send one line; the lines before its `ok`. Faults are PlantErrors.

        The wait ends at `timeout` seconds or at `deadline` (a move's,
        on the monotonic clock), whichever comes first; Marlin's busy
        keepalives never extend it."""
        self.sent.append(text)
        self.send(f"{text}\n".encode("ascii"))
        info: list[str] = []
        limit = self.timeout if timeout is None else timeout
        end = time.monotonic() + limit
        if deadline is not None and deadline < end:
            end, limit = deadline, self.move_timeout
        unknown: UnknownCommand | None = None
        while True:
            line = self.readline(end - time.monotonic())
            if line is None:
                raise PlantError(f"{self.url}: no ok to {text} within {limit:g} s")
            if line == "ok" or line.startswith("ok "):
                if unknown is not None:
                    raise unknown  # its ok read, the next command's reply is its own
                return info
            try:
                self.check(line, text)
            except UnknownCommand as e:
                unknown = e
            if not line.startswith("echo:busy"):  # Marlin's keepalive while it works
                info.append(line)

    def expect(self, wanted, what: str, timeout: float | None = None) -> str:
        """The next line for which wanted(line) holds; faults are PlantErrors."""
        limit = self.timeout if timeout is None else timeout
        deadline = time.monotonic() + limit
        while True:
            line = self.readline(deadline - time.monotonic())
            if line is None:
                raise PlantError(f"{self.url}: no {what} within {limit:g} s")
            if wanted(line):
                return line
            self.check(line, what)

    def not_a_firmware(self) -> PlantError:
        return PlantError(
            f"{self.url}: that is an ASN plant, not a {self.firmware}: "
            "connect with tcp:// or serial: instead"
        )

    def check(self, line: str, during: str) -> None:
        """A fault line (error, alarm, halt, unknown command) is a PlantError."""
        lowered = line.lower()
        said = f"{self.url}: firmware said {line[:60]!r} to {during}"
        if line.startswith(("ASN-PLANT", "ERR ")):  # its greeting, or its refusal of M114
            raise self.not_a_firmware()
        if "unknown command" in lowered:
            raise UnknownCommand(said)
        if lowered.startswith(("error", "alarm", "!!")) or "halted" in lowered:
            raise PlantError(said)


class GcodePlant:
    """A Cartesian G-code machine as a Plant (see the module docstring)."""

    def __init__(
        self,
        link: Link,
        url: str,
        *,
        firmware: str = "marlin",
        mm: float = 1.0,
        box: Box | None = None,
        feed: float = FEED,
        origin: Sequence[float] | None = None,
        timeout: float = TIMEOUT,
        move_timeout: float = MOVE_TIMEOUT,
        quiet: float = QUIET,
        tolerance: float = TOLERANCE,
        stepsize: int = 1,
        goal: Sequence[int] = (0, 0, 0),
    ):
        self.url = url
        self.mm = _positive(url, "mm", mm, MAX_MM)
        self.tolerance = _positive(url, "tolerance", tolerance, 1.0)
        self.box = _box(url, box)
        self.feed = _feed(url, feed)
        self.origin = _origin(url, origin, self.box)
        _check_joint_range(url, self.box, self.origin, self.mm)
        if firmware not in FIRMWARES:
            raise PlantError(f"{url}: firmware must be marlin or grbl, not {firmware!r}")
        self.io = GcodeIO(
            link,
            url,
            _positive(url, "timeout", timeout, MAX_SECONDS),
            _positive(url, "move_timeout", move_timeout, MAX_SECONDS),
            _positive(url, "quiet", quiet, MAX_SECONDS),
        )
        self.io.firmware = firmware
        self.firmware = FIRMWARES[firmware](self.io)
        self.goal = tuple(cell(int(g)) for g in goal)
        self._stepsize = _stepsize(url, stepsize)
        self.stopped = False
        self._why = ""
        with self._guard():
            self.firmware.start()
            self._here = tuple(self.firmware.position())
        if not self._inside(self._here):
            raise PlantError(
                f"{url}: the carriage is at {_where(self._here)}, outside "
                f"the box {_box_text(self.box)}: move it inside first"
            )

    # -- the Plant protocol -------------------------------------------------
    @property
    def stepsize(self) -> int:
        return self._stepsize

    @stepsize.setter
    def stepsize(self, value: int) -> None:
        self._stepsize = cell(int(value))

    def sense(self) -> Joints:
        self._refuse_if_stopped()
        with self._guard():
            try:
                self._here = self._report()
            except PlantError as e:
                raise self._fault(e) from None
        return self._joints(self._here)

    def act(self, moves: Sequence[int]) -> None:
        if len(moves) != 3:
            raise PlantError(f"{self.url}: {len(moves)} moves for 3 axes")
        delta = [int(m) * self._stepsize * self.mm for m in moves]
        self._move([h + d for h, d in zip(self._here, delta, strict=False)], "ACT")

    def eval(self) -> int:
        """The distance encoder of block 313 on the reported position."""
        total = 0
        for p, g in zip(self.sense(), self.goal, strict=False):
            error = sub(p, g)
            total = add(total, star_slash(error, error, 1))
        return total

    def move_to(self, *joints: int) -> None:
        cells = axis_cells(joints, 3, "MOVE-TO")
        target = [o + j * self.mm for o, j in zip(self.origin, cells, strict=False)]
        self._move(target, "MOVE-TO")

    def set_goal(self, *goal: int) -> None:
        self.goal = axis_cells(goal, 3, "!GOAL")

    def close(self) -> None:
        self.io.link.close()

    def __enter__(self) -> GcodePlant:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- moving safely ---------------------------------------------------------
    def _move(self, target: Sequence[float], word: str) -> None:
        self._refuse_if_stopped()
        target = [round(t, 3) for t in target]  # as sent: three decimals
        if not self._inside(target):
            raise PlantError(
                f"{self.url}: {word} to {_where(target)} leaves the box "
                f"{_box_text(self.box)}; not sent"
            )
        if not any(round(t - h, 3) for t, h in zip(target, self._here, strict=False)):
            return
        with self._guard():
            try:
                self.firmware.move(target, self.feed)
                self._here = self._report()
                self._check_reached(target)
            except PlantError as e:
                raise self._fault(e) from None

    def _refuse_if_stopped(self) -> None:
        if self.stopped:
            raise PlantError(
                f"{self.url}: stopped {self._why}: check the machine, then connect again"
            )

    def _fault(self, error: PlantError) -> PlantError:
        """Whatever went wrong, the motion ends here: the stop, then the error."""
        said = "sent" if self._stop("after a fault") else "could not send"
        return PlantError(f"{error}; {said} {self.firmware.stop_text}")

    def _inside(self, point: Sequence[float]) -> bool:
        return all(
            lo - 1e-6 <= p <= hi + 1e-6 for p, (lo, hi) in zip(point, self.box, strict=False)
        )

    def _report(self) -> tuple[float, ...]:
        """The reported position; one outside the box is a fault."""
        here = tuple(self.firmware.position())
        if not self._inside(here):
            raise PlantError(
                f"{self.url}: the firmware reports {_where(here)}, outside the box "
                f"{_box_text(self.box)}"
            )
        return here

    def _check_reached(self, target: Sequence[float]) -> None:
        """The position reported after a move is the one commanded, within `tolerance`."""
        if any(abs(h - t) > self.tolerance for h, t in zip(self._here, target, strict=False)):
            raise PlantError(
                f"{self.url}: the firmware reports {_where(self._here)} after a move "
                f"to {_where(target)}, more than {_mm(self.tolerance)} mm off"
            )

    def _joints(self, point: Sequence[float]) -> Joints:
        return tuple(
            cell(math.floor((p - o) / self.mm + 0.5))
            for p, o in zip(point, self.origin, strict=False)
        )

    @contextmanager
    def _guard(self):
        """Ctrl-C while the firmware works: send its stop, then say so."""
        previous = None
        in_main = threading.current_thread() is threading.main_thread()
        if in_main:
            previous = signal.getsignal(signal.SIGINT)

            def interrupted(signum, frame):
                self.io.interrupted = True
                if callable(previous):
                    previous(signum, frame)

            signal.signal(signal.SIGINT, interrupted)
        try:
            yield
        except (KeyboardInterrupt, _Interrupted) as e:
            said = "sent" if self._stop("by an interrupt") else "could not send"
            if isinstance(e, KeyboardInterrupt):
                raise
            raise PlantError(f"{self.url}: interrupted: {said} {self.firmware.stop_text}") from None
        finally:
            if in_main:
                signal.signal(signal.SIGINT, previous)

    def _stop(self, why: str) -> bool:
        """Send the firmware's stop; False if even that could not be sent."""
        self.stopped, self._why = True, why
        self.io.interrupted = False
        try:
            self.firmware.stop()
        except PlantError:
            return False
        return True


# -- options ---------------------------------------------------------------------
def _mm(value: float) -> str:
    """A G-code number: three decimals, no trailing zeros ("0.5", "-12")."""
    text = f"{value:.3f}".rstrip("0").rstrip(".")
    return "0" if text in ("", "-0") else text


def _positive(url: str, name: str, value: Any, most: float = math.inf) -> float:
    """`value` as a number above 0 and at most `most`; else one line naming `name`."""
    try:
        number = float(value)
    except (TypeError, ValueError, OverflowError):
        raise PlantError(f"{url}: {name} must be a number, not {value!r}") from None
    if not number > 0:
        raise PlantError(f"{url}: {name} must be positive, not {value!r}")
    if not (math.isfinite(number) and number <= most):
        limit = f"at most {most:g}" if math.isfinite(most) else "a finite number"
        raise PlantError(f"{url}: {name} must be {limit}, not {value!r}")
    return number


def _whole(url: str, name: str, value: Any, most: int) -> int:
    """`value` as a whole number 1..most (`9600`, `"9600"`, `9600.0`)."""
    number = _positive(url, name, value, most)
    if number != int(number):
        raise PlantError(f"{url}: {name} must be a whole number, not {value!r}")
    return int(number)


def _stepsize(url: str, value: Any) -> int:
    return _whole(url, "stepsize", value, 32767)


def _feed(url: str, value: Any) -> float:
    feed = _positive(url, "feed", value)
    if feed > FEED_CAP:
        raise PlantError(f"{url}: feed {feed:g} mm/min is above the cap of {FEED_CAP:g} mm/min")
    return feed


def _box(url: str, box: Any) -> Box:
    if box is None:
        raise PlantError(
            f"{url}: a box is required: the soft limits in mm, box=XMIN:XMAX,YMIN:YMAX,ZMIN:ZMAX"
        )
    if isinstance(box, str):
        box = [part.split(":") for part in box.split(",")]
    try:
        ranges = tuple((float(lo), float(hi)) for lo, hi in box)
    except (TypeError, ValueError):
        raise PlantError(f"{url}: box must be XMIN:XMAX,YMIN:YMAX,ZMIN:ZMAX in mm") from None
    if len(ranges) != 3 or not all(
        math.isfinite(lo) and math.isfinite(hi) and lo < hi for lo, hi in ranges
    ):
        raise PlantError(f"{url}: box must be three ranges MIN:MAX with MIN < MAX")
    return ranges


def _origin(url: str, origin: Any, box: Box) -> tuple[float, ...]:
    if origin is None:
        return tuple((lo + hi) / 2 for lo, hi in box)
    if isinstance(origin, str):
        origin = origin.split(",")
    try:
        point = tuple(float(v) for v in origin)
    except (TypeError, ValueError):
        raise PlantError(f"{url}: origin must be X,Y,Z in mm") from None
    if len(point) != 3 or not all(lo <= p <= hi for p, (lo, hi) in zip(point, box, strict=False)):
        raise PlantError(f"{url}: origin must be X,Y,Z inside the box")
    return point


def _check_joint_range(url: str, box: Box, origin, mm: float) -> None:
    for (lo, hi), o in zip(box, origin, strict=False):
        if max(abs(lo - o), abs(hi - o)) / mm > 32767:
            raise PlantError(
                f"{url}: the box spans more than 32767 joint units of {mm:g} mm: use a larger mm"
            )


def _where(point: Sequence[float]) -> str:
    return " ".join(f"{a}{_mm(p)}" for a, p in zip(AXES, point, strict=False))


def _box_text(box: Box) -> str:
    return " ".join(f"{a} {_mm(lo)}..{_mm(hi)}" for a, (lo, hi) in zip(AXES, box, strict=False))


OPTIONS = (
    "firmware",
    "baud",
    "mm",
    "box",
    "feed",
    "origin",
    "timeout",
    "move_timeout",
    "quiet",
    "tolerance",
    "stepsize",
)


def connect_gcode(url: str, **options: Any) -> GcodePlant:
    """`gcode:PORT?firmware=...&mm=...&box=...`; keywords override the query."""
    from asn.plants.remote import split_url

    _, port, found = split_url(url, OPTIONS)
    settings: dict[str, Any] = {**found, **options}
    unknown = set(settings) - set(OPTIONS)
    if unknown:
        raise PlantError(f"{url}: unknown option {sorted(unknown)[0]}")
    baud = _whole(url, "baud", settings.pop("baud", 115200), MAX_BAUD)
    timeout = _positive(url, "timeout", settings.get("timeout", TIMEOUT), MAX_SECONDS)
    try:
        link = SerialLink.open(port, baud, timeout)
    except LinkError as e:
        raise PlantError(f"{url}: {e}") from None
    link.max_line = GCODE_LINE
    try:
        return GcodePlant(link, url, **settings)
    except BaseException:
        link.close()
        raise
