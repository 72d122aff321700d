"""FORTH-79's block word set on a blocks file: BLOCK BUFFER UPDATE
SAVE-BUFFERS FLUSH EMPTY-BUFFERS and the text of LIST.

The listing (Appendix B) is blocks 300-319, each 1,024 characters shown as
16 lines of 64 ("BLK 314" in the report's headers). The package ships them
in data/appendix_b.fb (built by tools/build_blocks.py from
tests/original/asn-blocks.fs); :func:`shipped_path` names it.

Choices where FORTH-79 is silent:

- Block n is the 1,024 bytes at offset n * 1024 of the file, block 0 first,
  as a disk of that time (and fig-FORTH's screen files) held them; any file
  of whole blocks opens, and its blocks are 0 .. size/1024 - 1. So the
  shipped file holds blocks 0-319; 0-279 and 281-299 are blank.
- The buffers live in the 64 KB memory (:mod:`asn.forth.memory`, 0xF800 and
  0xFC00), so `BLOCK` returns an address that `C@` and `@` read. A miss
  takes the least recently used buffer, writing it back first if it was
  UPDATEd.
- The package's own file (data/appendix_b.fb, by whatever name it is
  opened) is read-only: UPDATE of one of its blocks is refused in one line
  and the buffer's changes are dropped, so `300 BLOCK 1024 32 FILL UPDATE
  FLUSH` leaves Appendix B as shipped; edits go to a copy (`--blocks`).
- Writing back rewrites the file through asn.files' atomic writer: a
  crash leaves the old file or the new one, never half a block. A write
  that fails leaves the buffers as they were (still UPDATEd).
- FLUSH is SAVE-BUFFERS then EMPTY-BUFFERS (FORTH-83's FLUSH; in FORTH-79 it
  is in the reference word set).
- LIST's text is `SCR # n`, then the 16 lines numbered 0-15 in three
  columns and a blank, each without its trailing blanks; bytes that are not
  printable ASCII show as `.`.

>>> import tempfile, pathlib
>>> path = pathlib.Path(tempfile.mkdtemp()) / "demo.fb"
>>> BlocksFile.create(path, 2)
>>> from asn.forth.memory import Memory
>>> m = Memory(); b = BlockBuffers(m, BlocksFile(path))
>>> m.put_text(b.block(1), ": SQ DUP * ;"); b.update(); b.save_buffers()
>>> print(BlockBuffers(Memory(), BlocksFile(path)).list_text(1)[:24])
SCR # 1
  0 : SQ DUP * ;
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from asn.cells import ucell
from asn.files import atomic_write_bytes
from asn.forth.memory import BUFFERS, LAYOUT, Memory

BLOCK_BYTES = 1024
LINES = 16
LINE_CHARS = 64
BLANK = b" " * BLOCK_BYTES


# == errors ===================================================================
class BlockError(Exception):
    """A one-line error from the block words; no block was lost."""


class MissingBlocksFile(BlockError):
    """The blocks file is not there (or is not a file)."""


class CorruptBlocksFile(BlockError):
    """The file is not a whole number of 1,024-byte blocks, or none."""


class BlockOutOfRange(BlockError):
    """A block number the file does not hold."""


class BlockWriteError(BlockError):
    """Writing UPDATEd blocks back failed; they stay UPDATEd in their buffers."""


class NoBlock(BlockError):
    """UPDATE before any BLOCK or BUFFER."""


class ReadOnlyBlocks(BlockError):
    """UPDATE of a block of the package's own file, which is never written."""


def shipped_path() -> Path:
    """The package's blocks file: Appendix B as blocks 300-319 (and block 280)."""
    return Path(__file__).parent.parent / "data" / "appendix_b.fb"


# == the file ======================================================================
class BlocksFile:
    """A file of 1,024-byte blocks, block n at offset n * 1024."""

    def __init__(self, path: str | os.PathLike):
        self.path = Path(path)
        size = _size(self.path)
        if size == 0 or size % BLOCK_BYTES:
            raise CorruptBlocksFile(
                f"BLOCKS FILE {self.path}: {size} BYTES, NOT A WHOLE NUMBER OF "
                f"{BLOCK_BYTES}-BYTE BLOCKS"
            )
        self.count = size // BLOCK_BYTES
        self.read_only = _is_shipped(self.path)  # the package's Appendix B is never written

    @classmethod
    def create(cls, path: str | os.PathLike, count: int) -> None:
        """Write a new file of `count` blank blocks (atomically)."""
        if count < 1:
            raise ValueError("a blocks file holds at least one block")
        atomic_write_bytes(path, BLANK * count)

    def check(self, n: int) -> int:
        """The block number n (a cell, read unsigned) if the file holds it."""
        block = ucell(n)
        if block >= self.count:
            raise BlockOutOfRange(f"BLOCK {block} OUT OF RANGE 0..{self.count - 1}")
        return block

    def read(self, n: int) -> bytes:
        """The 1,024 bytes of block n, read from the file now."""
        block = self.check(n)
        try:
            with open(self.path, "rb") as f:
                f.seek(block * BLOCK_BYTES)
                data = f.read(BLOCK_BYTES)
        except FileNotFoundError:
            raise MissingBlocksFile(f"BLOCKS FILE {self.path} NOT FOUND") from None
        except OSError as e:
            raise BlockError(f"BLOCKS FILE {self.path}: {e.strerror or e}") from None
        if len(data) != BLOCK_BYTES:
            raise CorruptBlocksFile(f"BLOCKS FILE {self.path}: BLOCK {block} IS CUT SHORT")
        return data

    def write(self, blocks: dict[int, bytes]) -> None:
        """Put these blocks in the file, all at once or not at all."""
        try:
            image = bytearray(self.path.read_bytes())
        except FileNotFoundError:
            raise MissingBlocksFile(f"BLOCKS FILE {self.path} NOT FOUND") from None
        except OSError as e:
            raise BlockWriteError(f"BLOCKS FILE {self.path}: {e.strerror or e}") from None
        if len(image) != self.count * BLOCK_BYTES:
            raise CorruptBlocksFile(f"BLOCKS FILE {self.path} CHANGED SIZE TO {len(image)} BYTES")
        for block, data in blocks.items():
            start = self.check(block) * BLOCK_BYTES
            image[start : start + BLOCK_BYTES] = data
        try:
            atomic_write_bytes(self.path, bytes(image))
        except OSError as e:
            raise BlockWriteError(
                f"BLOCKS FILE {self.path} NOT WRITTEN: {e.strerror or e}"
            ) from None


def _is_shipped(path: Path) -> bool:
    """Whether path is the package's blocks file (by any name: a link, a relative path)."""
    try:
        return os.path.samefile(path, shipped_path())
    except OSError:
        return False


def _size(path: Path) -> int:
    try:
        if not path.is_file():
            raise MissingBlocksFile(f"BLOCKS FILE {path} NOT FOUND")
        return path.stat().st_size
    except OSError as e:
        raise MissingBlocksFile(f"BLOCKS FILE {path}: {e.strerror or e}") from None


# == the buffers ===================================================================
@dataclass
class Buffer:
    """A block buffer: where it is in memory, which block it holds."""

    address: int
    block: int | None = None
    updated: bool = False
    used: int = 0  # when it was last referenced (for LRU)


class BlockBuffers:
    """The block buffers in memory over one blocks file (at least two buffers)."""

    def __init__(self, memory: Memory, file: BlocksFile, addresses: tuple[int, ...] = BUFFERS):
        if len(addresses) < 2:
            raise ValueError("FORTH-79 asks for at least two block buffers")
        self.memory = memory
        self.file = file
        self.buffers = [Buffer(a) for a in addresses]
        self.current: Buffer | None = None  # the latest BLOCK or BUFFER
        self._clock = 0

    # -- BLOCK BUFFER UPDATE --------------------------------------------------
    def block(self, n: int) -> int:
        """BLOCK ( n -- addr ) block n in a buffer, read from the file if need be."""
        block = self.file.check(n)
        buffer = self._holding(block)
        if buffer is None:
            data = self.file.read(block)
            buffer = self._assign(block)
            self._put(buffer, data)
        return self._touch(buffer)

    def buffer(self, n: int) -> int:
        """BUFFER ( n -- addr ) a buffer assigned to block n, not read from the file."""
        block = self.file.check(n)
        buffer = self._holding(block) or self._assign(block)
        return self._touch(buffer)

    def update(self) -> None:
        """UPDATE ( -- ) mark the latest block referenced as modified."""
        if self.current is None or self.current.block is None:
            raise NoBlock("UPDATE BEFORE ANY BLOCK")
        if self.file.read_only:
            self.current.block = None  # its changes are dropped: the next BLOCK reads the file
            raise ReadOnlyBlocks(
                "UPDATE REFUSED: THE SHIPPED BLOCKS (APPENDIX B) ARE READ-ONLY; "
                "EDIT A COPY (asn --blocks COPY)"
            )
        self.current.updated = True

    # -- SAVE-BUFFERS FLUSH EMPTY-BUFFERS ---------------------------------------
    def save_buffers(self) -> None:
        """SAVE-BUFFERS ( -- ) write every UPDATEd block back, in one atomic write."""
        dirty = [b for b in self.buffers if b.updated]
        if not dirty:
            return
        self.file.write({_held(b): self._data(b) for b in dirty})
        for b in dirty:
            b.updated = False

    def flush(self) -> None:
        """FLUSH ( -- ) SAVE-BUFFERS, then EMPTY-BUFFERS."""
        self.save_buffers()
        self.empty_buffers()

    def empty_buffers(self) -> None:
        """EMPTY-BUFFERS ( -- ) forget every buffer's block; UPDATEd blocks are not written."""
        for b in self.buffers:
            b.block, b.updated = None, False

    def updated_blocks(self) -> list[int]:
        """The blocks UPDATEd and not yet written back (to warn before leaving)."""
        return sorted(_held(b) for b in self.buffers if b.updated)

    # -- text ------------------------------------------------------------------
    def lines(self, n: int) -> list[str]:
        """Block n's 16 lines of 64 characters (non-printing bytes as `.`)."""
        address = self.block(n)
        text = "".join(_printable(c) for c in self.memory.bytes[address : address + BLOCK_BYTES])
        return [text[i : i + LINE_CHARS] for i in range(0, BLOCK_BYTES, LINE_CHARS)]

    def list_text(self, n: int) -> str:
        """LIST ( n -- ) the text LIST prints; SCR is set to n."""
        lines = self.lines(n)
        self.memory.store(LAYOUT["SCR"], ucell(n))
        body = [f"{i:3d} {line}".rstrip() for i, line in enumerate(lines)]
        return f"SCR # {ucell(n)}\n" + "\n".join(body) + "\n"

    # -- the buffers' bookkeeping -----------------------------------------------
    def _holding(self, block: int) -> Buffer | None:
        return next((b for b in self.buffers if b.block == block), None)

    def _assign(self, block: int) -> Buffer:
        """The least recently used buffer, written back if UPDATEd, given to block."""
        buffer = min(self.buffers, key=lambda b: b.used)
        if buffer.updated:
            self.file.write({_held(buffer): self._data(buffer)})
        buffer.block, buffer.updated = block, False
        return buffer

    def _touch(self, buffer: Buffer) -> int:
        self._clock += 1
        buffer.used = self._clock
        self.current = buffer
        return buffer.address

    def _data(self, buffer: Buffer) -> bytes:
        return bytes(self.memory.bytes[buffer.address : buffer.address + BLOCK_BYTES])

    def _put(self, buffer: Buffer, data: bytes) -> None:
        self.memory.bytes[buffer.address : buffer.address + BLOCK_BYTES] = data


def _printable(byte: int) -> str:
    return chr(byte) if 32 <= byte < 127 else "."


# == building a blocks file from text ==============================================
def block_image(lines: list[str]) -> bytes:
    """One block from at most 16 lines of at most 64 printable characters, blank-padded."""
    if len(lines) > LINES:
        raise ValueError(f"{len(lines)} lines: a block holds {LINES}")
    for line in lines:
        if len(line) > LINE_CHARS or not all(" " <= c <= "~" for c in line):
            raise ValueError(f"not a block line of {LINE_CHARS} printable characters: {line!r}")
    text = "".join(line.ljust(LINE_CHARS) for line in lines)
    return text.ljust(BLOCK_BYTES).encode("ascii")


def file_image(blocks: dict[int, list[str]], count: int) -> bytes:
    """A whole blocks file of `count` blocks; the blocks not given are blank."""
    image = bytearray(BLANK * count)
    for n, lines in blocks.items():
        if not 0 <= n < count:
            raise ValueError(f"block {n} outside 0..{count - 1}")
        image[n * BLOCK_BYTES : (n + 1) * BLOCK_BYTES] = block_image(lines)
    return bytes(image)


def _held(buffer: Buffer) -> int:
    """The block an UPDATEd buffer holds (an UPDATEd buffer always holds one)."""
    assert buffer.block is not None, "an UPDATEd buffer holds a block"
    return buffer.block
