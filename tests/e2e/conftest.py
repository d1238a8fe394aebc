"""Shared fixtures for the end-to-end tests: virtual boards on real ptys, serial helpers.

Helpers live in this file's fixtures (``serial_io``) rather than in importable functions, because
``conftest`` is not a unique module name across test directories.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import pytest

from magloc.device.firmware import find_tool
from magloc.device.flash import DEFAULT_LAYOUT
from magloc.vboard.board import VirtualBoard
from magloc.wire import protocol as P
from magloc.wire.framing import FrameDecoder

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_PATH = "circle:0,0,40:30"


def _need_tools():
    if find_tool("micropython") is None or find_tool("mpy-cross") is None:
        pytest.skip("micropython / mpy-cross not installed")


@pytest.fixture
def layout_file() -> Path:
    """The built-in 4x5 grid layout (20 sensors, mux 0x70, channels 0-4 x 0x0C-0x0F)."""
    return DEFAULT_LAYOUT


@pytest.fixture
def vboard(tmp_path, layout_file):
    """A running VirtualBoard (real time, no noise, magnet on a 30 mm circle 40 mm up) in tmp_path/vb."""
    _need_tools()
    vb = VirtualBoard.create(tmp_path / "vb", layout_file, DEFAULT_PATH, realtime=True, noise_nt=0)
    try:
        yield vb
    finally:
        vb.close()


@pytest.fixture
def make_vboard(tmp_path):
    """Factory: make_vboard(name, layout=None, path=None, **kw) -> started VirtualBoard, closed at teardown."""
    _need_tools()
    boards = []

    def make(name="vb2", layout=None, path=None, **kw):
        vb = VirtualBoard.create(tmp_path / name, layout, path, **kw)
        boards.append(vb)
        return vb

    yield make
    for vb in boards:
        vb.close()


class SerialIO:
    """A pyserial client with a frame decoder; every wait has a timeout."""

    def __init__(self, port: str):
        import serial

        self.ser = serial.Serial(port, 115200, timeout=0.05)
        self.dec = FrameDecoder()
        self.frames: list = []
        self.raw = bytearray()

    def send(self, cmd: int, token: int = 0x0101) -> None:
        self.ser.write(P.frame(P.encode_command(cmd, token)))

    def read_until(self, pred, timeout: float = 10.0) -> list:
        """Read and decode until pred(frames) is true; returns the frames read so far (this call)."""
        start = len(self.frames)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            data = self.ser.read(max(1, self.ser.in_waiting))
            if data:
                self.raw += data
                self.frames += self.dec.feed(data)
                if pred(self.frames[start:]):
                    return self.frames[start:]
        raise AssertionError(
            f"timeout after {timeout} s: {len(self.frames) - start} frames, "
            f"types {[f[1] for f in self.frames[start:]][:20]}, rejections {self.dec.rejections}"
        )

    def close(self) -> None:
        self.ser.close()


@pytest.fixture
def serial_io():
    """serial_io(port) -> SerialIO, closed at teardown."""
    opened = []

    def open_(port):
        s = SerialIO(port)
        opened.append(s)
        return s

    yield open_
    for s in opened:
        try:
            s.close()
        except Exception:
            pass


@pytest.fixture
def magloc_cli():
    """magloc_cli(*args, timeout=60) -> CompletedProcess (text), the real `magloc` in a subprocess."""
    import subprocess

    def run(*args, timeout=60):
        return subprocess.run(
            [sys.executable, "-m", "magloc", *map(str, args)], capture_output=True, text=True, timeout=timeout, cwd=ROOT
        )

    return run
