"""The TCP and serial drivers against the served simulated arm (127.0.0.1 only)."""

import socket
import time

import pytest

from asn import CartesianManipulator, Machine, Plant
from asn.core.plant import PlantError
from asn.plants.remote import PlantServer, connect, split_url
from asn.plants.remote.protocol import MAX_LINE


@pytest.fixture
def server():
    with PlantServer(CartesianManipulator()) as s:
        yield s


def _raw(server, hello=b"HELLO 2\n"):
    """A bare socket to the server, its greeting read, and our HELLO's answer."""
    sock = socket.create_connection((server.host, server.port), timeout=5)
    reader = sock.makefile("rb")
    greeting = reader.readline()
    if hello is not None and greeting.startswith(b"ASN-PLANT"):
        assert _talk(sock, reader, hello) == greeting
    return sock, reader, greeting


def _talk(sock, reader, line):
    sock.sendall(line)
    return reader.readline()


def test_a_raw_session_reads_as_the_protocol_says(server):
    sock, reader, greeting = _raw(server)
    assert greeting == b"ASN-PLANT 2 JOINTS 3\n"
    transcript = [
        (b"MOVE-TO 10 10 10\n", b"POS 10 10 10\n"),
        (b"EVAL\n", b"DIST 300\n"),
        (b"ACT -1 -1 -1\n", b"POS 9 9 9\n"),
        (b"SENSE\r\n", b"POS 9 9 9\n"),
        (b"EVAL\n", b"DIST 243\n"),
        (b"GOAL 9 9 0\n", b"GOAL 9 9 0\n"),
        (b"EVAL\n", b"DIST 81\n"),
        (b"STEPSIZE 2\n", b"STEPSIZE 2\n"),
        (b"ACT 1 0 -1\n", b"POS 11 9 7\n"),
        (b"STEPSIZE\n", b"STEPSIZE 2\n"),
        (b"GOAL\n", b"GOAL 9 9 0\n"),
        (b"GOAL 0 0 0\n", b"GOAL 0 0 0\n"),
        (b"MOVE-TO 200 200 200\n", b"POS 200 200 200\n"),
        (b"EVAL\n", b"DIST -11072\n"),  # 3 * 40000 - 2 ** 17: wraps, as the listing's
        (b"ACT 1 1\n", b"ERR ACT takes 3 values, not 2\n"),
        (b"MOVE-TO 40000 0 0\n", b"ERR out of range: 40000\n"),
        (b"SENSE\n", b"POS 200 200 200\n"),  # nothing changed by the refusals
        (b"HELLO 2\n", b"ASN-PLANT 2 JOINTS 3\n"),
        (b"BYE\n", b"BYE\n"),
    ]
    for request, reply in transcript:
        assert _talk(sock, reader, request) == reply, request
    assert reader.readline() == b""  # the server closed after BYE
    sock.close()


@pytest.mark.parametrize(
    "line, dropped",
    [
        (b"1 2 + .\n", True),
        (b": X 1 ; X\n", True),
        (b"__import__('os').system('touch /tmp/asn-pwned')\n", True),
        (b"BYE; SENSE\n", True),
        (b"$(reboot)\n", True),
        (b"sense\n", True),
        (b"SENSE EVAL\n", False),  # a request, refused: SENSE takes 0 values
        (b"MOVE-TO 1 2\n", False),
    ],
)
def test_nothing_is_evaluated_and_what_is_not_the_protocol_ends_the_talk(server, line, dropped):
    sock, reader, _ = _raw(server)
    assert _talk(sock, reader, line).startswith(b"ERR ")
    if dropped:
        assert reader.readline() == b""  # closed
        sock.close()
        sock, reader, _ = _raw(server)
    assert _talk(sock, reader, b"SENSE\n") == b"POS 0 0 0\n"
    sock.close()


HOSTILE_FIRST_LINES = [
    b"POST / HTTP/1.1\r\nHost: 127.0.0.1:7000\r\n\r\nMOVE-TO 77 -55 33\n",
    b"GET / HTTP/1.1\r\n\r\n",
    b"MOVE-TO 77 -55 33\n",
    b"HELLO\nMOVE-TO 77 -55 33\n",
    b"HELLO 1\nMOVE-TO 77 -55 33\n",
    b"X" * 5000 + b"\nMOVE-TO 77 -55 33\n",
]


@pytest.mark.parametrize("sent", HOSTILE_FIRST_LINES, ids=lambda sent: repr(sent[:16]))
def test_a_first_line_that_is_not_hello_never_moves_the_arm(server, sent):
    sock, reader, greeting = _raw(server, hello=None)
    assert greeting == b"ASN-PLANT 2 JOINTS 3\n"
    sock.sendall(sent)
    try:
        assert reader.readline().startswith(b"ERR ")
        assert reader.readline() == b""  # and the connection is closed
    except ConnectionResetError:  # closed with our unread bytes still in its buffer
        pass
    sock.close()
    with connect(server.url) as arm:
        assert arm.sense() == (0, 0, 0)


def test_an_overlong_line_is_refused_and_the_talk_goes_on(server):
    sock, reader, _ = _raw(server)
    assert _talk(sock, reader, b"S" * (MAX_LINE * 50) + b"\n") == b"ERR line too long\n"
    assert _talk(sock, reader, b"MOVE-TO 1 2 3\n") == b"POS 1 2 3\n"
    exact = b"SENSE" + b" " * (MAX_LINE - 6) + b"\n"
    assert len(exact) == MAX_LINE
    assert _talk(sock, reader, exact) == b"POS 1 2 3\n"
    assert _talk(sock, reader, b" " + exact) == b"ERR line too long\n"
    sock.close()


def test_a_second_controller_is_refused_busy(server):
    first = connect(server.url)
    with pytest.raises(PlantError, match="refused the connection: busy"):
        connect(server.url)
    sock, reader, greeting = _raw(server)
    assert greeting == b"ERR busy\n" and reader.readline() == b""
    sock.close()
    first.close()
    second = connect(server.url)  # free again once the first said BYE
    assert second.sense() == (0, 0, 0)
    second.close()
    assert server.refused == 2


def test_the_driver_is_a_plant_and_runs_the_session_as_the_simulation(server):
    with connect(server.url) as arm:
        assert isinstance(arm, Plant)
        driven, local = Machine(plant=arm), Machine()
        for m in (driven, local):
            m.r = 13
            m.move_to(10, 10, 10)
            m.init()
            m.steps(300)
        assert driven.position == local.position == server.plant.sense()
        assert (driven.weights == local.weights).all()
        assert (driven.rnd, driven.p, driven.pold, driven.r, driven.nsteps) == (
            local.rnd,
            local.p,
            local.pold,
            local.r,
            local.nsteps,
        )


def test_the_driver_adopts_the_plant_it_finds():
    plant = CartesianManipulator(position=(5, -5, 7), goal=(1, 2, 3), stepsize=4)
    with PlantServer(plant) as s, connect(s.url) as arm:
        assert (arm.sense(), arm.goal, arm.stepsize) == ((5, -5, 7), (1, 2, 3), 4)
        arm.stepsize = 65538  # a cell: wraps to 2
        assert arm.stepsize == plant.stepsize == 2
        arm.set_goal(0, 0, 0)
        assert plant.goal == (0, 0, 0) and arm.eval() == 25 + 25 + 49


def test_the_driver_checks_its_moves(server):
    with connect(server.url) as arm:
        with pytest.raises(PlantError, match="2 values for 3 joints"):
            arm.act((1, 1))
        with pytest.raises(PlantError, match="4 values for 3 joints"):
            arm.move_to(1, 2, 3, 4)
        assert arm.sense() == (0, 0, 0)


def test_a_plant_refusal_is_one_line_and_keeps_the_link():
    class Fragile(CartesianManipulator):
        def act(self, moves):
            raise PlantError("motor 2 stalled")

    with PlantServer(Fragile()) as s, connect(s.url) as arm:
        with pytest.raises(PlantError) as caught:
            arm.act((1, 0, 0))
        assert str(caught.value) == f"{s.url}: plant refused ACT: plant: motor 2 stalled"
        assert arm.sense() == (0, 0, 0) and arm.reconnects == 0


def test_the_server_stops_cleanly_with_a_controller_attached():
    s = PlantServer(CartesianManipulator()).start()
    arm = connect(s.url, timeout=2)
    s.stop()
    with pytest.raises(PlantError):
        arm.sense()
    with pytest.raises(PlantError, match="cannot connect"):
        arm.sense()  # the reconnect finds nobody
    assert not s._acceptor.is_alive() and not any(t.is_alive() for t in s._threads)


BAD_URLS = [
    ("http://127.0.0.1:80", "not a plant URL"),
    ("127.0.0.1:7000", "not a plant URL"),
    ("tcp://", "no host or port"),
    ("tcp://127.0.0.1", "expected tcp://HOST:PORT"),
    ("tcp://127.0.0.1:x", "expected tcp://HOST:PORT"),
    ("tcp://127.0.0.1:70000", "expected tcp://HOST:PORT"),
    ("tcp://127.0.0.1:7000?speed=3", "unknown option speed"),
    ("tcp://127.0.0.1:7000?timeout=0", "timeout must be positive"),
    ("tcp://127.0.0.1:7000?timeout=soon", "timeout must be a number"),
    ("tcp://127.0.0.1:0", "expected tcp://HOST:PORT"),
    ("tcp://127.0.0.1:7000?timeout=inf", "timeout must be at most 86400, not 'inf'"),
    ("tcp://127.0.0.1:7000?timeout=1e300", "timeout must be at most 86400, not '1e300'"),
    ("tcp://127.0.0.1:7000?timeout=86401", "timeout must be at most 86400"),
    ("tcp://127.0.0.1:7000?timeout=nan", "timeout must be positive, not 'nan'"),
    ("tcp://127.0.0.1:7000?timeout=-1", "timeout must be positive"),
    ("serial:loop://?baud=inf", "baud must be at most 1e+07, not 'inf'"),
    ("serial:loop://?baud=1e300", "baud must be at most 1e+07"),
    ("serial:loop://?baud=9600.5", "baud must be a whole number, not '9600.5'"),
    ("serial:loop://?baud=0", "baud must be positive"),
]


@pytest.mark.parametrize("url, message", BAD_URLS)
def test_bad_urls_are_one_line(url, message):
    with pytest.raises(PlantError) as caught:
        connect(url)
    assert message in str(caught.value) and "\n" not in str(caught.value)


@pytest.mark.parametrize(
    "url, target, options",
    [
        ("tcp://127.0.0.1:7000", "127.0.0.1:7000", {}),
        ("tcp://127.0.0.1:7000?timeout=2", "127.0.0.1:7000", {"timeout": "2"}),
        ("serial:///dev/ttyUSB0?baud=9600", "/dev/ttyUSB0", {"baud": "9600"}),
        ("serial:/dev/ttyACM0", "/dev/ttyACM0", {}),
        ("serial:COM3?baud=115200", "COM3", {"baud": "115200"}),
        ("serial:loop://", "loop://", {}),
        ("serial://socket://127.0.0.1:7000", "socket://127.0.0.1:7000", {}),
        (
            "serial:socket://127.0.0.1:7000?logging=debug&baud=1",
            "socket://127.0.0.1:7000?logging=debug",
            {"baud": "1"},
        ),
    ],
)
def test_urls_split(url, target, options):
    assert split_url(url, ("timeout", "baud"))[1:] == (target, options)


def test_a_refused_port_is_one_line():
    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    sock.close()  # nobody listens there now
    with pytest.raises(PlantError, match=f"tcp://127.0.0.1:{port}: cannot connect"):
        connect(f"tcp://127.0.0.1:{port}")


# -- the serial driver (pyserial's socket:// and loop:// stand in for a port) ----
def test_the_serial_driver_against_the_served_arm(server):
    pytest.importorskip("serial")
    url = f"serial:socket://{server.host}:{server.port}?baud=9600"
    with connect(url, timeout=5) as arm:
        driven, local = Machine(plant=arm), Machine()
        for m in (driven, local):
            m.move_to(10, 10, 10)
            m.init()
            m.steps(100)
        assert driven.position == local.position
        assert (driven.weights == local.weights).all()


def test_a_serial_loopback_is_not_a_plant():
    pytest.importorskip("serial")
    started = time.monotonic()
    with pytest.raises(PlantError, match="serial:loop://: bad greeting: not an ASN-PLANT"):
        connect("serial:loop://", timeout=0.3)
    assert time.monotonic() - started < 3


def test_a_missing_serial_port_is_one_line():
    pytest.importorskip("serial")
    with pytest.raises(PlantError, match="cannot open /dev/asn-no-such-port"):
        connect("serial:///dev/asn-no-such-port")


def test_serve_blocks_until_stopped():
    import threading

    from asn.plants.remote import serve

    started = []
    thread = threading.Thread(
        target=serve,
        args=(CartesianManipulator(position=(1, 2, 3)),),
        kwargs={"ready": started.append},
        daemon=True,
    )
    thread.start()
    deadline = time.monotonic() + 5
    while not started and time.monotonic() < deadline:
        time.sleep(0.01)
    server = started[0]
    assert server.host == "127.0.0.1"
    with connect(server.url) as arm:
        assert arm.sense() == (1, 2, 3)
    server.stop()
    thread.join(timeout=5)
    assert not thread.is_alive()


def test_a_plant_that_cannot_sense_fails_the_connect_in_one_line():
    class Blind(CartesianManipulator):
        calls = 0

        def sense(self):
            Blind.calls += 1
            if Blind.calls > 1:  # the server's own count of joints passes
                raise PlantError("encoder X unplugged")
            return super().sense()

    with PlantServer(Blind()) as s:
        with pytest.raises(PlantError) as caught:
            connect(s.url)
        assert str(caught.value) == (f"{s.url}: plant refused SENSE: plant: encoder X unplugged")
        time.sleep(0.1)
        sock, reader, greeting = _raw(s)  # and the plant is free again
        assert greeting == b"ASN-PLANT 2 JOINTS 3\n"
        sock.close()


def test_the_shell_toolbar_names_a_remote_arm(server):
    from asn.shell.repl import toolbar_text

    assert "PLANT" not in toolbar_text(Machine())
    with connect(server.url) as arm:
        text = toolbar_text(Machine(plant=arm))
    assert f"STD= 200  PLANT {server.url}" in text  # the hint follows where 80 columns allow
    assert len(text) <= 80


def test_an_overlong_first_line_is_drained_then_refused_cleanly(server):
    sock, reader, _ = _raw(server, hello=None)
    sock.sendall(b"X" * 20000 + b"\n")
    assert reader.readline() == b"ERR expected HELLO 2 first\n"  # no reset: all was read
    assert reader.readline() == b""
    sock.close()


def test_the_largest_timeout_is_allowed():
    with PlantServer(CartesianManipulator()) as server:
        with connect(f"{server.url}?timeout=86400") as arm:
            assert arm.timeout == 86400 and arm.sense() == (0, 0, 0)


@pytest.mark.parametrize("query, baud", [("", 9600), ("?baud=10000000", 10_000_000)])
def test_a_serial_plants_baud(monkeypatch, query, baud):
    from asn.plants.remote import links

    opened = []

    def open_port(url, speed, timeout):
        opened.append(speed)
        raise links.LinkError("no port here")

    monkeypatch.setattr(links.SerialLink, "open", staticmethod(open_port))
    with pytest.raises(PlantError, match="no port here"):
        connect(f"serial:loop://{query}")
    assert opened == [baud]
