"""The serial port: finding a board, a reader thread that never loses a byte, reconnection.

The reader thread does nothing but read, timestamp, record and queue, so a slow solver can never
make the recording incomplete: the recording is written in this thread, before the bytes are
queued for decoding.
"""

from __future__ import annotations

import os
import queue
import select
import threading
import time

import serial
from serial.tools import list_ports

from magloc.errors import DeviceError, MaglocError
from magloc.wire import protocol as P

__all__ = ["BOARD_VIDS", "PortBusyError", "PortReader", "find_board", "open_port", "request_hello", "resolve_port"]

# Chunks waiting for the decoder (one chunk is one read, ~ one frame at 139 Hz: minutes of backlog).
# Beyond that the decoder is dropped behind, counted in ``queue_dropped``; the recording keeps them.
MAX_QUEUED = 20_000
# One read takes what the port holds, up to this (a 20-sensor cycle is ~150 bytes).
_READ_MAX = 1 << 16
# Bytes held for a recording that opens after the HELLO (5 s of a 20-sensor stream is ~100 kB).
MAX_BACKLOG = 16 << 20

# USB vendor ids of boards that run MicroPython's USB CDC: Raspberry Pi (RP2040), Espressif
# (ESP32-S3 native USB), and MicroPython's own id used by several ports.
BOARD_VIDS = {0x2E8A: "Raspberry Pi", 0x303A: "Espressif", 0xF055: "MicroPython"}


def find_board() -> str:
    """The device path of the first MicroPython board found by USB VID (``--port auto``)."""
    ports = list(list_ports.comports())
    for p in ports:
        if p.vid in BOARD_VIDS:
            return p.device
    seen = ", ".join(f"{p.device} ({p.vid:04x}:{p.pid:04x})" if p.vid else p.device for p in ports) or "none"
    raise DeviceError(
        f"no MicroPython board found by USB id ({', '.join(f'{v:04x}' for v in BOARD_VIDS)}); serial ports seen: {seen}"
    )


def resolve_port(port: str) -> str:
    return find_board() if port == "auto" else port


class PortBusyError(DeviceError):
    """Another program holds the port's exclusive lock (a second ``magloc run`` on one board)."""


def open_port(path: str, timeout: float = 0.05) -> serial.Serial:
    """Open the board's port (USB CDC ignores the baud rate; 115200 8N1, SPEC §1), locked.

    ``exclusive=True`` takes an flock on POSIX: two readers of one port would each get about
    half the bytes and lose cycles, so the second is refused (:class:`PortBusyError`).
    """
    try:
        return serial.Serial(path, 115200, timeout=timeout, write_timeout=1.0, exclusive=True)
    except (serial.SerialException, OSError) as exc:
        if "exclusively lock" in str(exc):
            raise PortBusyError(
                f"serial port {path} is in use by another program (another `magloc run` or `record`?); "
                "only one reader at a time"
            ) from exc
        raise DeviceError(f"cannot open serial port {path}: {_reason(exc)}") from exc


def _reason(exc: Exception) -> str:
    # pyserial wraps OSError as "[Errno 2] could not open port X: [Errno 2] No such file...": keep the reason.
    err = exc if isinstance(exc, OSError) else exc.__context__
    if isinstance(err, OSError) and err.strerror:
        return err.strerror
    return str(exc)


def request_hello(ser) -> None:
    """``on_open`` for :class:`PortReader`: ask the board for its HELLO (INFO command, SPEC §4)."""
    ser.write(P.frame(P.encode_command(P.INFO, 1)))


class PortReader(threading.Thread):
    """Read a serial port into a queue of ``(t_ns, t_perf, bytes)``; reconnect with backoff.

    Use it as a context manager: entering opens the port in the caller's thread (a bad path is a
    clear error at once) and starts the thread; leaving stops it and waits for it. ``threaded=False``:
    no thread; the caller reads with :meth:`poll` (the queue stays empty).

    Parameters
    ----------
    path : str
        Device path.
    recorder : RecordingWriter, optional
        Every chunk is written here as soon as it is read.
    log : callable(str)
        Progress and connection messages.
    on_open : callable(serial.Serial), optional
        Called after each (re)connection, e.g. to send INFO.
    max_backoff : float
        Longest wait between reconnection attempts, s.
    """

    def __init__(
        self,
        path: str,
        *,
        recorder=None,
        log=print,
        on_open=None,
        max_backoff: float = 2.0,
        hold: bool = False,
        max_queued: int = MAX_QUEUED,
        threaded: bool = True,
    ):
        super().__init__(name="magloc-reader", daemon=True)
        self.path = path
        self.recorder = recorder
        self.log = log
        self.on_open = on_open
        self.max_backoff = max_backoff
        self.queue: queue.Queue = queue.Queue(max_queued)
        self.queue_dropped = 0  # chunks the decoder never saw (queue full); they are recorded
        # hold=True: keep every chunk until attach_recorder() (a recording opened after the HELLO).
        self._backlog: list | None = [] if hold else None
        self._backlog_bytes = 0
        self.backlog_dropped = 0
        self.bytes = 0
        self.reconnects = 0
        self.connected = threading.Event()
        self._halt = threading.Event()
        self._port: serial.Serial | None = None
        self._lock = threading.Lock()
        self.error: Exception | None = None
        self.threaded = threaded
        self._backoff = 0.1
        self._retry_at = 0.0
        self._lost_at: float | None = None

    def open_first(self) -> None:
        """Open the port once in the caller's thread, so a bad path is a clear error at once."""
        self._port = open_port(self.path)
        self.connected.set()
        if self.on_open:
            self.on_open(self._port)

    def __enter__(self) -> PortReader:
        self.open_first()
        if self.threaded:
            self.start()
        return self

    def __exit__(self, *exc) -> None:
        self.stop()
        if self.threaded:
            self.join(timeout=2.0)
        else:
            self.close_port()

    def write(self, data: bytes) -> bool:
        """Send bytes to the board if connected (commands); False if not connected."""
        with self._lock:
            port = self._port
            if port is None:
                return False
            try:
                port.write(data)
                return True
            except (serial.SerialException, OSError):
                return False

    def attach_recorder(self, recorder) -> None:
        """Start recording: the chunks held since the port opened first, then every new one."""
        with self._lock:
            for t_ns, data in self._backlog or ():
                recorder.write(data, t_ns)
            self._backlog = None
            self.recorder = recorder

    def _keep(self, data: bytes, t_ns: int) -> None:
        """Record a chunk (in this thread, before it is queued), or hold it for a later recorder."""
        with self._lock:
            if self.recorder is not None:
                self.recorder.write(data, t_ns)
            elif self._backlog is not None:
                self._backlog.append((t_ns, data))
                self._backlog_bytes += len(data)
                while self._backlog_bytes > MAX_BACKLOG:
                    old = self._backlog.pop(0)[1]
                    self._backlog_bytes -= len(old)
                    self.backlog_dropped += len(old)

    def send_command(self, cmd_type: int, token: int = 0, changes=None) -> bool:
        return self.write(P.frame(P.encode_command(cmd_type, token, changes)))

    def stop(self) -> None:
        self._halt.set()

    def run(self) -> None:
        while not self._halt.is_set():
            got = self.poll(0.05)
            if got is not None:
                try:
                    self.queue.put_nowait(got)
                except queue.Full:
                    self.queue_dropped += 1
        self.close_port()

    def poll(self, timeout: float):
        """One step of reading: reconnect when due, else wait up to ``timeout`` s for bytes and read all
        that are there. Returns ``(t_ns, t_perf, bytes)`` (recorded already) or None.

        The thread (``start()``) calls it in a loop and queues; ``magloc run``'s loop calls it itself
        (``threaded=False``): then no thread hands a frame over and none competes for the GIL.
        """
        if self._halt.is_set():
            return None
        if self._port is None:
            now = time.monotonic()
            if now < self._retry_at:
                self._halt.wait(min(timeout, self._retry_at - now))
                return None
            try:
                port = open_port(self.path)
            except DeviceError:
                self._retry_at = time.monotonic() + self._backoff
                self._backoff = min(self._backoff * 2, self.max_backoff)
                return None
            with self._lock:
                self._port = port
            self.reconnects += 1
            self.connected.set()
            self.log(
                f"reconnected to {self.path} after {time.monotonic() - self._lost_at:.1f} s"
                if self._lost_at
                else f"connected to {self.path}"
            )
            self._backoff = 0.1
            if self.on_open:
                try:
                    self.on_open(port)
                except (serial.SerialException, OSError):
                    pass
        try:
            fd = self._port.fileno()
            ready, _, _ = select.select([fd], [], [], timeout)
            # Everything there in one read; readable but empty is a port gone (pyserial says the same).
            data = os.read(fd, _READ_MAX) if ready else b""
            if ready and not data:
                raise serial.SerialException("device reports readiness to read but returned no data")
        except (serial.SerialException, OSError, TypeError, ValueError) as exc:
            # TypeError, ValueError: a port closed under us. The board was unplugged, reset or its pty
            # went away: close and try again with backoff; the rest keeps running.
            self.log(f"lost {self.path} ({exc.__class__.__name__}: {exc}); reconnecting")
            self._lost_at = time.monotonic()
            self._retry_at = 0.0
            self.connected.clear()
            with self._lock:
                try:
                    self._port.close()
                except Exception:  # noqa: BLE001 - the port is already broken
                    pass
                self._port = None
            return None
        if not data:
            return None
        t_ns = time.time_ns()
        t_perf = time.perf_counter()
        try:
            self._keep(data, t_ns)
        except MaglocError as exc:  # disk full: stop cleanly, the loop reports it
            self.error = exc
            self._halt.set()
            return None
        self.bytes += len(data)
        return t_ns, t_perf, data

    def close_port(self) -> None:
        with self._lock:
            if self._port is not None:
                try:
                    self._port.close()
                except Exception:  # noqa: BLE001
                    pass
                self._port = None
