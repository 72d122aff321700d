"""Stock builds: what the driver sends that a firmware may lack, and Appendix A on them.

A stock Marlin (INCH_MODE_SUPPORT off) answers G21 with `echo:Unknown
command`; its units are then millimetres, so the driver carries on. A
build without a command the driver cannot do without is refused at
connect in one line naming the command. The printed session of Appendix A
runs on the stock Marlin simulation and on GRBL and reproduces every
legible figure.
"""

import io

import pytest

pytest.importorskip("serial")

from asn import Machine  # noqa: E402
from asn.appendix.replay import R_BEFORE_INIT, appendix_a, replay_transcript, score  # noqa: E402
from asn.core.machine import APPENDIX_A_RND  # noqa: E402
from asn.core.plant import PlantError  # noqa: E402
from asn.plants.remote import connect  # noqa: E402
from asn.shell.repl import Output, run_lines  # noqa: E402
from asn.words.vocabulary import AsnForth  # noqa: E402
from support.gcode_firmware import SimGrbl, SimMarlin, SimStockMarlin  # noqa: E402

BOX = ((40, 160), (40, 160), (0, 100))


def _connect(sim, **options):
    settings = dict(mm=0.25, box=BOX, feed=3000, timeout=2, quiet=0.02, **options)
    return connect("gcode:" + sim.url, **settings)


def test_a_stock_marlin_says_unknown_to_g21_and_the_driver_carries_on():
    sim = SimStockMarlin()
    try:
        with _connect(sim) as arm:
            arm.move_to(4, -4, 0)
            assert arm.sense() == (4, -4, 0)
        assert "G21" in sim.received and "G90" in sim.received
        assert sim.moves_sent() == ["G1 X101 Y99 Z50 F3000"]
    finally:
        sim.close()


@pytest.mark.parametrize(
    "missing, message",
    [
        ("G90", "does not know G90 (absolute moves), which the driver needs"),
        ("M400", "does not know M400 (waiting for a move to finish), which the driver needs"),
        ("M114", "does not know M114 (the position report), which the driver needs"),
    ],
)
def test_a_build_without_a_needed_command_is_refused_in_one_line(missing, message):
    sim = SimStockMarlin(missing=(missing,))
    try:
        with pytest.raises(PlantError) as caught:
            _connect(sim)
        text = str(caught.value)
        assert message in text and text.endswith(": every Marlin build has it")
        assert "\n" not in text and sim.moves_sent() == []
    finally:
        sim.close()


def test_an_unknown_command_after_connecting_is_still_a_fault():
    sim = SimStockMarlin()
    try:
        with _connect(sim) as arm:
            sim.missing.add("M400")
            with pytest.raises(PlantError, match="Unknown command.*to M400; sent M410"):
                arm.move_to(1, 0, 0)
    finally:
        sim.close()


@pytest.mark.parametrize("make, firmware", [(SimStockMarlin, "marlin"), (SimGrbl, "grbl")])
def test_appendix_a_on_the_firmware_reproduces_every_legible_figure(make, firmware):
    sim = make(seconds_per_mm=0.0)
    try:
        with _connect(sim, firmware=firmware) as arm:
            machine = Machine(APPENDIX_A_RND, plant=arm)
            machine.r = R_BEFORE_INIT
            buffer = io.StringIO()
            out = Output(buffer)
            run_lines(AsnForth(machine, out=out), appendix_a()["session"], out)
        matched, total, mismatches = score(buffer.getvalue())
        assert mismatches == [] and matched == total >= 1498
        assert buffer.getvalue() == replay_transcript()
    finally:
        sim.close()


def test_a_marlin_with_inch_mode_is_set_to_millimetres():
    sim = SimMarlin()
    try:
        with _connect(sim) as arm:
            assert arm.sense() == (0, 0, 0)
        assert sim.received[1:4] == ["G21", "G90", "M400"]  # after the first M114
    finally:
        sim.close()
