"""Where live poses go: CSV or JSON lines (file or stdout) and UDP JSON datagrams.

Units at this edge: mm, unit axis, degrees, µT (stated in the CSV header comment and in every JSON
object's key names).
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import select
import socket
import stat
import sys
import time
from collections import deque

from magloc.atomicio import REGULAR, AtomicFile, WholeRecords, open_stream, os_problem, target_kind
from magloc.errors import InputError, OutputError
from magloc.tables import POSE_COLUMNS, POSE_DECIMALS, POSE_FRAME_DEFAULT, pose_edge

__all__ = ["LIVE_COLUMNS", "LIVE_MULTI_COLUMNS", "PoseSink", "UdpSink", "parse_udp", "pose_dict", "pose_dicts"]

LIVE_COLUMNS = ("seq", *POSE_COLUMNS, "t_us", "n_valid", "latency_ms")
# several magnets: one row per cycle and magnet, the magnet's label after t (long format, see magloc.tables)
LIVE_MULTI_COLUMNS = ("seq", "t", "magnet", *POSE_COLUMNS[1:], "inflation", "t_us", "n_valid", "latency_ms")
_HEADER = (
    "# magloc live poses: seq cycle number; t [s] firmware time, 0 at the first cycle received or at a board "
    "restart (t_us unwrapped); x,y,z [mm]; "
    "mx,my,mz unit axis south->north; sigma_pos [mm], sigma_angle [deg] 1-sigma RMS; residual_rms [uT]; "
    "moment [A m^2]; t_us raw firmware timestamp [us]; latency_ms frame arrival to pose [ms]; "
    "converged=0 rows have nan pose; status -4 no magnet, -5 outside the visible volume, -6 implausible chi2"
)
#: Poses a second shown when stdout is a terminal: more (a board gives ~140) would bury the status line.
TERMINAL_RATE = 10.0


def _f(v, nd):
    return None if v is None or not math.isfinite(v) else round(float(v), nd)


def pose_dicts(rec) -> list[dict]:
    """The record's poses in edge units: one dict (``LIVE_COLUMNS``) for a single-magnet solution, one
    per magnet (``LIVE_MULTI_COLUMNS``, ``magnet`` = its label) for a joint solution."""
    sol = rec.solution
    if not hasattr(sol, "labels"):
        return [pose_dict(rec)]
    out = []
    for k, label in enumerate(sol.labels):
        d = pose_dict(rec, sol.magnet_solution(k))
        d = {"seq": d.pop("seq"), "t": d.pop("t"), "magnet": label, **d}
        d["inflation"] = _f(sol.inflation[0, k], 4)
        out.append({c: d[c] for c in LIVE_MULTI_COLUMNS})
    return out


def pose_dict(rec, solution=None) -> dict:
    """A :class:`magloc.live.pipeline.PoseRecord` (or ``solution`` of it) in edge units, keyed as ``LIVE_COLUMNS``."""
    sol = rec.solution if solution is None else solution
    ok = bool(sol.status[0] > 0)
    cells = pose_edge(sol.position[0], sol.axis[0], sol.sigma_position[0] * 1e3, math.degrees(sol.sigma_angle[0]))
    return {
        "seq": rec.seq,
        "t": round(rec.t, 6),
        **{name: _f(v, nd) if ok else None for (name, nd), v in zip(POSE_DECIMALS, cells, strict=True)},
        "residual_rms": _f(sol.residual_rms[0] * 1e6, 5),
        "iterations": int(sol.iterations[0]),
        "converged": int(ok),
        "moment": _f(sol.moment[0], 9),
        "chi2": _f(sol.chi2[0], 4),
        "status": int(sol.status[0]),
        "t_us": rec.t_us,
        "n_valid": rec.n_valid,
        "latency_ms": _f(rec.latency * 1e3, 3),
    }


class _RowWriter:
    """Write lines to a file descriptor without ever waiting for it, in the caller's thread.

    A line goes out at once, in one ``os.write``, when ``select`` says the descriptor takes data (a
    line is far below PIPE_BUF, so a pipe takes it whole; a regular file always does); otherwise it
    waits in a bounded list for the next :meth:`pump` (the live loop calls it between frames). A line
    that does not fit in that list is dropped and counted (``dropped``): a consumer that reads slowly
    (``magloc run | slow-program``) costs poses, never the tracking or its clock. No thread: a writer
    thread would take the GIL from the loop just when the next frame lands. A file is cut back to its
    last whole line if the disk fills. The first error (disk full, reader gone) is kept in ``error``;
    the lines not written because of it are counted in ``failed``, not ``dropped`` (it was not the reader).
    """

    def __init__(self, fh, name: str, maxsize: int = 512):
        self._fh = fh
        self._fd = fh.fileno()
        self._out = WholeRecords(fh, name)
        self._pending: deque = deque()
        self._maxsize = maxsize
        try:
            self._always_ready = stat.S_ISREG(os.fstat(self._fd).st_mode)
        except OSError:
            self._always_ready = False
        self.dropped = 0
        self.failed = 0
        self.error: Exception | None = None

    def put(self, line: str) -> None:
        if self.error is not None:
            self.failed += 1
            return
        if len(self._pending) >= self._maxsize:
            self.dropped += 1
            return
        self._pending.append(line.encode())
        self.pump()

    def _ready(self, timeout: float) -> bool:
        if self._always_ready:
            return True
        try:
            return bool(select.select([], [self._fd], [], timeout)[1])
        except (OSError, ValueError):
            return True  # the write says what is wrong

    def pump(self, timeout: float = 0.0) -> None:
        """Write the waiting lines the descriptor takes now (or within ``timeout`` s)."""
        deadline = time.monotonic() + timeout
        while self._pending and self.error is None:
            if not self._ready(max(0.0, deadline - time.monotonic())):
                return
            try:
                self._out.write(self._pending.popleft())
            except OutputError as exc:
                self.failed += 1 + len(self._pending)
                self._pending.clear()
                self.error = exc

    def close(self, timeout: float = 0.5) -> None:
        """Write what is waiting for up to ``timeout`` s; what is left then is counted as dropped."""
        deadline = time.monotonic() + timeout
        while self._pending and self.error is None and time.monotonic() < deadline:
            self.pump(min(0.05, max(0.0, deadline - time.monotonic())))
        self.dropped += len(self._pending)
        self._pending.clear()


class PoseSink:
    """Write poses as CSV (``fmt='csv'``) or JSON lines (``fmt='jsonl'``) to a path or ``-`` (stdout).

    ``live=True`` (``run``, ``demo``): through a :class:`_RowWriter`, never blocking the caller (call
    :meth:`pump` between poses: it writes what a slow reader left waiting); a
    file is opened with :func:`magloc.atomicio.open_stream` (an existing one is refused unless
    ``force``), and ``dropped`` counts poses a slow consumer missed. ``live=False`` (``replay``):
    every row is written; a file is written whole through a temporary file and replaces ``dest``
    only at :meth:`close` with ``ok=True``. Write errors raise :class:`magloc.errors.OutputError`.

    When ``dest`` is ``-`` and stdout is a terminal, at most :data:`TERMINAL_RATE` poses a second are
    shown (a one-time note on stderr says so; ``thinned`` counts the others); a file or pipe gets every pose.
    """

    clock = staticmethod(time.monotonic)

    def __init__(
        self, dest: str = "-", fmt: str = "csv", *, live: bool = False, force: bool = False, frame: str | None = None
    ):
        self.frame = frame  # the poses' frame and point, for the CSV header (default: array frame, magnet)
        if fmt not in ("csv", "jsonl"):
            raise InputError(f"Input format must be csv or jsonl; instead received {fmt}.")
        self.fmt = fmt
        self.dest = "-" if dest in (None, "-") else str(dest)
        self.rows = 0
        self._atomic: AtomicFile | None = None
        self._writer: _RowWriter | None = None
        self._fh = None
        self.thinned = 0
        self._shown_at = -math.inf
        self._thin = self.dest == "-" and _is_terminal(sys.stdout)
        if self._thin:
            print(
                f"magloc: standard output is a terminal: showing at most {TERMINAL_RATE:g} poses a second; "
                "for every pose give --out FILE or pipe the output (| cat)",
                file=sys.stderr,
                flush=True,
            )
        # a new regular file that ends without a pose is removed again (a run stopped before any)
        self._created = self.dest != "-" and target_kind(self.dest) == REGULAR and not os.path.exists(self.dest)
        if live:
            fh = sys.stdout if self.dest == "-" else open_stream(self.dest, force)
            if fh is sys.stdout:
                fh.flush()  # nothing of ours may sit in its buffer: the writer writes to the descriptor
            self._writer = _RowWriter(fh, "standard output" if self.dest == "-" else self.dest)
            self._close_fh = fh is not sys.stdout
            self._fh = fh
        elif self.dest == "-":
            self._fh = sys.stdout
        else:
            self._atomic = AtomicFile(self.dest)
            self._fh = self._atomic.fh

    def pump(self) -> None:
        """Write poses a slow reader left waiting, as far as it takes them now (live; never waits)."""
        if self._writer is not None:
            self._writer.pump()

    @property
    def dropped(self) -> int:
        """Poses a slow reader missed."""
        return 0 if self._writer is None else self._writer.dropped

    @property
    def failed(self) -> int:
        """Poses not written because the output failed (disk full, reader gone)."""
        return 0 if self._writer is None else self._writer.failed

    @property
    def error(self) -> Exception | None:
        return None if self._writer is None else self._writer.error

    def _lines(self, d: dict) -> str:
        out = ""
        if self.rows == 0 and self.fmt == "csv":
            # The header comes with the first pose, so a run that fails at start writes nothing.
            cols = LIVE_MULTI_COLUMNS if "magnet" in d else LIVE_COLUMNS
            out = f"{_HEADER}; frame: {self.frame or POSE_FRAME_DEFAULT}\n" + ",".join(cols) + "\n"
        if self.fmt == "csv":
            cols = LIVE_MULTI_COLUMNS if "magnet" in d else LIVE_COLUMNS
            return out + ",".join("nan" if d[c] is None else str(d[c]) for c in cols) + "\n"
        return out + json.dumps(d) + "\n"

    def rehearse(self, d: dict) -> str:
        """The text :meth:`write` would write for ``d``, written nowhere (the live loop's rehearsal)."""
        return self._lines(d)

    def write(self, d: dict) -> None:
        if self._thin:
            now = self.clock()
            if now - self._shown_at < 1.0 / TERMINAL_RATE:
                self.thinned += 1
                return
            self._shown_at = now
        text = self._lines(d)
        self.rows += 1
        if self._writer is not None:
            self._writer.put(text)
            return
        try:
            self._fh.write(text)
            if self._atomic is None:
                self._fh.flush()
        except OSError as exc:
            if isinstance(exc, BrokenPipeError):
                raise
            raise os_problem(self.dest, exc) from exc

    def close(self, ok: bool = True) -> None:
        """Finish the output; ``ok=False`` (the command failed) keeps an existing ``dest`` as it was."""
        if self._writer is not None:
            self._writer.close()
            if self._close_fh:
                self._fh.close()
            if self._created and self.rows == 0:
                with contextlib.suppress(OSError):
                    if os.path.getsize(self.dest) == 0:
                        os.unlink(self.dest)
        elif self._atomic is not None:
            if ok:
                self._atomic.commit()
            else:
                self._atomic.discard()


def _is_terminal(fh) -> bool:
    try:
        return os.isatty(fh.fileno())
    except (AttributeError, OSError, ValueError):  # a replaced stdout (tests, notebooks) has no descriptor
        return False


def parse_udp(spec: str) -> tuple[str, int]:
    """``HOST:PORT`` or ``PORT`` (host 127.0.0.1) to an address tuple."""
    host, _, port = spec.rpartition(":")
    host = host or "127.0.0.1"
    try:
        num = int(port)
        if not 0 < num < 65536:
            raise ValueError
    except ValueError:
        raise InputError(f"Input --udp must be HOST:PORT or PORT; instead received {spec!r}.") from None
    return host, num


class UdpSink:
    """Send each pose as one UDP datagram of JSON (for a control loop); never blocks, never raises."""

    def __init__(self, spec: str):
        self.addr = parse_udp(spec)
        try:
            info = socket.getaddrinfo(self.addr[0], self.addr[1], type=socket.SOCK_DGRAM)[0]
        except socket.gaierror as exc:
            raise InputError(f"Input --udp host {self.addr[0]!r} cannot be resolved: {exc}") from exc
        self._sock = socket.socket(info[0], socket.SOCK_DGRAM)
        self._sock.setblocking(False)
        self._target = info[4]
        self.sent = 0
        self.errors = 0

    def write(self, d: dict) -> None:
        try:
            self._sock.sendto(json.dumps(d).encode(), self._target)
            self.sent += 1
        except OSError:
            self.errors += 1  # nobody listening yet, or the buffer is full: a control loop wants fresh data

    def close(self) -> None:
        self._sock.close()
