"""Imported last by ``tools/mp32.mjs --import-steps`` (tests/firmware/test_mp32.py, benchmarks/firmware.py):
build the firmware's objects for 20 sensors with an 8-cycle filter, as app.setup does before the first
scan (the bus is not touched by the constructors)."""

import config
import scanner
import wire

cfg = config.validate(
    {
        "muxes": [112],
        "sensors": [{"id": i, "mux": 112, "channel": i // 4, "address": 12 + i % 4} for i in range(20)],
        "filter": 8,
    }
)
sc = scanner.Scanner(None, None, cfg, None, None)
fr = wire.DataFrame(sc.n)
rx = bytearray(wire.MAX_ENCODED)  # App's command buffer
