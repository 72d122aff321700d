"""A link's line reader: max_line is a limit on every line, skip_line keeps the next.

The bytes arrive in the chunks a table gives, from an in-memory link; and a
reconnect to a plant with another joint count is refused at once.
"""

import socket
import threading

import pytest

from asn.core.plant import PlantError
from asn.plants.remote import connect
from asn.plants.remote.links import LineTooLong, Link, LinkClosed, LinkTimeout


class Chunks(Link):
    """A link that receives the given chunks, one per read, then nothing."""

    max_line = 16

    def __init__(self, *chunks):
        super().__init__()
        self.chunks = list(chunks)

    def _recv(self, timeout):
        return self.chunks.pop(0) if self.chunks else None


@pytest.mark.parametrize(
    "chunks, lines",
    [
        ([b"SENSE\n"], [b"SENSE\n"]),
        ([b"SEN", b"SE\nEV", b"AL\n"], [b"SENSE\n", b"EVAL\n"]),
        ([b"a" * 15 + b"\n"], [b"a" * 15 + b"\n"]),  # 16 bytes, the newline included
        ([b"a" * 15 + b"\nb\n"], [b"a" * 15 + b"\n", b"b\n"]),
    ],
)
def test_lines_within_max_line_are_read_whole(chunks, lines):
    link = Chunks(*chunks)
    assert [link.readline(1) for _ in lines] == lines


@pytest.mark.parametrize(
    "chunks",
    [
        [b"a" * 16 + b"\n"],  # its newline already in the buffer: still too long
        [b"a" * 40 + b"\nSENSE\n"],
        [b"a" * 10, b"a" * 10],
    ],
)
def test_a_line_longer_than_max_line_is_too_long(chunks):
    with pytest.raises(LineTooLong, match="a line longer than 16 bytes"):
        Chunks(*chunks).readline(1)


@pytest.mark.parametrize(
    "chunks",
    [
        [b"a" * 20 + b"\nSENSE\n"],
        [b"a" * 20, b"aaa\nSEN", b"SE\n"],
        [b"a" * 20, b"aaa", b"\n", b"SENSE\n"],
    ],
)
def test_skip_line_drops_the_rest_of_the_long_line_and_keeps_the_next(chunks):
    link = Chunks(*chunks)
    with pytest.raises(LineTooLong):
        link.readline(1)
    link.skip_line(1)
    assert link.readline(1) == b"SENSE\n"


def test_skip_line_times_out_and_sees_a_close():
    with pytest.raises(LinkTimeout, match="no newline within 0.05 s"):
        Chunks(b"aaa").skip_line(0.05)
    with pytest.raises(LinkClosed, match="connection closed mid-line"):
        Chunks(b"aaa", b"").skip_line(1)


def _plant_of(joints_per_connection):
    """A listener on 127.0.0.1 serving, to each connection in turn, a plant
    with the given joint count, that answers SENSE, GOAL and STEPSIZE then hangs up."""
    listener = socket.create_server(("127.0.0.1", 0))

    def serve():
        for joints in joints_per_connection:
            conn, _ = listener.accept()
            with conn, conn.makefile("rb") as reader:
                conn.sendall(f"ASN-PLANT 2 JOINTS {joints}\n".encode())
                reader.readline()  # HELLO 2
                conn.sendall(f"ASN-PLANT 2 JOINTS {joints}\n".encode())
                zeros = " 0" * joints
                for reply in (f"POS{zeros}", f"GOAL{zeros}", "STEPSIZE 1"):
                    if not reader.readline():
                        break
                    conn.sendall(f"{reply}\n".encode())
        listener.close()

    thread = threading.Thread(target=serve, daemon=True)
    thread.start()
    return listener.getsockname()[1], thread


def test_a_reconnect_to_a_plant_with_another_joint_count_is_refused_at_once():
    port, thread = _plant_of([3, 2])
    arm = connect(f"tcp://127.0.0.1:{port}", timeout=2)
    assert arm.joints == 3
    arm._drop()  # the wire drops; the next word reconnects
    with pytest.raises(PlantError) as caught:
        arm.sense()
    assert str(caught.value) == f"tcp://127.0.0.1:{port}: plant now has 2 joints, not 3"
    arm.close()
    thread.join(timeout=5)


def test_a_socket_closed_under_its_reader_is_a_closed_link_not_an_os_error():
    from asn.plants.remote.links import SocketLink

    ours, theirs = socket.socketpair()
    try:
        link = SocketLink(ours)
        ours.close()  # as the server's shutdown closes a controller's socket
        with pytest.raises(LinkClosed, match="connection lost"):
            link.readline(1.0)
    finally:
        theirs.close()
