"""`magloc run` before the first HELLO (issue 21, defect 6), on ptys whose far end is this test.

A board left at the REPL with `--seconds 3` exited 0 with 0 cycles and no message; with 8 s it said
"no HELLO ... flash it" where a reset would do. Now a run that ends before any HELLO says why, and a
REPL (it echoes what is sent) is soft-reset, which starts the firmware from main.py.
"""

from __future__ import annotations

import os
import pty
import struct
import threading
import tty

import pytest

from magloc.cli import main
from magloc.device.flash import DEFAULT_LAYOUT, firmware_config, validate_config
from magloc.wire import protocol as P


class Far:
    """The far end of a pty: silent, or a MicroPython REPL that echoes, then boots the firmware on Ctrl-D."""

    def __init__(self, repl: bool):
        self.master, self.slave = pty.openpty()
        tty.setraw(self.slave)
        self.path = os.ttyname(self.slave)
        self.repl, self.received = repl, b""
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, daemon=True)
        self._thread.start()

    def _loop(self):
        import select

        booted, seq = False, 0
        while not self._stop.is_set():
            r, _, _ = select.select([self.master], [], [], 0.007)
            if r:
                try:
                    data = os.read(self.master, 4096)
                except OSError:
                    return
                self.received += data
                if self.repl and not booted:
                    # the REPL's line editor echoes, moving the cursor back after a completion
                    os.write(self.master, data.replace(b"\x00", b"") + b"\x1b[4D")
                    if b"\x04" in data.split(b"\x02", 1)[-1] and b"\x03\x03\x02\x04" in self.received:
                        booted = True
                        os.write(self.master, _boot())
            if booted:
                os.write(self.master, _data(seq))
                seq += 1

    def close(self):
        self._stop.set()
        self._thread.join(2)
        os.close(self.master)
        os.close(self.slave)


def _boot() -> bytes:
    cfg = firmware_config(DEFAULT_LAYOUT)
    full = validate_config(cfg)
    info = {
        "proto": [1, 2],
        "fw": "t",
        "board": "far",
        "sensors": [[s["id"], s["mux"], s["channel"], s["address"]] for s in cfg["sensors"]],
        "mlx": {**full["mlx"], "hallconf": 12},
        "lsb_ut": [0.15, 0.242],
        "filter": full["filter"],
        "period_us": full["period_us"],
        "tconv_us": 2000,
        "ticks_bits": 30,
    }
    return P.frame(P.encode_event(P.EV_BOOT, -1, "far")) + P.frame(P.encode_hello(info))


def _data(seq: int) -> bytes:
    raw = struct.pack("<hhh", 0, 0, 300) * 20
    return P.frame(P.encode_data(seq, seq * 7100, 5000, 0, bytes(20), raw))


@pytest.fixture
def far(request):
    dev = Far(request.param)
    yield dev
    dev.close()


@pytest.mark.parametrize("far", [False], indirect=True)
def test_a_run_shorter_than_the_hello_timeout_still_says_why(far, tmp_path, capsys):
    """--seconds 2 against the 5 s HELLO timeout: before, exit 0, 0 cycles, no word."""
    assert main(["run", "--port", far.path, "--seconds", "2", "--quiet", "--out", str(tmp_path / "p.csv")]) == 1
    err = capsys.readouterr().err
    assert "no HELLO from" in err and "within 2 s" in err
    assert not (tmp_path / "p.csv").exists()


@pytest.mark.parametrize("far", [True], indirect=True)
def test_a_board_at_the_repl_is_soft_reset_and_tracked(far, tmp_path, capsys):
    out = tmp_path / "p.csv"
    assert main(["run", "--port", far.path, "--seconds", "3", "--quiet", "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert "is at the MicroPython REPL: a soft reset (Ctrl-D) to start the firmware" in err
    assert b"\r\x03\x03\x02\x04" in far.received
    assert "summary:" in err and out.read_text().count("\n") > 50
