"""End to end: the virtual board on a real pty, pyserial, real mpremote, `magloc flash` and `magloc vboard`."""

from __future__ import annotations

import json
import os
import pty
import re
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from magloc.device import flash as flashing
from magloc.device.firmware import find_tool, firmware_dir
from magloc.errors import DeviceError, InputError
from magloc.layout import load_layout
from magloc.wire import protocol as P
from magloc.wire.align import CycleAligner

BOOT = P.EV_BOOT


def _types(frames):
    return [f[1] for f in frames]


def _hello_and_cycles(frames, n):
    return any(f[1] == P.HELLO for f in frames) and sum(f[1] == P.DATA for f in frames) >= n


def _after_boot(frames):
    """The frames from the last BOOT event on (empty if there is none)."""
    starts = [i for i, f in enumerate(frames) if f[1] == P.EVENT and f[2] == BOOT]
    return frames[starts[-1] :] if starts else []


def _repl(io):
    """Stop the firmware (SPEC §4 REPL) and wait for its ACK."""
    io.send(P.REPL, 0x0101)
    io.read_until(lambda fr: any(f[1] == P.ACK and f[2] == P.REPL for f in fr), 5)
    time.sleep(0.2)


def _mpremote(port, *args, timeout=30):
    return subprocess.run(
        [sys.executable, "-m", "mpremote", "connect", port, "resume", *args],
        capture_output=True,
        text=True,
        timeout=timeout,
    )


# -- the virtual board ----------------------------------------------------------------------------


def test_stream_boot_hello_cycles_and_fields_match_the_path(vboard, serial_io, layout_file):
    layout = load_layout(layout_file)
    assert os.path.islink(vboard.port) and os.readlink(vboard.port).startswith("/dev/pts/")
    io = serial_io(vboard.port)
    vboard.reboot()  # the client is connected: see this boot from its first byte
    frames = io.read_until(lambda fr: _hello_and_cycles(fr, 12), 15)
    accepted = [f for f in frames if f[1] in (P.EVENT, P.HELLO, P.DATA)]
    assert accepted[0][1] == P.EVENT and accepted[0][2] == BOOT
    k = next(i for i, f in enumerate(accepted) if f[1] == P.HELLO)
    assert all(f[1] == P.EVENT for f in accepted[:k])  # BOOT, then the start-up SCAN
    hello = accepted[k][2]
    cfg = flashing.firmware_config(layout)
    assert hello["sensors"] == [[s["id"], s["mux"], s["channel"], s["address"]] for s in cfg["sensors"]]
    assert flashing.hello_differences(hello, cfg) == []
    assert hello["board"] == vboard.board_id
    aligner = CycleAligner(expected_ids=layout.ids)
    batches = aligner.push(frames)
    cycles = [c for b in batches for c in b]
    t_us = np.concatenate([b.t_us for b in batches])
    assert len(cycles) >= 12 and aligner.counters["gaps"] == 0 and aligner.counters["map_mismatch"] == 0
    assert [c.seq for c in cycles] == list(range(len(cycles)))  # seq from 0 after boot, no gap
    # fields: the µT of the first cycles equal the path's sensor fields at the truth step (within LSBs)
    lsb = np.array([hello["lsb_ut"][0]] * 2 + [hello["lsb_ut"][1]])
    scan = [s[0] for s in hello["sensors"]]
    idx = np.argsort(scan)  # scan order -> id order
    worst = 0.0
    for c, t in zip(cycles[1:10], t_us[1:10]):
        k = vboard.step_at(int(t))
        errs = []
        for kk in (k, min(k + 1, vboard.n_steps - 1)):  # the sensors convert a few ms after t_us
            want_ut = vboard.fields_nt[kk][idx] / 1000.0
            errs.append(np.max(np.abs(c.field_ut - want_ut) / lsb))
        worst = max(worst, min(errs))
        assert c.valid.all()
    assert worst <= 3.0, f"field off the path by {worst:.1f} LSB"
    # the truth: CSV and truth_at agree with the path
    pos, axis = vboard.truth_at(int(t_us[5]))
    k = vboard.step_at(int(t_us[5]))
    rows = np.loadtxt(vboard.truth_path, delimiter=",", skiprows=2)
    assert rows.shape == (vboard.n_steps, 7)
    assert np.allclose(rows[k, 1:4], pos * 1e3, atol=1e-4) and np.allclose(rows[k, 4:], axis, atol=1e-6)
    assert rows[k, 0] == pytest.approx(k * vboard.dt_us * 1e-6)
    assert np.hypot(pos[0], pos[1]) == pytest.approx(0.030) and pos[2] == pytest.approx(0.040)


def test_mpremote_exec_and_fs_cp(vboard, serial_io, tmp_path):
    io = serial_io(vboard.port)
    _repl(io)
    io.close()
    r = _mpremote(vboard.port, "exec", "print(1+1)")
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "2"
    src = tmp_path / "hello.txt"
    src.write_text("from the host\n")
    r = _mpremote(vboard.port, "fs", "cp", str(src), ":hello.txt")
    assert r.returncode == 0, r.stderr
    assert (vboard.board_dir / "hello.txt").read_text() == "from the host\n"
    r = _mpremote(vboard.port, "exec", "print(open('hello.txt').read().strip())")
    assert r.stdout.strip() == "from the host"


def test_reboot_and_unplug_keep_the_port_path(vboard, serial_io):
    port = vboard.port
    io = serial_io(port)
    io.read_until(lambda fr: sum(f[1] == P.DATA for f in fr) >= 3, 10)
    boots = vboard.boots
    vboard.reboot()
    assert vboard.boots == boots + 1 and vboard.port == port
    fr = io.read_until(lambda fr: _hello_and_cycles(_after_boot(fr), 2), 10)
    # What the old boot had sent before it was killed may still be in the port's buffers and comes
    # first (a real CDC port delivers it too); the new boot's stream starts at its BOOT event.
    new = _after_boot(fr)
    assert new and _types(new).index(P.HELLO) < _types(new).index(P.DATA)
    data = [f for f in new if f[1] == P.DATA]
    assert [f[2] for f in data[:2]] == [0, 1]  # seq restarts, and no frame of the new boot was lost
    # unplug: the link disappears, the open client fails like on a pulled cable, then it comes back
    old_target = os.readlink(port)
    vboard.unplug(1.0)
    assert not os.path.exists(port) and not vboard.plugged
    import serial

    def read_for(seconds):
        t_end = time.monotonic() + seconds
        while time.monotonic() < t_end:
            io.ser.read(100)

    with pytest.raises((serial.SerialException, OSError)):
        read_for(3)
    vboard.wait_plugged(5)
    assert os.path.islink(port) and vboard.port == port and os.readlink(port).startswith("/dev/pts/")
    assert old_target.startswith("/dev/pts/")  # (the kernel may reuse the pts number)
    vboard.wait_running(boots + 2, 10)  # a USB-powered board boots again when plugged in
    io2 = serial_io(port)
    io2.send(P.INFO, 0x0102)
    fr = io2.read_until(lambda fr: _hello_and_cycles(fr, 2), 10)
    assert [f for f in fr if f[1] == P.DATA][-1][2] < 100  # a fresh boot: seq near 0


# -- magloc flash -------------------------------------------------------------------------------


def test_flash_then_mpy_then_check(vboard, magloc_cli, layout_file, tmp_path):
    boots = vboard.boots
    t0 = time.monotonic()
    r = magloc_cli("flash", "--port", vboard.port, "--layout", layout_file, "--timeout", "8")
    assert r.returncode == 0, r.stderr
    assert "matches the layout" in r.stdout and "config.json" in r.stdout
    assert vboard.boots == boots + 1  # the reset rebooted the board
    cfg = json.loads((vboard.board_dir / "config.json").read_text())
    assert cfg == json.loads(flashing.config_json(flashing.firmware_config(load_layout(layout_file))))
    assert time.monotonic() - t0 < 30
    # --mpy: the board's .mpy version matches .venv's mpy-cross; .py modules give way to .mpy
    r = magloc_cli("flash", "--port", vboard.port, "--layout", layout_file, "--mpy", "--timeout", "8")
    assert r.returncode == 0, r.stderr
    names = {p.name for p in vboard.board_dir.iterdir()}
    for m in ("app", "wire", "config", "scanner", "mlx90393", "tca9548a", "port"):
        assert f"{m}.mpy" in names and f"{m}.py" not in names
    assert {"main.py", "boot.py", "config.json"} <= names
    assert "v6." in r.stderr and "matches the layout" in r.stdout
    # a different layout: --check names the differences, exit 1
    other = tmp_path / "other.toml"
    text = layout_file.read_text().replace("dig_filt = 2", "dig_filt = 5")
    text = text.replace("id = 19\n", "id = 42\n")
    other.write_text(text)
    r = magloc_cli("flash", "--port", vboard.port, "--layout", other, "--check", "--timeout", "8")
    assert r.returncode == 1
    assert "does not match the layout" in r.stderr
    assert "[19]" in r.stderr and "[42]" in r.stderr and "dig_filt: board 2, layout 5" in r.stderr


def test_flash_mpy_version_mismatch_is_named(vboard, monkeypatch, layout_file):
    monkeypatch.setattr(flashing, "mpy_cross_version", lambda exe: (5, 0))
    with pytest.raises(DeviceError) as exc:
        flashing.flash(vboard.port, layout_file, mpy=True, timeout=8)
    msg = str(exc.value)
    assert "mpy version mismatch" in msg and "v6.3" in msg and "v5.0" in msg and vboard.port in msg


def test_flash_missing_port(magloc_cli, tmp_path):
    r = magloc_cli("flash", "--port", tmp_path / "ttyNOPE", "--timeout", "2")
    assert r.returncode == 1
    assert "magloc: no such serial port" in r.stderr and "ttyNOPE" in r.stderr


def test_flash_pty_with_nothing_behind_it(magloc_cli):
    master, slave = pty.openpty()
    try:
        t0 = time.monotonic()
        r = magloc_cli("flash", "--port", os.ttyname(slave), "--timeout", "2", timeout=30)
        elapsed = time.monotonic() - t0
    finally:
        os.close(master)
        os.close(slave)
    assert r.returncode == 1
    assert "does not answer" in r.stderr
    assert elapsed < 12


def test_flash_port_that_is_not_a_board(magloc_cli):
    """Something answers, but not a MicroPython REPL."""
    master, slave = pty.openpty()
    stop = threading.Event()

    def chatter():
        os.set_blocking(master, False)
        while not stop.is_set():
            try:
                if os.read(master, 4096):
                    os.write(master, b"AT OK\r\n")
            except (BlockingIOError, OSError):
                time.sleep(0.02)

    t = threading.Thread(target=chatter, daemon=True)
    t.start()
    try:
        r = magloc_cli("flash", "--port", os.ttyname(slave), "--timeout", "2", timeout=30)
    finally:
        stop.set()
        t.join(2)
        os.close(master)
        os.close(slave)
    assert r.returncode == 1
    assert "is not a MicroPython board" in r.stderr and "AT OK" in r.stderr


# -- config generation --------------------------------------------------------------------------


def test_generated_config_passes_the_firmware_schema(layout_file, tmp_path):
    layout = load_layout(layout_file)
    cfg = flashing.firmware_config(layout)
    full = flashing.validate_config(cfg)  # firmware/config.py validate
    assert [s[0] for s in full["sensors"]] == list(range(20)) and full["muxes"] == [0x70]
    assert full["mlx"]["dig_filt"] == 2 and full["mlx"]["res"] == [0, 0, 0]
    # the same file through the real MicroPython (the board's json + config.py)
    (tmp_path / "config.json").write_text(flashing.config_json(cfg))
    code = (
        "import sys; sys.path.insert(0, %r); import config; c = config.load('config.json'); "
        "print(len(c['sensors']), c['mlx']['dig_filt'])" % str(firmware_dir())
    )
    mp = find_tool("micropython")
    if mp:
        r = subprocess.run(
            [mp, "-X", "heapsize=320k", "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=30
        )
        assert r.stdout.split() == ["20", "2"], r.stderr
    # wiring missing on one sensor -> the error names it
    bad = tmp_path / "bad.toml"
    text, n = re.subn(r"(\nid = 7\n(?:[^\[].*\n)*?)address = 0x0F\n", r"\1", layout_file.read_text(), count=1)
    assert n == 1
    bad.write_text(text)
    with pytest.raises(InputError, match="sensor id 7 has no wiring"):
        flashing.firmware_config(load_layout(bad))


def test_hello_differences_and_mismatch_error():
    cfg = {
        "sensors": [
            {"id": 0, "mux": 0x70, "channel": 0, "address": 12},
            {"id": 1, "mux": 0x70, "channel": 1, "address": 12},
        ],
        "muxes": [0x70],
        "mlx": {"gain_sel": 7},
        "filter": 1,
        "period_us": 0,
    }
    hello = {
        "sensors": [[0, 0x70, 0, 12], [1, 0x70, 2, 12]],
        "mlx": {"gain_sel": 5, "res": [0, 0, 0], "osr": 0, "dig_filt": 2, "osr2": 0, "burst": False},
        "filter": 4,
        "period_us": 0,
    }
    d = flashing.hello_differences(hello, cfg)
    assert "id 1: board mux 0x70 ch 2 addr 0x0c, layout mux 0x70 ch 1 addr 0x0c" in d
    assert "mlx gain_sel: board 5, layout 7" in d and "filter: board 4, layout 1" in d


# -- magloc vboard ----------------------------------------------------------------------------


def test_cli_vboard_prints_the_port_and_streams(tmp_path, serial_io):
    d = tmp_path / "cli"
    p = subprocess.Popen(
        [sys.executable, "-m", "magloc", "vboard", "--dir", str(d), "--seconds", "20", "--noise", "0"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        line = p.stdout.readline().strip()
        assert line == str(d / "ttyVB0")
        io = serial_io(line)
        io.send(P.INFO, 0x0102)
        fr = io.read_until(lambda fr: _hello_and_cycles(fr, 3), 10)
        assert len([f for f in fr if f[1] == P.HELLO][0][2]["sensors"]) == 20
        assert (d / "truth.csv").exists() and (d / "fs" / "main.py").exists()
        io.close()
    finally:
        p.send_signal(2)  # Ctrl-C
        try:
            _, err = p.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            p.kill()
            _, err = p.communicate()
    assert p.returncode == 0, err
    assert "truth in" in err and "stopped" in err
    assert not os.path.exists(d / "ttyVB0")


def test_the_vboard_mpremote_hint_works_as_printed(tmp_path):
    """The two commands `magloc vboard` suggests, run literally (real mpremote): the first leaves the
    board at the REPL, the second executes code there (it printed a binary dump and failed before)."""
    import re
    import shlex

    d = tmp_path / "hint"
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}")
    p = subprocess.Popen(
        [sys.executable, "-m", "magloc", "vboard", "--dir", str(d), "--seconds", "60", "--noise", "0"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    try:
        port = p.stdout.readline().strip()
        hint = ""
        while "mpremote connect" not in hint:
            hint = p.stderr.readline()
            assert hint, "vboard exited without its hint"
        commands = re.findall(r"`([^`]+)`", hint)
        flash_cmd = next(c for c in commands if c.startswith("magloc flash"))
        mp_cmd = next(c for c in commands if c.startswith("mpremote"))
        assert port in flash_cmd and port in mp_cmd
        r1 = subprocess.run(shlex.split(flash_cmd), capture_output=True, text=True, timeout=120, env=env)
        assert r1.returncode == 0, r1.stderr
        r2 = subprocess.run(shlex.split(mp_cmd), capture_output=True, text=True, timeout=60, env=env)
        assert r2.returncode == 0 and r2.stdout.strip() == "1", (r2.stdout[-300:], r2.stderr[-300:])
    finally:
        p.send_signal(2)
        try:
            p.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            p.kill()
            p.communicate()
