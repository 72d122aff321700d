"""Lost, late and garbled replies, and a busy that never ends: each is a fault.

The firmware loses, delays or garbles one reply, or keeps saying busy; the
driver sends the stop, refuses every word until it is connected afresh, and
the carriage never leaves the box, however the user retries. The move ends
by its `move_timeout`, fixed when it starts.
"""

import time

import pytest

pytest.importorskip("serial")

from asn.core.plant import PlantError  # noqa: E402
from asn.plants.remote import connect  # noqa: E402
from support.gcode_firmware import SimGrbl, SimMarlin  # noqa: E402

BOX = ((0, 200), (40, 160), (0, 100))  # X: 100 +- 100 mm, joint units of 1 mm
TIMEOUT, MOVE_TIMEOUT = 0.3, 0.5

FAULTS = [
    # firmware, the word whose reply is spoiled, the fault, the error said
    ("marlin", "M114", "lose", "no ok to M114 within 0.3 s"),
    ("marlin", "M114", "garble", "unreadable position report"),
    ("marlin", "M114", "late:1", "no ok to M114 within 0.3 s"),
    ("marlin", "M114", "X:500.00 Y:100.00 Z:50.00 E:0\nok", "reports X500 Y100 Z50, outside"),
    ("marlin", "G1", "lose", "no ok to G1 X190 Y100 Z50 F600 within 0.3 s"),
    ("marlin", "G1", "late:1", "no ok to G1 X190 Y100 Z50 F600 within 0.3 s"),
    ("marlin", "M400", "lose", "no ok to M400 within 0.5 s"),
    ("marlin", "M400", "late:1", "no ok to M400 within 0.5 s"),
    ("marlin", "M400", "busy", "no ok to M400 within 0.5 s"),
    ("grbl", "?", "lose", "no a ? status report within 0.3 s"),
    ("grbl", "?", "garble", "unreadable status report"),
    ("grbl", "G1", "lose", "no ok to G1 X190 Y100 Z50 F600 within 0.3 s"),
    ("grbl", "G1", "late:1", "no ok to G1 X190 Y100 Z50 F600 within 0.3 s"),
    ("grbl", "G4", "lose", "no ok to G4 P0 within 0.5 s"),
    ("grbl", "G4", "late:1", "no ok to G4 P0 within 0.5 s"),
]
STOPS = {"marlin": "sent M410 quick stop", "grbl": "sent ! feed hold and Ctrl-X reset"}


def _inside(point):
    return all(lo <= p <= hi for p, (lo, hi) in zip(point, BOX))


@pytest.mark.parametrize("firmware, word, fault, said", FAULTS)
def test_a_spoiled_reply_stops_the_driver_and_a_retry_stays_in_the_box(firmware, word, fault, said):
    sim = {"marlin": SimMarlin, "grbl": SimGrbl}[firmware]()
    try:
        arm = connect(
            "gcode:" + sim.url,
            firmware=firmware,
            box=BOX,
            timeout=TIMEOUT,
            move_timeout=MOVE_TIMEOUT,
            quiet=0.02,
        )
        arm.move_to(60, 0, 0)  # X160
        sim.faults[word] = fault
        started = time.monotonic()
        with pytest.raises(PlantError) as caught:
            arm.move_to(90, 0, 0)  # G1 X190, and then the reply is spoiled
        assert time.monotonic() - started < MOVE_TIMEOUT + TIMEOUT + 0.6
        assert said in str(caught.value) and str(caught.value).endswith(STOPS[firmware])
        moves = len(sim.moves_sent())
        for retry in (lambda: arm.move_to(90, 0, 0), lambda: arm.act((1, 0, 0)), arm.sense):
            with pytest.raises(PlantError, match="stopped after a fault: check the machine"):
                retry()
        # a late reply comes (0.3 s after it is due), and is read by nobody;
        # and the sim has had time to take in whatever a retry might have sent
        late = float(fault.partition(":")[2]) if fault.startswith("late:") else 0.0
        time.sleep(max(0.3, started + late + 0.3 - time.monotonic()))
        assert len(sim.moves_sent()) == moves
        assert _inside(sim.motion.target()) and _inside(sim.motion.now())
        arm.close()
    finally:
        sim.close()


def test_a_busy_that_never_ends_is_cut_at_the_move_timeout():
    sim = SimMarlin(busy_interval=0.02)
    try:
        arm = connect("gcode:" + sim.url, box=BOX, timeout=0.2, move_timeout=0.6, quiet=0.02)
        sim.faults["M400"] = "busy"
        started = time.monotonic()
        with pytest.raises(PlantError, match="no ok to M400 within 0.6 s; sent M410"):
            arm.move_to(10, 0, 0)
        elapsed = time.monotonic() - started
        assert 0.55 < elapsed < 1.5  # not pushed back by the busy lines, which never end
        deadline = time.monotonic() + 2
        while sim.quick_stops == 0 and time.monotonic() < deadline:
            time.sleep(0.01)
        assert sim.quick_stops == 1
        arm.close()
    finally:
        sim.close()


def test_the_move_deadline_covers_the_g1_and_the_wait():
    sim = SimMarlin()
    try:
        arm = connect("gcode:" + sim.url, box=BOX, timeout=5, move_timeout=0.4, quiet=0.02)
        sim.faults["G1"] = "late:1"  # the G1's ok would come within timeout, not within the move's
        started = time.monotonic()
        with pytest.raises(PlantError, match="no ok to G1 X110 Y100 Z50 F600 within 0.4 s"):
            arm.move_to(10, 0, 0)
        assert time.monotonic() - started < 0.95  # not the 1 s the ok took
        arm.close()
    finally:
        sim.close()
