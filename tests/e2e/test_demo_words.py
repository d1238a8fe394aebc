"""What `magloc demo` says (issue 21): the chips' configuration once in words, the rate by the board's
clock (a short run said 273 Hz on a 140.8 Hz board), and the cycles without a pose by cause.

The demo's board is charged with a Pico's computing time: at most the bus-limited 140.8 cycles/s
of the built-in layout (docs/simulation.md), whatever the host's load.
"""

from __future__ import annotations

import re
import subprocess
import sys

import pytest

from magloc.device.firmware import find_tool


def test_a_short_demo_in_words(tmp_path):
    if find_tool("micropython") is None or find_tool("mpy-cross") is None:
        pytest.skip("micropython / mpy-cross not installed")
    p = subprocess.run(
        [sys.executable, "-m", "magloc", "demo", "--seconds", "3", "--out", str(tmp_path / "out"), "--every", "10"],
        capture_output=True,
        text=True,
        timeout=180,
    )
    out = p.stdout + p.stderr
    assert p.returncode == 0, out
    assert "board event CHIP" not in out  # the registers only with -v
    configured = re.findall(r"20 sensors configured: GAIN_SEL 7, RES 0/0/0, OSR 0, DIG_FILT 2, HALLCONF 0xC", out)
    assert len(configured) == 1, out
    m = re.search(r"summary: (\d+) cycles in [\d.]+ s \(([\d.]+) Hz by the board's clock\)", out)
    assert m, out
    assert 0 < float(m.group(2)) <= 140.9
    # every solved cycle without a pose is counted by its cause, in words (the first W − 1 = 3 after the
    # start are filling, unless the solver skipped them)
    solved, converged = map(int, re.search(r"solved (\d+) \((\d+) converged\)", out).groups())
    if converged < solved:
        causes = re.search(r"no pose in (\d+) of (\d+) solved cycles: (.*)", out)
        assert causes and int(causes.group(1)) == solved - converged, out
        counted = sum(int(n) for n in re.findall(r"(?:^|, )(\d+) [a-z]", causes.group(3)))
        assert counted == solved - converged, causes.group(3)
