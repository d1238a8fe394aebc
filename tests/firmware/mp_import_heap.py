"""Imported last by ``tools/mp32.mjs --import-steps`` (tests/firmware/test_mp32.py, benchmarks/firmware.py):
build the firmware's objects for 20 sensors with an 8-cycle filter (the config of mp_import_cfg.py), as
app.setup does before the first scan (the bus is not touched by the constructors)."""

import scanner
from mp_import_cfg import cfg

import wire

sc = scanner.Scanner(None, None, cfg, None, None)
fr = wire.DataFrame(sc.n)
tf = wire.TempFrame(sc.n)
rx = bytearray(wire.MAX_ENCODED)  # App's command buffer
