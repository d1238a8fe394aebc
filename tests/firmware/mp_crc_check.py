"""Run under MicroPython (unix port or the 32-bit WebAssembly port; tests/firmware/test_mp32.py):
every CRC-32 path of firmware/crc.py recomputes the CRC of every frame of protocol/vectors/*.bin.

    micropython mp_crc_check.py VECTOR_DIR  ->  one JSON line
"""

import gc
import json
import os
import sys

import crc

import wire

impls = {"binascii": crc.crc32_binascii_into, "table": crc.crc32_table_into}
try:
    import crc_viper

    impls["viper"] = crc_viper.crc32_into
except (ImportError, SyntaxError, ValueError):
    pass

vdir = sys.argv[1]
frames = []
for name in sorted(os.listdir(vdir)):
    if name.endswith(".bin"):
        with open(vdir + "/" + name, "rb") as f:
            data = f.read()
        for enc in data.split(b"\x00"):
            if enc:
                try:
                    frames.append(wire.cobs_decode(enc))
                except ValueError:
                    pass  # the corrupted vectors
ok = {}
alloc = {}
for k in impls:
    fn = impls[k]
    good = 0
    for dec in frames:
        n = len(dec) - 4
        if n < 1:
            continue
        buf = bytearray(dec)
        fn(buf, n, memoryview(buf)[0:n])
        good += buf[n:] == dec[n:]
    ok[k] = good
    # Allocation of 100 calls over one 174-byte DATA-sized body whose CRC is >= 2**30.
    body = bytearray(178)
    for i in range(174):
        body[i] = (i * 7) & 0xFF
    mv = memoryview(body)[0:174]
    fn(body, 174, mv)
    gc.collect()
    a0 = gc.mem_alloc()
    for _ in range(100):
        fn(body, 174, mv)
    alloc[k] = gc.mem_alloc() - a0
    top = body[177]
# frames whose stored CRC checks (the corrupted vectors' bad CRCs never do, in any path)
print(
    json.dumps(
        {
            "impl": crc.IMPL,
            "frames": len(frames),
            "ok": ok,
            "alloc_100": alloc,
            "maxsize_31": sys.maxsize == 2**31 - 1,
            "crc_top_byte": top,
        }
    )
)
