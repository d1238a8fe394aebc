"""The steady-state scan as plans run in one call: bus transactions, their check, decode and filter.

A pass (the SM pass or the RM pass of one cycle) is a *plan*: a bytearray of 4-byte ops, built once while
the set of healthy sensors stays the same (scanner.py rebuilds it on a change):

    addr   7-bit I2C address
    out    the command byte (SM 0x3E, RM 0x4E) or, for a mux op, the TCA9548A control byte
    nrd    bytes read after a repeated START (1: status, 7: status + X Y Z); 0 = a mux write with STOP
    si     the sensor's scan index, or 255 for a mux op

The sensor command goes out exactly as MLX90393.readfrom_mem_into would send it (command byte, repeated
START, read); a mux op as TCA9548A.select would (one byte, STOP). An engine runs a plan: it writes the
bytes read to ``rx[8 * si ...]``, a result per op to ``res`` (_OK, _FAIL: NACK or bus error after the
retries, _TIMEOUT: the bus did not complete, _SKIP: not run) and the ticks_us (mod 2**30) at each op's
end to ``stamps``. An op for sensor si runs only if ``gate[si]`` is non-zero and the last mux op before it
succeeded (else it is _SKIP); mux ops always run. A timeout is not retried.

Engines:
- ``BusEngine`` (here): any machine.I2C-like bus, one call per op. Every port.
- ``rp2i2c.Engine``: the RP2040's I2C controller driven from viper, no interpreter per op (main.py).

Then ``sm_check`` / ``rm_process`` take the results of a whole pass for every sensor whose case is the
common one and mark the others in ``attn`` for the scanner's per-sensor Python code (scanner.py): a
failed op, RS (the chip reset itself), ERROR (except "no new sample" in burst mode), and any sensor whose
``special`` flag is set (first RM after configuring: the CHIP event; consecutive errors pending). What they
do per sensor is what scanner.py's per-sensor path does; the two must match (tests/firmware/test_passes.py
compares them on random input). Their viper versions are in scan_viper.py; this module's Python versions
are used where no native emitter exists (the WebAssembly port) and are the reference. All allocation-free.

Status bits are protocol/SPEC.md §3.2.1 (must match wire.py); decoding and the filter's mean are SPEC
§3.2.2 (must match mlx90393.py MLX90393._decode and scanner.MovingAverage).
"""

from compat import const

OK = const(0)
FAIL = const(1)
TIMEOUT = const(2)
SKIP = const(3)
MUX = const(255)  # si of a mux op

_ETIMEDOUT = const(110)  # machine.I2C's clock-stretch / transfer timeout (rp2, esp32)

# MLX90393 status byte (docs/hardware.md §3); must match mlx90393.py.
_ST_ERROR = const(0x10)
_ST_RS = const(0x04)
# Frame status bits (SPEC §3.2.1); must match wire.py.
_F_STALE = const(0x02)
_F_SATURATED = const(0x04)
_F_FILLING = const(0x20)


class BusEngine:
    """Runs plans on an injected machine.I2C-like bus (readfrom_mem_into, writeto).

    ``bind(rx, n)`` makes the per-sensor memoryviews once, so ``run`` allocates nothing."""

    def __init__(self, i2c, clock):
        self.i2c = i2c
        self.clock = clock
        self._mv1 = None
        self._mv7 = None
        self._masks = {}
        for c in range(8):
            self._masks[1 << c] = bytes((1 << c,))
        self._masks[0] = b"\x00"

    def bind(self, rx, n):
        mv = memoryview(rx)
        self._mv1 = [mv[8 * i : 8 * i + 1] for i in range(n)]
        self._mv7 = [mv[8 * i : 8 * i + 7] for i in range(n)]

    def run(self, plan, n_ops, rx, res, stamps, gate, retries):
        """Run the plan's n_ops ops; returns how many failed (FAIL or TIMEOUT)."""
        i2c = self.i2c
        clock = self.clock  # (clock.ticks_us() each time: a bound method kept in a local is a heap object)
        mv1 = self._mv1
        mv7 = self._mv7
        masks = self._masks
        fails = 0
        routed = True
        k = 0
        j = 0
        while k < n_ops:
            si = plan[j + 3]
            if si != MUX and (not gate[si] or not routed):
                res[k] = SKIP  # gated off, or its mux write failed (it would reach another channel's chip)
            else:
                a = plan[j]
                nrd = plan[j + 2]
                left = retries
                while True:
                    try:
                        if nrd == 0:
                            i2c.writeto(a, masks[plan[j + 1]])
                        elif nrd == 1:
                            i2c.readfrom_mem_into(a, plan[j + 1], mv1[si])
                        else:
                            i2c.readfrom_mem_into(a, plan[j + 1], mv7[si])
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
                stamps[k] = clock.ticks_us()
            k += 1
            j += 4
        return fails


def sm_check(plan, n_ops, rx, res, stamps, status, meas, t_sm, attn):
    """After the SM pass: a sensor whose SM was acknowledged without RS or ERROR is measuring (meas = 1,
    status 0, t_sm = its op's stamp); every other sensor of the plan goes to attn. t_sm[n] (one slot past
    the sensors) gets the first measuring sensor's stamp, or -1. Returns the number marked in attn."""
    n_attn = 0
    first = -1
    k = 0
    j = 0
    while k < n_ops:
        si = plan[j + 3]
        if si != MUX:
            meas[si] = 0
            if res[k] != OK or rx[8 * si] & (_ST_RS | _ST_ERROR):
                attn[si] = 1
                n_attn += 1
            else:
                meas[si] = 1
                status[si] = 0
                t = stamps[k]
                t_sm[si] = t
                if first < 0:
                    first = t
        k += 1
        j += 4
    t_sm[len(t_sm) - 1] = first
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


def _put16(raw, off, v):
    raw[off] = v & 0xFF
    raw[off + 1] = (v >> 8) & 0xFF


def rm_process(plan, n_ops, rx, res, gate, special, attn, status, raw, flt, resw, burst):
    """After the RM pass: decode, flag, filter and write the frame's status (assigned: a measuring sensor's
    status is 0 until here) and raw bytes of every sensor in the common case, as scanner.py's per-sensor
    path does; mark the others in attn, leaving their status alone. ``flt`` is the scanner's
    MovingAverage, ``resw`` RES_X | RES_Y << 2 | RES_Z << 4. Returns the number marked."""
    n_attn = 0
    rx0 = resw & 3
    ry = (resw >> 2) & 3
    rz = (resw >> 4) & 3
    k = 0
    j = 0
    while k < n_ops:
        si = plan[j + 3]
        if si != MUX and gate[si]:
            b = 8 * si
            r = rx[b]
            if special[si] or res[k] != OK or r & _ST_RS or (r & _ST_ERROR and not burst):
                attn[si] = 1
                n_attn += 1
            elif r & _ST_ERROR:
                status[si] = _F_STALE  # burst: no new sample since the last read
            elif (r & 3) != 2:
                status[si] = _F_STALE  # D1:D0 says not 6 data bytes: no new data
            else:
                x = _decode((rx[b + 1] << 8) | rx[b + 2], rx0)
                y = _decode((rx[b + 3] << 8) | rx[b + 4], ry)
                z = _decode((rx[b + 5] << 8) | rx[b + 6], rz)
                off = 6 * si
                if _saturated(x, rx0) or _saturated(y, ry) or _saturated(z, rz):
                    status[si] = _F_SATURATED
                    flt.reset(si)
                    _put16(raw, off, x)
                    _put16(raw, off + 2, y)
                    _put16(raw, off + 4, z)
                else:
                    status[si] = _F_FILLING if flt.push(si, x, y, z) else 0
                    _put16(raw, off, flt.x)
                    _put16(raw, off + 2, flt.y)
                    _put16(raw, off + 4, flt.z)
        k += 1
        j += 4
    return n_attn


def _pick():
    try:
        import scan_viper

        return scan_viper.sm_check, scan_viper.rm_process, "viper"
    except (ImportError, SyntaxError, ValueError):  # no native emitter, or a .mpy for another arch
        return sm_check, rm_process, "python"


sm_check_fast, rm_process_fast, IMPL = _pick()
