"""Wire-protocol constants and canonical encoders (host side).

Everything here must match protocol/SPEC.md; section numbers are given beside each block. The
firmware has its own copy of the constants in firmware/wire.py (checked against this module by
tests/wire/test_protocol_constants.py).
"""

from __future__ import annotations

import struct
import zlib

import msgpack
from cobs import cobs

# §3, §5: protocol version.
PROTO_MAJOR = 1
PROTO_MINOR = 2

# §2.1: size limits.
MAX_BODY = 4096
MAX_ENCODED = 4117

# §3: frame types.
HELLO = 0x01
DATA = 0x02
EVENT = 0x03
ACK = 0x04
START = 0x10
STOP = 0x11
INFO = 0x12
SET = 0x13
REPL = 0x14

DEVICE_TYPES = {HELLO: "HELLO", DATA: "DATA", EVENT: "EVENT", ACK: "ACK"}
COMMAND_TYPES = {START: "START", STOP: "STOP", INFO: "INFO", SET: "SET", REPL: "REPL"}
TYPE_NAMES = {**DEVICE_TYPES, **COMMAND_TYPES}

# §3.2.1: per-sensor status bits.
ST_MISSING = 0x01
ST_STALE = 0x02
ST_SATURATED = 0x04
ST_CHIP_ERROR = 0x08
ST_RESET = 0x10
ST_FILLING = 0x20
ST_UNUSABLE = ST_MISSING | ST_STALE | ST_SATURATED | ST_CHIP_ERROR
STATUS_NAMES = {
    ST_MISSING: "missing",
    ST_STALE: "stale",
    ST_SATURATED: "saturated",
    ST_CHIP_ERROR: "chip_error",
    ST_RESET: "reset",
    ST_FILLING: "filling",
}

# §3.3: event codes.
EV_SENSOR_LOST = 1
EV_SENSOR_RECOVERED = 2
EV_CONFIG_REJECTED = 3
EV_WATCHDOG_RESET = 4
EV_BAD_COMMAND = 5
EV_SET_REJECTED = 6
EV_BOOT = 7
EV_MUX_ERROR = 8
EV_CHIP = 9  # 1.2
EV_SCAN = 10  # 1.2
EVENT_NAMES = {
    EV_SENSOR_LOST: "SENSOR_LOST",
    EV_SENSOR_RECOVERED: "SENSOR_RECOVERED",
    EV_CONFIG_REJECTED: "CONFIG_REJECTED",
    EV_WATCHDOG_RESET: "WATCHDOG_RESET",
    EV_BAD_COMMAND: "BAD_COMMAND",
    EV_SET_REJECTED: "SET_REJECTED",
    EV_BOOT: "BOOT",
    EV_MUX_ERROR: "MUX_ERROR",
    EV_CHIP: "CHIP",
    EV_SCAN: "SCAN",
}


def event_text(code: int, arg: int, text: str) -> str:
    """One line for a board EVENT (SPEC §3.3): its name, its argument (a sensor id for most) and text."""
    return f"board event {EVENT_NAMES.get(code, code)} ({arg}): {text}"


# §3.1: the HELLO keys, in canonical order: those of 1.0 (required), then those minor versions added.
HELLO_KEYS = (
    "proto",
    "fw",
    "board",
    "sensors",
    "mlx",
    "lsb_ut",
    "filter",
    "period_us",
    "tconv_us",
    "ticks_bits",
)
HELLO_KEYS_ADDED = ("tconv_meas_us", "tconv_wait_us", "found")  # 1.1, then 1.2
MLX_KEYS = ("gain_sel", "res", "osr", "dig_filt", "hallconf", "osr2", "burst")

# §6: sequence arithmetic.
SEQ_MOD = 1 << 32
SEQ_HALF = 1 << 31
RESTART_WINDOW = 256

_CRC = struct.Struct("<I")


def frame(body: bytes) -> bytes:
    """Wrap one body for the wire: ``0x00 COBS(body ‖ CRC32_LE(body)) 0x00`` (SPEC §2.1)."""
    if not 1 <= len(body) <= MAX_BODY:
        msg = f"Input body must be 1..{MAX_BODY} bytes; instead received {len(body)} bytes."
        raise ValueError(msg)
    return b"\x00" + cobs.encode(body + _CRC.pack(zlib.crc32(body))) + b"\x00"


def _packb(obj) -> bytes:
    return msgpack.packb(obj, use_bin_type=True, use_single_float=True)


def encode_hello(info: dict) -> bytes:
    """Canonical HELLO body (SPEC §3.1). ``info`` holds every key of HELLO_KEYS."""
    missing = [k for k in HELLO_KEYS if k not in info]
    if missing:
        raise ValueError(f"Input info lacks HELLO keys {missing}.")
    mlx = info["mlx"]
    ordered = {k: info[k] for k in HELLO_KEYS + HELLO_KEYS_ADDED if k in info}
    ordered["mlx"] = {k: mlx[k] for k in MLX_KEYS}
    ordered["lsb_ut"] = [float(v) for v in info["lsb_ut"]]
    return _packb([PROTO_MAJOR, HELLO, ordered])


def encode_data(seq: int, t_us: int, dur_us: int, drops: int, status: bytes, raw: bytes) -> bytes:
    """Canonical DATA body (SPEC §3.2): fixed-width u32 fields, bin 8/16 payloads."""
    n = len(status)
    if len(raw) != 6 * n:
        raise ValueError(f"Input raw must be 6*N = {6 * n} bytes; instead received {len(raw)}.")
    out = bytearray(b"\x98\x01\x02")
    for v in (seq, t_us, dur_us, drops):
        out += b"\xce" + struct.pack(">I", v & 0xFFFFFFFF)
    out += b"\xc4" + bytes([n]) + status
    if 6 * n <= 255:
        out += b"\xc4" + bytes([6 * n])
    else:
        out += b"\xc5" + struct.pack(">H", 6 * n)
    out += raw
    return bytes(out)


def encode_event(code: int, arg: int, text: str) -> bytes:
    """Canonical EVENT body (SPEC §3.3)."""
    return _packb([PROTO_MAJOR, EVENT, int(code), int(arg), str(text)[:64]])


def encode_ack(cmd_type: int, token: int) -> bytes:
    """Canonical ACK body (SPEC §3.4)."""
    return _packb([PROTO_MAJOR, ACK, int(cmd_type), int(token)])


def encode_command(cmd_type: int, token: int, changes: dict | None = None) -> bytes:
    """Body of a host→device command (SPEC §4). ``changes`` only for SET."""
    if cmd_type not in COMMAND_TYPES:
        raise ValueError(f"Input cmd_type must be one of {sorted(COMMAND_TYPES)}; instead received {cmd_type!r}.")
    body = [PROTO_MAJOR, cmd_type, int(token) & 0xFFFF]
    if cmd_type == SET:
        body.append(dict(changes or {}))
    return _packb(body)
