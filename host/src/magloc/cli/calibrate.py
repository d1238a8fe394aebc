"""Fit a calibration (CAL.toml) from frames with known poses, or average a background (BG.toml).

  magloc calibrate --layout L --samples S --truth T --out CAL.toml --fit auto
      chooses the terms by cross-validation (a table on stderr: term set, held-out residual in µT,
      held-out position error in mm and angle in degrees), then fits them on every frame with each
      sensor's noise estimated from the residual.
  magloc calibrate --layout L --samples S --truth T --out CAL.toml --fit offset,affine,registration,tool
      fits the listed terms: offset, gain, affine, positions, moment, tilt, registration, tool,
      background (offsets always). --gain, --moment, --positions are shorthands for those terms.
      The truth's x,y,z / mx,my,mz are the reference's tracked point and axis (optional qw,qx,qy,qz:
      the tool's orientation); without registration and tool terms, the magnet's pose in the array frame.
      Refuses to fit what the frames cannot determine, naming it; reports every parameter's 1σ.
  magloc calibrate background --layout L (--samples S | --recording R | --port P) --out BG.toml [--cycles N]
      averages a no-magnet recording per sensor: a samples CSV, a .mlrec recording (or raw capture)
      of the board, or N cycles read live from the board (default 500).
  magloc calibrate thermal [--layout L] (--recording R | --samples S) --out THERMAL.toml [--t-ref C] [--degree D]
      fits each sensor's offset drift against its own temperature (°C, the board's TEMP frames; a samples
      CSV with s<id>_t columns) from a warm-up recorded without the magnet: a polynomial in T - t_ref per
      axis (quadratic over 5 °C or more, else linear), 0 at t_ref (default: the temperature at the
      recording's start). `magloc solve/run/replay --thermal` then subtract it; record the background
      (or calibrate) at t_ref. Default layout: the built-in 4x5 grid.

Units: samples and backgrounds in µT, truth in mm, temperatures in °C, drift coefficients in µT/°C^k.
"""

from __future__ import annotations

import dataclasses
import functools
import sys

import numpy as np

from magloc.errors import InputError
from magloc.live.collect import samples_from_live, samples_from_recording
from magloc.localize.calibration.background import background_moving, dump_background, mean_background
from magloc.localize.calibration.result import dump_calibration, fit_calibration
from magloc.localize.calibration.terms import progress_log
from magloc.localize.fit.crlb import load_solvable_layout
from magloc.tables import add_rows_argument, read_samples, read_truth, row_mask


def add_arguments(parser) -> None:
    parser.add_argument(
        "target",
        nargs="?",
        choices=("background", "thermal"),
        help="`background`: average a no-magnet recording; `thermal`: fit the offsets' drift (µT) against each "
        "sensor's temperature (°C) over a no-magnet warm-up",
    )
    parser.add_argument(
        "--layout", help="layout TOML file (required, except for `thermal`: default the built-in 4x5 grid)"
    )
    src = parser.add_mutually_exclusive_group(required=True)
    src.add_argument(
        "--samples", nargs="+", metavar="S.csv", help="samples CSV (µT); several files are one set of frames"
    )
    src.add_argument(
        "--recording", help="background and thermal: a .mlrec recording or raw capture of the board (µT, °C)"
    )
    src.add_argument("--port", help="background only: read cycles live from this serial port ('auto' to find it)")
    parser.add_argument(
        "--cycles",
        type=int,
        default=None,
        help="background: cycles to average (default 500); thermal: at most this many of the recording's (default all)",
    )
    parser.add_argument(
        "--t-ref",
        type=float,
        default=None,
        metavar="DEGC",
        help="thermal only: temperature, °C, where the drift is 0 (the background's; default: the recording's "
        "first temperature, median over the sensors)",
    )
    parser.add_argument(
        "--degree",
        type=int,
        choices=(1, 2),
        default=None,
        help="thermal only: polynomial degree in T - t_ref (default: 2 over a span of 5 °C or more, else 1)",
    )
    parser.add_argument(
        "--truth",
        nargs="+",
        metavar="T.csv",
        help="truth CSV (t,x,y,z,mx,my,mz; mm), one row per samples row (one file per --samples file, in order); "
        "a row with every pose cell empty is a frame without the magnet",
    )
    parser.add_argument("--out", required=True, help="TOML file to write")
    parser.add_argument(
        "--fit",
        default=None,
        help="terms to fit, comma-separated (offset,gain,affine,positions,moment,tilt,registration,tool,background), "
        "or 'auto' (cross-validated choice)",
    )
    parser.add_argument(
        "--noise",
        choices=("layout", "residual"),
        default=None,
        help="sensor noise for the weights: the layout's, or estimated from the residual (default: residual with "
        "--fit auto, else layout)",
    )
    parser.add_argument("--static", help="background TOML of a static recording: its row-to-row std is the noise")
    parser.add_argument("--folds", type=int, default=3, help="--fit auto: cross-validation folds (default 3)")
    parser.add_argument("--gain", action="store_true", help="also fit per-sensor gains (3 per sensor)")
    parser.add_argument("--moment", action="store_true", help="also fit the magnet moment")
    parser.add_argument("--positions", action="store_true", help="also fit per-sensor position corrections")
    parser.add_argument("--nan", choices=("raise", "mask"), default="raise", help="missing/NaN sample values")
    add_rows_argument(parser)


def run(args) -> int:
    if args.target == "thermal":
        return _thermal(args)
    if args.layout is None:
        raise InputError("Input --layout is required (the layout TOML file of the array).")
    layout = load_solvable_layout(args.layout)
    if args.target != "background" and args.samples is None:
        raise InputError(
            "Input --samples is required to fit a calibration (--recording and --port are for "
            "`magloc calibrate background`)."
        )
    args.cycles = 500 if args.cycles is None else args.cycles
    if args.cycles < 1:
        raise InputError(f"Input --cycles must be at least 1; instead received {args.cycles}.")
    if args.samples is not None:
        source = ", ".join(args.samples)
        parts = [read_samples(p, layout, nan_policy=args.nan) for p in args.samples]
        keep = [row_mask(args.rows, len(p.t)) for p in parts]  # each file's rows counted from its first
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
        if args.samples:
            samples = _joined([p.take(k) for p, k in zip(parts, keep, strict=True)])
        else:
            samples = samples.take(row_mask(args.rows, len(samples.t)))
        magnet = _magnet_in(samples, layout, source)  # refuses a magnet that moved; warns of a still one
        bg = mean_background(samples, source=source)
        dump_background(bg, args.out)
        print(
            f"background from {bg.frames} rows: mean |B| {np.linalg.norm(bg.field, axis=1).mean() * 1e6:.2f} µT, "
            f"row-to-row std {bg.std.mean() * 1e6:.3f} µT (mean over axes) -> {args.out}",
            file=sys.stderr,
        )
        moving = background_moving(bg, layout)
        if moving:
            print(f"magloc: warning: {moving}", file=sys.stderr)
        if magnet:
            print(f"magloc: warning: {magnet}", file=sys.stderr)
        return 0
    if args.truth is None:
        raise InputError("Input --truth is required to fit a calibration (or use `magloc calibrate background`).")
    if len(args.truth) != len(args.samples):
        raise InputError(
            f"Input --truth must name one file per --samples file ({len(args.samples)}); instead received "
            f"{len(args.truth)}."
        )
    truths = []
    for spath, tpath, smp in zip(args.samples, args.truth, parts, strict=True):
        truth = read_truth(tpath)
        if truth.t.shape != smp.t.shape:
            raise InputError(
                f"{tpath}: {truth.t.size} rows but {spath} has {smp.t.size}; truth and samples must match row by row."
            )
        off = np.flatnonzero(np.abs(truth.t - smp.t) > 1e-3)
        if off.size:
            raise InputError(
                f"{tpath}: row {off[0] + 1} has t = {truth.t[off[0]]!r} but {spath} has "
                f"{smp.t[off[0]]!r}; truth and samples must match row by row."
            )
        truths.append(truth)
    from magloc.localize.calibration.threads import one_blas_thread

    # after the row-by-row checks: the files are matched whole
    samples = _joined([p.take(k) for p, k in zip(parts, keep, strict=True)])
    truth = _joined([p.take(k) for p, k in zip(truths, keep, strict=True)])
    with one_blas_thread():
        _fit(args, layout, samples, truth)
    return 0


def _thermal(args) -> int:
    """`magloc calibrate thermal`: the offsets' drift against temperature from a no-magnet warm-up."""
    from magloc.device.flash import resolve_layout
    from magloc.localize.calibration.thermal import dump_thermal, fit_thermal

    layout = resolve_layout(args.layout)
    if args.port is not None:
        raise InputError(
            "Input --port is not for `calibrate thermal`: a warm-up takes minutes; record it "
            "(magloc record --port P --out WARM.mlrec) and give --recording WARM.mlrec."
        )
    if args.cycles is not None and args.cycles < 1:
        raise InputError(f"Input --cycles must be at least 1; instead received {args.cycles}.")
    if args.recording is not None:
        source = args.recording
        samples = samples_from_recording(args.recording, layout, args.cycles)
    else:
        source = ", ".join(args.samples)
        samples = _joined([read_samples(p, layout, nan_policy=args.nan) for p in args.samples])
        samples = samples.take(slice(None, args.cycles))
    samples = samples.take(row_mask(args.rows, len(samples.t)))
    if samples.temperature is None:
        raise InputError(
            f"{source}: no temperatures in it: a thermal fit needs each sensor's temperature (a board with "
            "protocol 1.3 and temp_every > 0, not in burst mode; in a samples CSV the s<id>_t columns, °C)."
        )
    th = fit_thermal(
        samples.field,
        samples.temperature,
        samples.valid,
        ids=layout.ids,
        noise=layout.noise,
        t_ref=args.t_ref,
        degree=args.degree,
        source=source,
    )
    # With the drift removed the recording is a background's: refused as one if a magnet moved in it.
    corrected = dataclasses.replace(samples, field=th.correct(samples.field, samples.temperature))
    magnet = _magnet_in(corrected, layout, source)
    dump_thermal(th, args.out)
    at_max = th.drift(np.full(layout.n_sensors, th.t_max))
    print(
        f"thermal drift from {th.frames} rows, {th.t_min:.2f}-{th.t_max:.2f} °C, degree {th.degree}, 0 at "
        f"{th.t_ref:.2f} °C: at {th.t_max:.2f} °C {np.sqrt(np.mean(at_max**2)) * 1e6:.2f} µT RMS "
        f"(largest {np.abs(at_max).max() * 1e6:.2f} µT); residual {np.sqrt(np.mean(th.residual_rms**2)) * 1e6:.3f} "
        f"µT RMS -> {args.out}",
        file=sys.stderr,
    )
    if magnet:
        print(f"magloc: warning: {magnet}", file=sys.stderr)
    return 0


# Frames of a background recording localized to look for a magnet (a cold start each: ~0.05 s).
_MAGNET_PROBE_FRAMES = 30
# The probe's poses scatter about their median by their own 1σ when the magnet is still (the median
# of distance / σ is about 1.5 for 3-D Gaussian errors); beyond this it moved during the recording.
_MAGNET_MOVED_SIGMAS = 4.0


def _magnet_in(samples, layout, source: str) -> str | None:
    """Look for the magnet in a background recording: localize a few frames spread over it, with a
    uniform background fitted (the Earth's field is what a background holds).

    A magnet found in most of them and moving: refused (its mean would be subtracted from every
    later frame). Found but still: a warning (a parked magnet and fixed iron look alike; iron
    belongs to the background), returned for after the file is written.
    """
    from magloc.localize.fit.coldstart import ColdStart
    from magloc.localize.solving import solve

    F = samples.field.shape[0]
    idx = np.unique(np.linspace(0, F - 1, min(F, _MAGNET_PROBE_FRAMES)).round().astype(int))
    field = np.where(samples.valid[idx][..., None], samples.field[idx], 0.0)
    cold = ColdStart(layout.single(0), fit_background=True, group_background=True, side="both")
    sol = solve(layout, field, valid=samples.valid[idx], fit_background=True, group_background=True, cold_start=cold)
    found = np.asarray(sol.status) > 0
    if found.sum() * 2 <= idx.size:
        return None
    pos = sol.position[found]
    centre = np.median(pos, axis=0)
    dist = np.linalg.norm(pos - centre, axis=1)
    spread = float(np.max(dist))
    where = ", ".join(f"{v * 1e3:.0f}" for v in centre)
    if np.median(dist / np.maximum(sol.sigma_position[found], 1e-6)) > _MAGNET_MOVED_SIGMAS:
        raise InputError(
            f"{source}: a magnet is in this background recording: {int(found.sum())} of {idx.size} frames spread "
            f"over it localize one, around ({where}) mm and moving by up to {spread * 1e3:.0f} mm. A background "
            "is recorded without the magnet: take it far from the array and record again (no file written)."
        )
    return (
        f"{int(found.sum())} of {idx.size} frames spread over {source} localize a magnet at ({where}) mm, "
        "not clearly moving (its poses scatter within their 1σ): "
        "if the magnet was there, take it away and record the background again; if it is fixed iron near the "
        "array, it rightly belongs to the background."
    )


def _joined(parts):
    """One Samples or Truth of the files' rows in order."""
    if len(parts) == 1:
        return parts[0]
    first = parts[0]
    cat = {}
    for f in dataclasses.fields(first):
        vals = [getattr(p, f.name) for p in parts]
        if f.name == "ids":
            cat[f.name] = vals[0]
        elif f.name == "temperature" and any(v is None for v in vals):
            cat[f.name] = None  # files without temperatures: the rows have none (a thermal fit refuses that)
        elif any(v is None for v in vals):
            if not all(v is None for v in vals):
                raise InputError("Input truth files must all give the tool's orientation (qw,qx,qy,qz) or none.")
            cat[f.name] = None
        else:
            cat[f.name] = np.concatenate(vals)
    return type(first)(**cat)


def _terms(args) -> tuple | None:
    """The requested terms (None for auto)."""
    from magloc.localize.calibration.terms import check_terms

    if args.fit == "auto":
        return None
    terms = tuple(t.strip() for t in args.fit.split(",") if t.strip()) if args.fit else ()
    terms = check_terms(terms)
    return terms + ("gain",) * args.gain + ("moment",) * args.moment + ("positions",) * args.positions


def _fit(args, layout, samples, truth) -> None:
    import time

    from magloc.localize.calibration.background import load_background
    from magloc.localize.calibration.crossval import GROSS_M, HEADER, cross_validate, localized_errors
    from magloc.localize.calibration.terms import Known

    if args.folds < 2:
        raise InputError(f"Input --folds must be at least 2; instead received {args.folds!r}.")
    terms = _terms(args)
    began = time.monotonic()
    known = Known(truth.position, truth.axis, truth.quaternion)
    _check_frames(terms, layout, samples, known, args.folds)
    noise = args.noise or ("residual" if terms is None else "layout")
    if args.static:
        static = load_background(args.static, layout)
        if np.any(static.std <= 0):
            raise InputError(f"{args.static}: the static recording's std must be positive for every sensor axis.")
        layout = layout.replace(noise=np.sqrt(np.mean(static.std**2, axis=1)))
        noise = "layout"
    start, baseline = None, None
    if terms is None:
        progress_log(f"cross-validating {args.folds} folds over {samples.t.size} frames")
        rows, terms, start = cross_validate(
            layout, samples.field, samples.valid, known, folds=args.folds, log=progress_log
        )
        print("\n".join([HEADER] + [r.line() for r in rows]), file=sys.stderr)
        baseline = next((r for r in rows if r.terms == ("offset",) and r.refused is None), None)
        progress_log(
            f"chose {'+'.join(terms)} (smallest held-out median position error); {time.monotonic() - began:.1f} s; "
            "fitting it on every frame"
        )
    if "background" in terms and layout.groups is None:
        progress_log(
            "note: the layout names no sensor groups, so the drift is fitted as one background for all sensors; "
            'with sensors of different kinds, give each [[sensor]] its kind (group = "mmc", ...) to fit one per kind'
        )
    fit = functools.partial(
        fit_calibration,
        layout,
        samples.field,
        truth.position,
        truth.axis,
        quaternion=truth.quaternion,
        valid=samples.valid,
        estimate_noise_from_residual=noise == "residual",
        log=progress_log,
    )
    cal = fit(terms=terms, start=start)
    err = localized_errors(layout, cal, samples.field, samples.valid, known)
    if baseline is not None and terms != ("offset",) and np.median(err) > baseline.position_median:
        # the chosen set's final fit does worse than offsets alone did on held-out frames: never write that
        progress_log(
            f"warning: the fit of {'+'.join(terms)} on every frame localizes them a median "
            f"{np.median(err) * 1e3:.2f} mm from the truth, worse than offsets alone did on held-out frames "
            f"({baseline.position_median * 1e3:.2f} mm); writing offsets alone"
        )
        cal = fit(terms=("offset",))
        err = localized_errors(layout, cal, samples.field, samples.valid, known)
    _check(err, GROSS_M)
    dump_calibration(cal, args.out)
    print(describe(cal), file=sys.stderr)
    progress_log(f"{time.monotonic() - began:.1f} s -> {args.out}")


# A registration or tool offset starts from the frames localized from the readings alone; fewer than
# this many and it cannot (magloc.localize.calibration.start.initial_frame: must match its limit).
_MIN_LOCALIZED = 6


def _check_frames(terms, layout, samples, known, folds) -> None:
    """Refuse, before any fit, frames too few for the terms: the fit would match them exactly (a
    residual of 0.000 µT says nothing) or fail deep inside with a message about something else."""
    from magloc.localize.calibration.terms import Plan, normalize_terms

    F = samples.field.shape[0]
    with_magnet = int(known.present.sum())
    if terms is None:  # --fit auto: every fold's fit must have enough frames for the registration
        need = -(-_MIN_LOCALIZED * folds // (folds - 1))
        if with_magnet < need:
            raise InputError(
                f"--fit auto cross-validates {folds} folds: with {with_magnet} frames with the magnet each fit sees "
                f"about {with_magnet * (folds - 1) // folds}, too few to choose the terms (a registration needs "
                f"{_MIN_LOCALIZED}). Record at least {need} (dozens, at poses spread over the volume, are better), "
                "or fit listed terms (--fit offset,...)."
            )
        return
    terms = normalize_terms(terms)
    n = Plan.make(terms, layout.n_sensors, F, len(layout.group_names), True).n
    readings = int(samples.valid.sum()) * 3
    if readings <= n:
        raise InputError(
            f"{F} frame{'s' * (F != 1)} give{'s' * (F == 1)} {readings} equations (readings) for {n} unknowns "
            f"({', '.join(terms)}): the fit would match them exactly, with nothing left to check it (a residual "
            "of 0). Record more frames (with the magnet at varied poses), or fit fewer terms."
        )
    frame_terms = [t for t in ("registration", "tool") if t in terms]
    if frame_terms and with_magnet < _MIN_LOCALIZED:
        raise InputError(
            f"{' and '.join(frame_terms)} needs at least {_MIN_LOCALIZED} frames with the magnet; the truth has "
            f"{with_magnet}. Record more frames at varied poses, or fit without {' and '.join(frame_terms)}."
        )


def _check(err, gross) -> None:
    """The frames localized with the new calibration, against their truth (stderr); a loud warning when
    most lie far from it: the truth is likely another recording's, or rows are shifted."""
    med = float(np.median(err))
    with np.errstate(invalid="ignore"):
        p90 = float(np.percentile(err, 90, method="higher"))
    progress_log(
        f"check: the {err.size} frames with the magnet, localized with this calibration from a cold start, lie a "
        f"median {med * 1e3:.3f} mm (p90 {p90 * 1e3:.3f} mm) from the truth; {int(np.sum(err > gross))} more than "
        f"{gross * 1e3:.0f} mm (in-sample)"
    )
    if not med <= gross:
        progress_log(
            "WARNING: most frames lie far from their truth: the truth may belong to another recording or be "
            "shifted by rows, or the layout's sensor positions, axes or units are wrong. The calibration is "
            "written, but check it before use."
        )


def describe(cal) -> str:
    """The calibration's headline values with their 1σ (for stderr)."""
    sig = cal.sigma
    out = [
        f"calibration ({', '.join(cal.fitted)}) from {cal.frames} frames: residual RMS "
        f"{cal.residual_rms * 1e6:.3f} µT (before {cal.residual_rms_before * 1e6:.3f} µT)"
    ]
    if cal.moment is not None:
        out.append(f"  moment {cal.moment:.5e} ± {sig.get('moment', np.nan):.1e} A·m²")
    f = cal.frame
    if "registration" in cal.fitted:
        from magloc.localize.calibration.reference import matrix_rotvec

        ang = np.degrees(np.linalg.norm(matrix_rotvec(f.rotation)))
        t = f.translation * 1e3
        st = sig.get("translation", np.full(3, np.nan)) * 1e3
        out.append(
            f"  registration {ang:.3f}° ± {np.degrees(sig.get('rotation', np.nan)):.3f}°, translation "
            + ", ".join(f"{a:.3f}±{b:.3f}" for a, b in zip(t, st))
            + " mm"
        )
    if "tool" in cal.fitted:
        out.append(f"  tool point {f.along * 1e3:.3f} ± {sig.get('along', np.nan) * 1e3:.3f} mm ahead of the magnet")
        if "across" in sig:
            out.append(f"  across {f.across[0] * 1e3:.3f}, {f.across[1] * 1e3:.3f} mm (± {sig['across'][0] * 1e3:.3f})")
    if "tilt" in cal.fitted:
        out.append(
            f"  magnetic axis tilted {np.degrees(np.linalg.norm(f.tilt)):.3f}° ± {np.degrees(sig['tilt'].max()):.3f}° "
            "from the tracked axis"
        )
    if "matrix" in sig:
        dev = np.abs(cal.matrix - np.eye(3)).max()
        fitted = sig["matrix"][sig["matrix"] > 0]  # a gain fit has no off-diagonal entries: not 1σ of 0
        med = float(np.median(fitted)) if fitted.size else float("nan")
        out.append(f"  sensor matrices: largest deviation from identity {dev:.4f} (median 1σ {med:.2g})")
    if "offset" in sig:
        out.append(
            f"  offsets: RMS {np.sqrt(np.mean(cal.offset**2)) * 1e6:.3f} µT "
            f"(median 1σ {np.median(sig['offset']) * 1e6:.4f} µT)"
        )
    if "position_correction" in sig:
        out.append(
            f"  position corrections: RMS {np.sqrt(np.mean(cal.position_correction**2)) * 1e3:.3f} mm "
            f"(median 1σ {np.median(sig['position_correction']) * 1e3:.3f} mm)"
        )
    if cal.roll_spread is not None:
        out.append(
            f"  the tool turned about its axis by {np.degrees(cal.roll_spread):.2f}° RMS (around "
            f"{np.degrees(f.roll):.2f}° from a swing without twist); poses give the tracked point at the mean"
        )
    if cal.background_rms is not None:
        out.append(
            "  per-frame background RMS " + ", ".join(f"{b * 1e6:.3f}" for b in cal.background_rms) + " µT by group"
        )
    if cal.noise is not None:
        out.append(
            f"  noise estimated from the residual: {np.min(cal.noise) * 1e6:.3f}–{np.max(cal.noise) * 1e6:.3f} µT"
        )
    return "\n".join(out)
