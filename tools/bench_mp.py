"""Firmware benchmark body, run under MicroPython: the unix port (64-bit) or the WebAssembly port
(32-bit, tools/mp32.mjs); benchmarks/firmware.py, tests/firmware/test_build.py and test_mp32.py.
Heap bytes per steady-state cycle, bus clocks per cycle, virtual and interpreter time per cycle, RMs
that found no data (retried). Prints one JSON line.

    MICROPYPATH=<dir with firmware + vboard .mpy> micropython -X heapsize=320k -m bench_mp CFG.json CYCLES [F REF]
    node tools/mp32.mjs --dir <that dir> <that dir>/bench_mp.py CFG.json CYCLES

With F (and REF), the virtual clock charges the firmware's own time at F RP2040 µs per host µs (the CPU cost
model, emu.VirtualClock.set_cpu; REF: the reference workload's µs where F was measured, 0 = unscaled):
``virtual_us_per_cycle`` is then the cycle a Pico would run, ``cpu_host_us_per_cycle`` the host time charged.

The count is the firmware's own: the emulator allocates nothing on the steady-state path, and
``emu_alloc_bytes`` proves it in the same run by driving the same emulated bus with the same
transactions (mux select per channel, SM, wait, RM per sensor) from preallocated buffers, no firmware.
"""

import gc
import json
import sys
import time
from array import array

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


def _median(a):
    v = sorted(a)
    n = len(v)
    return (v[n // 2] + v[(n - 1) // 2]) / 2


def main(cfg_path, cycles, cpu_factor=None, cpu_ref=0):
    with open(cfg_path) as f:
        cfg = json.load(f)
    clock = emu.VirtualClock()
    if cpu_factor is not None:
        clock.set_cpu(cpu_factor, cpu_ref)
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
    per = array("i", bytes(4 * cycles))  # each cycle's virtual µs and charged host µs (the medians: the host
    cpu = array("i", bytes(4 * cycles))  # is shared and noisy, and the cost model charges what it measures)
    gc.collect()
    gc.disable()
    h0 = clock.cpu_host_us
    m0 = gc.mem_alloc()
    c0 = bus.clocks
    x0 = bus.xfers
    v0 = clock.ticks_us()
    w0 = time.ticks_us()
    late0 = a.scanner.late
    dmin = dmax = -1
    vk = clock.us
    hk = h0
    for k in range(cycles):
        a.step()
        per[k] = clock.ticks_diff(clock.us, vk)
        cpu[k] = clock.cpu_host_us - hk
        vk = clock.us
        hk = clock.cpu_host_us
        d = a.scanner.dur_us
        if dmin < 0 or d < dmin:
            dmin = d
        if d > dmax:
            dmax = d
    w1 = time.ticks_us()
    v1 = clock.ticks_us()
    h1 = clock.cpu_host_us
    m1 = gc.mem_alloc()
    c1 = bus.clocks
    x1 = bus.xfers
    gc.enable()
    healthy = [s for s in a.cfg["sensors"] if holder["b"].chips[s[0]].present]
    emu_alloc = emulator_alone(bus, clock, healthy, cycles // 10, a.scanner.wait_us)
    # Reference workload in the same interpreter and run, so the cycle time can be given relative to this
    # machine's speed right now (and the CPU cost model scaled by it).
    ref = emu.reference_us()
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
        "reference_us": ref,
        "cpu_host_us_per_cycle": (h1 - h0) / cycles,
        "virtual_us_median": _median(per),
        "cpu_host_us_median": _median(cpu),
        "cpu_milli": clock.cpu_milli,
        "freq": cfg["i2c"]["freq"],
        "n": len(cfg["sensors"]),
        "channels": len({(s.get("mux", 0), s.get("channel", 0)) for s in cfg["sensors"]}),
        "tconv_us": a.scanner.tconv,
        "bytes_out": port.bytes_out,
    }
    print(json.dumps(out))


main(
    sys.argv[1],
    int(sys.argv[2]) if len(sys.argv) > 2 else 1000,
    float(sys.argv[3]) if len(sys.argv) > 3 else None,
    int(sys.argv[4]) if len(sys.argv) > 4 else 0,
)
