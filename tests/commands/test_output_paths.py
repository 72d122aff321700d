"""Every output path is checked before the work: folders made, a target a
write would refuse (read-only, a FIFO, a folder) refused in one line, status 2,
nothing run; every path written is told as `wrote PATH`."""

import json
import os
import stat

import pytest

from asn.commands import main
from asn.commands.jobs import JobError, check_output

CENSUS = ["census", "--count", "4", "--learn-steps", "5", "--frozen-steps", "8", "--no-progress"]
POLE = ["experiment", "pole", "--runs", "1", "--trials", "2", "--cap", "50", "--learner", "random"]
POLE += ["--task", "bsa83", "--arithmetic", "float", "--workers", "1", "--no-progress"]


def read_only(path):
    path.write_text("kept")
    path.chmod(stat.S_IRUSR)
    return "it is read-only"


def fifo(path):
    os.mkfifo(path)
    return "it is not a regular file"


def folder(path):
    path.mkdir()
    return "it is a folder"


@pytest.mark.parametrize("make", [read_only, fifo, folder], ids=["read-only", "fifo", "folder"])
def test_a_target_a_write_refuses_is_refused_before_the_work(tmp_path, make):
    path = tmp_path / "out.json"
    reason = make(path)
    with pytest.raises(JobError) as info:
        check_output(path)
    assert (str(info.value), info.value.status) == (f"cannot write {path}: {reason}", 2)


@pytest.mark.parametrize("make", [read_only, fifo], ids=["read-only", "fifo"])
def test_census_with_such_a_json_runs_nothing(tmp_path, capsys, make):
    path = tmp_path / "ro.json"
    reason = make(path)
    assert main(CENSUS + ["--json", str(path)]) == 2
    out, err = capsys.readouterr()
    assert (out, err) == ("", f"asn census: cannot write {path}: {reason}\n")


def test_an_unwritable_folder_is_refused(tmp_path, monkeypatch):
    real = os.access
    monkeypatch.setattr(
        os, "access", lambda p, mode: False if str(p) == str(tmp_path) else real(p, mode)
    )
    with pytest.raises(JobError, match=f"the folder {tmp_path} is not writable"):
        check_output(tmp_path / "x.json")


def test_the_folder_of_an_output_is_made(tmp_path):
    target = check_output(tmp_path / "a" / "b" / "x.json")
    assert target == tmp_path / "a" / "b" / "x.json" and target.parent.is_dir()


def test_pole_writes_its_json_into_a_folder_not_made_yet_and_says_so(tmp_path, capsys):
    path = tmp_path / "figs" / "pole" / "pole.json"
    assert main(POLE + ["--json", str(path)]) == 0
    out = capsys.readouterr().out
    assert out.endswith(f"\nwrote {path}\n")
    assert json.loads(path.read_text())


def test_pole_refuses_its_json_target_before_it_runs(tmp_path, capsys):
    path = tmp_path / "pole.json"
    fifo(path)
    assert main(POLE + ["--json", str(path)]) == 2
    out, err = capsys.readouterr()
    assert (out, err) == (
        "",
        f"asn experiment pole: cannot write {path}: it is not a regular file\n",
    )


def test_gantry_refuses_its_json_target_before_it_runs(tmp_path, capsys):
    path = tmp_path / "g.json"
    fifo(path)
    assert main(["experiment", "gantry", "--count", "1", "--json", str(path)]) == 2
    out, err = capsys.readouterr()
    assert (out, err) == (
        "",
        f"asn experiment gantry: cannot write {path}: it is not a regular file\n",
    )


def test_an_experiments_refused_json_is_its_exit_status(tmp_path, capsys):
    path = tmp_path / "a.json"
    fifo(path)
    assert main(["experiment", "arithmetic", "--count", "1", "--json", str(path)]) == 2
    assert capsys.readouterr().err == (
        f"asn experiment arithmetic: cannot write {path}: it is not a regular file\n"
    )


@pytest.mark.parametrize(
    "argv, name",
    [(POLE, "pole.png"), (["experiment", "gantry", "--count", "1"], "gantry-trajectory.png")],
    ids=["pole", "gantry"],
)
def test_a_figure_a_write_would_refuse_is_refused_before_the_run(tmp_path, capsys, argv, name):
    pytest.importorskip("matplotlib")
    fifo(tmp_path / name)
    assert main(argv + ["--plot", str(tmp_path)]) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.endswith(
        f": cannot write {tmp_path / name}: it is not a regular file\n"
    )


def test_pole_tells_its_figure_as_written(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    assert main(POLE + ["--plot", str(tmp_path / "figs")]) == 0
    assert capsys.readouterr().out.endswith(f"\nwrote {tmp_path / 'figs' / 'pole.png'}\n")
