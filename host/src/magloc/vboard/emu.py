"""Register-level emulators of the MLX90393 and TCA9548A on a virtual I2C bus.

The bus object has the ``machine.I2C`` methods the firmware uses and is injected as its bus.
Time is virtual: every transaction advances the clock by its bus time at the configured
frequency (9 clocks a byte plus one each for START, repeated START and STOP), and
``sleep_us`` advances it too. Chip facts (commands, status bits, registers, sensitivity,
encodings, conversion time) follow ../shared/reference/hardware-facts.md §1-§5.

The steady-state path (SM/RM/mux writes with static or file fields, noise off, log off)
allocates nothing, so the firmware's allocation benchmark can run on top of it.
MicroPython ∩ CPython subset; imported flatly (this directory on sys.path).
"""

import time

_MASK30 = 0x3FFFFFFF
_ENODEV = 19  # what SoftI2C raises on an address NACK (extmod/machine_i2c.c)

# MLX90393 status bits (DS-p13)
_ST_BURST = 0x80
_ST_SM = 0x20
_ST_ERROR = 0x10
_ST_RS = 0x04

_GAIN_MILLI = (5000, 4000, 3000, 2500, 2000, 1667, 1333, 1000)
# Decoded rails per RES (RES 3's range is UNVERIFIED; must match firmware/mlx90393.py RAIL_*).
_RAIL_LO = (-32768, -32768, -32768, -16384)
_RAIL_HI = (32767, 32767, 32767, 16383)

# Power-on register values. HALLCONF 0xC, GAIN_SEL 7 (hardware-facts §2 defaults). The
# reserved bits 15:9 of reg 0 and 15:13 of reg 2 get a non-zero pattern so tests can see
# that the driver's read-modify-write keeps them (the real values are UNVERIFIED).
REG_DEFAULTS = {0: 0x607C, 1: 0x0000, 2: 0xA000, 0x24: 0xB668}


def lsb_pt(gain_sel, res, z):
    """pT per LSB: base (150 / 242 nT) x gain factor (thousandths) x 2**RES. Same formula as the firmware."""
    return (242 if z else 150) * _GAIN_MILLI[gain_sel] << res


def tconv_ns(osr, dig_filt, n_axes):
    """Datasheet conversion time (hardware-facts §3, RIOT): 816 µs + n·TCONVM, as ns."""
    return 1000 * (816 + n_axes * (67 + 64 * (1 << osr) * (2 + (1 << dig_filt))))


class VirtualClock:
    """Virtual µs clock with the MicroPython ``time`` API subset the firmware uses.

    ``realtime=True`` paces virtual time to wall time (live demos); otherwise it runs as fast
    as the interpreter allows (deterministic tests). ``limit_us`` ends the run (SystemExit)
    once virtual time passes it.
    """

    def __init__(self, realtime=False, limit_us=0):
        self.t_ns = 0
        self.realtime = realtime
        self.limit_ns = limit_us * 1000
        self._wall0 = None
        self.on_advance = None  # callback(now_ns), e.g. the fault schedule

    def now_us(self):
        return self.t_ns // 1000

    def ticks_us(self):
        return (self.t_ns // 1000) & _MASK30

    def ticks_diff(self, a, b):
        d = (a - b) & _MASK30
        if d > 0x1FFFFFFF:
            d -= 0x40000000
        return d

    def ticks_add(self, a, b):
        return (a + b) & _MASK30

    def sleep_us(self, us):
        if us > 0:
            self.advance(us * 1000)

    def sleep_ms(self, ms):
        self.sleep_us(ms * 1000)

    def advance(self, ns):
        self.t_ns += ns
        if self.on_advance is not None:
            self.on_advance(self.t_ns)
        if self.limit_ns and self.t_ns > self.limit_ns:
            raise SystemExit(0)
        if self.realtime:
            self._pace()

    def _pace(self):
        if hasattr(time, "ticks_us"):
            now = time.ticks_us()
            if self._wall0 is None:
                self._wall0 = now - self.t_ns // 1000
            ahead = (self.t_ns // 1000) - time.ticks_diff(now, self._wall0)
            if ahead > 2000:
                time.sleep_us(ahead)
        else:
            now = time.perf_counter()
            if self._wall0 is None:
                self._wall0 = now - self.t_ns / 1e9
            ahead = self.t_ns / 1e9 - (now - self._wall0)
            if ahead > 0.002:
                time.sleep(ahead)


class StaticFields:
    """Constant field per sensor (scan index), nT in the sensor's own axes."""

    def __init__(self, n):
        self.f = [0] * (3 * n)

    def set(self, i, bx, by, bz):
        self.f[3 * i] = bx
        self.f[3 * i + 1] = by
        self.f[3 * i + 2] = bz

    def field(self, i, axis, t_ns):
        return self.f[3 * i + axis]


FIELD_MAGIC = b"MLXF"
FIELD_HEADER = 24


class FileFields:
    """Per-time-step fields from a binary file (format in firmware/README.md, "Field file").

    Header (24 bytes, little-endian): magic "MLXF", u8 version = 1, u8 flags (bit 0: loop
    instead of clamping at the last step), u16 reserved = 0, u32 n_steps, u32 n_sensors,
    u32 dt_us, u32 reserved = 0. Then n_steps x n_sensors x 3 int32 nT (X, Y, Z in each
    sensor's own axes, sensors in scan order). The field at virtual time t is step
    floor(t / dt). Only one step's row is held in memory (the file may exceed the heap).
    """

    def __init__(self, path, loop=None):
        self.fh = open(path, "rb")
        h = bytearray(FIELD_HEADER)
        if self.fh.readinto(h) != FIELD_HEADER or bytes(h[0:4]) != FIELD_MAGIC or h[4] != 1:
            self.fh.close()
            raise ValueError("not a version-1 MLXF field file")
        self.loop = bool(h[5] & 1) if loop is None else loop
        self.n_steps = self._u32(h, 8)
        self.n_sensors = self._u32(h, 12)
        self.dt_ns = self._u32(h, 16) * 1000
        if self.n_steps < 1 or self.n_sensors < 1 or self.dt_ns < 1000:
            raise ValueError("empty field file")
        self.row = bytearray(12 * self.n_sensors)
        self.step = -1

    @staticmethod
    def _u32(b, o):
        return b[o] | (b[o + 1] << 8) | (b[o + 2] << 16) | (b[o + 3] << 24)

    def close(self):
        self.fh.close()

    def field(self, i, axis, t_ns):
        if i >= self.n_sensors:
            return 0
        k = t_ns // self.dt_ns
        if k >= self.n_steps:
            k = k % self.n_steps if self.loop else self.n_steps - 1
        if k != self.step:
            self.fh.seek(FIELD_HEADER + k * len(self.row))
            self.fh.readinto(self.row)
            self.step = k
        o = 12 * i + 4 * axis
        v = self._u32(self.row, o)
        return v - 0x100000000 if v & 0x80000000 else v


def write_field_file(path, steps, dt_us, loop=False):
    """Write a field file. ``steps``: a list over time of lists over sensors of (bx, by, bz) nT."""
    import struct

    n = len(steps[0])
    with open(path, "wb") as f:
        f.write(FIELD_MAGIC + struct.pack("<BBHIIII", 1, 1 if loop else 0, 0, len(steps), n, dt_us, 0))
        for row in steps:
            for b in row:
                f.write(struct.pack("<iii", int(b[0]), int(b[1]), int(b[2])))


class MLX90393Emu:
    """One MLX90393: command decoding, status rules, registers, conversion timing, encoding."""

    def __init__(self, addr, index, fields, noise_nt=0, seed=1):
        self.addr = addr
        self.index = index  # scan index into the field source
        self.fields = fields
        self.noise_nt = noise_nt
        self.rng = (seed * 2654435761 + index * 40503 + 1) & 0xFFFFFFFF or 1
        self.present = True
        self.force_sat = 0  # 0 off, +1 / -1: the field is driven beyond the positive / negative rail
        self.regs = [0] * 64
        self.resp = bytearray(9)
        self.resp_n = 0
        self.n_sm = self.n_rm = self.n_other = 0
        self.power_on()

    def power_on(self):
        r = self.regs
        for k in range(64):
            r[k] = 0
        for k in REG_DEFAULTS:
            r[k] = REG_DEFAULTS[k]
        # 0 idle, 1 single measurement converting, 2 burst, 3 idle with an unread measurement
        self.mode = 0
        self.rs = True  # RS is reported in the first status byte read after a reset
        self.conv_done = 0
        self.conv_t = 0  # when the measurement sampled the field
        self.axes = 0
        self.burst_t0 = 0
        self.burst_read = -1

    # --- helpers -----------------------------------------------------------------------
    def _status(self, err, d):
        st = (_ST_BURST if self.mode == 2 else 0) | (_ST_SM if self.mode == 1 else 0) | (d & 3)
        if err:
            st |= _ST_ERROR
        if self.rs:
            st |= _ST_RS
            self.rs = False
        return st

    def _tconv(self, axes):
        r2 = self.regs[2]
        n = ((axes >> 1) & 1) + ((axes >> 2) & 1) + ((axes >> 3) & 1)
        t = tconv_ns(r2 & 3, (r2 >> 2) & 7, n)
        if axes & 1:
            t += 1000 * (67 + 192 * (1 << ((r2 >> 11) & 3)))
        return t

    def _noise(self):
        # Sum of 12 uniforms - 6 ~ N(0, 1) (Irwin-Hall), in integers: no float allocation.
        s = 0
        x = self.rng
        for _ in range(12):
            x ^= (x << 13) & 0xFFFFFFFF
            x ^= x >> 17
            x ^= (x << 5) & 0xFFFFFFFF
            s += x & 0xFFFF
        self.rng = x
        return ((s - 6 * 0x10000) * self.noise_nt) >> 16  # 12 uniforms on [0, 2^16): mean 6 * 2^16

    def _word(self, axis, t_ns):
        """Output word of one axis (0 X, 1 Y, 2 Z) for a measurement sampled at t_ns."""
        r0 = self.regs[0]
        r2 = self.regs[2]
        gain = (r0 >> 4) & 7
        res = (r2 >> (5 + 2 * axis)) & 3
        lsb = lsb_pt(gain, res, axis == 2)
        if self.force_sat:
            c = 1 << 20 if self.force_sat > 0 else -(1 << 20)
        else:
            b = self.fields.field(self.index, axis, t_ns)
            if self.noise_nt:
                b += self._noise()
            # counts = round(b[nT] * 1000 / lsb[pT]), integer arithmetic
            num = b * 1000
            c = (2 * num + lsb) // (2 * lsb)
        if c < _RAIL_LO[res]:
            c = _RAIL_LO[res]
        elif c > _RAIL_HI[res]:
            c = _RAIL_HI[res]
        # Encoding (hardware-facts §3, TCMP_EN = 0): RES 0/1 two's complement, RES 2 offset
        # 32768, RES 3 offset 16384.
        if res <= 1:
            return c & 0xFFFF
        if res == 2:
            return c + 32768
        return c + 16384

    # --- the command interpreter -----------------------------------------------------
    def command(self, now, c0, arg, nargs):
        """Execute command byte c0 (with up to 3 argument bytes packed in arg) at time now;
        the response (status + data) lands in self.resp[0:resp_n]."""
        hi = c0 & 0xF0
        z = c0 & 0x0F
        resp = self.resp
        if self.mode == 1 and now >= self.conv_done:
            self.mode = 3  # conversion finished: back to idle, data held until read
        if hi == 0x30 or hi == 0x10:  # SM / SB
            self.n_sm += 1
            if z == 0:
                z = (self.regs[1] >> 6) & 0x0F  # BURST_SEL when the nibble is 0 (DS-p13)
            if self.mode == 1 or self.mode == 2 or z == 0:
                resp[0] = self._status(True, 0)  # mode change rejected
            else:
                self.axes = z
                if hi == 0x30:
                    self.mode = 1
                    self.conv_t = now
                    self.conv_done = now + self._tconv(z)
                else:
                    self.mode = 2
                    self.burst_t0 = now
                    self.burst_read = 0
                resp[0] = self._status(False, 0)
            self.resp_n = 1
        elif hi == 0x40:  # RM
            self.n_rm += 1
            if z == 0:
                z = self.axes
            nw = (z & 1) + ((z >> 1) & 1) + ((z >> 2) & 1) + ((z >> 3) & 1)
            t_meas = -1
            if self.mode == 3:
                t_meas = self.conv_t
                self.mode = 0
            elif self.mode == 2:
                period = self._tconv(self.axes) + 20000000 * (self.regs[1] & 0x3F)
                k = (now - self.burst_t0) // period  # measurements completed so far
                if k > self.burst_read:
                    self.burst_read = k
                    t_meas = self.burst_t0 + (k - 1) * period
            # (mode 1: not ready yet; mode 0: nothing measured, or read already)
            # ERROR: data not ready, or the same measurement read twice (DS-p13, MJD).
            ok = t_meas >= 0 and (z & ~self.axes & 0x0F) == 0 and nw > 0
            resp[0] = self._status(not ok, nw - 1 if ok else 0)
            j = 1
            if ok:
                if z & 1:
                    resp[j] = 0xB6  # about 35 °C (TREF 0xB668)
                    resp[j + 1] = 0x68
                    j += 2
                for axis in range(3):
                    if z & (2 << axis):
                        w = self._word(axis, t_meas)
                        resp[j] = w >> 8
                        resp[j + 1] = w & 0xFF
                        j += 2
            else:
                for k in range(1, 9):
                    resp[k] = 0
                j = 1 + 2 * nw
            self.resp_n = j
        elif c0 == 0x50:  # RR: argument byte = reg << 2
            self.n_other += 1
            reg = (arg >> 2) & 0x3F
            v = self.regs[reg]
            resp[0] = self._status(nargs < 1, 0)
            resp[1] = v >> 8
            resp[2] = v & 0xFF
            self.resp_n = 3
        elif c0 == 0x60:  # WR: data_hi, data_lo, reg << 2
            self.n_other += 1
            reg = (arg >> 2) & 0x3F
            bad = nargs < 3 or reg >= 0x20 or self.mode == 2
            if not bad:
                self.regs[reg] = (arg >> 8) & 0xFFFF
            resp[0] = self._status(bad, 0)
            self.resp_n = 1
        elif c0 == 0x80:  # EX
            self.n_other += 1
            self.mode = 0
            resp[0] = self._status(False, 0)
            self.resp_n = 1
        elif c0 == 0xF0:  # RT: registers back to power-on values; RS in the status
            self.n_other += 1
            burst = self.mode == 2
            self.power_on()
            if burst:
                self.mode = 2  # "reset will NOT reset the burst mode flag" (TY PR #36)
            resp[0] = self._status(False, 0)
            self.resp_n = 1
        elif c0 == 0x00 or c0 == 0xD0 or c0 == 0xE0:  # NOP, HR, HS
            self.n_other += 1
            resp[0] = self._status(False, 0)
            self.resp_n = 1
        else:  # ACKed (DS-p15) but rejected
            self.n_other += 1
            resp[0] = self._status(True, 0)
            self.resp_n = 1

    def mem_read(self, now, memaddr, nbytes, buf):
        c0 = (memaddr >> (8 * (nbytes - 1))) & 0xFF
        arg = memaddr & ((1 << (8 * (nbytes - 1))) - 1)
        self.command(now, c0, arg, nbytes - 1)
        self.read(now, buf)

    def write(self, now, buf):
        n = len(buf)
        if n == 0:
            return
        arg = 0
        for k in range(1, n):
            arg = (arg << 8) | buf[k]
        self.command(now, buf[0], arg, n - 1)

    def read(self, now, buf):
        r = self.resp
        n = self.resp_n
        for k in range(len(buf)):
            buf[k] = r[k] if k < n else 0xFF  # past the response the bus floats high


class TCA9548AEmu:
    """The mux control register: the last byte written enables channels (bit n = channel n)."""

    def __init__(self, addr):
        self.addr = addr
        self.mask = 0  # power-up default: all channels off
        self.present = True
        self.chan = [{} for _ in range(8)]  # channel -> {address: device}
        self.n_writes = 0

    def write(self, now, buf):
        if len(buf):
            self.mask = buf[len(buf) - 1]  # "saves the last byte received"
            self.n_writes += 1

    def read(self, now, buf):
        for k in range(len(buf)):
            buf[k] = self.mask

    def mem_read(self, now, memaddr, nbytes, buf):
        self.mask = memaddr & 0xFF
        self.n_writes += 1
        self.read(now, buf)


class VirtualI2C:
    """machine.I2C look-alike over emulated devices, advancing a VirtualClock."""

    def __init__(self, clock, freq=400000, log_limit=0):
        self.clock = clock
        self.freq = freq
        self.direct = {}  # devices on the main bus (muxes, sensors without mux)
        self.muxes = []
        self.clocks = 0  # total SCL clocks so far (for the bus-time benchmark)
        self.xfers = 0
        self.nacks = 0
        self.log = []
        self.log_limit = log_limit  # 0: no log (allocation-free)

    def add(self, dev, mux=None, channel=0):
        if mux is None:
            self.direct[dev.addr] = dev
            if isinstance(dev, TCA9548AEmu):
                self.muxes.append(dev)
        else:
            mux.chan[channel][dev.addr] = dev

    # --- address resolution with mux isolation ------------------------------------------------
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
        self.clocks += c
        self.xfers += 1
        self.clock.advance(c * 1000000000 // self.freq)

    def _nack(self, addr):
        self.nacks += 1
        self._time(1, 1)
        self._log(addr, -1, 0)
        raise OSError(_ENODEV)

    def _log(self, addr, kind, n):
        if self.log_limit and len(self.log) < self.log_limit:
            self.log.append((self.clock.now_us(), addr, kind, n))

    # --- machine.I2C API ----------------------------------------------------------------------
    def readfrom_mem_into(self, addr, memaddr, buf, addrsize=8):
        dev = self._find(addr)
        if dev is None:
            self._nack(addr)
        nb = addrsize // 8
        t_cmd = self.clock.t_ns + (9 * (1 + nb) + 1) * 1000000000 // self.freq
        if isinstance(dev, list):  # several devices answer: reads are wired-AND
            tmp = bytearray(len(buf))
            for k in range(len(buf)):
                buf[k] = 0xFF
            for d in dev:
                d.mem_read(t_cmd, memaddr, nb, tmp)
                for k in range(len(buf)):
                    buf[k] &= tmp[k]
        else:
            dev.mem_read(t_cmd, memaddr, nb, buf)
        self._time(2 + nb + len(buf), 2)
        self._log(addr, (memaddr >> (addrsize - 8)) & 0xFF, len(buf))

    def writeto(self, addr, buf, stop=True):
        dev = self._find(addr)
        if dev is None:
            self._nack(addr)
        t_cmd = self.clock.t_ns + (9 * len(buf) + 10) * 1000000000 // self.freq
        if isinstance(dev, list):
            for d in dev:
                d.write(t_cmd, buf)
        else:
            dev.write(t_cmd, buf)
        self._time(1 + len(buf), 1)
        self._log(addr, 0x100 | (buf[0] if len(buf) else 0), len(buf))
        return len(buf) + 1

    def readfrom_into(self, addr, buf, stop=True):
        dev = self._find(addr)
        if dev is None:
            self._nack(addr)
        t = self.clock.t_ns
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

    def readfrom_mem(self, addr, memaddr, n, addrsize=8):
        b = bytearray(n)
        self.readfrom_mem_into(addr, memaddr, b, addrsize=addrsize)
        return bytes(b)

    def writeto_mem(self, addr, memaddr, buf, addrsize=8):
        nb = addrsize // 8
        b = bytearray(nb + len(buf))
        for k in range(nb):
            b[k] = (memaddr >> (8 * (nb - 1 - k))) & 0xFF
        b[nb:] = buf
        self.writeto(addr, b)

    def scan(self):
        out = []
        for a in range(0x08, 0x78):
            if self._find(a) is not None:
                out.append(a)
        return out


class Board:
    """The emulated hardware of one validated firmware config, plus the fault schedule.

    ``vb`` is the config's optional "vboard" map: {"fields": {id: [bx, by, bz] nT}, "noise_nt": int,
    "seed": int, "absent": [ids], "faults": [{"t_us": int, "op": str, "sensor": id}]}.
    Fault ops: unplug, replug, saturate (+rail), saturate_neg, unsaturate, glitch (chip reset
    itself: RS and default registers), stall_out / resume_out (host stops / resumes reading;
    needs on_fault), mux_off / mux_on (the mux stops answering).
    """

    def __init__(self, cfg, clock, fields_path=None, loop=None, log_limit=0, on_fault=None):
        vb = cfg.get("vboard") or {}
        self.clock = clock
        self.bus = VirtualI2C(clock, cfg["i2c"]["freq"], log_limit)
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
        absent = vb.get("absent") or []
        for i in range(n):
            sid, mux, ch, addr = sensors[i][0], sensors[i][1], sensors[i][2], sensors[i][3]
            chip = MLX90393Emu(addr, i, self.fields, vb.get("noise_nt", 0), vb.get("seed", 1) + i)
            chip.present = sid not in absent
            self.chips[sid] = chip
            self.bus.add(chip, self.mux[mux] if mux else None, ch)
        self.on_fault = on_fault
        self.faults = sorted(vb.get("faults") or [], key=lambda f: f["t_us"])
        self.next_fault = 0
        self._next_ns = self.faults[0]["t_us"] * 1000 if self.faults else -1
        if self.faults:
            clock.on_advance = self._tick

    def _tick(self, now_ns):
        # Fault schedule: one integer compare per clock advance when nothing is due.
        while self._next_ns >= 0 and now_ns >= self._next_ns:
            f = self.faults[self.next_fault]
            self.next_fault += 1
            self._next_ns = self.faults[self.next_fault]["t_us"] * 1000 if self.next_fault < len(self.faults) else -1
            self.apply(f["op"], f.get("sensor"))

    def apply(self, op, sid=None):
        """Run one fault op now (also callable directly from in-process tests)."""
        chip = self.chips.get(sid)
        if op == "unplug":
            chip.present = False
        elif op == "replug":
            chip.present = True
            chip.power_on()
        elif op == "saturate":
            chip.force_sat = 1
        elif op == "saturate_neg":
            chip.force_sat = -1
        elif op == "unsaturate":
            chip.force_sat = 0
        elif op == "glitch":
            chip.power_on()
        elif op == "mux_off":
            self.mux[sid].present = False
        elif op == "mux_on":
            self.mux[sid].present = True
            self.mux[sid].mask = 0
        elif self.on_fault is not None:
            self.on_fault(op, sid)
        else:
            raise ValueError("unknown fault op " + str(op))
