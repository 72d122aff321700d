"""Bad input to `asn census`, `asn sweep` and `asn plot`: one clear line, no traceback.

Every error of the command line is a row of a table here: what was typed and
the one line it prints. A path the user gave is named as given, with the
reason in words: no errno, no temporary file.

Usage errors are argparse's (its usage, then one `error:` line, status 2)
and come before anything runs; a job that cannot start or finish prints
`asn census: ...` (or sweep) with status 2 when the arguments are to
blame, 1 otherwise.
"""

import errno
import json
import subprocess
import sys
from importlib import metadata

import pytest

import asn.commands.jobs
import asn.plots
from asn.census import spread_states
from asn.commands import main, version
from asn.commands.arguments import states_from
from asn.commands.census import parser as census_parser
from asn.commands.plot import parser as plot_parser

QUICK = [
    "--count",
    "4",
    "--learn-steps",
    "5",
    "--frozen-steps",
    "8",
    "--workers",
    "1",
    "--no-progress",
]


@pytest.mark.parametrize(
    "argv, message",
    [
        (["census", "--workers", "0", "--count", "4"], "--workers: must be a positive integer"),
        (["census", "--chunk", "0", "--count", "4"], "--chunk: must be a positive integer"),
        (["census", "--chunk", "-3", "--count", "4"], "--chunk: must be a positive integer"),
        (["census", "--count", "0"], "--count: must be 1..65536"),
        (["census", "--count", "65537"], "--count: must be 1..65536"),
        (["census", "--count", "x"], "--count: not an integer: 'x'"),
        (["census", "--rnds", "70000"], "--rnds: states are 0..65535"),
        (["census", "--rnds", "5-2"], "--rnds: states are 0..65535, ranges low-high"),
        (["census", "--learn-steps", "0"], "--learn-steps: must be a positive integer"),
        (["census", "--learn-steps", "x"], "--learn-steps: expected comma-separated integers"),
        (["census", "--frozen-steps", "3"], "--frozen-steps: must be at least 8"),
        (["census", "--c", "70000"], "--c: must be a cell, -32768..32767, got '70000'"),
        (["census", "--std=-32769"], "--std: must be a cell, -32768..32767"),
        (["sweep", "--c", "10,70000"], "--c: must be a cell, -32768..32767, got '70000'"),
        (["sweep", "--std", "20,40000"], "--std: must be a cell, -32768..32767"),
        (["sweep", "--workers", "0"], "--workers: must be a positive integer"),
        (
            ["plot", "census", "--count", "4", "--curve-every", "0"],
            "--curve-every: must be a positive integer",
        ),
        (
            ["plot", "census", "--count", "4", "--curve-every", "-5"],
            "--curve-every: must be a positive integer",
        ),
        (["plot", "census", "--count", "4", "--workers", "0"], "--workers: must be a positive"),
        (["plot", "census", "--count", "0"], "--count: must be 1..65536"),
        (["plot", "trajectory", "--rnd", "70000"], "--rnd: must be an RND state, 0..65535"),
        (["plot", "trajectory", "--rnd", "65536"], "--rnd: must be an RND state, 0..65535"),
        (["plot"], "the following arguments are required: KIND"),
        (["plot", "learning", "--learn-steps", "-4"], "--learn-steps: must be a positive"),
        (["census", "--runs"], "--runs needs --json"),
        (["census", "--runs", "--count", "4"], "--runs needs --json"),
        (["sweep", "--c", "10,,100"], "--c: an empty item in '10,,100'"),
        (["sweep", "--std", "20,"], "--std: an empty item in '20,'"),
        (["census", "--rnds", "1,,5"], "--rnds: an empty item in '1,,5'"),
        (["census", "--learn-steps", "1000,,2000"], "--learn-steps: an empty item"),
        (
            ["census", "--learn-steps", "2000,1000"],
            "--learn-steps: must increase, got 2000 then 1000 in '2000,1000'",
        ),
        (["sweep", "--learn-steps", "10,10"], "--learn-steps: must increase, got 10 then 10"),
        (["plot", "census", "--learn-steps", "20,5"], "--learn-steps: must increase"),
        (["plot", "weights", "--learn-steps", "20,5"], "--learn-steps: must increase"),
    ],
)
def test_usage_errors_are_one_line_and_status_2(argv, message, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(argv)
    assert exit_info.value.code == 2
    out, err = capsys.readouterr()
    assert out == ""
    command = f"asn {' '.join(argv[: 2 if argv[0] == 'plot' else 1])}"
    assert len(err.splitlines()) == 1  # one line, no usage block
    assert err.startswith(f"{command}: ") and err.endswith(f"(see {command} --help)\n")
    assert message in err
    assert "Traceback" not in err


@pytest.mark.parametrize(
    "option, value",
    [
        ("--count", "0"),
        ("--count", "65537"),
        ("--rnds", "5-2"),
        ("--rnds", "x"),
        ("--learn-steps", "0"),
        ("--learn-steps", "10,-1"),
        ("--workers", "0"),
    ],
)
def test_census_and_plot_census_check_shared_options_alike(option, value, capsys):
    for parse in (
        census_parser().parse_args,
        lambda argv: plot_parser().parse_args(["census"] + argv),
    ):
        with pytest.raises(SystemExit) as exit_info:
            parse([option, value])
        assert exit_info.value.code == 2


def test_census_and_plot_census_read_shared_options_alike():
    argv = ["--count", "4", "--learn-steps", "10,40000", "--workers", "2"]
    here = census_parser().parse_args(argv)
    there = plot_parser().parse_args(["census"] + argv)
    for args in (here, there):
        assert states_from(args).tolist() == spread_states(4).tolist()
        assert args.learn_steps == [10, 40000] and args.workers == 2


def _job_error(argv, capsys, status):
    assert main(argv) == status
    out, err = capsys.readouterr()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    return out, err


def test_a_scheduler_address_that_is_not_one(capsys):
    pytest.importorskip("distributed")
    out, err = _job_error(["census", "--scheduler", "nonsense"] + QUICK, capsys, 2)
    assert out == ""
    assert err.startswith("asn census: bad scheduler address 'nonsense': ")


def test_a_scheduler_out_of_reach_times_out_soon(monkeypatch, capsys):
    pytest.importorskip("distributed")
    monkeypatch.setattr(asn.commands.jobs, "CONNECT_TIMEOUT", 0.3)
    out, err = _job_error(["sweep", "--scheduler", "tcp://127.0.0.1:1"] + QUICK, capsys, 1)
    assert out == ""
    assert err.startswith("asn sweep: cannot reach the scheduler at tcp://127.0.0.1:1: ")


def test_a_json_folder_that_does_not_exist_is_made(tmp_path, capsys):
    path = tmp_path / "missing" / "deeper" / "x.json"
    assert main(["census", "--json", str(path)] + QUICK) == 0
    out, err = capsys.readouterr()
    assert json.loads(path.read_text())["runs"] == 4
    assert out.endswith(f"\nwrote {path}\n") and err == ""  # the table, then the path written


def test_a_json_folder_that_is_a_file_fails_before_the_run(tmp_path, capsys):
    (tmp_path / "file").write_text("kept")
    path = tmp_path / "file" / "x.json"
    out, err = _job_error(["census", "--json", str(path)] + QUICK, capsys, 2)
    assert out == ""  # no table: nothing ran
    assert err == f"asn census: cannot write {path}: {path.parent} is a file, not a folder\n"
    assert (tmp_path / "file").read_text() == "kept"


def test_a_json_folder_below_a_file_fails_before_the_run(tmp_path, capsys):
    (tmp_path / "file").write_text("")
    path = tmp_path / "file" / "deeper" / "x.json"
    out, err = _job_error(["census", "--json", str(path)] + QUICK, capsys, 2)
    assert out == ""
    assert err == f"asn census: cannot make the folder {path.parent}: Not a directory\n"


def test_a_json_path_that_is_a_folder(tmp_path, capsys):
    out, err = _job_error(
        ["sweep", "--c", "10", "--std", "20", "--json", str(tmp_path)] + QUICK, capsys, 2
    )
    assert err == f"asn sweep: cannot write {tmp_path}: it is a folder\n"


def test_a_json_file_that_cannot_be_written_after_the_run(tmp_path, monkeypatch, capsys):
    def full(path, text):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(asn.commands.jobs, "atomic_write_text", full)
    path = tmp_path / "x.json"
    out, err = _job_error(["census", "--json", str(path)] + QUICK, capsys, 1)
    assert "ASN census: 4 RND states" in out  # the table came first
    assert err == f"asn census: cannot write {path}: No space left on device\n"
    assert not path.exists()


def test_the_installed_command_prints_no_traceback(tmp_path):
    (tmp_path / "file").write_text("")
    path = tmp_path / "file" / "deeper" / "x.json"
    done = subprocess.run(
        [sys.executable, "-m", "asn", "census", "--json", str(path)] + QUICK,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert done.returncode == 2
    assert done.stdout == ""
    assert done.stderr == f"asn census: cannot make the folder {path.parent}: Not a directory\n"


def test_runs_with_json_writes_every_run(tmp_path, capsys):
    path = tmp_path / "runs.json"
    assert main(["census", "--runs", "--json", str(path)] + QUICK) == 0
    assert len(json.loads(path.read_text())["per_run"]["rnd"]) == 4


def test_version_is_the_package_metadata(capsys):
    assert main(["--version"]) == 0
    out = capsys.readouterr().out
    assert out == f"asn {metadata.version('asn')}\n" == f"asn {version()}\n"
    done = subprocess.run(
        [sys.executable, "-m", "asn", "--version"], capture_output=True, text=True, timeout=60
    )
    assert (done.returncode, done.stdout, done.stderr) == (0, out, "")


@pytest.fixture
def matplotlib():
    mpl = pytest.importorskip("matplotlib")
    mpl.use("Agg")
    return mpl


PLOT = ["plot", "weights", "--learn-steps", "5"]


def _plot_error(argv, capsys, status):
    assert main(argv) == status
    out, err = capsys.readouterr()
    assert out == "" and len(err.splitlines()) == 1
    assert "Errno" not in err and ".tmp" not in err and "Traceback" not in err
    return err


def test_plot_out_that_is_a_file(matplotlib, tmp_path, capsys):
    target = tmp_path / "passwd"
    target.write_text("root:x:0:0\n")
    err = _plot_error(PLOT + ["--out", str(target)], capsys, 2)
    assert err == f"asn plot: --out {target} is a file, not a folder\n"
    assert target.read_text() == "root:x:0:0\n"


def test_plot_out_etc_passwd(matplotlib, capsys):
    err = _plot_error(["plot", "trajectory", "--out", "/etc/passwd"], capsys, 2)
    assert err == "asn plot: --out /etc/passwd is a file, not a folder\n"


def test_plot_out_below_a_file(matplotlib, tmp_path, capsys):
    target = tmp_path / "file"
    target.write_text("")
    err = _plot_error(PLOT + ["--out", f"{target}/figs"], capsys, 2)
    assert err == f"asn plot: cannot make the folder {target}/figs: Not a directory\n"


def test_plot_that_cannot_write_its_file(matplotlib, tmp_path, monkeypatch, capsys):
    def refused(path, data):
        raise PermissionError(
            errno.EACCES, "Permission denied", str(tmp_path / ".weights-45974.png.x1y2.tmp")
        )

    monkeypatch.setattr(asn.plots, "atomic_write_bytes", refused)
    err = _plot_error(PLOT + ["--out", str(tmp_path)], capsys, 1)
    assert err == f"asn plot: cannot write {tmp_path}/weights-45974.png: Permission denied\n"


@pytest.mark.parametrize(
    "argv, field, value",
    [
        (["trajectory", "--rnd", "0"], "rnd", 0),  # the edges of RND
        (["trajectory", "--rnd", "65535"], "rnd", 65535),
        (["weights", "--learn-steps", "1"], "learn_steps", [1]),
        (["census", "--count", "65536"], "count", 65536),
    ],
)
def test_plot_accepts_the_edges(argv, field, value):
    assert getattr(plot_parser().parse_args(argv), field) == value


def test_sweep_values_keep_their_order_and_census_runs_every_state_by_default():
    from asn.commands.sweep import parser as sweep_parser

    args = sweep_parser().parse_args(["--c", "100,10,-32768", "--std", "32767,0"])
    assert (args.c, args.std) == ([100, 10, -32768], [32767, 0])  # not sorted
    defaults = census_parser().parse_args([])
    assert states_from(defaults).tolist() == list(range(65536))
    assert (defaults.c, defaults.std, defaults.learn_steps, defaults.frozen_steps) == (
        100,
        200,
        [1000, 2000],
        100,
    )  # Appendix A's session


@pytest.mark.parametrize(
    "argv", [["plot", "weights", "--count", "4"], ["plot", "learning", "--workers", "2"]]
)
def test_a_plot_of_one_run_takes_no_census_options(argv, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(argv)
    assert exit_info.value.code == 2
    assert "unrecognized arguments" in capsys.readouterr().err


def test_plot_census_samples_every_20_steps_by_default():
    assert plot_parser().parse_args(["census"]).curve_every == 20


def test_plot_makes_nested_folders_and_writes_again(matplotlib, tmp_path, capsys):
    out = tmp_path / "a" / "b"
    for _ in range(2):
        assert main(PLOT + ["--out", str(out)]) == 0
        assert capsys.readouterr().out == f"wrote {out / 'weights-45974.png'}\n"  # each path
    assert [p.name for p in out.iterdir()] == ["weights-45974.png"]


@pytest.mark.parametrize("command", [["census"], ["sweep", "--c", "10", "--std", "20"]])
def test_census_and_sweep_make_the_folder_and_print_the_path(command, tmp_path, capsys):
    path = tmp_path / "new" / "out.json"
    assert main(command + ["--json", str(path)] + QUICK) == 0
    assert capsys.readouterr().out.splitlines()[-1] == f"wrote {path}"
    assert path.is_file()


def test_json_to_stdout_prints_no_path(capsys):
    assert main(["census", "--json"] + QUICK) == 0
    assert json.loads(capsys.readouterr().out)["runs"] == 4
