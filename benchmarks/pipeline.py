"""Live latency and replay throughput of the host pipeline, on the virtual board.

1. Latency: a virtual board (`magloc vboard` in its own process: real firmware under the MicroPython
   unix port, emulated chips, behind a pty) runs the built-in 4×5 layout in real time at its full cycle rate
   (20 sensors, 400 kHz). The same loop as `magloc run` reads, decodes, aligns, tracks and writes each
   pose to a CSV file.
   Latency = from the read that delivered a frame's last byte to its pose being written. Printed:
   median and p99, and p99's ratio to the cycle period (goal: p99 < 20 % of the period).
2. Replay throughput: the recording made during (1) replayed through the same pipeline as fast as
   possible (`magloc replay`), in cycles per second and as a ratio to real time (the board's rate).
3. The live view's cost to the tracker (`--view`), same board, same loop, the modes taking turns
   three times for --view-seconds each: no view (the baseline); view served, no browser; a WebSocket
   client in another process that reads every frame (the server's share); a headless Chromium showing
   the page (rendering WebGL in software on the same cores); a stalled client (never reads).
   Printed: latency median and p99 of each, and their ratios to the baseline.

Usage: python benchmarks/pipeline.py [--seconds S] [--view-seconds S] [--rounds N]
"""

import argparse
import shutil
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "host" / "src"))

from magloc.device import flash as flashing  # noqa: E402
from magloc.live.loop import LiveStats, run_live  # noqa: E402
from magloc.live.pipeline import Localizer, Pipeline  # noqa: E402
from magloc.live.replay import replay  # noqa: E402
from magloc.live.sinks import PoseSink  # noqa: E402
from magloc.wire.recording import RecordingWriter  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=15.0, help="live run length (default 15)")
    ap.add_argument("--view-seconds", type=float, default=5.0, help="each view comparison run (default 5, x3)")
    ap.add_argument("--rounds", type=int, default=3, help="turns of the view comparison (default 3)")
    args = ap.parse_args(argv)
    layout = flashing.resolve_layout(None)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        # The board runs in its own process (`magloc vboard`), as a real board would be a separate
        # device: in this process its pty bridge thread would compete with the pipeline for the GIL.
        vb = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "magloc",
                "vboard",
                "--dir",
                str(tmp / "vb"),
                "--seconds",
                str(args.seconds + 5 * args.rounds * args.view_seconds + 120),
                "--steps",
                "20000",
                "--rate",
                "1000",
                "--axis",
                "tangent",
            ],
            stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL,
            text=True,
        )
        try:
            port = vb.stdout.readline().strip()
            if not port:
                sys.exit("the virtual board did not start")
            pipe = Pipeline(Localizer(layout), newest_only=True)
            t_us = []
            stats = LiveStats(quiet=True)
            sink = PoseSink(str(tmp / "poses.csv"))
            with RecordingWriter(tmp / "live.mlrec") as rec:
                counts = run_live(
                    port,
                    pipe,
                    sinks=[sink],
                    recorder=rec,
                    seconds=args.seconds,
                    stats=stats,
                    on_pose=lambda r, d: t_us.append(r.t_us),
                    log=lambda m: None,
                )
            sink.close()
            view_rows = view_cost(port, layout, tmp, args.view_seconds, args.rounds)
        finally:
            vb.terminate()
            vb.wait(10)
        lat = np.fromiter(stats.latency, float)
        period = float(np.median(np.diff(np.array(t_us)))) * 1e-6
        p50, p99 = np.median(lat), np.percentile(lat, 99)
        cyc = counts["alignment"]["cycles"]
        print(
            f"live: {cyc} cycles in {counts['elapsed']:.1f} s ({cyc / counts['elapsed']:.1f} Hz), cycle period "
            f"{period * 1e3:.2f} ms; solved {counts['solved']}, skipped {counts['skipped']}, "
            f"lost {counts['alignment']['gap_cycles']}"
        )
        print(
            f"latency frame arrival -> pose written: median {p50 * 1e3:.2f} ms, p99 {p99 * 1e3:.2f} ms "
            f"= {p99 / period:.1%} of the cycle period (goal < 20 %)"
        )
        pipe2 = Pipeline(Localizer(layout), newest_only=False)
        n, dt = replay(tmp / "live.mlrec", pipe2)
        board_rate = 1.0 / period
        print(
            f"replay: {n} cycles in {dt:.2f} s = {n / dt:,.0f} cycles/s, {n / dt / board_rate:.1f}x real time "
            f"(board {board_rate:.1f} Hz)"
        )
        base = view_rows[0]
        print("live view cost (latency frame arrival -> pose written, same board, one run after the other):")
        for name, p50, p99, note in view_rows:
            print(
                f"  {name:<34} median {p50 * 1e3:5.2f} ms ({p50 / base[1]:4.2f}x)  p99 {p99 * 1e3:5.2f} ms "
                f"({p99 / base[2]:4.2f}x){note}"
            )


def _live(port, layout, seconds, view=None):
    """One live run; returns (stats, pipeline). ``view`` a started ViewServer or None."""
    pipe = Pipeline(Localizer(layout), newest_only=True)
    if view is not None:
        pipe.tap = view.tap
    stats = LiveStats(quiet=True)
    run_live(port, pipe, seconds=seconds, stats=stats, log=lambda m: None)
    return stats, pipe


def _stalled_client(view) -> socket.socket:
    """A same-origin WebSocket client that completes the handshake and then never reads."""
    s = socket.create_connection(("127.0.0.1", view.port))
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    host = f"127.0.0.1:{view.port}"
    s.sendall(
        (
            f"GET /ws HTTP/1.1\r\nHost: {host}\r\nOrigin: http://{host}\r\nUpgrade: websocket\r\n"
            "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n"
        ).encode()
    )
    return s


_READER = """
import asyncio, json, sys, aiohttp
async def main(url):
    async with aiohttp.ClientSession() as s:
        async with s.ws_connect(url + "ws", headers={"Origin": url.rstrip("/")}) as ws:
            async for m in ws:
                json.loads(m.data)
asyncio.run(main(sys.argv[1]))
"""


def view_cost(port, layout, tmp, seconds, rounds=3):
    """Rows (name, p50 s, p99 s, note) for the live view comparison (see the module docstring, 3).

    The modes take turns, ``rounds`` times ``seconds`` each, so that a change in the machine's load
    (2 shared cores) falls on all of them alike; each mode's latencies are pooled over its rounds."""
    from magloc.view.server import ViewServer
    from magloc.view.slot import LatestSlot

    modes = (
        "no view",
        "served, no browser",
        "a client reading every frame",
        "Chromium showing the page",
        "stalled client",
    )
    lat = {m: [] for m in modes}
    notes = {m: [0, 0] for m in modes}  # frames built, frames sent
    chromium = shutil.which("chromium") or "/usr/bin/chromium"
    for r in range(rounds):
        for mode in modes:
            if mode == "no view":
                lat[mode] += list(_live(port, layout, seconds)[0].latency)
                continue
            if mode.startswith("Chromium") and not Path(chromium).exists():
                continue
            view = ViewServer(LatestSlot(), layout)
            view.start()
            proc = sock = None
            try:
                if mode.startswith("Chromium"):
                    proc = subprocess.Popen(
                        [
                            chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                            "--no-first-run", "--disable-background-networking", "--disable-component-update",
                            "--disable-sync", f"--user-data-dir={tmp / f'chromium{r}'}", view.url,
                        ],
                        stdout=subprocess.DEVNULL,
                        stderr=subprocess.DEVNULL,
                    )  # fmt: skip
                elif mode.startswith("a client"):
                    # Another process that reads and parses every frame: the server's side of a browser,
                    # without a browser's rendering on these same cores.
                    proc = subprocess.Popen([sys.executable, "-c", _READER, view.url], stdout=subprocess.DEVNULL)
                elif mode.startswith("stalled"):
                    sock = _stalled_client(view)
                deadline = time.monotonic() + 30
                while not view.clients and time.monotonic() < deadline:
                    time.sleep(0.1)
                time.sleep(0.5)
                lat[mode] += list(_live(port, layout, seconds, view)[0].latency)
                notes[mode][0] += view.frames_built
                notes[mode][1] += sum(c.sent for c in view.clients)
            finally:
                if proc is not None:
                    proc.terminate()
                    proc.wait(10)
                if sock is not None:
                    sock.close()
                view.stop()
    rows = []
    for mode in modes:
        if not lat[mode]:
            rows.append((mode, float("nan"), float("nan"), "  (skipped: no chromium)"))
            continue
        a = np.array(lat[mode])
        built, sent = notes[mode]
        note = f"  ({built} frames built, {sent} sent)" if mode != "no view" else ""
        rows.append((mode, float(np.median(a)), float(np.percentile(a, 99)), note))
    return rows


if __name__ == "__main__":
    main()
