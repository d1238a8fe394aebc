"""Run the whole path with no hardware: a virtual board, a moving magnet, live tracking.

Starts a virtual board (the real firmware under the MicroPython unix port, with emulated MLX90393
and TCA9548A chips, behind a pseudo-terminal) with a magnet circling above a 4×5 sensor grid,
then runs the same pipeline as `magloc run` over the pty: decode, align, track. It prints live
poses with their error against the truth (mm, degrees), stops by itself after --seconds, and ends
with a summary (cycles, drops, mean and p95 error, rate) and a PNG of the estimated track
against the truth in --out.

--magnets 2: two named magnets (m1, m2), each on its own --path (default two circles apart), tracked
jointly with their identities kept; each pose is compared with its own magnet's truth, and a pose
nearer the other magnet's truth is counted as an identity error.
"""

from __future__ import annotations

import math
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from magloc.cli.run import add_priority_argument, add_verbose_argument, add_wait_argument
from magloc.errors import InputError, MissingExtraError
from magloc.live.loop import LiveStats, format_summary, run_live
from magloc.localize.fit.metrics import angle_error, position_error
from magloc.view.launch import add_view_arguments, start_view
from magloc.wire import protocol as P

DEFAULT_PATH = "circle:0,0,40:30"  # mm: centre (0, 0, 40), radius 30


def add_arguments(parser) -> None:
    parser.add_argument("--seconds", type=float, default=20.0, help="how long to track, s (default 20)")
    parser.add_argument("--layout", help="layout TOML (default: the built-in 4×5 grid, 30 mm pitch)")
    parser.add_argument(
        "--path",
        action="append",
        default=None,
        help="magnet path spec in mm, as for `magloc simulate`, or none: a board without a magnet, where every "
        f"pose is a false alarm (default: {DEFAULT_PATH}); once per magnet with --magnets",
    )
    parser.add_argument(
        "--magnets",
        type=int,
        default=None,
        metavar="K",
        help="magnets on the board, named m1, m2, ..., each on its own --path, tracked jointly (default: the "
        "layout's, 1 for the built-in one)",
    )
    parser.add_argument("--period", type=float, default=10.0, help="time for one pass of the path, s (default 10)")
    parser.add_argument(
        "--noise",
        type=float,
        help="emulated chip noise, µT RMS on every axis (default: the datasheet noise per axis, as magloc vboard)",
    )
    parser.add_argument("--out", default="demo-out", help="folder for the PNG and the poses CSV (default demo-out)")
    parser.add_argument("--every", type=float, default=0.5, help="print a live pose every this many s (default 0.5)")
    # A demo is short and shows what the pipeline can do: it spins (magloc run spins only where a frame is due).
    add_wait_argument(parser, "spin", "; a demo is short, `magloc run` waits hybrid unless told")
    add_priority_argument(parser)
    add_verbose_argument(parser)
    add_view_arguments(parser, truth=False)


def run(args) -> int:
    from magloc.device import flash as flashing
    from magloc.live.pipeline import Localizer, Pipeline
    from magloc.live.sinks import PoseSink
    from magloc.localize.fit.crlb import load_solvable_layout
    from magloc.vboard.board import VirtualBoard

    if args.seconds <= 0 or args.period <= 0:
        raise InputError(
            f"Input --seconds and --period must be positive; instead received {args.seconds!r}, {args.period!r}."
        )
    from magloc.cli.vboard import magnet_paths
    from magloc.live.sinks import pose_dicts

    layout = load_solvable_layout(args.layout) if args.layout else flashing.resolve_layout(None)
    layout, paths = magnet_paths(layout, args.path, args.magnets)
    labels = layout.magnet_labels
    multi = layout.n_magnets > 1
    noise_ut = flashing.chip_noise_ut(layout) if args.noise is None else [args.noise] * 3
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    # Field steps of 1 ms: much finer than the ~7 ms cycle, so the magnet hardly moves between the
    # sensors of one cycle (a coarse step would mix two poses in one cycle).
    rate = 1000.0
    steps = max(2, int(round(args.period * rate)))
    log = lambda m: print(f"magloc: {m}", file=sys.stderr, flush=True)  # noqa: E731
    with tempfile.TemporaryDirectory(prefix="magloc-demo-") as tmp:
        log(f"starting a virtual board (real firmware under MicroPython, emulated chips) in {tmp}")
        empty = paths == ["none"]
        vb = VirtualBoard.create(
            Path(tmp) / "board",
            layout,
            paths if multi else None if empty else paths[0],
            realtime=True,
            steps=steps,
            rate_hz=rate,
            axis="tangent",
            noise_nt="datasheet" if args.noise is None else int(round(args.noise * 1e3)),
            log=None,
            cpu_model=True,  # the rate a Pico reaches (magloc.vboard.rp2040_figures), not the bus-only rate
            start=False,
        )
        # in a process of its own, as a real board is a device of its own (where fork exists)
        vb.start_in_child() if hasattr(os, "fork") else vb.start()
        with vb:
            log(
                f"virtual board on {vb.port}; magnet path{'s' if multi else ''} "
                + " and ".join(f"{lb} {p}" if multi else p for lb, p in zip(labels, paths, strict=True))
                + f" (mm), {args.period:g} s per pass; "
                f"emulated chip noise {noise_ut[0]:.2f} µT X/Y, {noise_ut[2]:.2f} µT Z RMS per reading"
            )
            pipeline = Pipeline(
                Localizer(layout),
                newest_only=True,
                on_event=lambda c, a, t: log(P.event_text(c, a, t)),
                on_chips=log,
                verbose=args.verbose,
                on_warning=lambda m: log(f"warning: {m}"),
            )
            from magloc.view.messages import TruthTrack

            truth = None if empty else TruthTrack.from_board(vb)
            view = start_view(args, pipeline, layout, truth=truth, title="magloc demo", log=log)
            sink = PoseSink(str(out / "poses.csv"), "csv", live=True, force=True)
            # per magnet (its label): firmware time, estimate and truth (m), errors (mm, °), 1σ (mm)
            track = {lb: {"t": [], "est": [], "truth": [], "err": [], "ang": [], "sig": []} for lb in labels}
            false_alarms = []
            swaps = [0]  # poses nearer another magnet's truth than their own
            last_print = [0.0]

            def on_pose(rec, d):
                ds = pose_dicts(rec) if multi else [d]
                if empty:  # no magnet on the board: a pose is a false alarm
                    if d["converged"]:
                        false_alarms.append(rec.t)
                        print(
                            f"t {rec.t:7.2f} s  FALSE pose ({d['x']:7.2f}, {d['y']:7.2f}, {d['z']:7.2f}) mm", flush=True
                        )
                    return
                p_all, a_all = vb.truth_at(rec.t_us)
                p_all, a_all = np.reshape(p_all, (-1, 3)), np.reshape(a_all, (-1, 3))
                parts = []
                for k, dk in enumerate(ds):
                    if not dk["converged"]:
                        continue
                    est = np.array([dk["x"], dk["y"], dk["z"]]) * 1e-3
                    err, ang = pose_error(dk, p_all[k], a_all[k])
                    if multi and np.argmin(np.linalg.norm(p_all - est, axis=1)) != k:
                        swaps[0] += 1
                    tr = track[labels[k]]
                    tr["t"].append(rec.t)
                    tr["est"].append(est)
                    tr["truth"].append(p_all[k])
                    tr["err"].append(err)
                    tr["ang"].append(ang)
                    tr["sig"].append(dk["sigma_pos"])
                    p = p_all[k] * 1e3
                    parts.append(
                        f"{labels[k] + ' ' if multi else ''}pose ({dk['x']:7.2f}, {dk['y']:7.2f}, {dk['z']:7.2f}) mm "
                        f"± {dk['sigma_pos']:.2f}  truth ({p[0]:7.2f}, {p[1]:7.2f}, {p[2]:7.2f})  "
                        f"error {err:5.2f} mm {ang:5.2f}°"
                    )
                now = time.monotonic()
                if parts and now - last_print[0] >= args.every:
                    last_print[0] = now
                    print(f"t {rec.t:7.2f} s  " + ("\n            " if multi else "").join(parts), flush=True)

            stats = LiveStats(quiet=True)
            try:
                counts = run_live(
                    vb.port,
                    pipeline,
                    sinks=[sink],
                    seconds=args.seconds,
                    stats=stats,
                    on_pose=on_pose,
                    hello_timeout=15.0,
                    log=log,
                    wait=args.wait,
                    priority=args.priority,
                    after_cycle=getattr(view, "pump", None),  # the view's process fed from the loop
                )
            finally:
                sink.close()
                if view is not None:
                    view.stop()
    print(format_summary(counts, counts["elapsed"], stats))
    if empty:
        print(f"  no magnet on the board: {len(false_alarms)} poses (false alarms) of {counts['solved']} solved cycles")
        return 1 if false_alarms else 0
    if not any(track[lb]["err"] for lb in labels):
        print("  no converged pose: nothing to compare")
        return 1
    for lb in labels:
        err, ang = np.array(track[lb]["err"]), np.array(track[lb]["ang"])
        if not len(err):
            print(f"  {lb}: no converged pose")
            continue
        who = f"{lb}: " if multi else ""
        print(
            f"  {who}error against the truth: position mean {err.mean():.2f} mm, p95 {np.percentile(err, 95):.2f} mm; "
            f"axis mean {ang.mean():.2f}°, p95 {np.percentile(ang, 95):.2f}° over {len(err)} converged poses"
        )
        print(
            f"  {who}position RMS error {np.sqrt(np.mean(err**2)):.2f} mm; the solver's 1σ (RMS bound at the "
            f"estimate): median {np.median(track[lb]['sig']):.2f} mm"
        )
    if multi:
        n = sum(len(track[lb]["err"]) for lb in labels)
        print(f"  identities: {n - swaps[0]} of {n} poses nearest their own magnet's truth ({swaps[0]} swapped)")
    print("  " + pipeline.noise_check.summary())
    png = out / "demo_track.png"
    try:
        _plot(track, png)
        print(f"  wrote {png} and {out / 'poses.csv'}")
    except MissingExtraError as exc:  # the tracking is the demo; the figure is a bonus
        print(f"  wrote {out / 'poses.csv'}; no figure: {exc}")
    return 0


def pose_error(d: dict, position, axis) -> tuple[float, float]:
    """Position error (mm) and axis error (degrees, in [0, 180]: a flipped axis is 180°, not 0°) of a
    pose record ``d`` (:func:`magloc.live.sinks.pose_dict`: mm, unit axis) against the truth (m, unit)."""
    est = np.array([d["x"], d["y"], d["z"]]) * 1e-3
    axis_est = [d["mx"], d["my"], d["mz"]]
    return float(position_error(est, position) * 1e3), math.degrees(float(angle_error(axis_est, axis)))


def _plot(track, png: Path) -> None:
    from magloc.studies.common import pyplot

    plt = pyplot()

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
    many = len(track) > 1
    for lb, tr in track.items():
        if not tr["t"]:
            continue
        est = np.array(tr["est"]) * 1e3
        tru = np.array(tr["truth"]) * 1e3
        name = f"{lb} " if many else ""
        a.plot(tru[:, 0], tru[:, 1], "-", color="0.6", lw=3, label=f"{name}truth")
        a.plot(est[:, 0], est[:, 1], ".", ms=2, label=f"{name}estimated")
        b.plot(np.array(tr["t"]), tr["err"], lw=0.8, label=lb if many else None)
    a.set_xlabel("x (mm)")
    a.set_ylabel("y (mm)")
    a.set_aspect("equal")
    a.set_title("Magnet track above the 4×5 grid (top view)")
    a.legend()
    b.set_xlabel("firmware time (s)")
    b.set_ylabel("position error (mm)")
    b.set_title("Error against the truth")
    if many:
        b.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
