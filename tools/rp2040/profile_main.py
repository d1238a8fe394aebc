"""The firmware with its profile slots on (scanner.P_*), run as main.py on the emulated RP2040 (tools/rp2040/bench.mjs,
benchmarks/firmware.py --uf2 --bootrom): where the CPU time of a cycle goes.

Starts the firmware as main.py does (the same App, port, bus and engine; no start-up delay, no escape pin),
streams WARMUP cycles, then PROFILE_CYCLES cycles with App.prof counting, then times the parts again in
isolation (the CRC of the DATA body, COBS, the USB write of one frame) and prints one line
``PROFILE {json}`` on the USB port, between the DATA frames (the host finds it in the byte stream).
"""

import json
import sys
import time
from array import array

import app
import machine
import passes
import port
import scanner
from crc import IMPL as CRC_IMPL
from crc import crc32_into
from passes import IMPL as PASS_IMPL

import wire

WARMUP = 20
PROFILE_CYCLES = 100
NAMES = ("cycles", "sm", "wait", "rm", "proc", "frame", "usb", "input", "step")  # scanner.P_* order


def make_bus(cfg):
    c = cfg["i2c"]
    return machine.I2C(c["id"], scl=machine.Pin(c["scl"]), sda=machine.Pin(c["sda"]), freq=c["freq"])


def engine_factory(cfg, bus):
    import rp2i2c

    return rp2i2c.Engine(cfg["i2c"]["id"])


def main():
    use_engine = "noengine" not in sys.argv
    a = app.App(port.CDCPort(), time, make_bus, "config.json", "profile", None, None, False,
                engine_factory if use_engine else None)  # fmt: skip
    p = array("i", bytes(4 * scanner.P_SLOTS))
    a.prof = p
    a.setup()
    for _ in range(WARMUP):
        a.step()
    for k in range(scanner.P_SLOTS):
        p[k] = 0
    t0 = time.ticks_us()
    for _ in range(PROFILE_CYCLES):
        a.step()
    total = time.ticks_diff(time.ticks_us(), t0)
    out = {"total_us": total, "engine": "rp2i2c" if use_engine else "BusEngine", "passes": PASS_IMPL, "crc": CRC_IMPL}
    for k in range(scanner.P_SLOTS):
        out[NAMES[k]] = p[k]
    # Unprofiled steps, then the same with one part replaced by nothing: what each part costs in the loop
    a.prof = None
    a.scanner.prof = None

    def steps(k=50):
        t1 = time.ticks_us()
        for _ in range(k):
            a.step()
        return time.ticks_diff(time.ticks_us(), t1) / k

    out["step_us"] = steps()
    out["cycle_us"] = a.scanner.dur_us
    w = a.port.write
    a.port.write = lambda mv: None
    out["step_without_usb_write_us"] = steps()
    a.port.write = w
    pi = a.poll_input
    a.poll_input = lambda: None
    out["step_without_input_poll_us"] = steps()
    a.poll_input = pi
    fr = a.frame
    reps = 20
    t0 = time.ticks_us()
    for _ in range(reps):
        crc32_into(fr.body, fr.size, fr.body_mv)
    out["crc_alone_us"] = time.ticks_diff(time.ticks_us(), t0) / reps
    t0 = time.ticks_us()
    for _ in range(reps):
        wire._cobs_fast(fr.body, fr.size + 4, fr.out, 1)
    out["cobs_alone_us"] = time.ticks_diff(time.ticks_us(), t0) / reps
    t0 = time.ticks_us()
    for _ in range(reps):
        fr.head(12345, 6789, 0, False)
    out["head_us"] = time.ticks_diff(time.ticks_us(), t0) / reps
    t0 = time.ticks_us()
    for _ in range(reps):
        fr.cobs()
    out["cobs_us"] = time.ticks_diff(time.ticks_us(), t0) / reps
    t0 = time.ticks_us()
    for _ in range(reps):
        wire._head_fast(fr.body, fr.size, 12345, 6789, 0, False, fr.body_mv)
    out["head_into_us"] = time.ticks_diff(time.ticks_us(), t0) / reps
    mv = fr.encode()
    t0 = time.ticks_us()
    for _ in range(reps):
        a.port.write(mv)
    out["usb_write_alone_us"] = time.ticks_diff(time.ticks_us(), t0) / reps
    out["frame_bytes"] = len(mv)
    # The scan's own calls one by one (the bus time of a pass is in its figure: see the bench)
    sc = a.scanner
    t = time.ticks_us
    d = time.ticks_diff
    t0 = t()
    for _ in range(reps):
        sc._select(sc.route_end)
    out["select_us"] = d(t(), t0) / reps
    t0 = t()
    for _ in range(reps):
        passes.rm_process_fast(sc.buf, fr.status, fr.raw, sc.filter)
    out["rm_process_us"] = d(t(), t0) / reps
    t0 = t()
    for _ in range(reps):
        sc.engine.run(sc.buf, sc.tm, 0)
    out["engine_sm_us"] = d(t(), t0) / reps
    t0 = t()
    for _ in range(reps):
        passes.sm_check_fast(sc.buf, sc.tm)
    out["sm_check_us"] = d(t(), t0) / reps
    t0 = t()
    for _ in range(reps):
        sc.engine.run(sc.buf, sc.tm, 1)
    out["engine_rm_us"] = d(t(), t0) / reps

    # The RM pass split (passes.Context.split) with a 300 µs busy job while the split's op is on the bus: the
    # pass should take about max(job, op) more, not job more, if the transfer runs without the CPU
    def busy():
        t1 = t()
        while d(t(), t1) < 300:
            pass

    b = sc.buf
    t0 = t()
    for _ in range(reps):
        sc.ctx.split(sc.split_k)
        sc.engine.run(b, sc.tm, 1)
        if b[7]:
            busy()
            sc.engine.run(b, sc.tm, 1)
        b[6] = 0
    out["engine_rm_split_busy300_us"] = d(t(), t0) / reps
    t0 = t()
    for _ in range(reps):
        sc.engine.run(b, sc.tm, 1)
        busy()
    out["engine_rm_then_busy300_us"] = d(t(), t0) / reps
    t0 = t()
    for _ in range(reps):
        a.port.writable()
    out["writable_us"] = d(t(), t0) / reps
    t0 = t()
    for _ in range(reps):
        a.poll_input()
    out["poll_input_us"] = d(t(), t0) / reps
    t0 = t()
    for _ in range(reps):
        t()
    out["ticks_us_us"] = d(t(), t0) / reps
    a.stop_streaming()
    sys.stdout.write("\nPROFILE ")
    sys.stdout.write(json.dumps(out))
    sys.stdout.write("\n")


main()
