"""Watch a board or a recording live in the browser: the array, the magnet, its 1σ and the status.

SOURCE is a serial port ('auto' finds a board; a virtual board's DIR/ttyVB0 brings its truth along) or
a recording (.mlrec or raw capture), replayed in real time once a page connects, its last frame held
until Ctrl-C. The same as `magloc run --view` / `magloc replay --view` with the poses discarded
(give --out to keep them). The page is served on 127.0.0.1 only unless --host says otherwise, needs no
network (its scripts ship in the package), and is read-only. Units on the page: mm, µT, degrees.
"""

from __future__ import annotations

from pathlib import Path

from magloc.cli import replay as replay_cmd
from magloc.cli import run as run_cmd


def add_arguments(parser) -> None:
    parser.add_argument("source", metavar="SOURCE", help="serial port, 'auto', or a recording file")
    run_cmd.add_pipeline_arguments(parser)
    parser.add_argument("--seconds", type=float, help="live source: stop after this many seconds")
    parser.set_defaults(out=None, view=True)  # no poses file unless --out


def run(args) -> int:
    if Path(args.source).is_file():
        args.file, args.realtime = args.source, True
        return replay_cmd.run(args)
    args.port, args.record, args.cycles, args.hello_timeout, args.force = args.source, None, None, 5.0, False
    return run_cmd.run(args)
