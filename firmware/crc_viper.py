"""CRC-32 (IEEE 802.3, as binascii.crc32) in viper: machine-word arithmetic, so it allocates nothing
on a 32-bit port, where most CRC values (3 in 4 are >= 2**30) would be heap long ints.

Needs a native emitter: rp2 (armv6m), esp32 (xtensawin), the unix port (x64). Elsewhere importing
this module is a SyntaxError and crc.py falls back. Compile with ``mpy-cross -march=...``.
"""

import micropython

# ruff: noqa: F821  (ptr8 and uint are viper types, known to the MicroPython compiler only)


@micropython.viper
def crc32_into(buf: ptr8, n: int, mv):  # mv: unused here (crc.py's common signature)
    # Constants above 2**30 are built from halves: a literal that large is a long-int object.
    poly = (uint(0xEDB8) << 16) | uint(0x8320)
    ones = (uint(0xFFFF) << 16) | uint(0xFFFF)
    c = ones
    i = 0
    while i < n:
        c ^= uint(buf[i])
        k = 0
        while k < 8:
            if c & 1:
                c = (c >> 1) ^ poly
            else:
                c = c >> 1
            k += 1
        i += 1
    c ^= ones
    buf[n] = c & 0xFF
    buf[n + 1] = (c >> 8) & 0xFF
    buf[n + 2] = (c >> 16) & 0xFF
    buf[n + 3] = (c >> 24) & 0xFF
