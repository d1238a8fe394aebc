"""MLX90393 tri-axis Hall sensor driver (I2C), allocation-free in the measurement path.

The bus is injected: anything with machine.I2C's ``readfrom_mem_into``. Every command is
sent as ``readfrom_mem_into(addr, memaddr, buf, addrsize=...)``: the command (and its
arguments) go out as the "memory address", then a repeated start reads the status byte
and any data. That is the one call that gives a repeated start on every port (on ESP32
with the IDF >= 5.5 driver a separate ``writeto`` always ends with STOP) and it needs no
heap buffer for the command bytes (docs/hardware.md §11).

Chip facts are in docs/hardware.md §2-§9 (MLX90393 datasheet Rev003, Rev002 where it is silent).
"""

from compat import const

# Command bytes (docs/hardware.md §2). The low nibble is zyxt: Z=8, Y=4, X=2, T=1.
_CMD_NOP = const(0x00)
_CMD_SB = const(0x10)
_CMD_SM = const(0x30)
_CMD_RM = const(0x40)
_CMD_RR = const(0x50)
_CMD_WR = const(0x60)
_CMD_EX = const(0x80)
_CMD_RT = const(0xF0)
_ETIMEDOUT = const(110)  # machine.I2C's transfer timeout (rp2, esp32)
_ZYX = const(0x0E)  # X, Y and Z, no temperature
SM_XYZ = const(0x3E)  # _CMD_SM | _ZYX: the scan passes send it themselves (passes.py)
RM_XYZ = const(0x4E)  # _CMD_RM | _ZYX; its answer is 7 bytes

# Status byte bits (docs/hardware.md §3).
ST_BURST = const(0x80)
ST_WOC = const(0x40)
ST_SM = const(0x20)
ST_ERROR = const(0x10)
ST_SED = const(0x08)
ST_RS = const(0x04)
ST_D = const(0x03)

# Registers and fields (docs/hardware.md §4).
_REG0 = const(0x00)  # HALLCONF 3:0, GAIN_SEL 6:4, Z_SERIES 7, BIST 8, reserved 15:9
_REG1 = const(0x01)  # BURST_DATA_RATE 5:0, BURST_SEL 9:6, ...
_REG2 = const(0x02)  # OSR 1:0, DIG_FILT 4:2, RES_X 6:5, RES_Y 8:7, RES_Z 10:9, OSR2 12:11
_REG_TREF = const(0x24)  # the temperature reading at 35 °C, trimmed per part (Melexis area, read-only)
_REG0_KEEP = const(0xFE00)  # reg 0 bits 15:9 (ANA_RESERVED_LOW, trimming): kept as read; 8:0 are ours
HALLCONF = const(0x0C)  # the only supported HALLCONF (0x0 sensitivity is disputed)

# Conversion time (MLX90393 datasheet Rev003, Table 7), µs: T_STBY (400 / 500 / 600 min / typ / max)
# + T_ACTIVE (8) + per magnetic axis (2 + 2**DIG_FILT) * 2**OSR * 64 (+ 2**OSR2 * 192 with T). Burst
# mode has no T_STBY. The oscillator is +-5 % trim and +-5 % drift: a chip may be 10 % slow, so the
# scanner waits a proportional margin on top (scanner.py).
_T_STBY_MAX = const(600)
_T_ACTIVE = const(8)

# Gain factors x1000 for GAIN_SEL 0..7, and the base sensitivity in nT/LSB at gain 1x, RES 0,
# HALLCONF 0xC (0.150 / 0.242 µT). One formula for all table entries: sens = base * gain * 2**RES
# (the datasheet table's 4.840 at GAIN 1 / RES 3 is taken to be a typo for 4.808).
GAIN_MILLI = (5000, 4000, 3000, 2500, 2000, 1667, 1333, 1000)
BASE_NT_XY = const(150)
BASE_NT_Z = const(242)

# Decoded-count rails per RES for the SATURATED flag (SPEC §3.2.1), from the datasheet's output range
# (Rev003 Table 18): RES 0/1 span int16; RES 2 is unsigned around 0x8000 with a usable range of
# +-22000 LSB, RES 3 around 0x4000 with +-11000. A saturated chip reads about those values.
RAIL_LO = (-32768, -32768, -22000, -11000)
RAIL_HI = (32767, 32767, 22000, 11000)


def lsb_pt(gain_sel, res, z):
    """Sensitivity in pT per LSB: an exact integer (base nT x gain factor in thousandths)."""
    return (BASE_NT_Z if z else BASE_NT_XY) * GAIN_MILLI[gain_sel] << res


def osr_df_allowed(osr, dig_filt):
    """The datasheet forbids (OSR, DIG_FILT) = (0, 0), (0, 1), (1, 0)."""
    return osr + dig_filt >= 2 or (osr == 1 and dig_filt == 1)


def tconv_us(osr, dig_filt, n_axes=3, with_t=False, osr2=0, burst=False):
    """Datasheet conversion time of one measurement at the nominal oscillator, µs (Rev003 Table 7),
    with the maximum T_STBY (none in burst mode)."""
    t = _T_ACTIVE + n_axes * (2 + (1 << dig_filt)) * (1 << osr) * 64
    if with_t:
        t += (1 << osr2) * 192
    return t if burst else t + _T_STBY_MAX


class MLXError(OSError):
    """The sensor answered but its status byte says the command failed (ERROR bit)."""


class MLX90393:
    """One MLX90393 at ``addr`` on ``i2c``.

    After ``rm()`` the decoded counts are in ``x``, ``y``, ``z`` and ``saturated`` says whether
    an axis is at its rail. ``status`` is the last status byte. ``retries`` bounds the
    re-sends of one transaction after an OSError (a NACK, a glitch on a long cable).
    """

    # Transfer buffers, shared by every instance: a transaction fills and reads its buffer within one call,
    # and the firmware talks to one chip at a time (20 sensors x 4 buffers would cost about 2.5 KB of heap).
    _b1 = bytearray(1)
    _b3 = bytearray(3)
    _b4 = bytearray(4)
    _b7 = bytearray(7)
    _b9 = bytearray(9)

    def __init__(self, i2c, addr, retries=1):
        self.i2c = i2c
        self.addr = addr
        self.retries = retries
        self.status = 0
        self.res_x = self.res_y = self.res_z = 0
        self.x = self.y = self.z = 0
        self.saturated = False
        self.regs = (0, 0, 0)  # reg 0-2 as read back by configure()
        self.tref = 46696  # TREF (reg 0x24), read by configure(); typically 0xB668
        self.t_raw = -1  # the temperature word of the last RM with T, or -1

    def _xfer(self, memaddr, buf, addrsize, out=None):
        """One command with bounded retries; the status byte (buf[0]) is returned and kept in ``status``.

        The command goes out as ``memaddr`` (``addrsize`` bits) with a repeated start before the read, or, when
        ``out`` is given (WR: four bytes), as ``writeto(out, stop=False)`` then ``readfrom_into(buf)``."""
        # Bounded retry: an unbounded `while True` on a dead chip would stall the whole scan.
        n = self.retries
        i2c = self.i2c
        while True:
            try:
                if out is None:
                    i2c.readfrom_mem_into(self.addr, memaddr, buf, addrsize=addrsize)
                else:
                    i2c.writeto(self.addr, out, False)
                    i2c.readfrom_into(self.addr, buf)
                self.status = buf[0]
                return buf[0]
            except OSError as e:
                if n <= 0 or (e.args and e.args[0] == _ETIMEDOUT):
                    raise  # (a timeout is not retried: the bus is stuck, each try would wait it again)
                n -= 1

    # --- single-byte commands: the answer is the status byte -------------------------------
    def exit_mode(self):
        """EX: leave burst / wake-up-on-change mode. Returns the status byte."""
        return self._xfer(_CMD_EX, self._b1, 8)

    def reset(self):
        """RT: soft reset. Send EX first (RT does not clear burst mode, docs/hardware.md §2), wait >= 1.6 ms after."""
        return self._xfer(_CMD_RT, self._b1, 8)

    def nop(self):
        """NOP: only the status byte, e.g. to poll SM_MODE while a conversion runs."""
        return self._xfer(_CMD_NOP, self._b1, 8)

    def start_measurement(self):
        """SM XYZ. Returns the status byte; the caller checks ST_ERROR / ST_RS."""
        return self._xfer(_CMD_SM | _ZYX, self._b1, 8)

    def start_burst(self):
        """SB XYZ: continuous conversions at BURST_DATA_RATE; RM then reads the latest."""
        return self._xfer(_CMD_SB | _ZYX, self._b1, 8)

    def read_measurement(self, t=0):
        """RM XYZ (with ``t``: RM XYZT) into x, y, z (decoded per RES, SPEC §3.2.2) and t_raw. Returns the
        status byte.

        Values are only updated when the status has no ERROR and D1:D0 says 6 data bytes (2 + 2·D = 6 → D = 2;
        8 and D = 3 with T); otherwise x, y, z keep the previous measurement.
        """
        b = self._b9 if t else self._b7
        st = self._xfer(_CMD_RM | _ZYX | (1 if t else 0), b, 8)
        self.take(b, 0, t)
        return st

    def take(self, b, o, t=0):
        """Take an RM answer from ``b[o:]``: status, then (with ``t``) T, then X Y Z, each MSB first: x, y, z,
        saturated, t_raw and status as ``read_measurement`` sets them (the scan passes read many sensors in one
        call, passes.py)."""
        st = self.status = b[o]
        if st & ST_ERROR or (st & ST_D) != (3 if t else 2):
            return
        if t:
            self.t_raw = (b[o + 1] << 8) | b[o + 2]
            o += 2
        rx = self.res_x
        ry = self.res_y
        rz = self.res_z
        x = self._decode((b[o + 1] << 8) | b[o + 2], rx)
        y = self._decode((b[o + 3] << 8) | b[o + 4], ry)
        z = self._decode((b[o + 5] << 8) | b[o + 6], rz)
        self.saturated = (
            x <= RAIL_LO[rx]
            or x >= RAIL_HI[rx]
            or y <= RAIL_LO[ry]
            or y >= RAIL_HI[ry]
            or z <= RAIL_LO[rz]
            or z >= RAIL_HI[rz]
        )
        self.x = x
        self.y = y
        self.z = z

    @staticmethod
    def _decode(word, res):
        # docs/hardware.md §6 (TCMP_EN = 0): RES 0/1 two's complement, RES 2 offset 32768,
        # RES 3 offset 16384. Must match protocol/SPEC.md §3.2.2.
        if res <= 1:
            return word - 65536 if word >= 32768 else word
        if res == 2:
            return word - 32768
        v = word - 16384
        return 32767 if v > 32767 else v

    # --- registers --------------------------------------------------------------------------
    def read_reg(self, reg):
        """RR: the register address goes out as reg << 2 (docs/hardware.md §2)."""
        b = self._b3
        st = self._xfer((_CMD_RR << 8) | ((reg & 0x3F) << 2), b, 16)
        if st & ST_ERROR:
            raise MLXError(5, "RR error, addr 0x%02x reg %d" % (self.addr, reg))
        return (b[1] << 8) | b[2]

    def write_reg(self, reg, value):
        """WR, then read the status. Four bytes out (cmd, data MSB, data LSB, reg << 2) from a
        preallocated buffer, then a read of the status byte: as one 32-bit "memory address" the
        command would be ``0x60 << 24``, a long int on 32-bit ports. writeto(stop=False) gives a
        repeated start where the port supports it; a STOP before the read works on the chip too."""
        b = self._b4
        b[0] = _CMD_WR
        b[1] = (value >> 8) & 0xFF
        b[2] = value & 0xFF
        b[3] = (reg & 0x3F) << 2
        st = self._xfer(0, self._b1, 8, b)
        if st & ST_ERROR:
            raise MLXError(5, "WR error, addr 0x%02x reg %d" % (self.addr, reg))
        return st

    def configure(self, gain_sel, res, osr, dig_filt, osr2=0, burst=False):
        """Write all of reg 0-2 and read them back (every bit is ours except reg 0's reserved 15:9).

        Forced to 0 whatever the chip held (power-on values are not trusted): Z_SERIES, BIST (reg 0),
        TCMP_EN (with 1, RES 0/1 read unsigned around 0x8000 and a temperature conversion is added),
        EXT_TRG, WOC_DIFF, COMM_MODE, TRIG_INT_SEL (reg 1), bits 15:13 (reg 2). BURST_SEL = zyx and
        BURST_DATA_RATE = 0 (back to back) in burst mode. Returns the (reg0, reg1, reg2) the chip held
        before; ``regs`` keeps the read-back. Raises MLXError if a read-back differs.
        """
        if not 0 <= gain_sel <= 7 or not 0 <= osr <= 3 or not 0 <= dig_filt <= 7 or not 0 <= osr2 <= 3:
            raise ValueError("setting out of range")
        for r in res:
            if not 0 <= r <= 3:
                raise ValueError("res out of range")
        if not osr_df_allowed(osr, dig_filt):
            raise ValueError("OSR=%d with DIG_FILT=%d is not permitted" % (osr, dig_filt))
        before = (self.read_reg(_REG0), self.read_reg(_REG1), self.read_reg(_REG2))
        want = (
            (before[0] & _REG0_KEEP) | (gain_sel << 4) | HALLCONF,
            (_ZYX << 6) if burst else 0,
            osr | (dig_filt << 2) | (res[0] << 5) | (res[1] << 7) | (res[2] << 9) | (osr2 << 11),
        )
        for reg in (_REG0, _REG1, _REG2):
            if want[reg] != before[reg]:
                self.write_reg(reg, want[reg])
        got = (self.read_reg(_REG0), self.read_reg(_REG1), self.read_reg(_REG2))
        self.regs = got
        self.tref = self.read_reg(_REG_TREF)
        if got != want:
            raise MLXError(5, "readback mismatch, addr 0x%02x" % self.addr)
        self.res_x, self.res_y, self.res_z = res[0], res[1], res[2]
        return before
