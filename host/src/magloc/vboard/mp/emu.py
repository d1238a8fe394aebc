"""Register-level MLX90393 and TCA9548A emulators on a virtual I2C bus, written from the datasheets.

Sources: the MLX90393 datasheet Rev003 (Melexis, 14 Sep 2017; "DS" below, with its table, figure or
page) and the TCA9548A datasheet SCPS207F (TI). This module shares no constant or formula with
firmware/: it is the stand-in for a real chip, so it must be able to catch the firmware's own
assumptions. Where the datasheet gives a range (oscillator, T_STBY), each emulated chip draws or is
given its own value; the fault knobs (``Board``) push a chip to the corners.

Time is virtual: every transaction advances the clock by its bus time (9 clocks a byte plus one each
for START, repeated START and STOP), and ``sleep_us`` advances it too. 32-bit clean: every clock,
timestamp and counter on the steady-state path stays below 2**30 (chip times are µs ticks compared
modulo 2**30, the sub-µs remainder of bus time is kept apart), and no float is made per transaction,
so on a 32-bit MicroPython the emulator allocates nothing and a benchmark's count is the firmware's.
MicroPython ∩ CPython subset; imported flatly (this directory on sys.path).
"""

import time

_M30 = 0x3FFFFFFF
_HALF30 = 0x20000000
_ENODEV = 19  # address NACK (MicroPython SoftI2C / esp32)
_EIO = 5  # data NACK or bus error (MicroPython rp2)
_ETIMEDOUT = 110  # SCL held low: clock-stretch timeout
# machine.I2C(..., timeout=50000): MicroPython's default transfer timeout, µs (rp2 and esp32 ports)
I2C_TIMEOUT_US = 50000

# Status byte (DS p.13, "Status byte"): BURST_MODE, WOC_MODE, SM_MODE, ERROR, SED, RS, D1:D0.
_BURST = 0x80
_WOC = 0x40
_SMM = 0x20
_ERR = 0x10
_RS = 0x04

# Sensitivity, HALLCONF = 0xC, RES = 0 (DS Table 14), in nT/LSB for GAIN_SEL 0..7: X/Y and Z.
# Each RES step doubles it (the table's other columns; its GAIN 1 / RES 3 cell, 4.840, is a typo
# for 8 x 0.601 and is not used).
SENS_XY_NT = (751, 601, 451, 376, 300, 250, 200, 150)
SENS_Z_NT = (1210, 968, 726, 605, 484, 403, 323, 242)

# Output range (DS Table 18): RES 0/1 two's complement; RES 2 unsigned, zero 0x8000, usable +-22000;
# RES 3 unsigned, zero 0x4000, usable +-11000. The ADC spans about 17.4 bits (DS p.11), i.e. about
# +-88000 counts at RES 0: RES 0/1 hit the 16-bit limit before the ADC does.
_ADC_RES0 = 88000
_ZERO = (0, 0, 0x8000, 0x4000)
_USABLE = (32767, 32767, 22000, 11000)

# Timing (DS Table 7, p.10), µs at the nominal oscillator: T_STBY 400/500/600 (min/typ/max) on the
# IDLE -> STBY transition of single-measurement mode, T_ACTIVE 8, per magnetic axis
# T_CONVM = (2 + 2**DIG_FILT) * 2**OSR * 64, temperature T_CONVT = 2**OSR2 * 192. Burst mode has no
# T_STBY; its interval is BURST_DATA_RATE * 20 ms on the low-power oscillator (DS p.10 note 5).
_T_STBY_TYP = 500
_T_STBY_MIN = 400
_T_STBY_MAX = 600
_T_ACTIVE = 8
_T_UNIT = 64
_T_TEMP = 192
_T_INTERVAL = 20000

# Power-on register values: reg 0 HALLCONF 0xC, GAIN_SEL 7 (DS p.26 defaults); reserved bits 15:9
# of reg 0 get a pattern so tests see that a driver keeps them. reg 1 and reg 2 are 0 (reg 2 = 0 is
# OSR 0 / DIG_FILT 0, a forbidden pair). TREF at 0x24.
_POR = ((0, 0x607C), (1, 0x0000), (2, 0x0000), (0x24, 0xB668))
_TCMP_EN = 0x0400  # reg 1 bit 10 (DS p.26)

# Temperature (Rev002 p.1 thermal specification; the same in later revisions): 45.2 LSB/°C, 46244 at 25 °C; TREF
# (reg 0x24) is the reading at 35 °C, 46244 + 10 x 45.2 = 46696 (0xB668). Thermal drift (datasheet revision 011,
# Table 9, magnetic specification; not checked against Rev003's text): the offset at 0 mT moves by less than
# +-1000 LSB from its 25 °C value over the temperature range (GAIN_SEL 7, RES 0; "the highest gradient typically
# occurs at 85 °C"), the sensitivity stays within a +-3 % band around its 25 °C value. A chip's drift is given as
# its value at 85 °C (``tc_off_nt``, ``tc_sens_10ppm``) and a shape: "quad" (u**2: no slope at 25 °C, the
# steepest at 85 °C, as the note says) or "lin" (the band's straight line, the worst case near 25 °C).
_T_REF = 46696
_T_85 = 600  # deci-°C from 25 °C to 85 °C
ORDER_BASE = (0x0C, 0x10, 0x14, 0x18)  # address base per ordering code (DS p.21), + A1 A0


def _tdiff(a, b):
    """a - b for µs ticks modulo 2**30 (spans under 2**29)."""
    d = (a - b) & _M30
    return d - 0x40000000 if d >= _HALF30 else d


# The firmware's own time between two calls into the emulated hardware is tens of µs in a cycle; a span
# this long on the host is the process not running (VirtualClock.enter).
_CPU_GAP_US = 5000


def _host_us():
    # the interpreter's own µs clock (wraps; compared with _host_diff only)
    if hasattr(time, "ticks_us"):
        return time.ticks_us()
    return time.perf_counter_ns() // 1000


def _host_diff(a, b):
    if hasattr(time, "ticks_diff"):
        return time.ticks_diff(a, b)
    return a - b


def reference_us(rounds=10):
    """A fixed reference workload (integer arithmetic and buffer writes, like the scan loop's), µs: the
    fastest of ``rounds`` (the fastest: a shared host only ever slows a round down). The CPU cost model
    (VirtualClock.set_cpu) scales by it, so a figure measured on one host and day applies on another."""
    buf = bytearray(256)
    best = -1
    for _ in range(rounds):
        acc = 1
        r0 = _host_us()
        for i in range(20000):
            acc = (acc * 31 + i) & 0xFFFF
            buf[i & 255] = acc & 0xFF
        d = _host_diff(_host_us(), r0)
        if best < 0 or d < best:
            best = d
    return best


class WatchdogReset(BaseException):
    """The emulated watchdog expired: the board resets (vboard_main.run starts the firmware again). Not an
    Exception: the firmware's own handlers must not catch it, as they cannot stop a real reset."""


class VirtualWDT:
    """machine.WDT on the virtual clock: ``feed()``; WatchdogReset once ``timeout_ms`` of virtual time pass
    without one (checked at every advance of the clock)."""

    def __init__(self, clock, timeout_ms):
        self.clock = clock
        self.timeout_us = timeout_ms * 1000
        self.last = clock.us
        clock.wdt = self

    def feed(self):
        self.last = self.clock.us


class VirtualClock:
    """Virtual µs clock with the MicroPython ``time`` API subset the firmware uses.

    ``us`` is µs since boot modulo 2**30 and ``frac_ns`` the sub-µs rest, so no value reaches 2**30.
    ``realtime=True`` paces virtual time to wall time; ``limit_us`` ends the run (SystemExit) once
    virtual time passes it.

    The CPU cost model (``set_cpu``, off by default): virtual time counts the bus and the sleeps only, not
    the interpreter's own time, which on an RP2040 is a large part of a cycle. With it on, every time the
    firmware calls into the emulated hardware (the bus, the clock) the host time it spent since its last
    call is charged to the virtual clock, scaled to RP2040 time (``cpu_host_us`` sums the host µs). The
    emulator's own time is never charged.
    """

    def __init__(self, realtime=False, limit_us=0):
        self.wdt = None  # a VirtualWDT, once the firmware starts one
        self.cpu_milli = 0  # virtual µs charged per 1000 host µs of the firmware's own time (0: off)
        self.cpu_host_us = 0
        self._mark = 0
        self.us = 0
        self.frac_ns = 0
        self.wraps = 0
        self.realtime = realtime
        self.limit_us = limit_us
        self._wall0 = None
        self.on_advance = None  # callback(ticks_us), e.g. the fault schedule

    def set_cpu(self, factor, ref_us=0):
        """Charge the firmware's own time: ``factor`` RP2040 µs per host µs, as measured with a reference
        workload taking ``ref_us`` on the measuring host (scaled by this host's now; 0: unscaled).
        magloc.vboard.rp2040_figures holds the factor the emulated RP2040 measured."""
        f = float(factor)
        if ref_us:
            f *= ref_us / reference_us()
        self.cpu_milli = int(f * 1000 + 0.5)
        self._mark = _host_us()

    def enter(self):
        """The firmware calls into the emulated hardware: charge its time since it last came back. A span
        over _CPU_GAP_US is the host pausing this process (a shared machine), not the firmware: not charged."""
        if self.cpu_milli:
            d = _host_diff(_host_us(), self._mark)
            if 0 < d < _CPU_GAP_US:
                self.cpu_host_us += d
                self.advance(d * self.cpu_milli // 1000, 0)

    def leave(self):
        """Back to the firmware: its time counts from here."""
        if self.cpu_milli:
            self._mark = _host_us()

    def now_us(self):
        """µs since boot (a long int after 2**30 µs, 17.9 min: not on the steady-state path)."""
        return self.us if not self.wraps else (self.wraps << 30) + self.us

    def ticks_us(self):
        if self.cpu_milli:
            self.enter()
            self.leave()
        return self.us

    def ticks_diff(self, a, b):
        return _tdiff(a, b)

    def ticks_add(self, a, b):
        return (a + b) & _M30

    def sleep_us(self, us):
        self.enter()
        if us > 0:
            self.advance(us, 0)
        self.leave()

    def sleep_ms(self, ms):
        self.sleep_us(ms * 1000)

    def advance(self, us, ns):
        f = self.frac_ns + ns
        if f >= 1000:
            us += f // 1000
            f %= 1000
        self.frac_ns = f
        u = self.us + us
        if u > _M30:
            u &= _M30
            self.wraps += 1
        self.us = u
        w = self.wdt
        if w is not None and _tdiff(u, w.last) > w.timeout_us:
            self.wdt = None  # a reset stops the watchdog; the restarted firmware starts its own
            raise WatchdogReset()
        if self.on_advance is not None:
            self.on_advance(u)
        if self.limit_us and (u > self.limit_us or self.wraps) and self.now_us() > self.limit_us:
            raise SystemExit(0)
        if self.realtime:
            self._pace()

    def _pace(self):
        if hasattr(time, "ticks_us"):
            now = time.ticks_us()
            if self._wall0 is None:
                self._wall0 = time.ticks_add(now, -self.us)
            ahead = time.ticks_diff(self.us, time.ticks_diff(now, self._wall0))
            if ahead > 2000:
                time.sleep_us(ahead)
        else:
            now = time.perf_counter()
            t = self.now_us() / 1e6
            if self._wall0 is None:
                self._wall0 = now - t
            ahead = t - (now - self._wall0)
            if ahead > 0.002:
                time.sleep(ahead)


class Thermal:
    """The board's temperature in centi-°C: ``t0_c``, rising linearly by ``warm_c`` over ``warm_s`` seconds of
    virtual time, then constant (a warm-up). Integer arithmetic in 10 ms steps: no float, no long int."""

    def __init__(self, clock, t0_c=25, warm_c=0, warm_s=600):
        self.clock = clock
        self.t0 = int(round(t0_c * 100))
        self.dt = int(round(warm_c * 100))
        self.ramp = max(1, int(warm_s * 100))

    def cc(self):
        if not self.dt:
            return self.t0
        c = self.clock
        k = c.wraps * 107374 + c.us // 10000  # 10 ms steps since boot (2**30 µs = 107 374 steps)
        return self.t0 + (self.dt if k >= self.ramp else self.dt * k // self.ramp)


class StaticFields:
    """Constant field per sensor (scan index), nT in the sensor's own axes."""

    def __init__(self, n):
        self.f = [0] * (3 * n)

    def set(self, i, bx, by, bz):
        self.f[3 * i] = bx
        self.f[3 * i + 1] = by
        self.f[3 * i + 2] = bz

    def field(self, i, axis, t_us):
        return self.f[3 * i + axis]


FIELD_MAGIC = b"MLXF"
FIELD_HEADER = 24


class FileFields:
    """Per-time-step fields from a binary file (format in firmware/README.md, "Field file").

    Header (24 bytes, little-endian): magic "MLXF", u8 version = 1, u8 flags (bit 0: loop instead of
    clamping at the last step), u16 reserved = 0, u32 n_steps, u32 n_sensors, u32 dt_us, u32 reserved.
    Then n_steps x n_sensors x 3 int32 nT (X, Y, Z in each sensor's own axes, scan order). The field
    at virtual time t is step floor(t / dt). Only one step's row is held in memory.
    """

    def __init__(self, path, loop=None):
        self.fh = open(path, "rb")
        h = bytearray(FIELD_HEADER)
        if self.fh.readinto(h) != FIELD_HEADER or bytes(h[0:4]) != FIELD_MAGIC or h[4] != 1:
            self.fh.close()
            raise ValueError("not a version-1 MLXF field file")
        self.loop = bool(h[5] & 1) if loop is None else loop
        self.n_steps = self._i32(h, 8)
        self.n_sensors = self._i32(h, 12)
        self.dt_us = self._i32(h, 16)
        if self.n_steps < 1 or self.n_sensors < 1 or self.dt_us < 1:
            raise ValueError("empty field file")
        self.row = bytearray(12 * self.n_sensors)
        self.step = -1

    @staticmethod
    def _i32(b, o):
        # Signed, and a small int for |v| < 2**30 (1 T in nT): the top byte goes in signed.
        t = b[o + 3]
        return b[o] | (b[o + 1] << 8) | (b[o + 2] << 16) | ((t - 256 if t & 0x80 else t) << 24)

    def close(self):
        self.fh.close()

    def field(self, i, axis, t_us):
        if i >= self.n_sensors:
            return 0
        k = t_us // self.dt_us
        if k >= self.n_steps:
            k = k % self.n_steps if self.loop else self.n_steps - 1
        if k != self.step:
            self.fh.seek(FIELD_HEADER + k * len(self.row))
            self.fh.readinto(self.row)
            self.step = k
        return self._i32(self.row, 12 * i + 4 * axis)


def write_field_file(path, steps, dt_us, loop=False):
    """Write a field file. ``steps``: a list over time of lists over sensors of (bx, by, bz) nT."""
    import struct

    n = len(steps[0])
    with open(path, "wb") as f:
        f.write(FIELD_MAGIC + struct.pack("<BBHIIII", 1, 1 if loop else 0, 0, len(steps), n, dt_us, 0))
        for row in steps:
            for b in row:
                f.write(struct.pack("<iii", int(b[0]), int(b[1]), int(b[2])))


class Rng:
    """Two 16-bit xorshift generators combined (all values < 2**16: no long int on 32-bit ports)."""

    def __init__(self, seed):
        self.a = (seed * 40503 + 1) & 0xFFFF or 1
        self.b = (seed * 10007 + 7) & 0xFFFF or 3

    def byte(self):
        a = self.a
        a ^= (a << 7) & 0xFFFF
        a ^= a >> 9
        a ^= (a << 8) & 0xFFFF
        self.a = a
        b = self.b
        b ^= (b << 4) & 0xFFFF
        b ^= b >> 3
        b ^= (b << 7) & 0xFFFF
        self.b = b
        return (a ^ (b >> 3)) & 0xFF

    def uniform(self, lo, hi):
        """An int in [lo, hi] (start-up only)."""
        v = (self.byte() << 8) | self.byte()
        return lo + v * (hi - lo + 1) // 65536

    def gauss(self, sigma):
        """N(0, sigma) as an int: 12 uniform bytes (Irwin-Hall), sum*2 - 12*255 has RMS ~ 512."""
        s = 0
        for _ in range(12):
            s += self.byte()
        return (2 * s - 3060) * sigma // 512


class ChipSpec:
    """One chip's part-to-part values and fault knobs (the ``Board`` fills them from the world map).

    ``osc_permille`` main oscillator against nominal (DS: +-5 % trim, +-5 % drift: 900..1100; 1100 is
    a chip 10 % slow); ``lp_osc_permille`` the low-power oscillator of the burst interval;
    ``t_stby_us`` 400..600; ``offset_nt`` and ``gain_permille`` per axis; ``noise_nt`` a 4 x 8 x 3
    table of RMS noise per (OSR, DIG_FILT, axis) or None; ``code`` the ordering code 0..3 (address
    base 0x0C/0x10/0x14/0x18); ``tcmp_on`` TCMP_EN = 1 at power-up; ``res0_wrap`` RES 0/1 wrap
    beyond the 16-bit range instead of clipping; ``nack`` the chip answers its address but NACKs the
    data (EIO); ``self_reset_us`` the chip resets itself (power-on) every this many µs (0: never).
    """

    def __init__(self):
        self.osc_permille = 1000
        self.lp_osc_permille = 1000
        self.t_stby_us = _T_STBY_TYP
        self.offset_nt = (0, 0, 0)
        self.gain_permille = (1000, 1000, 1000)
        self.noise_nt = None
        self.code = 0
        self.tcmp_on = False
        self.res0_wrap = False
        self.nack = False
        self.self_reset_us = 0
        self.tc_off_nt = (0, 0, 0)  # offset change at 85 °C from 25 °C, nT (datasheet: |.| < 1000 LSB)
        self.tc_sens_10ppm = (0, 0, 0)  # sensitivity change at 85 °C, 10 ppm (datasheet: within +-3 %)
        self.tc_quad = True  # drift shape: u**2 (True) or u


def drift_terms(spec, tc, doff, dsens):
    """A chip's thermal drift at tc (centi-°C): the offset change per axis into doff (nT) and the sensitivity
    change into dsens (10 ppm), from its values at 85 °C and its shape (the table above the ChipSpec knobs)."""
    u = (tc - 2500) // 10  # deci-°C from 25 °C
    q = u * u // (_T_85 * _T_85 // 1000) if spec.tc_quad else u * 1000 // _T_85  # permille of the 85 °C value
    for a in range(3):
        doff[a] = spec.tc_off_nt[a] * q // 1000
        dsens[a] = spec.tc_sens_10ppm[a] * q // 1000


class MLX90393Emu:
    """One MLX90393: command decoding, status rules, registers, conversion timing, output encoding."""

    def __init__(self, addr, index, fields, spec=None, seed=1):
        self.addr = addr
        self.index = index  # scan index into the field source
        self.fields = fields
        self.spec = spec or ChipSpec()
        self.rng = Rng(seed)
        self.present = True
        self.force_sat = 0  # +1 / -1: the field is driven far beyond the positive / negative range
        self.thermal = None  # the board's Thermal (None: 25 °C)
        self._tc = 2500  # the temperature the drift terms below are for, centi-°C
        self._doff = [0, 0, 0]  # offset drift now, nT per axis
        self._dsens = [0, 0, 0]  # sensitivity drift now, 10 ppm per axis
        self.regs = [0] * 64
        self.resp = bytearray(9)
        self.resp_n = 0
        self.n_sm = self.n_rm = self.n_other = 0
        self.n_reset = 0  # power-on resets so far (self-resets included)
        self.power_on(0)

    def power_on(self, now):
        r = self.regs
        for k in range(64):
            r[k] = 0
        for k, v in _POR:
            r[k] = v
        if self.spec.tcmp_on:
            r[1] |= _TCMP_EN
        self.mode = 0  # 0 idle, 1 single measurement, 2 burst / WOC
        self.rs = True  # RS in the first status byte read after a reset (DS p.13)
        self.t_start = now  # SM: when it started; burst: when the first conversion started
        self.ready = False  # SM: a measurement is ready and unread
        self.t_sample = 0  # when the ready measurement sampled the field
        self.axes = 0
        self.burst_read = 0  # burst: conversions read so far
        self.t_power = now
        self.n_reset += 1

    # --- timing (DS Table 7) -------------------------------------------------------------
    def _scale(self, us, permille):
        return us * permille // 1000

    def _tconv_core(self, axes):
        """T_ACTIVE + m * T_CONVM (+ T_CONVT) at this chip's oscillator, µs."""
        r2 = self.regs[2]
        osr = r2 & 3
        df = (r2 >> 2) & 7
        m = ((axes >> 1) & 1) + ((axes >> 2) & 1) + ((axes >> 3) & 1)
        t = _T_ACTIVE + m * (2 + (1 << df)) * (1 << osr) * _T_UNIT
        if axes & 1 or self.regs[1] & _TCMP_EN:  # TCMP_EN forces a temperature conversion (DS p.26)
            t += (1 << ((r2 >> 11) & 3)) * _T_TEMP
        return self._scale(t, self.spec.osc_permille)

    def _tconv_sm(self, axes):
        s = self.spec
        stby = self._scale(s.t_stby_us, s.osc_permille)
        stby = _T_STBY_MIN if stby < _T_STBY_MIN else _T_STBY_MAX if stby > _T_STBY_MAX else stby
        return stby + self._tconv_core(axes)

    def _burst_period(self):
        # ODR = 1 / (T_CONV_BURST + T_INTERVAL) (DS p.10 note 5)
        bdr = self.regs[1] & 0x3F
        return self._tconv_core(self.axes) + self._scale(bdr * _T_INTERVAL, self.spec.lp_osc_permille)

    def _settle(self, now):
        """Bring the state up to now: an SM conversion that finished; a self-reset that was due."""
        s = self.spec
        if s.self_reset_us and _tdiff(now, self.t_power) >= s.self_reset_us:
            self.power_on(now)
        if self.mode == 1 and _tdiff(now, self.t_start) >= self._tconv_sm(self.axes):
            self.mode = 0  # conversion done: back to IDLE, data held until read
            self.ready = True
            self.t_sample = self.t_start

    # --- status and output ---------------------------------------------------------------
    def _status(self, err, d):
        m = self.mode
        st = (_BURST if m == 2 else 0) | (_SMM if m == 1 else 0) | (d & 3)
        if err:
            st |= _ERR
        if self.rs:
            st |= _RS
            self.rs = False
        return st

    def temp_cc(self):
        """The chip's temperature now, centi-°C (the board's), with its drift terms brought up to it."""
        tc = self.thermal.cc() if self.thermal is not None else 2500
        if tc != self._tc:
            self._tc = tc
            drift_terms(self.spec, tc, self._doff, self._dsens)
        return tc

    def temp_word(self):
        """The temperature output word (45.2 LSB/°C, TREF at 35 °C)."""
        return (_T_REF + 452 * (self.temp_cc() - 3500) // 1000) & 0xFFFF

    def _word(self, axis, t_us):
        """Output word of one axis (0 X, 1 Y, 2 Z) for a measurement that sampled the field at t_us."""
        r2 = self.regs[2]
        gain = (self.regs[0] >> 4) & 7
        res = (r2 >> (5 + 2 * axis)) & 3
        s = self.spec
        if self.force_sat:
            c = (_ADC_RES0 if self.force_sat > 0 else -_ADC_RES0) >> res
        else:
            self.temp_cc()
            b = self.fields.field(self.index, axis, t_us) + s.offset_nt[axis] + self._doff[axis]
            nt = s.noise_nt
            if nt is not None:
                b += self.rng.gauss(nt[r2 & 3][(r2 >> 2) & 7][axis])
            g = s.gain_permille[axis]
            if g != 1000:
                b += b * (g - 1000) // 1000
            d = self._dsens[axis]
            if d:
                b += (b // 1000) * d // 100  # 10 ppm units; b // 1000 keeps the product a small int
            # counts = round(b / (sens * 2**RES)), halves up; the ADC clips first (DS p.11)
            q = (SENS_Z_NT if axis == 2 else SENS_XY_NT)[gain] << res
            c = (2 * b + q) // (2 * q)
            lim = _ADC_RES0 >> res
            if c > lim:
                c = lim
            elif c < -lim:
                c = -lim
        if res <= 1 and self.regs[1] & _TCMP_EN:
            zero = 0x8000  # TCMP_EN = 1: RES 0/1 unsigned around 0x8000 (DS p.26, Table 18)
        else:
            zero = _ZERO[res]
        u = _USABLE[res]
        if res <= 1 and s.res0_wrap:
            return (zero + c) & 0xFFFF
        if c > u:
            c = u
        elif c < -u - (1 if res <= 1 else 0):
            c = -u - (1 if res <= 1 else 0)
        return (zero + c) & 0xFFFF

    # --- commands (DS Table 11) ----------------------------------------------------------
    def command(self, now, c0, arg, nargs):
        """Execute command byte c0 (argument bytes packed in arg) at µs tick now; the response
        (status + data) lands in self.resp[0:resp_n]."""
        self._settle(now)
        _OPS[c0 >> 4](self, now, c0, arg, nargs)

    def _one(self, err):
        self.resp[0] = self._status(err, 0)
        self.resp_n = 1

    def _nop(self, now, c0, arg, nargs):
        self.n_other += 1
        self._one(c0 & 0x0F != 0)

    def _unknown(self, now, c0, arg, nargs):
        self.n_other += 1
        self._one(True)  # ACKed (the chip ACKs any command byte) but rejected

    def _start(self, now, c0, arg, nargs):
        self.n_sm += 1
        z = c0 & 0x0F
        if z == 0:
            z = (self.regs[1] >> 6) & 0x0F  # BURST_SEL when the nibble is 0 (DS p.13)
        if self.mode != 0 or z == 0:
            self._one(True)  # a mode change is rejected while another mode runs
            return
        self.axes = z
        self.t_start = now
        if c0 >> 4 == 3:
            self.mode = 1
            self.ready = False
        else:
            self.mode = 2
            self.burst_read = 0
        self._one(False)

    def _rm(self, now, c0, arg, nargs):
        self.n_rm += 1
        resp = self.resp
        z = c0 & 0x0F
        if z == 0:
            z = self.axes
        nw = (z & 1) + ((z >> 1) & 1) + ((z >> 2) & 1) + ((z >> 3) & 1)
        t = -1
        if self.mode == 0 and self.ready:
            self.ready = False
            t = self.t_sample
        elif self.mode == 2:
            core = self._tconv_core(self.axes)
            el = _tdiff(now, self.t_start)
            if el >= core:
                p = self._burst_period()
                k = (el - core) // p + 1  # conversions completed so far
                if k > self.burst_read:
                    self.burst_read = k
                    t = (self.t_start + (k - 1) * p) & _M30
        # RM with no new data (not ready, or read already) sets ERROR (DS p.19)
        ok = t >= 0 and (z & ~self.axes & 0x0F) == 0 and nw > 0
        resp[0] = self._status(not ok, nw - 1 if ok else 0)
        j = 1
        if ok:
            if z & 1:
                w = self.temp_word()
                resp[1] = w >> 8
                resp[2] = w & 0xFF
                j = 3
            for axis in range(3):
                if z & (2 << axis):
                    w = self._word(axis, t)
                    resp[j] = w >> 8
                    resp[j + 1] = w & 0xFF
                    j += 2
        else:
            for k in range(1, 9):
                resp[k] = 0
            j = 1 + 2 * nw
        self.resp_n = j

    def _rr(self, now, c0, arg, nargs):
        self.n_other += 1
        v = self.regs[(arg >> 2) & 0x3F]
        resp = self.resp
        resp[0] = self._status(nargs < 1 or self.mode == 2, 0)  # RR is refused while burst runs
        resp[1] = v >> 8
        resp[2] = v & 0xFF
        self.resp_n = 3

    def _wr(self, now, c0, arg, nargs):
        self.n_other += 1
        reg = arg & 0xFC
        reg >>= 2
        bad = nargs < 3 or reg >= 0x20 or self.mode == 2  # 0x20..0x3F: the Melexis area
        if not bad:
            self.regs[reg] = (arg >> 8) & 0xFFFF
        self._one(bad)

    def _ex(self, now, c0, arg, nargs):
        self.n_other += 1
        self.mode = 0
        self._one(False)

    def _rt(self, now, c0, arg, nargs):
        self.n_other += 1
        burst = self.mode == 2
        self.power_on(now)
        if burst:
            self.mode = 2  # "reset will NOT reset the burst mode flag" (only EX leaves it)
        self._one(False)

    # --- bus side ------------------------------------------------------------------------
    def mem_read(self, now, mbytes, nbytes, buf):
        self.command(now, mbytes[0], mbytes[1], nbytes - 1)
        self.read(now, buf)

    def write(self, now, buf):
        n = len(buf)
        if n == 0:
            return
        arg = 0
        for k in range(1, n if n < 4 else 4):  # at most three argument bytes (WR): < 2**24
            arg = (arg << 8) | buf[k]
        self.command(now, buf[0], arg, n - 1)

    def spec_nack(self):
        return self.spec.nack

    def read(self, now, buf):
        r = self.resp
        n = self.resp_n
        for k in range(len(buf)):
            buf[k] = r[k] if k < n else 0xFF  # past the response the bus floats high


# Command table by the high nibble of the command byte (DS Table 11), shared by all chips.
_OPS = [MLX90393Emu._unknown] * 16
_OPS[0x0] = MLX90393Emu._nop
_OPS[0x1] = MLX90393Emu._start  # SB
_OPS[0x2] = MLX90393Emu._start  # SW (wake-up on change): accepted as a mode, converts like burst
_OPS[0x3] = MLX90393Emu._start  # SM
_OPS[0x4] = MLX90393Emu._rm
_OPS[0x5] = MLX90393Emu._rr
_OPS[0x6] = MLX90393Emu._wr
_OPS[0x8] = MLX90393Emu._ex
_OPS[0xD] = MLX90393Emu._nop  # HR (memory recall): nothing to recall here
_OPS[0xE] = MLX90393Emu._nop  # HS (memory store)
_OPS[0xF] = MLX90393Emu._rt
_OPS = tuple(_OPS)


class TCA9548AEmu:
    """The mux control register (SCPS207F): the last byte written enables channels, bit n = channel n;
    a read returns it; power-up value 0 (all off)."""

    def __init__(self, addr):
        self.addr = addr
        self.mask = 0
        self.present = True
        self.nack = False
        self.chan = [{} for _ in range(8)]  # channel -> {address: device}
        self.n_writes = 0

    def write(self, now, buf):
        if len(buf):
            self.mask = buf[len(buf) - 1]  # "saves the last byte received"
            self.n_writes += 1

    def read(self, now, buf):
        for k in range(len(buf)):
            buf[k] = self.mask

    def spec_nack(self):
        return self.nack

    def mem_read(self, now, mbytes, nbytes, buf):
        self.mask = mbytes[1] & 0xFF if nbytes > 1 else mbytes[0]
        self.n_writes += 1
        self.read(now, buf)


class VirtualI2C:
    """machine.I2C look-alike over emulated devices, advancing a VirtualClock.

    A stuck line: a device holds SDA low (a chip whose read was cut off mid-byte: it waits for clocks to
    finish its byte) or SCL low (a chip stretching the clock for ever). While the holder is connected to the
    main bus (on it, or behind a mux whose channel is enabled) no START gets through: every transfer waits the
    port's timeout (``timeout_us``, MicroPython's default 50 ms) and raises ETIMEDOUT. The line stays stuck
    until the master clears it: ``clock_out`` (nine SCL clocks and a STOP, the I2C bus clear, NXP UM10204
    §3.1.16) releases an SDA holder that the clocks reach; ``reset_muxes`` (the TCA9548A's RESET pin) deselects
    every channel, which cuts a holder behind a mux off the main bus (its own channel stays held).
    ``stuck`` is an SDA holder on the main bus itself; ``hold(dev, scl)`` makes a device behind a mux one.
    """

    def __init__(self, clock, freq=400000, log_limit=0, timeout_us=I2C_TIMEOUT_US):
        self.clock = clock
        self.freq = freq
        self.timeout_us = timeout_us
        self.ns_per_clock = 1000000000 // freq  # 2500 at 400 kHz: a small int
        self.direct = {}  # devices on the main bus (muxes, sensors without mux)
        self.muxes = []
        self.clocks = 0  # SCL clocks so far (bus-time benchmark); wraps at 2**30
        self.xfers = 0
        self.nacks = 0
        self.stuck = False  # SDA held low on the main bus (not behind a mux)
        self.holder = None  # a device behind a mux that holds a line, and which: "sda" or "scl"
        self.held = "sda"
        self.timeouts = 0
        # With SDA held, report a lost arbitration at once (EIO), as the rp2 controller may (its START meets a
        # low SDA), instead of waiting the timeout: the firmware must notice either
        self.arb_eio = False
        self.log = []
        self.log_limit = log_limit  # 0: no log (allocation-free)
        self._mb = bytearray(2)  # command byte + packed arguments of readfrom_mem_into

    def add(self, dev, mux=None, channel=0):
        dev.seg = None if mux is None else (mux, channel)  # where it sits: the main bus, or (mux, channel)
        if mux is None:
            self.direct[dev.addr] = dev
            if isinstance(dev, TCA9548AEmu):
                self.muxes.append(dev)
        else:
            mux.chan[channel][dev.addr] = dev

    # --- a stuck line and its clearing -------------------------------------------------------
    def hold(self, dev, line="sda"):
        """``dev`` holds ``line`` ("sda" or "scl") low from now on (None: the main bus's own SDA holder)."""
        if dev is None or dev.seg is None:
            self.stuck = True
        else:
            self.holder = dev
            self.held = line

    def _connected(self, dev):
        m, ch = dev.seg
        return m.present and m.mask & (1 << ch)

    def lines(self):
        """The line levels a master reads on the main bus: 1 if SDA is low, | 2 if SCL is low (0: idle)."""
        h = self.holder
        v = 1 if self.stuck else 0
        if h is not None and self._connected(h):
            v |= 2 if self.held == "scl" else 1
        return v

    def clock_out(self):
        """Nine SCL clocks with SDA released, then a STOP (bit-banged by the master at this bus's clock): an SDA
        holder that sees them finishes its byte, reads the NACK and lets go. Nothing clocks a held SCL."""
        h = self.holder
        if self.lines() & 2 == 0:
            self.stuck = False
            if h is not None and self._connected(h):
                self.holder = None
        ns = 11 * self.ns_per_clock  # 9 clocks, STOP's set-up and hold
        self.clock.advance(ns // 1000, ns % 1000)

    def reset_muxes(self):
        """A low pulse on every TCA9548A's RESET (SCPS207F: tW(L) >= 6 ns, then 500 ns to SDA clear): its
        registers and I2C state machine reset, every channel deselected."""
        for m in self.muxes:
            m.mask = 0
        self.clock.advance(2, 0)

    def _find(self, addr):
        found = None
        extra = None
        d = self.direct.get(addr)
        if d is not None and d.present:
            found = d
        for m in self.muxes:
            mask = m.mask
            if mask and m.present:
                for ch in range(8):
                    if mask & (1 << ch):
                        d = m.chan[ch].get(addr)
                        if d is not None and d.present:
                            if found is None:
                                found = d
                            else:
                                if extra is None:
                                    extra = [found]
                                extra.append(d)
        return found if extra is None else extra

    def _time(self, nbytes, starts):
        # 9 clocks per byte (8 data + ACK), plus START/repeated START and STOP.
        c = 9 * nbytes + starts + 1
        self.clocks = (self.clocks + c) & _M30
        self.xfers = (self.xfers + 1) & _M30
        ns = c * self.ns_per_clock
        self.clock.advance(ns // 1000, ns % 1000)

    def _begin(self, addr):
        v = self.lines() if self.stuck or self.holder is not None else 0
        if v:
            if self.arb_eio and v == 1:
                self._time(1, 1)
                raise OSError(_EIO)
            self.timeouts += 1
            self.clock.advance(self.timeout_us, 0)  # machine.I2C waits its timeout, then gives up
            raise OSError(_ETIMEDOUT)
        dev = self._find(addr)
        if dev is None:
            self.nacks += 1
            self._time(1, 1)
            self._log(addr, -1, 0)
            raise OSError(_ENODEV)
        if not isinstance(dev, list) and dev.spec_nack():
            self.nacks += 1
            self._time(2, 1)
            raise OSError(_EIO)
        return dev

    def _log(self, addr, kind, n):
        if self.log_limit and len(self.log) < self.log_limit:
            self.log.append((self.clock.now_us(), addr, kind, n))

    def _t_after(self, nbytes):
        # µs tick at which the chip has received nbytes after START (the command executes then)
        c = (9 * nbytes + 1) * self.ns_per_clock + self.clock.frac_ns
        return (self.clock.us + c // 1000) & _M30

    # --- machine.I2C API ---------------------------------------------------------------
    def readfrom_mem_into(self, addr, memaddr, buf, addrsize=8):
        self.clock.enter()
        try:
            return self._readfrom_mem_into(addr, memaddr, buf, addrsize)
        finally:
            self.clock.leave()

    def _readfrom_mem_into(self, addr, memaddr, buf, addrsize=8):
        """addrsize 8 (a command byte) or 16 (command + one argument byte, RR)."""
        dev = self._begin(addr)
        nb = addrsize // 8
        mb = self._mb
        if nb == 1:
            mb[0] = memaddr & 0xFF
            arg = 0
        else:  # RR: 0x50, reg << 2 (the firmware sends no longer memaddr)
            mb[0] = (memaddr >> 8) & 0xFF
            arg = memaddr & 0xFF
        mb[1] = arg
        t = self._t_after(1 + nb)
        if isinstance(dev, list):  # several devices answer: reads are wired-AND
            tmp = bytearray(len(buf))
            for k in range(len(buf)):
                buf[k] = 0xFF
            for d in dev:
                d.mem_read(t, mb, nb, tmp)
                for k in range(len(buf)):
                    buf[k] &= tmp[k]
        else:
            dev.mem_read(t, mb, nb, buf)
        self._time(2 + nb + len(buf), 2)
        self._log(addr, mb[0], len(buf))

    def writeto(self, addr, buf, stop=True):
        self.clock.enter()
        try:
            return self._writeto(addr, buf, stop)
        finally:
            self.clock.leave()

    def _writeto(self, addr, buf, stop=True):
        dev = self._begin(addr)
        t = self._t_after(1 + len(buf))
        if isinstance(dev, list):
            for d in dev:
                d.write(t, buf)
        else:
            dev.write(t, buf)
        self._time(1 + len(buf), 1)
        self._log(addr, 0x100 | (buf[0] if len(buf) else 0), len(buf))
        return len(buf) + 1

    def readfrom_into(self, addr, buf, stop=True):
        self.clock.enter()
        try:
            return self._readfrom_into(addr, buf, stop)
        finally:
            self.clock.leave()

    def _readfrom_into(self, addr, buf, stop=True):
        dev = self._begin(addr)
        t = self.clock.us
        if isinstance(dev, list):
            tmp = bytearray(len(buf))
            for k in range(len(buf)):
                buf[k] = 0xFF
            for d in dev:
                d.read(t, tmp)
                for k in range(len(buf)):
                    buf[k] &= tmp[k]
        else:
            dev.read(t, buf)
        self._time(1 + len(buf), 1)
        self._log(addr, 0x200, len(buf))

    def readfrom(self, addr, n, stop=True):
        b = bytearray(n)
        self.readfrom_into(addr, b, stop)
        return bytes(b)

    def scan(self):
        """Addresses 0x08..0x77 that ACK a zero-length write (as machine.I2C.scan)."""
        out = []
        for a in range(0x08, 0x78):
            if self.lines():
                self.clock.advance(self.timeout_us, 0)
                raise OSError(_ETIMEDOUT)
            self._time(1, 1)
            if self._find(a) is not None:
                out.append(a)
        return out


class BusCtl:
    """What firmware/busclear.PinBusCtl does on a board, on the emulated bus: the lines read (``lines``), the
    nine clocks and STOP (``clock_out``), the muxes' RESET pulse (``reset_muxes``; False when the config names
    no ``mux_reset_pin``: nothing is wired). Each costs its time on the virtual clock: a pin read and the I2C
    set up again about 10 µs; the clocks are VirtualI2C.clock_out's."""

    def __init__(self, bus, reset_wired):
        self.bus = bus
        self.reset_wired = reset_wired

    def lines(self):
        c = self.bus.clock
        c.enter()
        try:
            c.advance(10, 0)
            return self.bus.lines()
        finally:
            c.leave()

    def clock_out(self):
        c = self.bus.clock
        c.enter()
        try:
            c.advance(10, 0)
            self.bus.clock_out()
        finally:
            c.leave()

    def reset_muxes(self):
        if not self.reset_wired:
            return False
        c = self.bus.clock
        c.enter()
        try:
            self.bus.reset_muxes()
        finally:
            c.leave()
        return True


class Board:
    """The emulated hardware of one validated firmware config, plus the fault schedule.

    ``vb`` is the config's optional "vboard" map (the knobs are documented in firmware/README.md):
    "fields" {id: [bx, by, bz] nT}, "seed", "absent" [ids], "noise_nt" (one Gaussian sigma for every
    axis and setting) or "noise_table_nt" (4 x 8 x 3, per OSR, DIG_FILT, axis: the datasheet table the
    host writes, magloc.vboard.world), "chip" {knobs for every chip}, "chips" {id: {knobs}}, "stuck"
    (the I2C line stuck from boot) and "faults" [{"t_us", "op", "sensor"}]. Chip knobs: "clock" (the
    oscillator, permille of nominal, or "random" for a draw in 900..1100), "t_stby_us", "tcmp_on",
    "code" (ordering code 0..3), "res0_wrap", "nack", "self_reset_us", "offset_nt" [x, y, z],
    "gain_permille" [x, y, z]. Fault ops: unplug, replug (power-on: RS, default registers),
    saturate, saturate_neg, unsaturate, glitch (the chip resets itself), exit_burst (the chip leaves burst
    mode without a reset), nack / ack (the chip NACKs
    its data from now / stops), stuck (the chip, or without a sensor a device on the main bus, holds SDA low
    until nine clocks reach it), stuck_scl (the chip holds SCL low for ever), mux_off / mux_on (sensor = mux address),
    stall_out / resume_out (the host stops / resumes reading; needs on_fault).
    """

    def __init__(self, cfg, clock, fields_path=None, loop=None, log_limit=0, on_fault=None):
        vb = cfg.get("vboard") or {}
        self.clock = clock
        self.bus = VirtualI2C(clock, cfg["i2c"]["freq"], log_limit)
        self.bus.stuck = bool(vb.get("stuck", False))  # SDA held on the main bus from boot
        self.bus.arb_eio = bool(vb.get("stuck_eio", False))
        self.busctl = BusCtl(self.bus, cfg.get("mux_reset_pin") is not None)
        sensors = cfg["sensors"]
        n = len(sensors)
        if fields_path:
            self.fields = FileFields(fields_path, loop)
        else:
            self.fields = StaticFields(n)
            fmap = vb.get("fields") or {}
            for i in range(n):
                f = fmap.get(str(sensors[i][0]))
                if f is not None:
                    self.fields.set(i, int(f[0]), int(f[1]), int(f[2]))
        self.mux = {}
        for a in cfg["muxes"]:
            m = TCA9548AEmu(a)
            self.mux[a] = m
            self.bus.add(m)
        self.chips = {}
        self.thermal = Thermal(clock, vb.get("temp_c", 25), vb.get("warm_c", 0), vb.get("warm_s", 600))
        absent = vb.get("absent") or []
        seed = vb.get("seed", 1)
        rng = Rng(seed)
        common = vb.get("chip") or {}
        per = vb.get("chips") or {}
        for i in range(n):
            sid, mux, ch, addr = sensors[i][0], sensors[i][1], sensors[i][2], sensors[i][3]
            knobs = dict(common)
            knobs.update(per.get(str(sid)) or {})
            spec = self._spec(knobs, vb, rng)
            # The chip's own address: its ordering code's base plus the A1/A0 the config implies.
            a = ORDER_BASE[spec.code] + (addr & 3) if "code" in knobs else addr
            chip = MLX90393Emu(a, i, self.fields, spec, seed * 131 + i)
            chip.present = sid not in absent
            chip.thermal = self.thermal
            self.chips[sid] = chip
            self.bus.add(chip, self.mux[mux] if mux else None, ch)
        self.on_fault = on_fault
        self.faults = sorted(vb.get("faults") or [], key=lambda f: f["t_us"])
        self.next_fault = 0
        self._next_us = self.faults[0]["t_us"] if self.faults else -1
        if self.faults:
            clock.on_advance = self._tick

    @staticmethod
    def _spec(k, vb, rng):
        s = ChipSpec()
        c = k.get("clock", 1000)
        s.osc_permille = rng.uniform(900, 1100) if c == "random" else int(c)
        s.lp_osc_permille = int(k.get("lp_clock", s.osc_permille))
        s.t_stby_us = int(k.get("t_stby_us", _T_STBY_TYP))
        s.offset_nt = tuple(int(v) for v in k.get("offset_nt", (0, 0, 0)))
        s.gain_permille = tuple(int(v) for v in k.get("gain_permille", (1000, 1000, 1000)))
        s.code = int(k.get("code", 0))
        s.tcmp_on = bool(k.get("tcmp_on", False))
        s.res0_wrap = bool(k.get("res0_wrap", False))
        s.nack = bool(k.get("nack", False))
        s.self_reset_us = int(k.get("self_reset_us", 0))
        s.tc_quad = k.get("tc_shape", "quad") != "lin"
        off = k.get("tc_off_lsb", (0, 0, 0))
        sens = k.get("tc_sens_ppm", (0, 0, 0))
        # "random": a draw per axis in the datasheet's band (+-1000 LSB at GAIN 7 / RES 0, +-3 %)
        off = [rng.uniform(-1000, 1000) for _ in range(3)] if off == "random" else off
        sens = [rng.uniform(-30000, 30000) for _ in range(3)] if sens == "random" else sens
        s.tc_off_nt = tuple(int(off[a]) * (242 if a == 2 else 150) for a in range(3))
        s.tc_sens_10ppm = tuple(int(v) // 10 for v in sens)
        if vb.get("noise_nt"):
            v = int(vb["noise_nt"])
            s.noise_nt = [[[v, v, v]] * 8] * 4
        elif vb.get("noise_table_nt"):
            s.noise_nt = vb["noise_table_nt"]
        return s

    def _tick(self, now):
        # Fault schedule: one integer compare per clock advance when nothing is due.
        while self._next_us >= 0 and now >= self._next_us:
            f = self.faults[self.next_fault]
            self.next_fault += 1
            self._next_us = self.faults[self.next_fault]["t_us"] if self.next_fault < len(self.faults) else -1
            self.apply(f["op"], f.get("sensor"))

    def apply(self, op, sid=None):
        """Run one fault op now (also callable directly from in-process tests)."""
        chip = self.chips.get(sid)
        now = self.clock.us
        if op == "unplug":
            chip.present = False
        elif op == "replug":
            chip.present = True
            chip.power_on(now)
        elif op == "saturate":
            chip.force_sat = 1
        elif op == "saturate_neg":
            chip.force_sat = -1
        elif op == "unsaturate":
            chip.force_sat = 0
        elif op == "glitch":
            chip.power_on(now)
        elif op == "exit_burst":
            chip.mode = 0  # out of burst without a reset (as an EX would): no RS, registers kept
        elif op == "nack":
            chip.spec.nack = True
        elif op == "ack":
            chip.spec.nack = False
        elif op == "stuck":
            self.bus.hold(chip, "sda")  # (no "unstuck": a held line stays held until the master clears it)
        elif op == "stuck_scl":
            self.bus.hold(chip, "scl")
        elif op == "mux_off":
            self.mux[sid].present = False
        elif op == "mux_on":
            self.mux[sid].present = True
            self.mux[sid].mask = 0
        elif self.on_fault is not None:
            self.on_fault(op, sid)
        else:
            raise ValueError("unknown fault op " + str(op))
