"""Run by test_passes.py under the unix port: passes.py's Python sm_check / rm_process, wire.py's cobs_encode_into
and head_into against their viper versions in scan_viper.py, on random plans, answers and frames (seeded).
Prints one JSON line: the rounds run and the mismatches found, with the first few described."""

import json
import sys
from array import array

import passes
import scan_viper
from passes import RX
from scanner import MovingAverage

import wire

seed = int(sys.argv[1]) if len(sys.argv) > 1 else 1
rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 200
state = [seed * 2654435761 % 4294967291 or 1]


def rnd(n):
    x = state[0]
    x ^= (x << 13) & 0xFFFFFFFF
    x ^= x >> 17
    x ^= (x << 5) & 0xFFFFFFFF
    state[0] = x
    return x % n


def fill_plan(ctx, n):
    # sensors in scan order, a random mux write before some; both plans alike
    k = 0
    for i in range(n):
        if rnd(3) == 0:
            for plan in (ctx.plan_sm, ctx.plan_rm):
                plan[4 * k : 4 * k + 4] = bytes((0x70, 1 << rnd(8), 0, 255))
            k += 1
        ctx.plan_sm[4 * k : 4 * k + 4] = bytes((12 + i % 4, 0x3E, 1, i))
        ctx.plan_rm[4 * k : 4 * k + 4] = bytes((12 + i % 4, 0x4E, 7, i))
        k += 1
    ctx.set_ops(k)
    return k


def word():
    # mostly random, sometimes at or near the RES 0/1 and RES 2/3 rails
    r = rnd(8)
    if r == 0:
        return (0x7FFF, 0x8000, 0x8000 + 22000, 0x8000 - 22000, 0x4000 + 11000, 0x4000 - 11000, 0xFFFF, 0)[rnd(8)]
    return rnd(65536)


bad = []
for r in range(rounds):
    n = 1 + rnd(24)
    w = 1 + rnd(9) if rnd(3) else 1 + rnd(64)
    burst = rnd(2)
    resw = rnd(4) | (rnd(4) << 2) | (rnd(4) << 4)
    ca = passes.Context(n)
    cb = passes.Context(n)
    n_ops = fill_plan(ca, n)
    cb.buf[:] = ca.buf
    for c in (ca, cb):
        c.set_mode(rnd(3) if c is ca else ca.buf[3], burst, resw)
    cb.buf[3] = ca.buf[3]
    fa = MovingAverage(n, w)
    fb = MovingAverage(n, w)
    for cyc in range(1 + rnd(30)):
        temp = rnd(4) == 0 and not burst
        ca.set_temp(temp)
        # the answers, results and flags of one pass, the same in both contexts
        for i in range(n):
            # D = 2 (XYZ) or 3 (TXYZ: a temperature cycle), mostly the one the cycle asked for
            d = (3 if temp else 2) if rnd(8) else 2 + rnd(2)
            ca.rx[RX * i] = (d | (0x80 if burst and rnd(6) else 0)) if rnd(10) else rnd(256)
            for k in range(4):
                v = word()
                ca.rx[RX * i + 1 + 2 * k] = v >> 8
                ca.rx[RX * i + 2 + 2 * k] = v & 0xFF
            ca.healthy[i] = rnd(8) != 0
            ca.meas[i] = rnd(8) != 0
            ca.special[i] = rnd(10) == 0
            ca.attn[i] = 0
        for k in range(n_ops):
            ca.res[k] = rnd(4) if rnd(20) == 0 else 0
        cb.buf[:] = ca.buf
        outs = []
        for impl, c, f in ((passes.rm_process, ca, fa), (scan_viper.rm_process, cb, fb)):
            status = bytearray(b"\xaa" * n)
            raw = bytearray(b"\x55" * (6 * n))
            k = impl(c.buf, status, raw, f)
            filt = (bytes(f.buf), list(f.sum), bytes(f.count), bytes(f.pos))
            outs.append((k, bytes(c.buf), bytes(status), bytes(raw), filt))
        if outs[0] != outs[1]:
            bad.append("rm_process round %d cycle %d n %d w %d resw %d burst %d" % (r, cyc, n, w, resw, burst))
            break
        tms = [array("i", [rnd(1 << 30) for _ in range(3 * n)] + [5] * (n + 1))]
        tms.append(array("i", tms[0]))
        for k in range(n_ops):
            ca.res[k] = rnd(4) if rnd(6) == 0 else 0
        cb.buf[:] = ca.buf
        ka = passes.sm_check(ca.buf, tms[0])
        kb = scan_viper.sm_check(cb.buf, tms[1])
        if (ka, bytes(ca.buf), list(tms[0])) != (kb, bytes(cb.buf), list(tms[1])):
            bad.append("sm_check round %d cycle %d n %d" % (r, cyc, n))
            break
    # COBS and the DATA frame's head (seq, times, CRC) on random bodies
    m = rnd(700)
    src = bytearray(rnd(256) if rnd(3) else 0 for _ in range(m + 4))
    d1 = bytearray(wire.cobs_max(m) + 4)
    d2 = bytearray(wire.cobs_max(m) + 4)
    if (wire.cobs_encode_into(src, m, d1, 1), d1) != (scan_viper.cobs_encode_into(src, m, d2, 1), d2):
        bad.append("cobs_encode_into round %d length %d" % (r, m))
    b1 = bytearray(src[0:23] if m >= 23 else bytes(23)) + bytearray(rnd(256) for _ in range(rnd(150))) + bytes(4)
    b1[4:8] = bytes((255, 255, 255, 255)) if rnd(4) == 0 else bytes(rnd(256) for _ in range(4))
    b2 = bytearray(b1)
    size = len(b1) - 4
    t, dur, drops, first = rnd(1 << 30), rnd(1 << 20), rnd(1000), rnd(2)
    wire.head_into(b1, size, t, dur, drops, first, memoryview(b1)[0:size])
    scan_viper.head_into(b2, size, t, dur, drops, first, None)
    if b1 != b2:
        bad.append("head_into round %d size %d" % (r, size))
    wire.times_into(b1, t, dur, drops)
    scan_viper.times_into(b2, t, dur, drops)
    if b1 != b2:
        bad.append("times_into round %d" % r)
print(json.dumps({"rounds": rounds, "mismatches": len(bad), "first": bad[:3]}))
