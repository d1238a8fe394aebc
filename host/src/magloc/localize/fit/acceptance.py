"""When a finished fit counts as a pose: one test applied after the solver, for every path.

A Levenberg-Marquardt termination test only says the iteration stopped. A pose is reported as
converged only if, in addition,

1. **a magnet is there**: the fit explains the field far better than "no magnet" does. The test is
   the likelihood ratio ``chi2_null − chi2 ≥ MIN_SIGNAL_CHI2``, where ``chi2_null`` is the weighted
   sum of squares of the field itself (after the uniform background, when that is fitted). With
   noise alone the best of all dipole positions gains little: on the built-in 4×5 layout, at most
   31.8 in 90,000 frames of pure noise (99.9 % of them below 26, with and without a fitted
   background), the tail falling by about a decade per 5 (extrapolated: once in 10⁸ frames at 45); a
   7σ magnet gains 50. A magnet at the edge of what the array sees (the demo's, 40 mm above it, 77–300
   in 3,000 simulated frames) is not refused.
   Otherwise the status is :data:`NO_MAGNET`;
2. **the pose lies in the volume the layout can see**: within :func:`visible_distance` of the
   nearest sensor, where the magnet's on-axis field is still :data:`VISIBLE_SNR` times the noise
   (:data:`OUTSIDE`);
3. **χ²/dof is plausible**: at most :data:`MAX_REDUCED_CHI2` (residuals 5× what is expected: not a
   single dipole, a wrong layout, or a fit gone wrong; :data:`BAD_FIT`). What is expected is the stated
   noise plus the *model error the data show*: real sensors and magnets depart from any model by a
   fraction of the field (gains, positions, the magnet's shape), so near the array, where the field
   is hundreds of times the noise, a correct fit leaves residuals far above the noise. Each
   component's variance is ``σ² + (ε B̂)²``, ``B̂`` the fitted magnet's field there and ``ε`` the
   relative model error (:func:`typical_model_error`): the layout's (a calibration's estimate), or measured
   from the frames at hand (a batch; the tracker's recent frames), whichever is larger, and at most
   :data:`MAX_MODEL_ERROR`. Without it the frames with the most signal were the ones refused.

:func:`classify` is applied to a finished :class:`~magloc.localize.fit.solver.Solution`, so batch fits,
the tracker and the live pipeline share it, whatever the solver's inner steps.

:func:`check_layout` refuses, at load time, layouts that cannot determine a pose at all (every sensor
at one point, or a Fisher information of rank below 5 wherever the magnet is put).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from magloc.localize.fit.coldstart import reach
from magloc.localize.fit.dipole import to_sensor_frame
from magloc.localize.fit.unknowns import Unknowns, predict

__all__ = [
    "BAD_FIT",
    "MAX_MODEL_ERROR",
    "MAX_REDUCED_CHI2",
    "MIN_SIGNAL_CHI2",
    "NO_MAGNET",
    "OUTSIDE",
    "VISIBLE_SNR",
    "accept",
    "assess",
    "assess_frame",
    "classify",
    "frame_misfit",
    "implausible_chi2",
    "misfit_slope",
    "typical_model_error",
    "visible_distance",
]

# Status codes of fits that stopped but are not poses; their texts are in
# magloc.localize.fit.solver.TERMINATION_MESSAGES (must match).
NO_MAGNET = -4
OUTSIDE = -5
BAD_FIT = -6

MIN_SIGNAL_CHI2 = 50.0
VISIBLE_SNR = 3.0
MAX_REDUCED_CHI2 = 25.0
#: The largest relative model error the χ² test allows for: beyond it the field is not one magnet's
#: as the layout describes it (x and y swapped, a second magnet, a wrong moment by half).
MAX_MODEL_ERROR = 0.25


def visible_distance(layout) -> float:
    """Distance (m) from a sensor beyond which the magnet is out of sight (on-axis field < 3σ)."""
    return reach(layout, snr=VISIBLE_SNR)


def _null_chi2(layout, field, valid, fit_background: bool, groups=()) -> np.ndarray:
    """(F,) weighted sum of squares of ``field`` (F, S, 3) T with no magnet (background removed if fitted,
    one per sensor group with ``groups``, the per-sensor group index)."""
    f = np.asarray(field, float)
    ok = np.isfinite(f).all(axis=-1)
    if valid is not None:
        ok &= np.asarray(valid, bool).reshape(ok.shape)
    w = np.where(ok[..., None], 1.0 / np.asarray(layout.noise) ** 2, 0.0)  # (F, S, 3): noise per sensor axis
    f = np.where(ok[..., None], f, 0.0)
    if fit_background:
        # weighted least squares of one uniform field b (array frame) per group: f_s ≈ R_s b in sensor axes
        R = layout.rotations
        gidx = np.asarray(groups, int) if len(groups) else np.zeros(f.shape[1], int)
        pred = np.zeros_like(f)
        for g in np.unique(gidx):
            wg = np.where((gidx == g)[None, :, None], w, 0.0)
            if R is None:
                bg = (wg * f).sum(axis=1) / np.maximum(wg.sum(axis=1), 1e-300)
                pg = np.broadcast_to(bg[:, None, :], f.shape)
            else:
                A = np.einsum("sji,fsj,sjk->fik", R, wg, R) + np.eye(3) * 1e-300
                bg = np.linalg.solve(A, np.einsum("sji,fsj->fi", R, wg * f)[..., None])[..., 0]
                pg = np.einsum("sij,fj->fsi", R, bg)
            pred = np.where((gidx == g)[None, :, None], pg, pred)
        f = np.where(ok[..., None], f - pred, 0.0)
    with np.errstate(over="ignore", invalid="ignore"):
        return np.einsum("fsk,fsk,fsk->f", w, f, f)


@dataclasses.dataclass(frozen=True, eq=False)
class Assessment:
    """What :func:`assess` found, per frame (F,): the status, and the frame's own relative model error
    ``misfit`` (ε_f², see :func:`frame_misfit`) with its ``weight`` (the magnet field's whitened energy)."""

    status: np.ndarray
    misfit: np.ndarray
    weight: np.ndarray


def frame_misfit(solution, layout, field, valid=None, groups=()):
    """Whitened residual and magnet field of each frame's fit, and the relative model error they show.

    Returns ``(r2, b2, eps2, weight)``: ``r2`` (F, S, 3) ``(r/σ)²``, ``b2`` (F, S, 3) ``(B̂/σ)²`` of the
    fitted magnet alone (0 where excluded), ``eps2`` (F,) the model error the frame shows and ``weight``
    ``Σ b2`` (F,). A relative model error ε makes ``r2 ≈ a + ε² b2`` over a frame's components: the
    excess grows with the field there. ``eps2`` is the slope of that line (least squares with the
    intercept ``a`` free, 0 when it falls): noise alone, even more of it than stated, raises ``a`` and
    not the slope, so it is not mistaken for a model error.
    """
    f = np.asarray(field, float)
    ok = np.isfinite(f)
    if valid is not None:
        ok &= np.asarray(valid, bool).reshape(f.shape[:2])[..., None]
    w2 = np.where(ok, 1.0 / np.asarray(layout.noise) ** 2, 0.0)
    with np.errstate(all="ignore"):
        B = predict(
            layout.positions, layout.rotations, solution.position, solution.axis, solution.moment, magnet=layout.magnet
        )
        bg = Unknowns(fit_background=True, groups=tuple(groups)).background_field(solution.background, f.shape[1])
        r = np.where(ok, f - B - to_sensor_frame(bg, layout.rotations), 0.0)
        r2, b2 = w2 * r * r, w2 * np.where(ok, B, 0.0) ** 2
    return (r2, b2, *misfit_slope(r2, b2, ok))


def misfit_slope(r2, b2, ok):
    """``(eps2, weight)`` (F,) of :func:`frame_misfit` from whitened squared residuals ``r2`` and magnet
    fields ``b2`` (F, S, 3), ``ok`` the components that count."""
    with np.errstate(all="ignore"):
        n = np.maximum(ok.sum(axis=(1, 2)), 1)
        weight = np.where(ok, b2, 0.0).sum(axis=(1, 2))
        db = np.where(ok, b2 - (weight / n)[:, None, None], 0.0)
        dr = np.where(ok, r2 - (np.where(ok, r2, 0.0).sum(axis=(1, 2)) / n)[:, None, None], 0.0)
        eps2 = np.maximum((db * dr).sum(axis=(1, 2)) / (db * db).sum(axis=(1, 2)), 0.0)
    return np.where(np.isfinite(eps2), eps2, np.inf), np.where(np.isfinite(weight), weight, 0.0)


def typical_model_error(eps2, weight) -> float:
    """The relative model error ε a set of frames shows: the median of their ε_f² weighted by each
    frame's field energy (:func:`frame_misfit`), so the frames whose misfit the model error sets, the
    strong ones, set it, and a few bad fits do not; 0 without frames."""
    eps2, weight = np.asarray(eps2, float).ravel(), np.asarray(weight, float).ravel()
    keep = np.isfinite(eps2) & (weight > 0)
    if not keep.any():
        return 0.0
    e, wt = eps2[keep], weight[keep]
    order = np.argsort(e)
    cw = np.cumsum(wt[order])
    return float(np.sqrt(e[order][np.searchsorted(cw, 0.5 * cw[-1])]))


def assess(
    solution,
    layout,
    field,
    valid=None,
    fit_background: bool = False,
    groups=(),
    model_error=None,
    pool=None,
    reach=None,
):
    """:func:`classify` with the frames' own model error (:class:`Assessment`). ``model_error`` is the ε to
    allow for; default: the layout's ``model_error`` or what these frames show (with ``pool``, earlier
    frames' ``(misfit, weight)`` arrays, e.g. a track's), the larger. ``reach``: the layout's
    :func:`visible_distance` (m), when the caller keeps it (it costs a search over distances)."""
    status = np.asarray(solution.status)
    if not (status >= 0).any():  # every fit failed: nothing to judge
        return Assessment(status.astype(int), np.full(status.shape[0], np.inf), np.zeros(status.shape[0]))
    null = _null_chi2(layout, field, valid, fit_background, groups)
    return _judge(
        solution, layout, null, lambda: frame_misfit(solution, layout, field, valid, groups), model_error, pool, reach
    )


def assess_frame(solution, layout, parts, model_error=None, pool=None, reach=None):
    """:func:`assess` of a one-frame, pose-only fit from the fit's own numbers (the tracker's fast path).

    ``parts`` is the :class:`magloc.localize.fit.lm_frame.FrameParts` of the fit (its whitened
    measurement, model field and residual at the pose), so nothing is computed again: the null χ² is
    the whitened measurement's square, the misfit's residual and field are the fit's. The tests are
    those of :func:`_judge`, in scalars (must match it: tests/fit/test_acceptance_frame.py checks that
    both give the same status, misfit and weight).
    """
    code = int(solution.status[0])
    if code < 0:
        return Assessment(np.array([code]), np.full(1, np.inf), np.zeros(1))
    null, weight, num, den = parts.summary or _frame_sums(parts)
    chi2, dof = float(solution.chi2[0]), int(solution.dof[0])
    if code == 0:  # the iteration limit: a pose only if there is any field above the noise
        return Assessment(
            np.array([code if null - (dof + len(solution.names)) >= MIN_SIGNAL_CHI2 else NO_MAGNET]),
            np.full(1, np.inf),
            np.zeros(1),
        )
    if not (null - chi2 >= MIN_SIGNAL_CHI2):
        return Assessment(np.array([NO_MAGNET]), np.full(1, np.inf), np.zeros(1))
    dp = layout.positions - solution.position[0]
    d = float(np.sqrt(np.einsum("si,si->s", dp, dp).min()))
    if not (d <= (visible_distance(layout) if reach is None else reach)):
        return Assessment(np.array([OUTSIDE]), np.full(1, np.inf), np.zeros(1))
    # as np.maximum(num / den, 0) of the array path, where a zero den gives inf, 0 or nan (then inf)
    eps2 = max(num / den, 0.0) if den != 0 else (0.0 if num < 0 else np.inf)
    eps2 = eps2 if np.isfinite(eps2) else np.inf
    weight = weight if np.isfinite(weight) else 0.0
    if model_error is not None:
        eps = float(model_error)
    elif pool is not None:
        eps = typical_model_error(np.append(pool[0], eps2), np.append(pool[1], weight))
    else:
        eps = typical_model_error(np.array([eps2]), np.array([weight]))
    eps = min(max(eps, layout.model_error), MAX_MODEL_ERROR)
    r, b = parts.residual, parts.model
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        red = float((r * r / (1.0 + eps**2 * (b * b))).sum()) / max(dof, 1)
    return Assessment(np.array([code if red <= MAX_REDUCED_CHI2 else BAD_FIT]), np.array([eps2]), np.array([weight]))


def _frame_sums(parts) -> tuple:
    """:attr:`magloc.localize.fit.lm_frame.FrameParts.summary` from the arrays (the numpy path's fit): the
    null χ², the field's energy and the misfit slope's numerator and denominator (:func:`frame_misfit`,
    :func:`misfit_slope`: the residual and field are 0 where a component sits out; must match
    _framefit.c)."""
    ok = parts.weight > 0
    r2, b2 = parts.residual * parts.residual, parts.model * parts.model
    n = max(int(np.count_nonzero(ok)), 1)
    weight = float(b2.sum())
    with np.errstate(all="ignore"):
        db = np.where(ok, b2 - weight / n, 0.0)
        dr = np.where(ok, r2 - float(r2.sum()) / n, 0.0)
        num, den = float(db @ dr), float(db @ db)
    return float(parts.measured @ parts.measured), weight, num, den


def _judge(solution, layout, null, misfit, model_error, pool, reach) -> Assessment:
    """The tests of the module docstring, given the null χ² (F,) and ``misfit()`` giving
    :func:`frame_misfit`'s ``(r2, b2, eps2, weight)`` (only called when some frame shows a magnet)."""
    status = np.array(solution.status, dtype=int, copy=True)
    F = status.shape[0]
    ok = status > 0
    stopped = status == 0  # iteration limit: with no magnet the fit may wander instead of converging
    nothing = np.zeros(F)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        gain = null - solution.chi2
        # Not converged: is there any field above the noise at all (chi2_null above its mean, n)?
        excess = null - (solution.dof + len(solution.names))
        dp = solution.position[:, None, :] - layout.positions[None]
        d = np.sqrt(np.einsum("fsi,fsi->fs", dp, dp).min(axis=1))
    status[stopped & ~(excess >= MIN_SIGNAL_CHI2)] = NO_MAGNET
    no_magnet = ok & ~(gain >= MIN_SIGNAL_CHI2)
    outside = ok & ~no_magnet & ~(d <= (visible_distance(layout) if reach is None else reach))
    seen = ok & ~no_magnet & ~outside
    eps2, weight = np.full(F, np.inf), nothing
    if seen.any():
        r2, b2, eps2, weight = misfit()
        eps2, weight = np.where(seen, eps2, np.inf), np.where(seen, weight, 0.0)
        if model_error is not None:
            eps = float(model_error)
        elif pool is not None:
            eps = typical_model_error(np.concatenate([eps2, pool[0]]), np.concatenate([weight, pool[1]]))
        else:
            eps = typical_model_error(eps2, weight)
        eps = min(max(eps, layout.model_error), MAX_MODEL_ERROR)
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            chi2 = (r2 / (1.0 + eps**2 * b2)).sum(axis=(1, 2))
            red = chi2 / np.maximum(solution.dof, 1)
        bad = seen & ~(red <= MAX_REDUCED_CHI2)
        status[bad] = BAD_FIT
    status[no_magnet] = NO_MAGNET
    status[outside] = OUTSIDE
    return Assessment(status, eps2, weight)


def classify(solution, layout, field, valid=None, fit_background: bool = False, groups=(), model_error=None):
    """Status (F,) for a finished ``solution`` of ``field`` (F, S, 3) T: the solver's status where it
    failed (a fit stopped by the iteration limit on a field that is noise alone: :data:`NO_MAGNET`),
    else :data:`NO_MAGNET`, :data:`OUTSIDE`, :data:`BAD_FIT` (allowing for the model error, see the
    module docstring; ``model_error`` a given ε) or the solver's (> 0)."""
    return assess(solution, layout, field, valid, fit_background, groups, model_error).status


def accept(solution, layout, field, valid=None, fit_background: bool = False, groups=(), model_error=None):
    """``solution`` with its status replaced by :func:`classify` (rejected fits keep their numbers);
    ``groups`` (per-sensor group index) when the background was fitted per sensor group."""
    status = classify(solution, layout, field, valid, fit_background, groups, model_error)
    if np.array_equal(status, solution.status):
        return solution
    return dataclasses.replace(solution, status=status)


def implausible_chi2(sol, p: float) -> np.ndarray:
    """(F,) bool: a batch of fits ``sol`` whose chi² is above what the noise gives with probability ``p``
    (or not finite): the cold starts' test for a fit worth refining from more starts.

    A wrong minimum of a K-magnet fit often still has chi²/dof well under 2, so the test is tied to
    the chi² distribution of ``dof`` degrees of freedom (the Wilson-Hilferty quantile, within 1 % of
    the exact one for dof ≥ 10). When the stated noise is too small for the data, every frame's chi²
    is too large alike: the threshold is scaled by the median chi²/dof of the converged frames when
    that exceeds 1 (20 frames or more), so a misstated noise does not send every frame to a retry.
    """
    dof = np.maximum(sol.dof, 1).astype(float)
    z = _normal_isf(p)
    q = dof * np.maximum(1 - 2 / (9 * dof) + z * np.sqrt(2 / (9 * dof)), 0.0) ** 3
    ok = (sol.status > 0) & np.isfinite(sol.chi2)
    scale = 1.0
    if np.count_nonzero(ok) >= 20:
        scale = max(1.0, float(np.median(sol.chi2[ok] / dof[ok])))
    return ~(sol.chi2 <= scale * q)


def _normal_isf(p: float) -> float:
    """z with P(N(0, 1) > z) = p (0 < p < 0.5; bisection on erfc, no scipy.stats import)."""
    from math import erfc, sqrt

    lo, hi = 0.0, 40.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if 0.5 * erfc(mid / sqrt(2)) > p else (lo, mid)
    return 0.5 * (lo + hi)
