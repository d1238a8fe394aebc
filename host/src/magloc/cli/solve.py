"""Localize the magnet in every frame of a samples CSV and write a poses CSV.

Reads a layout (TOML) and samples (CSV, µT), optionally subtracts a background (BG.toml) and applies
a calibration (CAL.toml), fits the 5-DOF pose per frame and writes
t,x,y,z,mx,my,mz,sigma_pos,sigma_angle,residual_rms,iterations,converged,moment,chi2,status
(mm, unit axis, mm, deg, µT) to --out or stdout. A frame whose fit fails gets converged=0 and nan pose.
"""

from __future__ import annotations

import sys

from magloc.layout import load_layout
from magloc.localize.background import load_background
from magloc.localize.calibration import apply_calibration, load_calibration
from magloc.localize.coldstart import ColdStart
from magloc.localize.solver import solve
from magloc.samples import read_samples, write_poses

_PROGRESS_MIN_FRAMES = 2000


def add_arguments(parser) -> None:
    parser.add_argument("--layout", required=True, help="layout TOML file")
    parser.add_argument("--samples", required=True, help="samples CSV (t in s, field in µT)")
    parser.add_argument("--background", help="background TOML (from `magloc calibrate background`)")
    parser.add_argument("--calibration", help="calibration TOML (from `magloc calibrate`)")
    parser.add_argument("--out", help="poses CSV to write (default: stdout)")
    parser.add_argument(
        "--mode",
        choices=("batch", "track"),
        default="batch",
        help="batch: cold start every frame; track: warm start from the previous pose (default: batch)",
    )
    parser.add_argument("--fit-moment", action="store_true", help="also estimate the moment magnitude")
    parser.add_argument(
        "--fit-background", action="store_true", help="also estimate a uniform background field per frame"
    )
    parser.add_argument(
        "--side",
        choices=("above", "below", "both"),
        default="above",
        help="side of a planar array searched by the cold start (default: above, +z)",
    )
    parser.add_argument(
        "--nan",
        choices=("raise", "mask"),
        default="raise",
        help="missing/NaN sample values: raise an error, or exclude that sensor in that frame",
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")


def _progress_bar(done: int, total: int) -> None:
    width = 30
    k = int(width * done / max(total, 1))
    end = "\n" if done >= total else ""
    print(f"\rsolving [{'#' * k}{'.' * (width - k)}] {done}/{total} frames", end=end, file=sys.stderr, flush=True)


def run(args) -> int:
    layout = load_layout(args.layout)
    samples = read_samples(args.samples, layout, nan_policy=args.nan)
    cal = load_calibration(args.calibration, layout) if args.calibration else None
    bg = load_background(args.background, layout) if args.background else None
    field, layout = apply_calibration(layout, samples.field, cal, bg)
    F = field.shape[0]
    progress = None if args.no_progress or F < _PROGRESS_MIN_FRAMES else _progress_bar
    cold = ColdStart(layout, fit_background=args.fit_background, side=args.side)
    sol = solve(
        layout,
        field,
        valid=samples.valid,
        mode=args.mode,
        fit_moment=args.fit_moment,
        fit_background=args.fit_background,
        cold_start=cold,
        progress=progress,
    )
    write_poses(args.out, samples.t, sol)
    failed = int((~sol.converged).sum())
    if failed:
        print(f"magloc solve: {failed} of {F} frames did not converge (converged=0 rows)", file=sys.stderr)
    return 0
