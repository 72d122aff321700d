"""The suite's own settings: under `-n N` without `--dist`, work stealing.

The root conftest.py's pytest_cmdline_main, on an option table as
pytest-xdist leaves it parsed: only `-n` with no distribution mode named
changes, and a run without xdist (no `numprocesses`) is left alone.
"""

import importlib.util
from pathlib import Path
from types import SimpleNamespace

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _root_conftest():
    path = ROOT / "conftest.py"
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


def test_the_hook_runs_before_xdist_s_own(request):
    """As pytest wired it here: xdist's own hook would make `-n` without
    `--dist` its `load` first (pluggy calls the last of the list first)."""
    manager = request.config.pluginmanager
    if not manager.has_plugin("xdist"):
        pytest.skip("pytest-xdist is not installed or not enabled")
    impls = manager.hook.pytest_cmdline_main.get_hookimpls()
    files = [Path(getattr(impl.plugin, "__file__", "") or ".").resolve() for impl in impls]
    ours = files.index(ROOT / "conftest.py")
    assert ours > [impl.plugin_name for impl in impls].index("xdist")
