"""Outputs under faults: nothing existing destroyed, nothing blocked, nothing torn.

Real processes on the virtual board (real firmware under MicroPython behind a pty); the full disk
is a real 64 kB tmpfs (root only: skipped with the reason otherwise).
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from magloc.cli import main
from magloc.layout import load_layout
from magloc.live.sinks import LIVE_COLUMNS
from magloc.wire.recording import iter_chunks

ROOT = Path(__file__).resolve().parents[2]
PIPE_PAGE = 4096  # the smallest pipe Linux makes (one page)
KEEP = b"MAGLOCREC\x00 an old recording that must survive\n" * 20


def _cli(*args, **kw):
    return subprocess.Popen(
        [sys.executable, "-m", "magloc", *map(str, args)],
        cwd=ROOT,
        stderr=subprocess.PIPE,
        text=True,
        **kw,
    )


@pytest.fixture
def small_disk(tmp_path):
    """A 64 kB tmpfs mounted at tmp_path/disk (needs root and mount permission, else skip)."""
    d = tmp_path / "disk"
    d.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(d)], capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a small tmpfs for the full-disk test: {r.stderr.strip() or r.returncode}")
    try:
        yield d
    finally:
        subprocess.run(["umount", "-l", str(d)], check=False)


def test_existing_recording_refused_before_the_port_is_opened(tmp_path, capsys):
    keep = tmp_path / "keep.mlrec"
    keep.write_bytes(KEEP)
    nope = str(tmp_path / "ttyNOPE")
    assert main(["record", "--port", nope, "--out", str(keep)]) == 1
    err = capsys.readouterr().err
    assert "already exists" in err and "--force" in err and "ttyNOPE" not in err
    # With --force the bad port still fails first, and the old file is intact.
    assert main(["record", "--port", nope, "--out", str(keep), "--force"]) == 1
    assert "cannot open serial port" in capsys.readouterr().err
    assert keep.read_bytes() == KEEP


def test_run_with_a_bad_port_or_a_silent_board_keeps_existing_outputs(tmp_path, capsys):
    import pty
    import tty

    out, rec = tmp_path / "poses.csv", tmp_path / "run.mlrec"
    out.write_text("old poses\n")
    rec.write_bytes(KEEP)
    args = ["run", "--out", str(out), "--record", str(rec), "--quiet"]
    assert main([*args, "--port", str(tmp_path / "ttyNOPE")]) == 1
    assert "already exists" in capsys.readouterr().err
    assert main([*args, "--port", str(tmp_path / "ttyNOPE"), "--force"]) == 1
    assert "cannot open serial port" in capsys.readouterr().err
    master, slave = pty.openpty()  # a port that never sends a HELLO
    tty.setraw(slave)
    try:
        assert main([*args, "--port", os.ttyname(slave), "--force", "--hello-timeout", "1"]) == 1
    finally:
        os.close(master)
        os.close(slave)
    assert "no HELLO" in capsys.readouterr().err
    assert out.read_text() == "old poses\n" and rec.read_bytes() == KEEP
    assert sorted(p.name for p in tmp_path.iterdir()) == ["poses.csv", "run.mlrec"]  # no temporary left


def test_run_outputs_opened_after_hello_still_hold_every_byte(vboard, layout_file, tmp_path):
    """The recording is created once the HELLO passed, yet holds every byte read from the port's
    opening on; the poses file gets every solved cycle."""
    from magloc.layout import load_layout
    from magloc.live.loop import LiveStats, run_live
    from magloc.live.pipeline import Localizer, Pipeline
    from magloc.live.sinks import PoseSink
    from magloc.wire.recording import RecordingWriter

    out, rec = tmp_path / "p.csv", tmp_path / "r.mlrec"
    made = {}

    def open_outputs():
        made["t_files"] = (out.exists(), rec.exists())
        made["sink"] = PoseSink(str(out), live=True)
        made["rec"] = RecordingWriter(rec)
        return [made["sink"]], made["rec"]

    pipe = Pipeline(Localizer(load_layout(layout_file)), newest_only=True)
    counts = run_live(vboard.port, pipe, open_outputs=open_outputs, seconds=2.0, stats=LiveStats(quiet=True))
    made["sink"].close()
    made["rec"].close()
    assert made["t_files"] == (False, False)
    assert sum(len(c) for _, c in iter_chunks(rec)) == counts["bytes"] > 10_000
    rows = [r for r in out.read_text().splitlines() if not r.startswith("#")]
    assert len(rows) - 1 == counts["solved"] > 100


def test_slow_consumer_neither_blocks_nor_grows(vboard, tmp_path):
    """`run | (never read)`: --seconds is kept, the summary printed, poses dropped and counted,
    the recording complete."""
    rec = tmp_path / "s.mlrec"
    # A one-page pipe that is never read: after ~25 rows every further pose must be dropped. (With
    # the default 64 kB pipe a machine under load solves fewer poses than the pipe holds, and then
    # nothing is dropped and the test would not test the slow consumer at all.)
    r_fd, w_fd = os.pipe()
    fcntl.fcntl(w_fd, fcntl.F_SETPIPE_SZ, PIPE_PAGE)
    t0 = time.monotonic()
    try:
        p = _cli("run", "--port", vboard.port, "--record", rec, "--seconds", "4", stdout=w_fd)
    finally:
        os.close(w_fd)
    started = None  # the recording is created once the board's HELLO passed: the run is on
    try:
        # Read nothing from stdout until the process has exited; 60 s = it hung.
        while p.poll() is None and time.monotonic() - t0 < 60:
            if started is None and rec.exists():
                started = time.monotonic()
            time.sleep(0.05)
        ended = time.monotonic()
        err = p.stderr.read()
        with os.fdopen(r_fd, "rb") as fh:
            got = fh.read().decode()
    finally:
        p.kill()
        p.stderr.close()
    assert p.returncode == 0, err
    assert started is not None, err
    # --seconds is wall clock from the port's opening; the start of the interpreter (imports, seconds
    # under load) is before it and not counted. The exit waits at most ~1.5 s for the pose writer.
    assert ended - started < 4 + 6, f"exited {ended - started:.1f} s after the HELLO for --seconds 4"
    m = re.search(r"summary: (\d+) cycles in ([\d.]+) s .*; solved (\d+) ", err)
    assert m, err
    ran, solved = float(m.group(2)), int(m.group(3))
    assert 4 <= ran < 4 + 2, err  # the blocked stdout did not stretch the run
    rows = [r for r in got.splitlines() if not r.startswith("#")][1:]
    assert len(got) <= PIPE_PAGE and solved > len(rows) + 10, err  # more poses than the pipe takes
    assert "not written:" in err, err
    dropped = int(err.split("not written: ")[1].split(" poses")[0])
    assert len(rows) + dropped == solved  # every pose written or counted
    assert got.endswith("\n") and all(len(r.split(",")) == len(LIVE_COLUMNS) for r in rows)  # whole rows
    recorded = sum(len(c) for _, c in iter_chunks(rec))
    assert f"recorded {recorded} bytes" in err


def test_full_disk_stops_cleanly_with_whole_records(vboard, small_disk):
    rec, out = small_disk / "r.mlrec", small_disk / "p.csv"
    p = _cli("run", "--port", vboard.port, "--record", rec, "--out", out, "--seconds", "20", "--quiet")
    try:
        _, err = p.communicate(timeout=40)
    finally:
        p.kill()
    assert p.returncode == 1, err
    assert "disk full" in err and "summary:" in err and "Traceback" not in err and "Exception" not in err
    problems = []
    chunks = list(iter_chunks(rec, report=problems.append))
    assert chunks and problems == []  # every record whole
    text = out.read_text() if out.exists() else ""
    assert text == "" or text.endswith("\n")
    for row in text.splitlines()[2:]:
        assert len(row.split(",")) == len(LIVE_COLUMNS)


def test_second_reader_is_refused(vboard, tmp_path):
    first = _cli("run", "--port", vboard.port, "--out", tmp_path / "a.csv", "--quiet", stdout=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline and not (tmp_path / "a.csv").exists():
            time.sleep(0.1)
        second = subprocess.run(
            [sys.executable, "-m", "magloc", "run", "--port", vboard.port, "--out", tmp_path / "b.csv", "--quiet"],
            capture_output=True,
            text=True,
            timeout=30,
            cwd=ROOT,
        )
        assert second.returncode == 1
        assert "in use by another program" in second.stderr and "Traceback" not in second.stderr
        assert not (tmp_path / "b.csv").exists()
        first.send_signal(signal.SIGINT)
        _, err = first.communicate(timeout=20)
    finally:
        first.kill()
    assert first.returncode == 0 and "lost cycles: 0 in 0 gaps" in err


def test_sigterm_prints_the_same_summary_as_ctrl_c(vboard, tmp_path):
    out = tmp_path / "p.csv"
    p = _cli("run", "--port", vboard.port, "--out", out, stdout=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline and (not out.exists() or len(out.read_text().splitlines()) < 50):
            time.sleep(0.2)
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=20)
    finally:
        with contextlib.suppress(OSError):
            p.kill()
    assert p.returncode == 0, err
    assert "summary:" in err and "cycles in" in err and "Traceback" not in err
    assert out.read_text().endswith("\n")


def test_no_magnet_on_the_board_is_no_magnet_in_the_poses(make_vboard, layout_file, tmp_path, capsys):
    """`magloc vboard --path none` then `run`: every cycle said converged before; now none does, and
    the status column says why: no magnet, or (the first W − 1 cycles, every sensor still filling the
    firmware's moving average and left out of the fit) too few valid measurements."""
    from magloc.localize.fit.acceptance import NO_MAGNET
    from magloc.tables import read_poses

    vb = make_vboard("none", layout_file, None, realtime=True, noise_nt="datasheet")
    out = tmp_path / "p.csv"
    assert main(["run", "--port", vb.port, "--seconds", "2", "--quiet", "--out", str(out)]) == 0
    err = capsys.readouterr().err
    p = read_poses(out)
    assert len(p["status"]) > 10 and (p["converged"] == 0).all()
    w = load_layout(layout_file).array["filter"]
    assert set(p["status"][: w - 1].tolist()) <= {-2.0, NO_MAGNET}
    assert (p["status"][w - 1 :] == NO_MAGNET).all()
    assert "(0 converged)" in err
