"""Every script in benchmarks/ runs to the end at its smallest size and prints its figures.

Nothing else runs the benchmarks, so without this a benchmark can break unnoticed (case (c) of
calibration.py raised a TypeError on main for a while). Each runs as a subprocess, as a user runs it;
the test asserts exit status 0 and that the ratio / goal lines carry a value. Speed is never asserted:
the figures depend on the machine and its load.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from magloc.live.priority import why_not_real_time

pytestmark = pytest.mark.slow

BENCH = Path(__file__).resolve().parents[1] / "benchmarks"
NUM = r"-?\d[\d,]*(?:\.\d+)?"

# script, arguments (its smallest sizes), patterns its output must contain.
CASES = {
    "calibration-a": (
        "calibration.py",
        ["--only", "a"],
        [rf"median {NUM} mm, p90 {NUM} mm, gross \d+ of \d+", rf"{NUM} s = {NUM}× the 60 s goal", r"verdict: "],
    ),
    "calibration-b": ("calibration.py", ["--only", "b"], [r"verdict: (OK|MISSED)"]),
    "calibration-c": ("calibration.py", ["--only", "c"], [rf"RMS error {NUM} mm = {NUM}× the bound"]),
    "decode": (
        "decode.py",
        ["--frames", "2000", "--repeat", "1"],
        [rf"ratio full/baseline: {NUM}x\s+goal <= 3x", rf"{NUM} frames/s"],
    ),
    "faults": (
        "faults.py",
        ["--seconds", "1", "--slow-seconds", "2"],
        [
            r"\| killed board \(reboot\) \| exit 0",
            r"\| SIGINT \(Ctrl-C\) \| exit 0",
            r"\d+ cycles = summary, 0 torn records",
            # From 2 s the run is too short for the RSS slope (taken from 8 s): nan is printed then.
            r"RSS growth (nan|-?\d+(\.\d+)?) KB/s",
            # issue 21's rows: each says what the user saw
            r"\| board left at the REPL \(run --seconds 4\) \| exit 0, .*MicroPython REPL: a soft reset",
            r"\| --record /dev/full \| exit 1, .*disk full",
            r"\| special files as --out .* the FIFO is still a FIFO: True",
            r"\| negative option values .* \| exit 0 \|",
        ],
    ),
    "finite": (
        "finite.py",
        ["--frames", "40", "--reps", "2", "--blocks", "2", "--block", "5"],
        [
            rf"model = cylinder: RMS error {NUM} mm = {NUM}× the bound",
            rf"cylinder / dipole: median {NUM}×, p90 {NUM}× \(goal ≤ 3×\)",
            rf"cuboid / dipole: median {NUM}×, p90 {NUM}× \(goal ≤ 3×\)",
        ],
    ),
    "firmware": (
        "firmware.py",
        ["--cycles", "200"],
        [
            rf"smrm : 64-bit {NUM} B",
            rf"cycle {NUM} us = {NUM} Hz, ratio {NUM}x; bus {NUM} us, ratio {NUM}x",
            r"headroom \d+ B",
            rf"ratio {NUM} reference loops per cycle",
            # without --uf2 / --bootrom the emulated RP2040 skips, saying why; the cost model always runs
            r"RP2040 \(emulated\): skipped: it needs --uf2",
            rf"smrm : RP2040 \(cost model\): cycle {NUM} us = {NUM} Hz, ratio {NUM} of the bus-limited rate",
            rf"burst: RP2040 \(cost model\): cycle {NUM} us = {NUM} Hz, ratio {NUM} of the bus-limited rate",
        ],
    ),
    "multi": (
        "multi.py",
        ["--quick"],
        [
            rf"ratio {NUM}\s+\(goal <= 1.1\)",
            r"identity swaps against the truth \d+ \(goal 0\)",
            r"goals: K = 2 p99 <= 2 x the single-magnet figure",
        ],
    ),
    "pipeline": (
        "pipeline.py",
        ["--seconds", "2", "--rounds", "1", "--view-seconds", "1", "--magnets", "2", "--view-modes", "reader,chromium"],
        [
            rf"p99 {NUM} ms = {NUM}% of the period, {NUM}% of the bus-only cycle \(goal <= 25 %\)",
            rf"solve\s+{NUM}\s+{NUM} ms\s+{NUM}%\s+{NUM}%",
            rf"p99 two magnets / one = {NUM}x \(goal <= 2x\)",
            rf"p99 --wait spin / --wait sleep = {NUM}x",
            rf"p99 --wait hybrid / --wait sleep = {NUM}x",
            rf"CPU: the loop's process used {NUM}% of a core",
            rf"{NUM} cycles/s, {NUM}x real time",
            r"no view\s+median\s+" + NUM + r" ms \(1.00x\)",
            r"live view cost, this tree, spin, view server in the loop's process",
            # --priority auto, the default, as `magloc run`: spin stays normal; hybrid is raised where permitted
            r"priority auto \(as `magloc run`\): ",
            r"this tree, spin 1 magnet : .*\n(?:    .*\n)*?    priority: normal\n",
            r"this tree, hybrid 1 magnet : .*\n(?:    .*\n)*?    priority: "
            + ("normal" if why_not_real_time() else r"real-time \(SCHED_FIFO 10\)")
            + "\n",
        ],
    ),
    "realdata": (
        "realdata.py",
        ["--quick"],
        # with the recording beside the checkout its figures, else the reason it was skipped
        [rf"(held-out \(odd rows\): median {NUM} mm, p90 {NUM} mm|permatracks recording: skipped, .* is absent)"],
    ),
    "solve": (
        "solve.py",
        ["--quick"],
        [rf"speed-up\s+{NUM} x\s+\(goal >= 30\)", rf"RMS/CRLB\s+{NUM}", rf"median\s+{NUM} ms\s+p99\s+{NUM} ms"],
    ),
    "solve_stream": (
        "solve_stream.py",
        ["--rows", "1000", "--small", "500", "--chunk-rows", "200"],
        [rf"whole/stream peak RSS {NUM}x, stream/whole rows/s {NUM}x", r"poses identical on 500 rows: True"],
    ),
    "temperature": (
        "temperature.py",
        ["--frames", "100", "--warmup-cycles", "5000"],
        [
            rf"background\s+quad\s+{NUM} mm\s+{NUM} mm\s+{NUM}",
            rf"compensated\s+lin\s+{NUM} mm\s+{NUM} mm\s+{NUM}",
            rf"compensated \(fitted\)\s+quad\s+{NUM} mm\s+{NUM} mm\s+{NUM}",
            rf"thermal fit \(lin\) of a 5000-cycle no-magnet warm-up: .* left at 35 degC {NUM} uT RMS",
        ],
    ),
}


def test_every_benchmark_is_covered():
    scripts = {script for script, _, _ in CASES.values()}
    assert scripts == {p.name for p in BENCH.glob("*.py")}


@pytest.mark.parametrize("name", sorted(CASES))
def test_benchmark_runs(name, tmp_path):
    script, args, patterns = CASES[name]
    p = subprocess.run(
        [sys.executable, str(BENCH / script), *args],
        capture_output=True,
        text=True,
        timeout=600,
        cwd=tmp_path,
    )
    assert p.returncode == 0, (
        f"{script} {' '.join(args)} exited {p.returncode}:\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}"
    )
    missing = [pat for pat in patterns if not re.search(pat, p.stdout)]
    assert not missing, f"{script} printed none of {missing}:\n{p.stdout[-3000:]}"


def test_pipeline_at_real_time_priority_prints_its_ratio_or_says_why_not(tmp_path):
    """``--priority both``: each wait at normal and at real-time priority; where this user may not
    have real-time priority, a one-line reason and exit status 1 before any board starts."""
    args = ["--seconds", "2", "--rounds", "1", "--wait", "hybrid", "--priority", "both", "--no-view"]
    p = subprocess.run(
        [sys.executable, str(BENCH / "pipeline.py"), *args], capture_output=True, text=True, timeout=600, cwd=tmp_path
    )
    if why_not_real_time() is not None:
        assert p.returncode == 1 and "--priority both: real-time priority is not permitted" in p.stderr, p.stderr
        return
    assert p.returncode == 0, p.stderr[-3000:]
    for pat in (
        r"this tree, hybrid, real-time 1 magnet : .* p99 " + NUM + " ms",
        r"priority: real-time \(SCHED_FIFO 10\)",
        rf"p99 this tree, hybrid, real-time / normal priority = {NUM}x",
    ):
        assert re.search(pat, p.stdout), (pat, p.stdout[-3000:])
