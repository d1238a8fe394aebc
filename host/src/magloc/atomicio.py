"""Output files that never destroy what was there: atomic whole files, refusing streams, whole rows.

Three kinds of output, one rule each:

- *Whole files* (poses from ``solve`` and ``replay``, layout, background and calibration TOML):
  :func:`atomic_output` writes a temporary file next to the target, fsyncs it and renames it over
  the target only when everything was written. A failure (bad input found late, disk full,
  Ctrl-C) leaves the old file untouched and no temporary behind.
- *Streams* (``run --out``, ``--record``, ``record --out``): :func:`check_new` refuses an existing
  file before anything else happens unless ``force``; :func:`open_stream` opens it only once the
  command knows it will write (the port opened and the board's HELLO passed its checks).
- *Records* within a stream: :class:`WholeRecords` writes each record with one ``os.write``
  and, if the disk fills, cuts the file back to the end of the last whole record, so a reader
  never sees half a CSV row or half a recording record.
"""

from __future__ import annotations

import contextlib
import errno
import os
import tempfile
from pathlib import Path

from magloc.errors import InputError, OutputError

__all__ = ["AtomicFile", "WholeRecords", "atomic_output", "check_new", "open_stream", "os_problem", "write_text_atomic"]


def os_problem(path, exc: OSError, what: str = "cannot write") -> OutputError:
    """An :class:`OutputError` naming the file and the reason; disk full gets its own words."""
    if exc.errno in (errno.ENOSPC, errno.EDQUOT):
        return OutputError(f"{path}: disk full ({exc.strerror}); stopped writing")
    return OutputError(f"{path}: {what} ({exc.strerror or exc})")


def check_new(path, force: bool, what: str = "file") -> None:
    """Refuse an existing ``path`` unless ``force`` (call before opening ports or reading inputs)."""
    if path is None or str(path) == "-":
        return
    p = Path(path)
    if p.is_dir():
        raise InputError(f"{p}: is a directory; give a file name for the {what}")
    if p.exists() and not force:
        raise InputError(f"{p}: already exists; give another name, or --force to overwrite the {what}")
    if not p.parent.is_dir():
        raise InputError(f"{p}: folder {p.parent} does not exist")


def open_stream(path, force: bool, binary: bool = False):
    """Open a streaming output: ``x`` mode (an existing file is refused) unless ``force``."""
    mode = ("w" if force else "x") + ("b" if binary else "")
    try:
        if binary:
            return open(path, mode)
        return open(path, mode, encoding="utf-8", newline="")
    except FileExistsError:
        raise InputError(f"{path}: already exists; give another name, or --force to overwrite it") from None
    except OSError as exc:
        raise os_problem(path, exc, "cannot create") from exc


class AtomicFile:
    """A temporary file next to ``path``; :meth:`commit` renames it over ``path``, :meth:`discard`
    removes it. ``fh`` is the open file (text, UTF-8, no newline translation, unless ``binary``)."""

    def __init__(self, path, binary: bool = False):
        self.path = Path(path)
        if self.path.is_dir():
            raise InputError(f"{self.path}: is a directory; give a file name")
        try:
            fd, self._tmp = tempfile.mkstemp(dir=self.path.parent, prefix=f".{self.path.name}.", suffix=".tmp")
        except FileNotFoundError:
            raise InputError(f"{self.path}: folder {self.path.parent} does not exist") from None
        except OSError as exc:
            raise os_problem(self.path, exc, "cannot create") from exc
        self.fh = open(fd, "wb") if binary else open(fd, "w", encoding="utf-8", newline="")
        self.done = False

    def commit(self) -> None:
        if self.done:
            return
        try:
            self.fh.flush()
            os.fsync(self.fh.fileno())
            self.fh.close()
            os.replace(self._tmp, self.path)
        except OSError as exc:
            self.discard()
            raise os_problem(self.path, exc) from exc
        self.done = True
        _fsync_dir(self.path.parent)

    def discard(self) -> None:
        if self.done:
            return
        self.done = True
        with contextlib.suppress(OSError):
            self.fh.close()
        with contextlib.suppress(OSError):
            os.unlink(self._tmp)


@contextlib.contextmanager
def atomic_output(path, binary: bool = False):
    """``with atomic_output(path) as fh:`` write the whole file; it replaces ``path`` only on success."""
    f = AtomicFile(path, binary)
    try:
        yield f.fh
    except BaseException:
        f.discard()
        raise
    f.commit()


def write_text_atomic(path, text: str) -> None:
    """Write a whole text file atomically (see :func:`atomic_output`)."""
    with atomic_output(path) as fh:
        fh.write(text)


def _fsync_dir(d) -> None:
    # The rename is durable only once the directory entry is on disk.
    with contextlib.suppress(OSError):
        fd = os.open(d, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


class WholeRecords:
    """Append records to an open binary file, each all or nothing.

    ``write(b)`` raises :class:`OutputError` if the record could not be written whole; the file is
    then cut back to the end of the previous record (``good`` bytes) and refuses further writes.
    """

    def __init__(self, fh, name):
        self._fh = fh
        self._fd = fh.fileno()
        self.name = str(name)
        try:
            self.good = os.lseek(self._fd, 0, os.SEEK_CUR)
        except OSError:  # a pipe or a terminal: nothing to cut back
            self.good = 0
        self.error: OutputError | None = None

    def write(self, data: bytes) -> None:
        if self.error is not None:
            raise self.error
        mv = memoryview(data)
        try:
            while mv:
                n = os.write(self._fd, mv)
                mv = mv[n:]
        except OSError as exc:
            # A short write followed by ENOSPC leaves part of the record: cut it off.
            with contextlib.suppress(OSError):
                os.ftruncate(self._fd, self.good)
                os.lseek(self._fd, self.good, os.SEEK_SET)
            self.error = os_problem(self.name, exc)
            raise self.error from exc
        self.good += len(data)

    def close(self) -> None:
        if self._fh.closed:
            return
        with contextlib.suppress(OSError):
            os.fsync(self._fd)
        self._fh.close()

    def fileno(self) -> int:
        return self._fd
