"""Live latency and replay throughput of the host pipeline, on the virtual board.

1. Latency: a virtual board (`magloc vboard` in its own process: real firmware under the MicroPython
   unix port, emulated chips, behind a pty) runs the built-in 4×5 layout in real time at its full cycle rate
   (20 sensors, 400 kHz). The same loop as `magloc run` reads, decodes, aligns, tracks and writes each
   pose to a CSV file.
   Latency = from the read that delivered a frame's last byte to its pose being written. Printed:
   median and p99, and p99's ratio to the cycle period (goal: p99 < 20 % of the period).
2. Replay throughput: the recording made during (1) replayed through the same pipeline as fast as
   possible (`magloc replay`), in cycles per second and as a ratio to real time (the board's rate).

Usage: python benchmarks/pipeline.py [--seconds S]
"""

import argparse
import subprocess
import sys
import tempfile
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
                str(args.seconds + 30),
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


if __name__ == "__main__":
    main()
