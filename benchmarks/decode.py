"""Decoder throughput: 100,000 DATA frames of 20 sensors through the full host path.

Full path = split on delimiters, COBS decode, CRC-32, msgpack, schema check, cycle alignment and
the numpy (k, N, 3) µT arrays. Baseline = a bare loop of ``msgpack.unpackb`` over the same frame
bodies, measured in the same run. Goal (issue 2): ≥ 100,000 frames/s on one core, ratio ≤ 3×.

Usage: python benchmarks/decode.py [--frames N] [--chunk BYTES] [--repeat R]
"""

import argparse
import random
import struct
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "host" / "src"))

import msgpack  # noqa: E402

from magloc.wire import protocol as P  # noqa: E402
from magloc.wire.align import CycleAligner  # noqa: E402
from magloc.wire.framing import FrameDecoder  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "protocol" / "vectors"))
from generate import hello_info, sensor_map  # noqa: E402


def build(n_frames, n_sensors=20, seed=0):
    rng = random.Random(seed)
    sensors = sensor_map()[:n_sensors]
    bodies = []
    pool = [b"".join(struct.pack("<h", rng.randint(-3000, 3000)) for _ in range(3 * n_sensors)) for _ in range(64)]
    for seq in range(n_frames):
        bodies.append(P.encode_data(seq, (seq * 7100) % (1 << 30), 6800, 0, bytes(n_sensors), pool[seq % 64]))
    stream = P.frame(P.encode_hello(hello_info(sensors))) + b"".join(P.frame(b) for b in bodies)
    return bodies, stream


def full_path(stream, chunk):
    dec = FrameDecoder()
    al = CycleAligner()
    n = 0
    t0 = time.perf_counter()
    for i in range(0, len(stream), chunk):
        for batch in al.push(dec.feed(stream[i : i + chunk])):
            n += len(batch)
    dt = time.perf_counter() - t0
    return n, dt, dec, al


def bare_unpack(bodies):
    unpackb = msgpack.unpackb
    t0 = time.perf_counter()
    for b in bodies:
        unpackb(b)
    return time.perf_counter() - t0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=100_000)
    ap.add_argument("--chunk", type=int, default=4096, help="bytes per feed() call, like a serial read")
    ap.add_argument("--repeat", type=int, default=3, help="take the best of R runs of each")
    args = ap.parse_args(argv)
    bodies, stream = build(args.frames)
    best_full = best_bare = float("inf")
    for _ in range(args.repeat):  # interleaved, so both see the same machine load
        n, dt, dec, al = full_path(stream, args.chunk)
        assert n == args.frames and sum(dec.rejections.values()) == 0, (n, dec.rejections)
        best_full = min(best_full, dt)
        best_bare = min(best_bare, bare_unpack(bodies))
    print(f"stream: {args.frames} DATA frames x 20 sensors, {len(stream)} bytes, fed in {args.chunk}-byte chunks")
    print(
        f"full path (split+COBS+CRC+msgpack+schema+align+numpy): {args.frames / best_full:,.0f} frames/s "
        f"({best_full / args.frames * 1e6:.2f} us/frame)   goal >= 100,000 frames/s"
    )
    print(
        f"baseline bare msgpack.unpackb loop:                  {args.frames / best_bare:,.0f} frames/s "
        f"({best_bare / args.frames * 1e6:.2f} us/frame)"
    )
    print(f"ratio full/baseline: {best_full / best_bare:.2f}x   goal <= 3x")


if __name__ == "__main__":
    main()
