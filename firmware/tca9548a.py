"""TCA9548A 1-to-8 I2C multiplexer driver, and a set of several muxes (0x70..0x77).

One channel is enabled at a time: several enabled channels are electrically joined, so the
same address on two of them would collide (TI SCPS207F; docs/hardware.md §10). The control
register is written only when the channel changes; each write is one preallocated byte.
"""

from compat import const

_BASE = const(0x70)
NONE = const(-1)  # "no channel enabled"


class TCA9548A:
    def __init__(self, i2c, addr=0x70):
        if not 0x70 <= addr <= 0x77:
            raise ValueError("TCA9548A address must be 0x70..0x77")
        self.i2c = i2c
        self.addr = addr
        # One 1-byte buffer per mask (channels 0..7, then "none"): writeto() then allocates nothing.
        self._masks = [bytes((1 << c,)) for c in range(8)] + [b"\x00"]
        self._rb = bytearray(1)
        self.channel = None  # None = unknown (after an error or before start-up)

    def read_mask(self):
        """Read the control register back (the chip returns its mask on a plain read)."""
        self.i2c.readfrom_into(self.addr, self._rb)
        return self._rb[0]

    def select(self, channel):
        """Enable only ``channel`` (0..7, or NONE). Returns True if the bus was written."""
        if channel == self.channel:
            return False
        self.channel = None  # unknown until the write succeeds
        self.i2c.writeto(self.addr, self._masks[channel if channel >= 0 else 8])
        self.channel = channel
        return True

    def start(self):
        """Start-up check: deselect all channels and read the mask back. Raises OSError."""
        self.channel = None
        self.select(NONE)
        m = self.read_mask()
        if m != 0:
            self.channel = None
            raise OSError(5, "TCA9548A 0x%02x read back mask 0x%02x" % (self.addr, m))


class MuxSet:
    """All muxes of a bus. ``select(mux, ch)`` enables one channel of one mux and deselects
    the channel of the previously used mux, so two muxes never join their channels.
    mux 0 means a sensor wired directly to the main bus: every mux is then deselected."""

    def __init__(self, i2c, addrs):
        self._mux = [None] * 8
        for a in addrs:
            self._mux[a - _BASE] = TCA9548A(i2c, a)
        self.current = None  # TCA9548A object with a channel enabled, or None

    def get(self, addr):
        return self._mux[addr - _BASE]

    def muxes(self):
        return [m for m in self._mux if m is not None]

    def select(self, mux, ch):
        cur = self.current
        if mux == 0:
            if cur is not None:
                self.current = None
                cur.select(NONE)
            return
        m = self._mux[mux - _BASE]
        if cur is not m and cur is not None:
            self.current = None
            cur.select(NONE)
        m.select(ch)
        self.current = m
