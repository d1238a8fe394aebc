"""Run a script on the 32-bit MicroPython (the WebAssembly port under node, tools/mp32.mjs), for the firmware
tests and benchmarks/firmware.py. ``make test`` installs the port with ``npm ci`` in tools/ (tools/package.json)."""

from __future__ import annotations

import json
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

from magloc.errors import DeviceError

__all__ = ["MP32_PKG", "Mp32Run", "available", "run"]

ROOT = Path(__file__).resolve().parents[1]
MP32 = ROOT / "tools" / "mp32.mjs"
MP32_PKG = ROOT / "tools" / "node_modules" / "@micropython" / "micropython-webassembly-pyscript"


@dataclass
class Mp32Run:
    out: bytes
    err: str
    heap_total: int  # GC heap after the run (B): above the --heap size means it had to grow
    heap_used: int

    def json(self):
        return json.loads(self.out.decode().strip().splitlines()[-1])


def available() -> bool:
    return shutil.which("node") is not None and MP32_PKG.exists()


def run(script, *args, dirs=(), heap="1m", extra=(), timeout=300) -> Mp32Run:
    """``node tools/mp32.mjs --heap heap [--dir d]... [extra...] script args...``; DeviceError if it fails."""
    if not available():
        raise DeviceError("the 32-bit MicroPython is not installed: run `npm ci` (make test does)")
    cmd = [shutil.which("node"), str(MP32), "--heap", str(heap)]
    for d in dirs:
        cmd += ["--dir", str(d)]
    cmd += [str(x) for x in extra]
    p = subprocess.run(cmd + [str(script)] + [str(a) for a in args], capture_output=True, timeout=timeout)
    err = p.stderr.decode(errors="replace")
    if p.returncode:
        raise DeviceError(f"mp32 {Path(script).name} failed: {err[-3000:]}")
    tail = [ln for ln in err.splitlines() if ln.startswith("mp32: heap_total=")][-1].split()
    return Mp32Run(p.stdout, err, int(tail[1].split("=")[1]), int(tail[2].split("=")[1]))
