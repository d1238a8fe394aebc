"""Capture the streams under tests/data/ once from the virtual board (real firmware, real MicroPython).

Run from the repository root: ``.venv/bin/python tools/make_test_streams.py``. It writes, for a 4×5
grid (30 mm pitch) and a magnet circling 40 mm above it:

- ``tests/data/grid4x5.toml``: the layout (with firmware wiring);
- ``tests/data/circle_4x5.bin``: the raw bytes the firmware wrote to its USB CDC port, 3 s of
  virtual time, no emulator noise (quantization only);
- ``tests/data/circle_4x5_truth.csv``: the magnet path, one row per field step (``t`` = step·dt in
  s of the board's clock since boot; mm; unit axis). The field of a cycle is the step
  ⌊t_us / dt_us⌋ of its first SM.

Rerun only when the firmware's output format changes; commit the outputs.
"""

import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "host" / "src"))
sys.path.insert(0, str(ROOT / "host" / "src" / "magloc" / "vboard" / "mp"))

from emu import write_field_file  # noqa: E402

from magloc.layout import Layout, dump_layout  # noqa: E402
from magloc.sim.paths import circle  # noqa: E402
from magloc.sim.simulate import sensor_fields  # noqa: E402
from magloc.tables import write_truth  # noqa: E402

DT_US = 10_000
FW = ("wire", "mlx90393", "tca9548a", "scanner", "config", "port", "app")


def wiring(n):
    """Scan order = channel-major over 0x0C..0x0F on mux 0x70, as firmware/config.json."""
    return [{"id": i, "mux": 0x70, "channel": i // 4, "address": 0x0C + i % 4} for i in range(n)]


def main():
    data = ROOT / "tests" / "data"
    data.mkdir(exist_ok=True)
    n = 20
    wires = wiring(n)
    lay = Layout.grid(
        4,
        5,
        0.030,
        channel=tuple(w["channel"] for w in wires),
        address=tuple(w["address"] for w in wires),
        mux=tuple(w["mux"] for w in wires),
    )
    lay = lay.replace(array={**lay.array, "mlx": {**lay.array["mlx"], "dig_filt": 2}})
    path = circle([0.0, 0.0, 0.040], 0.030, 500, rate_hz=1e6 / DT_US)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        build = tmp / "mpy"
        build.mkdir()
        for name in FW:
            subprocess.run(
                ["mpy-cross", "-o", str(build / f"{name}.mpy"), str(ROOT / "firmware" / f"{name}.py")], check=True
            )
        for name in ("emu", "vboard_main"):
            src = ROOT / "host" / "src" / "magloc" / "vboard" / "mp" / f"{name}.py"
            subprocess.run(["mpy-cross", "-o", str(build / f"{name}.mpy"), str(src)], check=True)
        cfg = json.loads((ROOT / "firmware" / "config.json").read_text())
        cfg["sensors"] = wires
        (tmp / "config.json").write_text(json.dumps(cfg))
        B = sensor_fields(lay, path)
        write_field_file(tmp / "fields.mlxf", np.rint(B * 1e9).astype(int).tolist(), DT_US)
        env = dict(os.environ, MICROPYPATH=str(build))
        out = subprocess.run(
            [
                "micropython",
                "-X",
                "heapsize=160k",
                "-m",
                "vboard_main",
                "--fields",
                "fields.mlxf",
                "--until-us",
                "3000000",
            ],
            cwd=tmp,
            env=env,
            stdin=subprocess.DEVNULL,
            capture_output=True,
            check=True,
        ).stdout
    (data / "circle_4x5.bin").write_bytes(out)
    write_truth(data / "circle_4x5_truth.csv", path.t, path.position, path.axis)
    dump_layout(lay, data / "grid4x5.toml")
    print(f"wrote {len(out)} bytes of stream, {len(path)} truth rows")


if __name__ == "__main__":
    if shutil.which("micropython") is None:
        sys.exit("needs the micropython and mpy-cross commands of .venv on PATH")
    main()
