"""Track the magnet live from a board: poses out as CSV or JSON lines, optional UDP and recording.

Reads the board's serial stream, checks that every frame is one whole, correctly ordered cycle,
and fits the magnet pose of each cycle in tracking mode (warm start from the previous pose, cold
start when the track is lost). A status line on stderr shows the cycle rate, losses by cause, the
latency and the last pose ± 1σ; Ctrl-C stops and prints a summary.

Units: poses in mm, unit axis (south→north), 1σ in mm and degrees, residual in µT. If the solver
falls behind, the newest cycle is solved and the skipped ones are counted; the recording
(--record) still keeps every byte. A lost port is reopened with backoff.
"""

from __future__ import annotations

import sys

from magloc.live.loop import LiveStats, format_summary, run_live
from magloc.live.sinks import PoseSink, UdpSink
from magloc.wire.recording import RecordingWriter


def add_pipeline_arguments(parser) -> None:
    """Options shared by run, replay and demo."""
    parser.add_argument("--layout", required=True, help="array layout TOML (sensor positions in mm)")
    parser.add_argument("--background", help="background TOML from `magloc calibrate background` (µT)")
    parser.add_argument("--calibration", help="calibration TOML from `magloc calibrate`")
    parser.add_argument(
        "--fit-background",
        action="store_true",
        help="also estimate a uniform background field per cycle (3 more unknowns)",
    )
    parser.add_argument("--out", default="-", help="poses file, or - for stdout (default)")
    parser.add_argument("--format", choices=("csv", "jsonl"), default="csv", help="poses format (default csv)")
    parser.add_argument(
        "--udp", metavar="HOST:PORT", help="also send each pose as a JSON datagram (host 127.0.0.1 if omitted)"
    )
    parser.add_argument("--quiet", action="store_true", help="no status line")


def add_arguments(parser) -> None:
    parser.add_argument("--port", required=True, help="serial device, or 'auto' to find a MicroPython board by USB id")
    add_pipeline_arguments(parser)
    parser.add_argument(
        "--record", metavar="FILE", help="also record every byte received (.mlrec, protocol/SPEC.md §8)"
    )
    parser.add_argument("--seconds", type=float, help="stop after this many seconds (default: until Ctrl-C)")
    parser.add_argument("--cycles", type=int, help="stop after this many aligned cycles")
    parser.add_argument(
        "--hello-timeout",
        type=float,
        default=5.0,
        help="give up if the board sends no HELLO within this many seconds (default 5)",
    )


def build_localizer(args):
    """Layout, background and calibration from the command line."""
    from magloc.layout import load_layout
    from magloc.live.pipeline import Localizer
    from magloc.localize.background import load_background
    from magloc.localize.calibration import load_calibration

    layout = load_layout(args.layout)
    bg = load_background(args.background, layout) if args.background else None
    cal = load_calibration(args.calibration, layout) if args.calibration else None
    return layout, Localizer(layout, background=bg, calibration=cal, fit_background=args.fit_background)


def build_sinks(args):
    sinks = [PoseSink(args.out, args.format)]
    if args.udp:
        sinks.append(UdpSink(args.udp))
    return sinks


def run(args) -> int:
    from magloc.live.pipeline import Pipeline

    layout, localizer = build_localizer(args)
    sinks = build_sinks(args)
    recorder = RecordingWriter(args.record, port=args.port, layout=args.layout) if args.record else None
    pipeline = Pipeline(
        localizer,
        newest_only=True,
        on_event=lambda c, a, t: print(f"magloc: board event {c} ({a}): {t}", file=sys.stderr),
    )
    stats = LiveStats(quiet=args.quiet)
    try:
        counts = run_live(
            args.port,
            pipeline,
            sinks=sinks,
            recorder=recorder,
            seconds=args.seconds,
            cycles=args.cycles,
            hello_timeout=args.hello_timeout,
            stats=stats,
        )
    finally:
        for s in sinks:
            s.close()
        if recorder is not None:
            recorder.close()
    print("magloc: " + format_summary(counts, counts["elapsed"], stats), file=sys.stderr)
    if recorder is not None:
        print(f"magloc: recorded {recorder.bytes} bytes to {args.record}", file=sys.stderr)
    return 0
