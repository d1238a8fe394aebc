"""Record a board's serial stream, every byte with its host receive time (.mlrec).

The recording (protocol/SPEC.md §8) can be decoded with `magloc decode`, replayed with
`magloc replay` (same pipeline, same poses as `magloc run`), or averaged into a background with
`magloc calibrate background --recording FILE`. Stops on Ctrl-C or after --seconds.
"""

from __future__ import annotations

import sys

from magloc.live.loop import record_live
from magloc.wire.recording import RecordingWriter


def add_arguments(parser) -> None:
    parser.add_argument("--port", required=True, help="serial device, or 'auto'")
    parser.add_argument("--out", required=True, help="recording file to create (.mlrec)")
    parser.add_argument("--seconds", type=float, help="stop after this many seconds (default: until Ctrl-C)")
    parser.add_argument("--layout", help="optional layout TOML: check the board's sensor map against it")
    parser.add_argument("--hello-timeout", type=float, default=5.0, help="fail if no HELLO comes within this (s)")


def run(args) -> int:
    ids = None
    if args.layout:
        from magloc.layout import load_layout

        ids = [int(i) for i in load_layout(args.layout).ids]
    with RecordingWriter(args.out, port=args.port, layout=args.layout) as rec:
        res = record_live(args.port, rec, seconds=args.seconds, expected_ids=ids, hello_timeout=args.hello_timeout)
    al = res["alignment"]
    print(
        f"magloc: recorded {res['bytes']} bytes ({res['cycles']} cycles, {al['gap_cycles']} lost, "
        f"{sum(res['rejections'].values())} bad frames) in {res['elapsed']:.1f} s to {args.out}",
        file=sys.stderr,
    )
    if al["map_mismatch"]:
        print("magloc: warning: the board's sensor map does not match the layout", file=sys.stderr)
    return 0
