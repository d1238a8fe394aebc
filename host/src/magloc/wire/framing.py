"""Streaming frame decoder: bytes in (pieces of any size), validated frame bodies out.

Implements protocol/SPEC.md §2 (framing, rejection causes) and the schema checks of §3. The
decoder never raises on bad input: each rejected frame is counted under its cause in
``FrameDecoder.rejections`` and decoding continues at the next 0x00 delimiter.

A decoded frame is returned as the msgpack array itself (a ``list``), ``[major, type, ...]``, so that
the hot path builds no extra objects; ``frame_to_dict`` turns one into a JSON-friendly dict.
"""

from __future__ import annotations

import struct
import zlib

import msgpack
from cobs import cobs

from magloc.wire import protocol as P

__all__ = ["REJECTION_CAUSES", "FrameDecoder", "check_schema", "frame_to_dict", "temps_c"]

#: Rejection causes in the order SPEC §2.3 checks them.
REJECTION_CAUSES = ("oversize", "cobs", "crc", "msgpack", "schema", "version", "type")

_cobs_decode = cobs.decode
_CobsError = cobs.DecodeError
_crc32 = zlib.crc32
_unpackb = msgpack.unpackb
# CRC-32 of (body ‖ CRC32_LE(body)) for every body: the standard CRC-32 residue.
_CRC_RESIDUE = 0x2144DF1C


def _is_int(v) -> bool:
    # bool is an int subclass in Python but a distinct msgpack type: refuse it where ints are due.
    return type(v) is int


def _check_hello(obj: list) -> bool:
    if len(obj) != 3 or type(obj[2]) is not dict:
        return False
    info = obj[2]
    for key in P.HELLO_KEYS:
        if key not in info:
            return False
    proto = info["proto"]
    if type(proto) is not list or len(proto) != 2 or not all(_is_int(v) for v in proto):
        return False
    if type(info["fw"]) is not str or type(info["board"]) is not str:
        return False
    sensors = info["sensors"]
    if type(sensors) is not list or not 1 <= len(sensors) <= 255:
        return False
    ids = set()
    for s in sensors:
        if type(s) is not list or len(s) != 4 or not all(_is_int(v) for v in s):
            return False
        sid, mux, ch, addr = s
        if not (0 <= sid <= 0xFFFF and (mux == 0 or 0x70 <= mux <= 0x77) and 0 <= ch <= 7 and 0 < addr < 0x80):
            return False
        ids.add(sid)
    if len(ids) != len(sensors):
        return False
    mlx = info["mlx"]
    if type(mlx) is not dict or not all(k in mlx for k in P.MLX_KEYS):
        return False
    lsb = info["lsb_ut"]
    if type(lsb) is not list or len(lsb) != 2 or not all(type(v) in (float, int) and v > 0 for v in lsb):
        return False
    for key in ("filter", "period_us", "tconv_us", "ticks_bits"):
        if not _is_int(info[key]):
            return False
    if "tconv_meas_us" in info and not _is_int(info["tconv_meas_us"]):  # 1.1; absent from 1.0 boards
        return False
    return info["filter"] >= 1 and 1 <= info["ticks_bits"] <= 32


def _check_data(obj: list) -> bool:
    if len(obj) != 8:
        return False
    seq, t_us, dur_us, drops, status, raw = obj[2:]
    if type(status) is not bytes or type(raw) is not bytes:
        return False
    n = len(status)
    if n == 0 or len(raw) != 6 * n:
        return False
    return all(type(v) is int and 0 <= v <= 0xFFFFFFFF for v in (seq, t_us, dur_us, drops))


_DATA_PREFIX = b"\x98\x01\x02\xce"
_U32X4 = struct.Struct(">IxIxIxI")


def _parse_canonical_data(dec: bytes):
    """Parse a DATA body in the canonical fixed layout of SPEC §3.2 without msgpack.

    ``dec`` is the COBS-decoded frame (body + 4 CRC bytes), starting with ``_DATA_PREFIX``. Returns
    the same list msgpack would give, or None when the bytes are not exactly that layout (the
    caller then takes the general msgpack path). The checks make the two paths equivalent: a body
    accepted here is exactly one msgpack array of the DATA schema.
    """
    end = len(dec) - 4
    if end < 29 or dec[8] != 0xCE or dec[13] != 0xCE or dec[18] != 0xCE or dec[23] != 0xC4:
        return None
    n = dec[24]
    p = 25 + n
    n6 = 6 * n
    if n == 0 or p + 2 > end:
        return None
    if n6 <= 255:
        if dec[p] != 0xC4 or dec[p + 1] != n6 or end != p + 2 + n6:
            return None
        raw = dec[p + 2 : end]
    else:
        if dec[p] != 0xC5 or end != p + 3 + n6 or (dec[p + 1] << 8 | dec[p + 2]) != n6:
            return None
        raw = dec[p + 3 : end]
    seq, t_us, dur_us, drops = _U32X4.unpack_from(dec, 4)
    return [1, 2, seq, t_us, dur_us, drops, dec[25:p], raw]


def _check_temp(obj: list) -> bool:
    if len(obj) != 4 or type(obj[2]) is not int or not 0 <= obj[2] <= 0xFFFFFFFF:
        return False
    t = obj[3]
    return type(t) is bytes and len(t) >= 2 and len(t) % 2 == 0


def _check_event(obj: list) -> bool:
    return len(obj) == 5 and _is_int(obj[2]) and _is_int(obj[3]) and type(obj[4]) is str


def _check_ack(obj: list) -> bool:
    return len(obj) == 4 and _is_int(obj[2]) and _is_int(obj[3])


def _check_simple_cmd(obj: list) -> bool:
    return len(obj) == 3 and _is_int(obj[2])


def _check_set(obj: list) -> bool:
    return len(obj) == 4 and _is_int(obj[2]) and type(obj[3]) is dict


_SCHEMA = {
    P.HELLO: _check_hello,
    P.DATA: _check_data,
    P.EVENT: _check_event,
    P.ACK: _check_ack,
    P.TEMP: _check_temp,
    P.START: _check_simple_cmd,
    P.STOP: _check_simple_cmd,
    P.INFO: _check_simple_cmd,
    P.SET: _check_set,
    P.REPL: _check_simple_cmd,
}


def check_schema(obj) -> str | None:
    """Return the SPEC §2.3 cause ('schema', 'version', 'type') that rejects ``obj``, or None."""
    if type(obj) is not list or len(obj) < 2 or not _is_int(obj[0]) or not _is_int(obj[1]):
        return "schema"
    if obj[0] != P.PROTO_MAJOR:
        return "version"
    check = _SCHEMA.get(obj[1])
    if check is None:
        return "type"
    return None if check(obj) else "schema"


class FrameDecoder:
    """Split, COBS-decode, CRC-check, unpack and validate frames from a byte stream.

    Parameters
    ----------
    accept : iterable of int, optional
        Frame type codes to accept (SPEC §3); others are rejected as ``type``. Default: the
        device-to-host types (HELLO, DATA, EVENT, ACK). The firmware side would pass the commands.
    max_encoded : int
        Longest encoded frame buffered (SPEC §2.1); longer input is dropped as ``oversize``.

    Attributes
    ----------
    rejections : dict[str, int]
        Count of rejected frames per cause of ``REJECTION_CAUSES``.
    accepted : dict[int, int]
        Count of accepted frames per type code.
    bytes_in : int
        Total bytes fed.
    last_version : int or None
        The major version of the last frame refused as ``version`` (for a clear error upstream).
    """

    def __init__(self, accept=None, max_encoded: int = P.MAX_ENCODED):
        self._accept = frozenset(P.DEVICE_TYPES if accept is None else accept)
        self._max = int(max_encoded)
        self._buf = b""
        self._skipping = False
        self.rejections = dict.fromkeys(REJECTION_CAUSES, 0)
        self.accepted: dict[int, int] = {}
        self.bytes_in = 0
        self.last_version: int | None = None

    def version_problem(self) -> str | None:
        """Why frames were refused as ``version`` (the one wording for every command), or None."""
        if self.last_version is None:
            return None
        return (
            f"device speaks protocol major version {self.last_version}; this host knows {P.PROTO_MAJOR} "
            "(update magloc or reflash the board)"
        )

    @property
    def buffered(self) -> int:
        """Bytes held while waiting for the next delimiter."""
        return len(self._buf)

    def feed(self, data) -> list[list]:
        """Feed bytes; return the frames completed by them, in order (possibly none)."""
        if not data:
            return []
        data = bytes(data)
        self.bytes_in += len(data)
        if b"\x00" not in data:
            self._extend(data)
            return []
        parts = data.split(b"\x00")
        tail = parts.pop()
        first = parts[0]
        if self._skipping:
            # The oversize frame ends at this delimiter; it was already counted.
            self._skipping = False
            parts[0] = b""
        elif self._buf:
            joined = self._buf + first
            parts[0] = joined if len(joined) <= self._max else None
            if parts[0] is None:
                self.rejections["oversize"] += 1
        self._buf = b""
        out = self._decode_parts(parts)
        self._extend(tail)
        return out

    def _extend(self, data: bytes) -> None:
        if self._skipping or not data:
            return
        if len(self._buf) + len(data) > self._max:
            self.rejections["oversize"] += 1
            self._buf = b""
            self._skipping = True
        else:
            self._buf += data

    def _decode_parts(self, parts) -> list[list]:
        out = []
        rej = self.rejections
        accept = self._accept
        accepted = self.accepted
        maxlen = self._max
        data_ok = P.DATA in accept
        for enc in parts:
            if not enc:
                continue  # empty frame between the two delimiters, or a part already counted
            if len(enc) > maxlen:
                rej["oversize"] += 1
                continue
            try:
                dec = _cobs_decode(enc)
            except _CobsError:
                rej["cobs"] += 1
                continue
            if len(dec) < 5:
                rej["cobs"] += 1
                continue
            # CRC over body and its appended CRC gives the fixed residue iff they agree.
            if _crc32(dec) != _CRC_RESIDUE:
                rej["crc"] += 1
                continue
            # DATA in the canonical layout (what the firmware sends) is parsed without msgpack; any other
            # encoding takes the general path below and the one schema check, _check_data.
            if data_ok and dec[:4] == _DATA_PREFIX:
                obj = _parse_canonical_data(dec)
                if obj is not None:
                    accepted[2] = accepted.get(2, 0) + 1
                    out.append(obj)
                    continue
            try:
                obj = _unpackb(dec[:-4], raw=False, strict_map_key=False)
            except Exception:  # noqa: BLE001 - any unpack failure is the 'msgpack' cause, by spec
                rej["msgpack"] += 1
                continue
            cause = check_schema(obj)
            if cause is None and obj[1] not in accept:
                cause = "type"
            if cause is not None:
                if cause == "version":
                    self.last_version = obj[0]
                rej[cause] += 1
                continue
            accepted[obj[1]] = accepted.get(obj[1], 0) + 1
            out.append(obj)
        return out


def temps_c(temps: bytes) -> list:
    """A TEMP frame's temperatures (SPEC §3.5), scan order: °C, or None for a sensor without a reading."""
    out = []
    for i in range(0, len(temps), 2):
        v = int.from_bytes(temps[i : i + 2], "little", signed=True)
        out.append(None if v == P.NO_TEMP else v / 100)
    return out


def frame_to_dict(obj: list) -> dict:
    """A decoded frame as a JSON-friendly dict (bytes payloads expanded to lists)."""
    kind = obj[1]
    name = P.TYPE_NAMES.get(kind, str(kind))
    if kind == P.HELLO:
        return {"type": name, **obj[2]}
    if kind == P.DATA:
        seq, t_us, dur_us, drops, status, raw = obj[2:]
        counts = [int.from_bytes(raw[i : i + 2], "little", signed=True) for i in range(0, len(raw), 2)]
        return {
            "type": name,
            "seq": seq,
            "t_us": t_us,
            "dur_us": dur_us,
            "drops": drops,
            "status": list(status),
            "raw": [counts[i : i + 3] for i in range(0, len(counts), 3)],
        }
    if kind == P.EVENT:
        return {
            "type": name,
            "code": obj[2],
            "event": P.EVENT_NAMES.get(obj[2], "UNKNOWN"),
            "arg": obj[3],
            "text": obj[4],
        }
    if kind == P.ACK:
        return {"type": name, "cmd": P.TYPE_NAMES.get(obj[2], obj[2]), "token": obj[3]}
    if kind == P.TEMP:
        return {"type": name, "seq": obj[2], "temp_c": temps_c(obj[3])}
    if kind == P.SET:
        return {"type": name, "token": obj[2], "changes": obj[3]}
    return {"type": name, "token": obj[2]}
