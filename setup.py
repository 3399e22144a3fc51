"""The compiled part of the package (everything else is in pyproject.toml):
the cumulative estimator's per-sample arithmetic, systems/_native/cumulative.c.

The flags keep IEEE double semantics those of Python's floats: no fused
multiply-adds (-ffp-contract=off), no reassociation (no -ffast-math), and
pow called in the C library at run time as Python calls it (-fno-builtin-pow:
not folded into a multiplication). A compiler and the Python headers are
needed; a failed build fails the install.
"""

from setuptools import Extension, setup

setup(ext_modules=[Extension(
    "systems._cumulative", ["systems/_native/cumulative.c"],
    extra_compile_args=["-O2", "-ffp-contract=off", "-fno-fast-math", "-fno-builtin-pow",
                        "-fexcess-precision=standard"],
    libraries=["m"], optional=False)])
