"""Firmware benchmark body, run under the micropython unix port (benchmarks/firmware.py,
tests/firmware/test_alloc.py): heap bytes per steady-state cycle, bus clocks per cycle,
interpreter time per cycle. Prints one JSON line.

    MICROPYPATH=<dir with firmware + vboard .mpy> micropython -X heapsize=160k -m bench_mp CFG.json CYCLES
"""

import gc
import json
import sys
import time

import app as appmod
import emu


class NullPort:
    """Always writable, discards output, no input: isolates the firmware's own cost."""

    def __init__(self):
        self.bytes_out = 0

    def writable(self):
        return True

    def write(self, mv):
        self.bytes_out += len(mv)

    def read_byte(self):
        return -1


def main(cfg_path, cycles):
    with open(cfg_path) as f:
        cfg = json.load(f)
    clock = emu.VirtualClock()
    holder = {}

    def make_bus(c):
        b = emu.Board(c, clock)
        holder["b"] = b
        return b.bus

    port = NullPort()
    a = appmod.App(port, clock, make_bus, cfg, "bench")
    a.setup()
    bus = holder["b"].bus
    for _ in range(50):  # warm up: caches (memoryview slices) are made in the first cycles
        a.step()
    gc.collect()
    gc.disable()
    m0 = gc.mem_alloc()
    c0 = bus.clocks
    x0 = bus.xfers
    v0 = clock.ticks_us()
    w0 = time.ticks_us()
    for _ in range(cycles):
        a.step()
    w1 = time.ticks_us()
    v1 = clock.ticks_us()
    m1 = gc.mem_alloc()
    gc.enable()
    # Reference workload in the same interpreter and run (integer arithmetic and buffer writes, like
    # the scan loop's), so the cycle time can be given relative to this machine's speed right now.
    buf = bytearray(256)
    acc = 1
    r0 = time.ticks_us()
    for i in range(20000):
        acc = (acc * 31 + i) & 0xFFFF
        buf[i & 255] = acc & 0xFF
    r1 = time.ticks_us()
    out = {
        "cycles": cycles,
        "alloc_bytes": m1 - m0,
        "clocks_per_cycle": (bus.clocks - c0) / cycles,
        "xfers_per_cycle": (bus.xfers - x0) / cycles,
        "virtual_us_per_cycle": clock.ticks_diff(v1, v0) / cycles,
        "wall_us_per_cycle": time.ticks_diff(w1, w0) / cycles,
        "reference_us": time.ticks_diff(r1, r0),
        "freq": cfg["i2c"]["freq"],
        "n": len(cfg["sensors"]),
        "channels": len(set([(s.get("mux", 0), s.get("channel", 0)) for s in cfg["sensors"]])),
        "tconv_us": a.scanner.tconv,
        "bytes_out": port.bytes_out,
    }
    print(json.dumps(out))


main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 1000)
