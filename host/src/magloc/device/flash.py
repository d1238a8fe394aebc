"""Flashing a board: config.json from a layout, mpremote copy, reset, HELLO check.

The steps of :func:`flash` (``magloc flash``):

1. :func:`firmware_config`: the ``[array]`` table and the per-sensor wiring become a config.json
   (schema: firmware/README.md and ``firmware/config.py validate``, which it is checked against);
   scan order = sorted by (mux, channel, address), so one mux channel is selected once per cycle.
2. :func:`take_repl`: send the REPL command frame (SPEC §4) so a streaming magloc firmware leaves its
   loop, then Ctrl-C and the raw REPL handshake to check that a MicroPython REPL answers; it also reads
   ``sys.implementation._mpy`` and ``sys.platform`` there (for ``--mpy``).
3. ``--mpy``: :func:`mpy_cross_version` against the board's ``_mpy``; each firmware file except
   main.py/boot.py is compiled by mpy-cross into a temporary directory.
4. mpremote (``python -m mpremote connect P resume ...``, one chained command): remove the stale
   counterpart of every module (``x.py`` when ``x.mpy`` is copied and vice versa, because the import
   prefers ``.py``), ``fs cp`` the files and config.json, then reset: ``machine.reset()``, or
   ``sys.exit()`` where there is none (the unix port; the virtual board boots it again).
5. :func:`wait_hello`: reopen the port (retrying while a real board re-enumerates), send INFO, wait for a
   HELLO and :func:`hello_differences` against the generated config.
"""

from __future__ import annotations

import importlib.util
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from magloc.device.firmware import ENTRY, compile_mpy, find_tool, firmware_dir, firmware_files
from magloc.errors import DeviceError, InputError, ProtocolError
from magloc.layout import FIRMWARE_PASS_THROUGH
from magloc.noise import chip_noise
from magloc.wire import protocol as P

__all__ = [
    "DEFAULT_LAYOUT",
    "FlashResult",
    "firmware_config",
    "config_json",
    "flash",
    "hello_differences",
    "mpy_cross_version",
    "resolve_layout",
    "take_repl",
    "validate_config",
    "wait_hello",
]

DEFAULT_LAYOUT = Path(__file__).resolve().parents[1] / "data" / "grid4x5.toml"
# config.json keys a layout's [array] table may carry through untouched (firmware/README.md)
_PASS_THROUGH = FIRMWARE_PASS_THROUGH
_RAW_BANNER = b"raw REPL; CTRL-B to exit\r\n"


def _say(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


# ---------------------------------------------------------------------------------------------
# files and config


def resolve_layout(layout):
    """A Layout from a Layout, a path, or None (the built-in 4×5 grid)."""
    from magloc.layout import Layout
    from magloc.localize.fit.crlb import load_solvable_layout

    if isinstance(layout, Layout):
        return layout
    return load_solvable_layout(DEFAULT_LAYOUT if layout is None else layout)


def chip_noise_ut(layout) -> np.ndarray:
    """Noise (x, y, z) of one raw chip reading at the layout's settings, µT RMS; shape (3,).

    The MLX90393 datasheet Rev003, Figures 2 and 3 noise (:func:`magloc.noise.chip_noise`) at the
    layout's ``[array.mlx]`` OSR / DIG_FILT: what the virtual board's chips emulate by default
    (``noise_nt="datasheet"``, whatever the layout's ``noise`` claims; ``magloc run`` warns when
    the two disagree).
    """
    mlx = (layout.array or {}).get("mlx", {})
    return chip_noise(mlx.get("osr", 0), mlx.get("dig_filt", 7)) * 1e6


def firmware_config(layout) -> dict:
    """The firmware config.json (as a dict) for a layout's ``[array]`` table and sensor wiring.

    Every sensor needs an address; a sensor with a channel needs a mux; raises InputError naming the
    sensor id otherwise. The result passes ``firmware/config.py validate`` (checked here).
    """
    layout = resolve_layout(layout)
    src = layout.source or "layout"
    arr = dict(layout.array or {})
    S = layout.n_sensors
    addr = layout.address or (None,) * S
    chan = layout.channel or (None,) * S
    mux = layout.mux or (None,) * S
    sensors = []
    for i in range(S):
        sid = int(layout.ids[i])
        if addr[i] is None:
            raise InputError(
                f"{src}: sensor id {sid} has no wiring: every sensor needs an address "
                "(and channel and mux when it sits behind a TCA9548A) for magloc flash."
            )
        m = 0 if mux[i] is None else int(mux[i])
        c = 0 if chan[i] is None else int(chan[i])
        if m == 0 and c != 0:
            raise InputError(f"{src}: sensor id {sid} has channel {c} but no mux: give its mux address (0x70..0x77).")
        if m != 0 and not 0x70 <= m <= 0x77:
            raise InputError(
                f"{src}: sensor id {sid} has mux 0x{m:02x}; a TCA9548A is at 0x70..0x77 (0 = wired directly)."
            )
        sensors.append({"id": sid, "mux": m, "channel": c, "address": int(addr[i])})
    sensors.sort(key=lambda s: (s["mux"], s["channel"], s["address"]))
    muxes = sorted({s["mux"] for s in sensors if s["mux"]})
    i2c = {k: int(v) for k, v in (arr.get("i2c") or {}).items() if v is not None}
    mlx_in = arr.get("mlx") or {}
    mlx = {}
    for k in ("gain_sel", "res", "osr", "dig_filt", "osr2"):
        if mlx_in.get(k) is not None:
            mlx[k] = int(mlx_in[k])
    if "res" in mlx:
        mlx["res"] = [mlx["res"]] * 3
    if mlx_in.get("burst") is not None:
        mlx["burst"] = bool(mlx_in["burst"])
    cfg = {
        "i2c": i2c,
        "muxes": muxes,
        "sensors": sensors,
        "mlx": mlx,
        "filter": int(arr.get("filter", 1)),
        "period_us": int(arr.get("period_us", 0)),
    }
    for k in _PASS_THROUGH:
        if k in arr and k != "muxes":
            cfg[k] = arr[k]
    unknown = sorted(set(arr) - {"board", "filter", "period_us", "i2c", "mlx"} - set(_PASS_THROUGH))
    if unknown:
        raise InputError(f"{src}: input [array] keys must be known to the firmware; instead received {unknown!r}.")
    try:
        validate_config(cfg)
    except ValueError as exc:
        raise InputError(f"{src}: the firmware refuses the config generated from this layout: {exc}") from None
    return cfg


def config_json(cfg: dict) -> str:
    """config.json text: one sensor per line, readable in ``mpremote fs cat``."""
    head = {k: v for k, v in cfg.items() if k != "sensors"}
    lines = ["{"]
    for k, v in head.items():
        lines.append(f"  {json.dumps(k)}: {json.dumps(v)},")
    lines.append('  "sensors": [')
    lines.append(",\n".join("    " + json.dumps(s) for s in cfg["sensors"]))
    lines += ["  ]", "}"]
    return "\n".join(lines) + "\n"


_FW_CONFIG = None


def validate_config(cfg: dict) -> dict:
    """Run the firmware's own ``config.validate`` (firmware/config.py) under CPython; ValueError if refused."""
    global _FW_CONFIG
    if _FW_CONFIG is None:
        fw = firmware_dir()
        deps = ("compat", "mlx90393")  # what config.py imports, in dependency order
        saved = {n: sys.modules.get(n) for n in deps}
        try:
            for n in deps:
                spec = importlib.util.spec_from_file_location(n, fw / f"{n}.py")
                m = importlib.util.module_from_spec(spec)
                sys.modules[n] = m  # config.py does `from mlx90393 import ...`
                spec.loader.exec_module(m)
            spec = importlib.util.spec_from_file_location("_magloc_fw_config", fw / "config.py")
            mod = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(mod)
        finally:
            for n, m in saved.items():
                if m is None:
                    sys.modules.pop(n, None)
                else:
                    sys.modules[n] = m
        _FW_CONFIG = mod
    return _FW_CONFIG.validate(json.loads(json.dumps(cfg)))


# ---------------------------------------------------------------------------------------------
# the serial side


def _require_port(port: str) -> None:
    if port.startswith("/") and not os.path.exists(port):
        raise DeviceError(
            f"no such serial port {port!r} (is the board plugged in? `magloc vboard` prints a virtual one)"
        )


def _open(port: str, timeout: float = 0.05):
    from magloc.live.serialport import open_port

    _require_port(port)
    return open_port(port, timeout)


def _token(n: int, cmd: int) -> int:
    """A token whose command frame holds no 0x03 (Ctrl-C may be enabled, SPEC §4)."""
    while b"\x03" in P.frame(P.encode_command(cmd, n & 0xFFFF)):
        n += 1
    return n & 0xFFFF


def _read_until(ser, endings, timeout: float) -> bytes:
    buf = bytearray()
    deadline = time.monotonic() + timeout
    longest = max(len(e) for e in endings)
    while time.monotonic() < deadline:
        chunk = ser.read(max(1, ser.in_waiting))
        if chunk:
            buf += chunk
            tail = bytes(buf[-(len(chunk) + longest) :])
            if any(e in tail for e in endings):
                break
    return bytes(buf)


@dataclass
class BoardInfo:
    """What the raw REPL told about a board."""

    mpy: int
    platform: str
    machine: str

    @property
    def mpy_version(self) -> tuple[int, int]:
        return self.mpy & 0xFF, (self.mpy >> 8) & 3

    @property
    def arch(self) -> int:
        return self.mpy >> 10


_ARCH = {
    0: "none",
    1: "x86",
    2: "x64",
    3: "armv6",
    4: "armv6m",
    5: "armv7m",
    6: "armv7em",
    7: "armv7emsp",
    8: "armv7emdp",
    9: "xtensa",
    10: "xtensawin",
    11: "rv32imc",
    12: "rv64imc",
}


def take_repl(port: str, timeout: float = 5.0) -> BoardInfo:
    """Stop the firmware and check that a MicroPython raw REPL answers; leave it in the friendly REPL.

    Raises DeviceError: no such port; nothing comes back within ``timeout`` ("does not answer"); bytes
    come back but no raw REPL ("not a MicroPython board").
    """
    _say(f"magloc flash: stopping the firmware on {port} (REPL command, then Ctrl-C)")
    ser = _open(port)
    try:
        ser.write(P.frame(P.encode_command(P.REPL, _token(0x0101, P.REPL))))
        seen = _read_until(ser, [b">>> ", b"\x00\x05\x94"], min(timeout, 1.0))  # ACK or a prompt
        seen += ser.read(ser.in_waiting)
        got = seen
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            ser.write(b"\r\x03\x03")  # interrupt whatever runs (a real board in REPL, or in its start-up window)
            time.sleep(0.05)
            ser.write(b"\r\x01")  # raw REPL
            out = _read_until(ser, [_RAW_BANNER + b">"], min(1.0, max(0.05, deadline - time.monotonic())))
            got += out
            if (_RAW_BANNER + b">") in out:
                break
        else:
            if not got:
                raise DeviceError(
                    f"the board on {port} does not answer: no byte within {timeout} s after the REPL "
                    "command and Ctrl-C (is a MicroPython board there? is another program holding the port?)"
                )
            from magloc.wire.framing import FrameDecoder

            if FrameDecoder().feed(got):
                raise DeviceError(
                    f"the magloc firmware on {port} keeps streaming and did not give the REPL back within "
                    f"{timeout} s (an old firmware?): reset the board and flash within 1 s, or hold the "
                    "escape pin (GP15) to GND at reset (firmware/README.md, 'Getting back to the REPL')"
                )
            raise DeviceError(
                f"{port} is not a MicroPython board: no raw REPL prompt within {timeout} s "
                f"(it sent {len(got)} bytes, e.g. {got[-60:]!r})"
            )
        code = (
            b"import sys\nprint('MAGLOC', sys.implementation._mpy, sys.platform, repr(sys.implementation._machine))\n"
        )
        ser.write(code + b"\x04")
        out = _read_until(ser, [b"\x04>"], timeout)
        ser.write(b"\x02")  # back to the friendly REPL
        time.sleep(0.05)
        m = re.search(rb"MAGLOC (\d+) (\S+) (.*?)\r?\n", out)
        if not m:
            raise DeviceError(f"{port}: the raw REPL did not run the probe within {timeout} s (answer {out[-120:]!r})")
        return BoardInfo(int(m.group(1)), m.group(2).decode(), m.group(3).decode(errors="replace").strip("'\""))
    finally:
        ser.close()


def mpy_cross_version(mpy_cross: str) -> tuple[int, int]:
    """The .mpy version (major, sub) that ``mpy-cross --version`` says it emits."""
    r = subprocess.run([mpy_cross, "--version"], capture_output=True, text=True, timeout=30)
    m = re.search(r"mpy v(\d+)\.(\d+)", r.stdout + r.stderr)
    if not m:
        raise DeviceError(
            f"cannot read the .mpy version from `{mpy_cross} --version`: {(r.stdout + r.stderr).strip()!r}"
        )
    return int(m.group(1)), int(m.group(2))


def check_mpy(info: BoardInfo, cross: tuple[int, int], port: str) -> None:
    """Bytecode .mpy files load when the major version matches (the sub-version and arch matter only
    for native code, which magloc does not emit)."""
    bv, bs = info.mpy_version
    if bv != cross[0]:
        raise DeviceError(
            f"mpy version mismatch: the board on {port} loads .mpy v{bv}.{bs} (sys.implementation._mpy = {info.mpy}, "
            f"arch {_ARCH.get(info.arch, info.arch)}), but mpy-cross emits v{cross[0]}.{cross[1]}; install the "
            "mpy-cross matching the board's MicroPython (pip install 'mpy-cross==<board version>') or flash "
            "without --mpy"
        )


_RESET = "try:\n import machine\n machine.reset()\nexcept (ImportError, AttributeError):\n import sys\n sys.exit()\n"


def mpremote_copy(port: str, files: list[Path], remove: list[str], timeout: float) -> None:
    """One chained mpremote command: remove ``remove``, copy ``files`` to the root, reset."""
    rm = f"import os\nfor n in {remove!r}:\n try:\n  os.remove(n)\n except OSError:\n  pass\n"
    cmd = [
        sys.executable,
        "-m",
        "mpremote",
        "connect",
        port,
        "resume",
        "exec",
        rm,
        *[a for f in files for a in ("+", "fs", "cp", str(f), ":" + f.name)],
        "+",
        "exec",
        "--no-follow",
        _RESET,
    ]
    _say(
        f"magloc flash: mpremote connect {port} resume: remove stale {', '.join(remove) or '-'}; "
        f"fs cp {' '.join(f.name for f in files)}; reset"
    )
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise DeviceError(f"mpremote did not finish copying to {port} within {timeout:.0f} s") from None
    if r.returncode:
        tail = (r.stderr or r.stdout).strip().splitlines()[-3:]
        raise DeviceError(f"mpremote failed on {port} (exit {r.returncode}): {' | '.join(tail)}")


def wait_hello(port: str, timeout: float = 10.0) -> dict:
    """Reopen the port (retrying while it re-enumerates), send INFO, return the first HELLO info.

    Raises DeviceError on a timeout (with what came instead: text such as a traceback, or a
    CONFIG_REJECTED event) and ProtocolError for a protocol major version this host does not know.
    """
    import serial

    from magloc.live.serialport import open_port
    from magloc.wire.framing import FrameDecoder

    deadline = time.monotonic() + timeout
    ser = None
    last_err = None
    while ser is None:
        try:
            ser = open_port(port) if os.path.exists(port) or not port.startswith("/") else None
        except (serial.SerialException, OSError) as exc:
            last_err = exc
        if ser is None:
            if time.monotonic() > deadline:
                raise DeviceError(
                    f"{port} did not come back within {timeout} s after the reset ({last_err or 'no such port'})"
                )
            time.sleep(0.1)
    dec = FrameDecoder()
    text = bytearray()
    events = []
    token = 0x0200
    next_info = 0.0
    try:
        while time.monotonic() < deadline:
            if time.monotonic() >= next_info:
                token = _token(token + 1, P.INFO)
                try:
                    ser.write(P.frame(P.encode_command(P.INFO, token)))
                except (serial.SerialException, OSError):
                    pass
                next_info = time.monotonic() + 1.0
            try:
                data = ser.read(max(1, ser.in_waiting))
            except (serial.SerialException, OSError) as exc:  # re-enumerating: reopen
                ser.close()
                time.sleep(0.2)
                try:
                    ser = open_port(port)
                except (serial.SerialException, OSError):
                    last_err = exc
                continue
            if not data:
                continue
            if len(text) < 4096:
                text += bytes(b for b in data if 32 <= b < 127 or b in (10, 13))
            for f in dec.feed(data):
                if f[1] == P.HELLO:
                    return f[2]
                if f[1] == P.EVENT:
                    events.append((f[2], f[3], f[4]))
            if dec.rejections.get("version") and dec.version_problem():
                raise ProtocolError(f"{port}: {dec.version_problem()}")
    finally:
        ser.close()
    ev = [e for e in events if e[0] == P.EV_CONFIG_REJECTED]
    if ev:
        raise DeviceError(f"the firmware on {port} rejected config.json: {ev[-1][2]}")
    s = text.decode(errors="replace")
    if "Traceback" in s:
        tb = s[s.rindex("Traceback") :].strip().splitlines()
        raise DeviceError(f"the board on {port} sent no HELLO within {timeout} s; it printed: {' | '.join(tb[-3:])}")
    what = (
        "no bytes at all" if not text and not events else (f"{len(events)} EVENTs" if events else f"text {s[-80:]!r}")
    )
    raise DeviceError(
        f"{port} is not running magloc firmware: no HELLO within {timeout} s after the reset and INFO ({what})"
    )


def hello_differences(hello: dict, cfg: dict) -> list[str]:
    """Where a HELLO differs from a config (sensor map in scan order, mlx settings, filter, period)."""
    diffs = []
    want = [[s["id"], s["mux"], s["channel"], s["address"]] for s in cfg["sensors"]]
    got = [list(s) for s in hello.get("sensors", [])]
    if got != want:
        if len(got) != len(want):
            diffs.append(f"{len(got)} sensors on the board, {len(want)} in the layout")
        gi, wi = {s[0]: s for s in got}, {s[0]: s for s in want}
        if set(gi) - set(wi):
            diffs.append(f"board ids not in the layout: {sorted(set(gi) - set(wi))}")
        if set(wi) - set(gi):
            diffs.append(f"layout ids missing on the board: {sorted(set(wi) - set(gi))}")
        fmt = lambda s: f"mux 0x{s[1]:02x} ch {s[2]} addr 0x{s[3]:02x}"  # noqa: E731
        wired = [
            f"id {i}: board {fmt(gi[i])}, layout {fmt(wi[i])}" for i in sorted(set(gi) & set(wi)) if gi[i] != wi[i]
        ]
        diffs += wired[:5] + ([f"... {len(wired) - 5} more wiring differences"] if len(wired) > 5 else [])
        if not diffs:
            diffs.append(f"scan order differs: board {[s[0] for s in got]}, layout {[s[0] for s in want]}")
    full = validate_config(cfg)
    mlx = hello.get("mlx", {})
    for k, v in full["mlx"].items():
        if k in mlx and mlx[k] != v:
            diffs.append(f"mlx {k}: board {mlx[k]!r}, layout {v!r}")
    for k in ("filter", "period_us"):
        if hello.get(k) != full[k]:
            diffs.append(f"{k}: board {hello.get(k)!r}, layout {full[k]!r}")
    return diffs


@dataclass
class FlashResult:
    port: str
    files: list[str]
    config: dict
    hello: dict
    board: BoardInfo | None = None
    seconds: float = 0.0
    extra: dict = field(default_factory=dict)


def flash(
    port: str, layout, *, mpy: bool = False, timeout: float = 10.0, copy_timeout: float = 120.0, fw: Path | None = None
) -> FlashResult:
    """Flash the firmware and the layout's config.json to the board on ``port``; check its HELLO."""
    t0 = time.monotonic()
    lay = resolve_layout(layout)
    cfg = firmware_config(lay)
    files = firmware_files(fw)
    _require_port(port)
    info = take_repl(port, timeout)
    _say(
        f"magloc flash: MicroPython on {info.platform} ({info.machine}), "
        f".mpy v{info.mpy_version[0]}.{info.mpy_version[1]}"
    )
    with tempfile.TemporaryDirectory(prefix="magloc-flash-") as tmp:
        tmpd = Path(tmp)
        if mpy:
            cross = find_tool("mpy-cross")
            if cross is None:
                raise DeviceError("--mpy needs mpy-cross (pip install mpy-cross matching the board's MicroPython)")
            check_mpy(info, mpy_cross_version(cross), port)
            arch = _ARCH.get(info.arch, "none")
            files = compile_mpy(files, tmpd, cross, None if arch == "none" else arch)
        (tmpd / "config.json").write_text(config_json(cfg))
        send = files + [tmpd / "config.json"]
        remove = []
        for f in files:
            if f.name in ENTRY:
                continue
            remove.append(f.stem + (".py" if f.suffix == ".mpy" else ".mpy"))
        mpremote_copy(port, send, remove, copy_timeout)
    _say(f"magloc flash: copied {len(send)} files; reset; waiting for HELLO")
    hello = wait_hello(port, timeout)
    diffs = hello_differences(hello, cfg)
    if diffs:
        raise ProtocolError(
            f"the HELLO of the board on {port} does not match the layout {lay.source or ''}: " + "; ".join(diffs)
        )
    return FlashResult(port, [f.name for f in send], cfg, hello, info, time.monotonic() - t0)


def check_board(port: str, layout, timeout: float = 10.0) -> dict:
    """Ask a running board for its HELLO (INFO) and compare it with a layout; ProtocolError on a mismatch."""
    cfg = firmware_config(resolve_layout(layout))
    _require_port(port)
    hello = wait_hello(port, timeout)
    diffs = hello_differences(hello, cfg)
    if diffs:
        raise ProtocolError(f"the HELLO of the board on {port} does not match the layout: " + "; ".join(diffs))
    return hello
