"""CRC-32 (IEEE 802.3, as binascii.crc32) in viper: machine-word arithmetic, so it allocates nothing
on a 32-bit port, where most CRC values (3 in 4 are >= 2**30) would be heap long ints.

Table-driven, one lookup a byte: the bitwise loop took about 500 µs for a 171-byte DATA body on an
RP2040 (8 shifts a byte); the table (1 KB, built at import in machine words) takes one step a byte.

Needs a native emitter: rp2 (armv6m), esp32 (xtensawin), the unix port (x64). Elsewhere importing
this module is a SyntaxError and crc.py falls back. Compile with ``mpy-cross -march=...``.
"""

import micropython

# ruff: noqa: F821  (ptr8, ptr32 and uint are viper types, known to the MicroPython compiler only)

_TABLE = bytearray(1024)  # 256 x u32, native byte order


@micropython.viper
def _fill(t: ptr32):
    # Constants above 2**30 are built from halves: a literal that large is a long-int object.
    poly = (uint(0xEDB8) << 16) | uint(0x8320)
    i = 0
    while i < 256:
        c = uint(i)
        k = 0
        while k < 8:
            if c & 1:
                c = (c >> 1) ^ poly
            else:
                c = c >> 1
            k += 1
        t[i] = c
        i += 1


_fill(_TABLE)


@micropython.viper
def crc32_into(buf: ptr8, n: int, mv):  # mv: unused here (crc.py's common signature)
    t = ptr32(_TABLE)
    ones = (uint(0xFFFF) << 16) | uint(0xFFFF)
    c = ones
    i = 0
    while i < n:
        c = (c >> 8) ^ uint(t[(c ^ uint(buf[i])) & 0xFF])
        i += 1
    c ^= ones
    buf[n] = c & 0xFF
    buf[n + 1] = (c >> 8) & 0xFF
    buf[n + 2] = (c >> 16) & 0xFF
    buf[n + 3] = (c >> 24) & 0xFF
