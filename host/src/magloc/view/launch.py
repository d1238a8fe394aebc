"""``--view`` for run, replay and demo: the command-line options and starting the server beside a pipeline."""

from __future__ import annotations

import sys
import time
import webbrowser
from pathlib import Path

import numpy as np

from magloc.errors import MissingExtraError
from magloc.view.messages import TruthTrack
from magloc.view.slot import LatestSlot

__all__ = ["add_view_arguments", "board_truth", "check_truth_covers", "hold", "start_view", "truth_from_args"]

_LOOPBACK = {"127.0.0.1", "localhost", "::1"}


def add_view_arguments(parser, *, flag: bool = True, truth: bool = True) -> None:
    """The view options; ``flag=False`` for `magloc view` itself (always on), ``truth=False`` where the
    command knows its truth (the demo)."""
    if flag:
        parser.add_argument(
            "--view", action="store_true", help="serve a live 3D view of the array and the magnet; prints its URL"
        )
    parser.add_argument("--open", action="store_true", help="with the view: open it in the default browser")
    parser.add_argument(
        "--host",
        default="127.0.0.1",
        help="with the view: interface to serve on (default 127.0.0.1; any other is reachable by others: a warning)",
    )
    parser.add_argument(
        "--http-port", type=int, default=0, metavar="N", help="with the view: TCP port (default: any free port)"
    )
    parser.add_argument(
        "--view-rate",
        type=float,
        default=30.0,
        metavar="HZ",
        help="with the view: frames sent to the page a second, 1-60 Hz (default 30). A browser without a GPU "
        "paints the scene flat (Canvas 2D) at most 15 times a second; ?fps=N in the page's URL changes that, "
        "?draw=3d or ?draw=2d picks the drawing",
    )
    if not truth:
        return
    parser.add_argument(
        "--truth",
        metavar="CSV",
        help="with the view: the magnet's true path (t [s, firmware time], x,y,z [mm], mx,my,mz), drawn beside the "
        "estimate with a rolling error plot (a virtual board's own truth is found by itself)",
    )


def board_truth(port: str) -> TruthTrack | None:
    """The truth of a virtual board from its port path (DIR/ttyVB0 next to DIR/truth.csv and DIR/fields.mlxf)."""
    from magloc.tables import read_truth_multi
    from magloc.vboard.board import FIELD_MAGIC, LINK_NAME

    p = Path(port)
    if p.name != LINK_NAME or not (p.parent / "truth.csv").is_file():
        return None
    tracks = read_truth_multi(p.parent / "truth.csv")
    tr = next(iter(tracks.values()))
    period = None
    head = (p.parent / "fields.mlxf").read_bytes()[:24] if (p.parent / "fields.mlxf").is_file() else b""
    if head[:4] == FIELD_MAGIC and head[5]:  # loop flag (vboard.board.write_fields' header): the path repeats
        dt = float(tr.t[1] - tr.t[0]) if len(tr.t) > 1 else 1.0
        period = len(tr.t) * dt
    return _stacked(tracks, period)


def _stacked(tracks: dict, period=None) -> TruthTrack:
    """Every magnet's truth in one track, ``position``/``axis`` (T, K, 3), from ``{label: Truth}`` in the
    file's (the layout's) order; one magnet stays (T, 3). Magnets sampled at different times: the first only."""
    trs = list(tracks.values())
    first = trs[0]
    if len(trs) == 1 or any(len(t.t) != len(first.t) or not np.array_equal(t.t, first.t) for t in trs):
        return TruthTrack(first.t, first.position, first.axis, period)
    pos, ax = np.stack([t.position for t in trs], 1), np.stack([t.axis for t in trs], 1)
    return TruthTrack(first.t, pos, ax, period)


def truth_from_args(args, port: str | None = None) -> TruthTrack | None:
    """``--truth CSV`` if given, else a virtual board's own truth when ``port`` is one."""
    if getattr(args, "truth", None):
        from magloc.tables import read_truth_multi

        return _stacked(read_truth_multi(args.truth))
    return board_truth(port) if port else None


def _log(msg: str) -> None:
    print(f"magloc: {msg}", file=sys.stderr, flush=True)


def start_view(args, pipeline, layout, *, truth=None, title="magloc", log=_log):
    """Start the view server for ``pipeline`` if ``args.view``; return it (or None).

    Sets ``pipeline.tap``: the pipeline puts each solved cycle there and goes on. The server runs in a
    process of its own (:class:`magloc.view.process.ViewProcess`, forked), fed the newest cycle at the
    display rate; where this system cannot fork, in a thread of this process (:class:`ViewServer`).
    """
    if not getattr(args, "view", True):
        return None
    from magloc.view.process import ViewProcess, fork_available
    from magloc.view.server import ViewServer

    try:
        import aiohttp  # noqa: F401
    except ModuleNotFoundError:
        raise MissingExtraError(
            "the view needs aiohttp, which comes with magloc[view]: pip install 'magloc[view]'"
        ) from None
    if args.host not in _LOOPBACK:
        log(
            f"warning: serving the view on {args.host}: anyone who can reach this machine can watch it "
            "(read-only). Use an SSH tunnel to 127.0.0.1 instead where you can."
        )
    tap = LatestSlot()
    kw = {"host": args.host, "port": args.http_port, "rate_hz": args.view_rate, "title": title}
    if fork_available():
        server = ViewProcess(tap, layout, counts=pipeline.counts, truth=truth, log=log, **kw)
    else:
        server = ViewServer(tap, layout, counts=pipeline.counts, truth=truth, **kw)
    url = server.start()
    pipeline.tap = tap
    log(f"view: {url} (read-only; Ctrl-C stops)")
    if args.open:
        webbrowser.open(url)
    return server


def hold(server, seconds: float | None = None, log=_log, stop=None) -> None:
    """Keep serving the last frame after the source ended, until Ctrl-C, SIGTERM (``stop``, from
    :func:`magloc.live.loop.stop_on_signals`) or ``seconds``."""
    if server is None:
        return
    log("view: the source ended; the page keeps its last frame until Ctrl-C")
    t_end = None if seconds is None else time.monotonic() + seconds
    try:
        while (t_end is None or time.monotonic() < t_end) and not (stop is not None and stop.is_set()):
            if stop is None:
                time.sleep(0.1)
            else:
                stop.wait(0.1)
    except KeyboardInterrupt:
        pass


def check_truth_covers(truth: TruthTrack, t_us, name: str) -> None:
    """Refuse a truth whose time base is not the recording's: the page would hold its last (or first)
    pose for every cycle outside it and plot the distance as the error (50 mm and more).

    ``t_us`` the recording's cycle timestamps (the board's clock, µs; the truth's ``t`` is that clock in s).
    """
    from magloc.errors import InputError

    t = np.asarray(t_us, float) * 1e-6
    if truth.period or t.size == 0 or len(truth.t) == 0:
        return
    step = float(np.median(np.diff(truth.t))) if len(truth.t) > 1 else 0.0
    lo, hi = float(truth.t[0]) - step, float(truth.t[-1]) + step
    inside = np.count_nonzero((t >= lo) & (t <= hi))
    if inside >= 0.9 * t.size:
        return
    raise InputError(
        f"{name}: the truth covers t {truth.t[0]:.2f}–{truth.t[-1]:.2f} s, but the recording's cycles run at "
        f"{t.min():.2f}–{t.max():.2f} s by the board's clock ({t.size - inside} of {t.size} cycles outside the "
        "truth): it is from another time base or another recording. The truth's t must be the board's clock in s "
        "(t_us of the poses / 1e6), as in a virtual board's truth.csv."
    )
