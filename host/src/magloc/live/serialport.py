"""The serial port: finding a board, a reader thread that never loses a byte, reconnection.

The reader thread does nothing but read, timestamp, record and queue, so a slow solver can never
make the recording incomplete: the recording is written in this thread, before the bytes are
queued for decoding.
"""

from __future__ import annotations

import queue
import threading
import time

import serial
from serial.tools import list_ports

from magloc.errors import DeviceError
from magloc.wire import protocol as P

__all__ = ["BOARD_VIDS", "PortReader", "find_board", "request_hello", "resolve_port"]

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


def open_port(path: str, timeout: float = 0.05) -> serial.Serial:
    """Open the board's port (USB CDC ignores the baud rate; 115200 8N1, SPEC §1)."""
    try:
        return serial.Serial(path, 115200, timeout=timeout, write_timeout=1.0)
    except (serial.SerialException, OSError) as exc:
        raise DeviceError(f"cannot open serial port {path}: {exc}") from exc


def request_hello(ser) -> None:
    """``on_open`` for :class:`PortReader`: ask the board for its HELLO (INFO command, SPEC §4)."""
    ser.write(P.frame(P.encode_command(P.INFO, 1)))


class PortReader(threading.Thread):
    """Read a serial port into a queue of ``(t_ns, t_perf, bytes)``; reconnect with backoff.

    Use it as a context manager: entering opens the port in the caller's thread (a bad path is a
    clear error at once) and starts the thread; leaving stops it and waits for it.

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

    def __init__(self, path: str, *, recorder=None, log=print, on_open=None, max_backoff: float = 2.0):
        super().__init__(name="magloc-reader", daemon=True)
        self.path = path
        self.recorder = recorder
        self.log = log
        self.on_open = on_open
        self.max_backoff = max_backoff
        self.queue: queue.Queue = queue.Queue()
        self.bytes = 0
        self.reconnects = 0
        self.connected = threading.Event()
        self._halt = threading.Event()
        self._port: serial.Serial | None = None
        self._lock = threading.Lock()
        self.error: Exception | None = None

    def open_first(self) -> None:
        """Open the port once in the caller's thread, so a bad path is a clear error at once."""
        self._port = open_port(self.path)
        self.connected.set()
        if self.on_open:
            self.on_open(self._port)

    def __enter__(self) -> PortReader:
        self.open_first()
        self.start()
        return self

    def __exit__(self, *exc) -> None:
        self.stop()
        self.join(timeout=2.0)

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

    def send_command(self, cmd_type: int, token: int = 0, changes=None) -> bool:
        return self.write(P.frame(P.encode_command(cmd_type, token, changes)))

    def stop(self) -> None:
        self._halt.set()

    def run(self) -> None:
        backoff = 0.1
        lost_at = None
        while not self._halt.is_set():
            if self._port is None:
                try:
                    port = open_port(self.path)
                except DeviceError:
                    self._halt.wait(backoff)
                    backoff = min(backoff * 2, self.max_backoff)
                    continue
                with self._lock:
                    self._port = port
                self.reconnects += 1
                self.connected.set()
                self.log(
                    f"reconnected to {self.path} after {time.monotonic() - lost_at:.1f} s"
                    if lost_at
                    else f"connected to {self.path}"
                )
                backoff = 0.1
                if self.on_open:
                    try:
                        self.on_open(port)
                    except (serial.SerialException, OSError):
                        pass
            try:
                data = self._port.read(self._port.in_waiting or 1)
            except (serial.SerialException, OSError, TypeError) as exc:
                # TypeError: pyserial reading a port closed under it. The board was unplugged, reset
                # or its pty went away: close and try again with backoff; the rest keeps running.
                self.log(f"lost {self.path} ({exc.__class__.__name__}: {exc}); reconnecting")
                lost_at = time.monotonic()
                self.connected.clear()
                with self._lock:
                    try:
                        self._port.close()
                    except Exception:  # noqa: BLE001 - the port is already broken
                        pass
                    self._port = None
                continue
            if data:
                t_ns = time.time_ns()
                t_perf = time.perf_counter()
                if self.recorder is not None:
                    self.recorder.write(data, t_ns)
                self.bytes += len(data)
                self.queue.put((t_ns, t_perf, data))
        with self._lock:
            if self._port is not None:
                try:
                    self._port.close()
                except Exception:  # noqa: BLE001
                    pass
                self._port = None
