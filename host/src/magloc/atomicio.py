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

What the target is decides how it is written (:func:`target_kind`): only a regular file (or a new
one) is written atomically; a symlink is followed to its target (the link stays a link); a device,
a FIFO, a socket or ``/dev/fd/N`` (``--out >(wc -l)``) is written through, as a shell's ``>`` would
(renaming over /dev/null would replace the system's /dev/null), and so is ``-``, standard output.
Files are created with the user's umask (0644 under umask 022); a replaced file keeps its mode.
"""

from __future__ import annotations

import contextlib
import errno
import os
import secrets
import stat
import sys
from pathlib import Path

from magloc.errors import InputError, OutputError

__all__ = [
    "AtomicFile",
    "WholeRecords",
    "atomic_output",
    "check_new",
    "open_stream",
    "os_problem",
    "target_kind",
    "write_text_atomic",
]

STDOUT, SPECIAL, REGULAR = "stdout", "special", "regular"


def target_kind(path) -> str:
    """How an output path is written: ``"stdout"`` for ``-``; ``"special"`` for an existing device,
    FIFO or socket (symlinks followed: ``/dev/fd/N`` is one), written through; ``"regular"`` for a
    regular file or a path that does not exist yet, written atomically."""
    if str(path) == "-":
        return STDOUT
    try:
        mode = os.stat(path).st_mode  # follows symlinks
    except OSError:
        return REGULAR
    if stat.S_ISREG(mode) or stat.S_ISDIR(mode):
        return REGULAR
    return SPECIAL


def os_problem(path, exc: OSError, what: str = "cannot write") -> OutputError:
    """An :class:`OutputError` naming the file and the reason; disk full gets its own words."""
    if exc.errno in (errno.ENOSPC, errno.EDQUOT):
        return OutputError(f"{path}: disk full ({exc.strerror}); stopped writing")
    return OutputError(f"{path}: {what} ({exc.strerror or exc})")


def check_new(path, force: bool, what: str = "file") -> None:
    """Refuse an existing ``path`` unless ``force`` (call before opening ports or reading inputs)."""
    if path is None or target_kind(path) != REGULAR:
        return  # stdout, a device or a FIFO: written through, nothing there to destroy
    p = Path(path)
    if p.is_dir():
        raise InputError(f"{p}: is a directory; give a file name for the {what}")
    if p.exists() and not force:
        raise InputError(f"{p}: already exists; give another name, or --force to overwrite the {what}")
    if not Path(os.path.realpath(p)).parent.is_dir():
        raise InputError(f"{p}: folder {Path(os.path.realpath(p)).parent} does not exist")


def open_stream(path, force: bool, binary: bool = False):
    """Open a streaming output: ``x`` mode (an existing file is refused) unless ``force``; a device or
    a FIFO is opened for writing as it is (nothing there to refuse or replace)."""
    if target_kind(path) == SPECIAL:
        force = True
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
    removes it. ``fh`` is the open file (text, UTF-8, no newline translation, unless ``binary``).

    A symlink is followed (the temporary file sits beside its target, and the link stays); ``-``,
    a device or a FIFO is written through (:func:`target_kind`): ``commit`` then only flushes, and
    ``discard`` cannot take back what was written.
    """

    def __init__(self, path, binary: bool = False):
        self.path = Path(path)
        self.kind = target_kind(path)
        self.done = False
        self._tmp = None
        if self.kind == STDOUT:
            self.fh = _Unclosed(sys.stdout.buffer if binary else sys.stdout)
            return
        if self.kind == SPECIAL:
            try:
                # Kept open by this object until commit() or abort(), as the temporary file below.
                self.fh = open(self.path, "wb" if binary else "w", **({} if binary else _TEXT))  # noqa: SIM115
            except OSError as exc:
                raise os_problem(self.path, exc, "cannot open") from exc
            return
        if self.path.is_dir():
            raise InputError(f"{self.path}: is a directory; give a file name")
        self._target = Path(os.path.realpath(self.path))  # through symlinks: the link itself stays
        fd, self._tmp = _create_beside(self._target, self.path)
        self.fh = open(fd, "wb") if binary else open(fd, "w", **_TEXT)  # noqa: SIM115 (closed by commit/abort)

    def commit(self) -> None:
        if self.done:
            return
        if self._tmp is None:  # written through
            self.done = True
            try:
                self.fh.flush()
                self.fh.close()
            except OSError as exc:
                raise os_problem(self.path, exc) from exc
            return
        try:
            self.fh.flush()
            os.fsync(self.fh.fileno())
            self.fh.close()
            os.replace(self._tmp, self._target)
        except OSError as exc:
            self.discard()
            raise os_problem(self.path, exc) from exc
        self.done = True
        _fsync_dir(self._target.parent)

    def discard(self) -> None:
        if self.done:
            return
        self.done = True
        with contextlib.suppress(OSError):
            self.fh.close()
        if self._tmp is not None:
            with contextlib.suppress(OSError):
                os.unlink(self._tmp)


_TEXT = {"encoding": "utf-8", "newline": ""}


class _Unclosed:
    """Standard output as an AtomicFile's ``fh``: written and flushed, never closed."""

    def __init__(self, fh):
        self._fh = fh

    def write(self, data):
        return self._fh.write(data)

    def flush(self):
        self._fh.flush()

    def close(self):
        self._fh.flush()

    def fileno(self):
        return self._fh.fileno()


def _create_beside(target: Path, shown: Path) -> tuple[int, str]:
    """Create a new temporary file in ``target``'s folder: mode 0666 less the umask (the kernel applies
    it, as for any new file), or the mode of the file it will replace."""
    try:
        mode = stat.S_IMODE(os.stat(target).st_mode)
    except OSError:
        mode = None
    for _ in range(100):
        tmp = str(target.parent / f".{target.name}.{secrets.token_hex(4)}.tmp")
        try:
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0), 0o666)
        except FileExistsError:
            continue
        except FileNotFoundError:
            raise InputError(f"{shown}: folder {target.parent} does not exist") from None
        except OSError as exc:
            raise os_problem(shown, exc, "cannot create") from exc
        if mode is not None:
            with contextlib.suppress(OSError):
                os.fchmod(fd, mode)
        return fd, tmp
    raise OutputError(f"{shown}: cannot create a temporary file beside it in {target.parent}")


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
