"""Every firmware file compiles with mpy-cross; the steady state allocates nothing."""

import json
import os
import subprocess

import pytest

from helpers.firmware import FW, HEAP, MICROPYTHON, MPY_CROSS, compile_mpy, uses_native_code


@pytest.mark.parametrize("src", sorted(p.name for p in FW.glob("*.py")))
def test_mpy_cross_compiles(src, tmp_path):
    if MPY_CROSS is None:
        pytest.skip("mpy-cross not installed")
    arch = ["-march=host"] if uses_native_code(FW / src) else []
    p = subprocess.run([MPY_CROSS, *arch, "-o", str(tmp_path / "x.mpy"), str(FW / src)], capture_output=True)
    assert p.returncode == 0, p.stderr.decode()


@pytest.mark.parametrize("march", ["armv6m", "xtensawin"])  # RP2040, ESP32-S3
def test_cross_compiles_for_the_boards_viper_included(march, tmp_path):
    if MPY_CROSS is None:
        pytest.skip("mpy-cross not installed")
    out = compile_mpy(sorted(FW.glob("*.py")), tmp_path, MPY_CROSS, march)
    assert {p.name for p in out if p.suffix == ".py"} == {"main.py", "boot.py"}
    viper = (tmp_path / "crc_viper.mpy").read_bytes()
    # .mpy header: magic "M", version 6, then flags whose bits 2.. hold the native arch (py/persistentcode.h)
    arch = {"armv6m": 4, "xtensawin": 10}[march]
    assert viper[0] == ord("M") and viper[1] == 6 and viper[2] >> 2 == arch


def bench(mpy_dir, cfg, tmp_path, cycles=1000):
    (tmp_path / "cfg.json").write_text(json.dumps(cfg))
    p = subprocess.run(
        [MICROPYTHON, "-X", "heapsize=" + HEAP, "-m", "bench_mp", str(tmp_path / "cfg.json"), str(cycles)],
        capture_output=True,
        env=dict(os.environ, MICROPYPATH=str(mpy_dir)),
        timeout=120,
    )
    assert p.returncode == 0, p.stderr.decode() + p.stdout.decode()
    return json.loads(p.stdout)


def test_no_allocation_in_steady_state(mpy_dir, tmp_path):
    cfg = json.loads((FW / "config.json").read_text())
    cfg["filter"] = 8
    cfg["vboard"] = {"fields": {str(i): [100 * i, -50 * i, 30000] for i in range(20)}}
    r = bench(mpy_dir, cfg, tmp_path)
    assert r["alloc_bytes"] == 0
    # bus: the topology minimum (mux write per channel per phase, one SM + one RM each), plus the temperature
    # every 100 cycles (temp_every: RM XYZT reads 2 bytes more, 18 clocks a sensor), plus the one sensor re-timed
    # every 1,000 cycles (remeasure_every): a mux write and NOP polls
    least = 2 * 5 * 20 + 20 * 39 + 20 * 93
    temp = 20 * 18 * 10  # in 1,000 cycles
    assert (least * 1000 + temp) / 1000 < r["clocks_per_cycle"] <= least * 1.001 + temp / 1000
    r = bench(mpy_dir, dict(cfg, remeasure_every=0), tmp_path)
    assert r["alloc_bytes"] == 0 and r["clocks_per_cycle"] == (least * 1000 + temp) / 1000
    r = bench(mpy_dir, dict(cfg, remeasure_every=0, temp_every=0), tmp_path)
    assert r["alloc_bytes"] == 0 and r["clocks_per_cycle"] == least


def test_no_allocation_with_a_missing_sensor(mpy_dir, tmp_path):
    cfg = json.loads((FW / "config.json").read_text())
    cfg["retry_every"] = 7
    cfg["vboard"] = {"absent": [4]}
    r = bench(mpy_dir, cfg, tmp_path, cycles=700)
    # Only the probes allocate: each NACK raises an OSError (exception object + traceback, on a
    # board too). 100 probes in 700 cycles; the other 600 cycles must add nothing.
    probes = 700 // 7
    assert 0 < r["alloc_bytes"] <= 512 * probes
    r2 = bench(mpy_dir, dict(cfg, retry_every=100000), tmp_path, cycles=700)
    assert r2["alloc_bytes"] == 0  # a missing sensor between probes costs nothing
