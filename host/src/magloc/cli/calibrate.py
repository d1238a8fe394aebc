"""Fit a calibration (CAL.toml) from frames with known poses, or average a background (BG.toml).

  magloc calibrate --layout L --samples S --truth T --out CAL.toml [--gain] [--moment] [--positions]
      fits per-sensor offsets (always), gains, position corrections and the magnet moment from a
      samples CSV whose rows match the truth CSV row by row; reports the residual; refuses to fit what
      the frames cannot determine.
  magloc calibrate background --layout L (--samples S | --recording R | --port P) --out BG.toml [--cycles N]
      averages a no-magnet recording per sensor: a samples CSV, a .mlrec recording (or raw capture)
      of the board, or N cycles read live from the board (default 500).

Units: samples and backgrounds in µT, truth in mm.
"""

from __future__ import annotations

import sys

import numpy as np

from magloc.errors import InputError
from magloc.layout import load_layout
from magloc.live.collect import samples_from_live, samples_from_recording
from magloc.localize.background import dump_background, mean_background
from magloc.localize.calibration import dump_calibration, fit_calibration
from magloc.samples import read_samples, read_truth


def add_arguments(parser) -> None:
    parser.add_argument(
        "target", nargs="?", choices=("background",), help="`background`: average a no-magnet recording"
    )
    parser.add_argument("--layout", required=True, help="layout TOML file")
    src = parser.add_mutually_exclusive_group(required=True)
    src.add_argument("--samples", help="samples CSV (µT)")
    src.add_argument("--recording", help="background only: a .mlrec recording or raw capture of the board")
    src.add_argument("--port", help="background only: read cycles live from this serial port ('auto' to find it)")
    parser.add_argument("--cycles", type=int, default=500, help="background only: cycles to average (default 500)")
    parser.add_argument("--truth", help="truth CSV (t,x,y,z,mx,my,mz; mm), one row per samples row")
    parser.add_argument("--out", required=True, help="TOML file to write")
    parser.add_argument("--gain", action="store_true", help="also fit per-sensor gains (3 per sensor)")
    parser.add_argument("--moment", action="store_true", help="also fit the magnet moment")
    parser.add_argument("--positions", action="store_true", help="also fit per-sensor position corrections")
    parser.add_argument("--nan", choices=("raise", "mask"), default="raise", help="missing/NaN sample values")


def run(args) -> int:
    layout = load_layout(args.layout)
    if args.target != "background" and args.samples is None:
        raise InputError(
            "Input --samples is required to fit a calibration (--recording and --port are for "
            "`magloc calibrate background`)."
        )
    if args.cycles < 1:
        raise InputError(f"Input --cycles must be at least 1; instead received {args.cycles!r}.")
    if args.samples is not None:
        source = args.samples
        samples = read_samples(args.samples, layout, nan_policy=args.nan)
    elif args.recording is not None:
        source = args.recording
        samples = samples_from_recording(args.recording, layout, args.cycles)
    else:
        source = args.port
        print(f"magloc: reading {args.cycles} cycles from {args.port} (keep the magnet away)", file=sys.stderr)
        samples = samples_from_live(
            args.port, layout, args.cycles, log=lambda m: print(f"magloc: {m}", file=sys.stderr)
        )
    if args.target == "background":
        bg = mean_background(samples, source=source)
        dump_background(bg, args.out)
        print(
            f"background from {bg.frames} rows: mean |B| {np.linalg.norm(bg.field, axis=1).mean() * 1e6:.2f} µT, "
            f"row-to-row std {bg.std.mean() * 1e6:.3f} µT (mean over axes) -> {args.out}",
            file=sys.stderr,
        )
        return 0
    if args.truth is None:
        raise InputError("Input --truth is required to fit a calibration (or use `magloc calibrate background`).")
    truth = read_truth(args.truth)
    if truth.t.shape != samples.t.shape:
        raise InputError(
            f"{args.truth}: {truth.t.size} rows but {args.samples} has {samples.t.size}; "
            "truth and samples must match row by row."
        )
    off = np.flatnonzero(np.abs(truth.t - samples.t) > 1e-3)
    if off.size:
        raise InputError(
            f"{args.truth}: row {off[0] + 1} has t = {truth.t[off[0]]!r} but {args.samples} has "
            f"{samples.t[off[0]]!r}; truth and samples must match row by row."
        )
    cal = fit_calibration(
        layout,
        samples.field,
        truth.position,
        truth.axis,
        fit_gain=args.gain,
        fit_moment=args.moment,
        fit_position=args.positions,
        valid=samples.valid,
    )
    dump_calibration(cal, args.out)
    msg = (
        f"calibration ({', '.join(cal.fitted)}) from {cal.frames} frames: residual RMS "
        f"{cal.residual_rms * 1e6:.3f} µT (before {cal.residual_rms_before * 1e6:.3f} µT)"
    )
    if cal.moment is not None:
        msg += f", moment {cal.moment:.5e} A·m²"
    print(msg + f" -> {args.out}", file=sys.stderr)
    return 0
