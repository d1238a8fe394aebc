"""Replay a recording (or raw capture) through the same pipeline as `magloc run`.

Gives the same poses as the live run that recorded it (cycles the live run skipped because its
solver fell behind are solved here too). --realtime paces the replay by the recorded host
timestamps; otherwise it runs as fast as it can and reports the rate. Units as in `magloc run`:
mm, unit axis, degrees, µT.
"""

from __future__ import annotations

import sys
import time

from magloc.cli.run import add_pipeline_arguments, build_localizer, build_sinks, close_sinks
from magloc.errors import InputError, ProtocolError
from magloc.live.loop import LiveStats, counts_text, format_summary
from magloc.live.pipeline import Pipeline
from magloc.live.sinks import pose_dict
from magloc.wire.recording import iter_chunks


def add_arguments(parser) -> None:
    parser.add_argument("file", metavar="FILE", help="recording (.mlrec) or raw serial capture")
    add_pipeline_arguments(parser)
    parser.add_argument("--realtime", action="store_true", help="pace by the recorded timestamps")


def replay(path, pipeline: Pipeline, sinks=(), realtime=False, stats=None, warn=None):
    """Feed a recording through ``pipeline``; return (poses, elapsed s)."""
    t0 = time.monotonic()
    first = None
    n = 0
    for t_ns, chunk in iter_chunks(path, report=warn):
        if realtime and t_ns is not None:
            if first is None:
                first = (t_ns, time.monotonic())
            delay = (t_ns - first[0]) * 1e-9 - (time.monotonic() - first[1])
            if delay > 0:
                time.sleep(delay)
        for rec in pipeline.feed(chunk, float("nan") if t_ns is None else t_ns * 1e-9):
            d = pose_dict(rec)
            for s in sinks:
                s.write(d)
            n += 1
        if stats is not None:
            stats.maybe_print(pipeline.counts())
    return n, time.monotonic() - t0


def run(args) -> int:
    _, localizer = build_localizer(args)
    sinks = build_sinks(args)
    pipeline = Pipeline(localizer, newest_only=False)
    stats = None if args.quiet else LiveStats()

    def warn(msg):
        print(f"magloc: warning: {msg}", file=sys.stderr)

    ok = False
    try:
        n, elapsed = replay(args.file, pipeline, sinks, args.realtime, stats, warn)
        ok = pipeline.counts()["alignment"]["cycles"] > 0 and pipeline.version_problem() is None
    finally:
        # The poses file replaces an existing one only if the replay worked (atomic rename).
        close_sinks(sinks, ok=ok)
    if stats is not None:
        stats.end_line()
    counts = pipeline.counts()
    print("magloc: " + format_summary(counts, elapsed), file=sys.stderr)
    problem = pipeline.version_problem()
    if problem:
        raise ProtocolError(f"{args.file}: {problem}")
    if counts["alignment"]["cycles"] == 0:
        raise InputError(
            f"{args.file}: no aligned cycle in it ({counts['decoder_bytes']} bytes; frames rejected: "
            f"{counts_text({k: v for k, v in counts['rejections'].items() if v})}; "
            f"DATA before any HELLO: {counts['alignment']['before_hello']})"
        )
    return 0
