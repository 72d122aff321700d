"""Faults on the wire: each is one PlantError line, and nothing is lost.

A line proxy between driver and server injects each fault once at a chosen
request: the connection dropped before or after the server acted, a stall,
garbage, half a reply. The run is retried from its last completed step
and must end bit-exact with an uninterrupted local simulation. A real
server process is killed mid-run and restarted; a soak test drops many
controllers and checks the server still serves and leaks nothing.
"""

import copy
import os
import socket
import subprocess
import sys
import threading
import time

import pytest

from asn import CartesianManipulator, Machine
from asn.core.plant import PlantError
from asn.plants.remote import TIMEOUT, PlantServer, connect


class FaultyProxy:
    """Forwards protocol lines; once, at the n-th `word` request, a fault."""

    def __init__(self, upstream, word, nth, fault):
        self.upstream, self.word, self.nth, self.fault = upstream, word, nth, fault
        self.seen = 0
        self.done = False
        self.listener = socket.create_server(("127.0.0.1", 0))
        self.url = f"tcp://127.0.0.1:{self.listener.getsockname()[1]}"
        self.threads = []
        self.sockets = []
        self.accepting = threading.Thread(target=self._accept, daemon=True)
        self.accepting.start()

    def _accept(self):
        while True:
            try:
                client, _ = self.listener.accept()
            except OSError:
                return
            thread = threading.Thread(target=self._relay, args=(client,), daemon=True)
            self.threads.append(thread)
            thread.start()

    def _relay(self, client):
        server = socket.create_connection(self.upstream)
        self.sockets += [client, server]
        c_in, s_in = client.makefile("rb"), server.makefile("rb")
        try:
            client.sendall(s_in.readline())  # the greeting
            while True:
                request = c_in.readline()
                if not request:
                    return
                if not self.done and request.split()[0].decode() == self.word:
                    self.seen += 1
                    if self.seen == self.nth:
                        self.done = True
                        self._inject(request, client, server, s_in)
                        return
                server.sendall(request)
                client.sendall(s_in.readline())
        except OSError:
            pass
        finally:
            client.close()
            server.close()

    def _inject(self, request, client, server, s_in):
        if self.fault == "drop before":
            return  # the server never saw it
        server.sendall(request)
        reply = s_in.readline()  # the server acted on it
        if self.fault == "drop after":
            return
        if self.fault == "garbage":
            client.sendall(b"P0S 1 2 3\n")
            time.sleep(0.3)
        elif self.fault == "noise":
            client.sendall(b"\x00\xff\xfe junk\n")
            time.sleep(0.3)
        elif self.fault == "half then close":
            client.sendall(reply[: len(reply) // 2])
        elif self.fault in ("stall", "half then stall"):
            if self.fault == "half then stall":
                client.sendall(reply[: len(reply) // 2])
            client.settimeout(3)  # until the driver gives up
            try:
                client.recv(100)
            except OSError:
                pass

    def close(self):
        self.listener.close()
        for s in self.sockets:
            try:
                s.close()
            except OSError:
                pass


def _local(steps):
    m = Machine()
    m.r = 13
    m.move_to(10, 10, 10)
    m.init()
    m.steps(steps)
    return m


def _state(m):
    return (
        m.position,
        m.weights.tolist(),
        m.rnd,
        m.p,
        m.pold,
        m.r,
        m.nsteps,
        m.x.tolist(),
        m.s.tolist(),
        m.y.tolist(),
    )


def _checkpoint(m):
    net = m.network
    return (
        m.rnd,
        m.p,
        m.pold,
        m.r,
        m.nsteps,
        copy.deepcopy((net.w, net.x, net.s, net.y, net.yold)),
    )


def _rollback(m, saved):
    """Back to the last completed step (what the machine's contract does)."""
    m.rnd, m.p, m.pold, m.r, m.nsteps, lists = saved
    net = m.network
    net.w, net.x, net.s, net.y, net.yold = copy.deepcopy(lists)


def _run_retrying(m, steps, pause=0.0, attempts=50):
    """Steps to `steps`, each fault rolled back and the step retried."""
    faults = []
    while m.nsteps < steps:
        saved = _checkpoint(m)
        try:
            m.step()
        except PlantError as e:
            faults.append(str(e))
            _rollback(m, saved)
            assert len(faults) < attempts, faults
            time.sleep(pause)
    return faults


def _start(m):
    m.r = 13
    m.move_to(10, 10, 10)
    m.init()


FAULTS = [
    # (fault, where, what the one line says)
    ("drop before", ("ACT", 40), r"connection closed \(during ACT\)"),
    ("drop after", ("ACT", 40), r"connection closed \(during ACT\)"),
    ("drop after", ("EVAL", 40), r"connection closed \(during EVAL\)"),
    ("drop after", ("SENSE", 40), r"connection closed \(during SENSE\)"),
    ("stall", ("EVAL", 40), r"no reply within 1 s \(during EVAL\)"),
    ("stall", ("ACT", 40), r"no reply within 1 s \(during ACT\)"),
    ("garbage", ("EVAL", 40), r"garbled reply to EVAL \(expected DIST\)"),
    ("garbage", ("ACT", 40), r"garbled reply to ACT \(expected POS\)"),
    ("noise", ("SENSE", 40), r"garbled reply to SENSE \(not printable ASCII\)"),
    ("half then close", ("ACT", 40), r"connection closed mid-line \(during ACT\)"),
    ("half then stall", ("EVAL", 40), r"no reply within 1 s \(during EVAL\)"),
]


@pytest.mark.parametrize("fault, where, message", FAULTS)
def test_a_fault_is_one_line_and_the_run_continues_exactly(fault, where, message):
    with PlantServer(CartesianManipulator()) as server:
        proxy = FaultyProxy((server.host, server.port), *where, fault)
        try:
            arm = connect(proxy.url, timeout=1)
            m = Machine(plant=arm)
            _start(m)
            faults = _run_retrying(m, 120)
            assert proxy.done
            assert len(faults) == 1 and arm.reconnects == 1
            assert faults[0].startswith(proxy.url + ": ") and "\n" not in faults[0]
            assert __import__("re").search(message, faults[0]), faults[0]
            assert _state(m) == _state(_local(120))
            assert server.plant.sense() == m.position
            arm.close()
        finally:
            proxy.close()


def test_the_default_timeout_is_stated_and_configurable():
    assert TIMEOUT == 5.0
    with PlantServer(CartesianManipulator()) as server:
        with connect(server.url) as arm:
            assert arm.timeout == TIMEOUT
        with connect(server.url + "?timeout=0.25") as arm:
            assert arm.timeout == 0.25
        with connect(server.url, timeout=2) as arm:
            assert arm.timeout == 2


def test_a_stall_gives_up_within_the_timeout():
    with PlantServer(CartesianManipulator()) as server:
        proxy = FaultyProxy((server.host, server.port), "EVAL", 1, "stall")
        try:
            arm = connect(proxy.url, timeout=0.3)
            started = time.monotonic()
            with pytest.raises(PlantError, match="no reply within 0.3 s"):
                arm.eval()
            assert 0.3 <= time.monotonic() - started < 1.2
        finally:
            proxy.close()


def test_the_machine_itself_stays_at_the_last_completed_step():
    with PlantServer(CartesianManipulator()) as server:
        proxy = FaultyProxy((server.host, server.port), "EVAL", 30, "drop after")
        try:
            m = Machine(plant=connect(proxy.url, timeout=1))
            _start(m)
            with pytest.raises(PlantError):
                m.steps(100)
            assert _state(m) == _state(_local(27))  # INIT's EVAL and MOVE-TO's are two
            m.steps(100 - m.nsteps)
            assert _state(m) == _state(_local(100))
        finally:
            proxy.close()


# -- a real server process killed mid-run, and another started in its place ----
def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _serve_process(port):
    code = "import sys; from asn.commands.plant import main; sys.exit(main(sys.argv[1:]))"
    process = subprocess.Popen(
        [sys.executable, "-c", code, "serve", "--port", str(port)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    line = process.stdout.readline()
    assert line.startswith(f"asn plant: serving the simulated arm on tcp://127.0.0.1:{port}"), (
        line + process.stderr.read()
    )
    return process


def test_a_server_killed_mid_run_and_restarted():
    port = _free_port()
    url = f"tcp://127.0.0.1:{port}"
    servers = [_serve_process(port)]
    try:
        m = Machine(plant=connect(url, timeout=2))
        _start(m)
        m.steps(200)
        servers[0].kill()  # SIGKILL between steps: no goodbye
        servers[0].wait()
        saved = _checkpoint(m)
        with pytest.raises(PlantError) as caught:
            m.step()
        assert str(caught.value) == f"{url}: cannot connect: Connection refused"
        _rollback(m, saved)
        servers.append(_serve_process(port))  # a fresh arm, at 0 0 0

        def kill_and_restart():  # and once more, mid-request
            time.sleep(0.3)
            servers[1].kill()
            servers[1].wait()
            time.sleep(0.2)
            servers.append(_serve_process(port))

        chaos = threading.Thread(target=kill_and_restart)
        chaos.start()
        faults = _run_retrying(m, 3000, pause=0.05, attempts=200)
        chaos.join()
        assert len(servers) == 3 and m.plant.reconnects >= 2
        assert faults and all(f.startswith(url + ": ") and "\n" not in f for f in faults)
        assert _state(m) == _state(_local(3000))
        m.plant.close()
    finally:
        for process in servers:
            if process.poll() is None:
                process.kill()
                process.wait()


# -- soak: controllers come, run, and vanish; the server stays up and clean ----
def _open_fds():
    return len(os.listdir("/proc/self/fd"))


def _polite(url):
    with connect(url, timeout=2) as arm:
        m = Machine(plant=arm)
        m.move_to(10, 10, 10)
        m.init()
        m.steps(20)


def _rude(url):
    arm = connect(url, timeout=2)
    arm.act((1, 0, -1))
    arm._link.sock.close()  # vanish without BYE


def _silent(server):
    socket.create_connection((server.host, server.port)).close()


def _half_line(server):
    sock = socket.create_connection((server.host, server.port))
    sock.recv(100)
    sock.sendall(b"MOVE-TO 1 2")
    sock.close()


def _flood(server):
    sock = socket.create_connection((server.host, server.port))
    try:
        sock.sendall(b"X" * 100_000)
    except OSError:
        pass
    sock.close()


def _when_free(url, seconds=5):
    """A connection once the last controller's teardown is done."""
    deadline = time.monotonic() + seconds
    while True:
        try:
            return connect(url, timeout=2)
        except PlantError as e:
            if "busy" not in str(e) or time.monotonic() > deadline:
                raise
            time.sleep(0.01)


@pytest.mark.skipif(not os.path.isdir("/proc/self/fd"), reason="counts fds in /proc")
def test_soak_many_controllers_leave_the_server_serving_and_clean():
    threads_before, fds_before = threading.active_count(), _open_fds()
    server = PlantServer(CartesianManipulator()).start()
    started = time.monotonic()
    try:
        kinds = [_polite, _rude, _silent, _half_line, _flood]
        errors = []

        def worker(offset):
            for k in range(20):
                kind = kinds[(k + offset) % len(kinds)]
                for _ in range(200):  # the plant is exclusive: wait a turn
                    try:
                        kind(server.url) if kind in (_polite, _rude) else kind(server)
                        break
                    except PlantError as e:
                        if "busy" not in str(e):
                            errors.append(str(e))
                            return
                        time.sleep(0.01)

        workers = [threading.Thread(target=worker, args=(k,)) for k in range(3)]
        for w in workers:
            w.start()
        for w in workers:
            w.join()
        assert errors == []
        with _when_free(server.url) as arm:  # still serving, and correctly
            driven = Machine(plant=arm)
            driven.r = 13
            driven.move_to(10, 10, 10)
            driven.init()
            driven.steps(100)
            assert _state(driven) == _state(_local(100))
        assert time.monotonic() - started < 60
    finally:
        server.stop()
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline and (
        threading.active_count() > threads_before or _open_fds() > fds_before
    ):
        time.sleep(0.05)
    assert threading.active_count() == threads_before
    assert _open_fds() <= fds_before
    assert server.served == 3 * 20 * 2 // 5 + 1  # the polite and rude ones, then `driven`
    assert server.refused > 0


def test_a_silent_controller_is_let_go_after_the_idle_timeout():
    with PlantServer(CartesianManipulator(), idle_timeout=0.3) as server:
        holder = socket.create_connection((server.host, server.port))
        reader = holder.makefile("rb")
        assert reader.readline() == b"ASN-PLANT 2 JOINTS 3\n"
        holder.sendall(b"HELLO 2\n")
        assert reader.readline() == b"ASN-PLANT 2 JOINTS 3\n"
        with pytest.raises(PlantError, match="busy"):
            connect(server.url)
        time.sleep(0.6)
        with connect(server.url) as arm:
            assert arm.sense() == (0, 0, 0)
        assert reader.read() == b""
        holder.close()


def test_the_serial_driver_reconnects_too():
    pytest.importorskip("serial")
    with PlantServer(CartesianManipulator()) as server:
        proxy = FaultyProxy((server.host, server.port), "EVAL", 25, "drop after")
        try:
            port = proxy.url.rsplit(":", 1)[1]
            arm = connect(f"serial:socket://127.0.0.1:{port}", timeout=2)
            m = Machine(plant=arm)
            _start(m)
            faults = _run_retrying(m, 60)
            assert len(faults) == 1 and arm.reconnects == 1
            assert "port lost" in faults[0] or "connection closed" in faults[0], faults
            assert _state(m) == _state(_local(60))
            arm.close()
        finally:
            proxy.close()


def test_a_reconnect_gives_the_plant_that_comes_back_its_stepsize_and_goal():
    first = PlantServer(CartesianManipulator()).start()
    arm = connect(first.url)
    arm.stepsize = 5
    arm.set_goal(1, 2, 3)
    arm.move_to(7, 0, 0)
    arm.sense()
    first.stop()  # the wire drops, and the plant with it
    with PlantServer(CartesianManipulator(), port=first.port) as back:  # STEPSIZE 1, goal 0 0 0
        arm.act((1, 0, -1))
        assert arm.reconnects == 1
        assert arm.sense() == (12, 0, -5)  # moved by 5, from where it was settled
        assert back.plant.stepsize == 5 and tuple(back.plant.goal) == (1, 2, 3)
    arm.close()
