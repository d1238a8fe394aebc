"""Fit a calibration (CAL.toml) from frames with known poses, or average a background (BG.toml).

  magloc calibrate --layout L --samples S --truth T --out CAL.toml [--gain] [--moment] [--positions]
      fits per-sensor offsets (always), gains, position corrections and the magnet moment from a
      samples CSV whose rows match the truth CSV row by row; reports the residual; refuses to fit what
      the frames cannot determine.
  magloc calibrate background --layout L --samples S --out BG.toml
      averages a no-magnet samples CSV per sensor.
"""

from __future__ import annotations

import sys

import numpy as np

from magloc.background import dump_background, mean_background
from magloc.calibration import dump_calibration, fit_calibration
from magloc.errors import InputError
from magloc.layout import load_layout
from magloc.samples import read_samples, read_truth


def add_arguments(parser) -> None:
    parser.add_argument("target", nargs="?", choices=("background",), help="`background`: average a no-magnet recording")
    parser.add_argument("--layout", required=True, help="layout TOML file")
    parser.add_argument("--samples", required=True, help="samples CSV (µT)")
    parser.add_argument("--truth", help="truth CSV (t,x,y,z,mx,my,mz; mm), one row per samples row")
    parser.add_argument("--out", required=True, help="TOML file to write")
    parser.add_argument("--gain", action="store_true", help="also fit per-sensor gains (3 per sensor)")
    parser.add_argument("--moment", action="store_true", help="also fit the magnet moment")
    parser.add_argument("--positions", action="store_true", help="also fit per-sensor position corrections")
    parser.add_argument("--nan", choices=("raise", "mask"), default="raise", help="missing/NaN sample values")


def run(args) -> int:
    layout = load_layout(args.layout)
    samples = read_samples(args.samples, layout, nan_policy=args.nan)
    if args.target == "background":
        bg = mean_background(samples, source=args.samples)
        dump_background(bg, args.out)
        print(f"background from {bg.frames} rows: mean |B| {np.linalg.norm(bg.field, axis=1).mean() * 1e6:.2f} µT, "
              f"row-to-row std {bg.std.mean() * 1e6:.3f} µT (mean over axes) -> {args.out}", file=sys.stderr)
        return 0
    if args.truth is None:
        raise InputError("Input --truth is required to fit a calibration (or use `magloc calibrate background`).")
    truth = read_truth(args.truth)
    if truth.t.shape != samples.t.shape:
        raise InputError(f"{args.truth}: {truth.t.size} rows but {args.samples} has {samples.t.size}; "
                         "truth and samples must match row by row.")
    off = np.flatnonzero(np.abs(truth.t - samples.t) > 1e-3)
    if off.size:
        raise InputError(f"{args.truth}: row {off[0] + 1} has t = {truth.t[off[0]]!r} but {args.samples} has "
                         f"{samples.t[off[0]]!r}; truth and samples must match row by row.")
    cal = fit_calibration(layout, samples.field, truth.position, truth.axis, fit_gain=args.gain,
                          fit_moment=args.moment, fit_position=args.positions, valid=samples.valid)
    dump_calibration(cal, args.out)
    msg = (f"calibration ({', '.join(cal.fitted)}) from {cal.frames} frames: residual RMS "
           f"{cal.residual_rms * 1e6:.3f} µT (before {cal.residual_rms_before * 1e6:.3f} µT)")
    if cal.moment is not None:
        msg += f", moment {cal.moment:.5e} A·m²"
    print(msg + f" -> {args.out}", file=sys.stderr)
    return 0
