"""The one controller's slot: taken only by a peer whose HELLO and token were accepted.

A silent peer, or many, cannot keep the token holder out; a peer has
`hello_timeout` seconds to say HELLO; a wrong token holds its address off,
doubling; a server without a token refuses one; the plant is free before
BYE is sent. Every socket is on 127.0.0.1; the deadlines are short.
"""

import socket
import time

import pytest

from asn import CartesianManipulator
from asn.core.plant import PlantError
from asn.plants.remote import PlantServer, connect, server as server_module
from asn.plants.remote.server import MAX_PENDING, PlantServer as Server

TOKEN = "s3cret"


@pytest.fixture(autouse=True)
def no_token_in_the_environment(monkeypatch):
    monkeypatch.delenv("ASN_PLANT_TOKEN", raising=False)


def _silent(server):
    """A peer that reads the greeting and says nothing."""
    sock = socket.create_connection((server.host, server.port), timeout=5)
    reader = sock.makefile("rb")
    assert reader.readline() == b"ASN-PLANT 2 JOINTS 3\n"
    return sock, reader


def _said(said, count, seconds=5.0):
    deadline = time.monotonic() + seconds
    while len(said) < count and time.monotonic() < deadline:
        time.sleep(0.01)
    return said


def test_a_silent_peer_does_not_keep_the_token_holder_out():
    said = []
    with PlantServer(CartesianManipulator(), token=TOKEN, log=said.append) as server:
        sock, reader = _silent(server)
        started = time.monotonic()
        with connect(server.url, token=TOKEN, timeout=2) as arm:
            arm.move_to(3, 2, 1)
            assert arm.sense() == (3, 2, 1)
        assert time.monotonic() - started < 1.0  # at once, not after the silent one's deadline
        sock.close()


def test_many_silent_peers_do_not_keep_it_out_either():
    with PlantServer(CartesianManipulator(), token=TOKEN, hello_timeout=60) as server:
        peers = [_silent(server) for _ in range(MAX_PENDING + 4)]
        with connect(server.url, token=TOKEN, timeout=2) as arm:
            assert arm.sense() == (0, 0, 0)
        evicted = [reader.read() for _, reader in peers[:5]]  # the longest waiting: dropped
        assert evicted == [b""] * 5  # 4 by the silent ones, 1 by the token holder
        for sock, _ in peers[5:]:  # the rest still wait for their HELLO
            sock.setblocking(False)
            with pytest.raises(BlockingIOError):
                sock.recv(1)
        for sock, _ in peers:
            sock.close()


def test_a_peer_that_says_no_hello_in_time_is_let_go():
    said = []
    with PlantServer(CartesianManipulator(), hello_timeout=0.2, log=said.append) as server:
        sock, reader = _silent(server)
        started = time.monotonic()
        assert reader.read() == b""  # the server closed it
        assert 0.15 < time.monotonic() - started < 2
        sock.close()
        assert _said(said, 2)[1].endswith(" let go (no HELLO within 0.2 s)")


def test_a_peer_whose_hello_comes_after_anothers_is_told_busy_then():
    said = []
    with PlantServer(CartesianManipulator(), log=said.append) as server:
        sock, reader = _silent(server)  # connected first, HELLO later
        with connect(server.url) as arm:
            sock.sendall(b"HELLO 2\n")
            assert reader.readline() == b"ERR busy\n" and reader.read() == b""
            assert arm.sense() == (0, 0, 0)
        sock.close()
        assert (server.served, server.refused) == (1, 1)
    assert any(line.endswith(" refused (busy)") for line in _said(said, 4))


def test_a_wrong_token_holds_its_address_off_doubling_and_logged():
    said = []
    with PlantServer(CartesianManipulator(), token=TOKEN, backoff=0.3, log=said.append) as server:
        with pytest.raises(PlantError, match="plant refused the connection: token refused"):
            connect(server.url, token="guess1")
        with pytest.raises(PlantError, match="wrong token: try again in 1 s"):
            connect(server.url, token=TOKEN)  # held off: not even the right one is heard
        time.sleep(0.35)
        with pytest.raises(PlantError, match="token refused"):
            connect(server.url, token="guess2")  # held off 0.6 s now
        time.sleep(0.35)
        with pytest.raises(PlantError, match="wrong token: try again"):
            connect(server.url, token=TOKEN)
        time.sleep(0.3)
        with connect(server.url, token=TOKEN) as arm:  # the right one clears the count
            assert arm.sense() == (0, 0, 0)
        with pytest.raises(PlantError, match="token refused"):
            connect(server.url, token="guess3")
        assert server._held_off_for("127.0.0.1") == pytest.approx(0.3, abs=0.1)
    # A drop is logged as its connection's thread ends, which may be after the
    # next connection's refusal (the peer retries on the refusal it was sent), so
    # each kind of line is read in its own order.
    drops = [line for line in said if "dropped (token refused" in line]
    refusals = [line for line in said if "refused (held off" in line]
    assert drops[0].endswith("dropped (token refused; its address held off 0.3 s)")
    assert refusals[0].endswith("refused (held off 1 s after a wrong token)")
    assert drops[1].endswith("dropped (token refused; its address held off 0.6 s)")
    assert drops[-1].endswith("dropped (token refused; its address held off 0.3 s)")
    assert (len(drops), len(refusals)) == (3, 2)


def test_a_server_without_a_token_refuses_one_nobody_asked_for():
    with PlantServer(CartesianManipulator()) as server:
        with pytest.raises(PlantError) as caught:
            connect(server.url, token=TOKEN)
        assert str(caught.value) == (
            f"{server.url}: plant refused the connection: this plant takes no token: HELLO 2"
        )
        with connect(server.url) as arm:
            assert arm.sense() == (0, 0, 0)


def test_the_token_is_compared_in_constant_time(monkeypatch):
    compared = []
    real = server_module.hmac.compare_digest

    def spy(a, b):
        compared.append((a, b))
        return real(a, b)

    monkeypatch.setattr(server_module.hmac, "compare_digest", spy)
    with PlantServer(CartesianManipulator(), token=TOKEN) as server:
        with connect(server.url, token=TOKEN) as arm:
            assert arm.sense() == (0, 0, 0)
    assert compared == [(TOKEN.encode(), TOKEN.encode())]


class _SlowGoodbye(server_module.SocketLink):
    """The server's link, lingering after it has sent BYE."""

    def send(self, data):
        super().send(data)
        if data == b"BYE\n":
            time.sleep(0.3)


def test_the_plant_is_free_before_bye_is_sent(monkeypatch):
    monkeypatch.setattr(server_module, "SocketLink", _SlowGoodbye)
    with PlantServer(CartesianManipulator()) as server:
        first = connect(server.url)
        first.close()  # BYE read: the plant is already free
        with connect(server.url) as second:
            assert second.sense() == (0, 0, 0)


@pytest.mark.parametrize("value", [float("nan"), float("inf"), 1e308, -1, 0, 86401, "soon"])
@pytest.mark.parametrize("option", ["idle_timeout", "hello_timeout"])
def test_an_absurd_timeout_is_refused_at_start(option, value):
    with pytest.raises(PlantError, match=r"timeout must be (above 0|a number)") as caught:
        Server(CartesianManipulator(), **{option: value})
    assert "\n" not in str(caught.value)


def test_a_day_is_the_longest_timeout():
    server = Server(CartesianManipulator(), idle_timeout=86400, hello_timeout=86400)
    try:
        assert server.idle_timeout == server.hello_timeout == 86400
    finally:
        server.stop()


def test_no_idle_timeout_is_none():
    server = Server(CartesianManipulator(), idle_timeout=None)
    try:
        assert server.idle_timeout is None
    finally:
        server.stop()


def test_stopping_drops_the_peers_that_have_not_said_hello():
    server = Server(CartesianManipulator(), hello_timeout=60).start()
    sock, reader = _silent(server)
    started = time.monotonic()
    server.stop()
    assert reader.read() == b"" and time.monotonic() - started < 2
    assert not any(thread.is_alive() for thread in server._threads)
    sock.close()


def test_a_peer_refused_as_busy_waits_for_no_hello():
    with PlantServer(CartesianManipulator(), hello_timeout=60) as server:
        with connect(server.url) as arm:
            for _ in range(3):
                with pytest.raises(PlantError, match="busy"):
                    connect(server.url)
            assert arm.sense() == (0, 0, 0)
            assert server._pending == {}


def _until(condition, seconds=5.0):
    deadline = time.monotonic() + seconds
    while not condition() and time.monotonic() < deadline:
        time.sleep(0.01)
    return condition()


def test_the_servers_threads_are_counted_and_joined():
    import threading

    server = Server(CartesianManipulator(), hello_timeout=60).start()
    with connect(server.url) as arm:
        assert arm.sense() == (0, 0, 0)
    assert _until(lambda: server._threads == set())  # the controller's, gone when it left
    sock, reader = _silent(server)
    assert _until(lambda: len(server._threads) == 1)  # the silent peer's, waiting
    server.stop()
    alive = [t for t in threading.enumerate() if t.name == "asn-plant-controller"]
    assert alive == [] and server._threads == set()
    sock.close()


def test_an_address_long_forgiven_starts_its_count_afresh():
    server = Server(CartesianManipulator(), token=TOKEN, backoff=0.5)
    try:
        past = time.monotonic() - 61  # held off until a minute and more ago
        server._held_off = {"192.0.2.1": (5, past), "192.0.2.2": (3, time.monotonic())}
        assert server._wrong_token("192.0.2.3") == 0.5
        assert set(server._held_off) == {"192.0.2.2", "192.0.2.3"}  # the first one forgotten
        assert server._wrong_token("192.0.2.2") == 4.0  # the fourth wrong token: 0.5 * 2**3
    finally:
        server.stop()


@pytest.mark.parametrize(
    "token, hello, why",
    [
        (TOKEN, b"HELLO 2\n", "dropped (no token)"),
        (None, b"HELLO 2 TOKEN s3cret\n", "dropped (a token, and this plant takes none)"),
    ],
)
def test_the_log_says_which_token_was_wrong(token, hello, why):
    said = []
    with PlantServer(CartesianManipulator(), token=token, log=said.append) as server:
        sock, reader = _silent(server)
        sock.sendall(hello)
        assert reader.readline().startswith(b"ERR ") and reader.read() == b""
        sock.close()
        assert _said(said, 2)[1].endswith(why)
