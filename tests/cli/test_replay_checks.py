"""Mismatches a replay or the view must name (issue 21, defects 3 and 8), on the virtual board's capture.

- a layout of another OSR or filter than the recording's HELLO: refused (it gave "converged" poses
  and only a noise warning; `flash --check` caught it);
- a layout of another pitch than the one the recording names in its header: named in a warning;
- `view REC --truth T.csv` with a truth on another time base: refused (it held the last row and
  plotted a 50 mm error);
- `view REC` on SIGTERM: the summary, as on Ctrl-C.
"""

from __future__ import annotations

import asyncio
import os
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from magloc.cli import main
from magloc.layout import dump_layout, load_layout
from magloc.tables import read_truth
from magloc.view.messages import TruthTrack
from magloc.wire.align import CycleAligner
from magloc.wire.framing import FrameDecoder
from magloc.wire.recording import RecordingWriter, iter_chunks

DATA = Path(__file__).resolve().parents[1] / "data"
CAPTURE = DATA / "circle_4x5.bin"  # a raw capture of the virtual board (filter 1, OSR 0 / DIG_FILT 2)
LAYOUT = DATA / "grid4x5.toml"


def cycle_timestamps(path) -> np.ndarray:
    """The recording's cycles' raw timestamps (µs, the board's clock), decoded and aligned only."""
    dec, al = FrameDecoder(), CycleAligner()
    return np.concatenate([b.t_us for _, chunk in iter_chunks(path) for b in al.push(dec.feed(chunk))])


def replay(*argv):
    return main(["replay", str(CAPTURE), "--quiet", *map(str, argv)])


def recording(path, layout):
    """The capture as a recording whose header names ``layout`` (as `run --record --layout` writes it)."""
    with RecordingWriter(path, layout=None if layout is None else str(layout)) as w:
        w.write(CAPTURE.read_bytes())
    return path


def variant(tmp_path, name, old, new):
    text = LAYOUT.read_text()
    assert old in text
    p = tmp_path / name
    p.write_text(text.replace(old, new))
    return p


@pytest.mark.parametrize(
    ("old", "new", "words"),
    [
        ("osr = 0", "osr = 1", "mlx osr: board 0, layout 1"),
        ("filter = 1", "filter = 4", "filter: board 1, layout 4"),
    ],
)
def test_a_layout_of_other_settings_is_refused(tmp_path, capsys, old, new, words):
    out = tmp_path / "p.csv"
    assert replay("--layout", variant(tmp_path, "other.toml", old, new), "--out", out) == 1
    err = capsys.readouterr().err
    assert "the recording's board ran other settings than" in err and words in err, err
    assert "magloc flash" in err and not out.exists()


def test_the_layout_it_was_made_with_passes(tmp_path, capsys):
    assert replay("--layout", LAYOUT, "--out", tmp_path / "p.csv") == 0
    assert "other settings" not in capsys.readouterr().err


def test_a_layout_of_another_pitch_is_named(tmp_path, capsys):
    rec = recording(tmp_path / "r.mlrec", LAYOUT)
    lay = load_layout(LAYOUT)
    other = tmp_path / "pitch25.toml"
    dump_layout(lay.replace(positions=lay.positions * 25 / 30), other)  # 25 mm instead of 30 mm
    assert main(["replay", str(rec), "--quiet", "--layout", str(other), "--out", str(tmp_path / "p.csv")]) == 0
    err = capsys.readouterr().err
    m = re.search(r"warning: .*r\.mlrec was recorded with (\S+), whose sensors sit up to ([\d.]+) mm from", err)
    assert m, err
    assert m.group(1) == str(LAYOUT) and float(m.group(2)) == pytest.approx(12.5, abs=0.01)
    assert f"--layout {LAYOUT}" in err
    # the recording's own layout: no warning
    assert main(["replay", str(rec), "--quiet", "--layout", str(LAYOUT), "--out", str(tmp_path / "q.csv")]) == 0
    assert "was recorded with" not in capsys.readouterr().err


def test_run_and_record_write_the_layout_by_absolute_path(tmp_path, monkeypatch):
    from magloc.cli.record import _layout_name
    from magloc.cli.run import layout_name

    monkeypatch.chdir(tmp_path)
    (tmp_path / "my.toml").write_text("")
    ns = type("A", (), {"layout": "my.toml"})
    assert layout_name(ns) == _layout_name(ns) == str(tmp_path / "my.toml")


def test_a_truth_on_the_recordings_clock_passes():
    from magloc.view.launch import check_truth_covers

    truth = read_truth(DATA / "circle_4x5_truth.csv")
    check_truth_covers(TruthTrack(truth.t, truth.position, truth.axis), cycle_timestamps(CAPTURE), "t.csv")


def test_view_refuses_a_truth_of_another_time_base(tmp_path):
    text = (DATA / "circle_4x5_truth.csv").read_text().splitlines()
    head = [r for r in text if r.startswith(("#", "t,"))]
    rows = [r.split(",") for r in text if r and r[0].isdigit()]
    shifted = [",".join([f"{float(r[0]) + 100:.6f}", *r[1:]]) for r in rows]  # another clock: 100 s later
    other = tmp_path / "other_truth.csv"
    other.write_text("\n".join(head + shifted) + "\n")
    # in a process of its own: a view that took the truth would wait for a page until killed
    cmd = [sys.executable, "-m", "magloc", "view", str(CAPTURE), "--layout", str(LAYOUT), "--truth", str(other)]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired as exc:
        raise AssertionError(f"the view took the truth and served it: {exc.stderr}") from None
    err = p.stderr
    assert p.returncode == 1, err
    assert "the truth covers t 100.00–" in err and "another time base" in err and "board's clock" in err
    assert "view:" not in err  # refused before the page was served


def test_view_of_a_recording_prints_its_summary_on_sigterm(tmp_path):
    pytest.importorskip("aiohttp")
    import aiohttp

    p = subprocess.Popen(
        [sys.executable, "-m", "magloc", "view", str(CAPTURE), "--layout", str(LAYOUT), "--quiet"],
        stderr=subprocess.PIPE,
        stdout=subprocess.DEVNULL,
        text=True,
        cwd=tmp_path,
    )
    lines: list[str] = []
    reader = threading.Thread(target=lambda: lines.extend(iter(p.stderr.readline, "")), daemon=True)
    reader.start()

    def wait_for(text, seconds):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline and p.poll() is None:
            if text in "".join(lines):
                return True
            time.sleep(0.05)
        return text in "".join(lines)

    async def page(url):  # a page connects: the replay runs, then the view holds its last frame
        async with aiohttp.ClientSession() as s, s.ws_connect(url + "ws", headers={"Origin": url[:-1]}) as ws:
            await ws.receive(timeout=10)
            await asyncio.get_running_loop().run_in_executor(None, wait_for, "the source ended", 30)

    try:
        assert wait_for("view: http", 30), "".join(lines)
        url = re.search(r"view: (http://\S+) ", "".join(lines)).group(1)
        asyncio.run(asyncio.wait_for(page(url), 60))
        assert "the source ended" in "".join(lines)
        p.send_signal(signal.SIGTERM)
        p.wait(timeout=20)
    finally:
        if p.poll() is None:
            os.kill(p.pid, signal.SIGKILL)
            p.wait()
        reader.join(5)
        p.stderr.close()
    err = "".join(lines)
    assert p.returncode == 0, err
    m = re.search(r"summary: (\d+) cycles", err)
    assert m and int(m.group(1)) == len(cycle_timestamps(CAPTURE)), err


def test_replay_interrupted_prints_its_summary_and_keeps_the_old_poses(tmp_path):
    out = tmp_path / "p.csv"
    out.write_text("old\n")
    p = subprocess.Popen(
        [sys.executable, "-m", "magloc", "replay", str(CAPTURE), "--layout", str(LAYOUT), "--realtime"]
        + ["--quiet", "--out", str(out)],
        stderr=subprocess.PIPE,
        text=True,
        env=dict(os.environ, PYTHONFAULTHANDLER="1"),  # a hang below: SIGABRT prints where each thread is
    )
    try:
        line = p.stderr.readline()  # the noise check's warning comes after 100 converged cycles (~1 s)
        assert "warning" in line, line
        p.send_signal(signal.SIGTERM)
        try:
            _, err = p.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            p.send_signal(signal.SIGABRT)
            _, err = p.communicate(timeout=20)
            raise AssertionError(f"replay did not end within 20 s of SIGTERM; where it was:\n{err[-6000:]}") from None
    finally:
        if p.poll() is None:
            p.kill()
            p.communicate()
    assert p.returncode == 130
    assert "summary:" in err and "interrupted after" in err and f"{out} not written" in err
    assert out.read_text() == "old\n"
    n = int(re.search(r"summary: (\d+) cycles", err).group(1))
    assert 0 < n < len(cycle_timestamps(CAPTURE)) and np.isfinite(n)
