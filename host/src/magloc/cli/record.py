"""Record a board's serial stream, every byte with its host receive time (.mlrec).

The recording (protocol/SPEC.md §8) can be decoded with `magloc decode`, replayed with
`magloc replay` (same pipeline, same poses as `magloc run`), or averaged into a background with
`magloc calibrate background --recording FILE`. Stops on Ctrl-C, SIGTERM or after --seconds.
"""

from __future__ import annotations

import sys

from magloc.atomicio import check_new
from magloc.live.loop import record_live, stop_on_signals
from magloc.validate import positive_seconds
from magloc.wire.recording import RecordingWriter


def add_arguments(parser) -> None:
    parser.add_argument("--port", required=True, help="serial device, or 'auto'")
    parser.add_argument("--out", required=True, help="recording file to create (.mlrec); an existing one is refused")
    parser.add_argument("--force", action="store_true", help="overwrite an existing --out")
    parser.add_argument(
        "--seconds", type=positive_seconds, help="stop after this many seconds, wall clock (default: until Ctrl-C)"
    )
    parser.add_argument(
        "--layout",
        help="layout TOML: check the board's sensor map against it (default: the built-in 4x5 grid; "
        "--layout none: no check)",
    )
    parser.add_argument(
        "--hello-timeout", type=positive_seconds, default=5.0, help="fail if no HELLO comes within this (s)"
    )


def _layout_name(args) -> str | None:
    """The layout for the recording's header (absolute, so a replay from elsewhere can check it)."""
    from pathlib import Path

    return str(Path(args.layout).resolve()) if args.layout not in (None, "none") else args.layout


def run(args) -> int:
    from magloc.device.flash import resolve_layout

    ids = None
    if args.layout != "none":
        ids = [int(i) for i in resolve_layout(args.layout).ids]
    check_new(args.out, args.force, "recording")
    opened = []

    def open_recorder():
        # Created once the port opened and the board's HELLO came: a wrong port or a silent board
        # leaves an existing file alone (the bytes before the HELLO are held and recorded too).
        opened.append(RecordingWriter(args.out, port=args.port, layout=_layout_name(args), force=args.force))
        return opened[0]

    try:
        with stop_on_signals() as stop:
            res = record_live(
                args.port,
                open_recorder=open_recorder,
                seconds=args.seconds,
                expected_ids=ids,
                hello_timeout=args.hello_timeout,
                stop=stop,
            )
    finally:
        for rec in opened:
            rec.close()
    al = res["alignment"]
    if res["stopped_by"] is not None:
        print(f"magloc: {res['stopped_by']}", file=sys.stderr)
    written = opened[0].bytes if opened else 0
    print(
        f"magloc: recorded {written} bytes ({res['cycles']} cycles, {al['gap_cycles']} lost, "
        f"{sum(res['rejections'].values())} bad frames) in {res['elapsed']:.1f} s to {args.out}",
        file=sys.stderr,
    )
    if al["map_mismatch"]:
        print("magloc: warning: the board's sensor map does not match the layout", file=sys.stderr)
    return 1 if res["stopped_by"] is not None else 0
