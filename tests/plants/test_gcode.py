"""The G-code driver against simulated Marlin and GRBL firmwares on 127.0.0.1."""

import os
import re
import signal
import threading
import time

import pytest

pytest.importorskip("serial")

from asn import Machine, Plant  # noqa: E402
from asn.core.plant import PlantError  # noqa: E402
from asn.plants.remote import PlantServer, connect  # noqa: E402
from asn.plants.remote.gcode import FEED_CAP, GcodePlant  # noqa: E402
from support.gcode_firmware import SimGrbl, SimMarlin  # noqa: E402

BOX = ((40, 160), (40, 160), (0, 100))  # centre 100 100 50: the sims' start
SIMS = {"marlin": SimMarlin, "grbl": SimGrbl}


@pytest.fixture(params=["marlin", "grbl"])
def firmware(request):
    sim = SIMS[request.param]()
    yield request.param, sim
    sim.close()


def _connect(firmware, sim, **options):
    settings = dict(firmware=firmware, mm=0.5, box=BOX, feed=1200, timeout=2, quiet=0.02)
    settings.update(options)
    return connect("gcode:" + sim.url, **settings)


def _eventually(condition, seconds=2.0):
    deadline = time.monotonic() + seconds
    while not condition() and time.monotonic() < deadline:
        time.sleep(0.01)
    return condition()


def _local(steps, start=(10, 10, 10)):
    m = Machine()
    m.move_to(*start)
    m.init()
    m.steps(steps)
    return m


def test_the_session_on_a_printer_is_the_simulation(firmware):
    name, sim = firmware
    with _connect(name, sim) as arm:
        assert isinstance(arm, Plant) and isinstance(arm, GcodePlant)
        m = Machine(plant=arm)
        m.move_to(10, 10, 10)
        m.init()
        m.steps(150)
        local = _local(150)
        assert m.position == local.position
        assert (m.weights == local.weights).all() and m.rnd == local.rnd
        jx, jy, jz = m.position  # where the carriage really is:
        assert sim.motion.target() == pytest.approx([100 + 0.5 * jx, 100 + 0.5 * jy, 50 + 0.5 * jz])


def test_only_feed_limited_absolute_g1_moves_are_sent(firmware):
    name, sim = firmware
    with _connect(name, sim, feed=900) as arm:
        m = Machine(plant=arm)
        m.move_to(10, 10, 10)
        m.init()
        m.steps(30)
    moves = sim.moves_sent()
    assert len(moves) >= 25
    assert all(re.fullmatch(r"G1( [XYZ]-?\d+(\.\d+)?)+ F900", line) for line in moves), moves
    first_move = sim.received.index(moves[0])
    absolute = [k for k, line in enumerate(sim.received) if "G90" in line]
    assert absolute and absolute[0] < first_move
    assert not any(line.startswith("G0") or "G91" in line for line in sim.received)
    assert sim.moves_sent()[0] == "G1 X105 Y105 Z55 F900"  # MOVE-TO 10 10 10 from 0 0 0


def test_the_distance_encoder_reads_the_reported_position(firmware):
    name, sim = firmware
    with _connect(name, sim) as arm:
        arm.set_goal(4, -6, 0)
        assert arm.sense() == (0, 0, 0) and arm.eval() == 16 + 36
        sim.motion.start = [103.0, 96.5, 51.0]  # someone pushed the carriage
        assert arm.sense() == (6, -7, 2)
        assert arm.eval() == (6 - 4) ** 2 + (-7 + 6) ** 2 + 2**2
        sim.motion.start = [100.26, 99.74, 50.0]  # between units: to the nearest
        assert arm.sense() == (1, -1, 0)


def test_joint_units_follow_mm_and_origin():
    sim = SimMarlin(position=(20.0, 30.0, 40.0))
    try:
        with connect(
            "gcode:" + sim.url,
            quiet=0.02,
            mm=2,
            box=((0, 100), (0, 100), (0, 100)),
            origin=(10, 10, 10),
            timeout=2,
        ) as arm:
            assert arm.sense() == (5, 10, 15)
            arm.move_to(-5, 0, 45)
            assert sim.motion.target() == [0.0, 10.0, 100.0]
            assert arm.sense() == (-5, 0, 45)
            arm.stepsize = 3
            arm.act((1, 1, -1))
            assert sim.motion.target() == [6.0, 16.0, 94.0]
    finally:
        sim.close()


# -- soft limits: refused before anything is sent -------------------------------
EDGES = [
    # MOVE-TO joints (mm = 0.5, centre 100 100 50, box 40..160, 40..160, 0..100)
    ((120, 0, 0), True),
    ((121, 0, 0), False),
    ((-120, 0, 0), True),
    ((-121, 0, 0), False),
    ((0, 120, 0), True),
    ((0, 121, 0), False),
    ((0, -120, 0), True),
    ((0, -121, 0), False),
    ((0, 0, 100), True),
    ((0, 0, 101), False),
    ((0, 0, -100), True),
    ((0, 0, -101), False),
    ((121, 121, 101), False),
    ((32767, 0, 0), False),
    ((-32768, 0, 0), False),
]


@pytest.mark.parametrize("target, allowed", EDGES)
def test_soft_limits_on_move_to(firmware, target, allowed):
    name, sim = firmware
    with _connect(name, sim) as arm:
        before = len(sim.moves_sent())
        if allowed:
            arm.move_to(*target)
            assert arm.sense() == target
            assert len(sim.moves_sent()) == before + 1
        else:
            with pytest.raises(
                PlantError,
                match=r"MOVE-TO to X.* leaves the box "
                r"X 40\.\.160 Y 40\.\.160 Z 0\.\.100; not sent",
            ):
                arm.move_to(*target)
            assert len(sim.moves_sent()) == before
            assert arm.sense() == (0, 0, 0)


@pytest.mark.parametrize(
    "start, moves, allowed",
    [
        ((119, 0, 0), (1, 0, 0), True),
        ((120, 0, 0), (1, 0, 0), False),
        ((-120, 0, 0), (-1, 0, 0), False),
        ((-120, 0, 0), (1, 0, 0), True),
        ((0, 120, 0), (0, 1, 0), False),
        ((0, -119, 0), (0, -1, 0), True),
        ((0, 0, 100), (0, 0, 1), False),
        ((0, 0, -100), (0, 0, -1), False),
        ((0, 0, 99), (1, 1, 1), True),
    ],
)
def test_soft_limits_on_act(firmware, start, moves, allowed):
    name, sim = firmware
    with _connect(name, sim) as arm:
        arm.move_to(*start)
        before = len(sim.moves_sent())
        if allowed:
            arm.act(moves)
            assert arm.sense() == tuple(s + m for s, m in zip(start, moves))
        else:
            with pytest.raises(PlantError, match="ACT to .* leaves the box"):
                arm.act(moves)
            assert len(sim.moves_sent()) == before and arm.sense() == start


def test_a_learning_run_pressed_against_the_box_never_leaves_it():
    sim = SimGrbl()
    try:
        with connect(
            "gcode:" + sim.url,
            quiet=0.02,
            firmware="grbl",
            mm=1,
            timeout=2,
            box=((95, 105), (95, 105), (45, 55)),
        ) as arm:
            m = Machine(plant=arm)
            m.move_to(5, 5, 5)
            m.init()
            refusals = 0
            for _ in range(60):
                try:
                    m.step()
                except PlantError as e:
                    assert "leaves the box" in str(e)
                    refusals += 1
            assert all(
                95 <= x <= 105 and 95 <= y <= 105 and 45 <= z <= 55
                for x, y, z in [sim.motion.target()]
            )
            assert sim.state == "Idle"
    finally:
        sim.close()


# -- options: one line each ----------------------------------------------------
BAD_OPTIONS = [
    (dict(box=None), "a box is required"),
    (dict(box="0:10,0:10"), "three ranges"),
    (dict(box="0:10,0:10,10:0"), "MIN < MAX"),
    (dict(box="a:b,0:1,0:1"), "box must be"),
    (dict(box="0:1:2,0:1,0:1"), "box must be XMIN:XMAX,YMIN:YMAX,ZMIN:ZMAX in mm"),
    (dict(box="5:5,0:1,0:1"), "MIN < MAX"),
    (dict(origin="a,b,c"), "origin must be X,Y,Z in mm"),
    (dict(origin="100,100"), "origin must be X,Y,Z inside the box"),
    (dict(origin="100,100,101"), "origin must be X,Y,Z inside the box"),
    (dict(box="0:1,0:1,0:1,0:1"), "three ranges"),
    (dict(box=((0, float("inf")), (0, 1), (0, 1))), "MIN < MAX"),
    (dict(box=((0, 1e9), (0, 1), (0, 1)), mm=0.01), "more than 32767 joint units"),
    (dict(feed=FEED_CAP + 1), "above the cap of 3000 mm/min"),
    (dict(feed=0), "feed must be positive"),
    (dict(feed="fast"), "feed must be a number"),
    (dict(mm=-1), "mm must be positive"),
    (dict(mm=float("nan")), "mm must be positive"),
    (dict(firmware="klipper"), "firmware must be marlin or grbl"),
    (dict(origin=(0, 0, 0)), "origin must be X,Y,Z inside the box"),
    (dict(speed=3), "unknown option speed"),
    (dict(timeout=float("inf")), "timeout must be at most 86400, not inf"),
    (dict(feed=float("inf")), "feed must be a finite number, not inf"),
    (dict(timeout="1e300"), "timeout must be at most 86400, not '1e300'"),
    (dict(move_timeout=1e300), "move_timeout must be at most 86400"),
    (dict(quiet=86400.5), "quiet must be at most 86400"),
    (dict(mm=1e300), "mm must be at most 1000"),
    (dict(tolerance=float("inf")), "tolerance must be at most 1, not inf"),
    (dict(tolerance=1.5), "tolerance must be at most 1"),
    (dict(tolerance=0), "tolerance must be positive"),
    (dict(stepsize=1e300), "stepsize must be at most 32767"),
    (dict(stepsize=32768), "stepsize must be at most 32767"),
    (dict(stepsize="1.5"), "stepsize must be a whole number, not '1.5'"),
    (dict(stepsize=0), "stepsize must be positive"),
    (dict(baud="inf"), "baud must be at most 1e+07, not 'inf'"),
    (dict(baud=10_000_001), "baud must be at most 1e+07"),
    (dict(baud=9600.5), "baud must be a whole number"),
]


@pytest.mark.parametrize("options, message", BAD_OPTIONS)
def test_bad_options_are_one_line(options, message):
    sim = SimMarlin()
    try:
        settings = dict(firmware="marlin", mm=0.5, box=BOX, timeout=1, quiet=0.02)
        settings.update(options)
        with pytest.raises(PlantError) as caught:
            connect("gcode:" + sim.url, **settings)
        assert message in str(caught.value) and "\n" not in str(caught.value)
        assert sim.moves_sent() == []
    finally:
        sim.close()


def test_the_feed_cap_itself_is_allowed(firmware):
    name, sim = firmware
    with _connect(name, sim, feed=FEED_CAP) as arm:
        arm.move_to(1, 0, 0)
    assert sim.moves_sent() == ["G1 X100.5 Y100 Z50 F3000"]


def test_the_fastest_baud_is_allowed():
    sim = SimMarlin()
    try:
        with connect("gcode:" + sim.url, box=BOX, baud=10_000_000, quiet=0.02) as arm:
            assert arm.sense() == (0, 0, 0)
    finally:
        sim.close()


def test_the_url_form():
    sim = SimGrbl()
    try:
        url = (
            f"gcode:{sim.url}?firmware=grbl&baud=115200&mm=0.5"
            "&box=40:160,40:160,0:100&feed=700&timeout=2&quiet=0.02"
        )
        with connect(url) as arm:
            arm.move_to(2, -2, 0)
            assert arm.sense() == (2, -2, 0)
        assert sim.moves_sent() == ["G1 X101 Y99 Z50 F700"]
    finally:
        sim.close()


@pytest.mark.parametrize(
    "box, mm, allowed",
    [
        (((-20, 131048), (0, 200), (0, 100)), 2, True),  # 32767 units either side
        (((-20, 131052), (0, 200), (0, 100)), 2, False),  # 32768
        (((0, 200), (-20, 131048), (0, 100)), 2, True),
        (((0, 200), (0, 200), (-20, 131052)), 2, False),
    ],
)
def test_the_box_must_fit_in_16_bit_joint_units(box, mm, allowed):
    sim = SimMarlin()
    try:
        if allowed:
            connect("gcode:" + sim.url, box=box, mm=mm, timeout=1, quiet=0.02).close()
        else:
            with pytest.raises(
                PlantError,
                match="the box spans more than 32767 joint units of 2 mm: use a larger mm",
            ):
                connect("gcode:" + sim.url, box=box, mm=mm, timeout=1, quiet=0.02)
    finally:
        sim.close()


@pytest.mark.parametrize(
    "origin, joints",
    [
        ((40, 100, 50), (120, 0, 0)),
        ((160, 100, 50), (-120, 0, 0)),
        ((100, 40, 0), (0, 120, 100)),
        ((100, 160, 100), (0, -120, -100)),
    ],
)
def test_the_origin_may_lie_on_the_box(origin, joints):
    sim = SimMarlin()
    try:
        with connect(
            "gcode:" + sim.url, box=BOX, mm=0.5, origin=origin, timeout=1, quiet=0.02
        ) as arm:
            assert arm.sense() == joints
    finally:
        sim.close()


def test_act_takes_three_moves(firmware):
    name, sim = firmware
    with _connect(name, sim) as arm:
        for moves in [(1, 1), (1, 1, 1, 1)]:
            with pytest.raises(PlantError, match=f"{len(moves)} moves for 3 axes"):
                arm.act(moves)
        assert sim.moves_sent() == []


def test_a_null_move_sends_nothing(firmware):
    name, sim = firmware
    with _connect(name, sim) as arm:
        arm.act((0, 0, 0))
        arm.move_to(0, 0, 0)
        arm.stepsize = 0
        arm.act((1, -1, 1))
        assert sim.moves_sent() == [] and arm.sense() == (0, 0, 0)


def test_a_move_of_a_thousandth_of_a_millimetre():
    sim = SimGrbl()
    try:
        with connect(
            "gcode:" + sim.url,
            firmware="grbl",
            mm=0.001,
            timeout=1,
            box=((95, 105), (95, 105), (45, 55)),
            quiet=0.02,
        ) as arm:
            arm.move_to(1, 0, -1)
            assert sim.moves_sent() == ["G1 X100.001 Y100 Z49.999 F600"]
            assert arm.sense() == (1, 0, -1)
    finally:
        sim.close()


def test_the_origin_in_the_url():
    sim = SimMarlin(position=(50.0, 60.0, 70.0))
    try:
        url = f"gcode:{sim.url}?mm=2&box=0:100,0:100,0:100&origin=40,40,40&quiet=0.02"
        with connect(url, timeout=2) as arm:
            assert arm.sense() == (5, 10, 15)
    finally:
        sim.close()


def test_a_carriage_outside_the_box_is_refused_at_connect():
    sim = SimMarlin(position=(10.0, 100.0, 50.0))
    try:
        with pytest.raises(
            PlantError,
            match="the carriage is at X10 Y100 Z50, outside "
            "the box X 40..160 Y 40..160 Z 0..100: move it inside first",
        ):
            connect("gcode:" + sim.url, quiet=0.02, box=BOX, timeout=1)
        assert sim.moves_sent() == []
    finally:
        sim.close()


def test_an_asn_plant_server_is_not_a_printer():
    with PlantServer(__import__("asn").CartesianManipulator()) as server:
        with pytest.raises(PlantError, match="that is an ASN plant, not a marlin: connect with tcp://"):
            connect(f"gcode:socket://127.0.0.1:{server.port}", box=BOX, timeout=0.5, quiet=0.02)


# -- faults ----------------------------------------------------------------------
def test_marlin_errors_are_one_line():
    sim = SimMarlin()
    try:
        arm = connect("gcode:" + sim.url, quiet=0.02, mm=0.5, box=BOX, timeout=1)
        sim.faults["G1"] = "Error:Printer halted. kill() called!"
        with pytest.raises(
            PlantError,
            match="firmware said 'Error:Printer halted. "
            r"kill\(\) called!' to G1 X100.5 Y100 Z50 F600; sent M410 quick stop",
        ):
            arm.move_to(1, 0, 0)
        assert _eventually(lambda: sim.quick_stops == 1)
        with pytest.raises(PlantError, match="stopped by an interrupt|stopped"):
            arm.move_to(2, 0, 0)
        arm.close()
    finally:
        sim.close()


def test_marlin_unknown_command_is_a_fault():
    sim = SimMarlin()
    try:
        arm = connect("gcode:" + sim.url, quiet=0.02, mm=0.5, box=BOX, timeout=1)
        sim.faults["M114"] = 'echo:Unknown command: "M114"\nok'
        with pytest.raises(PlantError, match="Unknown command.*to M114; sent M410 quick stop"):
            arm.sense()
        arm.close()
    finally:
        sim.close()


def test_marlin_garbage_for_a_position_is_a_fault_that_stops():
    sim = SimMarlin()
    try:
        arm = connect("gcode:" + sim.url, quiet=0.02, mm=0.5, box=BOX, timeout=1)
        sim.faults["M114"] = "X:?? Y:?? garbage\nok"
        with pytest.raises(
            PlantError, match=r"unreadable position report 'X:\?\? Y:\?\? garbage'; sent M410 quick stop"
        ):
            arm.sense()
        assert _eventually(lambda: sim.quick_stops == 1)
        for word in (arm.sense, lambda: arm.move_to(1, 0, 0)):
            with pytest.raises(PlantError, match="stopped after a fault: check the machine"):
                word()
        assert sim.moves_sent() == []
        arm.close()
    finally:
        sim.close()


def test_marlin_busy_keepalives_do_not_extend_the_move():
    sim = SimMarlin(seconds_per_mm=0.02, busy_interval=0.05)  # 1 mm at F600: 0.02 s
    try:
        arm = connect("gcode:" + sim.url, quiet=0.02, mm=1, box=BOX, timeout=0.3, move_timeout=1.5)
        started = time.monotonic()
        arm.move_to(40, 0, 0)  # 40 mm: 0.8 s, busy lines all the while, within 1.5 s
        assert 0.6 < time.monotonic() - started < 1.5
        assert arm.sense() == (40, 0, 0)
        arm.close()
        arm = connect("gcode:" + sim.url, quiet=0.02, mm=1, box=BOX, timeout=0.3, move_timeout=0.4)
        started = time.monotonic()
        with pytest.raises(PlantError, match="no ok to M400 within 0.4 s; sent M410"):
            arm.move_to(0, 0, 0)  # 40 mm back: 0.8 s, longer than the move's 0.4 s
        assert time.monotonic() - started < 0.75
        arm.close()
    finally:
        sim.close()


@pytest.mark.parametrize("name, wait", [("marlin", "M400"), ("grbl", "G4 P0")])
def test_a_stalled_move_times_out_and_stops(name, wait):
    sim = SIMS[name]()
    try:
        arm = connect(
            "gcode:" + sim.url,
            quiet=0.02,
            firmware=name,
            mm=0.5,
            box=BOX,
            timeout=0.3,
            move_timeout=0.4,
        )
        sim.faults[wait.split()[0]] = "stall"
        started = time.monotonic()
        with pytest.raises(PlantError, match=f"no ok to {wait} within 0.4 s; sent"):
            arm.move_to(4, 0, 0)
        assert time.monotonic() - started < 2
        if name == "marlin":
            assert _eventually(lambda: sim.quick_stops == 1)
        else:
            assert _eventually(lambda: sim.realtime[-2:] == ["!", "\x18"])
        arm.close()
    finally:
        sim.close()


def test_a_dropped_port_is_one_line(firmware):
    name, sim = firmware
    arm = _connect(name, sim)
    sim.faults["G1"] = "drop"
    with pytest.raises(PlantError) as caught:
        arm.move_to(1, 1, 1)
    assert re.search(
        r"port lost: read failed: socket disconnected; (sent|could not send) "
        r"(M410|!)",
        str(caught.value),
    ), str(caught.value)
    assert "\n" not in str(caught.value)
    arm.close()


def test_grbl_error_replies_are_faults():
    sim = SimGrbl()
    try:
        arm = connect("gcode:" + sim.url, quiet=0.02, firmware="grbl", mm=0.5, box=BOX, timeout=1)
        sim.faults["G1"] = "error:20"
        with pytest.raises(PlantError, match="firmware said 'error:20' to G1 X100.5 Y100 Z50 F600"):
            arm.move_to(1, 0, 0)
        arm.close()
    finally:
        sim.close()


def test_grbl_in_alarm_at_start_is_never_unlocked_by_the_driver():
    sim = SimGrbl(alarm_at_start=True)
    try:
        with pytest.raises(PlantError, match=r"Alarm state: home \(\$H\) or unlock \(\$X\)"):
            connect("gcode:" + sim.url, quiet=0.02, firmware="grbl", box=BOX, timeout=1)
        assert "$X" not in sim.received and "$H" not in sim.received
        assert sim.moves_sent() == []
    finally:
        sim.close()


def test_a_grbl_soft_limit_alarm_mid_run_is_a_fault():
    sim = SimGrbl(travel=((0, 200), (0, 200), (0, 52)))  # tighter than the box
    try:
        arm = connect("gcode:" + sim.url, quiet=0.02, firmware="grbl", mm=1, box=BOX, timeout=0.5)
        with pytest.raises(PlantError, match="firmware said 'ALARM:2'"):
            arm.move_to(0, 0, 5)
        assert sim.state == "Alarm"
        arm.close()
    finally:
        sim.close()


def test_grbl_0_9_status_reports_are_read():
    sim = SimGrbl(version="0.9j", position=(101.0, 99.0, 50.5))
    try:
        with connect(
            "gcode:" + sim.url, quiet=0.02, firmware="grbl", mm=0.5, box=BOX, timeout=1
        ) as arm:
            assert arm.sense() == (2, -2, 1)
    finally:
        sim.close()


# -- Ctrl-C sends the firmware's stop ------------------------------------------
def _interrupt_soon(delay=0.3):
    timer = threading.Timer(delay, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


@pytest.mark.parametrize("name", ["marlin", "grbl"])
def test_ctrl_c_during_a_move_sends_the_stop(name):
    sim = SIMS[name](seconds_per_mm=0.05)  # 60 mm: 3 s at F600
    try:
        arm = connect(
            "gcode:" + sim.url, quiet=0.02, firmware=name, mm=1, box=BOX, timeout=1, move_timeout=10
        )
        timer = _interrupt_soon()
        started = time.monotonic()
        with pytest.raises(KeyboardInterrupt):
            arm.move_to(60, 0, 0)
        timer.join()
        assert time.monotonic() - started < 1.5
        if name == "marlin":
            assert _eventually(lambda: sim.quick_stops == 1)
        else:
            assert _eventually(lambda: sim.realtime[-2:] == ["!", "\x18"])
        x = sim.motion.now()[0]
        assert 100 < x < 150  # stopped part way
        with pytest.raises(PlantError, match="stopped by an interrupt"):
            arm.move_to(0, 0, 0)
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
        arm.close()
    finally:
        sim.close()


def test_ctrl_c_under_a_shell_that_only_sets_a_flag():
    sim = SimMarlin(seconds_per_mm=0.05)
    flag = []
    previous = signal.signal(signal.SIGINT, lambda *a: flag.append(True))
    try:
        arm = connect("gcode:" + sim.url, quiet=0.02, mm=1, box=BOX, timeout=1, move_timeout=10)
        timer = _interrupt_soon()
        with pytest.raises(PlantError, match="interrupted: sent M410 quick stop"):
            arm.move_to(60, 0, 0)
        timer.join()
        assert flag == [True] and _eventually(lambda: sim.quick_stops == 1)
        arm.close()
    finally:
        signal.signal(signal.SIGINT, previous)
        sim.close()


# -- reading joints, closing ports, a missing box --------------------------------
@pytest.mark.parametrize(
    "off, joint",
    [(0.5, 1), (1.5, 2), (2.5, 3), (0.25, 0), (0.75, 1), (-0.25, 0), (-0.5, 0), (-1.5, -1)],
)
def test_sense_rounds_half_a_joint_unit_up(off, joint):
    sim = SimMarlin(position=(100.0 + off, 100.0, 50.0))
    try:
        with connect("gcode:" + sim.url, mm=1, box=BOX, origin=(100, 100, 50), quiet=0.02) as arm:
            assert arm.sense() == (joint, 0, 0)
    finally:
        sim.close()


def test_a_refused_connect_closes_the_port():
    sim = SimMarlin(position=(10.0, 100.0, 50.0))
    try:
        with pytest.raises(PlantError, match="outside the box") as caught:
            connect("gcode:" + sim.url, quiet=0.02, box=BOX, timeout=1)
        assert _eventually(lambda: sim.disconnects == 1), caught  # caught keeps the frames alive
    finally:
        sim.close()


def test_a_missing_box_is_one_line_in_the_url_and_the_call(firmware):
    name, sim = firmware
    message = "a box is required: the soft limits in mm, box=XMIN:XMAX,YMIN:YMAX,ZMIN:ZMAX"
    for attempt in (
        lambda: connect(f"gcode:{sim.url}?firmware={name}&quiet=0.02"),
        lambda: connect("gcode:" + sim.url, firmware=name, quiet=0.02),
    ):
        with pytest.raises(PlantError) as caught:
            attempt()
        assert str(caught.value).endswith(message)
    assert sim.moves_sent() == []


def test_a_missing_box_reaches_the_shell_as_one_line():
    import subprocess
    import sys

    sim = SimGrbl()
    try:
        url = f"gcode:{sim.url}?firmware=grbl"
        done = subprocess.run(
            [sys.executable, "-m", "asn", "--plant", url],
            input="SENSE\n",
            capture_output=True,
            text=True,
            timeout=60,
        )
        assert done.returncode == 1 and "Traceback" not in done.stderr
        assert (
            done.stderr == f"asn: {url}: a box is required: the soft limits in mm, "
            "box=XMIN:XMAX,YMIN:YMAX,ZMIN:ZMAX\n"
        )
    finally:
        sim.close()


def test_a_marlin_that_misses_the_first_m114_is_asked_again():
    sim = SimMarlin()
    try:
        sim.faults["M114"] = "stall"  # still booting: the first is never answered
        with connect("gcode:" + sim.url, box=BOX, timeout=3, quiet=0.02) as arm:
            assert arm.sense() == (0, 0, 0)
        assert sim.received[:2] == ["M114", "M114"]
    finally:
        sim.close()


def test_an_error_while_connecting_is_one_line_at_once():
    sim = SimMarlin()
    try:
        sim.faults["M114"] = "Error:Printer halted. kill() called!\nok"
        started = time.monotonic()
        with pytest.raises(PlantError, match="firmware said 'Error:Printer halted"):
            connect("gcode:" + sim.url, box=BOX, timeout=3, quiet=0.02)
        assert time.monotonic() - started < 1.5  # not retried until the timeout
    finally:
        sim.close()
