"""The emulated chips behind the emulated RP2040's I2C0, byte by byte (tools/rp2040/bench.mjs calls these).

rp2040js reports the bus as events: START (or repeated START), the address byte with its direction, each
written byte, each read byte, STOP. The chips (host/src/magloc/vboard/mp/emu.py, the same emulator the
virtual board runs) answer transactions: a write delivers a command or a mux mask, a read returns the
response. So the bytes of a write phase are collected and delivered when the phase ends (repeated START
or STOP), and a read phase takes the addressed device's response when it starts. Routing through the
muxes, NACKs, fault knobs and the chips' conversion timing are emu.py's; the time is the RP2040's clock
(µs modulo 2**30, as emu.py keeps it), set at every event.
"""

import json

import config
import emu


class ByteDevice:
    def __init__(self, cfg_path):
        with open(cfg_path) as f:
            cfg = config.validate(json.load(f))
        self.clock = emu.VirtualClock()
        self.board = emu.Board(cfg, self.clock)
        self.bus = self.board.bus
        self.wbuf = bytearray(16)
        self.wn = 0
        self.rbuf = bytearray(16)
        self.ri = 0
        self.dev = None  # the addressed device (or a list: several answer, reads are wired-AND)
        self.nack_data = False
        self.transactions = 0

    def _now(self, us):
        self.clock.us = us

    def _deliver(self):
        # The end of a write phase: the bytes written go to the device as one write.
        d = self.dev
        if d is not None and self.wn:
            mv = memoryview(self.wbuf)[0 : self.wn]
            if isinstance(d, list):
                for x in d:
                    x.write(self.clock.us, mv)
            else:
                d.write(self.clock.us, mv)
        self.wn = 0

    def start(self, us, repeated):
        self._now(us)
        self._deliver()
        if not repeated:
            self.transactions += 1

    def connect(self, us, addr, read):
        """The address byte: True to ACK it."""
        self._now(us)
        d = self.bus._find(addr)
        self.dev = d
        self.wn = 0
        if d is None:
            return False
        self.nack_data = not isinstance(d, list) and d.spec_nack()
        if read:
            if isinstance(d, list):
                tmp = bytearray(len(self.rbuf))
                for k in range(len(self.rbuf)):
                    self.rbuf[k] = 0xFF
                for x in d:
                    x.read(us, tmp)
                    for k in range(len(tmp)):
                        self.rbuf[k] &= tmp[k]
            else:
                d.read(us, self.rbuf)
            self.ri = 0
        return True

    def write_byte(self, us, b):
        """One written byte: True to ACK it (a chip with the ``nack`` knob NACKs its data)."""
        self._now(us)
        if self.nack_data:
            return False
        if self.wn < len(self.wbuf):
            self.wbuf[self.wn] = b
            self.wn += 1
        return True

    def read_byte(self, us):
        self._now(us)
        i = self.ri
        self.ri = i + 1
        return self.rbuf[i] if i < len(self.rbuf) else 0xFF

    def stop(self, us):
        self._now(us)
        self._deliver()
        self.dev = None
