"""The figures of the last emulated-RP2040 run: the CPU cost model of the virtual board uses them (emu.VirtualClock).

Written by ``benchmarks/firmware.py --uf2 F --bootrom B --write-figures`` (the command is in FIGURES): the firmware
on rp2040js (an instruction-level RP2040 at 125 MHz running MicroPython v1.28.0's rp2 port), 20 sensors, 400 kHz,
OSR 0 / DF 2, SM/RM and burst mode. ``factor``: RP2040 µs of CPU per µs of the firmware's own time on the unix port,
both measured in that run (the emulated cycle minus its bus time, over the virtual board's charged host time);
``reference_us``: the reference workload (emu.reference_us) on that host then, to scale to another host.
tests/firmware/test_rp2040_cost.py checks that the cost model reproduces these cycles within 20 %.
The emulator has no XIP-flash or cache-miss model: a real Pico is slower still.
"""

FIGURES = {
    "date": "2026-12-20",
    "command": [
        "benchmarks/firmware.py",
        "--uf2",
        "firmware-v1.28.0-RPI_PICO.uf2",
        "--bootrom",
        "bootrom.ts",
        "--cycles",
        "300",
        "--write-figures",
    ],
    "micropython": "v1.28.0 (rp2, RPI_PICO)",
    "factor": 17.848,
    "reference_us": 1583,
    "modes": {
        "smrm": {
            "cycle_us": 8657,
            "bus_us": 7100.0,
        },
        "burst": {
            "cycle_us": 6270,
            "bus_us": 4900.0,
        },
    },
    "host_cpu_us": {
        "smrm": 105.0,
        "burst": 59.0,
    },
}
