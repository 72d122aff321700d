"""The build's compiled parts: the pole experiment's kernel, asn.pole._kernel,
the 1982 program's step, asn.cells._step1982, and the general lanes' step,
asn.batch._general.

Everything else is in pyproject.toml.  Every extension is optional: where no
C compiler is there, the build goes on without them and the numpy lanes run
(asn.pole.kernel.load(), asn.cells.compiled.load() and
asn.batch.compiled.load() are then None).

The pole kernel: floating-point contraction stays off, so the C rounds as
numpy does and the trial lengths are equal (tests hold them so).

The step: integer cells only, built -O3 so that its loop over the machines
vectorises; never for the build machine's CPU (no -march=native).  The
source holds the loop for several instruction sets (baseline, AVX2,
AVX-512) and picks at run time the widest the CPU has (asn.cells.compiled).

The general step: the same, with float64 cells too; -ffp-contract=off keeps
each multiply and add rounded apart, as numpy rounds them, so the float
lanes' figures are equal bit for bit (tests hold them so).
"""

import sys

from setuptools import Extension, setup

if sys.platform == "win32":
    FLAGS = ["/O2", "/fp:precise"]
    STEP_FLAGS = ["/O2"]
    LIBRARIES = []
else:
    FLAGS = ["-O2", "-ffp-contract=off"]
    STEP_FLAGS = ["-O3", "-ffp-contract=off"]
    LIBRARIES = ["m"]

setup(
    ext_modules=[
        Extension(
            "asn.pole._kernel",
            sources=["src/asn/pole/_kernel.c"],
            extra_compile_args=FLAGS,
            libraries=LIBRARIES,
            optional=True,
        ),
        Extension(
            "asn.cells._step1982",
            sources=["src/asn/cells/_step1982.c"],
            extra_compile_args=STEP_FLAGS,
            optional=True,
        ),
        Extension(
            "asn.batch._general",
            sources=["src/asn/batch/_general.c"],
            extra_compile_args=STEP_FLAGS,
            optional=True,
        ),
    ]
)
