"""Poses to a terminal are thinned to TERMINAL_RATE a second (the status line stays readable); a pipe gets all."""

import os
import select

import pytest

from magloc.live import sinks
from magloc.live.sinks import LIVE_COLUMNS, TERMINAL_RATE, PoseSink


class _Clock:
    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


def _read_all(fd) -> bytes:
    out = b""
    while select.select([fd], [], [], 0.5)[0]:
        try:
            chunk = os.read(fd, 65536)
        except OSError:  # pty master: EIO once the slave is closed
            break
        if not chunk:
            break
        out += chunk
    return out


def _write_poses(monkeypatch, fh, live):
    """150 poses 1/140 s apart (a board's rate) through a PoseSink on stdout = ``fh``."""
    clock = _Clock()
    monkeypatch.setattr(sinks.sys, "stdout", fh)
    monkeypatch.setattr(PoseSink, "clock", clock)
    sink = PoseSink("-", live=live)
    for seq in range(150):
        sink.write({c: (seq if c == "seq" else 1.0) for c in LIVE_COLUMNS})
        clock.now += 1 / 140
    sink.close()
    return sink


@pytest.mark.parametrize("live", [False, True])
def test_terminal_gets_at_most_ten_poses_a_second(monkeypatch, capsys, live):
    master, slave = os.openpty()
    fh = open(slave, "w", encoding="utf-8", newline="")  # noqa: SIM115 (closed in finally, with the pty)
    try:
        sink = _write_poses(monkeypatch, fh, live)
        fh.flush()
        text = _read_all(master).decode().replace("\r\n", "\n")
    finally:
        fh.close()
        os.close(master)
    rows = [ln for ln in text.splitlines() if ln and not ln.startswith(("#", "seq"))]
    seqs = [int(r.split(",")[0]) for r in rows]
    span = 150 / 140  # seconds of poses
    assert len(seqs) <= int(span * TERMINAL_RATE) + 1 and len(seqs) >= int(span * TERMINAL_RATE)
    assert seqs[0] == 0 and all(b - a >= 14 for a, b in zip(seqs, seqs[1:], strict=False))  # >= 0.1 s apart
    assert sink.thinned == 150 - len(seqs)
    assert text.startswith("# magloc live poses")  # the header is kept
    err = capsys.readouterr().err
    assert err.count("standard output is a terminal") == 1 and "--out FILE" in err


def test_pipe_gets_every_pose(monkeypatch, capsys):
    r, w = os.pipe()
    fh = open(w, "w", encoding="utf-8", newline="")  # noqa: SIM115 (closed in finally, with the pipe)
    try:
        sink = _write_poses(monkeypatch, fh, live=False)
        fh.close()
        text = _read_all(r).decode()
    finally:
        os.close(r)
    rows = [ln for ln in text.splitlines() if ln and not ln.startswith(("#", "seq"))]
    assert [int(x.split(",")[0]) for x in rows] == list(range(150))
    assert sink.thinned == 0
    assert "terminal" not in capsys.readouterr().err
