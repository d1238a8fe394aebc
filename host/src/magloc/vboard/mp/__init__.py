"""The virtual board's MicroPython side: the chip emulators (``emu``) and the runner (``vboard_main``).

These modules run under MicroPython (the unix port beside the real firmware, the 32-bit WebAssembly
port, the emulated RP2040's I2C device) and are written in the MicroPython ∩ CPython subset. They
import each other *flatly* (``import emu``): put this directory on ``MICROPYPATH`` or ``sys.path``.
CPython tests import them as ``magloc.vboard.mp.emu``. Never flashed to a board.
"""

# For CPython readers (the tests, the benchmarks): the chip emulators as magloc.vboard.mp.emu.
from magloc.vboard.mp import emu

__all__ = ["emu"]
