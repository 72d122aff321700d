"""The 1983 cart-pole: the plant the 1982 group took next.

Barto, Sutton and Anderson 1983: the cart-pole and its 162 boxes
(:mod:`~asn.pole.cartpole`), the associative search element
(:mod:`~asn.pole.ase`) and the adaptive critic element (:mod:`~asn.pole.ace`),
the same elements in 16-bit cells (:mod:`~asn.pole.fixed`), the baselines
(:mod:`~asn.pole.baselines`: Q-learning, random), the learners as batch
agents (:mod:`~asn.pole.agents`, the one table of them), the runs of many
trials as numpy lanes or one at a time (:mod:`~asn.pole.runs`), the compiled
kernel that runs each run in C (:mod:`~asn.pole.kernel`) and BSA83's
scoring (:mod:`~asn.pole.scoring`). No FORTH block.
"""
