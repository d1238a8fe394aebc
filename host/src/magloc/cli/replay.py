"""Replay a recording (or raw capture) through the same pipeline as `magloc run`.

Gives the same poses as the live run that recorded it (cycles the live run skipped because its
solver fell behind are solved here too). --realtime paces the replay by the recorded host
timestamps; otherwise it runs as fast as it can and reports the rate. Units as in `magloc run`:
mm, unit axis, degrees, µT.
"""

from __future__ import annotations

import sys

from magloc.cli.run import add_pipeline_arguments, build_localizer, build_sinks, close_sinks, say, warn_noise
from magloc.errors import InputError, ProtocolError
from magloc.live.loop import LiveStats, counts_text, format_summary
from magloc.live.pipeline import Pipeline
from magloc.live.replay import replay
from magloc.view.attach import hold, start_view, truth_from_args
from magloc.wire import protocol as P


def add_arguments(parser) -> None:
    parser.add_argument("file", metavar="FILE", help="recording (.mlrec) or raw serial capture")
    add_pipeline_arguments(parser)
    parser.add_argument(
        "--realtime", action="store_true", help="pace by the recorded timestamps (always so with --view)"
    )


def run(args) -> int:
    layout, localizer = build_localizer(args)
    sinks = build_sinks(args)
    pipeline = Pipeline(
        localizer,
        newest_only=False,
        on_warning=warn_noise,
        on_event=(lambda c, a, t: say(P.event_text(c, a, t))) if args.verbose else None,
        on_chips=say if args.verbose else None,
        verbose=args.verbose,
        source="the recording's board",
    )
    stats = None if args.quiet else LiveStats()

    def warn(msg):
        print(f"magloc: warning: {msg}", file=sys.stderr)

    view = start_view(args, pipeline, layout, truth=truth_from_args(args), title=f"magloc replay {args.file}")
    ok = False
    try:
        if view is not None:
            # Start when a page is there to watch (a replay can be over in a few seconds).
            print("magloc: view: the replay starts (in real time) when a page connects", file=sys.stderr)
            while not view.connected.wait(0.2):
                pass
        n, elapsed = replay(args.file, pipeline, sinks, args.realtime or view is not None, stats, warn)
        ok = pipeline.counts()["alignment"]["cycles"] > 0 and pipeline.version_problem() is None
        hold(view)
    finally:
        # The poses file replaces an existing one only if the replay worked (atomic rename).
        close_sinks(sinks, ok=ok)
        if view is not None:
            view.stop()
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
