"""`asn --log FILE`: never over an input, written as the session goes, kept when killed.

Real `asn` processes: a log that names the script, the blocks file or
standard input is refused before anything runs; the log grows line by line
in FILE.part and is renamed FILE when the shell ends, by end of input,
SIGTERM, SIGHUP or the terminal closing; a SIGKILL leaves FILE.part with
every line printed.
"""

import os
import signal
import subprocess
import sys
import time

import pytest

from asn.forth.blocks import shipped_path
from support.pty import exit_status, pty_expect


def asn(*args, stdin="", **kwargs):
    return subprocess.run(
        [sys.executable, "-m", "asn", *args],
        input=stdin,
        capture_output=True,
        text=True,
        timeout=120,
        **kwargs,
    )


def _snapshot(folder):
    return {p.name: p.read_bytes() for p in folder.iterdir()}


# == a log over an input is refused, and nothing changes =============================
def test_a_log_that_is_the_script_is_refused_and_the_script_kept(tmp_path):
    script = tmp_path / "s.fs"
    script.write_text("1 2 + .\n")
    before = _snapshot(tmp_path)
    done = asn("--log", str(script), str(script))
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr == f"asn: cannot write the log {script}: it is the script {script}\n"
    assert _snapshot(tmp_path) == before


def test_a_log_that_is_the_script_under_another_name_is_refused(tmp_path):
    script = tmp_path / "s.fs"
    script.write_text("1 .\n")
    (tmp_path / "link.fs").symlink_to(script)
    os.link(script, tmp_path / "hard.fs")
    before = _snapshot(tmp_path)
    for log in ("link.fs", "hard.fs", "./s.fs"):
        done = asn("--log", log, "s.fs", cwd=tmp_path)
        assert done.returncode == 2 and done.stdout == ""
        assert done.stderr == f"asn: cannot write the log {log}: it is the script s.fs\n"
    assert _snapshot(tmp_path) == before


def test_a_fresh_log_beside_a_script_records_it(tmp_path):
    script = tmp_path / "s.fs"
    script.write_text("1 2 + .\n")
    done = asn("--log", "fresh.log", "s.fs", cwd=tmp_path)
    assert done.returncode == 0 and done.stderr == ""
    assert (tmp_path / "fresh.log").read_text() == done.stdout == "OK 1 2 + .\n3 OK \n"


def test_a_log_that_names_a_missing_script_is_refused_too(tmp_path):
    done = asn("--log", "gone.fs", "./gone.fs", cwd=tmp_path)
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr == "asn: cannot write the log gone.fs: it is the script ./gone.fs\n"
    assert list(tmp_path.iterdir()) == []


def test_a_log_that_is_the_blocks_file_is_refused_and_the_blocks_kept(tmp_path):
    blocks = tmp_path / "b.fb"
    blocks.write_bytes(b" " * 1024 * 4)
    before = _snapshot(tmp_path)
    done = asn("--blocks", str(blocks), "--log", str(blocks), stdin="1 .\n")
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr == f"asn: cannot write the log {blocks}: it is the blocks file {blocks}\n"
    assert _snapshot(tmp_path) == before


@pytest.mark.parametrize("original", [True, False])
def test_a_log_that_is_the_shipped_blocks_file_is_refused(tmp_path, monkeypatch, capsys, original):
    # LIST, LOAD and BLOCK read the shipped file with or without --original; a
    # copy stands in for it, so that a broken refusal cannot damage the package
    from asn.forth import blocks
    from asn.shell.repl import run_shell

    shipped = tmp_path / "appendix_b.fb"
    before = shipped_path().read_bytes()
    shipped.write_bytes(before)
    monkeypatch.setattr(blocks, "shipped_path", lambda: shipped)
    script = tmp_path / "s.fs"
    script.write_text("1 .\n")
    assert run_shell(str(script), log=str(shipped), original=original) == 2
    out, err = capsys.readouterr()
    assert (
        out == ""
        and err == f"asn: cannot write the log {shipped}: it is the blocks file {shipped}\n"
    )
    assert shipped.read_bytes() == before


def test_a_log_that_is_the_file_standard_input_reads_is_refused(tmp_path):
    script = tmp_path / "s.fs"
    script.write_text("1 .\n")
    with open(script) as stdin:
        done = subprocess.run(
            [sys.executable, "-m", "asn", "--log", str(script)],
            stdin=stdin,
            capture_output=True,
            text=True,
            timeout=120,
        )
    assert (done.returncode, done.stdout) == (2, "")
    assert (
        done.stderr == f"asn: cannot write the log {script}: it is the file standard input reads\n"
    )
    assert script.read_text() == "1 .\n"


@pytest.mark.parametrize(
    "make, reason",
    [
        (lambda p: (p.write_text("kept"), p.chmod(0o444)), "it is read-only"),
        (os.mkfifo, "it is not a regular file"),
        (lambda p: p.with_name(p.name + ".part").write_text("a killed session's\n"), None),
    ],
)
def test_a_log_that_cannot_be_opened_is_refused_before_the_session(tmp_path, make, reason):
    log = tmp_path / "s.log"
    make(log)
    reason = reason or f"{log}.part is there (another session's, or a killed one's)"
    done = asn("--log", str(log), stdin="1 .\n")
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr == f"asn: cannot write the log {log}: {reason}\n"


def test_a_session_that_cannot_start_leaves_the_last_log_as_it_was(tmp_path):
    log = tmp_path / "s.log"
    log.write_text("the last session's log\n")
    done = asn("--blocks", str(tmp_path / "none.fb"), "--log", str(log), stdin="1 .\n")
    assert done.returncode == 2 and done.stdout == "" and done.stderr.count("\n") == 1
    assert log.read_text() == "the last session's log\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.log"]


@pytest.mark.parametrize("place", ["/proc/asn-session.log", "/sys/asn-session.log"])
def test_a_log_where_nothing_can_be_made_is_refused_by_a_real_open(place):
    # root passes an os.access check on /proc and /sys; an open does not
    done = asn("--log", place, stdin="1 .\n")
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr.startswith(f"asn: cannot write the log {place}: ")
    assert done.stderr.count("\n") == 1 and not os.path.exists(place)


def test_the_log_goes_through_a_symlink(tmp_path):
    (tmp_path / "logs").mkdir()
    link = tmp_path / "s.log"
    link.symlink_to(tmp_path / "logs" / "today.log")
    done = asn("--log", str(link), stdin="1 .\n")
    assert done.returncode == 0 and link.is_symlink()
    assert (tmp_path / "logs" / "today.log").read_text() == done.stdout == "OK 1 .\n1 OK \n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["logs", "s.log"]


# == written as it goes, kept when the shell is killed ===================================
def _start(log):
    return subprocess.Popen(
        [sys.executable, "-m", "asn", "--log", str(log)],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def _wait_for(path, text, timeout=60):
    deadline = time.monotonic() + timeout
    while not (path.exists() and text in path.read_text()):
        assert time.monotonic() < deadline, path.read_text() if path.exists() else "no file"
        time.sleep(0.05)


SESSION = "10 10 10 MOVE-TO\n3 4 + .\n"
PRINTED = "OK 10 10 10 MOVE-TO\nDISTANCE ENCODER RETURNED 300 \nOK 3 4 + .\n"


def _running_session(tmp_path):
    log = tmp_path / "s.log"
    log.write_text("the last session's log\n")
    proc = _start(log)
    proc.stdin.write(SESSION)
    proc.stdin.flush()
    part = tmp_path / "s.log.part"
    _wait_for(part, "OK 3 4 + .\n")
    assert part.read_text() == PRINTED  # each line as it ends; "7 " waits for its line
    assert log.read_text() == "the last session's log\n"
    return proc, log, part


@pytest.mark.parametrize("ending, status", [(signal.SIGTERM, 143), (signal.SIGHUP, 129)])
def test_a_signal_ends_the_session_with_its_log_whole(tmp_path, ending, status):
    proc, log, part = _running_session(tmp_path)
    proc.send_signal(ending)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == status
    assert err == f"asn: ended by {signal.Signals(ending).name}\n"
    assert log.read_text() == PRINTED + "7 " and out == PRINTED + "7 "
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.log"]


def test_sigkill_leaves_every_line_printed_in_the_part_file(tmp_path):
    proc, log, part = _running_session(tmp_path)
    proc.kill()
    proc.communicate(timeout=60)
    assert part.read_text() == PRINTED
    assert log.read_text() == "the last session's log\n"
    done = asn("--log", str(log), stdin="1 .\n")  # the next session leaves it to its owner
    assert done.returncode == 2 and part.read_text() == PRINTED


def test_end_of_input_renames_the_log(tmp_path):
    proc, log, part = _running_session(tmp_path)
    out, err = proc.communicate("BYE\n", timeout=60)
    assert proc.returncode == 0 and err == ""
    assert log.read_text() == out == PRINTED + "7 OK BYE\n"
    assert not part.exists()


def test_closing_the_terminal_keeps_the_repls_log(tmp_path):
    import pty

    log = tmp_path / "s.log"
    pid, fd = pty.fork()
    if pid == 0:  # the child: asn on a terminal
        os.environ["ASN_HISTORY"] = os.devnull
        os.execv(sys.executable, [sys.executable, "-m", "asn", "--log", str(log)])
    try:
        pty_expect(fd, "OK")
        os.write(fd, b"6 7 * .\r")
        pty_expect(fd, "42 ")
        _wait_for(tmp_path / "s.log.part", "OK 6 7 * .\n")
    finally:
        os.close(fd)  # the terminal is gone: SIGHUP
    try:
        assert exit_status(pid) == 129
    finally:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    assert log.read_text().startswith("OK 6 7 * .\n42 ")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.log"]


# == the plant is let go however the session ends ========================================
@pytest.mark.parametrize("log_is_refused", [False, True])
def test_the_shell_closes_the_plant_it_connected(tmp_path, monkeypatch, capsys, log_is_refused):
    from asn import CartesianManipulator
    from asn.plants.remote import PlantServer
    from asn.shell import repl

    log = tmp_path / "s.log"
    if log_is_refused:
        log.write_text("kept")
        log.chmod(0o444)
    script = tmp_path / "s.fs"
    script.write_text("1 2 3 MOVE-TO\n")
    connected = []
    real_connect = repl._connect
    monkeypatch.setattr(
        repl, "_connect", lambda url: connected.append(real_connect(url)) or connected[-1]
    )
    with PlantServer(CartesianManipulator()) as server:
        status = repl.run_shell(str(script), log=str(log), plant=server.url)
        assert status == (2 if log_is_refused else 0)
        assert len(connected) == 1 and connected[0]._link is None  # BYE said, link dropped
    assert ("cannot write the log" in capsys.readouterr().err) is log_is_refused


def test_a_log_that_cannot_be_renamed_at_the_end_is_one_line_and_its_part_kept(
    tmp_path, monkeypatch, capsys
):
    from asn.shell.repl import run_shell

    script = tmp_path / "s.fs"
    script.write_text("1 .\n")

    def refused(*args):
        raise OSError(30, "Read-only file system")

    monkeypatch.setattr(os, "replace", refused)
    log = tmp_path / "s.log"
    assert run_shell(str(script), log=str(log)) == 2
    out, err = capsys.readouterr()
    assert err == f"asn: cannot write the log {log}: Read-only file system\n"
    assert (tmp_path / "s.log.part").read_text() == out == "OK 1 .\n1 OK \n"
    assert not log.exists()


@pytest.mark.parametrize("log", [False, True])
def test_the_status_is_the_sessions_with_or_without_a_log(tmp_path, log):
    (tmp_path / "s.fs").write_text("1 .\n")
    args = ["--log", "s.log"] if log else []
    assert asn(*args, "s.fs", cwd=tmp_path).returncode == 0
    assert asn(*args, "--strict", "s.fs", stdin="", cwd=tmp_path).returncode == 0
    (tmp_path / "s.fs").write_text("NOSUCHWORD\n")
    assert asn(*args, "--strict", "s.fs", cwd=tmp_path).returncode == 1


def test_the_signal_handlers_are_the_callers_again_after_a_logged_session(tmp_path, capsys):
    from asn.shell.repl import run_shell

    (tmp_path / "s.fs").write_text("1 .\n")
    before = {n: signal.getsignal(n) for n in (signal.SIGTERM, signal.SIGHUP)}
    assert run_shell(str(tmp_path / "s.fs"), log=str(tmp_path / "s.log")) == 0
    assert {n: signal.getsignal(n) for n in before} == before


# == a word that names the log is refused, and both files are kept ===================
@pytest.mark.parametrize(
    "script, named, error",
    [
        (
            "INCLUDE lib.fs\n1 .\n",
            "lib.fs",
            "INCLUDE lib.fs: IS THE SESSION'S LOG lib.fs, NOT TOUCHED",
        ),
        ("SAVE st\n1 .\n", "st.json", "SAVE st.json: IS THE SESSION'S LOG st.json, NOT TOUCHED"),
        (
            "RESTORE st\n1 .\n",
            "st.json",
            "RESTORE st.json: IS THE SESSION'S LOG st.json, NOT TOUCHED",
        ),
    ],
)
def test_a_word_naming_the_log_is_refused_and_the_log_kept_beside_the_file(
    tmp_path, script, named, error
):
    (tmp_path / "main.fs").write_text(script)
    (tmp_path / named).write_text("2 3 + .\n")
    done = asn("main.fs", "--log", named, "--strict", cwd=tmp_path)
    assert done.returncode == 1  # the refused line counts as failed
    assert f"OK {script.splitlines()[0]}\n{error}\nOK 1 .\n1 OK \n" == done.stdout
    assert (tmp_path / named).read_text() == "2 3 + .\n"
    part = tmp_path / f"{named}.part"
    assert part.read_text() == done.stdout
    assert done.stderr == f"asn: the log is kept in {part}: {named} is a file the session named\n"


def test_a_save_naming_the_log_through_a_link_is_refused(tmp_path):
    (tmp_path / "st.json").write_text("{}")
    (tmp_path / "link.json").symlink_to(tmp_path / "st.json")
    done = asn("--log", "st.json", stdin="SAVE link\n", cwd=tmp_path)
    assert "SAVE link.json: IS THE SESSION'S LOG st.json, NOT TOUCHED\n" in done.stdout
    assert (tmp_path / "st.json").read_text() == "{}"


def test_a_session_naming_no_log_renames_its_log_as_before(tmp_path):
    done = asn("--log", "session.log", stdin="SAVE st\n", cwd=tmp_path)
    assert done.returncode == 0 and done.stderr == ""
    assert (tmp_path / "session.log").read_text() == done.stdout
    assert (tmp_path / "st.json").exists()


def test_a_session_whose_listing_cannot_load_leaves_the_last_log(tmp_path):
    """`--original --blocks` on a one-block file cannot load the listing: no
    session ran, so the previous log is neither emptied nor left as .part."""
    (tmp_path / "one.fb").write_bytes(b" " * 1024)
    (tmp_path / "session.log").write_text("the last session\n")
    done = asn("--original", "--blocks", "one.fb", "--log", "session.log", cwd=tmp_path)
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.startswith("asn: ") and len(done.stderr.splitlines()) == 1
    assert (tmp_path / "session.log").read_text() == "the last session\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["one.fb", "session.log"]


def test_without_a_log_a_word_may_name_any_file(tmp_path):
    import io

    from asn.forth.interpreter import Forth

    lib = tmp_path / "lib.fs"
    lib.write_text("1 2 +\n")
    forth = Forth(out=io.StringIO())
    forth.interpret(f"INCLUDE {lib}")
    assert (forth.stack, forth.guarded_named) == ([3], False)
