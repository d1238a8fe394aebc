"""``--fit auto``: choose the calibration terms by K-fold cross-validation over the known-pose frames.

A ladder of term sets, each adding what real set-ups get wrong, is fitted on K−1 folds and scored on
the held-out fold: the residual at the known pose (µT) and the error of a pose fitted with that
calibration against the reference's tracked point and axis (mm, °). Every fold sees every kind of pose
(:func:`fold_labels`), so a term that only some poses determine is not refused for a fold's want of
them. The set with the smallest median held-out position error wins and is refitted on every frame,
with each sensor's noise estimated from the residual; offsets alone are on the ladder, so the choice
never localizes the held-out frames worse than they do. A set whose terms the frames cannot determine
is refused with the reason; when every set is refused, or even the best leaves most held-out frames
gross, the cross-validation fails with the table and the likely causes.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from magloc.errors import LocalizationError
from magloc.layout import Layout
from magloc.localize.calibration.reference import ToolFrame, mean_direction
from magloc.localize.calibration.result import (
    apply_calibration,
    calibration_from_fit,
    check_uncertainty,
    settle_roll,
)
from magloc.localize.calibration.start import initial_frame
from magloc.localize.calibration.terms import Known, Plan, fit_terms, normalize_terms, transfer
from magloc.localize.fit.unknowns import predict

__all__ = ["GROSS_M", "CVRow", "cross_validate", "fold_labels", "ladder", "localized_errors", "merged_start"]


# The registration and tool need a start from the data (magloc.localize.calibration.start); the other sets
# start from the identity frame: the truth is in the array frame (a jig), or they are refused.
_FRAME_TERMS = ("registration", "tool")


def ladder() -> list[tuple]:
    """Candidate term sets, simplest first: offsets alone (the baseline no choice may do worse than),
    then the moment, per-sensor matrices and the drift with the truth in the array frame (a jig), then
    the same with a registration and the tool (an optical tracker, a robot). The tool term has its
    across-axis part; the background is one per sensor group."""
    base = ("offset", "moment")
    frame = base + _FRAME_TERMS
    return [
        ("offset",),
        base,
        base + ("gain", "background"),
        base + ("affine", "background"),
        frame,
        frame + ("gain", "tilt", "background"),
        frame + ("affine", "tilt", "background"),
        frame + ("affine", "tilt", "positions", "background"),
    ]


def fold_labels(known: Known, folds: int) -> np.ndarray:
    """Each frame's fold (F,) in ``0 .. folds − 1``, such that every fold sees every kind of pose.

    The kinds are the tracked axis's directions (frames within :data:`_KIND_DEG` of a kind's first
    frame), unless there are so many that each would have fewer than two frames per fold (a magnet
    that turns continuously: one kind). Each kind's frames, in order, are cut into runs of about an
    eighth of a fold, dealt to the folds in turn: a fold sees every kind, and every part of the
    recording, without being a random sample of neighbouring frames.
    """
    a = np.asarray(known.axis, float)
    F = len(a)
    if known.present.sum() < folds:
        raise LocalizationError(
            f"--fit auto needs at least {folds} frames with the magnet for {folds} folds; instead received "
            f"{int(known.present.sum())}."
        )
    kind = np.full(F, -1)
    heads = []
    cos = np.cos(np.radians(_KIND_DEG))
    absent = ~known.present
    for f in range(F):
        if absent[f]:  # frames without the magnet: a kind of their own, below
            continue
        for k, h in enumerate(heads):
            if a[f] @ h >= cos:
                kind[f] = k
                break
        else:
            kind[f] = len(heads)
            heads.append(a[f])
    if len(heads) * 2 * folds > F:
        kind[:] = 0
    kind[absent] = len(heads)
    labels = np.empty(F, int)
    for k in np.unique(kind):
        rows = np.flatnonzero(kind == k)
        run = max(1, len(rows) // (8 * folds))
        labels[rows] = (np.arange(len(rows)) // run) % folds
    return labels


_KIND_DEG = 30.0


@dataclass(frozen=True)
class CVRow:
    """One term set's held-out figures (SI), or the reason it was refused."""

    terms: tuple
    residual: float = np.nan  # T RMS at the known poses
    position_median: float = np.nan  # m
    position_p90: float = np.nan  # m
    angle_median: float = np.nan  # rad
    gross: int = 0  # held-out frames > 10 mm or > 20°
    refused: str | None = None

    def line(self) -> str:
        name = "+".join(t for t in self.terms)
        if self.refused:
            return f"{name:<62} refused: {self.refused}"
        return (
            f"{name:<62} {_cell(self.residual * 1e6)} µT {_cell(self.position_median * 1e3)} "
            f"{_cell(self.position_p90 * 1e3)} mm {np.degrees(self.angle_median):7.3f}° {self.gross:5d}"
        )


def _cell(v: float) -> str:
    """A table cell of 8 characters: a fit gone far off shows as such, not as 20 digits."""
    return f"{v:8.3f}" if abs(v) < 1e5 else f"{'>1e5':>8}" if np.isfinite(v) else f"{'none':>8}"


HEADER = f"{'term set':<62} {'held-out residual':>11} {'median':>8} {'p90':>8}    {'angle':>7}  gross"


def held_out_errors(layout: Layout, cal, raw, valid, known: Known):
    """Residual at the known pose and the pose error of fits with ``cal``, on held-out frames."""
    from magloc.localize.fit.solver import levenberg_marquardt

    field, lay = apply_calibration(layout, raw, cal)
    c, u = known.to_array(cal.frame)
    B = predict(lay.positions, lay.rotations, c, u, np.full(len(c), lay.moment), magnet=lay.magnet)
    ok = valid[..., None] & np.isfinite(field)
    res = np.where(ok, field - B, 0.0)
    bg = "background" in cal.fitted
    if bg:  # the per-frame drift is unknown on a held-out frame: remove each group's mean residual
        for g in range(len(layout.group_names)):
            m = ok[..., 0] & (layout.group_index == g)[None]
            mean = np.einsum("fs,fsi->fi", m, res) / np.maximum(m.sum(1), 1)[:, None]
            res = res - m[..., None] * mean[:, None, :]
    resid = float(np.sqrt(np.mean(res[ok] ** 2)))
    from magloc.localize.fit.unknowns import Unknowns

    unknowns = Unknowns.for_layout(lay, fit_background=bg)  # as solve fits it: per sensor group
    sol = levenberg_marquardt(lay, field, c, u, valid=valid, unknowns=unknowns, max_iter=50)
    point, axis = cal.frame.to_reference(sol.position, sol.axis)
    perr = np.linalg.norm(point - known.point, axis=1)
    aerr = np.arccos(np.clip(np.einsum("fi,fi->f", axis, known.axis), -1, 1))
    perr = np.where(sol.converged, perr, np.inf)
    on = known.present  # a frame without the magnet has no pose to score
    return resid, perr[on], aerr[on]


def localized_errors(layout: Layout, cal, raw, valid, known: Known) -> np.ndarray:
    """How far poses localized with ``cal`` from a cold start (as ``magloc solve`` does) lie from the
    truth (m, frames with the magnet; inf where no pose): the check that the truth belongs to the
    samples, which no residual at the known poses can make."""
    from magloc.localize.solving import solve

    field, lay = apply_calibration(layout, raw, cal)
    bg = "background" in cal.fitted
    sol = solve(lay, field, valid=valid, fit_background=bg, group_background=True)
    point, _ = cal.frame.to_reference(sol.position, sol.axis)
    with np.errstate(invalid="ignore"):
        err = np.where(sol.status > 0, np.linalg.norm(point - known.point, axis=1), np.inf)
    return err[known.present]


def cross_validate(layout: Layout, raw, valid, known: Known, sets=None, *, folds: int = 3, log=None):
    """Score each term set by ``folds``-fold cross-validation (folds of :func:`fold_labels`).

    Each fold's fit starts from the fit of the same fold of the largest set already scored that the
    set contains and that shares its base frame (the identity, or the registration and tool from the
    data, :func:`magloc.localize.calibration.start.initial_frame`), the first fold's with its covariance, which
    refuses a set whose terms the training frames cannot determine. ``log`` gets a line per term set
    and fold (with the time since the start) and each row of the table.

    Returns the table's rows, the best term set (the smallest held-out median position error) and a
    start for its fit on every frame: ``(base, x)``, the base frame and the parameter vector merged
    from the set's fold fits.

    Raises
    ------
    LocalizationError
        Every set was refused, or even the best leaves most held-out frames more than
        :data:`GROSS_M` from the truth (the truth does not belong to these samples, or the layout is
        wrong); the message holds the table.
    """
    F = raw.shape[0]
    sets = ladder() if sets is None else [normalize_terms(t) for t in sets]
    labels = fold_labels(known, folds)
    S, G = raw.shape[1], len(layout.group_names)
    plan_for = lambda terms, n: Plan.make(normalize_terms(terms), S, n, G, True)  # noqa: E731
    t0 = time.monotonic()
    bases = {False: ToolFrame(reference_axis=mean_direction(known.axis[known.present]))}
    rows, kept = [], {}
    for i, terms in enumerate(sets):
        name = "+".join(normalize_terms(terms))
        framed = any(t in terms for t in _FRAME_TERMS)
        fits, perr, aerr, resid = [], [], [], []
        try:
            if framed not in bases:
                bases[framed] = initial_frame(layout, raw, valid, known, _FRAME_TERMS, log)
            prev = _nearest_subset(terms, kept, framed)
            for k in range(folds):
                if log:
                    log(f"term set {i + 1}/{len(sets)} ({name}), fold {k + 1}/{folds}: {time.monotonic() - t0:.1f} s")
                test, train = np.flatnonzero(labels == k), np.flatnonzero(labels != k)
                x0 = None if prev is None else transfer(prev[k], plan_for(terms, len(train)))
                fit = fit_terms(
                    layout,
                    raw[train],
                    known.take(train),
                    terms,
                    valid=valid[train],
                    base=bases[framed],
                    x_start=x0,
                    max_iter=_FOLD_ITERATIONS,
                    covariance=k == 0,
                )
                check_uncertainty(fit)
                fits.append(fit)
                cal = settle_roll(calibration_from_fit(fit, layout, np.nan), known.take(train))
                r, p, a = held_out_errors(layout, cal, raw[test], valid[test], known.take(test))
                resid.append(r**2 * len(test))
                perr.append(p)
                aerr.append(a)
        except LocalizationError as exc:
            rows.append(CVRow(terms, refused=str(exc).split(";")[0]))
            if log:
                log(f"{name}: refused")
            continue
        kept[terms] = (framed, fits)
        p, a = np.concatenate(perr), np.concatenate(aerr)
        row = CVRow(
            terms,
            residual=float(np.sqrt(np.sum(resid) / F)),
            position_median=float(np.median(p)),
            position_p90=float(np.percentile(p, 90, method="higher")),  # inf (no pose) counts, unsmeared
            angle_median=float(np.median(a)),
            gross=int(np.sum((p > GROSS_M) | (a > np.radians(20)))),
        )
        rows.append(row)
        if log:
            log(
                f"term set {i + 1}/{len(sets)}: held-out median {row.position_median * 1e3:.3f} mm, "
                f"p90 {row.position_p90 * 1e3:.3f} mm, {row.gross} gross; {time.monotonic() - t0:.1f} s"
            )
    scored = [r for r in rows if r.refused is None and np.isfinite(r.position_median)]
    table = "\n".join([HEADER] + [r.line() for r in rows])
    if not scored:
        raise LocalizationError(f"Every candidate term set was refused or failed:\n{table}")
    best = min(scored, key=lambda r: r.position_median)
    if not best.position_median <= GROSS_M:
        raise LocalizationError(
            f"No term set localizes the held-out frames: even the best ({'+'.join(best.terms)}) leaves half of them "
            f"more than {best.position_median * 1e3:.1f} mm from the truth. Check that the truth belongs to these "
            "samples (the same recording, row by row), the layout's sensor positions and axes, and the units.\n" + table
        )
    framed, fits = kept[best.terms]
    return rows, best.terms, (bases[framed], merged_start(fits, plan_for(best.terms, F), labels))


#: A held-out pose farther than this from the truth is a gross error (m).
GROSS_M = 0.010


def _nearest_subset(terms, kept, framed):
    """The fold fits of the largest scored set within ``terms`` on the same base frame (None: none)."""
    subs = [t for t, (f, _) in kept.items() if f == framed and set(t) <= set(terms)]
    return kept[max(subs, key=len)][1] if subs else None


# Iterations of a fold's fit: it starts from a smaller set's fit of the fold, and the held-out
# error it is scored by settles within a few (the final fit on every frame runs to convergence).
_FOLD_ITERATIONS = 10


def merged_start(fits, plan: Plan, labels) -> np.ndarray:
    """A start on all frames from the fold fits: their mean for the per-sensor and global terms, and each
    frame's background from a fold it was trained in (``labels``, each frame's fold)."""
    x = np.mean([transfer(f, plan) for f in fits], axis=0)
    if "background" in plan.blocks:
        a, b, shape = plan.blocks["background"]
        bg = x[a:b].reshape(shape)
        for k, fit in enumerate(fits):
            bg[labels != k] = fit.plan.get(fit.x, "background")
        x[a:b] = bg.ravel()
    return x
