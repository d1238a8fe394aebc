"""MLX90393 tri-axis Hall sensor driver (I2C), allocation-free in the measurement path.

The bus is injected: anything with machine.I2C's ``readfrom_mem_into``. Every command is
sent as ``readfrom_mem_into(addr, memaddr, buf, addrsize=...)``: the command (and its
arguments) go out as the "memory address", then a repeated start reads the status byte
and any data. That is the one call that gives a repeated start on every port (on ESP32
with the IDF >= 5.5 driver a separate ``writeto`` always ends with STOP) and it needs no
heap buffer for the command bytes (hardware-facts §6).

Chip facts are from hardware-facts §1-§3 (MLX90393 datasheet Rev002/Rev003).
"""

from compat import const

# Command bytes (hardware-facts §1). The low nibble is zyxt: Z=8, Y=4, X=2, T=1.
_CMD_NOP = const(0x00)
_CMD_SB = const(0x10)
_CMD_SM = const(0x30)
_CMD_RM = const(0x40)
_CMD_RR = const(0x50)
_CMD_WR = const(0x60)
_CMD_EX = const(0x80)
_CMD_RT = const(0xF0)
_ZYX = const(0x0E)  # X, Y and Z, no temperature

# Status byte bits (DS-p13).
ST_BURST = const(0x80)
ST_WOC = const(0x40)
ST_SM = const(0x20)
ST_ERROR = const(0x10)
ST_SED = const(0x08)
ST_RS = const(0x04)
ST_D = const(0x03)

# Registers and fields (hardware-facts §2).
_REG0 = const(0x00)  # HALLCONF 3:0, GAIN_SEL 6:4, Z_SERIES 7, BIST 8, reserved 15:9
_REG1 = const(0x01)  # BURST_DATA_RATE 5:0, BURST_SEL 9:6, ...
_REG2 = const(0x02)  # OSR 1:0, DIG_FILT 4:2, RES_X 6:5, RES_Y 8:7, RES_Z 10:9, OSR2 12:11
_REG0_MASK = const(0x007F)  # bits we own in reg 0: GAIN_SEL and HALLCONF; 15:7 kept as read
_REG1_MASK = const(0x03FF)  # BURST_SEL and BURST_DATA_RATE; TCMP_EN etc. kept as read
_REG2_MASK = const(0x1FFF)  # bits 15:13 unused, kept as read
HALLCONF = const(0x0C)  # the only supported HALLCONF (0x0 sensitivity is disputed, hardware-facts §3)

# Conversion-time overheads, µs (hardware-facts §3: RIOT citing datasheet table 8):
# T_STBY + T_ACTIVE + T_CONV_END. The AFCP table implies only ~490 µs; we use the larger,
# datasheet-cited figure so an RM never comes early.
_T_OVERHEAD = const(264 + 432 + 120)

# Gain factors x1000 for GAIN_SEL 0..7, and the base sensitivity in pT/LSB at gain 1x, RES 0,
# HALLCONF 0xC. One formula for all table entries: sens = base * gain * 2**RES
# (hardware-facts §3; the table's 4.840 at GAIN 1 / RES 3 is taken to be a typo for 4.808).
GAIN_MILLI = (5000, 4000, 3000, 2500, 2000, 1667, 1333, 1000)
BASE_PT_XY = const(150)
BASE_PT_Z = const(242)

# Decoded-count rails per RES, used for the SATURATED flag (SPEC §3.2.1). RES 0..2 span the
# int16 range. RES 3 is offset by 16384; we take its raw word to span 0..0x7FFF, so the rails
# are -16384..16383. That range is UNVERIFIED (no source gives it), so it is a table here.
RAIL_LO = (-32768, -32768, -32768, -16384)
RAIL_HI = (32767, 32767, 32767, 16383)


def lsb_pt(gain_sel, res, z):
    """Sensitivity in pT per LSB: an exact integer (base nT x gain factor in thousandths)."""
    return (BASE_PT_Z if z else BASE_PT_XY) * GAIN_MILLI[gain_sel] << res


def osr_df_allowed(osr, dig_filt):
    """The datasheet forbids (OSR, DIG_FILT) = (0, 0), (0, 1), (1, 0) (hardware-facts §3, RIOT)."""
    return osr + dig_filt >= 2 or (osr == 1 and dig_filt == 1)


def tconv_us(osr, dig_filt, n_axes=3, with_t=False, osr2=0):
    """Conversion time of one SM→data-ready, µs, from the datasheet formula (hardware-facts §3)."""
    t = _T_OVERHEAD + n_axes * (67 + 64 * (1 << osr) * (2 + (1 << dig_filt)))
    if with_t:
        t += 67 + 192 * (1 << osr2)
    return t


class MLXError(OSError):
    """The sensor answered but its status byte says the command failed (ERROR bit)."""


class MLX90393:
    """One MLX90393 at ``addr`` on ``i2c``.

    After ``rm()`` the decoded counts are in ``x``, ``y``, ``z`` and ``saturated`` says whether
    an axis is at its rail. ``status`` is the last status byte. ``retries`` bounds the
    re-sends of one transaction after an OSError (a NACK, a glitch on a long cable).
    """

    def __init__(self, i2c, addr, retries=1):
        self.i2c = i2c
        self.addr = addr
        self.retries = retries
        self._b1 = bytearray(1)
        self._b3 = bytearray(3)
        self._b4 = bytearray(4)
        self._b7 = bytearray(7)
        self.status = 0
        self.res_x = self.res_y = self.res_z = 0
        self.x = self.y = self.z = 0
        self.saturated = False

    def _xfer(self, memaddr, buf, addrsize):
        # Bounded retry (the Adafruit driver's unbounded `while True` is what to avoid).
        n = self.retries
        while True:
            try:
                self.i2c.readfrom_mem_into(self.addr, memaddr, buf, addrsize=addrsize)
                self.status = buf[0]
                return buf[0]
            except OSError:
                if n <= 0:
                    raise
                n -= 1

    # --- single-byte commands: the answer is the status byte -------------------------------
    def exit_mode(self):
        """EX: leave burst / wake-up-on-change mode. Returns the status byte."""
        return self._xfer(_CMD_EX, self._b1, 8)

    def reset(self):
        """RT: soft reset. Send EX first (RT does not clear burst mode, TY PR #36), wait >= 1.6 ms after."""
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

    def read_measurement(self):
        """RM XYZ into x, y, z (decoded per RES, SPEC §3.2.2). Returns the status byte.

        Values are only updated when the status has no ERROR and D1:D0 says 6 data bytes
        (2 + 2·D = 6 → D = 2); otherwise x, y, z keep the previous measurement.
        """
        b = self._b7
        st = self._xfer(_CMD_RM | _ZYX, b, 8)
        if st & ST_ERROR or (st & ST_D) != 2:
            return st
        sat = False
        v = self._decode((b[1] << 8) | b[2], self.res_x)
        if v <= RAIL_LO[self.res_x] or v >= RAIL_HI[self.res_x]:
            sat = True
        self.x = v
        v = self._decode((b[3] << 8) | b[4], self.res_y)
        if v <= RAIL_LO[self.res_y] or v >= RAIL_HI[self.res_y]:
            sat = True
        self.y = v
        v = self._decode((b[5] << 8) | b[6], self.res_z)
        if v <= RAIL_LO[self.res_z] or v >= RAIL_HI[self.res_z]:
            sat = True
        self.z = v
        self.saturated = sat
        return st

    @staticmethod
    def _decode(word, res):
        # hardware-facts §3 (TCMP_EN = 0): RES 0/1 two's complement, RES 2 offset 32768,
        # RES 3 offset 16384. Must match protocol/SPEC.md §3.2.2.
        if res <= 1:
            return word - 65536 if word >= 32768 else word
        if res == 2:
            return word - 32768
        v = word - 16384
        return 32767 if v > 32767 else v

    # --- registers --------------------------------------------------------------------------
    def read_reg(self, reg):
        """RR: the register address goes out as reg << 2 (hardware-facts §1)."""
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
        n = self.retries
        while True:
            try:
                self.i2c.writeto(self.addr, b, False)
                self.i2c.readfrom_into(self.addr, self._b1)
                break
            except OSError:
                if n <= 0:
                    raise
                n -= 1
        st = self.status = self._b1[0]
        if st & ST_ERROR:
            raise MLXError(5, "WR error, addr 0x%02x reg %d" % (self.addr, reg))
        return st

    def _rmw(self, reg, mask, bits):
        # Read-modify-write so reserved bits (reg 0 bits 15:9, reg 2 bits 15:13) and fields we
        # do not own (Z_SERIES, BIST, TCMP_EN, COMM_MODE ...) keep what the chip holds.
        old = self.read_reg(reg)
        new = (old & ~mask & 0xFFFF) | (bits & mask)
        if new != old:
            self.write_reg(reg, new)
        if self.read_reg(reg) & mask != bits & mask:
            raise MLXError(5, "readback mismatch, addr 0x%02x reg %d" % (self.addr, reg))

    def configure(self, gain_sel, res, osr, dig_filt, osr2=0, burst=False):
        """Program GAIN_SEL, HALLCONF=0xC, RES_X/Y/Z, OSR, DIG_FILT, OSR2 (and BURST_SEL)."""
        if not 0 <= gain_sel <= 7 or not 0 <= osr <= 3 or not 0 <= dig_filt <= 7 or not 0 <= osr2 <= 3:
            raise ValueError("setting out of range")
        for r in res:
            if not 0 <= r <= 3:
                raise ValueError("res out of range")
        if not osr_df_allowed(osr, dig_filt):
            raise ValueError("OSR=%d with DIG_FILT=%d is not permitted" % (osr, dig_filt))
        self._rmw(_REG0, _REG0_MASK, (gain_sel << 4) | HALLCONF)
        # BURST_SEL = zyx (bits 9:7), BURST_DATA_RATE = 0 (back to back); only matters for SB.
        self._rmw(_REG1, _REG1_MASK, (_ZYX << 6) if burst else 0)
        self._rmw(
            _REG2,
            _REG2_MASK,
            osr | (dig_filt << 2) | (res[0] << 5) | (res[1] << 7) | (res[2] << 9) | (osr2 << 11),
        )
        self.res_x, self.res_y, self.res_z = res[0], res[1], res[2]
