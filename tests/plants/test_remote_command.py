"""`asn plant serve`: its arguments, its one-line failures, and a served session."""

import os
import socket
import subprocess
import sys
import time

import pytest

from asn.commands.plant import main
from asn.core.plant import PlantError

CODE = "import sys; from asn.commands.plant import main; sys.exit(main(sys.argv[1:]))"


@pytest.mark.parametrize(
    "argv, message",
    [
        ([], "the following arguments are required"),
        (["serve", "--port", "x"], "argument --port: invalid port value: 'x'"),
        (["serve", "--port", "70000"], "argument --port: invalid port value: '70000'"),
        (["serve", "--sim", "--gantry"], "not allowed with argument --sim"),
        (
            ["serve", "--idle-timeout", "soon"],
            "argument --idle-timeout: must be 0 (never) or seconds above 0 and at most 86400, "
            "not 'soon'",
        ),
        *[
            (["serve", f"--idle-timeout={value}"], f"at most 86400, not '{value}'")
            for value in ("nan", "inf", "-inf", "1e308", "-1", "86401", "-0.5")
        ],
        (["serve", "--token-file"], "expected one argument"),
        (["stop"], "invalid choice: 'stop'"),
    ],
)
def test_usage_errors_are_one_line(argv, message, capsys):
    with pytest.raises(SystemExit) as caught:
        main(argv)
    assert caught.value.code == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def test_a_port_in_use_is_one_line(capsys):
    with socket.create_server(("127.0.0.1", 0)) as taken:
        port = taken.getsockname()[1]
        assert main(["serve", "--port", str(port)]) == 1
    err = capsys.readouterr().err
    assert err.startswith(f"asn plant: cannot listen on 127.0.0.1:{port}: ")
    assert err.count("\n") == 1


def test_the_gantry_without_mujoco_is_one_line(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "mujoco", None)  # as if not installed
    assert main(["serve", "--gantry", "--port", "0"]) == 2  # as every missing extra
    assert capsys.readouterr().err == (
        "asn plant: the gantry needs MuJoCo: pip install 'asn[gantry]'\n"
    )


@pytest.mark.parametrize("kind", ["fifo", "blank first line"])
def test_a_bad_token_file_is_one_line_at_start(kind, tmp_path, capsys):
    path = tmp_path / "token"
    if kind == "fifo":
        os.mkfifo(path)
    else:
        path.write_text("\ns3cret\n")
    assert main(["serve", "--port", "0", "--token-file", str(path)]) == 2
    said = {"fifo": "is not a regular file", "blank first line": ": its first line is blank"}
    err = capsys.readouterr().err
    assert err == f"asn plant: the token file {path}{said[kind]}\n".replace(
        f"{path}is", f"{path} is"
    )


def test_a_served_session_and_ctrl_c():
    process = subprocess.Popen(
        [sys.executable, "-c", CODE, "serve", "--port", "0"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        line = process.stdout.readline()
        assert line.startswith("asn plant: serving the simulated arm on tcp://127.0.0.1:")
        assert line.endswith(" (Ctrl-C stops)\n")
        port = int(line.split(":")[-1].split()[0])
        with socket.create_connection(("127.0.0.1", port), timeout=5) as sock:
            peer = "127.0.0.1:%d" % sock.getsockname()[1]
            reader = sock.makefile("rb")
            assert reader.readline() == b"ASN-PLANT 2 JOINTS 3\n"
            sock.sendall(b"HELLO 2\nMOVE-TO 3 4 0\nEVAL\nBYE\n")
            assert [reader.readline() for _ in range(4)] == [
                b"ASN-PLANT 2 JOINTS 3\n",
                b"POS 3 4 0\n",
                b"DIST 25\n",
                b"BYE\n",
            ]
            assert reader.readline() == b""
        time.sleep(0.3)  # the server says the first has left
        with socket.create_connection(("127.0.0.1", port), timeout=5) as sock:
            second = "127.0.0.1:%d" % sock.getsockname()[1]
            sock.sendall(b"GET / HTTP/1.1\r\n")
            assert sock.makefile("rb").readlines()[-1] == b"ERR expected HELLO 2 first\n"
        time.sleep(0.2)
        process.send_signal(2)  # SIGINT, as Ctrl-C
        out, err = process.communicate(timeout=10)
        assert process.returncode == 0
        assert out == "asn plant: stopped\n"
        assert err == (
            f"asn plant: controller {peer} connected\n"
            f"asn plant: controller {peer} left\n"
            f"asn plant: controller {second} connected\n"
            f"asn plant: controller {second} dropped (not the protocol)\n"
        )
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()


def test_binding_beyond_this_computer_needs_a_token(capsys, monkeypatch, tmp_path):
    from asn.plants.remote import server as server_module

    served = []

    def serve_forever(self):
        served.append((self.url, self.token))
        raise KeyboardInterrupt

    monkeypatch.setattr(server_module.PlantServer, "serve_forever", serve_forever)
    monkeypatch.delenv("ASN_PLANT_TOKEN", raising=False)
    assert main(["serve", "--host", "0.0.0.0", "--port", "0"]) == 2
    assert capsys.readouterr().err == (
        "asn plant: --host 0.0.0.0 may be reachable from other computers: "
        "give a token with --token-file FILE or ASN_PLANT_TOKEN\n"
    )
    assert served == []
    token = tmp_path / "token"
    token.write_text("s3cret\n")
    assert main(["serve", "--host", "0.0.0.0", "--port", "0", "--token-file", str(token)]) == 0
    out = capsys.readouterr().out
    assert ", token required (Ctrl-C stops)" in out
    monkeypatch.setenv("ASN_PLANT_TOKEN", "fromenv")
    assert main(["serve", "--host", "0.0.0.0", "--port", "0"]) == 0
    assert [t for _, t in served] == ["s3cret", "fromenv"]
    assert served[0][0].startswith("tcp://0.0.0.0:")


@pytest.mark.parametrize(
    "content, message",
    [
        ("", "the token file {path}: a token is 1 to 64 printable characters, no spaces"),
        ("two words\n", "the token file {path}: a token is 1 to 64 printable characters"),
        (None, "cannot read the token file {path}: No such file or directory"),
    ],
)
def test_a_bad_token_file_is_one_line(content, message, tmp_path, capsys):
    path = tmp_path / "token"
    if content is not None:
        path.write_text(content)
    assert main(["serve", "--port", "0", "--token-file", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("asn plant: " + message.format(path=path)) and err.count("\n") == 1


@pytest.mark.parametrize(
    "url, said",
    [
        ("tcp://127.0.0.1:9?timeout=inf", "timeout must be at most 86400, not 'inf'"),
        ("tcp://127.0.0.1:9?timeout=1e300", "timeout must be at most 86400, not '1e300'"),
        ("serial:loop://?baud=1e300", "baud must be at most 1e+07, not '1e300'"),
        ("gcode:loop://?box=0:1,0:1,0:1&move_timeout=inf", "move_timeout must be at most 86400, not 'inf'"),
    ],
)
def test_an_absurd_url_number_for_the_shell_is_one_line(url, said):
    if url.startswith("gcode:"):
        pytest.importorskip("serial")  # without pyserial, that line is the missing extra's
    done = subprocess.run(
        [sys.executable, "-m", "asn", "--plant", url],
        input="BYE\n",
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert done.returncode != 0 and "Traceback" not in done.stderr
    assert done.stderr == f"asn: {url}: {said}\n"


@pytest.mark.parametrize("value, seconds", [("0", 0.0), ("0.5", 0.5), ("86400", 86400.0)])
def test_an_idle_timeout_within_reason_is_taken(value, seconds):
    from asn.commands.plant import _parser

    assert _parser().parse_args(["serve", "--idle-timeout", value]).idle_timeout == seconds


@pytest.mark.parametrize(
    "error, status", [(PlantError("gantry: model broken"), 1), (ImportError("no numpy"), 2)]
)
def test_a_plant_that_cannot_start_is_one_line(monkeypatch, capsys, error, status):
    import asn.commands.plant as command

    def broken(gantry):
        raise error

    monkeypatch.setattr(command, "_plant", broken)
    assert main(["serve", "--gantry", "--port", "0"]) == status
    assert capsys.readouterr().err == f"asn plant: {error}\n"
