"""Recording files (``*.mlrec``): the raw serial bytes with host receive timestamps.

The format is protocol/SPEC.md §8. A recording keeps every byte the port gave, so a replay feeds
the decoder exactly what a live run saw. Files that do not start with the magic are raw captures.
"""

from __future__ import annotations

import json
import socket
import struct
import time
from datetime import UTC, datetime
from pathlib import Path

from magloc.atomicio import WholeRecords, open_stream
from magloc.errors import InputError

__all__ = ["MAGIC", "RecordingWriter", "is_recording", "iter_chunks", "read_header"]

MAGIC = b"MAGLOCREC\x00"  # must match protocol/SPEC.md §8
VERSION = 1
_HEAD = struct.Struct("<10sBBH")  # magic (incl. 0x00), version, flags, reserved: 14 bytes
_REC = struct.Struct("<QI")  # t_ns, n
MAX_CHUNK = 1 << 20


def _check_magic(head: bytes, path) -> bool:
    """True for the magic; InputError for a damaged one (a few bits off); False for a raw capture."""
    if head == MAGIC:
        return True
    if len(head) == len(MAGIC):
        flipped = sum(bin(a ^ b).count("1") for a, b in zip(head, MAGIC))
        if flipped <= 8:  # random bytes differ in ~40 of the 80 bits: this was a recording
            raise InputError(
                f"{path}: damaged recording header ({flipped} bit(s) of the magic differ); not decoded as a raw capture"
            )
    return False


def is_recording(path) -> bool:
    """True if ``path`` starts with the recording magic (else it is a raw byte capture); an
    InputError if the magic is damaged (a flipped bit must not turn a recording into "raw")."""
    with open(path, "rb") as f:
        return _check_magic(f.read(len(MAGIC)), path)


class RecordingWriter:
    """Append chunks to a new recording file, each record whole (a crash or a full disk loses none
    of the records before it; see :class:`magloc.atomicio.WholeRecords`).

    An existing file is refused unless ``force``. Use as a context manager, or call ``close()``.
    Raises :class:`magloc.errors.OutputError` when a record cannot be written (disk full).
    """

    def __init__(self, path, port: str = "", layout: str | None = None, force: bool = False):
        self.path = Path(path)
        meta = {
            "created": datetime.now(UTC).isoformat(timespec="seconds"),
            "port": str(port),
            "layout": layout,
            "host": socket.gethostname(),
        }
        blob = json.dumps(meta).encode()
        self._out = WholeRecords(open_stream(self.path, force, binary=True), self.path)
        self.bytes = 0
        self.chunks = 0
        self._out.write(_HEAD.pack(MAGIC, VERSION, 0, 0) + struct.pack("<I", len(blob)) + blob)

    @property
    def error(self):
        """The :class:`OutputError` that stopped the recording, or None."""
        return self._out.error

    def write(self, data: bytes, t_ns: int | None = None) -> None:
        """Store one chunk as read from the port, stamped with ``t_ns`` (default: now)."""
        if not data:
            return
        if t_ns is None:
            t_ns = time.time_ns()
        mv = memoryview(data)
        for i in range(0, len(mv), MAX_CHUNK):
            part = mv[i : i + MAX_CHUNK]
            self._out.write(_REC.pack(t_ns, len(part)) + part)
        self.bytes += len(data)
        self.chunks += 1

    def close(self) -> None:
        self._out.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def read_header(f) -> dict:
    """Read and check the header of an open recording; return its metadata dict."""
    head = f.read(_HEAD.size)
    if len(head) < _HEAD.size or head[: len(MAGIC)] != MAGIC:
        raise InputError(f"{getattr(f, 'name', 'recording')}: not a magloc recording (bad magic)")
    _, version, _flags, _ = _HEAD.unpack(head)
    if version != VERSION:
        raise InputError(
            f"{getattr(f, 'name', 'recording')}: recording format version {version}; this host reads {VERSION}"
        )
    (n,) = struct.unpack("<I", f.read(4) or b"\0\0\0\0")
    blob = f.read(n)
    try:
        meta = json.loads(blob)
    except ValueError as exc:
        raise InputError(f"{getattr(f, 'name', 'recording')}: corrupt header metadata ({exc})") from exc
    return meta if isinstance(meta, dict) else {}


def iter_chunks(path, report=None):
    """Yield ``(t_ns, bytes)`` chunks of a recording, or of a raw capture (t_ns = None).

    A truncated last record is reported through ``report(message)`` (if given) and ignored.
    """
    path = Path(path)
    try:
        f = open(path, "rb")  # noqa: SIM115 (entered below: open errors get their own message)
    except OSError as exc:
        raise InputError(f"cannot open {path}: {exc.strerror}") from exc
    with f:
        if not _check_magic(f.read(len(MAGIC)), path):
            f.seek(0)
            while chunk := f.read(65536):
                yield None, chunk
            return
        f.seek(0)
        read_header(f)
        while True:
            head = f.read(_REC.size)
            if not head:
                return
            if len(head) < _REC.size:
                if report:
                    report(f"{path}: truncated record header at the end ({len(head)} bytes), ignored")
                return
            t_ns, n = _REC.unpack(head)
            if not 1 <= n <= MAX_CHUNK:
                if report:
                    report(f"{path}: corrupt record length {n} at offset {f.tell() - _REC.size}; stopping there")
                return
            data = f.read(n)
            if len(data) < n:
                if report:
                    report(f"{path}: truncated last record ({len(data)} of {n} bytes), ignored")
                return
            yield t_ns, data
