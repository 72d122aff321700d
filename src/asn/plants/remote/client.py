"""The driver: a Plant whose four words travel over a link as protocol lines.

Not in the listing; it stands where blocks 313-314's SENSE, ACT, EVAL,
MOVE-TO, !GOAL and STEPSIZE stood, with the arm at the far end of a wire.

Every fault (no reply within the timeout, a closed connection, a reply
that breaks the grammar, a refusal) raises :class:`asn.core.plant.PlantError`
with one line naming the plant's URL, and the link is dropped: a late
reply can never be read as the answer to a later request. The next call
reconnects and puts the plant back where the machine last knew it: the
goal, STEPSIZE, and the position of the last completed SENSE or EVAL
(an ACT whose EVAL never came back is undone by a MOVE-TO), so a run
retried from its last completed step continues as an uninterrupted one.

Its first line on every link is `HELLO 2`, with the plant's token where
one is given (`TOKEN t`).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence

from asn.cells import cell
from asn.core.plant import PlantError
from asn.plants.remote.links import Link, LinkError, LinkTimeout
from asn.plants.remote.protocol import (
    BUSY,
    PlantRefused,
    ProtocolError,
    format_hello,
    format_request,
    parse_greeting,
    parse_reply,
)
from asn.plants.remote.tokens import TOKEN_ENV

TIMEOUT = 5.0
"""Seconds the driver waits for a reply before it gives up (option `timeout`)."""


BUSY_RETRY = 0.05
"""Seconds between tries when a reconnect finds the plant still busy."""
GREETING_QUIET = 0.1
"""Seconds of quiet after a serial plant's greeting before the first request."""


class _Busy(Exception):
    pass


class RemotePlant:
    """A Plant at the end of a link; `open_link()` makes a fresh link."""

    def __init__(
        self,
        open_link: Callable[[], Link],
        url: str,
        *,
        timeout: float = TIMEOUT,
        token: str | None = None,
    ):
        self.url = url
        self.timeout = float(timeout)
        self._hello = format_hello(token).encode("ascii")
        self._open_link = open_link
        self._link: Link | None = None
        self._joints = 0  # the greeting's count once connected
        self.reconnects = 0
        self._link_was_ours = False
        self._connect()
        self._link_was_ours = True
        try:
            self._position = self._settled = self._ask("SENSE")
            self._goal = self._ask("GOAL")
            self._stepsize = self._ask("STEPSIZE")[0]
        except PlantError:
            self._drop()
            raise

    # -- the Plant protocol -------------------------------------------------
    @property
    def goal(self) -> tuple[int, ...]:
        return self._goal

    @property
    def stepsize(self) -> int:
        return self._stepsize

    @stepsize.setter
    def stepsize(self, value: int) -> None:
        self._stepsize = self._ask("STEPSIZE", (cell(int(value)),))[0]

    def sense(self) -> tuple[int, ...]:
        """SENSE: the joints as the plant reports them."""
        self._position = self._settled = self._ask("SENSE")
        return self._position

    def act(self, moves: Sequence[int]) -> None:
        """ACT dx dy dz: move; the plant answers with the position reached."""
        self._position = self._ask("ACT", self._joint_values(moves))

    def eval(self) -> int:
        """EVAL: the distance encoder; the position acted to is now settled."""
        distance = self._ask("EVAL")[0]
        self._settled = self._position
        return distance

    def move_to(self, *position: int) -> None:
        """MOVE-TO jx jy jz."""
        self._position = self._ask("MOVE-TO", self._joint_values(position))

    def set_goal(self, *goal: int) -> None:
        """!GOAL gx gy gz (the protocol's GOAL)."""
        self._goal = self._ask("GOAL", self._joint_values(goal))

    @property
    def joints(self) -> int:
        return self._joints

    def close(self) -> None:
        """Say BYE and drop the link (the plant is then free for another)."""
        if self._link is None:
            return
        try:
            self._exchange("BYE", ())
        except PlantError:
            pass
        self._drop()

    def __enter__(self) -> RemotePlant:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- the wire -------------------------------------------------------------
    def _joint_values(self, values: Sequence[int]) -> tuple[int, ...]:
        if len(values) != self._joints:
            raise PlantError(f"{self.url}: {len(values)} values for {self._joints} joints")
        return tuple(cell(int(v)) for v in values)

    def _connect(self) -> None:
        """A link and the plant's greeting; `ERR busy` is retried for a while,
        as a server may not yet have seen our previous connection drop."""
        deadline = time.monotonic() + self.timeout
        while True:
            try:
                return self._connect_once()
            except _Busy as e:
                if time.monotonic() >= deadline:
                    raise PlantError(f"{self.url}: plant refused the connection: {e}") from None
                time.sleep(BUSY_RETRY)

    def _connect_once(self) -> None:
        try:
            link = self._open_link()
        except LinkError as e:
            raise PlantError(f"{self.url}: {e}") from None
        try:
            joints = self._greeting(link)
        except PlantRefused as e:
            link.close()
            if str(e) == BUSY and self._link_was_ours:
                raise _Busy(str(e)) from None
            if str(e).startswith("token required"):
                raise PlantError(
                    f"{self.url}: plant refused the connection: it requires a token: "
                    f"add ?token_file=FILE to the URL, or set {TOKEN_ENV}"
                ) from None
            raise PlantError(f"{self.url}: plant refused the connection: {e}") from None
        except (LinkError, ProtocolError) as e:
            link.close()
            raise PlantError(f"{self.url}: bad greeting: {e}") from None
        if self._joints and joints != self._joints:
            link.close()
            raise PlantError(f"{self.url}: plant now has {joints} joints, not {self._joints}")
        self._joints = joints
        self._link = link

    def _greeting(self, link: Link) -> int:
        """The plant's joint count from the greeting that answers HELLO
        (a TCP plant greets first; a serial one may have greeted at boot)."""
        if link.greets:
            parse_greeting(link.readline(self.timeout))  # or ERR busy
        link.send(self._hello)
        joints = parse_greeting(link.readline(self.timeout))
        if link.greets:
            return joints
        try:  # a boot greeting and HELLO's may both come
            while True:
                parse_greeting(link.readline(GREETING_QUIET))
        except LinkTimeout:
            return joints

    def _reconnect(self) -> None:
        """A fresh link, the plant put back to the last settled state."""
        self._drop()
        self._connect()
        self.reconnects += 1
        self._exchange("STEPSIZE", (self._stepsize,))
        self._exchange("GOAL", self._goal)
        self._position = self._exchange("MOVE-TO", self._settled)

    def _ask(self, word: str, values: Sequence[int] = ()) -> tuple[int, ...]:
        """One request and its reply's values, reconnecting first if needed."""
        if self._link is None or self._link.stale():
            self._reconnect()
        return self._exchange(word, values)

    def _exchange(self, word: str, values: Sequence[int]) -> tuple[int, ...]:
        link = self._link
        if link is None:
            raise PlantError(f"{self.url}: not connected")
        try:
            link.send(format_request(word, values).encode("ascii"))
            line = link.readline(self.timeout)
            return parse_reply(line, word, self._joints)
        except PlantRefused as e:
            raise PlantError(f"{self.url}: plant refused {word}: {e}") from None
        except ProtocolError as e:
            self._drop()
            raise PlantError(f"{self.url}: garbled reply to {word} ({e})") from None
        except LinkError as e:
            self._drop()
            raise PlantError(f"{self.url}: {e} (during {word})") from None

    def _drop(self) -> None:
        if self._link is not None:
            self._link.close()
            self._link = None
