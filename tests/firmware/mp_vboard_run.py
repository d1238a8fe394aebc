"""Run the firmware on the virtual board without a pty or stdin (tests/firmware, the 32-bit port):

    mp_vboard_run.py CONFIG.json UNTIL_US INPUT_FILE|- HOLD_US FIELDS|-

INPUT_FILE's bytes are the host's commands (seen from virtual time HOLD_US on); the board's output goes
to stdout as hex, one line (the WebAssembly port's stdout is text)."""

import sys
from binascii import hexlify

import vboard_main


class BufPort:
    """The CDC port as two buffers: input given up front, output collected."""

    def __init__(self, data):
        self.inp = data
        self.i = 0
        self.out = bytearray()
        self.stalled = False

    def writable(self):
        return not self.stalled

    def write(self, mv):
        self.out += mv

    def read_byte(self):
        if self.i < len(self.inp):
            self.i += 1
            return self.inp[self.i - 1]
        return -1


cfg, until, inp, hold, fields = sys.argv[1], int(sys.argv[2]), sys.argv[3], int(sys.argv[4]), sys.argv[5]
data = b""
if inp != "-":
    with open(inp, "rb") as f:
        data = f.read()
port = BufPort(data)
a, holder = vboard_main.make(
    config=cfg, until_us=until, port=port, hold_input_us=hold, fields=None if fields == "-" else fields
)
try:
    a.run()
except SystemExit:
    pass
sys.stdout.write(hexlify(port.out).decode())
sys.stdout.write("\n")
