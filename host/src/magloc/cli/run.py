"""Track the magnet live from a board: poses out as CSV or JSON lines, optional UDP and recording.

Reads the board's serial stream, checks that every frame is one whole, correctly ordered cycle,
and fits the magnet pose of each cycle in tracking mode (warm start from the previous pose, cold
start when the track is lost). A status line on stderr shows the cycle rate, losses by cause, the
latency and the last pose ± 1σ; Ctrl-C stops and prints a summary.

Noise check: every 100 converged cycles, sqrt(median chi²/dof) of the fits estimates the data's noise
over the layout's `noise`; if it is off by more than 30 % a warning says so once on stderr (the
reported ± are then wrong; a high ratio can also mean model error, e.g. an unsubtracted background).

Units: poses in mm, unit axis (south→north), 1σ in mm and degrees, residual in µT. If the solver
falls behind, the newest cycle is solved and the skipped ones are counted; the recording
(--record) still keeps every byte. A lost port is reopened with backoff.
"""

from __future__ import annotations

import sys
from pathlib import Path

from magloc.atomicio import check_new
from magloc.cli.solve import add_frame_arguments, add_motion_arguments, background_on, motion_model
from magloc.errors import InputError
from magloc.live.loop import WAITS, LiveStats, format_summary, run_live, stop_on_signals
from magloc.live.priority import PRIORITIES
from magloc.live.sinks import PoseSink, UdpSink
from magloc.validate import positive_int, positive_seconds
from magloc.view.launch import add_view_arguments, start_view, truth_from_args
from magloc.wire import protocol as P
from magloc.wire.recording import RecordingWriter


def add_pipeline_arguments(parser) -> None:
    """Options shared by run, replay and demo."""
    parser.add_argument(
        "--layout",
        help="array layout TOML (sensor positions in mm); default: the built-in 4x5 grid, "
        "host/src/magloc/data/grid4x5.toml (as `magloc flash`)",
    )
    parser.add_argument("--background", help="background TOML from `magloc calibrate background` (µT)")
    parser.add_argument("--calibration", help="calibration TOML from `magloc calibrate`")
    parser.add_argument(
        "--thermal",
        help="thermal drift TOML from `magloc calibrate thermal`: the offsets' drift (µT) at each sensor's latest "
        "temperature (°C, the board's TEMP frames) is subtracted from every cycle",
    )
    parser.add_argument(
        "--fit-background",
        action="store_true",
        help="also estimate a uniform background field per cycle (3 more unknowns; 3 per sensor group when the layout "
        "names groups; on by default when the calibration fitted a background)",
    )
    parser.add_argument("--out", default="-", help="poses file, or - for stdout (default)")
    parser.add_argument("--format", choices=("csv", "jsonl"), default="csv", help="poses format (default csv)")
    parser.add_argument(
        "--udp", metavar="HOST:PORT", help="also send each pose as a JSON datagram (host 127.0.0.1 if omitted)"
    )
    parser.add_argument("--quiet", action="store_true", help="no status line")
    add_wait_argument(parser)
    add_priority_argument(parser)
    add_verbose_argument(parser)
    add_frame_arguments(parser)
    add_motion_arguments(parser)
    add_view_arguments(parser)


def add_wait_argument(parser, default: str = "hybrid", why: str = "") -> None:
    parser.add_argument(
        "--wait",
        choices=WAITS,
        default=default,
        help="how the loop waits for the next frame: sleep (the core idles between frames; a core that idled "
        "solves the next frame slower), spin (it polls and never idles, and every millisecond it rehearses the "
        "last frame's path on copies so that its code stays in the caches: one core stays busy), or hybrid (it "
        "learns the board's period, sleeps until shortly before the next frame is due and spins from there). "
        "On the virtual board (a 2-core VM, whose host's load moves these 2-3x), latency p99 0.9-5.0 ms "
        "sleeping, 0.6-2.5 ms hybrid, 0.6-1.7 ms spinning, using 10-24 %%, 27-54 %% and 100 %% of a core "
        f"(docs/running.md) (default: {default}{why})",
    )


def add_priority_argument(parser) -> None:
    parser.add_argument(
        "--priority",
        choices=PRIORITIES,
        default="auto",
        help="the loop's thread at real-time priority (SCHED_FIFO, Linux), so that other programs (a browser "
        "showing the view) do not delay a frame: realtime (an error where this user may not have it), normal, "
        "or auto (real-time where permitted: root, or a user whose `ulimit -r` allows it; else normal, saying "
        'why). Only the loop\'s thread, only for the run (docs/running.md, "Real-time priority") (default: auto)',
    )


def add_verbose_argument(parser) -> None:
    parser.add_argument(
        "-v",
        "--verbose",
        action="store_true",
        help="also print every board event as it comes, the chips' registers (CHIP events) included",
    )


def say(msg: str) -> None:
    """A log line on stderr."""
    print(f"magloc: {msg}", file=sys.stderr, flush=True)


def add_arguments(parser) -> None:
    parser.add_argument("--port", required=True, help="serial device, or 'auto' to find a MicroPython board by USB id")
    add_pipeline_arguments(parser)
    parser.add_argument(
        "--record", metavar="FILE", help="also record every byte received (.mlrec, protocol/SPEC.md §8)"
    )
    parser.add_argument(
        "--force", action="store_true", help="overwrite an existing --out or --record file (refused otherwise)"
    )
    parser.add_argument(
        "--seconds", type=positive_seconds, help="stop after this many seconds, wall clock (default: until Ctrl-C)"
    )
    parser.add_argument("--cycles", type=positive_int, help="stop after this many aligned cycles")
    parser.add_argument(
        "--hello-timeout",
        type=positive_seconds,
        default=5.0,
        help="give up if the board sends no HELLO within this many seconds (default 5)",
    )


def build_localizer(args):
    """Layout (the built-in one without --layout), background and calibration from the command line."""
    from magloc.device.flash import resolve_layout
    from magloc.live.pipeline import Localizer
    from magloc.localize.calibration.background import load_background
    from magloc.localize.calibration.result import load_calibration

    layout = resolve_layout(args.layout)
    bg = load_background(args.background, layout) if args.background else None
    cal = load_calibration(args.calibration, layout) if args.calibration else None
    thermal = None
    if getattr(args, "thermal", None):
        from magloc.live.thermal import LiveThermal
        from magloc.localize.calibration.thermal import load_thermal

        thermal = LiveThermal(load_thermal(args.thermal, layout))
    loc = Localizer(
        layout,
        background=bg,
        calibration=cal,
        fit_background=background_on(args, cal),
        frame=getattr(args, "frame", None),
        point=getattr(args, "point", None),
        motion=getattr(args, "motion", "none"),
        model=motion_model(args) if getattr(args, "motion", "none") != "none" else None,
        thermal=thermal,
        record=getattr(args, "smooth", False),  # replay --smooth: the filter's states for the smoother
    )
    args.frame_description = loc.frame_description  # for the poses header (build_sinks)
    return layout, loc


def layout_name(args) -> str | None:
    """The layout for a recording's header: its absolute path, so a replay from elsewhere finds it
    (None: the built-in grid)."""
    return str(Path(args.layout).resolve()) if getattr(args, "layout", None) else None


def say_thermal(pipeline) -> None:
    """With --thermal: what the drift correction did (cycles, readings without a temperature or beyond the fit)."""
    if pipeline.localizer.thermal is not None:
        say(pipeline.localizer.thermal.summary())


def warn_noise(text: str) -> None:
    """The noise check's warning, on stderr (once per run; see magloc.live.noisecheck)."""
    print(f"magloc: warning: {text}", file=sys.stderr, flush=True)


def build_sinks(args, live: bool = False):
    """The pose outputs: ``live`` (run: never blocks, drops and counts) or whole-file (replay)."""
    # out None: no poses file (`magloc view` without --out).
    sinks = (
        []
        if args.out is None
        else [
            PoseSink(
                args.out,
                args.format,
                live=live,
                force=getattr(args, "force", False),
                frame=getattr(args, "frame_description", None),
            )
        ]
    )
    if args.udp:
        sinks.append(UdpSink(args.udp))
    return sinks


def close_sinks(sinks, counts: dict | None = None, ok: bool = True) -> None:
    """Close every sink; add the poses a slow consumer missed to ``counts["poses_dropped"]``."""
    for s in sinks:
        s.close(ok) if isinstance(s, PoseSink) else s.close()
    if counts is not None:
        counts["poses_dropped"] = sum(getattr(s, "dropped", 0) for s in sinks)
        counts["poses_failed"] = sum(getattr(s, "failed", 0) for s in sinks)


def run(args) -> int:
    from magloc.live.pipeline import Pipeline

    # Everything is checked before the port or any output is touched, so that a bad --port cannot
    # empty an existing recording: inputs first, then existing outputs refused...
    layout, localizer = build_localizer(args)
    if args.udp:
        UdpSink(args.udp).close()
    check_new(args.out, args.force, "poses file")
    check_new(args.record, args.force, "recording")
    if args.record and args.out != "-" and Path(args.record).resolve() == Path(args.out).resolve():
        raise InputError(f"Input --record and --out must be different files; instead both are {args.out}.")
    pipeline = Pipeline(
        localizer,
        newest_only=True,
        on_event=lambda c, a, t: say(P.event_text(c, a, t)),
        on_chips=say,
        verbose=args.verbose,
        on_warning=warn_noise,
    )
    stats = LiveStats(quiet=args.quiet)
    opened: dict = {"sinks": [], "recorder": None}

    def open_outputs():
        # ...and the outputs are created only once the port opened and the board's HELLO passed; the
        # recording first, so that one that cannot be written (--record /dev/full) leaves no poses file.
        if args.record:
            opened["recorder"] = RecordingWriter(
                args.record, port=args.port, layout=layout_name(args), force=args.force
            )
        opened["sinks"] = build_sinks(args, live=True)
        return opened["sinks"], opened["recorder"]

    counts = None
    view = start_view(args, pipeline, layout, truth=truth_from_args(args, args.port), title=f"magloc run {args.port}")
    try:
        with stop_on_signals() as stop:
            counts = run_live(
                args.port,
                pipeline,
                open_outputs=open_outputs,
                seconds=args.seconds,
                cycles=args.cycles,
                hello_timeout=args.hello_timeout,
                stats=stats,
                stop=stop,
                wait=args.wait,
                priority=args.priority,
                after_cycle=getattr(view, "pump", None),  # the view's process fed from the loop
            )
    finally:
        close_sinks(opened["sinks"], counts)
        if opened["recorder"] is not None:
            opened["recorder"].close()
        if view is not None:
            view.stop()
    problem = counts["stopped_by"]
    if problem is not None:
        print(f"magloc: {problem}", file=sys.stderr)
    print("magloc: " + format_summary(counts, counts["elapsed"], stats), file=sys.stderr)
    print("magloc: " + pipeline.noise_check.summary(), file=sys.stderr)
    say_thermal(pipeline)
    rec = opened["recorder"]
    if rec is not None:
        print(f"magloc: recorded {rec.bytes} bytes to {args.record}", file=sys.stderr)
    return 1 if problem is not None else 0
