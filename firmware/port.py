"""The USB CDC port (the REPL's stdin/stdout) as the firmware's byte channel.

Output is raw (``sys.stdout.buffer.write``; ``sys.stdout.write`` would turn LF into CRLF).
``writable()`` (or ``events()``, which also says whether input is waiting) asks ``select.poll`` for
POLLOUT first: on rp2/ESP32-S3 a write to a connected host that is not reading blocks up to 500 ms and
then drops the rest of the frame (docs/hardware.md §12), so the firmware drops whole frames instead and
counts them.
Input is read one byte at a time and only while POLLIN says a byte is there
(``sys.stdin.buffer.read(n)`` blocks until n bytes arrive).

Also runs under CPython (virtual board, tests), where poll() returns a list and stdin is
read with os.read on the raw fd so no bytes hide in a Python-level buffer.
"""

import select
import sys


class CDCPort:
    def __init__(self, stdin=None, stdout=None):
        self.stdin = stdin or sys.stdin
        self.stdout = stdout or sys.stdout
        self._po = select.poll()
        self._po.register(self.stdout, select.POLLOUT)
        self._pi = select.poll()
        self._pi.register(self.stdin, select.POLLIN)
        self._w = self.stdout.buffer.write
        self._rb = bytearray(1)
        self._mp = hasattr(self._po, "ipoll")
        self.eof = False
        self.stalled = False  # test seam: pretend POLLOUT is never ready
        # On a board stdin and stdout are the one CDC stream, and every poll of it runs the USB stack
        # (shared/tinyusb mp_usbd_cdc_poll_interfaces: about 0.3 ms a run on the emulated RP2040): events()
        # asks for both directions in one poll there.
        self._one = self._mp and sys.platform in ("rp2", "esp32")
        if self._one:
            self._pio = select.poll()
            self._pio.register(self.stdin, select.POLLIN | select.POLLOUT)
        if not self._mp:
            import os

            self._os = os
            self._fd = self.stdin.fileno()
            self._pending = b""
            self.stdout.flush()

    def writable(self):
        if self.stalled:
            return False
        if self._mp:
            # ipoll reuses its result tuple: no allocation in the steady state.
            for _obj, ev in self._po.ipoll(0):
                return bool(ev & select.POLLOUT)
            return False
        return bool(self._po.poll(0))

    def events(self):
        """1 | 2: input is waiting (1), there is room to write (2); from one poll on a board."""
        if self._one:
            for _obj, ev in self._pio.ipoll(0):
                w = 0 if self.stalled or not ev & select.POLLOUT else 2
                return w | (1 if ev & select.POLLIN and not self.eof else 0)
            return 0
        r = 0
        if not self.eof:
            if not self._mp and self._pending:
                r = 1
            else:
                for _obj, ev in self._pi.ipoll(0) if self._mp else self._pi.poll(0):
                    r = 1 if ev else 0  # POLLHUP too: read_byte sees the end
        return r | (2 if self.writable() else 0)

    def write(self, mv):
        """Write the bytes; returns how many went out (fewer: the host stopped reading and the CDC gave up)."""
        if self.stalled:
            return 0  # the test seam: as a full FIFO that nobody drains (the real write waits 500 ms first)
        n = self._w(mv)
        if not self._mp:
            self.stdout.buffer.flush()
        return n

    def read_byte(self):
        """One input byte, or -1 when none is waiting (or stdin is closed)."""
        if self.eof:
            return -1
        if self._mp:
            for _obj, ev in self._pi.ipoll(0):
                if not ev & select.POLLIN:
                    if ev:  # POLLHUP/POLLERR without data: the host side went away
                        self._close()
                    return -1
                if self.stdin.buffer.readinto(self._rb) != 1:
                    self._close()
                    return -1
                return self._rb[0]
            return -1
        if not self._pending:
            if not self._pi.poll(0):
                return -1
            self._pending = self._os.read(self._fd, 512)
            if not self._pending:
                self._close()
                return -1
        b = self._pending[0]
        self._pending = self._pending[1:]
        return b

    def _close(self):
        # Only reachable on the virtual board (a pipe); a real CDC port never reports EOF.
        self.eof = True
        try:
            self._pi.unregister(self.stdin)
        except Exception:
            pass
