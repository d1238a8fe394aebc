"""The firmware on a 32-bit MicroPython (the WebAssembly port under node, tools/mp32.mjs): a small int
holds 31 bits there, as on an RP2040 or ESP32-S3, so a value >= 2**30 is a heap long int."""

import pytest

from helpers.firmware import FW, MICROPYTHON, ROOT, TOOLS, build_mpy, mp32

pytestmark = pytest.mark.firmware
HERE = ROOT / "tests" / "firmware"
VECTORS = ROOT / "protocol" / "vectors"
PICO_HEAP = 160 * 1024  # about an RP2040's free heap with MicroPython


def test_interpreter_is_32_bit(tmp_path):
    s = tmp_path / "s.py"
    s.write_text("import sys\nprint(sys.maxsize == 2**31 - 1, 2**30 + 0 > 0)\n")
    assert mp32(s).out.split() == [b"True", b"True"]


def test_crc_paths_give_the_vector_bytes_and_allocate_nothing_on_32_bits():
    r = mp32(HERE / "mp_crc_check.py", VECTORS, dirs=[FW, VECTORS]).json()
    assert r["maxsize_31"] and r["impl"] == "table"  # no native emitter in the WebAssembly port
    good = r["frames"] - 1  # corrupted.bin holds one frame whose CRC is wrong on purpose
    assert r["ok"] == {"binascii": good, "table": good}
    assert r["crc_top_byte"] >= 0x40  # the benchmark body's CRC is >= 2**30 ...
    assert r["alloc_100"]["table"] == 0
    assert r["alloc_100"]["binascii"] >= 100 * 16  # ... which binascii returns as a long int here


def test_viper_crc_on_the_unix_port():
    import subprocess

    if MICROPYTHON is None:
        pytest.skip("micropython not installed")
    p = subprocess.run(
        [MICROPYTHON, str(HERE / "mp_crc_check.py"), str(VECTORS)],
        capture_output=True,
        env={"MICROPYPATH": str(FW)},
        timeout=60,
    )
    import json

    r = json.loads(p.stdout)
    good = r["frames"] - 1
    assert r["impl"] == "viper" and r["ok"] == {"viper": good, "binascii": good, "table": good}
    assert r["alloc_100"]["viper"] == 0


def bench32(tmp_path, cfg, cycles):
    import json

    build_mpy(tmp_path, march=None)
    (tmp_path / "cfg.json").write_text(json.dumps(cfg))
    return mp32(TOOLS / "bench_mp.py", tmp_path / "cfg.json", cycles, dirs=[tmp_path]).json()


@pytest.mark.parametrize("burst", [False, True])
def test_no_allocation_per_cycle_on_32_bits(tmp_path, burst):
    import json

    cfg = json.loads((FW / "config.json").read_text())
    cfg["filter"] = 8
    cfg["mlx"]["burst"] = burst
    # fields past 2**15 nT and noise on: the conversions and the CRC (3 in 4 >= 2**30) take every path
    cfg["vboard"] = {
        "fields": {str(i): [40000 - 3000 * i, -2500 * i, 45000] for i in range(20)},
        "noise_nt": 900,
    }
    r = bench32(tmp_path, cfg, 300)
    assert r["maxsize_31"] and r["crc"] == "table"
    assert r["emu_alloc_bytes"] == 0  # the emulator alone, same traffic: so the count below is the firmware's
    assert r["alloc_bytes"] == 0
    assert r["late_rms"] == 0
    assert r["bytes_out"] > 300 * 170


FIRMWARE_MODULES = "compat,crc,wire,mlx90393,tca9548a,config,passes,scanner,port,app,mp_import_cfg,mp_import_heap"


def import_peak(tmp_path, form):
    """Peak heap (upper bound) of importing the firmware on the 32-bit port, as .mpy or .py."""
    if form == "mpy":
        build_mpy(tmp_path, march=None)  # bytecode only: this port has no native emitter
    else:
        for src in FW.glob("*.py"):
            (tmp_path / src.name).write_bytes(src.read_bytes())
    for name in ("mp_import_cfg.py", "mp_import_heap.py"):
        (tmp_path / name).write_bytes((HERE / name).read_bytes())
    empty = tmp_path / "empty.py"
    empty.write_text("")
    r = mp32(empty, dirs=[tmp_path], heap=str(PICO_HEAP), extra=["--import-steps", FIRMWARE_MODULES])
    return r, r.json()


@pytest.mark.parametrize("form", ["mpy", "py"])
def test_whole_firmware_fits_a_pico_heap(form, tmp_path):
    r, fig = import_peak(tmp_path, form)
    print(f"{form}: peak {fig['peak']} B of {PICO_HEAP}, headroom {PICO_HEAP - fig['peak']} B")
    assert [s[0] for s in fig["steps"]] == FIRMWARE_MODULES.split(",")
    assert all(s[2] > 0 for s in fig["steps"])
    assert r.heap_total <= PICO_HEAP + 1024, "the heap had to grow: the firmware does not fit"
    # the rest is the scan's headroom: half the heap for the .mpy files `magloc flash --mpy` installs; compiled on
    # the board, the sources keep about 20 KB more (1.3's stuck-bus, wrap and temperature code took the .py form
    # past half): at least 64 KB stay free for the scan, commands and events
    assert fig["peak"] < (PICO_HEAP // 2 if form == "mpy" else PICO_HEAP - 65536)
