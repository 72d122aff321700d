"""`asn census` gives its states' effective number beside their count."""

import json

import numpy as np

from asn.census import APPENDIX_A, census, spread_states
from asn.commands.census import effective_states
from asn.commands.census import main as census_main
from asn.experiments.measures import dependence


def test_the_effective_states_of_a_census_are_its_last_distance_s():
    session = APPENDIX_A.replace(learn_steps=(50, 400), frozen_steps=8)
    rnds = spread_states(2048)
    result = census(rnds, session=session, workers=1)
    got = effective_states(result)
    found = dependence(np.sqrt(result["payoff"][-1]), result["rnd"])
    assert got == {
        "learn_steps": 400,
        "n": 2048,
        "n_effective": round(found.n_effective, 1),
        "lags": found.lags,
    }
    assert got["n_effective"] < 0.8 * 2048  # neighbours 32 draws apart run alike


def test_the_census_prints_and_writes_its_effective_states(capsys):
    argv = ["--count", "64", "--learn-steps", "40", "--frozen-steps", "8", "--workers", "1"]
    assert census_main(argv + ["--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    effective = document["n_effective"]
    assert effective["n"] == 64 and 1 <= effective["n_effective"] <= 64
    assert census_main(argv) == 0
    first = capsys.readouterr().out.splitlines()[0]
    assert first.startswith(
        f"ASN census: 64 RND states ({effective['n_effective']:,.0f} effective), "
    )
