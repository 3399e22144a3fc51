"""The compiled systems' build and import checks: the installed drake must be
the one the headers came from, the build names what is missing in one line."""

import os
import re
import subprocess
import sys
from pathlib import Path

from systems import compiled

ROOT = Path(__file__).resolve().parents[1]


def test_the_installed_drake_is_the_headers_one():
    assert compiled.drake_mismatch() is None
    assert compiled._native.DRAKE_HEADERS_VERSION == compiled.drake_version(
        compiled.HEADERS_VERSION)


def test_another_drake_is_refused_in_one_line_naming_both(tmp_path):
    other = tmp_path / "VERSION.TXT"
    other.write_text("1.52.0 0123456789abcdef0123456789abcdef01234567\n")
    refusal = compiled.drake_mismatch(installed=other)
    assert "\n" not in refusal
    assert "1.52.0 0123456789abcdef0123456789abcdef01234567" in refusal
    assert compiled.drake_version(compiled.HEADERS_VERSION) in refusal


def test_a_build_without_gpp_says_so_in_one_line(tmp_path):
    """setup.py with no compiler on PATH (the Python found by its full path)."""
    proc = subprocess.run([sys.executable, str(ROOT / "setup.py"), "build_ext",
                           "--build-temp", str(tmp_path)], cwd=ROOT, capture_output=True,
                          text=True, env={**os.environ, "PATH": str(tmp_path)})
    assert proc.returncode != 0
    assert proc.stderr.strip().splitlines()[-1] == (
        "setup.py: g++ is missing (the compiled systems are C++): apt-get install g++")


def test_the_module_carries_pydrakes_registry_id():
    """The extension shares pydrake's pybind11 type registry: its id, as
    pydrake's framework module carries it."""
    framework = next((Path(compiled.pydrake.__file__).parent / "systems").glob("framework*.so"))
    ids = set(re.findall(rb"__pybind11_internals_v\w+?__", framework.read_bytes()))
    native = Path(compiled._native.__file__).read_bytes()
    assert ids and all(i in native for i in ids)
