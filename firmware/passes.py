"""The steady-state scan as plans run in one call: bus transactions, their check, decode and filter.

On an RP2040 every interpreter operation of the scan loop costs microseconds (an attribute load about 2.5 µs,
a call about 7 µs, measured on the emulated RP2040: docs/hardware.md), so the per-sensor work of a cycle is
done by a few calls with few arguments, each over all sensors. Everything they share lives in one
bytearray, the context (``Context``), at fixed offsets from its header:

    header 8 bytes: n_ops (u16 LE), n (sensors), retries, flags (bit 0 burst, bit 1 temperature this cycle),
                    resw (RES_X | RES_Y << 2 | RES_Z << 4), split (op + 1, 0 none), split pending (0/1)
    plan_sm, plan_rm: 4 bytes per op (m = 3 n ops at most: each sensor, and a mux deselect + select before it)
    res: one per op     rx: 10 per sensor     healthy, meas, special, attn: one per sensor
    wrap: 2 per sensor: the wrap state (bit 7: a sample was seen; bits 0-2: X Y Z wrapped past +32767; bits 3-5:
          past -32768), then where the last sample was (bits 0-2: X Y Z at or above +16384; bits 3-5: below -16384)

A plan op is ``addr, out, nrd, si``: the 7-bit address; the command byte (SM 0x3E, RM 0x4E) or, for a mux
op, the TCA9548A control byte; the bytes read after a repeated START (1: status, 7: status + X Y Z; 0: a
mux write with STOP); the sensor's scan index, or 255 (MUX) for a mux op. A sensor op goes out exactly as
MLX90393.readfrom_mem_into sends it (command, repeated START, read), a mux op as TCA9548A.select does. With
the header's temperature flag (F_TEMP) every sensor command also asks for T (zyxt bit 0: SM 0x3F, RM 0x4F)
and an RM reads 9 bytes: status, T, X, Y, Z (the chip sends T first; rx keeps that order, so X is at +3 then).

An engine runs a plan (``run(ctx, tm, which)``, which = 0 the SM plan gated by ``healthy``, 1 the RM plan
gated by ``meas``, or by ``healthy`` in burst mode): the bytes read go to ``rx[8 si ...]``, a result per op
to ``res`` (OK, FAIL: NACK or bus error after the retries, TIMEOUT: the bus did not complete, SKIP: not
run) and the ticks_us (mod 2**30) at each op's end to ``tm[k]``. A sensor op runs only if its gate byte is
set and the last mux op before it succeeded (else SKIP: it would reach another channel's chip); mux ops
always run; a timeout is not retried and ends the pass (every later op SKIP: each would wait the timeout).
The split (``Context.split``): an engine whose transfers run without the CPU (rp2i2c.Engine) may return right
after issuing that op, with byte 7 set; the caller does other work while the op's bytes are on the bus, then
calls ``run`` again, which picks the op up and finishes the pass (the two calls' results add up). An engine
with blocking transfers (BusEngine) never splits.
Engines: ``BusEngine`` (here, any machine.I2C-like bus, every port) and ``rp2i2c.Engine`` (the RP2040's
controller from viper; main.py picks it on rp2).

RES 0/1 wrap: a chip whose RES 0/1 output wraps beyond the 16-bit range instead of clipping (the datasheet does not
say which; its ADC spans about 17.4 bits, Rev003 p11: docs/hardware.md §6) reads +40 000 counts as -25 536, a
valid-looking value. Between two samples a real field moves far less than half the range, so a step from one
outer half straight into the other (|jump| near 2**16) is a wrap: the axis counts as beyond the range (SATURATED,
its rail in raw) until the opposite step brings it back (``wrapped``). A sensor whose first sample after a (re)start
is already wrapped cannot be told from a true reading.

``sm_check`` / ``rm_process`` then take a whole pass's results for every sensor in the common case and
mark the others in ``attn`` for the scanner's per-sensor Python (scanner.py): a failed or skipped op, RS
(the chip reset itself), ERROR (except "no new sample" in burst mode), a burst-mode status without
BURST_MODE (the chip left burst mode), and any sensor whose ``special``
byte is set (first RM after configuring: the CHIP event; an error count or a RESET flag pending). What they
do per sensor is what scanner.py's per-sensor path does. Their viper versions are in scan_viper.py; this
module's Python is used where no native emitter exists (the WebAssembly port) and is the reference
(tests/firmware/test_passes.py compares the two on random input). All allocation-free.

Status bits are protocol/SPEC.md §3.2.1 (must match wire.py); decoding and the filter's mean are SPEC
§3.2.2 (must match mlx90393.MLX90393._decode and scanner.MovingAverage).
"""

from array import array

from compat import const

import wire

OK = const(0)
FAIL = const(1)
TIMEOUT = const(2)
SKIP = const(3)
MUX = const(255)  # si of a mux op

_ETIMEDOUT = const(110)  # machine.I2C's clock-stretch / transfer timeout (rp2, esp32)

# MLX90393 status byte (docs/hardware.md §3); must match mlx90393.py.
_ST_BURST = const(0x80)
_ST_ERROR = const(0x10)
_ST_RS = const(0x04)
# Frame status bits (SPEC §3.2.1); must match wire.py.
_F_STALE = const(0x02)
_F_SATURATED = const(0x04)
_F_FILLING = const(0x20)

HEADER = const(8)
F_BURST = const(1)
F_TEMP = const(2)  # this cycle's commands convert and read the temperature too
RX = const(10)  # rx bytes per sensor: status, T, X, Y, Z at most

# RES 0/1 wrap detection (``wrapped``): the outer halves of the int16 range, and the band a wrapped axis cannot
# read (the ADC's +-88 000 counts at RES 0 wrap to at most +-22 464: a reading beyond 24 576 ends the wrap).
_HALF = const(16384)
_NOWRAP = const(24576)
_W_SEEN = const(0x80)


class Context:
    """The context bytearray of n sensors (``buf``), its regions as memoryviews for the Python side, and ``tm``:
    array("i") of the op stamps [0, m), each sensor's SM stamp [m, m + n) and the first one [m + n] (-1: none).
    Offsets must match the computations in scan_viper.py and rp2i2c.py (the layout above)."""

    def __init__(self, n):
        m = 3 * n
        self.n = n
        self.m = m
        size = HEADER + 9 * m + 16 * n
        self.buf = b = bytearray(size)
        b[2] = n
        mv = memoryview(b)
        o = HEADER
        self.plan_sm = mv[o : o + 4 * m]
        self.plan_rm = mv[o + 4 * m : o + 8 * m]
        o += 8 * m
        self.res = mv[o : o + m]
        o += m
        self.rx_off = o
        self.rx = mv[o : o + 10 * n]
        o += 10 * n
        self.healthy = mv[o : o + n]
        self.meas = mv[o + n : o + 2 * n]
        self.special = mv[o + 2 * n : o + 3 * n]
        self.attn = mv[o + 3 * n : o + 4 * n]
        self.wrap_off = o + 4 * n
        self.tm = array("i", bytes(4 * (m + n + 1)))

    def forget(self, si):
        """Sensor si (re)starts: its last sample is unknown, no axis is wrapped (``wrapped``)."""
        self.buf[self.wrap_off + 2 * si] = 0

    def set_ops(self, n_ops):
        self.buf[0] = n_ops & 0xFF
        self.buf[1] = n_ops >> 8

    def n_ops(self):
        return self.buf[0] | (self.buf[1] << 8)

    def set_mode(self, retries, burst, resw):
        b = self.buf
        b[3] = retries
        b[4] = F_BURST if burst else 0
        b[5] = resw

    def split(self, k):
        """The next pass may return after issuing op k (< 255), op in flight (-1: not)."""
        self.buf[6] = k + 1 if 0 <= k < 255 else 0
        self.buf[7] = 0

    def set_temp(self, on):
        """This cycle's passes convert and read the temperature too (F_TEMP), or not."""
        b = self.buf
        b[4] = (b[4] | F_TEMP) if on else (b[4] & ~F_TEMP)

    def first_sm(self):
        return self.tm[self.m + self.n]


class BusEngine:
    """Runs plans on an injected machine.I2C-like bus (readfrom_mem_into, writeto), one call per op.

    ``bind(ctx)`` makes the per-sensor memoryviews of rx once, so ``run`` allocates nothing."""

    def __init__(self, i2c, clock):
        self.i2c = i2c
        self.clock = clock
        self._mv1 = None
        self._mv7 = None
        self._mv9 = None
        self._masks = {}
        for c in range(8):
            self._masks[1 << c] = bytes((1 << c,))
        self._masks[0] = b"\x00"

    def bind(self, ctx):
        self.ctx = ctx
        rx = ctx.rx
        self._mv1 = [rx[10 * i : 10 * i + 1] for i in range(ctx.n)]
        self._mv7 = [rx[10 * i : 10 * i + 7] for i in range(ctx.n)]
        self._mv9 = [rx[10 * i : 10 * i + 9] for i in range(ctx.n)]

    def run(self, buf, tm, which):
        """Run plan ``which`` (0 SM, 1 RM) of the bound context; returns how many ops failed."""
        ctx = self.ctx
        i2c = self.i2c
        clock = self.clock  # (clock.ticks_us() each time: a bound method kept in a local is a heap object)
        mv1 = self._mv1
        mv7 = self._mv9 if buf[4] & F_TEMP else self._mv7
        tb = 1 if buf[4] & F_TEMP else 0  # zyxt's T bit
        masks = self._masks
        plan = ctx.plan_rm if which else ctx.plan_sm
        gate = ctx.meas if which and not buf[4] & F_BURST else ctx.healthy
        res = ctx.res
        retries = buf[3]
        n_ops = buf[0] | (buf[1] << 8)
        fails = 0
        routed = True
        k = 0
        j = 0
        while k < n_ops:
            si = plan[j + 3]
            if si != MUX and (not gate[si] or not routed):
                res[k] = SKIP
            else:
                a = plan[j]
                nrd = plan[j + 2]
                left = retries
                while True:
                    try:
                        if nrd == 0:
                            i2c.writeto(a, masks[plan[j + 1]])
                        elif nrd == 1:
                            i2c.readfrom_mem_into(a, plan[j + 1] | tb, mv1[si])
                        else:
                            i2c.readfrom_mem_into(a, plan[j + 1] | tb, mv7[si])
                        res[k] = OK
                        break
                    except OSError as e:
                        timeout = e.args and e.args[0] == _ETIMEDOUT
                        if left <= 0 or timeout:  # a stuck bus is not retried: each try takes the timeout
                            res[k] = TIMEOUT if timeout else FAIL
                            fails += 1
                            break
                        left -= 1
                if si == MUX:
                    routed = res[k] == OK
                tm[k] = clock.ticks_us()
                if res[k] == TIMEOUT:
                    # The bus is stuck: every later op would wait the timeout too. The pass ends here.
                    k += 1
                    while k < n_ops:
                        res[k] = SKIP
                        k += 1
                    return fails
            k += 1
            j += 4
        return fails


def sm_check(buf, tm):
    """After the SM pass: a sensor whose SM was acknowledged without RS or ERROR is measuring (meas = 1, its
    stamp in tm[m + si]; rm_process writes its status); every other sensor of the plan goes to attn
    (meas = 0). tm[m + n] gets the first measuring sensor's stamp, or -1. Returns the number marked in
    attn. It writes nothing of the frame: the previous frame may still be going out of it (scanner.cycle)."""
    n = buf[2]  # the layout above (a tuple of offsets would be a heap object a call)
    m = 3 * n
    res = HEADER + 8 * m
    rx = res + m
    hl = rx + RX * n
    meas = hl + n
    attn = hl + 3 * n
    n_ops = buf[0] | (buf[1] << 8)
    n_attn = 0
    first = -1
    k = 0
    j = HEADER
    while k < n_ops:
        si = buf[j + 3]
        if si != MUX:
            buf[meas + si] = 0
            if buf[res + k] != OK or buf[rx + RX * si] & (_ST_RS | _ST_ERROR):
                buf[attn + si] = 1
                n_attn += 1
            else:
                buf[meas + si] = 1
                t = tm[k]
                tm[m + si] = t
                if first < 0:
                    first = t
        k += 1
        j += 4
    tm[m + n] = first
    return n_attn


def _decode(word, res):
    # Must match mlx90393.py MLX90393._decode (SPEC §3.2.2).
    if res <= 1:
        return word - 65536 if word >= 32768 else word
    if res == 2:
        return word - 32768
    v = word - 16384
    return 32767 if v > 32767 else v


def _saturated(v, res):
    # Must match mlx90393.py RAIL_LO / RAIL_HI (Rev003 Table 18).
    if res <= 1:
        return v <= -32768 or v >= 32767
    lim = 22000 if res == 2 else 11000
    return v <= -lim or v >= lim


def wrapped(buf, si, x, y, z):
    """The RES 0/1 wrap state of sensor si after its new decoded sample x, y, z (module docstring): updates the
    context's wrap region and returns a bit per axis beyond the range, 1 | 2 | 4 wrapped past +32767 (X, Y, Z),
    8 | 16 | 32 past -32768. RES 2/3 cannot wrap (their 16-bit words hold the ADC's span): their axes are left
    alone (Scanner.apply forgets every sensor when RES changes). Must match scan_viper.rm_process."""
    n = buf[2]  # the layout above
    w = HEADER + 9 * 3 * n + (RX + 4) * n + 2 * si  # the wrap region
    resw = buf[5]
    st = buf[w]
    hv = buf[w + 1] if st & _W_SEEN else 0  # where the last sample was: bits 0-2 upper outer half, 3-5 lower
    nh = 0
    a = 0
    while a < 3:
        if (resw >> (2 * a)) & 3 > 1:
            a += 1
            continue
        v = x if a == 0 else y if a == 1 else z
        hi = 1 if v >= _HALF else 0
        lo = 1 if v < -_HALF else 0
        nh |= (hi << a) | (lo << (a + 3))
        up = (st >> a) & 1
        dn = (st >> (a + 3)) & 1
        if (hv >> a) & 1 and lo:  # from the upper half straight to the lower: up across +32767, or back
            if dn:
                dn = 0
            else:
                up = 1
        elif (hv >> (a + 3)) & 1 and hi:  # down across -32768, or back from above +32767
            if up:
                up = 0
            else:
                dn = 1
        elif up and v > _NOWRAP or dn and v < -_NOWRAP:
            up = dn = 0  # a value a wrapped axis cannot read: the jump was the field's own
        st = (st & ~((1 << a) | (8 << a))) | (up << a) | (dn << (a + 3))
        a += 1
    buf[w] = st | _W_SEEN
    buf[w + 1] = nh
    return st & 0x3F


def _put16(raw, off, v):
    raw[off] = v & 0xFF
    raw[off + 1] = (v >> 8) & 0xFF


def rm_process(buf, status, raw, flt):
    """After the RM pass: decode, flag, filter and write the frame's status (assigned: a measuring sensor's
    status is 0 until here) and raw bytes of every sensor in the common case, as scanner.py's per-sensor
    path does; mark the others in attn, leaving their status alone. ``flt`` is the scanner's MovingAverage.
    Returns the number marked."""
    n = buf[2]  # the layout above
    m = 3 * n
    res = HEADER + 8 * m
    rx = res + m
    hl = rx + RX * n
    burst = buf[4] & F_BURST
    # with the temperature (F_TEMP) the answer is status, T, X, Y, Z: 8 data bytes (D = 3), X at +3
    dd = 3 if buf[4] & F_TEMP else 2
    xo = 2 if dd == 3 else 0
    gate = hl if burst else hl + n
    special = hl + 2 * n
    attn = hl + 3 * n
    resw = buf[5]
    r0 = resw & 3
    r1 = (resw >> 2) & 3
    r2 = (resw >> 4) & 3
    n_ops = buf[0] | (buf[1] << 8)
    n_attn = 0
    k = 0
    j = HEADER + 4 * m
    while k < n_ops:
        si = buf[j + 3]
        if si != MUX and buf[gate + si]:
            b = rx + RX * si
            r = buf[b]
            # (burst: a status without BURST_MODE is a chip that left burst mode: SB again, per sensor)
            if (
                buf[special + si]
                or buf[res + k] != OK
                or r & _ST_RS
                or (r & _ST_ERROR and not burst)
                or (burst and not r & _ST_BURST)
            ):
                buf[attn + si] = 1
                n_attn += 1
            elif r & _ST_ERROR:
                status[si] = _F_STALE  # burst: no new sample since the last read
            elif (r & 3) != dd:
                status[si] = _F_STALE  # D1:D0 says not the data bytes asked for: no new data
            else:
                b += xo
                x = _decode((buf[b + 1] << 8) | buf[b + 2], r0)
                y = _decode((buf[b + 3] << 8) | buf[b + 4], r1)
                z = _decode((buf[b + 5] << 8) | buf[b + 6], r2)
                off = 6 * si
                wr = wrapped(buf, si, x, y, z)
                if wr or _saturated(x, r0) or _saturated(y, r1) or _saturated(z, r2):
                    status[si] = _F_SATURATED
                    flt.reset(si)
                    _put16(raw, off, 32767 if wr & 1 else -32768 if wr & 8 else x)
                    _put16(raw, off + 2, 32767 if wr & 2 else -32768 if wr & 16 else y)
                    _put16(raw, off + 4, 32767 if wr & 4 else -32768 if wr & 32 else z)
                else:
                    status[si] = _F_FILLING if flt.push(si, x, y, z) else 0
                    _put16(raw, off, flt.x)
                    _put16(raw, off + 2, flt.y)
                    _put16(raw, off + 4, flt.z)
        k += 1
        j += 4
    return n_attn


# The viper versions where a native emitter exists (wire.py tried the import once).
_sv = wire.scan_viper
sm_check_fast = _sv.sm_check if _sv else sm_check
rm_process_fast = _sv.rm_process if _sv else rm_process
IMPL = "viper" if _sv else "python"
