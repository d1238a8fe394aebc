"""The emulated-RP2040 bench from the host: the firmware as ``magloc flash --mpy`` installs it on a LittleFS2
image, run by tools/rp2040/bench.mjs (rp2040js + the chip emulator), the USB output decoded here.

CPython only (kept to the syntax mpy-cross also compiles: every module of this directory is built for the unix
port). The two images the bench needs are the user's (docs/hardware.md, "The emulated RP2040"): the
MicroPython v1.28.0 UF2 for RPI_PICO and the RP2040 bootrom; nothing here builds or fetches them.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

from magloc.device.firmware import compile_mpy, find_tool, firmware_files
from magloc.errors import DeviceError, InputError

__all__ = ["ROOT", "Run", "available", "check_images", "run"]

ROOT = Path(__file__).resolve().parents[1]
TOOLS = ROOT / "tools" / "rp2040"
VB = ROOT / "host" / "src" / "magloc" / "vboard" / "mp"
RP2040JS = ROOT / "tools" / "node_modules" / "rp2040js"
_START_MS = 1000 + 250  # main.py's START_DELAY_MS, then start-up (scan, configuration, timing)


def available() -> bool:
    """node, rp2040js (npm ci), the unix port and mpy-cross are there (the images are the caller's)."""
    return bool(shutil.which("node") and RP2040JS.exists() and find_tool("micropython") and find_tool("mpy-cross"))


def check_images(uf2, bootrom) -> tuple[Path, Path]:
    """Both image paths exist and look right; InputError naming the file otherwise."""
    u, b = Path(uf2), Path(bootrom)
    for p, what in ((u, "--uf2"), (b, "--bootrom")):
        if not p.is_file():
            raise InputError(f"Input {what} must be an existing file; instead received {str(p)!r}.")
    if u.read_bytes()[:4] != b"UF2\n":
        raise InputError(f"Input --uf2 must be a UF2 image (MicroPython for RPI_PICO); instead {str(u)!r} is not.")
    n = b.stat().st_size
    if n != 16384 and b"Uint32Array" not in b.read_bytes()[:4096]:
        raise InputError(
            f"Input --bootrom must be the RP2040 bootrom (16384 bytes, or rp2040js's bootrom.ts); instead "
            f"{str(b)!r} has {n} bytes."
        )
    return u, b


@dataclass
class Run:
    frames: list  # decoded frames (magloc.wire.framing)
    usb: bytes
    stats: dict  # bench.mjs's summary line
    profile: dict | None = None  # tools/rp2040/profile_main.py's PROFILE line, when it ran
    data: list = field(default_factory=list)

    def periods_us(self, skip: int = 5) -> list[int]:
        """Cycle periods from consecutive DATA t_us (the board's ticks_us: the emulated clock), mod 2**30."""
        t = [f[3] for f in self.data[skip:]]
        return [(b - a) % (1 << 30) for a, b in zip(t, t[1:])]


def _image(out: Path, cfg: dict, work: Path, main: Path | None) -> None:
    mp = find_tool("micropython")
    files = compile_mpy(firmware_files(), work / "mpy", find_tool("mpy-cross"), "armv6m")
    (work / "config.json").write_text(json.dumps(cfg))
    args = [str(f) for f in files if not (main and f.name == "main.py")]
    args.append(f"config.json={work / 'config.json'}")
    if main:
        args.append(f"main.py={main}")
    r = subprocess.run(
        [mp, "-X", "heapsize=4m", str(TOOLS / "lfs_image.py"), str(out)] + args, capture_output=True, text=True
    )
    if r.returncode:
        raise DeviceError(f"lfs_image.py failed: {r.stderr.strip()}")


def run(uf2, bootrom, cfg: dict, ms: float, *, profile: bool = False, timeout: float = 900) -> Run:
    """Run the firmware (or, with ``profile``, tools/rp2040/profile_main.py as main.py) on the emulated
    RP2040 for ``ms`` of emulated time with config ``cfg`` (its "vboard" key is the emulated world)."""
    from magloc.wire import protocol as P
    from magloc.wire.framing import FrameDecoder

    u, b = check_images(uf2, bootrom)
    with tempfile.TemporaryDirectory(prefix="magloc-rp2040-") as d:
        work = Path(d)
        img = work / "fs.img"
        _image(img, cfg, work, TOOLS / "profile_main.py" if profile else None)
        usb = work / "usb.bin"
        cmd = [shutil.which("node"), str(TOOLS / "bench.mjs"), "--uf2", str(u), "--bootrom", str(b)]
        cmd += ["--fs", str(img), "--config", str(work / "config.json"), "--ms", str(ms), "--out", str(usb)]
        for p in (ROOT / "firmware", VB, TOOLS):
            cmd += ["--py", str(p)]
        r = subprocess.run(["nice"] + cmd, capture_output=True, text=True, timeout=timeout, cwd=ROOT)
        if r.returncode:
            raise DeviceError(f"tools/rp2040/bench.mjs failed: {r.stderr.strip()[-2000:]}")
        data = usb.read_bytes()
    stats = json.loads(r.stdout.strip().splitlines()[-1])
    frames = FrameDecoder().feed(data)
    out = Run(frames, data, stats, data=[f for f in frames if f[1] == P.DATA])
    if profile:
        m = re.search(rb"PROFILE (\{.*?\})\r?\n", data)
        if not m:
            raise DeviceError(f"the profile run printed no PROFILE line; its output ends {data[-300:]!r}")
        out.profile = json.loads(m.group(1))
    return out


def start_ms(cycles: int, cycle_ms: float) -> float:
    """Emulated time for ``cycles`` cycles of about ``cycle_ms`` after the board's start."""
    return _START_MS + cycles * cycle_ms
