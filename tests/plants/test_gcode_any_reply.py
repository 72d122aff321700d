"""Whatever a firmware replies, the true carriage never leaves the box.

A scripted Marlin or GRBL moves its carriage exactly as the G-code it is
sent says (G90 absolute, G91 relative), and answers each line as
hypothesis draws: honestly, or with a garbled number, a dropped digit, a
wrong position, a duplicate `ok`, a stray line, a late reply or none at
all. The driver runs a drawn sequence of MOVE-TO, ACT, SENSE and STEPSIZE;
every fault is a PlantError (never another exception), after a stop
nothing more is sent, and every position the carriage takes is inside the
box. The link is in memory and time is a fake clock, so a lost reply costs
no real time.
"""

import re
from types import SimpleNamespace
from unittest import mock

import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from asn.core.plant import PlantError  # noqa: E402
from asn.plants.remote import gcode, links  # noqa: E402
from asn.plants.remote.gcode import GCODE_LINE, GcodePlant  # noqa: E402
from asn.plants.remote.links import Link  # noqa: E402

BOX = ((0, 200), (40, 160), (0, 100))
CENTRE = (100.0, 100.0, 50.0)
GARBLED = ["1.2.3", "", "-", "--1", "1e5", "nan", "inf", "1..2", ".", "12a", "0x1", "+1", "١"]
STRAY = [
    "ok",
    "ok T:20",
    "echo:busy: processing",
    "Error:Printer halted. kill() called!",
    "ALARM:1",
    "error:9",
    'echo:Unknown command: "G1"',
    "X:1.00 Y:2.00 Z:3.00 E:0.00 Count X:0 Y:0 Z:0",
    "X:150.00 Y:100.00 Z:50.00 E:0.00",
    "<Idle|MPos:150.000,100.000,50.000|FS:0,0>",
    "<Alarm|MPos:100.000,100.000,50.000|FS:0,0>",
    "Grbl 1.1h ['$' for help]",
    "[MSG:Reset to continue]",
    "",
    "x" * 300,
]
FAULTS = ["honest"] * 6 + ["lost", "late", "duplicate ok", "garble", "drop digit", "wrong", "stray"]


class Clock:
    """Monotonic time that passes only when the driver waits."""

    def __init__(self):
        self.now = 1000.0

    def monotonic(self):
        return self.now

    def sleep(self, seconds):
        self.now += seconds


class ScriptedFirmware(Link):
    """An honest carriage behind replies drawn by hypothesis."""

    max_line = GCODE_LINE

    def __init__(self, kind, draw, clock, position):
        super().__init__()
        self.kind, self.draw, self.clock = kind, draw, clock
        self.position = list(position)
        self.visited = [tuple(position)]
        self.relative = False
        self.out: list[tuple[float, bytes]] = []  # (when it arrives, bytes)
        self.partial = b""
        self.received: list[str] = []
        self.stopped_at: int | None = None  # len(received) when a stop came

    # -- the Link ---------------------------------------------------------
    def _recv(self, timeout):
        if self.out and self.out[0][0] <= self.clock.now:
            return self.out.pop(0)[1]
        due = self.out[0][0] if self.out else self.clock.now + timeout
        self.clock.now = min(due, self.clock.now + timeout)
        return None

    def send(self, data):
        for byte in data:
            char = chr(byte)
            if self.kind == "grbl" and char in "?!~\x18":
                self._realtime(char)
            elif char == "\n":
                line, self.partial = self.partial.decode("ascii"), b""
                self.received.append(line)
                self._line(line)
            else:
                self.partial += bytes([byte])

    def stale(self):
        return False

    def close(self):
        pass

    # -- the firmware ---------------------------------------------------------
    def _realtime(self, char):
        self.received.append(char)
        if char == "!":  # the stop (its Ctrl-X after it is the reset that follows)
            self._stop()
        if char == "?":
            x, y, z = self.position
            self._reply(f"<Idle|MPos:{x:.3f},{y:.3f},{z:.3f}|FS:0,0>")
        elif char == "\x18":
            self._reply("Grbl 1.1h ['$' for help]")

    def _stop(self):
        if self.stopped_at is None:
            self.stopped_at = len(self.received)

    def _line(self, line):
        words = line.split()
        codes = [w for w in words if w[0] in "GM"]
        if "M410" in codes:
            self._stop()
            return
        if "G90" in codes:
            self.relative = False
        if "G91" in codes:
            self.relative = True
        if "G1" in codes or "G0" in codes:
            self._move(words)
        if "M114" in codes:
            x, y, z = self.position
            self._reply(
                f"X:{x:.2f} Y:{y:.2f} Z:{z:.2f} E:0.00 Count X:{round(x * 80)} "
                f"Y:{round(y * 80)} Z:{round(z * 400)}\nok"
            )
        else:
            self._reply("ok")

    def _move(self, words):
        for word in words:
            if word[0] in "XYZ":
                axis, value = "XYZ".index(word[0]), float(word[1:])
                self.position[axis] = self.position[axis] + value if self.relative else value
        self.visited.append(tuple(self.position))

    def _reply(self, text):
        fault = self.draw(st.sampled_from(FAULTS), label="fault")
        due = max([self.clock.now] + [when for when, _ in self.out])
        if fault == "lost":
            return
        if fault == "late":
            due += self.draw(st.sampled_from([0.05, 0.4, 0.9, 2.5, 7.0, 70.0]), label="late by")
        elif fault == "duplicate ok":
            text += "\nok"
        elif fault == "stray":
            text = self.draw(st.sampled_from(STRAY), label="stray") + "\n" + text
        elif fault in ("garble", "drop digit", "wrong"):
            text = self._spoil(text, fault)
        self.out.append((due, (text + "\n").encode("utf-8")))

    def _spoil(self, text, fault):
        numbers = list(re.finditer(r"-?\d+(?:\.\d+)?", text))
        if not numbers:
            return text
        found = numbers[self.draw(st.integers(0, len(numbers) - 1), label="which number")]
        if fault == "garble":
            new = self.draw(st.sampled_from(GARBLED), label="garbled")
        elif fault == "drop digit":
            digits = [k for k, c in enumerate(found.group()) if c.isdigit()]
            k = self.draw(st.sampled_from(digits), label="dropped digit")
            new = found.group()[:k] + found.group()[k + 1 :]
        else:
            new = f"{self.draw(st.floats(-400, 400), label='wrong'):.2f}"
        return text[: found.start()] + new + text[found.end() :]


WORDS = st.one_of(
    st.tuples(st.just("move_to"), st.tuples(*[st.integers(-160, 160)] * 3)),
    st.tuples(st.just("act"), st.tuples(*[st.integers(-1, 1)] * 3)),
    st.tuples(st.just("sense"), st.just(())),
    st.tuples(st.just("stepsize"), st.integers(1, 40)),
)
START = st.tuples(st.floats(0, 200), st.floats(40, 160), st.floats(0, 100))


def _inside(point, box=BOX):
    return all(lo - 1e-9 <= p <= hi + 1e-9 for p, (lo, hi) in zip(point, box, strict=True))


def _run(plant, words):
    for word, values in words:
        try:
            if word == "move_to":
                plant.move_to(*values)
            elif word == "act":
                plant.act(values)
            elif word == "sense":
                plant.sense()
            else:
                plant.stepsize = values
        except PlantError as e:
            assert "\n" not in str(e)


@pytest.mark.parametrize("kind", ["marlin", "grbl"])
@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data(), start=START, words=st.lists(WORDS, max_size=25))
def test_no_reply_carries_the_carriage_out_of_the_box(kind, data, start, words):
    clock = Clock()
    fake_time = SimpleNamespace(monotonic=clock.monotonic, sleep=clock.sleep)
    firmware = ScriptedFirmware(kind, data.draw, clock, [round(p, 2) for p in start])
    with mock.patch.object(gcode, "time", fake_time), mock.patch.object(links, "time", fake_time):
        try:
            plant = GcodePlant(firmware, "gcode:scripted", firmware=kind, box=BOX, quiet=0.05)
        except PlantError as e:
            assert "\n" not in str(e)
        else:
            _run(plant, words)
    assert all(_inside(p) for p in firmware.visited), firmware.visited
    if firmware.stopped_at is not None:  # nothing after the stop but the stop itself
        assert set(firmware.received[firmware.stopped_at :]) <= {"\x18"}  # GRBL's reset


# -- the breaks, one reply each -----------------------------------------------------
class Told(ScriptedFirmware):
    """Honest, except the replies given, in order, as each line is answered."""

    def __init__(self, kind, replies, position=CENTRE):
        self.replies = list(replies)
        super().__init__(kind, None, Clock(), position)

    def _reply(self, text):
        told = self.replies.pop(0) if self.replies else None
        delay, spoiled = told if isinstance(told, tuple) else (0.0, told)
        due = max([self.clock.now] + [when for when, _ in self.out]) + delay
        self.out.append((due, ((spoiled or text) + "\n").encode("ascii")))


TOLD_BOX = ((-100, 100),) * 3


def _told(kind, replies, **options):
    firmware = Told(kind, [])
    fake_time = SimpleNamespace(monotonic=firmware.clock.monotonic, sleep=firmware.clock.sleep)
    with mock.patch.object(gcode, "time", fake_time), mock.patch.object(links, "time", fake_time):
        settings = dict(firmware=kind, box=TOLD_BOX, origin=(0, 0, 0), quiet=0.05)
        settings.update(options)
        firmware.position = [0.0, 0.0, 0.0]
        plant = GcodePlant(firmware, "gcode:told", **settings)
        plant.move_to(60, 0, 0)
        firmware.replies = list(replies)
        yield plant, firmware


@pytest.mark.parametrize(
    "kind, report, said",
    [
        ("marlin", "X:1.2.3 Y:0.00 Z:0.00 E:0.00\nok", "unreadable position report 'X:1.2.3"),
        ("marlin", "X:60.00 Y:0.0.0 Z:0.00 E:0.00\nok", "unreadable position report"),
        ("marlin", "X:6e1 Y:0.00 Z:0.00 E:0.00\nok", "unreadable position report"),
        ("grbl", "<Idle|MPos:1.2.3,0.000,0.000|FS:0,0>", "unreadable status report"),
        ("grbl", "<Idle|MPos:nan,0.000,0.000|FS:0,0>", "unreadable status report"),
    ],
)
def test_a_malformed_number_in_a_report_is_a_fault_that_stops(kind, report, said):
    for plant, firmware in _told(kind, []):
        firmware.replies = [report]
        with pytest.raises(PlantError, match=said) as caught:
            plant.sense()
        assert str(caught.value).endswith(plant.firmware.stop_text)
        assert firmware.stopped_at is not None
        for word in (plant.sense, lambda: plant.move_to(90, 0, 0), lambda: plant.act((1, 0, 0))):
            with pytest.raises(PlantError, match="stopped after a fault"):
                word()
        assert all(_inside(p, TOLD_BOX) for p in firmware.visited) and firmware.position[0] == 60


@pytest.mark.parametrize("kind", ["marlin", "grbl"])
def test_a_dropped_digit_after_a_move_is_a_mismatch_and_a_fault(kind):
    report = {
        "marlin": "X:0.00 Y:0.00 Z:0.00 E:0.00\nok",
        "grbl": "<Idle|MPos:0.000,0.000,0.000|FS:0,0>",
    }[kind]
    for plant, firmware in _told(kind, []):
        firmware.replies = [None, None, report]  # the G1, the wait, then the report
        with pytest.raises(
            PlantError,
            match=r"reports X0 Y0 Z0 after a move to X70 Y0 Z0, more than 0.01 mm off; sent",
        ):
            plant.move_to(70, 0, 0)
        with pytest.raises(PlantError, match="stopped after a fault"):
            plant.move_to(90, 0, 0)
        assert firmware.position == [70, 0, 0]


@pytest.mark.parametrize("kind", ["marlin", "grbl"])
def test_a_wrong_report_while_idle_cannot_carry_a_move_out(kind):
    report = {
        "marlin": "X:0.00 Y:0.00 Z:0.00 E:0.00\nok",
        "grbl": "<Idle|MPos:0.000,0.000,0.000|FS:0,0>",
    }[kind]
    for plant, firmware in _told(kind, []):
        firmware.replies = [report]  # X:60.00 arriving as X:0.00
        assert plant.sense() == (0, 0, 0)
        plant.move_to(90, 0, 0)  # absolute: to X90, wherever the driver thought it was
        assert firmware.position == [90, 0, 0] and plant.sense() == (90, 0, 0)
        assert all(_inside(p, TOLD_BOX) for p in firmware.visited)


@pytest.mark.parametrize("kind", ["marlin", "grbl"])
def test_a_report_within_the_tolerance_is_believed(kind):
    for plant, firmware in _told(kind, [], tolerance=0.5):
        report = {
            "marlin": "X:70.50 Y:0.00 Z:-0.50 E:0.00\nok",
            "grbl": "<Idle|MPos:70.500,0.000,-0.500|FS:0,0>",
        }[kind]
        firmware.replies = [None, None, report]
        plant.move_to(70, 0, 0)
        assert plant.sense() == (70, 0, 0) and not plant.stopped


def test_an_alarm_status_is_no_position():
    for plant, firmware in _told("grbl", []):
        firmware.replies = ["<Alarm|MPos:60.000,0.000,0.000|FS:0,0>"]
        with pytest.raises(PlantError, match="GRBL is in the Alarm state; sent ! feed hold"):
            plant.sense()
        assert plant.stopped


@pytest.mark.parametrize("kind, wait", [("marlin", "M400"), ("grbl", "G4 P0")])
def test_a_late_g1_ok_counts_against_the_moves_one_deadline(kind, wait):
    for plant, firmware in _told(kind, [], move_timeout=0.6):
        firmware.replies = [(0.4, None), (0.5, None)]  # the G1's ok at 0.4 s, the wait's at 0.9 s
        started = firmware.clock.now
        with pytest.raises(PlantError, match=f"no ok to {wait} within 0.6 s; sent"):
            plant.move_to(70, 0, 0)
        assert firmware.clock.now - started < 0.9


def test_the_oks_of_a_boards_earlier_tries_are_dropped_before_the_next_command():
    firmware = Told("marlin", [(1.5, None)], position=(0.0, 0.0, 0.0))  # the first M114: 1.5 s late
    fake_time = SimpleNamespace(monotonic=firmware.clock.monotonic, sleep=firmware.clock.sleep)
    with mock.patch.object(gcode, "time", fake_time), mock.patch.object(links, "time", fake_time):
        plant = GcodePlant(firmware, "gcode:told", box=TOLD_BOX, origin=(0, 0, 0), quiet=0.05)
        assert firmware.received[:3] == ["M114", "M114", "G21"]
        assert plant.sense() == (0, 0, 0)
        plant.move_to(5, 0, 0)
        assert plant.sense() == (5, 0, 0) and firmware.position == [5, 0, 0]


def test_the_largest_options_are_allowed():
    firmware = Told("grbl", [], position=(0.0, 0.0, 0.0))
    fake_time = SimpleNamespace(monotonic=firmware.clock.monotonic, sleep=firmware.clock.sleep)
    with mock.patch.object(gcode, "time", fake_time), mock.patch.object(links, "time", fake_time):
        plant = GcodePlant(
            firmware,
            "gcode:told",
            firmware="grbl",
            box=TOLD_BOX,
            origin=(0, 0, 0),
            timeout=86400,
            move_timeout=86400,
            quiet=86400,
            mm=1000,
            tolerance=1,
            stepsize=32767,
        )
        assert (plant.io.timeout, plant.io.move_timeout, plant.io.quiet) == (86400,) * 3
        assert (plant.mm, plant.tolerance, plant.stepsize) == (1000, 1, 32767)


def test_a_target_is_rounded_to_the_thousandths_sent_before_the_box_is_checked():
    firmware = Told("marlin", [], position=(99.0, 0.0, 0.0))
    fake_time = SimpleNamespace(monotonic=firmware.clock.monotonic, sleep=firmware.clock.sleep)
    box = ((90, 100), (-10, 10), (-10, 10))
    with mock.patch.object(gcode, "time", fake_time), mock.patch.object(links, "time", fake_time):
        plant = GcodePlant(firmware, "gcode:told", box=box, origin=(99.9994, 0, 0), mm=0.001)
        plant.move_to(1, 0, 0)  # X100.0004, sent as X100: the box's edge, inside
        assert firmware.received[-3:] == ["G1 X100 Y0 Z0 F600", "M400", "M114"]


@pytest.mark.parametrize("kind", ["marlin", "grbl"])
def test_a_move_to_where_the_carriage_is_sends_nothing(kind):
    for plant, firmware in _told(kind, []):
        sent = len(firmware.received)
        plant.move_to(60, 0, 0)
        assert len(firmware.received) == sent
    for plant, firmware in _told("grbl", []):
        firmware.replies = ["<Idle|MPos:60.0004,0.000,0.000|FS:0,0>"]
        plant.sense()
        sent = len(firmware.received)
        plant.move_to(60, 0, 0)  # less than a thousandth away: no G1
        assert len(firmware.received) == sent
