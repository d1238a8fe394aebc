"""Firmware benchmarks on the virtual board under the micropython unix port.

Prints (1) heap bytes allocated per steady-state cycle (gc.mem_alloc over 1,000 cycles; goal 0),
(2) I2C bus time per cycle from the emulator's bus accounting at 400 kHz, 20 sensors on
5 channels x 4 addresses, with its ratio to the topology minimum (goal <= 1.05x) and the
modeled cycle rate, (3) interpreter time per cycle on this host (a relative figure).

    .venv/bin/python benchmarks/firmware.py
"""

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from magloc.device.firmware import compile_mpy, find_tool, unix_port_sources

ROOT = Path(__file__).resolve().parents[1]
FW = ROOT / "firmware"
VB = ROOT / "host" / "src" / "magloc" / "vboard"
MP = find_tool("micropython")
MPYC = find_tool("mpy-cross")
CYCLES = 1000
# Interpreter time is given relative to a fixed reference loop run in the same interpreter and the
# same run (bench_mp.py), so the ratio is comparable across machines and loads: it catches regressions.


def main():
    if not MP or not MPYC:
        print("micropython / mpy-cross not found; install the test extras")
        return 1
    with tempfile.TemporaryDirectory() as d:
        compile_mpy(unix_port_sources(), Path(d), MPYC)
        cfg = json.loads((FW / "config.json").read_text())
        cfg["vboard"] = {"fields": {str(i): [1000 * i, -700 * i, 30000] for i in range(20)}}
        cp = os.path.join(d, "cfg.json")
        with open(cp, "w") as f:
            json.dump(cfg, f)
        p = subprocess.run(
            [MP, "-X", "heapsize=160k", "-m", "bench_mp", cp, str(CYCLES)],
            capture_output=True,
            text=True,
            env=dict(os.environ, MICROPYPATH=d),
            check=True,
        )
        r = json.loads(p.stdout)
    n, ch, freq = r["n"], r["channels"], r["freq"]
    # Topology minimum: per phase one mux write (S, addr, mask, P = 20 clocks) per channel;
    # SM + status = 39 clocks and RM XYZ = 93 clocks per sensor (hardware-facts §8).
    min_clocks = 2 * ch * 20 + n * (39 + 93)
    bus_us = r["clocks_per_cycle"] * 1e6 / freq
    min_us = min_clocks * 1e6 / freq
    cycle_us = r["virtual_us_per_cycle"]
    idle_us = cycle_us - bus_us  # waiting for the conversion beyond what the SM pass hides
    print(
        f"firmware benchmark: {n} sensors, {ch} channels, {freq // 1000} kHz, {CYCLES} cycles, micropython -X "
        "heapsize=160k"
    )
    print(
        f"(1) heap allocated per steady-state cycle: {r['alloc_bytes'] / CYCLES:.1f} B "
        f"(total {r['alloc_bytes']} B; baseline/goal 0 B)"
    )
    print(
        f"(2) I2C bus time per cycle: {bus_us:.1f} us ({r['clocks_per_cycle']:.0f} clocks, "
        f"{r['xfers_per_cycle']:.0f} transactions); topology minimum {min_us:.1f} us; "
        f"ratio {bus_us / min_us:.3f}x (goal <= 1.05x)"
    )
    print(
        f"    modeled cycle: {cycle_us:.0f} us = {1e6 / cycle_us:.1f} Hz (SM pass, wait for tconv {r['tconv_us']} us "
        f"from the first SM, RM pass): bus {bus_us:.0f} us + conversion wait {idle_us:.0f} us"
    )
    print(
        f"(3) interpreter time per cycle (unix port, this host): {r['wall_us_per_cycle']:.0f} us; "
        f"reference loop (20,000 iterations, same run) {r['reference_us']} us; "
        f"ratio {r['wall_us_per_cycle'] / r['reference_us']:.3f} reference loops per cycle"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
