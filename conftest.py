"""Collection of the package's doctests: a module whose extra is not installed is skipped.

`pip install -e '.[test]'` installs no extra, and `python3 -m pytest` must
still collect and pass; the tests that need an extra skip themselves
(pytest.importorskip), and the modules here are left out of the doctest
collection, since importing them needs the extra. And `-n N` spreads the
tests by work stealing (pytest_cmdline_main below).
"""

import importlib.util

import pytest

NEEDS = {
    "gymnasium": ["src/asn/gym"],
}
"""Each extra's package, and the source paths that import it at module level."""

collect_ignore = [
    path
    for package, paths in NEEDS.items()
    if importlib.util.find_spec(package) is None
    for path in paths
]


@pytest.hookimpl(tryfirst=True)
def pytest_cmdline_main(config):
    """`-n N` without `--dist`: pytest-xdist's work stealing, not its default `load`.

    `load` hands each worker a run of consecutive tests to begin with (six of
    the 48 slow ones: the four quarters of the census mirror and the two
    whole-census tests all to one worker); with work stealing an idle worker
    takes half of what another has left. A `--dist` given is kept.
    """
    option = config.option
    if getattr(option, "numprocesses", None) and option.dist == "no" and not option.distload:
        option.dist = "worksteal"
