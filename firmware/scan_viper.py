"""Viper versions of passes.sm_check / passes.rm_process and of wire.cobs_encode_into: the per-sensor work of
a cycle (status check, decode, saturation, moving average, frame bytes) and the COBS framing in machine
words, without the interpreter per byte or per sensor.

Same arguments (the context bytearray of passes.Context), same results as the Python versions (passes.py,
wire.py are the reference; tests/firmware/test_passes.py compares them on random input). Needs a native
emitter: rp2 (armv6m), esp32 (xtensawin), the unix port (x64); elsewhere importing this module fails and
passes.py / wire.py use their Python code. Compile with ``mpy-cross -march=...``.

Viper notes: pointer loads are uint, so every load that takes part in signed arithmetic or a compare with a
negative bound is cast to int first (a uint sum is floor-divided as a huge positive number); ptr32 loads are
zero-extended on a 64-bit port (the unix port), so the filter sums are sign-extended by hand; ptr16 loads
are unsigned (the filter's int16 ring buffer is sign-extended by hand); integer
division is only done on non-negative values (the floor of the rounded mean is built from it), so no
port's division helper decides the rounding (SPEC §3.2.2: floor).
"""

import micropython
from crc_viper import _TABLE  # the CRC-32 table (crc_viper.py), for head_into

# ruff: noqa: F821  (ptr8, ptr16, ptr32 are viper types, known to the MicroPython compiler only)

# Constants are literals here: viper functions see no module globals at machine speed.
# MUX = 255, passes.OK = 0; status bits: MLX BURST_MODE 0x80, ERROR 0x10, RS 0x04 (docs/hardware.md §3);
# frame STALE 0x02, SATURATED 0x04, FILLING 0x20 (SPEC §3.2.1). Must match passes.py.


@micropython.viper
def sm_check(buf: ptr8, tm: ptr32) -> int:
    n = int(buf[2])
    m = 3 * n
    res = 8 + 8 * m  # the context layout of passes.py
    rx = res + m
    meas = rx + 11 * n  # rx: 10 bytes per sensor (passes.RX), then healthy, meas, special, attn
    attn = rx + 13 * n
    n_ops = int(buf[0]) | (int(buf[1]) << 8)
    n_attn = 0
    first = -1
    k = 0
    j = 8
    while k < n_ops:
        si = int(buf[j + 3])
        if si != 255:
            buf[meas + si] = 0
            if buf[res + k] != 0 or buf[rx + 10 * si] & 0x14:
                buf[attn + si] = 1
                n_attn += 1
            else:
                buf[meas + si] = 1
                t = int(tm[k])
                tm[m + si] = t
                if first < 0:
                    first = t
        k += 1
        j += 4
    tm[m + n] = first
    return n_attn


@micropython.viper
def rm_process(buf: ptr8, status: ptr8, raw: ptr8, flt) -> int:
    fb = ptr16(flt.buf)
    fs = ptr32(flt.sum)
    fc = ptr8(flt.count)
    fp = ptr8(flt.pos)
    w = int(flt.w)
    sh = -1  # log2(w) when w is a power of two: the full window's mean is then a shift (floor, as //)
    q = 1
    e = 0
    while q < w:
        q <<= 1
        e += 1
    if q == w:
        sh = e
    one = 1
    sx = one << 31  # sign-extends a ptr32 load on a 64-bit port: (x ^ sx) - sx (a no-op on 32 bits)
    n = int(buf[2])
    m = 3 * n
    res = 8 + 8 * m  # the context layout of passes.py
    rx = res + m
    hl = rx + 10 * n
    burst = int(buf[4]) & 1
    dd = 3 if int(buf[4]) & 2 else 2  # F_TEMP: status, T, X, Y, Z (D = 3), X at +3
    xo = 3 if dd == 3 else 1
    gate = hl if burst else hl + n
    special = hl + 2 * n
    attn = hl + 3 * n
    wrr = hl + 4 * n  # the wrap region (passes.wrapped)
    resw = int(buf[5])
    n_ops = int(buf[0]) | (int(buf[1]) << 8)
    n_attn = 0
    k = 0
    j = 8 + 4 * m
    while k < n_ops:
        si = int(buf[j + 3])
        if si != 255 and buf[gate + si]:
            b = rx + 10 * si
            r = int(buf[b])
            if buf[special + si] or buf[res + k] != 0 or r & 0x04:
                attn_ = 1
            elif burst:
                attn_ = 0 if r & 0x80 else 1  # out of burst mode: SB again (scanner.py)
            else:
                attn_ = 1 if r & 0x10 else 0
            if attn_:
                buf[attn + si] = 1
                n_attn += 1
            elif r & 0x10:
                status[si] = 0x02
            elif (r & 3) != dd:
                status[si] = 0x02
            else:
                sat = 0
                a = 0
                o = 6 * si
                wb = wrr + 2 * si
                ws = int(buf[wb])  # passes.wrapped: bit 7 seen, bits 0-2 wrapped up, 3-5 down
                hv = int(buf[wb + 1]) if ws & 0x80 else 0  # the last sample's outer halves: 0-2 upper, 3-5 lower
                nh = 0
                b += xo
                while a < 3:
                    rs = (resw >> (2 * a)) & 3
                    word = int((buf[b + 2 * a] << 8) | buf[b + 1 + 2 * a])
                    # decode (SPEC §3.2.2, mlx90393.MLX90393._decode) and the rails (Rev003 Table 18)
                    if rs <= 1:
                        v = word - 65536 if word >= 32768 else word
                        if v <= -32768 or v >= 32767:
                            sat = 1
                        # passes.wrapped, inlined: a step from one outer half straight into the other is a wrap
                        hi = 1 if v >= 16384 else 0
                        lo = 1 if v < -16384 else 0
                        nh |= (hi << a) | (lo << (a + 3))
                        if (ws & 0x3F) or hv:
                            up = (ws >> a) & 1
                            dn = (ws >> (a + 3)) & 1
                            if (hv >> a) & 1 and lo:
                                if dn:
                                    dn = 0
                                else:
                                    up = 1
                            elif (hv >> (a + 3)) & 1 and hi:
                                if up:
                                    up = 0
                                else:
                                    dn = 1
                            elif (up and v > 24576) or (dn and v < -24576):
                                up = 0
                                dn = 0
                            ws = (ws & (0xFF ^ ((1 << a) | (8 << a)))) | (up << a) | (dn << (a + 3))
                            if up:
                                v = 32767
                                sat = 1
                            elif dn:
                                v = -32768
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
                buf[wb] = ws | 0x80
                buf[wb + 1] = nh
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
                    qb = 3 * (si * w + p)
                    full = c == w
                    if not full:
                        c += 1
                        fc[si] = c
                    h = c >> 1
                    a = 0
                    while a < 3:
                        f3 = 3 * si + a
                        mm = (int(fs[f3]) ^ sx) - sx
                        if full:
                            old = int(fb[qb + a])
                            if old & 0x8000:
                                old -= 0x10000
                            mm -= old
                        v = int((raw[o + 2 * a + 1] << 8) | raw[o + 2 * a])
                        if v & 0x8000:
                            v -= 0x10000
                        fb[qb + a] = v & 0xFFFF
                        mm += v
                        fs[f3] = mm
                        # the mean (mm + c // 2) // c with // flooring (SPEC §3.2.2): a shift for a full
                        # power-of-two window, else non-negative divisions only
                        mm += h
                        if full and sh >= 0:
                            v = mm >> sh
                        else:
                            v = mm // c if mm >= 0 else 0 - ((c - 1 - mm) // c)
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


@micropython.viper
def times_into(body: ptr8, t_us: int, dur_us: int, drops: int):
    # wire.times_into: seq + 1, t_us (mod 2**30), dur_us and drops (u32 big-endian at the DATA layout's offsets
    # 4, 9, 14, 19: SPEC §3.2, wire.py _OFF_*). Four arguments: a viper call with more costs far more.
    i = 7
    while i >= 4:
        v = int(body[i]) + 1
        if v < 256:
            body[i] = v
            break
        body[i] = 0
        i -= 1
    t_us &= 0x3FFFFFFF
    o = 9
    while o <= 19:
        v = t_us if o == 9 else dur_us if o == 14 else drops
        body[o] = (v >> 24) & 0xFF
        body[o + 1] = (v >> 16) & 0xFF
        body[o + 2] = (v >> 8) & 0xFF
        body[o + 3] = v & 0xFF
        o += 5


@micropython.viper
def head_into(body: ptr8, size: int, t_us: int, dur_us: int, drops: int, first: int, mv):
    # wire.head_into: seq + 1 unless first, t_us (mod 2**30), dur_us and drops (u32 big-endian at the DATA
    # layout's offsets 4, 9, 14, 19: SPEC §3.2, wire.py _OFF_*), then the CRC-32 (crc_viper.py).
    if not first:
        i = 7
        while i >= 4:
            v = int(body[i]) + 1
            if v < 256:
                body[i] = v
                break
            body[i] = 0
            i -= 1
    t_us &= 0x3FFFFFFF
    o = 9
    while o <= 19:
        v = t_us if o == 9 else dur_us if o == 14 else drops
        body[o] = (v >> 24) & 0xFF
        body[o + 1] = (v >> 16) & 0xFF
        body[o + 2] = (v >> 8) & 0xFF
        body[o + 3] = v & 0xFF
        o += 5
    t = ptr32(_TABLE)
    ones = (uint(0xFFFF) << 16) | uint(0xFFFF)
    c = ones
    i = 0
    while i < size:
        c = (c >> 8) ^ uint(t[(c ^ uint(body[i])) & 0xFF])
        i += 1
    c ^= ones
    body[size] = c & 0xFF
    body[size + 1] = (c >> 8) & 0xFF
    body[size + 2] = (c >> 16) & 0xFF
    body[size + 3] = (c >> 24) & 0xFF
