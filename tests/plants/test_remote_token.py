"""The shared token: a server that has one admits only controllers that send it.

A server bound beyond loopback cannot start without one; the driver takes
it from `token=`, `token_file=` (also as a URL key) or ASN_PLANT_TOKEN,
sends it in every HELLO (a reconnect's too), and a refusal is one line.
"""

import os
import socket
import time

import pytest

from asn import CartesianManipulator
from asn.core.plant import PlantError
from asn.plants.remote import PlantServer, connect
from asn.plants.remote.tokens import find_token, read_token


@pytest.fixture
def guarded():
    with PlantServer(CartesianManipulator(), token="s3cret") as server:
        yield server


@pytest.fixture(autouse=True)
def no_token_in_the_environment(monkeypatch):
    monkeypatch.delenv("ASN_PLANT_TOKEN", raising=False)


@pytest.mark.parametrize("host", ["0.0.0.0", "", "::", "192.0.2.1", "example.org"])
def test_a_server_beyond_loopback_needs_a_token(host):
    with pytest.raises(PlantError, match="needs a token: whoever reaches the port"):
        PlantServer(CartesianManipulator(), host=host)


@pytest.mark.parametrize("token", ["", "two words", "t" * 65])
def test_a_server_refuses_a_malformed_token(token):
    with pytest.raises(PlantError, match="bad token: a token is 1 to 64 printable"):
        PlantServer(CartesianManipulator(), token=token)


@pytest.mark.parametrize("options", [{"token": "wrong"}, {"token": "s3cre"}])
def test_without_the_right_token_the_connection_is_refused(guarded, options):
    with pytest.raises(PlantError) as caught:
        connect(guarded.url, **options)
    assert str(caught.value) == f"{guarded.url}: plant refused the connection: token refused"


def test_a_controller_with_no_token_is_told_one_is_required_and_how_to_give_it(guarded):
    with pytest.raises(PlantError) as caught:
        connect(guarded.url)
    assert str(caught.value) == (
        f"{guarded.url}: plant refused the connection: it requires a token: "
        "add ?token_file=FILE to the URL, or set ASN_PLANT_TOKEN"
    )


def test_the_token_by_keyword_by_file_and_from_the_environment(guarded, tmp_path, monkeypatch):
    path = tmp_path / "token"
    path.write_text("  s3cret  \n")
    with connect(guarded.url, token="s3cret") as arm:
        arm.move_to(1, 2, 3)
    with connect(f"{guarded.url}?token_file={path}") as arm:
        assert arm.sense() == (1, 2, 3)
    monkeypatch.setenv("ASN_PLANT_TOKEN", "s3cret")
    with connect(guarded.url) as arm:
        assert arm.sense() == (1, 2, 3)


def test_a_reconnect_sends_the_token_again(guarded):
    with connect(guarded.url, token="s3cret") as arm:
        arm.move_to(4, 5, 6)
        arm.sense()
        arm._link.sock.shutdown(socket.SHUT_RDWR)  # the wire drops
        assert arm.sense() == (4, 5, 6) and arm.reconnects == 1


@pytest.mark.parametrize(
    "options, message",
    [
        ({"token": "two words"}, "the token: a token is 1 to 64 printable characters"),
        ({"token_file": "/nonexistent/t"}, "cannot read the token file /nonexistent/t"),
    ],
)
def test_a_bad_token_for_the_driver_is_one_line(guarded, options, message):
    with pytest.raises(PlantError) as caught:
        connect(guarded.url, **options)
    assert str(caught.value).startswith(f"{guarded.url}: {message}")
    assert "\n" not in str(caught.value)


def test_the_server_logs_who_comes_and_goes():
    said = []
    with PlantServer(CartesianManipulator(), log=said.append) as server:
        first = connect(server.url)
        peer = "127.0.0.1:%d" % first._link.sock.getsockname()[1]
        with pytest.raises(PlantError, match="busy"):
            connect(server.url)
        first.close()
        deadline = time.monotonic() + 5
        while len(said) < 3 and time.monotonic() < deadline:
            time.sleep(0.01)
        with socket.create_connection((server.host, server.port)) as sock:
            stranger = "127.0.0.1:%d" % sock.getsockname()[1]
            sock.sendall(b"POST / HTTP/1.1\r\n")
            assert sock.makefile("rb").readlines()[-1] == b"ERR expected HELLO 2 first\n"
    assert said[0] == f"controller {peer} connected"
    assert said[1].startswith("controller 127.0.0.1:") and said[1].endswith(" refused (busy)")
    assert said[2:] == [
        f"controller {peer} left",
        f"controller {stranger} connected",
        f"controller {stranger} dropped (not the protocol)",
    ]


def _raw(server, *lines, hello=True):
    """A socket that reads the greeting, says HELLO 2 and `lines`, and reads
    until the server closes (or, with no lines, closes itself)."""
    with socket.create_connection((server.host, server.port), timeout=5) as sock:
        peer = "127.0.0.1:%d" % sock.getsockname()[1]
        reader = sock.makefile("rb")
        reader.readline()
        for line in ([b"HELLO 2\n"] if hello else []) + list(lines):
            sock.sendall(line)
        if lines:
            reader.read()  # until the server closes
    return peer


@pytest.mark.parametrize(
    "hello, lines, why",
    [
        (False, [], "left"),  # gone before its HELLO
        (True, [], "left"),  # gone after it, without BYE
        (True, [b"SENSE\n", b"BYE\n"], "left"),
        (False, [b"GET / HTTP/1.1\r\n"], "dropped (not the protocol)"),
        (False, [b"HELLO " + b"2" * 200 + b"\n"], "dropped (not the protocol)"),
        (True, [b"SENSE\n", b"Host: x\n"], "dropped (not the protocol)"),
        (False, [b"HELLO 2 TOKEN wrong\n"], "dropped (token refused; its address held off 1 s)"),
    ],
)
def test_the_log_says_why_each_controller_went(hello, lines, why):
    said = []
    token = "s3cret" if b"TOKEN" in b"".join(lines) else None
    with PlantServer(CartesianManipulator(), token=token, log=said.append) as server:
        peer = _raw(server, *lines, hello=hello)
        deadline = time.monotonic() + 5
        while len(said) < 2 and time.monotonic() < deadline:
            time.sleep(0.01)
    assert said == [f"controller {peer} connected", f"controller {peer} {why}"]


@pytest.mark.parametrize("hello", [False, True])
def test_the_log_says_when_a_silent_controller_is_let_go(hello):
    said = []
    with PlantServer(
        CartesianManipulator(), idle_timeout=0.2, hello_timeout=0.2, log=said.append
    ) as server:
        with socket.create_connection((server.host, server.port), timeout=5) as sock:
            reader = sock.makefile("rb")
            reader.readline()
            if hello:
                sock.sendall(b"HELLO 2\n")
                reader.readline()
            assert reader.read() == b""  # closed by the server
        deadline = time.monotonic() + 5
        while len(said) < 2 and time.monotonic() < deadline:
            time.sleep(0.01)
    assert said[1].endswith(" let go (idle)" if hello else " let go (no HELLO within 0.2 s)")


class _Socket:
    def __init__(self, peer):
        self.peer = peer

    def getpeername(self):
        if self.peer is None:
            raise OSError("not connected")
        return self.peer


@pytest.mark.parametrize(
    "peer, text",
    [
        (("127.0.0.1", 5000), "127.0.0.1:5000"),
        (("::1", 5000, 0, 0), "[::1]:5000"),
        (None, "a controller"),
    ],
)
def test_a_peer_is_named_by_its_address(peer, text):
    from asn.plants.remote.server import _peer

    assert _peer(_Socket(peer)) == text


def test_a_token_file_gives_its_first_line(guarded, tmp_path):
    path = tmp_path / "token"
    path.write_text("  s3cret \nthe second line is a comment\n")
    with connect(guarded.url, token_file=str(path)) as arm:
        assert arm.sense() == (0, 0, 0)


def test_a_blank_first_line_is_refused_not_skipped(tmp_path):
    path = tmp_path / "token"
    path.write_text("\n  s3cret\n")
    with pytest.raises(PlantError) as caught:
        read_token(str(path))
    assert str(caught.value) == f"the token file {path}: its first line is blank"


@pytest.mark.parametrize("text", ["", "\n", "  \n\n"])
def test_an_empty_token_file_is_refused(tmp_path, text):
    path = tmp_path / "token"
    path.write_text(text)
    with pytest.raises(PlantError, match="a token is 1 to 64 printable characters"):
        read_token(str(path))


def test_a_fifo_for_a_token_file_is_refused_not_waited_on(tmp_path):
    path = tmp_path / "fifo"
    os.mkfifo(path)
    with pytest.raises(PlantError) as caught:
        read_token(str(path))  # no writer: an open() would wait for ever
    assert str(caught.value) == f"the token file {path} is not a regular file"


@pytest.mark.skipif(not os.path.exists("/dev/zero"), reason="no /dev/zero")
def test_a_device_for_a_token_file_is_refused():
    with pytest.raises(PlantError, match="the token file /dev/zero is not a regular file"):
        read_token("/dev/zero")


def test_a_huge_token_file_is_read_only_as_far_as_its_first_line(tmp_path):
    path = tmp_path / "token"
    with open(path, "wb") as f:
        f.write(b"s3cret\n")
        f.truncate(2**40)  # sparse: a terabyte of zeros after the token, read whole no more
    assert read_token(str(path)) == "s3cret"


def test_the_environments_token_is_checked_too(monkeypatch):
    monkeypatch.setenv("ASN_PLANT_TOKEN", "two words")
    with pytest.raises(PlantError, match="ASN_PLANT_TOKEN: a token is 1 to 64 printable"):
        find_token()
    monkeypatch.setenv("ASN_PLANT_TOKEN", "  ")
    assert find_token() is None


def test_an_empty_token_given_is_refused_not_the_environments_used(monkeypatch):
    monkeypatch.setenv("ASN_PLANT_TOKEN", "s3cret")
    with pytest.raises(PlantError, match="the token: a token is 1 to 64 printable"):
        find_token(token="")
    assert find_token() == "s3cret" and find_token(token="other") == "other"


def test_a_token_file_that_cannot_be_read_is_one_line(tmp_path, monkeypatch):
    path = tmp_path / "token"
    path.write_text("s3cret\n")

    class Failing:
        def __init__(self, fd, mode):
            self.fd = fd

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            os.close(self.fd)
            return False

        def read(self, size):
            raise OSError(5, "Input/output error")

    import asn.plants.remote.tokens as tokens

    monkeypatch.setattr(tokens.os, "fdopen", Failing)
    monkeypatch.setattr(tokens.stat, "S_ISREG", lambda mode: True)
    with pytest.raises(PlantError) as caught:
        read_token(str(path))
    assert str(caught.value) == f"cannot read the token file {path}: Input/output error"
