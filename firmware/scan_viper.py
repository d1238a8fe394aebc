"""Viper versions of passes.sm_check / passes.rm_process and of wire.cobs_encode_into: the per-sensor work of
a cycle (status check, decode, saturation, moving average, frame bytes) and the COBS framing in machine
words, without the interpreter per byte or per sensor.

Same arguments, same results as the Python versions (passes.py, wire.py are the reference;
tests/firmware/test_passes.py compares them on random input). Needs a native emitter: rp2 (armv6m),
esp32 (xtensawin), the unix port (x64); elsewhere importing this module fails and passes.py / wire.py use
their Python code. Compile with ``mpy-cross -march=...``.

Viper notes: pointer loads are uint, so every load that takes part in signed arithmetic or a compare with a
negative bound is cast to int first (a uint sum is floor-divided as a huge positive number); ptr32 loads are
zero-extended on a 64-bit port (the unix port), so the filter sums are sign-extended by hand; ptr16 loads
are unsigned (the filter's int16 ring buffer is sign-extended by hand); integer
division is only done on non-negative values (the floor of the rounded mean is built from it), so no
port's division helper decides the rounding (SPEC §3.2.2: floor).
"""

import micropython

# ruff: noqa: F821  (ptr8, ptr16, ptr32 are viper types, known to the MicroPython compiler only)

# Constants are literals here: viper functions see no module globals at machine speed.
# MUX = 255, passes.OK = 0; status bits: MLX ERROR 0x10, RS 0x04 (docs/hardware.md §3); frame STALE 0x02,
# SATURATED 0x04, FILLING 0x20 (SPEC §3.2.1). Must match passes.py.


@micropython.viper
def sm_check(
    plan: ptr8, n_ops: int, rx: ptr8, res: ptr8, stamps: ptr32, status: ptr8, meas: ptr8, t_sm, attn: ptr8
) -> int:
    ts = ptr32(t_sm)
    n_attn = 0
    first = -1
    k = 0
    j = 0
    while k < n_ops:
        si = int(plan[j + 3])
        if si != 255:
            meas[si] = 0
            if res[k] != 0 or rx[8 * si] & 0x14:
                attn[si] = 1
                n_attn += 1
            else:
                meas[si] = 1
                status[si] = 0
                t = int(stamps[k])
                ts[si] = t
                if first < 0:
                    first = t
        k += 1
        j += 4
    ts[int(len(t_sm)) - 1] = first
    return n_attn


@micropython.viper
def rm_process(plan: ptr8, n_ops: int, rx: ptr8, res: ptr8, gate: ptr8, special: ptr8, attn: ptr8, status: ptr8,
               raw: ptr8, flt, resw: int, burst: int) -> int:  # fmt: skip
    fb = ptr16(flt.buf)
    fs = ptr32(flt.sum)
    fc = ptr8(flt.count)
    fp = ptr8(flt.pos)
    w = int(flt.w)
    one = 1
    sx = one << 31  # sign-extends a ptr32 load on a 64-bit port: (x ^ sx) - sx (a no-op on 32 bits)
    n_attn = 0
    k = 0
    j = 0
    while k < n_ops:
        si = int(plan[j + 3])
        if si != 255 and gate[si]:
            b = 8 * si
            r = int(rx[b])
            if special[si] or res[k] != 0 or r & 0x04 or (r & 0x10 and not burst):
                attn[si] = 1
                n_attn += 1
            elif r & 0x10:
                status[si] = 0x02
            elif (r & 3) != 2:
                status[si] = 0x02
            else:
                sat = 0
                a = 0
                o = 6 * si
                while a < 3:
                    rs = (resw >> (2 * a)) & 3
                    word = int((rx[b + 1 + 2 * a] << 8) | rx[b + 2 + 2 * a])
                    # decode (SPEC §3.2.2, mlx90393.MLX90393._decode) and the rails (Rev003 Table 18)
                    if rs <= 1:
                        v = word - 65536 if word >= 32768 else word
                        if v <= -32768 or v >= 32767:
                            sat = 1
                    elif rs == 2:
                        v = word - 32768
                        if v <= -22000 or v >= 22000:
                            sat = 1
                    else:
                        v = word - 16384
                        if v > 32767:
                            v = 32767
                        if v <= -11000 or v >= 11000:
                            sat = 1
                    # the decoded value goes to raw first; the filter overwrites it below
                    raw[o + 2 * a] = v & 0xFF
                    raw[o + 2 * a + 1] = (v >> 8) & 0xFF
                    a += 1
                if sat:
                    status[si] = 0x04
                    # MovingAverage.reset: the filter restarts after a saturated sample
                    fc[si] = 0
                    fp[si] = 0
                    fs[3 * si] = 0
                    fs[3 * si + 1] = 0
                    fs[3 * si + 2] = 0
                elif w == 1:
                    status[si] = 0
                else:
                    # MovingAverage.push, inlined (scanner.py)
                    c = int(fc[si])
                    p = int(fp[si])
                    q = 3 * (si * w + p)
                    if c == w:
                        a = 0
                        while a < 3:
                            old = int(fb[q + a])
                            if old & 0x8000:
                                old -= 0x10000
                            fs[3 * si + a] = ((int(fs[3 * si + a]) ^ sx) - sx) - old
                            a += 1
                    else:
                        c += 1
                        fc[si] = c
                    a = 0
                    while a < 3:
                        v = int((raw[o + 2 * a + 1] << 8) | raw[o + 2 * a])
                        if v & 0x8000:
                            v -= 0x10000
                        fb[q + a] = v & 0xFFFF
                        m = ((int(fs[3 * si + a]) ^ sx) - sx) + v
                        fs[3 * si + a] = m
                        # the mean (m + c // 2) // c with // flooring (SPEC §3.2.2), non-negative divisions only
                        m += c >> 1
                        v = m // c if m >= 0 else 0 - ((c - 1 - m) // c)
                        raw[o + 2 * a] = v & 0xFF
                        raw[o + 2 * a + 1] = (v >> 8) & 0xFF
                        a += 1
                    p += 1
                    fp[si] = 0 if p == w else p
                    status[si] = 0x20 if c < w else 0
        k += 1
        j += 4
    return n_attn


@micropython.viper
def cobs_encode_into(src: ptr8, n: int, dst: ptr8, d0: int) -> int:
    # wire.cobs_encode_into (SPEC §2.1, minimal encoding: no empty group after a full one at the end).
    code_i = d0
    d = d0 + 1
    code = 1
    i = 0
    while i < n:
        b = src[i]
        i += 1
        if b == 0:
            dst[code_i] = code
            code_i = d
            d += 1
            code = 1
        else:
            dst[d] = b
            d += 1
            code += 1
            if code == 0xFF:
                dst[code_i] = code
                code = 1
                if i == n:
                    return d
                code_i = d
                d += 1
    dst[code_i] = code
    return d
