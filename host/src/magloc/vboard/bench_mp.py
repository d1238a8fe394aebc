"""Firmware benchmark body, run under MicroPython: the unix port (64-bit) or the WebAssembly port
(32-bit, tools/mp32.mjs); benchmarks/firmware.py, tests/firmware/test_build.py and test_mp32.py.
Heap bytes per steady-state cycle, bus clocks per cycle, virtual and interpreter time per cycle, RMs
that found no data (retried). Prints one JSON line.

    MICROPYPATH=<dir with firmware + vboard .mpy> micropython -X heapsize=320k -m bench_mp CFG.json CYCLES
    node tools/mp32.mjs --dir <that dir> <that dir>/bench_mp.py CFG.json CYCLES

The count is the firmware's own: the emulator allocates nothing on the steady-state path, and
``emu_alloc_bytes`` proves it in the same run by driving the same emulated bus with the same
transactions (mux select per channel, SM, wait, RM per sensor) from preallocated buffers, no firmware.
"""

import gc
import json
import sys
import time

import app as appmod
import crc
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


def _pass(bus, sensors, masks, cmd, buf):
    ch = -1
    for s in sensors:
        if s[2] != ch:
            ch = s[2]
            bus.writeto(s[1], masks[ch])
        bus.readfrom_mem_into(s[3], cmd, buf)


def emulator_alone(bus, clock, sensors, cycles, wait_us):
    """Heap bytes of ``cycles`` firmware-like cycles of bus traffic with no firmware code."""
    b1 = bytearray(1)
    b7 = bytearray(7)
    masks = [bytes((1 << c,)) for c in range(8)]
    gc.collect()
    gc.disable()
    m0 = gc.mem_alloc()
    for _ in range(cycles):
        _pass(bus, sensors, masks, 0x3E, b1)  # SM pass
        clock.sleep_us(wait_us)
        _pass(bus, sensors, masks, 0x4E, b7)  # RM pass
    m1 = gc.mem_alloc()
    gc.enable()
    return m1 - m0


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
    late0 = a.scanner.late
    dmin = dmax = -1
    for _ in range(cycles):
        a.step()
        d = a.scanner.dur_us
        if dmin < 0 or d < dmin:
            dmin = d
        if d > dmax:
            dmax = d
    w1 = time.ticks_us()
    v1 = clock.ticks_us()
    m1 = gc.mem_alloc()
    c1 = bus.clocks
    x1 = bus.xfers
    gc.enable()
    healthy = [s for s in a.cfg["sensors"] if holder["b"].chips[s[0]].present]
    emu_alloc = emulator_alone(bus, clock, healthy, cycles // 10, a.scanner.wait_us)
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
        "emu_alloc_bytes": emu_alloc,
        "emu_cycles": cycles // 10,
        "late_rms": a.scanner.late - late0,
        "dur_us_min": dmin,
        "dur_us_max": dmax,
        "wait_us": a.scanner.wait_us,
        "tconv_meas_us": a.scanner.tconv_meas,
        "burst": a.scanner.burst,
        "maxsize_31": sys.maxsize == 2**31 - 1,
        "crc": crc.IMPL,
        "clocks_per_cycle": ((c1 - c0) & 0x3FFFFFFF) / cycles,
        "xfers_per_cycle": ((x1 - x0) & 0x3FFFFFFF) / cycles,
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
