"""CRC-32 of a frame body, written little-endian after it (SPEC §2.1), without a heap long int.

``crc32_into(buf, n, mv)`` writes the CRC-32 of ``buf[0:n]`` into ``buf[n:n + 4]``; ``mv`` is a
memoryview of ``buf[0:n]`` (used by the binascii path only; the caller keeps it, so no slice is made).
Three implementations, identical bytes (tests/firmware/test_crc.py checks them against
protocol/vectors); ``IMPL`` names the one chosen at import:

- ``"viper"`` (crc_viper.py): ports with a native emitter (rp2, esp32, unix);
- ``"binascii"``: 64-bit ports without one, where binascii.crc32's result is a small int;
- ``"table"``: 32-bit ports without a native emitter (the WebAssembly port): a byte table split in
  16-bit halves, so every intermediate value is a small int. Slower, but allocation-free.
"""

import sys
from array import array
from binascii import crc32

_TLO = None
_THI = None


def crc32_binascii_into(buf, n, mv):
    c = crc32(mv)  # a long int on 32-bit ports when c >= 2**30: not used there
    buf[n] = c & 0xFF
    buf[n + 1] = (c >> 8) & 0xFF
    buf[n + 2] = (c >> 16) & 0xFF
    buf[n + 3] = (c >> 24) & 0xFF


def _make_table():
    # In 16-bit halves too: the table of the reflected polynomial 0xEDB88320 without a long int.
    global _TLO, _THI
    tlo = array("H", bytes(512))
    thi = array("H", bytes(512))
    for i in range(256):
        lo = i
        hi = 0
        for _ in range(8):
            odd = lo & 1
            lo = (lo >> 1) | ((hi & 1) << 15)
            hi >>= 1
            if odd:
                lo ^= 0x8320
                hi ^= 0xEDB8
        tlo[i] = lo
        thi[i] = hi
    _TLO, _THI = tlo, thi


def crc32_table_into(buf, n, mv):
    if _TLO is None:
        _make_table()
    tlo = _TLO
    thi = _THI
    lo = 0xFFFF
    hi = 0xFFFF
    for i in range(n):
        j = (lo ^ buf[i]) & 0xFF
        lo = ((lo >> 8) | ((hi & 0xFF) << 8)) ^ tlo[j]
        hi = (hi >> 8) ^ thi[j]
    lo ^= 0xFFFF
    hi ^= 0xFFFF
    buf[n] = lo & 0xFF
    buf[n + 1] = lo >> 8
    buf[n + 2] = hi & 0xFF
    buf[n + 3] = hi >> 8


def _pick():
    try:
        import crc_viper

        return crc_viper.crc32_into, "viper"
    except (ImportError, SyntaxError, ValueError):  # no native emitter, or a .mpy for another arch
        pass
    if sys.maxsize > 0x7FFFFFFF:
        return crc32_binascii_into, "binascii"
    _make_table()
    return crc32_table_into, "table"


crc32_into, IMPL = _pick()
