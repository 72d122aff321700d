"""Each command's docs page names every option its --help lists."""

import re
from pathlib import Path

import pytest

from asn.commands import main

DOCS = Path(__file__).resolve().parents[2] / "docs"

PAGES = [
    ([], "SHELL.md"),
    (["replay"], "CHECKING.md"),
    (["census"], "BATCH.md"),
    (["sweep"], "BATCH.md"),
    (["plot", "trajectory"], "BATCH.md"),
    (["plot", "learning"], "BATCH.md"),
    (["plot", "weights"], "BATCH.md"),
    (["plot", "census"], "BATCH.md"),
    (["plant", "serve"], "PLANTS.md"),
    (["report"], "EXPERIMENTS.md"),
    (["experiment", "pole"], "POLE.md"),
    (["experiment", "gantry"], "PLANTS.md"),
    *[
        (["experiment", name], "EXPERIMENTS.md")
        for name in ("goal", "actuator", "representation", "arithmetic", "critic", "layers")
    ],
]


def options(argv, capsys):
    try:
        assert main(argv + ["--help"]) == 0  # `asn --help` returns, argparse's help exits
    except SystemExit as done:
        assert done.code == 0
    text = capsys.readouterr().out
    return sorted(set(re.findall(r"(?<![\w-])--[a-z][a-z-]*", text)) - {"--help"})


@pytest.mark.parametrize("argv, page", PAGES, ids=[" ".join(a) or "asn" for a, _ in PAGES])
def test_the_page_names_every_option(argv, page, capsys):
    text = (DOCS / page).read_text()
    missing = [o for o in options(argv, capsys) if not re.search(rf"`[^`]*{o}\b", text)]
    assert missing == []
