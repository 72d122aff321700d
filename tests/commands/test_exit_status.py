"""The exit status of `asn` and its subcommands when the run is cut short:
Ctrl-C is 130 with one line, a closed stdout (`| head`) is 0 and silent."""

import subprocess
import sys

import pytest

import asn.commands
import asn.commands.shell
from asn.commands import main


def _raising(error):
    def command(argv):
        raise error

    return command


@pytest.mark.parametrize(
    "error, status, said",
    [
        (KeyboardInterrupt(), 130, "asn: interrupted\n"),
        (BrokenPipeError(32, "Broken pipe"), 0, ""),
    ],
    ids=["ctrl-c", "broken pipe"],
)
@pytest.mark.parametrize("argv", [["census"], ["replay"], []], ids=["census", "replay", "shell"])
def test_a_command_cut_short(monkeypatch, capsys, argv, error, status, said):
    if argv:
        monkeypatch.setattr(asn.commands, "command", lambda n: _raising(error))
    else:
        monkeypatch.setattr(asn.commands.shell, "main", _raising(error))
    assert main(argv) == status
    assert capsys.readouterr() == ("", said)


def test_a_subcommands_own_status_is_kept(monkeypatch):
    monkeypatch.setattr(asn.commands, "command", lambda n: lambda argv: 3)
    assert main(["census"]) == 3


@pytest.mark.parametrize("piped", [False, True], ids=["asn FILE | head", "asn < FILE | head"])
def test_a_closed_stdout_ends_the_shell_quietly(tmp_path, piped):
    script = tmp_path / "s.fs"
    script.write_text("".join(f"{n} .\n" for n in range(20000)))
    args = [sys.executable, "-m", "asn"] + ([] if piped else [str(script)])
    with open(script) as stdin:
        shell = subprocess.Popen(
            args,
            stdin=stdin if piped else subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
        )
        first = shell.stdout.readline()
        shell.stdout.close()  # as `head -1` does
        err = shell.stderr.read()
        status = shell.wait(timeout=60)
    assert first == b"OK 0 .\n"
    assert (status, err) == (0, b"")
