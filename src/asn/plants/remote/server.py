"""A plant served over TCP: one controller at a time, nothing evaluated.

Not in the listing. Any object with the Plant protocol (the simulated arm
of blocks 313-314, the gantry) answers the protocol's requests; a line is
matched against the grammar of :mod:`asn.plants.remote.protocol` and nothing
else, so no text a client sends is ever run. The controller's first line
must be `HELLO 2` (with the server's token, if it has one: `HELLO 2 TOKEN
t`; a server without one refuses a TOKEN), and the first line that is not
the protocol at all ends the connection, so an HTTP request or a web
page's fetch never moves the arm. A server bound to anything but loopback
needs a token. The one controller's slot is taken only by a peer whose
HELLO (and token) was accepted, within `hello_timeout` seconds of its
connecting; a peer that sends a wrong token is dropped and its address
held off for `backoff` seconds, doubling with each wrong token up to
BACKOFF_CAP. A second controller gets `ERR busy`, as a real arm is
exclusive; an overlong line gets `ERR line too long` and the rest of it is
dropped.
"""

from __future__ import annotations

import hmac
import ipaddress
import math
import socket
import threading
import time
from collections.abc import Callable

from asn.core.plant import Plant, PlantError
from asn.plants.remote.links import LineTooLong, LinkClosed, LinkError, LinkTimeout, SocketLink
from asn.plants.remote.protocol import (
    BUSY,
    VERSION,
    NotProtocol,
    ProtocolError,
    Request,
    check_token,
    format_error,
    format_greeting,
    format_reply,
    parse_hello,
    parse_request,
)

IDLE_TIMEOUT = 600.0
"""Seconds a controller may stay silent before the server lets it go."""
MAX_IDLE = 86400.0
"""The longest idle timeout (a day); None means none."""
HELLO_TIMEOUT = 5.0
"""Seconds a peer has, from connecting, to send an acceptable HELLO."""
MAX_PENDING = 16
"""Peers at once that have connected and not yet said HELLO; a new one
beyond them drops the one that has waited longest."""
BACKOFF = 1.0
"""Seconds an address is held off after a wrong token; doubled for each
further wrong one."""
BACKOFF_CAP = 60.0
TOKEN_REQUIRED = "token required: HELLO 2 TOKEN t"
NO_TOKEN = "this plant takes no token: HELLO 2"


def answer(plant: Plant, request: Request) -> str:
    """The reply line to one parsed request (PlantError/ValueError pass up)."""
    word, values = request
    if word == "SENSE":
        return format_reply("POS", plant.sense())
    if word == "ACT":
        plant.act(values)
        return format_reply("POS", plant.sense())
    if word == "EVAL":
        return format_reply("DIST", (plant.eval(),))
    if word == "MOVE-TO":
        plant.move_to(*values)
        return format_reply("POS", plant.sense())
    if word == "GOAL":
        if values:
            plant.set_goal(*values)
        return format_reply("GOAL", plant.goal)
    if word == "STEPSIZE":
        if values:
            plant.stepsize = values[0]
        return format_reply("STEPSIZE", (plant.stepsize,))
    if word == "HELLO":
        return format_greeting(len(plant.sense()))
    return format_reply("BYE")


def reply(plant: Plant, request: Request) -> str:
    """The answer to a parsed request, or `ERR plant: ...` if the plant refused."""
    try:
        return answer(plant, request)
    except (PlantError, ValueError) as e:
        return format_error(f"plant: {e}")


def is_loopback(host: str) -> bool:
    """True if `host` is this computer only (127.0.0.0/8, ::1, localhost).

    >>> [is_loopback(h) for h in ("127.0.0.1", "::1", "localhost", "0.0.0.0", "")]
    [True, True, True, False, False]
    """
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def _peer(sock: socket.socket) -> str:
    try:
        host, port = sock.getpeername()[:2]
    except OSError:
        return "a controller"
    return f"[{host}]:{port}" if ":" in host else f"{host}:{port}"


def _host(sock: socket.socket) -> str:
    try:
        return str(sock.getpeername()[0])
    except OSError:
        return ""


def check_seconds(name: str, value: float | None, most: float) -> float | None:
    """None, or `value` if it is a number above 0 and at most `most`; else a PlantError."""
    if value is None:
        return None
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise PlantError(f"{name} must be a number of seconds, not {value!r}") from None
    if not (math.isfinite(number) and 0 < number <= most):
        raise PlantError(f"{name} must be above 0 and at most {most:g} s, not {value!r}")
    return number


class PlantServer:
    """Serve `plant` on host:port (port 0: any free port; see `.port`).

    >>> from asn.core.plant import CartesianManipulator
    >>> with PlantServer(CartesianManipulator()) as server:
    ...     server.url.startswith("tcp://127.0.0.1:")
    True
    """

    def __init__(
        self,
        plant: Plant,
        host: str = "127.0.0.1",
        port: int = 0,
        *,
        idle_timeout: float | None = IDLE_TIMEOUT,
        token: str | None = None,
        log: Callable[[str], None] | None = None,
        hello_timeout: float = HELLO_TIMEOUT,
        backoff: float = BACKOFF,
    ):
        self.idle_timeout = check_seconds("the idle timeout", idle_timeout, MAX_IDLE)
        self.hello_timeout = (
            check_seconds("the HELLO timeout", hello_timeout, MAX_IDLE) or HELLO_TIMEOUT
        )
        self.backoff = check_seconds("the back-off", backoff, BACKOFF_CAP) or BACKOFF
        if token is None and not is_loopback(host):
            raise PlantError(
                f"serving on {host or 'every address'} needs a token: "
                "whoever reaches the port could drive the plant"
            )
        try:
            self.token = None if token is None else check_token(token)
        except ProtocolError as e:
            raise PlantError(f"bad token: {e}") from None
        self.log = log
        self.plant = plant
        self.joints = len(plant.sense())
        self._listener = socket.create_server((host, port), reuse_port=False)
        self.host, self.port = self._listener.getsockname()[:2]
        self._lock = threading.Lock()
        self._active: socket.socket | None = None
        self._pending: dict[socket.socket, float] = {}  # peers before HELLO: since when
        self._held_off: dict[str, tuple[int, float]] = {}  # host: (wrong tokens, until)
        self._threads: set[threading.Thread] = set()
        self._stopping = threading.Event()
        self._acceptor: threading.Thread | None = None
        self.served = 0
        self.refused = 0

    @property
    def url(self) -> str:
        return f"tcp://{self.host}:{self.port}"

    # -- life cycle ---------------------------------------------------------
    def start(self) -> PlantServer:
        """Accept controllers on a background thread."""
        self._acceptor = threading.Thread(
            target=self.serve_forever, name="asn-plant-accept", daemon=True
        )
        self._acceptor.start()
        return self

    def serve_forever(self) -> None:
        """Accept controllers until :meth:`stop`."""
        while not self._stopping.is_set():
            try:
                sock, _ = self._listener.accept()
            except OSError:
                break
            self._admit(sock)

    def stop(self) -> None:
        """Close the listener and the controller's connection; join the threads."""
        self._stopping.set()
        _shutdown(self._listener)
        with self._lock:
            talking = [self._active, *self._pending]
            threads = [self._acceptor, *self._threads]
        for sock in talking:
            if sock is not None:
                _shutdown(sock)
        for thread in threads:
            if thread is not None and thread is not threading.current_thread():
                thread.join(timeout=5)

    def __enter__(self) -> PlantServer:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()

    # -- one controller at a time ---------------------------------------------
    def _admit(self, sock: socket.socket) -> None:
        """A peer connected: refused at once if busy or held off, else heard out."""
        wait = self._held_off_for(_host(sock))
        with self._lock:
            busy = self._active is not None
            if not busy and not wait:
                self._pending[sock] = time.monotonic()
                oldest = self._oldest_pending()
        if busy or wait:
            self.refused += 1
            why = "busy" if busy else f"held off {math.ceil(wait)} s after a wrong token"
            self._say(f"controller {_peer(sock)} refused ({why})")
            text = BUSY if busy else f"wrong token: try again in {math.ceil(wait)} s"
            _refuse(sock, text)
            return
        if oldest is not None:
            _shutdown(oldest)  # its HELLO ends in LinkClosed: "left"
        thread = threading.Thread(
            target=self._converse, args=(sock,), name="asn-plant-controller", daemon=True
        )
        with self._lock:
            self._threads.add(thread)
        thread.start()

    def _oldest_pending(self) -> socket.socket | None:
        """With the lock held: the peer waiting longest for its HELLO, if too many wait."""
        if len(self._pending) <= MAX_PENDING:
            return None
        oldest = min(self._pending, key=self._pending.__getitem__)
        del self._pending[oldest]
        return oldest

    def _converse(self, sock: socket.socket) -> None:
        link = SocketLink(sock)
        peer = _peer(sock)
        self._say(f"controller {peer} connected")
        why = "left"
        try:
            link.send(format_greeting(self.joints).encode("ascii"))
            why = self._handshake(link) or self._take_slot(link)
            while why == "" and not self._stopping.is_set():
                why = self._exchange(link)
        except LinkError:
            why = "left"
        finally:
            self._release(sock)
            link.close()
            with self._lock:
                self._threads.discard(threading.current_thread())
            self._say(f"controller {peer} {why or 'left (the server stopped)'}")

    def _take_slot(self, link: SocketLink) -> str:
        """The plant for this controller, its HELLO accepted: "" , or why not."""
        with self._lock:
            busy = self._active is not None
            if not busy:
                self._active = link.sock
        if busy:
            self.refused += 1
            link.send(format_error(BUSY).encode("ascii"))
            return "refused (busy)"
        self.served += 1
        link.send(format_greeting(self.joints).encode("ascii"))
        return ""

    def _held_off_for(self, host: str) -> float:
        """Seconds `host` is still held off after its wrong tokens (0: not)."""
        with self._lock:
            _, until = self._held_off.get(host, (0, 0.0))
        return max(0.0, until - time.monotonic())

    def _wrong_token(self, host: str) -> float:
        """Count a wrong token from `host`; the seconds it is now held off."""
        now = time.monotonic()
        with self._lock:
            for old in [h for h, (_, until) in self._held_off.items() if until + BACKOFF_CAP < now]:
                del self._held_off[old]  # long forgiven
            count = self._held_off.get(host, (0, 0.0))[0] + 1
            wait = min(self.backoff * 2 ** min(count - 1, 32), BACKOFF_CAP)
            self._held_off[host] = (count, now + wait)
        return wait

    def _say(self, text: str) -> None:
        if self.log is not None:
            self.log(text)

    def _handshake(self, link: SocketLink) -> str:
        """Read `HELLO 2 [TOKEN t]` within the HELLO timeout: "" if it is
        good, else why the talk ended."""
        try:
            hello = parse_hello(link.readline(self.hello_timeout))
        except LineTooLong:
            _skip(link)
            link.send(format_error(f"expected HELLO {VERSION} first").encode("ascii"))
            return "dropped (not the protocol)"
        except LinkTimeout:
            return f"let go (no HELLO within {self.hello_timeout:g} s)"
        except LinkClosed:
            return "left"
        except ProtocolError as e:
            link.send(format_error(str(e)).encode("ascii"))
            return "dropped (not the protocol)"
        finally:
            with self._lock:
                self._pending.pop(link.sock, None)
        return self._check_token(link, hello.token)

    def _check_token(self, link: SocketLink, given: str | None) -> str:
        """ "" if `given` is the token asked for (or none was, and none given)."""
        if self.token is None:
            if given is None:
                return ""
            link.send(format_error(NO_TOKEN).encode("ascii"))
            return "dropped (a token, and this plant takes none)"
        if given is None:
            link.send(format_error(TOKEN_REQUIRED).encode("ascii"))
            return "dropped (no token)"
        if not hmac.compare_digest(given.encode("ascii"), self.token.encode("ascii")):
            wait = self._wrong_token(_host(link.sock))
            link.send(format_error("token refused").encode("ascii"))
            return f"dropped (token refused; its address held off {wait:g} s)"
        with self._lock:
            self._held_off.pop(_host(link.sock), None)
        return ""

    def _release(self, sock: socket.socket) -> None:
        """The plant is free for the next controller."""
        with self._lock:
            if self._active is sock:
                self._active = None

    def _exchange(self, link: SocketLink) -> str:
        """Read one request and send its reply; "" while the talk goes on,
        else why it ended."""
        timeout = self.idle_timeout if self.idle_timeout is not None else 1e9
        try:
            line = link.readline(timeout)
        except LineTooLong:
            link.skip_line(timeout)
            link.send(format_error("line too long").encode("ascii"))
            return ""
        except LinkTimeout:
            return "let go (idle)"
        except LinkClosed:
            return "left"
        try:
            request = parse_request(line, self.joints)
        except NotProtocol as e:
            link.send(format_error(str(e)).encode("ascii"))
            return "dropped (not the protocol)"
        except ProtocolError as e:
            link.send(format_error(str(e)).encode("ascii"))
            return ""
        answered = reply(self.plant, request)
        if answered == "BYE\n":
            self._release(link.sock)  # free before the goodbye: the next may come at once
        link.send(answered.encode("ascii"))
        return "left" if answered == "BYE\n" else ""


def _skip(link: SocketLink) -> None:
    """Drop the rest of an overlong line, so the close that follows is clean."""
    try:
        link.skip_line(1.0)
    except LinkError:
        pass


def _refuse(sock: socket.socket, text: str = BUSY) -> None:
    try:
        sock.settimeout(1.0)
        sock.sendall(format_error(text).encode("ascii"))
    except OSError:
        pass
    finally:
        _shutdown(sock)


def _shutdown(sock: socket.socket) -> None:
    try:
        sock.shutdown(socket.SHUT_RDWR)
    except OSError:
        pass
    sock.close()


def serve(
    plant: Plant,
    host: str = "127.0.0.1",
    port: int = 0,
    *,
    ready: Callable[[PlantServer], None] | None = None,
    idle_timeout: float | None = IDLE_TIMEOUT,
    token: str | None = None,
    log: Callable[[str], None] | None = None,
    hello_timeout: float = HELLO_TIMEOUT,
) -> None:
    """Serve `plant` until interrupted (Ctrl-C); `ready(server)` once listening."""
    server = PlantServer(
        plant,
        host,
        port,
        idle_timeout=idle_timeout,
        token=token,
        log=log,
        hello_timeout=hello_timeout,
    )
    if ready is not None:
        ready(server)
    try:
        server.serve_forever()
    finally:
        server.stop()
