"""The core: the 1982 program and its options, scalar, knowing no terminal.

Blocks 300-319 of Appendix B as Python, on the cells floor below
(:mod:`asn.cells`: the one `*/` and `*E`, RANDOM, GAUSS, DIST, CLAMP;
blocks 302-303): the network (:mod:`~asn.core.network`,
:mod:`~asn.core.layers`: blocks 304-308), the plant interface and the
simulated arm (:mod:`~asn.core.plant`: blocks 313-314), the options beyond
1982 (:mod:`~asn.core.config`, :mod:`~asn.core.encoders`,
:mod:`~asn.core.actuators`, :mod:`~asn.core.evaluation`), the machine that
wires them as block 317's STEPS does (:mod:`~asn.core.machine`, with its
arithmetic chosen once in :mod:`~asn.core.arithmetic`, its Python views in
:mod:`~asn.core.views`, SAVE and RESTORE in :mod:`~asn.core.persistence`,
and its fused :mod:`~asn.core.fastpath`, tested equal), the printed formats
(:mod:`~asn.core.printing`: blocks 305, 306, 310, 311, 313, 317) and SAVE
files (:mod:`~asn.core.state`).
"""
