"""``--fit auto``: choose the calibration terms by K-fold cross-validation over the known-pose frames.

A ladder of term sets, each adding what real set-ups get wrong, is fitted on K−1 folds of contiguous
frames and scored on the held-out fold: the residual at the known pose (µT) and the error of a pose
fitted with that calibration against the reference's tracked point and axis (mm, °). The set with the
smallest median held-out position error wins and is refitted on every frame, with each sensor's noise
estimated from the residual. A set whose terms the frames cannot determine is refused with the reason.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from magloc.errors import LocalizationError
from magloc.layout import Layout
from magloc.localize.calfit import Known, Plan, fit_terms, normalize_terms, transfer
from magloc.localize.calibration import apply_calibration, calibration_from_fit, check_uncertainty, settle_roll
from magloc.localize.calstart import initial_frame
from magloc.localize.pose import predict

__all__ = ["CVRow", "cross_validate", "ladder", "merged_start"]


def ladder() -> list[tuple]:
    """Candidate term sets, simplest first (the tool term has its across-axis part when the truth has
    orientations; the background is one per sensor group)."""
    base = ("offset", "registration", "tool")
    return [
        base,
        base + ("moment", "gain"),
        base + ("moment", "gain", "tilt", "background"),
        base + ("moment", "affine", "tilt", "background"),
        base + ("moment", "affine", "tilt", "positions", "background"),
    ]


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
            f"{name:<62} {self.residual * 1e6:8.3f} µT {self.position_median * 1e3:8.3f} "
            f"{self.position_p90 * 1e3:8.3f} mm {np.degrees(self.angle_median):7.3f}° {self.gross:5d}"
        )


HEADER = f"{'term set':<62} {'held-out residual':>11} {'median':>8} {'p90':>8}    {'angle':>7}  gross"


def held_out_errors(layout: Layout, cal, raw, valid, known: Known):
    """Residual at the known pose and the pose error of fits with ``cal``, on held-out frames."""
    from magloc.localize.solver import levenberg_marquardt

    field, lay = apply_calibration(layout, raw, cal)
    c, u = cal.frame.to_array(known.point, known.axis, known.quaternion)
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
    from magloc.localize.pose import Unknowns

    unknowns = Unknowns.for_layout(lay, fit_background=bg)  # as solve fits it: per sensor group
    sol = levenberg_marquardt(lay, field, c, u, valid=valid, unknowns=unknowns, max_iter=50)
    point, axis = cal.frame.to_reference(sol.position, sol.axis)
    perr = np.linalg.norm(point - known.point, axis=1)
    aerr = np.arccos(np.clip(np.einsum("fi,fi->f", axis, known.axis), -1, 1))
    perr = np.where(sol.converged, perr, np.inf)
    return resid, perr, aerr


def cross_validate(layout: Layout, raw, valid, known: Known, sets=None, *, folds: int = 3, log=None):
    """Score each term set by ``folds``-fold cross-validation.

    Each fold's fit starts from the previous term set's fit of the same fold (the ladder adds terms,
    so that start is close), the first fold's with its covariance, which refuses a set whose terms the
    training frames cannot determine. ``log`` gets a line per term set and fold (with the time since
    the start) and each row of the table.

    Returns the table's rows, the best term set and a start for its fit on every frame: ``(base, x)``,
    the base frame and the parameter vector merged from the set's fold fits.
    """
    F = raw.shape[0]
    sets = ladder() if sets is None else sets
    edges = np.linspace(0, F, folds + 1).astype(int)
    S, G = raw.shape[1], len(layout.group_names)
    plan_for = lambda terms, n: Plan.make(normalize_terms(terms), S, n, G, True)  # noqa: E731
    t0 = time.monotonic()
    base = initial_frame(layout, raw, valid, known, ("registration", "tool"), log)
    rows, prev, kept = [], [None] * folds, {}
    for i, terms in enumerate(sets):
        name = "+".join(normalize_terms(terms))
        fits, perr, aerr, resid = [], [], [], []
        try:
            for k in range(folds):
                if log:
                    log(f"term set {i + 1}/{len(sets)} ({name}), fold {k + 1}/{folds}: {time.monotonic() - t0:.1f} s")
                test = np.arange(edges[k], edges[k + 1])
                train = np.setdiff1d(np.arange(F), test)
                x0 = None if prev[k] is None else transfer(prev[k], plan_for(terms, len(train)))
                fit = fit_terms(
                    layout,
                    raw[train],
                    known.take(train),
                    terms,
                    valid=valid[train],
                    base=base,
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
        prev = kept[terms] = fits
        p, a = np.concatenate(perr), np.concatenate(aerr)
        row = CVRow(
            terms,
            residual=float(np.sqrt(np.sum(resid) / F)),
            position_median=float(np.median(p)),
            position_p90=float(np.percentile(p, 90)),
            angle_median=float(np.median(a)),
            gross=int(np.sum((p > 0.010) | (a > np.radians(20)))),
        )
        rows.append(row)
        if log:
            log(
                f"term set {i + 1}/{len(sets)}: held-out median {row.position_median * 1e3:.3f} mm, "
                f"p90 {row.position_p90 * 1e3:.3f} mm, {row.gross} gross; {time.monotonic() - t0:.1f} s"
            )
    scored = [r for r in rows if r.refused is None]
    if not scored:
        raise LocalizationError("Every candidate term set was refused: " + "; ".join(r.refused for r in rows))
    best = min(scored, key=lambda r: r.position_median)
    return rows, best.terms, (base, merged_start(kept[best.terms], plan_for(best.terms, F), edges))


# Iterations of a fold's fit: it starts from the previous set's fit of the fold, and the held-out
# error it is scored by settles within a few (the final fit on every frame runs to convergence).
_FOLD_ITERATIONS = 10


def merged_start(fits, plan: Plan, edges) -> np.ndarray:
    """A start on all frames from the fold fits: their mean for the per-sensor and global terms, and each
    frame's background from a fold it was trained in."""
    x = np.mean([transfer(f, plan) for f in fits], axis=0)
    if "background" in plan.blocks:
        a, b, shape = plan.blocks["background"]
        bg = x[a:b].reshape(shape)
        for k, fit in enumerate(fits):
            train = np.setdiff1d(np.arange(plan.frames), np.arange(edges[k], edges[k + 1]))
            bg[train] = fit.plan.get(fit.x, "background")
        x[a:b] = bg.ravel()
    return x
