"""Run the whole path with no hardware (placeholder until the daemon issue lands).

The demo will start a virtual board, track a magnet above a 4x5 grid and report the error against
the truth. Until then this command only says so.
"""


def add_arguments(parser) -> None:
    parser.add_argument("--seconds", type=float, default=20.0, help="demo duration in s (default 20)")


def run(args) -> int:
    print("magloc demo: not built yet; it arrives with the host-daemon issue. "
          "`make test` runs everything that exists so far.")
    return 0
