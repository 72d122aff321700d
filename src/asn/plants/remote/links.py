"""Byte links a driver talks over: a TCP socket, or a pyserial port.

Not in the listing. A link sends text and reads one line at a time under a
deadline; it knows nothing of what the lines mean. pyserial is an
optional extra (`asn[serial]`), imported only when a serial link opens.
"""

from __future__ import annotations

import select
import socket
import time

from asn.plants.remote.protocol import MAX_LINE


class LinkError(Exception):
    """The link failed: closed, timed out, or could not open."""


class LinkTimeout(LinkError):
    pass


class LinkClosed(LinkError):
    pass


class LineTooLong(LinkError):
    pass


class Link:
    """A line reader over a byte stream; subclasses give `_recv` and `send`."""

    max_line = MAX_LINE
    greets = True
    """Whether the plant greets as the link opens (a TCP server does; a
    serial plant greets when it boots, which may be before the port opened)."""

    def __init__(self) -> None:
        self._buffer = b""

    def _recv(self, timeout: float) -> bytes | None:
        """Some bytes; b"" when the peer closed; None when `timeout` passed."""
        raise NotImplementedError

    def send(self, data: bytes) -> None:
        raise NotImplementedError

    def close(self) -> None:
        raise NotImplementedError

    def stale(self) -> bool:
        """True if the peer closed or sent something unasked while idle."""
        raise NotImplementedError

    def pending(self) -> bytes:
        """Bytes received and not yet read as a line (kept for the caller)."""
        return self._buffer

    def readline(self, timeout: float) -> bytes:
        """One line, its newline included, within `timeout` seconds."""
        deadline = time.monotonic() + timeout
        while b"\n" not in self._buffer[: self.max_line]:
            if len(self._buffer) >= self.max_line:
                raise LineTooLong(f"a line longer than {self.max_line} bytes")
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise LinkTimeout(f"no reply within {timeout:g} s")
            data = self._recv(remaining)
            if data is None:
                continue
            if data == b"":
                partial = " mid-line" if self._buffer else ""
                raise LinkClosed(f"connection closed{partial}")
            self._buffer += data
        line, _, self._buffer = self._buffer.partition(b"\n")
        return line + b"\n"

    def skip_line(self, timeout: float) -> None:
        """Drop bytes through the next newline (the rest of an overlong line)."""
        deadline = time.monotonic() + timeout
        while b"\n" not in self._buffer:
            self._buffer = b""
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise LinkTimeout(f"no newline within {timeout:g} s")
            data = self._recv(remaining)
            if data == b"":
                raise LinkClosed("connection closed mid-line")
            self._buffer = data or b""
        self._buffer = self._buffer.partition(b"\n")[2]


class SocketLink(Link):
    """A connected TCP socket."""

    def __init__(self, sock: socket.socket):
        super().__init__()
        self.sock = sock

    @classmethod
    def open(cls, host: str, port: int, timeout: float) -> SocketLink:
        try:
            sock = socket.create_connection((host, port), timeout=timeout)
        except OSError as e:
            raise LinkError(f"cannot connect: {_reason(e)}") from None
        sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        return cls(sock)

    def _recv(self, timeout: float) -> bytes | None:
        try:  # a socket closed under the reader fails at settimeout (EBADF)
            self.sock.settimeout(timeout)
            return self.sock.recv(4096)
        except TimeoutError:
            return None
        except OSError as e:
            raise LinkClosed(f"connection lost: {_reason(e)}") from None

    def send(self, data: bytes) -> None:
        try:
            self.sock.sendall(data)
        except OSError as e:
            raise LinkClosed(f"connection lost: {_reason(e)}") from None

    def stale(self) -> bool:
        """True if the peer closed or sent something unasked while idle."""
        if self._buffer:
            return True
        readable, _, _ = select.select([self.sock], [], [], 0)
        return bool(readable)

    def close(self) -> None:
        try:
            self.sock.close()
        except OSError:
            pass


class SerialLink(Link):
    """A pyserial port opened with serial_for_url (a device, socket://, loop://)."""

    greets = False

    def __init__(self, port):
        super().__init__()
        self.port = port

    @classmethod
    def open(cls, url: str, baud: int, timeout: float) -> SerialLink:
        serial = import_serial()
        try:
            port = serial.serial_for_url(url, baudrate=baud, timeout=min(timeout, 0.05))
        except (serial.SerialException, ValueError, OSError) as e:
            raise LinkError(f"cannot open {url}: {_reason(e)}") from None
        return cls(port)

    def _recv(self, timeout: float) -> bytes | None:
        try:
            waiting = self.port.in_waiting
            data = self.port.read(max(1, min(waiting, 4096)))
        except Exception as e:  # pyserial raises SerialException and OSError
            raise LinkClosed(f"port lost: {_reason(e)}") from None
        return data or None

    def send(self, data: bytes) -> None:
        try:
            self.port.write(data)
            self.port.flush()
        except Exception as e:
            raise LinkClosed(f"port lost: {_reason(e)}") from None

    def stale(self) -> bool:
        if self._buffer:
            return True
        try:
            return self.port.in_waiting > 0
        except Exception:
            return True

    def close(self) -> None:
        sock = getattr(self.port, "_socket", None)
        try:
            if sock is not None:  # socket://: skip pyserial's 0.3 s courtesy sleep
                _close_socket(sock)
                self.port._socket = None
                self.port.is_open = False
            else:
                self.port.close()
        except Exception:
            pass


def _close_socket(sock: socket.socket) -> None:
    try:
        sock.shutdown(socket.SHUT_RDWR)
    except OSError:
        pass
    sock.close()


def import_serial():
    """pyserial, or a one-line error saying how to install it."""
    try:
        import serial
    except ImportError:
        raise LinkError("serial ports need pyserial: pip install 'asn[serial]'") from None
    return serial


def _reason(error: BaseException) -> str:
    text = getattr(error, "strerror", None) or str(error) or type(error).__name__
    return " ".join(str(text).split())
