"""The suite's own settings: under `-n N` without `--dist`, work stealing.

The root conftest.py's pytest_cmdline_main, on an option table as
pytest-xdist leaves it parsed: only `-n` with no distribution mode named
changes, and a run without xdist (no `numprocesses`) is left alone.
"""

import importlib.util
from pathlib import Path
from types import SimpleNamespace

import pytest


def _root_conftest():
    path = Path(__file__).resolve().parents[1] / "conftest.py"
    spec = importlib.util.spec_from_file_location("asn_root_conftest", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize(
    "given, dist",
    [
        ({"numprocesses": 2, "dist": "no", "distload": False}, "worksteal"),
        ({"numprocesses": "auto", "dist": "no", "distload": False}, "worksteal"),
        ({"numprocesses": 2, "dist": "load", "distload": False}, "load"),
        ({"numprocesses": 2, "dist": "loadfile", "distload": False}, "loadfile"),
        ({"numprocesses": 2, "dist": "no", "distload": True}, "no"),  # -d: xdist's load
        ({"numprocesses": 0, "dist": "no", "distload": False}, "no"),
        ({"numprocesses": None, "dist": "no", "distload": False}, "no"),
        ({"dist": "no"}, "no"),  # no xdist: no numprocesses, no distload
    ],
)
def test_n_without_dist_is_work_stealing(given, dist):
    config = SimpleNamespace(option=SimpleNamespace(**given))
    assert _root_conftest().pytest_cmdline_main(config) is None
    assert config.option.dist == dist
