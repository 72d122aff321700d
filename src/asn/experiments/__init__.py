"""The experiments of "Beyond 1982": one library module per experiment.

Each module here runs its experiment through library calls (Machine, Batch,
the census's executors) and returns plain data; it prints nothing and parses
no arguments. Its command, `asn experiment NAME`, is the module of the same
name in :mod:`asn.commands.experiments`.

Each module NAME exports one :class:`Experiment`, ``EXPERIMENT``: what `asn
experiment` lists, what `asn report` runs, prints and draws, at which sizes.
:data:`asn.experiments.registry.EXPERIMENTS` holds them all, in the report's
order. Ports no FORTH word.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

__all__ = ["Experiment"]


def _runs_here() -> str:
    return ""


@dataclass(frozen=True)
class Experiment:
    """One experiment of "Beyond 1982", known once.

    `run(**sizes)` returns its JSON document (and takes `executor=` and
    `workers=` where it can run on a cluster); `table(document)` is the
    printed table; `figures` names the :mod:`asn.plots` function that draws
    its PNGs from the document (empty: none from the document alone);
    `defaults` are the sizes `asn report` runs it at, `quick` what --quick
    changes, each key a `--key` of its command; `available()` says why it
    cannot run here ("" when it can).
    """

    name: str
    title: str
    about: str
    run: Callable[..., dict]
    table: Callable[[dict], str]
    figures: str = ""
    defaults: Mapping[str, Any] = field(default_factory=dict)
    quick: Mapping[str, Any] = field(default_factory=dict)
    available: Callable[[], str] = _runs_here

    def sizes(self, quick: bool = False) -> dict[str, Any]:
        """The sizes it runs at: the defaults, with --quick's changes."""
        return {**self.defaults, **self.quick} if quick else dict(self.defaults)
