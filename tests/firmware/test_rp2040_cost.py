"""The virtual board's CPU cost model reproduces the last emulated-RP2040 run (magloc/vboard/rp2040_figures.py).

The factor was measured from that run (benchmarks/firmware.py --uf2 --bootrom --write-figures): one factor for
SM/RM and burst mode, so the two cycles are a check of the model, not a restatement of it. 20 %: the figures'
tolerance (the host is shared and its speed is taken from a reference loop, emu.reference_us). CI cannot run
the emulated RP2040 (its images are never in the repository); this is what carries its result.
"""

import json
import os
import subprocess

import pytest

from helpers.firmware import FW, HEAP, MICROPYTHON
from magloc.vboard.mp import emu
from magloc.vboard.rp2040_figures import FIGURES

pytestmark = pytest.mark.slow


def bench(mpy_dir, tmp_path, burst, cpu):
    cfg = json.loads((FW / "config.json").read_text())
    cfg["filter"] = 8  # as benchmarks/firmware.py config()
    cfg["mlx"]["burst"] = burst
    cfg["vboard"] = {"fields": {str(i): [40000 - 3000 * i, -2500 * i, 45000] for i in range(20)}}
    (tmp_path / "cfg.json").write_text(json.dumps(cfg))
    extra = [repr(float(cpu[0])), str(cpu[1])] if cpu else []
    p = subprocess.run(
        [MICROPYTHON, "-X", "heapsize=" + HEAP, "-m", "bench_mp", str(tmp_path / "cfg.json"), "300", *extra],
        capture_output=True,
        env=dict(os.environ, MICROPYPATH=str(mpy_dir)),
        timeout=300,
    )
    assert p.returncode == 0, p.stderr.decode()
    return json.loads(p.stdout)


@pytest.mark.parametrize("mode", ["smrm", "burst"])
def test_cost_model_agrees_with_the_emulated_rp2040(mpy_dir, tmp_path, mode):
    fig = FIGURES["modes"][mode]
    # The model charges host time: a run while the shared host is busy with other work is slowed through and
    # through (its reference loop, timed apart, is not). The median of three runs, as benchmarks/firmware.py.
    runs = [bench(mpy_dir, tmp_path, mode == "burst", (FIGURES["factor"], FIGURES["reference_us"])) for _ in range(3)]
    for r in runs:
        assert r["alloc_bytes"] == 0  # the model's own bookkeeping allocates nothing either
        assert r["cpu_milli"] > 0 and r["cpu_host_us_median"] > 0
    cycle = sorted(r["virtual_us_median"] for r in runs)[1]
    assert 0.8 <= cycle / fig["cycle_us"] <= 1.2, ([r["virtual_us_median"] for r in runs], fig)


def test_without_the_model_the_clock_counts_the_bus_only(mpy_dir, tmp_path):
    # the same run with the model off: the bus-limited cycle the README stated before, 7,100 us
    r = bench(mpy_dir, tmp_path, False, None)
    assert r["cpu_milli"] == 0 and r["cpu_host_us_per_cycle"] == 0
    assert r["virtual_us_median"] == 7100


def test_the_figures_are_a_measured_run():
    assert FIGURES["factor"] > 1 and FIGURES["reference_us"] > 0
    for m in ("smrm", "burst"):
        f = FIGURES["modes"][m]
        assert f["cycle_us"] > f["bus_us"] > 0
        assert FIGURES["host_cpu_us"][m] > 0
    assert "--write-figures" in FIGURES["command"]


def test_charged_time_skips_a_host_pause():
    # a span longer than the firmware ever takes between two hardware calls is the host, not charged
    c = emu.VirtualClock()
    c.set_cpu(10.0)
    c._mark -= 10 * emu._CPU_GAP_US
    before = c.us
    c.enter()
    assert c.us == before and c.cpu_host_us == 0
