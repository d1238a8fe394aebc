"""Replay a recording (or raw capture) through the same pipeline as `magloc run`.

Gives the same poses as the live run that recorded it (cycles the live run skipped because its
solver fell behind are solved here too). --realtime paces the replay by the recorded host
timestamps; otherwise it runs as fast as it can and reports the rate. --smooth (with the motion
filter, which it implies) writes the poses once the whole recording is in, each smoothed with the
frames after it too. Units as in `magloc run`: mm, unit axis, degrees, µT.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

from magloc.cli import run as run_cmd
from magloc.cli.run import (
    add_pipeline_arguments,
    build_localizer,
    build_sinks,
    close_sinks,
    say,
    say_thermal,
    warn_noise,
)
from magloc.errors import InputError, ProtocolError
from magloc.live.loop import LiveStats, counts_text, format_summary, stop_on_signals
from magloc.live.pipeline import JOINT_XTOL, Pipeline
from magloc.live.replay import replay
from magloc.view.launch import check_truth_covers, hold, start_view, truth_from_args
from magloc.wire import protocol as P
from magloc.wire.align import CycleAligner
from magloc.wire.framing import FrameDecoder
from magloc.wire.recording import iter_chunks


def add_arguments(parser) -> None:
    parser.add_argument("file", metavar="FILE", help="recording (.mlrec) or raw serial capture")
    add_pipeline_arguments(parser)
    parser.add_argument(
        "--realtime", action="store_true", help="pace by the recorded timestamps (always so with --view)"
    )
    parser.add_argument(
        "--smooth",
        action="store_true",
        help="smooth the recording (Rauch-Tung-Striebel over the motion filter's states, each stretch between "
        "two filter starts on its own): each pose from the frames after it too, with the smoother's sigma; the "
        "same rows and columns, written once the whole recording is replayed. Implies --motion cv (--motion none "
        "is refused); without --accel-noise and --angular-noise the process noise is estimated from the "
        "recording first, as `solve` does; not with --view",
    )
    # --motion not given: none, or cv with --smooth (resolved in run)
    parser.set_defaults(motion=None)


def check_smooth(args) -> None:
    """--smooth needs the motion filter and the whole recording: it sets --motion cv when not given and
    refuses --motion none and --view."""
    args.smooth = getattr(args, "smooth", False)  # `magloc view REC` comes here without it
    if not args.smooth:
        args.motion = args.motion or "none"
        return
    if args.motion == "none":
        raise InputError(
            "Input --smooth smooths the motion filter's poses and needs --motion cv (which it implies); "
            "instead received --motion none."
        )
    if getattr(args, "view", False):
        raise InputError(
            "Input --smooth writes its poses once the whole recording is replayed, so the view would show "
            "other poses than the output; instead received --view with it. Replay with --smooth --out FILE, "
            "then watch the recording with --view (without --smooth)."
        )
    args.motion = "cv"


def run(args) -> int:
    check_smooth(args)
    layout, localizer = build_localizer(args)
    if args.smooth and args.accel_noise is None and args.angular_noise is None:
        # the recording's own process noise, as `solve --motion cv` estimates it (a smoother is only as
        # good as the motion model it assumes), then the localizer again with it
        model = estimate_recording_model(args.file, localizer, say)  # said as the summary is, --quiet too
        if model is not None:
            args.accel_noise, args.angular_noise = model.accel, math.degrees(model.angular)
            layout, localizer = build_localizer(args)
    truth = truth_from_args(args)
    if truth is not None and getattr(args, "view", False):
        check_truth_covers(truth, cycle_timestamps(args.file), args.truth)
    note = recorded_layout_note(args.file, layout)
    if note:
        say(f"warning: {note}")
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

    view = start_view(args, pipeline, layout, truth=truth, title=f"magloc replay {args.file}")
    ok = finished = False
    elapsed = 0.0
    with stop_on_signals() as stop:  # Ctrl-C and SIGTERM end it with the summary, as in `magloc run`
        try:
            if view is not None:
                # Start when a page is there to watch (a replay can be over in a few seconds).
                say("view: the replay starts (in real time) when a page connects")
                while not view.connected.wait(0.2) and not stop.is_set():
                    pass
            n, elapsed = replay(
                args.file, pipeline, sinks, args.realtime or view is not None, stats, warn, stop, smooth=args.smooth
            )
            finished = not stop.is_set()
            ok = finished and pipeline.counts()["alignment"]["cycles"] > 0 and pipeline.version_problem() is None
            if finished:
                hold(view, stop=stop)
        finally:
            # The poses file replaces an existing one only if the replay worked (atomic rename).
            close_sinks(sinks, ok=ok)
            if view is not None:
                view.stop()
    if stats is not None:
        stats.end_line()
    counts = pipeline.counts()
    print("magloc: " + format_summary(counts, elapsed), file=sys.stderr)
    say_thermal(pipeline)
    if not finished:
        kept = "" if args.out in (None, "-") else f"; {args.out} not written (an existing one is as it was)"
        say(f"interrupted after {counts['alignment']['cycles']} cycles{kept}")
        return 130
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


def recording_fields(path, localizer):
    """The aligned cycles of a recording as the localizer fits them: field (F, S, 3) T in the layout's
    order with the background and calibration applied, the sensors that count (F, S) (valid and not
    FILLING, as :meth:`magloc.live.pipeline.Pipeline.feed` has it) and the firmware times (F,) s."""
    import numpy as np

    from magloc.localize.calibration.result import apply_calibration

    lay = localizer.layout
    dec, al = FrameDecoder(), CycleAligner(expected_ids=[int(i) for i in lay.ids])
    fields, valid, times = [], [], []
    for _, chunk in iter_chunks(path):
        for b in al.push(dec.feed(chunk)):
            where = {int(sid): k for k, sid in enumerate(b.ids)}
            if set(where) != {int(i) for i in lay.ids}:
                continue  # the replay itself says what is wrong with these
            idx = np.array([where[int(i)] for i in lay.ids])
            fields.append(b.field_ut[:, idx] * 1e-6)
            valid.append(b.valid[:, idx] & ((b.status[:, idx] & P.ST_FILLING) == 0))
            times.append(b.t)
    if not fields:
        return None
    field = np.concatenate(fields)
    if localizer.calibration is not None or localizer.background is not None:
        field = apply_calibration(lay, field, localizer.calibration, localizer.background)[0]
    return field, np.concatenate(valid), np.concatenate(times)


def estimate_recording_model(path, localizer, log=None):
    """The motion filter's process noise for a recording (:func:`magloc.localize.tracking.tuning.estimate_motion_model`
    over its first cycles, through the localizer's tracker settings); None without enough cycles."""
    import numpy as np

    from magloc.localize.tracking.tuning import estimate_motion_model

    got = recording_fields(path, localizer)
    if got is None or len(got[0]) < 3:
        return None
    field, valid, t = got
    steps = np.diff(t)
    steps = steps[steps > 0]
    dt = float(np.median(steps)) if steps.size else 0.02
    tr = localizer.tracker
    kw = {"fit_background": localizer.tracker_fit_background, "group_background": True, "xtol": JOINT_XTOL}
    return estimate_motion_model(tr.layout, field, t, valid=valid, dt=dt, cold_start=tr.cold, log=log, **kw)


def cycle_timestamps(path):
    """The raw timestamps (µs, the board's clock) of a recording's cycles, decoded and aligned only."""
    import numpy as np

    dec, al = FrameDecoder(), CycleAligner()
    out = [b.t_us for _, chunk in iter_chunks(path) for b in al.push(dec.feed(chunk))]
    return np.concatenate(out) if out else np.zeros(0)


# Sensor positions further apart than this between the recording's layout and the one given: not the
# same array (a remeasured position moves by a fraction of a mm; another pitch by several mm).
_MOVED_M = 1e-3


def recorded_layout_note(path, layout) -> str | None:
    """A warning when the recording's header names a layout whose sensors sit elsewhere than ``layout``'s.

    `run --record` and `record` write the layout's path into the header (null for the built-in grid).
    The HELLO cannot tell positions (the pipeline checks what it can: wiring, settings, filter), so a
    layout of another pitch would give wrong poses that look converged. Only a warning: the file at
    that path may have been edited since (remeasured positions), and a moved file cannot be checked.
    """
    import numpy as np

    from magloc.device.flash import DEFAULT_LAYOUT
    from magloc.layout import load_layout
    from magloc.wire.recording import is_recording, read_header

    try:
        if not is_recording(path):
            return None
        with open(path, "rb") as f:
            name = read_header(f).get("layout")
    except (OSError, InputError):
        return None
    if name == "none":
        return None
    recorded = Path(DEFAULT_LAYOUT if name is None else name)
    if not recorded.is_absolute() and not recorded.is_file():
        recorded = Path(path).parent / recorded  # a relative path, as older recordings have it
    try:
        old = load_layout(recorded)
    except InputError:
        return None
    where = {int(i): old.positions[k] for k, i in enumerate(old.ids)}
    if set(where) != {int(i) for i in layout.ids}:
        return None  # other sensor ids: the alignment refuses that in its own words
    moved = np.array([np.linalg.norm(layout.positions[k] - where[int(i)]) for k, i in enumerate(layout.ids)])
    worst = int(np.argmax(moved))
    if moved[worst] <= _MOVED_M:
        return None
    shown = "the built-in layout" if name is None else str(recorded)
    return (
        f"{path} was recorded with {shown}, whose sensors sit up to {moved[worst] * 1e3:.1f} mm from those of "
        f"{layout.source or 'the layout given'} (sensor id {int(layout.ids[worst])}; "
        f"{np.count_nonzero(moved > _MOVED_M)} of them moved): the poses are wrong unless the array was rebuilt "
        f"that way. Give the recording's layout (--layout {recorded})"
    )


# `magloc view` lives here: it is `replay --view` for a recording and `run --view` for a board.
VIEW_DOC = """Watch a board or a recording live in the browser: the array, the magnet, its 1σ and the status.

SOURCE is a serial port ('auto' finds a board; a virtual board's DIR/ttyVB0 brings its truth along) or
a recording (.mlrec or raw capture), replayed in real time once a page connects, its last frame held
until Ctrl-C. The same as `magloc run --view` / `magloc replay --view` with the poses discarded
(give --out to keep them). The page is served on 127.0.0.1 only unless --host says otherwise, needs no
network (its scripts ship in the package), and is read-only. Units on the page: mm, µT, degrees.
"""


def add_view_arguments(parser) -> None:
    parser.add_argument("source", metavar="SOURCE", help="serial port, 'auto', or a recording file")
    add_pipeline_arguments(parser)
    parser.add_argument("--seconds", type=float, help="live source: stop after this many seconds")
    parser.set_defaults(out=None, view=True)  # no poses file unless --out


def run_view(args) -> int:
    if Path(args.source).is_file():
        args.file, args.realtime = args.source, True
        return run(args)
    args.port, args.record, args.cycles, args.hello_timeout, args.force = args.source, None, None, 5.0, False
    return run_cmd.run(args)
