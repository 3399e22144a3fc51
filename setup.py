"""The compiled parts of the package (everything else is in pyproject.toml):

* systems._cumulative, the cumulative estimator's per-sample arithmetic
  (systems/_native/cumulative.c), in C;
* systems._drake_systems, C++ Drake LeafSystems (systems/_native/*.h, one
  translation unit, drake_systems.cc, which takes the cumulative
  estimator's arithmetic from cumulative.c; their Python faces are in
  systems/compiled.py), built against the INSTALLED drake wheel's
  libdrake.so with the headers of systems/_native/third_party/, which must
  come from the same Drake commit. The wheel must be installed before this
  build and visible to it: `pip install --no-build-isolation -e .` (the
  Makefile's install), never a build environment's own copy, whose path the
  module's rpath would keep.

The flags keep IEEE double semantics those of Python's floats: no fused
multiply-adds (-ffp-contract=off), no reassociation (no -ffast-math), and
pow called in the C library at run time as Python calls it (-fno-builtin-pow:
not folded into a multiplication). pybind11's type registry id must be the
one pydrake's own modules carry (their compiler, standard library and C++
ABI tags), so that the C++ systems are pydrake's LeafSystems: it is read from
pydrake's framework module. A missing tool, header or wheel stops the build
with one line saying what is missing.
"""

import importlib.util
import re
import shutil
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup

HERE = Path(__file__).resolve().parent
NATIVE = Path("systems") / "_native"
THIRD_PARTY = NATIVE / "third_party"
IEEE_FLAGS = ["-ffp-contract=off", "-fno-fast-math", "-fno-builtin-pow"]


def refuse(message):
    """Stop the build with one line."""
    raise SystemExit(f"setup.py: {message}")


def installed_drake():
    """The installed pydrake's directory, found without importing it."""
    spec = importlib.util.find_spec("pydrake")
    if spec is None or not spec.submodule_search_locations:
        wanted = (HERE / THIRD_PARTY / "drake" / "VERSION.TXT").read_text().split()[0]
        refuse(f"the compiled systems link the installed drake wheel, and {sys.executable} "
               f"has none: pip install drake=={wanted}, then pip install "
               "--no-build-isolation -e .")
    return Path(list(spec.submodule_search_locations)[0])


def check_tools():
    if shutil.which("g++") is None:
        refuse("g++ is missing (the compiled systems are C++): apt-get install g++")
    if shutil.which("gcc") is None:
        refuse("gcc is missing: apt-get install gcc")
    include = Path(sysconfig.get_paths()["include"])
    if not (include / "Python.h").exists():
        refuse(f"the Python headers are missing ({include}/Python.h): "
               f"apt-get install python{sys.version_info[0]}.{sys.version_info[1]}-dev")


def check_version(pydrake):
    """The installed wheel must be the commit the headers came from."""
    headers = (HERE / THIRD_PARTY / "drake" / "VERSION.TXT").read_text().split()
    installed = (pydrake / "doc" / "drake" / "VERSION.TXT").read_text().split()
    if headers[:2] != installed[:2]:
        refuse(f"the installed drake is {' '.join(installed[:2])} but the headers in "
               f"{THIRD_PARTY} are {' '.join(headers[:2])}: install drake=={headers[0]} "
               "or refresh the headers (systems/_native/vendor.sh)")
    return " ".join(headers[:2])


def registry_defines(pydrake):
    """pybind11's registry id tags as pydrake's framework module carries them."""
    modules = sorted((pydrake / "systems").glob("framework*.so"))
    found = set()
    for module in modules:
        found.update(re.findall(rb"__pybind11_internals_v(\d+)_([a-z]+)_([a-z]+)_(cxxabi\d+)__",
                                module.read_bytes()))
    if len(found) != 1:
        refuse(f"no single pybind11 registry id in {pydrake}/systems/framework*.so "
               f"(found {len(found)})")
    version, compiler, stdlib, abi = (part.decode() for part in found.pop())
    return [("PYBIND11_INTERNALS_VERSION", version),
            ("PYBIND11_COMPILER_TYPE", f'"_{compiler}"'),
            ("PYBIND11_STDLIB", f'"_{stdlib}"'),
            ("PYBIND11_BUILD_ABI", f'"_{abi}"')]


def drake_systems():
    check_tools()
    pydrake = installed_drake()
    version = check_version(pydrake)
    lib = pydrake / "lib"
    includes = [THIRD_PARTY / "drake", THIRD_PARTY / "eigen", THIRD_PARTY / "fmt" / "include",
                THIRD_PARTY / "pybind11" / "include"]
    return Extension(
        "systems._drake_systems", [str(NATIVE / "drake_systems.cc")], language="c++",
        define_macros=registry_defines(pydrake) + [
            ("NDEBUG", None), ("DRAKE_HEADERS_VERSION", f'"{version}"')],
        extra_compile_args=["-std=c++23", "-O2", "-g0", "-fvisibility=hidden", *IEEE_FLAGS]
        + [f"-isystem{path}" for path in includes],
        library_dirs=[str(lib)], libraries=["drake"], runtime_library_dirs=[str(lib)],
        depends=[str(p) for p in NATIVE.glob("*.h")] + [str(NATIVE / "cumulative.c")],
        optional=False)


setup(ext_modules=[
    Extension("systems._cumulative", [str(NATIVE / "cumulative.c")],
              extra_compile_args=["-O2", *IEEE_FLAGS, "-fexcess-precision=standard"], libraries=["m"], optional=False),
    drake_systems()])
