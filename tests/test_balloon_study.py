"""scripts/balloon_study.py refuses bad input with one line naming the option
(its runs are measured by tests/test_ur10_experiments.py and
tests/test_calibration.py, not repeated here)."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("args, message", [
    (["--seeds", "0"], "error: --seeds: must be in [1, 50] (got 0)"),
    (["--seeds", "x"], "error: argument --seeds: invalid int value: 'x'"),
])
def test_bad_seeds_exit_2_with_one_line(args, message):
    proc = subprocess.run([sys.executable, str(ROOT / "scripts" / "balloon_study.py"), *args],
                          capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.strip().splitlines() == [message]
