"""Write a LittleFS2 image of an RP2040 MicroPython filesystem holding the given files (run by the unix port).

    micropython -X heapsize=4m tools/rp2040/lfs_image.py OUT.img [NAME=]FILE...

Each FILE goes to the image's root under its own name, or under NAME.

rp2040js does not emulate flash writes, so the board's filesystem cannot be filled through its REPL: the
bench (tools/rp2040/bench.mjs) loads this image into the emulated flash instead. The geometry must match
what the rp2 port (v1.28, RPI_PICO) mounts: ``MICROPY_HW_FLASH_STORAGE_BYTES`` = 1408 KB = 352 blocks of
4096 bytes at flash offset 0xA0000, LittleFS2 with a program size of 256 bytes (its _boot.py:
``VfsLfs2(bdev, progsize=256)``). A wrong image is not an error there: the port formats the flash and
boots with an empty filesystem, so the bench checks that the firmware's BOOT event arrives.
"""

import sys

try:
    import vfs
except ImportError:  # older ports keep the VFS classes in os
    import os as vfs

_BLOCK = 4096
_BLOCKS = 352


class RAMFlash:
    """A block device over a bytearray with the erase semantics of NOR flash (erased = 0xFF)."""

    def __init__(self):
        self.data = bytearray(b"\xff" * (_BLOCK * _BLOCKS))

    def readblocks(self, n, buf, off=0):
        a = n * _BLOCK + off
        buf[:] = self.data[a : a + len(buf)]

    def writeblocks(self, n, buf, off=None):
        a = n * _BLOCK + (off or 0)
        if off is None:  # the simple interface: erase, then write whole blocks
            for k in range(len(buf) // _BLOCK):
                self.ioctl(6, n + k)
        self.data[a : a + len(buf)] = buf

    def ioctl(self, op, arg):
        if op == 4:  # block count
            return _BLOCKS
        if op == 5:  # block size
            return _BLOCK
        if op == 6:  # erase one block
            a = arg * _BLOCK
            self.data[a : a + _BLOCK] = b"\xff" * _BLOCK
        return 0


def main(argv):
    if len(argv) < 2:
        sys.stderr.write("usage: lfs_image.py OUT.img [NAME=]FILE...\n")
        return 2
    dev = RAMFlash()
    vfs.VfsLfs2.mkfs(dev, progsize=256)
    fs = vfs.VfsLfs2(dev, progsize=256)
    for path in argv[1:]:
        name, eq, src = path.partition("=")
        if not eq:
            name, src = path.rpartition("/")[2], path
        path = src
        with open(path, "rb") as f:
            data = f.read()
        with fs.open(name, "wb") as g:
            g.write(data)
    with open(argv[0], "wb") as f:
        f.write(dev.data)
    return 0


sys.exit(main(sys.argv[1:]))
