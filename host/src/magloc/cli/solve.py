"""Localize the magnet in every frame of a samples CSV and write a poses CSV.

Reads a layout (TOML) and samples (CSV, µT; or a board's recording, --recording), optionally removes the
sensors' thermal drift (THERMAL.toml, from each sensor's temperature in °C), subtracts a background
(BG.toml) and applies a calibration (CAL.toml), fits the 5-DOF pose per frame and writes
t,x,y,z,mx,my,mz,sigma_pos,sigma_angle,residual_rms,iterations,converged,moment,chi2,status
(mm, unit axis, mm, deg, µT) to --out or stdout. A frame whose fit fails gets converged=0 and nan pose.

A layout with several magnets ([[magnet]] tables) is fitted jointly and written in long format (one
row per frame and magnet, `magnet` column; see magloc.tables). With --mode track, --motion cv runs the
constant-velocity filter and reports filtered poses: its process noise (--accel-noise, --angular-noise)
is estimated from the recording when neither is given; --smooth smooths the whole recording.
"""

from __future__ import annotations

import contextlib
import math
import sys
from types import SimpleNamespace

import numpy as np

from magloc.atomicio import atomic_output
from magloc.errors import InputError
from magloc.localize.calibration.background import load_background
from magloc.localize.calibration.result import apply_calibration, load_calibration, user_frame
from magloc.localize.calibration.thermal import load_thermal
from magloc.localize.fit.acceptance import BAD_FIT, NO_MAGNET
from magloc.localize.fit.coldstart import ColdStart
from magloc.localize.fit.crlb import load_solvable_layout
from magloc.localize.fit.joint import ILL_CONDITIONED, joint_cold_start, solve_joint
from magloc.localize.solving import solve
from magloc.localize.tracking.motion import MOTIONS, MotionModel
from magloc.localize.tracking.multi import track
from magloc.localize.tracking.tracker import Tracker
from magloc.localize.tracking.tuning import estimate_motion_model
from magloc.tables import add_rows_argument, iter_samples, read_samples, row_mask, write_poses
from magloc.validate import positive_int

_PROGRESS_MIN_FRAMES = 2000
_POOR_CHI2 = 3.0  # chi²/dof above this: the model (or the number of magnets) does not fit the data


def add_arguments(parser) -> None:
    parser.add_argument("--layout", required=True, help="layout TOML file")
    src = parser.add_mutually_exclusive_group(required=True)
    src.add_argument("--samples", help="samples CSV (t in s, field in µT; optional s<id>_t columns: temperature in °C)")
    src.add_argument(
        "--recording",
        help="a .mlrec recording (`magloc run --record`, `magloc record`) or raw capture of the board, "
        "instead of --samples: its cycles, each with every sensor's last temperature (TEMP frames, °C)",
    )
    parser.add_argument("--background", help="background TOML (from `magloc calibrate background`)")
    parser.add_argument(
        "--thermal",
        help="thermal drift TOML (from `magloc calibrate thermal`): the offsets' drift (µT) at each sensor's "
        "temperature (°C) is subtracted first; needs temperatures in the samples",
    )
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
        "--fit-background",
        action="store_true",
        help="also estimate a uniform background field per frame (one per sensor group when the layout names "
        "groups; on by default when the calibration fitted a background)",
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
    add_motion_arguments(parser)
    parser.add_argument(
        "--chunk-rows",
        type=positive_int,
        default=5000,
        help="--mode track: rows of samples read and solved at a time, poses written as they come "
        "(bounds memory; the poses do not depend on it) (default: %(default)s)",
    )
    parser.add_argument(
        "--smooth",
        action="store_true",
        help="with --motion cv: smooth the whole recording (Rauch-Tung-Striebel): each pose from the frames "
        "before and after it",
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    add_rows_argument(parser)
    add_frame_arguments(parser)


def add_frame_arguments(parser) -> None:
    """--frame and --point (solve, run, replay)."""
    parser.add_argument(
        "--frame",
        choices=("reference", "array"),
        default=None,
        help="frame of the poses: the reference's (default when the calibration has a registration or tool) "
        "or the array's",
    )
    parser.add_argument(
        "--point",
        choices=("tracked", "magnet"),
        default=None,
        help="the reference's tracked point and axis (default with a calibrated tool) or the magnet's centre and axis",
    )


def add_motion_arguments(parser) -> None:
    """--motion, --accel-noise, --angular-noise (shared by solve, run, replay)."""
    parser.add_argument(
        "--motion",
        choices=MOTIONS,
        default="none",
        help="tracking motion model: none (frame by frame) or cv (constant-velocity filter) (default: none)",
    )
    parser.add_argument(
        "--accel-noise",
        type=float,
        default=None,
        help="cv process noise: white-acceleration spectral density, m/s²/√Hz (default: `solve` and `replay --smooth` "
        f"estimate it from the recording, `run` and `replay` take {MotionModel.accel})",
    )
    parser.add_argument(
        "--angular-noise",
        type=float,
        default=None,
        help="cv process noise of the axis: angular-acceleration spectral density, deg/s²/√Hz (default: estimated "
        f"by `solve` and `replay --smooth`, {math.degrees(MotionModel.angular):.0f} for `run` and `replay`)",
    )


def motion_model(args) -> MotionModel:
    """The --accel-noise / --angular-noise options as a MotionModel (SI); an option not given keeps the
    model's default."""
    accel = MotionModel.accel if args.accel_noise is None else args.accel_noise
    angular = MotionModel.angular if args.angular_noise is None else math.radians(args.angular_noise)
    return MotionModel(accel=accel, angular=angular)


def background_on(args, cal) -> bool:
    """Fit a background per frame (one per sensor group when the layout names groups): with
    --fit-background, or when the calibration fitted a drift (the field has one: fit it here too,
    in the single-frame fits and the motion filter alike)."""
    drift = cal is not None and "background" in cal.fitted
    return bool(args.fit_background) or drift


def _progress_bar(done: int, total: int) -> None:
    width = 30
    k = int(width * done / max(total, 1))
    end = "\n" if done >= total else ""
    print(f"\rsolving [{'#' * k}{'.' * (width - k)}] {done}/{total} frames", end=end, file=sys.stderr, flush=True)


def run(args) -> int:
    layout = load_solvable_layout(args.layout)
    cal = load_calibration(args.calibration, layout) if args.calibration else None
    bg = load_background(args.background, layout) if args.background else None
    thermal = load_thermal(args.thermal, layout) if args.thermal else None
    if args.smooth and (args.motion != "cv" or args.mode != "track"):
        raise InputError(
            "Input --smooth needs --mode track --motion cv; instead received "
            f"--mode {args.mode} --motion {args.motion}."
        )
    if args.mode == "track" and args.motion == "none" and layout.magnet_labels == ("0",) and args.samples:
        return _run_stream(args, layout, cal, bg, thermal)
    if args.recording is not None:
        from magloc.live.collect import samples_from_recording

        samples = samples_from_recording(args.recording, layout)
    else:
        samples = read_samples(args.samples, layout, nan_policy=args.nan)
    samples = samples.take(row_mask(args.rows, len(samples.t)))
    tally = _Thermal(thermal, args.recording or args.samples)
    field, layout = apply_calibration(layout, tally.correct(samples), cal, bg)
    tally.report()
    F = field.shape[0]
    progress = None if args.no_progress or F < _PROGRESS_MIN_FRAMES else _progress_bar
    fit_bg = background_on(args, cal)
    if args.motion != "none" and args.mode != "track":
        raise InputError(f"Input --motion {args.motion} needs --mode track; instead received --mode {args.mode}.")
    joint = layout.magnet_labels != ("0",) or args.motion != "none"  # K > 1 or named: long format
    cold = joint_cold_start(layout, fit_background=fit_bg, group_background=True, side=args.side)  # K = 1: ColdStart's
    if joint:
        return _run_joint(args, layout, samples, field, cold, progress, fit_bg)
    sol = solve(
        layout,
        field,
        valid=samples.valid,
        mode=args.mode,
        fit_moment=args.fit_moment,
        fit_background=fit_bg,
        group_background=True,
        cold_start=cold,
        progress=progress,
    )
    sol, frame = user_frame(sol, cal, args.frame, args.point)
    write_poses(args.out, samples.t, sol, frame)
    bad = np.flatnonzero(np.asarray(sol.status) == BAD_FIT)[:_PROBE_FRAMES]
    report(F, sol, None, _Probe(args, cal, bg, layout, field[bad], samples.valid[bad]))
    return 0


def _run_stream(args, layout, cal, bg, thermal=None) -> int:
    """One magnet, --mode track: read --chunk-rows rows at a time, track on (the tracker's state carries
    over, so the poses are those of the whole file), write each block's poses as it is done. --out is a
    temporary file renamed over the old one at the end: a failure part-way leaves the old file as it was."""
    chunks = iter_samples(args.samples, layout, nan_policy=args.nan, chunk_rows=args.chunk_rows)
    first = next(chunks, None)  # the header is checked before any output is created
    drift = _Thermal(thermal, args.samples)
    if first is not None:
        drift.check(first)
    no_frames, clayout = apply_calibration(layout, np.zeros((0, layout.n_sensors, 3)), cal, bg)
    fit_bg = background_on(args, cal)
    tracker = Tracker(
        clayout,
        fit_moment=args.fit_moment,
        fit_background=fit_bg,
        group_background=True,
        cold_start=ColdStart(clayout.single(0), fit_background=fit_bg, group_background=True, side=args.side),
    )
    done, read, tally = 0, 0, []  # poses written, rows read
    probe = _Probe(args, cal, bg, clayout, np.zeros((0, layout.n_sensors, 3)), np.zeros((0, layout.n_sensors), bool))
    show = not args.no_progress

    def progress(k):
        if show and done + k >= _PROGRESS_MIN_FRAMES:
            print(f"\rsolving: {done + k} frames", end="", file=sys.stderr, flush=True)

    with contextlib.ExitStack() as stack:
        fh = sys.stdout if args.out in (None, "-") else stack.enter_context(atomic_output(args.out))
        empty, frame = user_frame(tracker.run(no_frames), cal, args.frame, args.point)
        write_poses(fh, np.zeros(0), empty, frame)  # the header
        block = first
        while block is not None:
            n = len(block.t)
            block = block.take(row_mask(args.rows, n, read))  # parity of the file's row numbers
            read += n
            field, _ = apply_calibration(layout, drift.correct(block), cal, bg)
            sol, _ = user_frame(tracker.run(field, block.valid, progress), cal, args.frame, args.point)
            write_poses(fh, block.t, sol, header=False)
            done += len(block.t)
            tally.append((sol.status, sol.chi2, sol.dof))  # 24 bytes a frame, for the summary only
            probe.keep(field, block.valid, sol.status)
            block = next(chunks, None)
    if show and done >= _PROGRESS_MIN_FRAMES:
        print(file=sys.stderr)
    drift.report()
    cols = [np.concatenate(c) for c in zip(*tally, strict=True)] if tally else [np.zeros(0, int)] * 3
    report(done, SimpleNamespace(status=cols[0], chi2=cols[1], dof=cols[2]), None, probe)
    return 0


def _run_joint(args, layout, samples, field, cold, progress, fit_bg) -> int:
    """K magnets (or the motion filter): joint batch fit or tracking, long-format poses; the background
    (``fit_bg``, :func:`background_on`) per sensor group when the layout names groups, as for one magnet."""
    kw = {"fit_moment": args.fit_moment, "fit_background": fit_bg, "group_background": True}
    if args.mode == "batch":
        sol = solve_joint(layout, field, valid=samples.valid, cold_start=cold, progress=progress, **kw)
        stats = None
    else:
        dt = float(np.median(np.diff(samples.t))) if len(samples.t) > 1 else 0.02
        dt = dt if dt > 0 else 0.02
        model = motion_model(args)
        if args.motion == "cv" and args.accel_noise is None and args.angular_noise is None:
            # the recording's own process noise (maximum likelihood of the filter's innovations)
            model = estimate_motion_model(
                layout, field, samples.t, valid=samples.valid, dt=dt, cold_start=cold, log=_log, **kw
            )
        sol, stats = track(
            layout,
            field,
            t=samples.t,
            valid=samples.valid,
            progress=progress,
            motion=args.motion,
            model=model,
            dt=dt,
            cold_start=cold,
            smooth=args.smooth,
            **kw,
        )
    write_poses(args.out, samples.t, sol)
    F = len(sol)
    report(F, sol, stats)
    return 0


class _Thermal:
    """--thermal on samples: the drift removed at each row's temperatures, and the readings it could not
    correct (no temperature yet) or corrected only to the fitted span's end counted for one warning."""

    def __init__(self, thermal, source):
        self.thermal, self.source = thermal, source
        self.missing = self.clamped = self.total = 0

    def check(self, samples) -> None:
        if self.thermal is not None and samples.temperature is None:
            raise InputError(
                f"{self.source}: no temperatures in it, so --thermal has nothing to correct with: give a recording "
                "of a board that sends TEMP frames (protocol 1.3, temp_every > 0, not burst mode), or samples "
                "with s<id>_t columns (°C)."
            )

    def correct(self, samples):
        """The (F, S, 3) field of ``samples`` (T) less the drift at their temperatures."""
        if self.thermal is None:
            return samples.field
        self.check(samples)
        missing, clamped = self.thermal.outside(samples.temperature)
        self.missing += missing
        self.clamped += clamped
        self.total += samples.temperature.size
        return self.thermal.correct(samples.field, samples.temperature)

    def report(self) -> None:
        th = self.thermal
        if self.missing:
            _log(
                f"warning: --thermal: {self.missing} of {self.total} readings have no temperature yet (before the "
                f"sensor's first TEMP frame): taken as {th.t_ref:.2f} °C, the drift's reference (uncorrected)"
            )
        if self.clamped:
            _log(
                f"warning: --thermal: {self.clamped} of {self.total} readings lie outside the fitted "
                f"{th.t_min:.2f}-{th.t_max:.2f} °C: corrected with the drift at the span's end (record a warm-up "
                "that covers them)"
            )


def _log(message: str) -> None:
    print(f"magloc solve: {message}", file=sys.stderr, flush=True)


# Frames without a pose solved again to find why (a few suffice; they cost a cold start each).
_PROBE_FRAMES = 20


class _Probe:
    """Why frames fit implausibly: a few of them solved again with a uniform background fitted.

    The usual cause of a whole file of implausible chi²/dof is a field the model lacks: the Earth's
    (uniform: a background fitted per frame takes it) or the sensors' offsets (per sensor: only a
    background recorded without the magnet, or a calibration, takes them)."""

    def __init__(self, args, cal, bg, layout, field, valid):
        self.handled = bool(args.fit_background) or cal is not None or bg is not None
        self.joint = layout.magnet_labels != ("0",) or getattr(args, "motion", "none") != "none"
        self.layout, self.side = layout, args.side
        self.field, self.valid = field, valid

    def keep(self, field, valid, status) -> None:
        """Keep the first :data:`_PROBE_FRAMES` implausible frames of a streamed block (calibrated field)."""
        room = _PROBE_FRAMES - len(self.field)
        if room > 0:
            bad = np.flatnonzero(np.asarray(status) == BAD_FIT)[:room]
            self.field = np.concatenate([self.field, field[bad]])
            self.valid = np.concatenate([self.valid, valid[bad]])

    def uniform(self) -> tuple[int, int]:
        """(frames that give a pose with a background fitted, frames tried)."""
        if self.handled or self.joint or not len(self.field):
            return 0, 0
        cold = ColdStart(self.layout.single(0), fit_background=True, group_background=True, side=self.side)
        sol = solve(
            self.layout, self.field, valid=self.valid, fit_background=True, group_background=True, cold_start=cold
        )
        return int(np.count_nonzero(np.asarray(sol.status) > 0)), len(self.field)


def _offset_hint(probe: _Probe | None, what: str) -> str | None:
    """The likely cause of ``what`` (frames fitting implausibly or poorly), in words, or None."""
    if probe is None or probe.handled:
        return None
    good, tried = probe.uniform()
    if tried and good * 2 >= tried:
        return (
            f"{what} in most frames: {good} of {tried} of them, solved again with a background fitted per frame, "
            "give a pose: the samples hold a uniform field the fit lacks (the Earth's, nearby iron). Give "
            "--fit-background, or subtract a background recorded without the magnet (--background BG.toml, from "
            "`magloc calibrate background`)"
        )
    return (
        f"{what} in most frames: most likely an offset left in the samples, uniform (the Earth's field: "
        "--fit-background) or an offset per sensor (subtract a background recorded without the magnet, "
        "--background BG.toml from `magloc calibrate background`, or a calibration, --calibration CAL.toml); else "
        "the layout's noise is too small for the data, or the field is not one magnet's"
    )


def report(F, sol, stats, probe: _Probe | None = None) -> None:
    """Counts on stderr: frames without a pose by cause, frames the model explains poorly, tracking counts;
    with ``probe``, the likely cause when many frames fit implausibly (an offset left in the samples)."""
    st = np.asarray(sol.status)
    failed = int(np.count_nonzero(st <= 0))
    if failed:
        causes = {
            ILL_CONDITIONED: "magnets too close to separate",
            BAD_FIT: "implausible chi²/dof",
            NO_MAGNET: "no magnet",
        }
        parts = [f"{int(np.count_nonzero(st == c))} {what}" for c, what in causes.items() if np.any(st == c)]
        other = failed - sum(int(np.count_nonzero(st == c)) for c in causes)
        parts += [f"{other} not converged"] if other else []
        print(
            f"magloc solve: {failed} of {F} frames without a pose ({', '.join(parts)}; converged=0 rows)",
            file=sys.stderr,
        )
        hint = _offset_hint(probe, "implausible chi²/dof") if np.count_nonzero(st == BAD_FIT) * 2 >= F else None
        if hint is not None:
            print(f"magloc solve: {hint}", file=sys.stderr)
        elif np.any(st == BAD_FIT) or (getattr(sol, "n_magnets", 1) > 1 and np.any(st == NO_MAGNET)):
            print(
                f"magloc solve: is the number of magnets in the layout ({getattr(sol, 'n_magnets', 1)}) right? Too few "
                "leave implausible chi²/dof, too many leave a magnet that explains nothing ('no magnet')",
                file=sys.stderr,
            )
    with np.errstate(divide="ignore", invalid="ignore"):
        poor = int(np.count_nonzero((st > 0) & ~(sol.chi2 / np.maximum(sol.dof, 1) <= _POOR_CHI2)))
    if poor:
        print(
            f"magloc solve: {poor} of {F} frames have chi²/dof > {_POOR_CHI2:g} (the model fits poorly)",
            file=sys.stderr,
        )
        hint = _offset_hint(probe, f"chi²/dof > {_POOR_CHI2:g}") if poor * 2 >= F else None
        if hint is not None:
            print(f"magloc solve: {hint}", file=sys.stderr)
    if stats is not None:
        print(f"magloc solve: tracking: {stats.summary()}", file=sys.stderr)
