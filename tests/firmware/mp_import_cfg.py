"""Imported by ``tools/mp32.mjs --import-steps`` before mp_import_heap.py (tests/firmware/test_mp32.py,
benchmarks/firmware.py): the config validated, as app.setup does first; its garbage is collectable before the
objects are built (one step each, as the modules are)."""

import config

cfg = config.validate(
    {
        "muxes": [112],
        "sensors": [{"id": i, "mux": 112, "channel": i // 4, "address": 12 + i % 4} for i in range(20)],
        "filter": 8,
    }
)
