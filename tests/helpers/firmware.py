"""Helpers and fixtures for the firmware tests (tests/firmware/conftest.py imports the fixtures): build .mpy files,
run the virtual board under the real ``micropython`` unix port (or in-process under CPython for coverage),
decode its output with the host decoder (magloc.wire.framing.FrameDecoder)."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import mp32 as mp32mod  # tools/ (tests/conftest.py puts it on sys.path)
import pytest

from magloc.device.firmware import compile_mpy, find_tool, unix_port_sources, uses_native_code
from magloc.wire import protocol as P
from magloc.wire.framing import FrameDecoder

ROOT = Path(__file__).resolve().parents[2]
FW = ROOT / "firmware"
VB = ROOT / "host" / "src" / "magloc" / "vboard" / "mp"  # the MicroPython side
TOOLS = ROOT / "tools"
MICROPYTHON = find_tool("micropython")
MPY_CROSS = find_tool("mpy-cross")
# The unix port's objects are about twice a 32-bit port's, and the emulator shares the heap: the Pico-sized
# heap is checked on the 32-bit port (test_mp32.py).
HEAP = "320k"


def base_config(**over):
    c = json.loads((FW / "config.json").read_text())
    c.update(over)
    return c


# MLX90393 datasheet Rev003 Table 14 (HALLCONF 0xC, RES 0), nT/LSB per GAIN_SEL: what the emulated chip
# converts with (the firmware's HELLO lsb_ut is the closed form, within the table's rounding).
TABLE14_XY = (751, 601, 451, 376, 300, 250, 200, 150)
TABLE14_Z = (1210, 968, 726, 605, 484, 403, 323, 242)


def expected_counts(n_t, gain=7, res=0, z=False):
    q = (TABLE14_Z if z else TABLE14_XY)[gain] << res
    return (2 * n_t + q) // (2 * q)  # nearest, halves up


@pytest.fixture(scope="session")
def mpy_dir(tmp_path_factory):
    if MICROPYTHON is None or MPY_CROSS is None:
        pytest.skip("micropython / mpy-cross not installed")
    d = tmp_path_factory.mktemp("mpy")
    build_mpy(d)
    return d


def build_mpy(d, march="host"):
    """Firmware + virtual-board modules and the benchmark body (tools/bench_mp.py) as .mpy in ``d`` (viper
    code for ``march``; None: left out)."""
    srcs = unix_port_sources() + [TOOLS / "bench_mp.py"]
    if march is None:
        srcs = [p for p in srcs if not uses_native_code(p)]
    compile_mpy(srcs, Path(d), MPY_CROSS, march=march)


def mp32(script, *args, dirs=(), heap="1m", timeout=300, extra=()):
    """Run ``script`` on the 32-bit MicroPython (WebAssembly port under node, tools/mp32.mjs)."""
    if not mp32mod.available():
        pytest.skip("32-bit MicroPython not installed (make test runs npm ci)")
    return mp32mod.run(script, *args, dirs=dirs, heap=heap, extra=extra, timeout=timeout)


class Result:
    def __init__(self, out, err=b"", rc=0):
        self.out = out
        self.err = err
        self.rc = rc
        self.dec = FrameDecoder()
        self.frames = self.dec.feed(out)
        self.data = [f for f in self.frames if f[1] == P.DATA]
        self.hellos = [f[2] for f in self.frames if f[1] == P.HELLO]
        self.events = [(f[2], f[3], f[4]) for f in self.frames if f[1] == P.EVENT]
        self.acks = [(f[2], f[3]) for f in self.frames if f[1] == P.ACK]

    def events_of(self, code):
        return [e for e in self.events if e[0] == code]

    def raw(self, frame, i):
        r = frame[7]
        return tuple(int.from_bytes(r[6 * i + 2 * k : 6 * i + 2 * k + 2], "little", signed=True) for k in range(3))


def command(cmd_type, token, changes=None):
    return P.frame(P.encode_command(cmd_type, token, changes))


@pytest.fixture(scope="session")
def mpy32_dir(tmp_path_factory):
    """The firmware and the virtual board as bytecode .mpy for the 32-bit port (no native emitter there)."""
    if MPY_CROSS is None:
        pytest.skip("mpy-cross not installed")
    d = tmp_path_factory.mktemp("mpy32")
    build_mpy(d, march=None)
    shutil.copy(ROOT / "tests" / "firmware" / "mp_vboard_run.py", d)
    return d


def run_mp32(mpy32_dir, tmp_path, until_us, stdin, fields, hold_input_us):
    """The virtual board on the 32-bit port (no pty, no stdin: mp_vboard_run.py); its output bytes."""
    inp = "-"
    if stdin:
        (tmp_path / "stdin.bin").write_bytes(stdin)
        inp = tmp_path / "stdin.bin"
    dirs = [mpy32_dir, tmp_path] + ([Path(fields).parent] if fields else [])
    r = mp32(
        mpy32_dir / "mp_vboard_run.py", tmp_path / "config.json", until_us, inp, hold_input_us, fields or "-", dirs=dirs
    )
    return bytes.fromhex(r.out.decode().strip().splitlines()[-1])


@pytest.fixture
def vboard(mpy_dir, tmp_path, request):
    """run(cfg, until_us, stdin=b"", fields=None, hold_input_us=0, cpython=False, mp32=False) -> Result:
    the unix port by default; CPython, or the 32-bit WebAssembly port (without a pty or stdin pipe)."""

    def run(cfg, until_us, stdin=b"", fields=None, hold_input_us=0, cpython=False, extra=(), mp32=False):
        (tmp_path / "config.json").write_text(json.dumps(cfg) if isinstance(cfg, dict) else cfg)
        if mp32:
            d = request.getfixturevalue("mpy32_dir")
            return Result(run_mp32(d, tmp_path, until_us, stdin, fields, hold_input_us))
        args = ["--until-us", str(until_us)]
        if fields:
            args += ["--fields", str(fields)]
        if hold_input_us:
            args += ["--hold-input-us", str(hold_input_us)]
        args += list(extra)
        if cpython:
            cmd = [sys.executable, str(VB / "vboard_main.py"), "--fw", str(FW)] + args
            env = dict(os.environ)
        else:
            cmd = [MICROPYTHON, "-X", "heapsize=" + HEAP, "-m", "vboard_main"] + args
            env = dict(os.environ, MICROPYPATH=str(mpy_dir))
        p = subprocess.run(cmd, input=stdin, capture_output=True, cwd=tmp_path, env=env, timeout=120)
        assert p.returncode == 0, p.stderr.decode() + p.stdout[-2000:].decode("latin-1")
        return Result(p.stdout, p.stderr, p.returncode)

    return run


@pytest.fixture
def inproc(tmp_path, monkeypatch):
    """Run the firmware + emulator in this CPython process (coverage). Returns a function
    run(cfg, until_us, script=[(t_us, bytes)], fields=None) -> (Result, holder)."""
    for p in (str(FW), str(VB)):
        monkeypatch.syspath_prepend(p)
    for m in ("app", "wire", "config", "scanner", "mlx90393", "tca9548a", "port", "emu", "vboard_main"):
        sys.modules.pop(m, None)
    import vboard_main

    class ScriptPort:
        def __init__(self):
            self.out = bytearray()
            self.script = []
            self.clock = None
            self.stalled = False
            self.pending = b""

        def writable(self):
            return not self.stalled

        def write(self, mv):
            self.out += bytes(mv)

        def read_byte(self):
            if not self.pending and self.script and self.clock.now_us() >= self.script[0][0]:
                self.pending = self.script.pop(0)[1]
            if not self.pending:
                return -1
            b = self.pending[0]
            self.pending = self.pending[1:]
            return b

    def run(cfg, until_us, script=(), fields=None, log_limit=0):
        monkeypatch.chdir(tmp_path)
        (tmp_path / "config.json").write_text(json.dumps(cfg) if isinstance(cfg, dict) else cfg)
        port = ScriptPort()
        port.script = sorted(script)
        a, holder = vboard_main.make(
            config="config.json", fields=fields, until_us=until_us, fw=str(FW), port=port, log_limit=log_limit
        )
        port.clock = holder["clock"]
        try:
            a.run()
        except SystemExit:
            pass
        return Result(bytes(port.out)), holder

    yield run
    for m in ("app", "wire", "config", "scanner", "mlx90393", "tca9548a", "port", "emu", "vboard_main"):
        sys.modules.pop(m, None)
