"""The block word set on blocks files the tests write, and the shipped Appendix B."""

import importlib.util
import re
from pathlib import Path

import pytest

from asn.forth import blocks as blk
from asn.forth import memory as mem
from asn.forth.blocks import (
    BlockBuffers,
    BlockError,
    BlockOutOfRange,
    BlocksFile,
    BlockWriteError,
    CorruptBlocksFile,
    MissingBlocksFile,
    NoBlock,
)
from asn.forth.memory import Memory

ROOT = Path(__file__).resolve().parents[2]
FS = ROOT / "tests" / "original" / "asn-blocks.fs"


def write_blocks(path, count):
    """A file whose block n is filled with the letter chr(65 + n % 26)."""
    path.write_bytes(b"".join(bytes([65 + n % 26]) * 1024 for n in range(count)))
    return path


@pytest.fixture
def four(tmp_path):
    return write_blocks(tmp_path / "four.fb", 4)


def system(path, addresses=mem.BUFFERS):
    m = Memory()
    return m, BlockBuffers(m, BlocksFile(path), addresses)


def block_of(path, n):
    return path.read_bytes()[n * 1024 : (n + 1) * 1024]


# -- opening a blocks file ------------------------------------------------------
@pytest.mark.parametrize(
    "content, error, message",
    [
        (None, MissingBlocksFile, "NOT FOUND"),
        (b"", CorruptBlocksFile, "0 BYTES, NOT A WHOLE NUMBER OF 1024-BYTE BLOCKS"),
        (b" " * 1000, CorruptBlocksFile, "1000 BYTES"),
        (b" " * 2049, CorruptBlocksFile, "2049 BYTES"),
    ],
)
def test_a_missing_or_corrupt_file_is_a_one_line_error(tmp_path, content, error, message):
    path = tmp_path / "x.fb"
    if content is not None:
        path.write_bytes(content)
    with pytest.raises(error) as info:
        BlocksFile(path)
    assert message in str(info.value) and "\n" not in str(info.value)
    assert isinstance(info.value, BlockError)


def test_a_directory_is_not_a_blocks_file(tmp_path):
    with pytest.raises(MissingBlocksFile):
        BlocksFile(tmp_path)


def test_create_writes_blank_blocks(tmp_path):
    path = tmp_path / "new.fb"
    BlocksFile.create(path, 3)
    assert path.read_bytes() == b" " * 3072 and BlocksFile(path).count == 3
    with pytest.raises(ValueError):
        BlocksFile.create(tmp_path / "none.fb", 0)


# -- BLOCK ---------------------------------------------------------------------------
@pytest.mark.parametrize("n", [0, 1, 2, 3])
def test_block_n_is_the_kilobyte_at_n_times_1024(four, n):
    m, b = system(four)
    at = b.block(n)
    assert at in mem.BUFFERS
    assert bytes(m.bytes[at : at + 1024]) == bytes([65 + n]) * 1024
    assert m.c_fetch(at + 1023) == 65 + n


@pytest.mark.parametrize("n, shown", [(4, 4), (-1, 65535), (300, 300), (-32768, 32768)])
def test_a_block_out_of_range_is_an_error(four, n, shown):
    m, b = system(four)
    for word in (b.block, b.buffer, b.list_text):
        with pytest.raises(BlockOutOfRange) as info:
            word(n)
        assert str(info.value) == f"BLOCK {shown} OUT OF RANGE 0..3"


def test_block_again_gives_the_same_buffer_without_reading(four):
    m, b = system(four)
    at = b.block(2)
    m.c_store(at, ord("z"))
    assert b.block(2) == at and m.c_fetch(at) == ord("z")


def test_the_least_recently_used_buffer_is_taken(four):
    m, b = system(four)
    a0, a1 = b.block(0), b.block(1)
    assert a0 != a1
    b.block(0)  # block 1 is now the older
    assert b.block(2) == a1
    assert b.block(1) == a0  # block 0 went
    assert m.c_fetch(a0) == ord("B") and m.c_fetch(a1) == ord("C")


def test_three_buffers_hold_three_blocks(four):
    m, b = system(four, (0xF000, 0xF400, 0xF800))
    addresses = {b.block(n) for n in range(3)}
    assert addresses == {0xF000, 0xF400, 0xF800}
    assert b.block(0) == 0xF000


def test_fewer_than_two_buffers_is_refused(four):
    with pytest.raises(ValueError):
        system(four, (0xF800,))


# -- UPDATE and writing back ---------------------------------------------------------
def test_an_updated_block_is_written_back_when_its_buffer_is_needed(four):
    m, b = system(four)
    m.put_text(b.block(0), "CHANGED")
    b.update()
    b.block(1)
    assert block_of(four, 0)[:1] == b"A"  # not yet: block 0 still in a buffer
    b.block(2)  # takes block 0's buffer
    assert block_of(four, 0) == b"CHANGED" + b"A" * 1017
    assert block_of(four, 1) == b"B" * 1024


def test_a_change_without_update_is_not_written(four):
    before = four.read_bytes()
    m, b = system(four)
    m.put_text(b.block(0), "LOST")
    b.block(1), b.block(2), b.block(3)
    b.save_buffers()
    assert four.read_bytes() == before
    assert m.text(b.block(0), 4) == "AAAA"  # read again from the file


def test_update_marks_the_latest_block_referenced(four):
    m, b = system(four)
    a0 = b.block(0)
    a1 = b.block(1)
    m.put_text(a0, "ZERO")
    m.put_text(a1, "ONE")
    b.update()  # block 1, the latest
    b.save_buffers()
    assert block_of(four, 1)[:3] == b"ONE" and block_of(four, 0)[:4] == b"AAAA"
    assert b.updated_blocks() == []


def test_update_before_any_block_is_an_error(four):
    m, b = system(four)
    with pytest.raises(NoBlock, match="UPDATE BEFORE ANY BLOCK"):
        b.update()
    b.block(0)
    b.empty_buffers()
    with pytest.raises(NoBlock):
        b.update()


def test_save_buffers_writes_every_updated_block_and_nothing_else(four):
    m, b = system(four)
    for n in (1, 3):
        m.put_text(b.block(n), f"BLOCK {n}")
        b.update()
    assert b.updated_blocks() == [1, 3]
    b.save_buffers()
    data = four.read_bytes()
    assert data[1024:1031] == b"BLOCK 1" and data[3072:3079] == b"BLOCK 3"
    assert data[:1024] == b"A" * 1024 and data[2048:3072] == b"C" * 1024
    assert len(data) == 4096 and b.updated_blocks() == []


def test_buffer_assigns_without_reading(four):
    m, b = system(four)
    m.fill(mem.BUFFERS[0], 1024, ord("#"))
    at = b.buffer(2)
    assert at == mem.BUFFERS[0] and m.c_fetch(at) == ord("#")
    m.fill(at, 1024, ord("Q"))
    b.update()
    b.save_buffers()
    assert block_of(four, 2) == b"Q" * 1024
    assert b.buffer(2) == at  # already assigned: the same buffer


def test_empty_buffers_forgets_updates(four):
    before = four.read_bytes()
    m, b = system(four)
    m.put_text(b.block(0), "GONE")
    b.update()
    b.empty_buffers()
    b.save_buffers()
    assert four.read_bytes() == before
    assert m.text(b.block(0), 4) == "AAAA"


def test_flush_writes_then_empties(four):
    m, b = system(four)
    at = b.block(0)
    m.put_text(at, "KEPT")
    b.update()
    b.flush()
    assert block_of(four, 0)[:4] == b"KEPT"
    m.put_text(at, "XXXX")  # the buffer no longer holds block 0
    assert m.text(b.block(0), 4) == "KEPT"


def test_a_failed_write_loses_nothing(four, monkeypatch):
    before = four.read_bytes()
    m, b = system(four)
    m.put_text(b.block(0), "NEW")
    b.update()

    def refuse(path, data):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(blk, "atomic_write_bytes", refuse)
    with pytest.raises(BlockWriteError) as info:
        b.save_buffers()
    assert "NOT WRITTEN: Permission denied" in str(info.value)
    assert four.read_bytes() == before and b.updated_blocks() == [0]
    b.block(1)
    with pytest.raises(BlockWriteError):
        b.block(2)  # would evict the updated block 0
    assert b.updated_blocks() == [0]
    assert m.text(b.block(0), 3) == "NEW"  # still in its buffer
    monkeypatch.undo()
    b.save_buffers()
    assert block_of(four, 0)[:3] == b"NEW"


def test_the_file_vanishing_under_the_system_is_a_one_line_error(four):
    m, b = system(four)
    b.block(0)
    m.put_text(b.block(1), "X")
    b.update()
    four.unlink()
    with pytest.raises(MissingBlocksFile):
        b.block(2)  # needs a read
    with pytest.raises(MissingBlocksFile):
        b.save_buffers()
    assert b.updated_blocks() == [1]


def test_a_file_cut_short_after_opening_is_corrupt(four):
    m, b = system(four)
    four.write_bytes(four.read_bytes()[: 2048 + 100])
    with pytest.raises(CorruptBlocksFile, match="BLOCK 2 IS CUT SHORT"):
        b.block(2)
    m.put_text(b.block(0), "X")
    b.update()
    with pytest.raises(CorruptBlocksFile, match="CHANGED SIZE"):
        b.save_buffers()


def test_writes_keep_the_files_mode(four):
    four.chmod(0o640)
    m, b = system(four)
    b.block(0)
    b.update()
    b.save_buffers()
    assert four.stat().st_mode & 0o777 == 0o640


# -- LIST -----------------------------------------------------------------------------
def test_list_shows_sixteen_numbered_lines_and_sets_scr(tmp_path):
    path = tmp_path / "l.fb"
    path.write_bytes(blk.file_image({1: [": SQ DUP * ;", "", "  ( INDENTED )"]}, 2))
    m, b = system(path)
    text = b.list_text(1)
    expected = ["SCR # 1", "  0 : SQ DUP * ;", "  1", "  2   ( INDENTED )"]
    expected += [f"{i:3d}" for i in range(3, 16)]
    assert text == "\n".join(expected) + "\n"
    assert m.fetch(mem.LAYOUT["SCR"]) == 1


def test_list_shows_non_printing_bytes_as_dots(tmp_path):
    path = tmp_path / "b.fb"
    path.write_bytes(b"A\x00\x7f\xff\x1f~ Z" + b" " * 1016)
    assert system(path)[1].list_text(0).splitlines()[1] == "  0 A....~ Z"


def test_lines_are_64_characters(four):
    lines = system(four)[1].lines(3)
    assert lines == ["D" * 64] * 16


# -- building images ----------------------------------------------------------------
@pytest.mark.parametrize("lines", [["X" * 65], [""] * 17, ["TAB\tHERE"], ["\u00e9"]])
def test_block_image_refuses_what_a_block_cannot_hold(lines):
    with pytest.raises(ValueError):
        blk.block_image(lines)


def test_block_image_pads_lines_and_the_block():
    image = blk.block_image(["AB", "C" * 64])
    assert image[:66] == b"AB" + b" " * 62 + b"CC" and len(image) == 1024
    assert image[128:] == b" " * 896
    with pytest.raises(ValueError):
        blk.file_image({2: []}, 2)


# -- the shipped Appendix B -------------------------------------------------------------
def load_builder():
    spec = importlib.util.spec_from_file_location(
        "build_blocks", ROOT / "tools" / "build_blocks.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def shipped_block(n):
    data = blk.shipped_path().read_bytes()[n * 1024 : (n + 1) * 1024].decode("ascii")
    lines = [data[i : i + 64].rstrip() for i in range(0, 1024, 64)]
    while lines and not lines[-1]:
        lines.pop()
    return lines


def fs_sections():
    """The transcription's code lines per block, read here without the builder."""
    out, current = {}, None
    for line in FS.read_text(encoding="utf-8").splitlines():
        m = re.match(r"\\ \*\*\*\*\* BLOCK (\d+) \*\*\*\*\*", line)
        if m:
            current = out.setdefault(int(m.group(1)), [])
        elif current is not None and not line.lstrip().startswith("\\"):
            current.append(re.sub(r"\s*\\ -->$", "", line).rstrip())
    return out


def without_load_words(lines):
    kept = []
    for line in lines:
        line = re.sub(r"\s*-->$", "", line).rstrip()
        if line in ("-->", "280 LOAD"):
            continue
        kept.append("" if line == "" else line)
    return [line for line in kept if line != "-->"]


def strip_tail(lines):
    lines = list(lines)
    while lines and not lines[-1]:
        lines.pop()
    return lines


def test_the_shipped_file_is_what_the_builder_makes():
    builder = load_builder()
    assert blk.shipped_path().read_bytes() == builder.build(FS.read_text(encoding="utf-8"))
    assert BlocksFile(blk.shipped_path()).count == 320


def test_every_shipped_block_is_sixteen_lines_of_64_printable_characters():
    data = blk.shipped_path().read_bytes()
    assert len(data) == 320 * 1024
    assert all(32 <= c < 127 for c in data)
    blank = [n for n in range(320) if data[n * 1024 : (n + 1) * 1024] == b" " * 1024]
    assert blank == [n for n in range(300) if n != 280]


@pytest.mark.parametrize("n", range(300, 320))
def test_each_block_is_the_transcriptions_text_line_for_line(n):
    """Apart from -->, the load words, each block's lines are the .fs's code lines."""
    ours = strip_tail(without_load_words(shipped_block(n)))
    theirs = strip_tail(line for line in fs_sections()[n] if line.strip() != "-->")
    assert ours == theirs


def test_the_blocks_tokens_are_what_gforth_loads_from_the_transcription():
    fs = " ".join(" ".join(lines) for n, lines in sorted(fs_sections().items()))
    ours = " ".join(" ".join(shipped_block(n)) for n in range(300, 320))
    ours = ours.replace("280 LOAD", " ").split()
    assert [t for t in ours if t != "-->"] == fs.split()


def test_the_load_chain_runs_from_300_to_319_and_loads_280():
    ends = {n: shipped_block(n)[-1] if shipped_block(n) else "" for n in range(300, 320)}
    chained = [n for n, last in ends.items() if last.endswith("-->")]
    assert chained == list(range(300, 319))  # 319 ends the chain
    assert ends[300] == "280 LOAD -->"
    assert ends[310].endswith("R ? CR -->")  # the OCR's 17th line folded
    assert shipped_block(309) == ["-->"]
    assert shipped_block(314)[-1] == "-->"  # restored, as 309's


def test_block_280_defines_what_the_listing_uses_beyond_forth79():
    text = " ".join(shipped_block(280))
    for name in ("VAR", "CON", "ARRAY", "0SET", "1+!", "D*"):
        assert f": {name} " in text


def _run_d_star(lo, hi, n):
    """Block 280's `: D* DUP ROT * >R U* R> + ;` step by step on 16-bit cells."""
    from asn.core.fixedpoint import add, mul
    from asn.forth.memory import u_star

    definition = shipped_block(280)[8]
    assert definition == ": D* ( D N -- D*N ) DUP ROT * >R U* R> + ;"
    stack, rstack = [lo, hi, n], []
    stack.append(stack[-1])  # DUP
    stack.append(stack.pop(-3))  # ROT
    b, a = stack.pop(), stack.pop()
    stack.append(mul(a, b))  # *
    rstack.append(stack.pop())  # >R
    b, a = stack.pop(), stack.pop()
    stack.extend(u_star(a, b))  # U*
    stack.append(rstack.pop())  # R>
    b, a = stack.pop(), stack.pop()
    stack.append(add(a, b))  # +
    return tuple(stack)


@pytest.mark.parametrize(
    "d, n", [(45974, 100), (65535, 65535), (123456, 7), (0, 9), (2**32 - 1, 2), (70000, -1)]
)
def test_block_280s_d_star_is_shim_fs_d_star(d, n):
    """shim.fs: D* multiplies the double by n read as unsigned, modulo 2**32."""
    product = (d * (n & 0xFFFF)) & 0xFFFFFFFF
    lo, hi = product & 0xFFFF, product >> 16
    expected = tuple(v - 65536 if v > 32767 else v for v in (lo, hi))
    d_lo, d_hi = d & 0xFFFF, (d >> 16) & 0xFFFF
    cells_in = [v - 65536 if v > 32767 else v for v in (d_lo, d_hi)]
    assert _run_d_star(*cells_in, n) == expected


def test_a_file_that_cannot_be_read_is_a_one_line_error(four, monkeypatch):
    m, b = system(four)

    def refuse(*args, **kwargs):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(blk, "open", refuse, raising=False)
    with pytest.raises(BlockError) as info:
        b.block(0)
    assert str(info.value) == f"BLOCKS FILE {four}: Permission denied"
    assert b.current is None  # no buffer was given away


def test_a_file_that_cannot_be_read_back_is_not_written(four, monkeypatch):
    before = four.read_bytes()
    m, b = system(four)
    m.put_text(b.block(0), "NEW")
    b.update()

    def refuse(self):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(Path, "read_bytes", refuse)
    with pytest.raises(BlockWriteError, match="Permission denied"):
        b.save_buffers()
    monkeypatch.undo()
    assert four.read_bytes() == before and b.updated_blocks() == [0]


def test_a_one_block_file(tmp_path):
    BlocksFile.create(tmp_path / "one.fb", 1)
    assert BlocksFile(tmp_path / "one.fb").count == 1


def test_a_file_that_cannot_be_looked_at_is_a_one_line_error(tmp_path, monkeypatch):
    def refuse(self):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(Path, "is_file", refuse)
    with pytest.raises(MissingBlocksFile) as info:
        BlocksFile(tmp_path / "x.fb")
    assert str(info.value) == f"BLOCKS FILE {tmp_path / 'x.fb'}: Permission denied"


def test_block_image_takes_every_printable_character():
    line = "".join(chr(c) for c in range(32, 96))
    assert blk.block_image([line, "~" * 64])[:128] == (line + "~" * 64).encode("ascii")


@pytest.mark.parametrize("n, ok", [(0, True), (1, True), (2, False), (-1, False)])
def test_file_image_places_blocks_0_to_count_minus_1(n, ok):
    if ok:
        image = blk.file_image({n: ["X"]}, 2)
        assert image[n * 1024 : n * 1024 + 2] == b"X " and len(image) == 2048
    else:
        with pytest.raises(ValueError):
            blk.file_image({n: ["X"]}, 2)


# == the shipped file is read-only ===================================================
@pytest.fixture
def shipped_bytes():
    """The package's Appendix B before the test; a test that changed it restores it and fails."""
    path = blk.shipped_path()
    before = path.read_bytes()
    yield before
    after = path.read_bytes()
    if after != before:
        path.write_bytes(before)
        pytest.fail("the test changed the package's blocks file")


READ_ONLY = "UPDATE REFUSED: THE SHIPPED BLOCKS (APPENDIX B) ARE READ-ONLY; EDIT A COPY"


@pytest.mark.parametrize(
    "line",
    [
        "300 BLOCK 1024 32 FILL UPDATE FLUSH",
        "300 BUFFER DROP UPDATE SAVE-BUFFERS",
        "1 BLOCK 65 SWAP C! UPDATE 2 BLOCK DROP 3 BLOCK DROP FLUSH",
    ],
)
def test_update_of_the_shipped_blocks_is_refused_and_the_file_stays(shipped_bytes, line):
    from asn.forth.errors import BlockFault
    from asn.forth.interpreter import Forth

    f = Forth()
    with pytest.raises(BlockFault, match=re.escape(READ_ONLY)):
        f.interpret(line)
    assert f.blocks.updated_blocks() == []
    f.interpret("300 BLOCK C@ 1 BLOCK C@")  # the changes were dropped with the buffer
    assert f.stack == [shipped_bytes[300 * 1024], shipped_bytes[1024]]
    assert blk.shipped_path().read_bytes() == shipped_bytes


def test_the_shipped_file_is_read_only_by_any_name(shipped_bytes, tmp_path, monkeypatch):
    link = tmp_path / "link.fb"
    link.symlink_to(blk.shipped_path())
    monkeypatch.chdir(blk.shipped_path().parent)
    for name in (link, Path("appendix_b.fb"), blk.shipped_path()):
        buffers = BlockBuffers(Memory(), BlocksFile(name))
        buffers.block(300)
        with pytest.raises(blk.ReadOnlyBlocks):
            buffers.update()
        assert buffers.updated_blocks() == []


def test_a_copy_of_the_shipped_file_takes_updates(shipped_bytes, tmp_path):
    from asn.forth.interpreter import Forth

    copy = tmp_path / "mine.fb"
    copy.write_bytes(shipped_bytes)
    assert not BlocksFile(copy).read_only
    f = Forth(blocks=str(copy))
    f.interpret("300 BLOCK 1024 32 FILL UPDATE FLUSH")
    assert copy.read_bytes()[300 * 1024 : 301 * 1024] == b" " * 1024
    assert blk.shipped_path().read_bytes() == shipped_bytes


def test_a_file_is_not_taken_for_the_shipped_one_when_that_cannot_be_looked_at(
    tmp_path, monkeypatch
):
    copy = tmp_path / "mine.fb"
    BlocksFile.create(copy, 2)
    monkeypatch.setattr(blk, "shipped_path", lambda: tmp_path / "not-there.fb")
    buffers = BlockBuffers(Memory(), BlocksFile(copy))
    buffers.block(1)
    buffers.update()
    assert buffers.updated_blocks() == [1]


@pytest.mark.parametrize("words", ["", "0 BLOCK DROP", "0 BLOCK DROP UPDATE EMPTY-BUFFERS"])
def test_save_buffers_with_nothing_updated_leaves_the_file_untouched(four, words):
    m, b = system(four)
    if "BLOCK" in words:
        b.block(0)
    if "UPDATE" in words:
        b.update()
        b.empty_buffers()
    before = four.stat()
    b.save_buffers()
    b.flush()
    after = four.stat()
    assert (after.st_ino, after.st_mtime_ns) == (before.st_ino, before.st_mtime_ns)


def test_the_opened_blocks_are_none_until_a_block_word_opens_the_file(four):
    from asn.forth.interpreter import Forth

    forth = Forth(blocks=str(four))
    assert forth.opened_blocks is None
    forth.interpret("1 BLOCK DROP UPDATE")
    assert forth.opened_blocks is forth.blocks and forth.opened_blocks.updated_blocks() == [1]
