"""`magloc run`, `record` and `replay` end to end: real processes, real pty, real mpremote.

The virtual board is the real firmware under the MicroPython unix port with emulated chips (see
tests/e2e/conftest.py). Tolerances come from the layout's stated noise: the board emulates no
noise here, so errors are quantization (0.15/0.24 µT LSB) plus the magnet's motion within a cycle.
"""

from __future__ import annotations

import json
import os
import pty
import re
import signal
import socket
import subprocess
import sys
import threading
import time
import tty

import numpy as np
import pytest

from magloc.cli import main
from magloc.errors import InputError
from magloc.layout import dump_layout, load_layout
from magloc.live.loop import LiveStats, run_live
from magloc.live.pipeline import Localizer, Pipeline
from magloc.live.priority import why_not_real_time
from magloc.wire import protocol as P
from magloc.wire.align import CycleAligner
from magloc.wire.framing import FrameDecoder
from magloc.wire.recording import RecordingWriter, iter_chunks


def quiet_stats():
    return LiveStats(quiet=True)


def read_jsonl(path):
    return [json.loads(x) for x in path.read_text().splitlines()]


def pose_errors(vb, rows):
    errs = []
    for r in rows:
        p, _ = vb.truth_at(r["t_us"])
        errs.append(np.linalg.norm(np.array([r["x"], r["y"], r["z"]]) - p * 1e3))
    return np.array(errs)


def test_flash_then_run_then_replay(vboard, layout_file, tmp_path, capsys):
    assert main(["flash", "--port", vboard.port, "--layout", str(layout_file)]) == 0
    # This board emulates no noise: the layout states 0.2 µT, the order of its rounding and of the
    # magnet's motion within a cycle, not the datasheet's 1.5 µT (with which every fit's stopping step,
    # 0.15 σ, FRAME_XTOL, would be wide enough to leave live and replay apart for many cycles after each
    # skipped one).
    stated = tmp_path / "stated.toml"
    dump_layout(load_layout(layout_file).replace(noise=0.2e-6), stated)
    layout_file = stated
    poses, rec = tmp_path / "poses.jsonl", tmp_path / "run.mlrec"
    udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    udp.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 21)  # read only after the run: hold them all
    udp.bind(("127.0.0.1", 0))
    udp.settimeout(0.2)
    code = main(
        [
            "run",
            "--port",
            vboard.port,
            "--layout",
            str(layout_file),
            "--cycles",
            "400",
            "--format",
            "jsonl",
            "--out",
            str(poses),
            "--record",
            str(rec),
            "--udp",
            str(udp.getsockname()[1]),
        ]
    )
    err = capsys.readouterr().err
    assert code == 0, err
    assert "cycles @" in err and "latency p50" in err  # the status line (a line every 2 s when not a tty)
    datagrams = []
    try:
        while True:
            datagrams.append(json.loads(udp.recv(65536)))
    except TimeoutError:
        pass
    udp.close()
    rows = read_jsonl(poses)
    # The live solver tracks the newest cycle: under load it skips some, so how many poses there are
    # depends on the machine. What must hold on any machine is what the run itself reports.
    m = re.search(r"summary: (\d+) cycles in .*; solved (\d+) \((\d+) converged\), skipped (\d+)", err)
    assert m, err
    cycles, solved, converged, skipped = map(int, m.groups())
    assert cycles >= 400 and solved + skipped == cycles and converged == solved, m.group(0)
    assert solved > 0 and len(rows) == solved  # every solved cycle is a row of the file...
    by_seq = {r["seq"]: r for r in rows}
    assert sorted(d["seq"] for d in datagrams) == sorted(by_seq)  # ...and a datagram with the same content
    assert all(d == by_seq[d["seq"]] for d in datagrams)
    seqs = [r["seq"] for r in rows]
    assert all(b > a for a, b in zip(seqs, seqs[1:]))  # ordered; gaps only where the solver skipped
    assert all(r["converged"] and r["n_valid"] == 20 for r in rows)
    e = pose_errors(vboard, rows)
    assert np.median(e) < 0.5 and e.max() < 2.0, (np.median(e), e.max())
    # Replay of the recording: the same poses for the same cycles.
    out2 = tmp_path / "replay.jsonl"
    assert (
        main(["replay", str(rec), "--layout", str(layout_file), "--quiet", "--format", "jsonl", "--out", str(out2)])
        == 0
    )
    replay_rows = read_jsonl(out2)
    replayed = {r["seq"]: r for r in replay_rows}
    assert set(seqs) <= set(replayed)
    # Same bytes, same pipeline: the same poses while the two solved the same cycles in the same order
    # (each fit starts from the previous pose). From the first cycle the live run skipped (solver
    # behind) its warm start differs, so a fit may stop elsewhere within its xtol (0.05 sigma).
    rseqs = [r["seq"] for r in replay_rows]
    chain = next((i for i, (a, b) in enumerate(zip(seqs, rseqs)) if a != b), len(seqs))
    # The replay solves every cycle from the first; the live run the same ones up to its first skipped
    # cycle (where its seqs leave the replay's numbering, or the end): that far every pose must be the
    # replay's, skipped cycles or not, and it is the end exactly when nothing was skipped.
    first_skip = next((i for i, q in enumerate(seqs) if q != rseqs[0] + i), len(seqs))
    assert chain == first_skip and (chain == len(seqs)) == (skipped == 0)
    for i, r in enumerate(rows):
        q = replayed[r["seq"]]
        d = max(abs(q[k] - r[k]) for k in ("x", "y", "z"))
        assert d < (1e-4 if i < chain else 0.1 * r["sigma_pos"]), (i, chain, r["seq"], d)


def test_board_unplugged_and_rebooted_mid_run_reconnects(vboard, layout_file):
    layout = load_layout(layout_file)
    pipe = Pipeline(Localizer(layout), newest_only=True)
    logs = []
    done = {}

    def go():
        done["counts"] = run_live(vboard.port, pipe, seconds=9.0, stats=quiet_stats(), log=logs.append)

    th = threading.Thread(target=go)
    th.start()
    time.sleep(3.0)
    before = pipe.counts()["alignment"]["cycles"]
    vboard.unplug(1.0)  # the port goes away for 1 s and the board reboots when it comes back
    th.join(timeout=30)
    assert not th.is_alive()
    c = done["counts"]
    assert before > 20
    assert c["reconnects"] >= 1 and any("reconnected" in m for m in logs), logs
    assert c["alignment"]["hellos"] >= 2  # the rebooted board said HELLO again
    assert c["alignment"]["cycles"] > before + 20  # and it kept tracking afterwards
    # every solved cycle is a pose but the first W − 1 after each start, whose sensors are still
    # filling the firmware's moving average (left out of the fit: status -2)
    filling = (layout.array["filter"] - 1) * c["alignment"]["hellos"]
    assert c["solved"] - filling <= c["converged"] <= c["solved"]


def test_slow_solver_skips_cycles_but_recording_is_complete(vboard, layout_file, tmp_path, monkeypatch):
    layout = load_layout(layout_file)
    loc = Localizer(layout)
    real = loc.solve

    def slow(*a, **k):
        time.sleep(0.08)  # slower than the board's cycle: the solver falls behind
        return real(*a, **k)

    monkeypatch.setattr(loc, "solve", slow)
    pipe = Pipeline(loc, newest_only=True)
    rec = tmp_path / "slow.mlrec"
    with RecordingWriter(rec) as w:
        c = run_live(vboard.port, pipe, recorder=w, seconds=4.0, stats=quiet_stats(), log=lambda m: None)
    assert c["skipped"] > 0 and c["solved"] < c["alignment"]["cycles"]
    # Every cycle the live run aligned is in the recording, and the recording has no gap.
    dec, al = FrameDecoder(), CycleAligner()
    n = 0
    for _, chunk in iter_chunks(rec):
        n += sum(len(b) for b in al.push(dec.feed(chunk)))
    assert n == c["alignment"]["cycles"]
    assert al.counters["gap_cycles"] == c["alignment"]["gap_cycles"] == 0
    # the recording holds the bytes the live decoder saw: the same drops (a port opened mid-frame gives
    # one partial first frame, a COBS rejection, in both), and nothing else
    assert dec.rejections == c["rejections"]
    assert sum(dec.rejections.values()) <= 1


def test_layout_that_does_not_match_the_board(vboard, layout_file, tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text(layout_file.read_text().replace("id = 19\n", "id = 77\n"))
    code = main(
        [
            "run",
            "--port",
            vboard.port,
            "--layout",
            str(bad),
            "--seconds",
            "10",
            "--quiet",
            "--out",
            str(tmp_path / "p.csv"),
        ]
    )
    err = capsys.readouterr().err
    assert code == 1 and "does not match the layout" in err and "77" in err


class FakeDevice:
    """A pty whose far end is this test: it answers nothing, or writes what it is told."""

    def __init__(self):
        self.master, slave = pty.openpty()
        tty.setraw(slave)
        self.path = os.ttyname(slave)
        self._slave = slave
        self._stop = threading.Event()
        self._thread = None

    def stream(self, data: bytes, period: float = 0.01):
        def loop():
            while not self._stop.is_set():
                try:
                    os.write(self.master, data)
                except OSError:
                    return
                self._stop.wait(period)

        self._thread = threading.Thread(target=loop, daemon=True)
        self._thread.start()

    def close(self):
        self._stop.set()
        if self._thread:
            self._thread.join(2)
        os.close(self.master)
        os.close(self._slave)


@pytest.fixture
def fake():
    dev = FakeDevice()
    yield dev
    dev.close()


@pytest.mark.parametrize(
    ("stream", "period", "expect"),
    [
        pytest.param(
            b"hello, I am a GPS receiver $GPGGA,123519,4807.038,N\r\n",
            0.1,
            ("no HELLO from {port}", "magloc firmware"),
            id="not-a-board",
        ),
        pytest.param(
            P.frame(P._packb([2, P.HELLO, {"future": True}])),
            0.05,
            ("protocol major version 2", "this host knows 1"),
            id="unknown-protocol-version",
        ),
    ],
)
def test_a_port_without_a_board_we_know_exits_1_saying_why(fake, layout_file, tmp_path, capsys, stream, period, expect):
    fake.stream(stream, period=period)
    t0 = time.monotonic()
    argv = ["run", "--port", fake.path, "--layout", str(layout_file), "--hello-timeout", "2", "--quiet"]
    code = main([*argv, "--out", str(tmp_path / "p.csv")])
    err = capsys.readouterr().err
    assert code == 1 and time.monotonic() - t0 < 10
    for text in expect:
        assert text.format(port=fake.path) in err


def test_missing_port(layout_file, tmp_path, capsys):
    code = main(["run", "--port", str(tmp_path / "ttyNOPE"), "--layout", str(layout_file), "--quiet"])
    err = capsys.readouterr().err
    assert code == 1 and "cannot open serial port" in err and "ttyNOPE" in err


def test_background_live_and_from_a_recording(make_vboard, layout_file, tmp_path, capsys):
    import tomllib

    # No magnet, a static per-sensor field instead (Earth + offsets), nT in each sensor's axes.
    rng = np.random.default_rng(5)
    world = {str(i): [int(v) for v in rng.integers(-40000, 40000, 3)] for i in range(20)}
    vb = make_vboard("bg", layout_file, None, world={"fields": world})
    live, rec, from_rec = tmp_path / "live.toml", tmp_path / "bg.mlrec", tmp_path / "rec.toml"
    assert (
        main(
            [
                "calibrate",
                "background",
                "--layout",
                str(layout_file),
                "--port",
                vb.port,
                "--cycles",
                "40",
                "--out",
                str(live),
            ]
        )
        == 0
    )
    assert main(["record", "--port", vb.port, "--out", str(rec), "--seconds", "1.5", "--layout", str(layout_file)]) == 0
    assert (
        main(["calibrate", "background", "--layout", str(layout_file), "--recording", str(rec), "--out", str(from_rec)])
        == 0
    )
    capsys.readouterr()
    for path in (live, from_rec):
        doc = tomllib.loads(path.read_text())
        got = {s["id"]: np.array(s["field"]) for s in doc["sensor"]}
        for sid, want in world.items():
            # one count of quantization: 0.15 µT (x, y), 0.242 µT (z) at GAIN_SEL 7, RES 0
            np.testing.assert_allclose(got[int(sid)], np.array(want) / 1e3, atol=0.25)
    assert tomllib.loads(live.read_text())["frames"] == 40


def test_ctrl_c_prints_a_summary(vboard, layout_file, tmp_path):
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "magloc",
            "run",
            "--port",
            vboard.port,
            "--layout",
            str(layout_file),
            "--out",
            str(tmp_path / "p.csv"),
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline and (
            not (tmp_path / "p.csv").exists() or len((tmp_path / "p.csv").read_text().splitlines()) < 50
        ):
            time.sleep(0.2)
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=20)
    finally:
        proc.kill()
    assert proc.returncode == 0, err
    assert "summary:" in err and "cycles in" in err and "Traceback" not in err


def test_port_auto_finds_a_micropython_board_by_usb_id(monkeypatch):
    from serial.tools import list_ports_common

    from magloc.errors import DeviceError
    from magloc.live import serialport

    def port(dev, vid=None, pid=None):
        p = list_ports_common.ListPortInfo(dev)
        p.vid, p.pid = vid, pid
        return p

    monkeypatch.setattr(
        serialport.list_ports,
        "comports",
        lambda: [port("/dev/ttyS0"), port("/dev/ttyUSB0", 0x10C4, 0xEA60), port("/dev/ttyACM3", 0x2E8A, 0x0005)],
    )
    assert serialport.resolve_port("auto") == "/dev/ttyACM3"
    monkeypatch.setattr(serialport.list_ports, "comports", lambda: [port("/dev/ttyUSB0", 0x10C4, 0xEA60)])
    with pytest.raises(DeviceError, match=r"no MicroPython board.*ttyUSB0 \(10c4:ea60\)"):
        serialport.resolve_port("auto")


@pytest.mark.parametrize(("noise_ut", "warned"), [(None, False), (9.0, True)])
def test_run_warns_once_when_the_noise_disagrees_with_the_layout(
    make_vboard, layout_file, tmp_path, capsys, noise_ut, warned
):
    # The board's chips emulate the datasheet noise of the layout's OSR 0 / DIG_FILT 2 (3.0 µT X/Y, 4.6 µT Z)
    # or 9 µT on every axis; the layout claims the datasheet noise after its filter of 4 (1.5 / 2.3 µT).
    noise_nt = "datasheet" if noise_ut is None else int(noise_ut * 1000)
    vb = make_vboard(f"n{int(warned)}", layout_file, "static:0,0,40", noise_nt=noise_nt)
    out = tmp_path / "p.csv"
    code = main(
        ["run", "--port", vb.port, "--layout", str(layout_file), "--cycles", "1000", "--quiet", "--out", str(out)]
    )
    err = capsys.readouterr().err
    assert code == 0, err
    assert err.count("warning: the data's noise is") == int(warned), err
    if warned:
        # 9 µT raw, averaged over 4: 4.5 µT against the layout's 1.5 / 2.3 µT, a ratio of about 2.5
        ratio = float(re.search(r"noise is ([0-9.]+) ×", err).group(1))
        assert 2.0 < ratio < 3.2, err
        assert "too low" in err and "magloc calibrate background" in err


def test_each_wait_tracks_and_loses_nothing_and_only_spin_keeps_the_core_busy(vboard, layout_file, tmp_path):
    """``wait="spin"`` (``magloc run --wait spin``) tracks and records as sleeping does, but its thread
    never idles between frames: it uses a far larger share of the wall time than the sleeping loop.
    ``wait="hybrid"`` (the default of ``magloc run``) spins only where each next frame is due: it
    rehearses about every cycle, yet uses far less of the core than spinning."""
    layout = load_layout(layout_file)
    share = {}
    for wait in ("sleep", "hybrid", "spin"):
        pipe = Pipeline(Localizer(layout), newest_only=True)
        rec = tmp_path / f"{wait}.mlrec"
        with RecordingWriter(rec) as w:
            t0, c0 = time.monotonic(), time.thread_time()
            c = run_live(vboard.port, pipe, recorder=w, seconds=3.0, stats=quiet_stats(), log=lambda m: None, wait=wait)
            share[wait] = (time.thread_time() - c0) / (time.monotonic() - t0)
        # every cycle posed but the first few (the moving-average windows filling after the start)
        assert c["solved"] > 100 and c["converged"] >= c["solved"] - 5, wait
        dec, al = FrameDecoder(), CycleAligner()
        n = sum(sum(len(b) for b in al.push(dec.feed(chunk))) for _, chunk in iter_chunks(rec))
        assert n == c["alignment"]["cycles"] and al.counters["gap_cycles"] == 0, wait
        # spinning, the last frame is rehearsed every millisecond of the wait (magloc.live.rehearsal)
        want = {"sleep": c["rehearsals"] == 0, "spin": c["rehearsals"] > c["solved"]}
        # hybrid: rehearsed once the period is learned (8 cycles), where each next frame is due
        want["hybrid"] = c["rehearsals"] > 0.5 * c["solved"]
        assert want[wait], (wait, c["rehearsals"], c["solved"])
    assert share["spin"] > 2 * share["sleep"], share
    assert share["hybrid"] < 0.75 * share["spin"], share
    with pytest.raises(InputError, match="wait must be one of"):
        run_live(vboard.port, Pipeline(Localizer(layout)), seconds=1.0, stats=quiet_stats(), wait="busy")


def test_run_wait_spin_from_the_command_line(vboard, layout_file, tmp_path, capsys):
    out = tmp_path / "spin.csv"
    args = ["run", "--port", vboard.port, "--layout", str(layout_file), "--seconds", "3", "--quiet"]
    assert main([*args, "--wait", "spin", "--out", str(out)]) == 0
    rows = [r for r in out.read_text().splitlines()[2:] if r]  # after the header comment and the column names
    assert len(rows) > 100
    assert "latency (frame arrival to pose written)" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exc:  # argparse: a wait it does not know, before the port is opened
        main([*args, "--wait", "busy", "--out", str(tmp_path / "no.csv")])
    assert exc.value.code == 2
    assert "invalid choice: 'busy'" in capsys.readouterr().err
    assert not (tmp_path / "no.csv").exists()


@pytest.mark.skipif(
    not hasattr(os, "sched_setscheduler") or why_not_real_time() is not None,
    reason="this user may not raise a thread to real-time priority (root, or RLIMIT_RTPRIO)",
)
def test_run_at_real_time_priority_tracks_says_so_and_gives_the_priority_back(vboard, layout_file, tmp_path, capsys):
    """``magloc run --priority realtime``: the loop's thread under SCHED_FIFO for the run, said in the
    log and the summary; the command's thread is back at normal priority once it returns. Spinning at
    real-time priority (it naps in select rather than yielding) still rehearses and loses nothing."""
    out = tmp_path / "rt.csv"
    args = ["run", "--port", vboard.port, "--layout", str(layout_file), "--seconds", "3", "--quiet"]
    assert main([*args, "--priority", "realtime", "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert "magloc: priority: real-time (SCHED_FIFO 10)" in err
    assert re.search(r"latency \(frame arrival to pose written\): .*; the loop at real-time \(SCHED_FIFO 10\)", err)
    assert len([r for r in out.read_text().splitlines()[2:] if r]) > 100
    assert os.sched_getscheduler(0) == os.SCHED_OTHER
    # --priority auto with --wait spin: left normal (it holds its core already), and says so
    assert main([*args, "--wait", "spin", "--out", str(tmp_path / "spin.csv")]) == 0
    err = capsys.readouterr().err
    assert "priority: normal (--wait spin holds its core already" in err and "the loop at normal priority" in err

    layout = load_layout(layout_file)
    pipe = Pipeline(Localizer(layout), newest_only=True)
    rec = tmp_path / "rt-spin.mlrec"
    with RecordingWriter(rec) as w:
        c = run_live(
            vboard.port,
            pipe,
            recorder=w,
            seconds=3.0,
            stats=quiet_stats(),
            log=lambda m: None,
            wait="spin",
            priority="realtime",
        )
    assert c["priority"] == "real-time (SCHED_FIFO 10)"
    assert c["solved"] > 100 and c["rehearsals"] > c["solved"], (c["solved"], c["rehearsals"])
    dec, al = FrameDecoder(), CycleAligner()
    n = sum(sum(len(b) for b in al.push(dec.feed(chunk))) for _, chunk in iter_chunks(rec))
    assert n == c["alignment"]["cycles"] and al.counters["gap_cycles"] == 0
    assert os.sched_getscheduler(0) == os.SCHED_OTHER


def test_run_priority_that_it_does_not_know_is_refused_before_the_port_opens(layout_file, tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["run", "--port", "/dev/nonexistent-port", "--layout", str(layout_file), "--priority", "high"])
    assert exc.value.code == 2
    assert "invalid choice: 'high'" in capsys.readouterr().err
    with pytest.raises(InputError, match="priority must be one of"):
        run_live("/dev/nonexistent-port", Pipeline(Localizer(load_layout(layout_file))), seconds=1.0, priority="high")
