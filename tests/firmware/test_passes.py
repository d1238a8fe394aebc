"""The scan passes' viper code (scan_viper.py) does what its Python reference (passes.py, wire.py) does."""

import json
import os
import subprocess
from pathlib import Path

import pytest

from helpers.firmware import FW, MICROPYTHON

HERE = Path(__file__).resolve().parent


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_viper_passes_match_the_python_reference(seed):
    # Random plans, answers at and near the rails, filter windows 1..64, burst on and off, the sums
    # negative (ptr32 loads are zero-extended on this 64-bit port: the viper code sign-extends them).
    if MICROPYTHON is None:
        pytest.skip("the micropython unix port is not installed")
    p = subprocess.run(
        [MICROPYTHON, "-X", "heapsize=4m", str(HERE / "mp_passes_check.py"), str(seed), "150"],
        capture_output=True,
        text=True,
        env=dict(os.environ, MICROPYPATH=str(FW)),
        timeout=300,
    )
    assert p.returncode == 0, p.stderr
    r = json.loads(p.stdout.strip().splitlines()[-1])
    assert r["rounds"] == 150
    assert r["mismatches"] == 0, r["first"]
