"""The shared token a plant server may ask for: from a file or the environment.

Not in the listing. A token is 1 to 64 printable ASCII characters with no
space (:func:`asn.plants.remote.protocol.check_token`); a file holds it on
its first line (whitespace around it is dropped, so `echo s3cret > f`
works; a blank first line is refused), and must be a regular file (a FIFO
or a device is refused rather than waited on or read without end);
ASN_PLANT_TOKEN holds it in the environment. The server compares
it in constant time; the driver sends it in its HELLO.
"""

from __future__ import annotations

import os
import stat

from asn.core.plant import PlantError
from asn.plants.remote.protocol import ProtocolError, check_token

TOKEN_ENV = "ASN_PLANT_TOKEN"
MAX_TOKEN_FILE = 4096
"""Bytes of a token file read: a token file is one short line."""


def read_token(path: str) -> str:
    """The token in the file at `path`; PlantError in one line if there is none."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
    except OSError as e:
        raise PlantError(f"cannot read the token file {path}: {e.strerror or e}") from None
    with os.fdopen(fd, "rb") as f:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            raise PlantError(f"the token file {path} is not a regular file")
        try:
            data = f.read(MAX_TOKEN_FILE)
        except OSError as e:
            raise PlantError(f"cannot read the token file {path}: {e.strerror or e}") from None
    first = data.decode("ascii", "replace").split("\n", 1)[0].strip()
    if not first and data.strip():
        raise PlantError(f"the token file {path}: its first line is blank")
    return _checked(first, f"the token file {path}")


def env_token() -> str | None:
    """The token in ASN_PLANT_TOKEN, or None if it is unset or empty."""
    text = os.environ.get(TOKEN_ENV, "").strip()
    return _checked(text, TOKEN_ENV) if text else None


def find_token(token: str | None = None, token_file: str | None = None) -> str | None:
    """The token given, else the file's, else the environment's, else None."""
    if token is not None:
        return _checked(str(token), "the token")
    if token_file is not None:
        return read_token(token_file)
    return env_token()


def _checked(token: str, where: str) -> str:
    try:
        return check_token(token)
    except ProtocolError as e:
        raise PlantError(f"{where}: {e}") from None
