"""Copy the firmware and a layout's config.json to a board with mpremote, reset it, check its HELLO.

Steps: config.json is generated from the layout (its [array] table and each sensor's mux, channel and
address; scan order = by mux, channel, address); the board is stopped with the REPL command (SPEC §4)
and its raw REPL is checked; with --mpy the firmware is compiled by mpy-cross for the board's
sys.implementation._mpy (a version mismatch is an error); mpremote copies the files (`connect P resume
fs cp ...`) and resets the board (machine.reset(), or sys.exit() on the unix port / virtual board);
then the port is reopened, INFO is sent and the HELLO must match the layout (sensor map in scan order,
MLX90393 settings, filter, period). Progress goes to stderr, the summary to stdout.

Works on real boards and on `magloc vboard`'s port. Exit status 1 with `magloc: <reason>` on a missing
port, a board that does not answer, a port that is not a MicroPython board or not running magloc
firmware after the reset, an mpy version mismatch, or a HELLO that does not match the layout.

With --stay the firmware is stopped again after the check and the board is left at the REPL, so
that `mpremote connect P resume ...` works (while the firmware streams, mpremote cannot get a raw REPL).
"""

from __future__ import annotations

import sys

from magloc.device import flash as flashing


def add_arguments(parser) -> None:
    parser.add_argument(
        "--port",
        "-p",
        required=True,
        help="serial device of the board (e.g. /dev/ttyACM0, the path `magloc vboard` printed, or 'auto' to find a "
        "MicroPython board by USB id)",
    )
    parser.add_argument(
        "--layout", "-l", default=None, help=f"layout TOML (default: the built-in {flashing.DEFAULT_LAYOUT.name})"
    )
    parser.add_argument(
        "--mpy",
        action="store_true",
        help="compile the firmware with mpy-cross first (checked against the board's .mpy version)",
    )
    parser.add_argument(
        "--timeout",
        type=float,
        default=10.0,
        metavar="S",
        help="seconds to wait for each answer of the board (default 10)",
    )
    parser.add_argument(
        "--check",
        action="store_true",
        help="copy nothing: only ask the running board for its HELLO (INFO) and compare it with the layout",
    )
    parser.add_argument(
        "--stay",
        action="store_true",
        help="after the HELLO check, stop the firmware again and leave the board at the REPL (for mpremote)",
    )
    parser.add_argument(
        "--firmware",
        default=None,
        metavar="DIR",
        help="firmware sources (default: $MAGLOC_FIRMWARE, else the copy installed with magloc, else the checkout's)",
    )


def run(args) -> int:
    from pathlib import Path

    fw = Path(args.firmware) if args.firmware else None
    if fw is not None:
        import os

        os.environ["MAGLOC_FIRMWARE"] = str(fw)
    from magloc.live.serialport import resolve_port

    args.port = resolve_port(args.port)
    if args.check:
        h = flashing.check_board(args.port, args.layout, args.timeout)
    else:
        res = flashing.flash(args.port, args.layout, mpy=args.mpy, timeout=args.timeout, fw=fw)
        h = res.hello
        print(f"flashed {args.port}: {len(res.files)} files ({', '.join(res.files)}) in {res.seconds:.1f} s")
    mlx = h.get("mlx", {})
    print(
        f"HELLO: board {h.get('board')!r} fw {h.get('fw')} proto {h.get('proto')}; {len(h['sensors'])} sensors "
        f"(ids {[s[0] for s in h['sensors']]}), gain_sel {mlx.get('gain_sel')} res {mlx.get('res')} "
        f"osr {mlx.get('osr')} dig_filt {mlx.get('dig_filt')}, filter {h.get('filter')}, "
        f"period_us {h.get('period_us')}, "
        f"tconv_us {h.get('tconv_us')}: matches the layout"
    )
    sys.stdout.flush()
    if args.stay:
        flashing.take_repl(args.port, args.timeout)
        print(
            f'the board is at the REPL: `mpremote connect {args.port} resume exec "print(1)"` talks to it; '
            f"reset it (or `magloc flash --port {args.port}`) to start the firmware"
        )
    return 0
