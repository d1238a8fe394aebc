"""Memory and speed of `magloc solve --mode track` reading samples in blocks (issue 10).

The baseline is the whole-file path the CLI used before: the same command with --chunk-rows larger than
the file, so the whole CSV is parsed at once, all poses are held, then written (what `read_samples`,
`solve(mode="track")`, `write_poses` did), with the same modules loaded. Each run is its own
subprocess; its peak RSS is the child's `ru_maxrss` (os.wait4). The streaming CLI runs on a large
file (--rows) and, side by side with the whole-file path, on a smaller one (--small, the first rows of
the same file); the ratios compare the two paths on the same rows. The samples come from `magloc
simulate` (a 30 mm circle 40 mm above the 4×5 grid).

Usage: python benchmarks/solve_stream.py [--rows 20000] [--small 10000] [--chunk-rows 1000]
(200k rows, the size in the issue, takes ~8 min on this loaded 2-core machine: --rows 200000.)
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "host" / "src"
LAYOUT = SRC / "magloc" / "data" / "grid4x5.toml"


def _measure(cmd) -> tuple[float, float]:
    """(seconds, peak RSS in MB) of one child process; a failure stops the benchmark."""
    env = dict(os.environ, PYTHONPATH=str(SRC))
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    err = proc.stderr.read()
    _, status, usage = os.wait4(proc.pid, 0)
    dt = time.perf_counter() - t0
    if status != 0:
        sys.exit(f"failed: {' '.join(map(str, cmd))}\n{err.decode()}")
    return dt, usage.ru_maxrss / 1024  # Linux: kB


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rows", type=int, default=20000, help="rows of the large file (streaming only)")
    ap.add_argument("--small", type=int, default=10000, help="rows solved by both paths, side by side")
    ap.add_argument("--chunk-rows", type=int, default=1000)
    a = ap.parse_args()
    py = sys.executable
    with tempfile.TemporaryDirectory(prefix="magloc-stream-") as d:
        big, small = Path(d) / "big.csv", Path(d) / "small.csv"
        gen = [py, "-m", "magloc", "simulate", "--layout", LAYOUT, "--path", "circle:0,0,40:30"]
        _measure([*gen, "--steps", str(a.rows), "--seed", "1", "--out", big, "--truth", Path(d) / "t.csv"])
        lines = big.read_text().splitlines(keepends=True)
        small.write_text("".join(lines[: 2 + a.small]))  # the comment, the header, then rows

        def solve(path, n, chunk):
            cmd = [py, "-m", "magloc", "solve", "--layout", LAYOUT, "--samples", path, "--mode", "track"]
            out = Path(d) / f"p{chunk}.csv"
            dt, rss = _measure([*cmd, "--chunk-rows", str(chunk), "--no-progress", "--out", out])
            return n / dt, rss

        def stream(path, n):
            return solve(path, n, a.chunk_rows)

        def whole(path, n):
            return solve(path, n, n + 1)

        rows = []
        rate_s, rss_s = stream(small, a.small)
        rate_w, rss_w = whole(small, a.small)
        same = (Path(d) / f"p{a.chunk_rows}.csv").read_bytes() == (Path(d) / f"p{a.small + 1}.csv").read_bytes()
        rows.append(("stream", a.small, rate_s, rss_s))
        rows.append(("whole file", a.small, rate_w, rss_w))
        rate_b, rss_b = stream(big, a.rows)
        rows.append(("stream", a.rows, rate_b, rss_b))
    print(f"magloc solve --mode track, grid4x5, --chunk-rows {a.chunk_rows}; {os.cpu_count()} cores, shared")
    print(f"{'path':<11} {'rows':>7} {'rows/s':>8} {'peak RSS MB':>12}")
    for name, n, rate, rss in rows:
        print(f"{name:<11} {n:>7} {rate:>8.0f} {rss:>12.1f}")
    print(f"on {a.small} rows: whole/stream peak RSS {rss_w / rss_s:.2f}x, stream/whole rows/s {rate_s / rate_w:.2f}x")
    print(f"stream {a.rows} rows vs {a.small}: peak RSS {rss_b / rss_s:.2f}x for {a.rows / a.small:.0f}x the rows")
    print(f"poses identical on {a.small} rows: {same}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
