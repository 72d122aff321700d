"""A command that needs an extra which is not installed: one line naming `pip install 'asn[...]'`.

Each row hides one package (as if it were not installed) and runs the
command that needs it; nothing runs and no traceback is printed.
"""

import sys

import numpy as np
import pytest

from asn.commands import main

ROWS = [
    (
        "matplotlib",
        ["plot", "weights"],
        "asn plot: matplotlib is not installed: pip install 'asn[plot]'",
        2,
    ),
    (
        "distributed",
        ["census", "--scheduler", "tcp://127.0.0.1:1", "--count", "2", "--no-progress"],
        "asn census: dask is not installed: pip install 'asn[dask]'",
        2,
    ),
    (
        "serial",
        ["--plant", "serial:/dev/ttyUSB9"],
        "asn: serial:/dev/ttyUSB9: serial ports need pyserial: pip install 'asn[serial]'",
        1,
    ),
    (
        "mujoco",
        ["plant", "serve", "--gantry"],
        "asn plant: the gantry needs MuJoCo: pip install 'asn[gantry]'",
        2,
    ),
]


def _hide(monkeypatch, package):
    for name in [n for n in sys.modules if n == package or n.startswith(package + ".")]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, package, None)


@pytest.mark.parametrize("package, argv, line, status", ROWS)
def test_the_line_names_the_extra(package, argv, line, status, monkeypatch, tmp_path, capsys):
    monkeypatch.chdir(tmp_path)
    _hide(monkeypatch, package)
    assert main(argv) == status
    out, err = capsys.readouterr()
    assert err == line + "\n" and out == ""
    assert list(tmp_path.iterdir()) == []  # nothing written


def test_the_plots_module_raises_an_import_error_naming_the_extra(monkeypatch):
    from asn import plots

    _hide(monkeypatch, "matplotlib")
    for figure in (plots.check_matplotlib, lambda: plots.weights_figure(np.zeros((3, 6)))):
        with pytest.raises(
            ImportError, match=r"^matplotlib is not installed: pip install 'asn\[plot\]'$"
        ):
            figure()
