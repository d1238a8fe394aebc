"""When a finished fit counts as a pose: one test applied after the solver, for every path.

A Levenberg-Marquardt termination test only says the iteration stopped. A pose is reported as
converged only if, in addition,

1. **a magnet is there**: the fit explains the field far better than "no magnet" does. The test is
   the likelihood ratio ``chi2_null − chi2 ≥ MIN_SIGNAL_CHI2``, where ``chi2_null`` is the weighted
   sum of squares of the field itself (after the uniform background, when that is fitted). With
   noise alone the best of all dipole positions gains a few tens at most; a 10σ magnet gains 100.
   Otherwise the status is :data:`NO_MAGNET`;
2. **the pose lies in the volume the layout can see**: within :func:`visible_distance` of the
   nearest sensor, where the magnet's on-axis field is still :data:`VISIBLE_SNR` times the noise
   (:data:`OUTSIDE`);
3. **χ²/dof is plausible**: at most :data:`MAX_REDUCED_CHI2` (residuals 5× the stated noise:
   not a single dipole, a wrong noise figure, or a fit gone wrong; :data:`BAD_FIT`).

:func:`classify` is applied to a finished :class:`~magloc.localize.solver.Solution`, so batch fits,
the tracker and the live pipeline share it, whatever the solver's inner steps.

:func:`check_layout` refuses, at load time, layouts that cannot determine a pose at all (every sensor
at one point, or a Fisher information of rank below 5 wherever the magnet is put).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from magloc.errors import InputError
from magloc.localize.coldstart import reach

__all__ = [
    "BAD_FIT",
    "MAX_REDUCED_CHI2",
    "MIN_SIGNAL_CHI2",
    "NO_MAGNET",
    "OUTSIDE",
    "VISIBLE_SNR",
    "accept",
    "check_layout",
    "classify",
    "visible_distance",
]

# Status codes of fits that stopped but are not poses; their texts are in
# magloc.localize.solver.TERMINATION_MESSAGES (must match).
NO_MAGNET = -4
OUTSIDE = -5
BAD_FIT = -6

MIN_SIGNAL_CHI2 = 100.0
VISIBLE_SNR = 3.0
MAX_REDUCED_CHI2 = 25.0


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


def classify(solution, layout, field, valid=None, fit_background: bool = False, groups=()) -> np.ndarray:
    """Status (F,) for a finished ``solution`` of ``field`` (F, S, 3) T: the solver's status where it
    failed (a fit stopped by the iteration limit on a field that is noise alone: :data:`NO_MAGNET`),
    else :data:`NO_MAGNET`, :data:`OUTSIDE`, :data:`BAD_FIT` or the solver's (> 0)."""
    status = np.array(solution.status, dtype=int, copy=True)
    ok = status > 0
    stopped = status == 0  # iteration limit: with no magnet the fit may wander instead of converging
    if not (ok | stopped).any():
        return status
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        null = _null_chi2(layout, field, valid, fit_background, groups)
        gain = null - solution.chi2
        # Not converged: is there any field above the noise at all (chi2_null above its mean, n)?
        excess = null - (solution.dof + len(solution.names))
        d = np.linalg.norm(solution.position[:, None, :] - layout.positions[None], axis=-1).min(axis=1)
        red = solution.chi2 / np.maximum(solution.dof, 1)
    status[stopped & ~(excess >= MIN_SIGNAL_CHI2)] = NO_MAGNET
    no_magnet = ok & ~(gain >= MIN_SIGNAL_CHI2)
    outside = ok & ~no_magnet & ~(d <= visible_distance(layout))
    bad = ok & ~no_magnet & ~outside & ~(red <= MAX_REDUCED_CHI2)
    status[no_magnet] = NO_MAGNET
    status[outside] = OUTSIDE
    status[bad] = BAD_FIT
    return status


def accept(solution, layout, field, valid=None, fit_background: bool = False, groups=()):
    """``solution`` with its status replaced by :func:`classify` (rejected fits keep their numbers);
    ``groups`` (per-sensor group index) when the background was fitted per sensor group."""
    status = classify(solution, layout, field, valid, fit_background, groups)
    if np.array_equal(status, solution.status):
        return solution
    return dataclasses.replace(solution, status=status)


def check_layout(layout, source: str = "layout") -> None:
    """Refuse a layout that cannot determine a 5-DOF pose anywhere (InputError naming ``source``)."""
    from magloc.localize.crlb import fibonacci_hemisphere, fisher_information

    p = layout.positions
    if layout.n_sensors < 2 or float(np.max(np.ptp(p, axis=0))) < 1e-6:
        raise InputError(
            f"{source}: the sensors are all at one point ({layout.n_sensors} sensor(s)); a pose cannot be "
            "determined: give at least two sensors at different positions"
        )
    span = float(np.max(np.ptp(p, axis=0)))
    centre = p.mean(axis=0)
    # Probe points around the array, off its symmetry planes, with several axes: the information
    # must have full rank (5) at some of them, or no fit can determine the pose.
    probes = centre + span * np.array([[0.31, 0.17, 0.83], [-0.23, 0.41, -0.67], [0.57, -0.29, 0.11]])
    axes = fibonacci_hemisphere(4)
    best = 0
    for q in probes:
        info = fisher_information(layout, np.broadcast_to(q, axes.shape), axes)
        s = np.linalg.svd(info, compute_uv=False)  # (A, 5)
        rank = (s > s[:, :1] * 1e-10).sum(axis=1)
        best = max(best, int(rank.max()))
    if best < 5:
        raise InputError(
            f"{source}: the sensor geometry cannot determine a pose (Fisher information of rank {best} of 5 "
            "around the array): spread the sensors out"
        )
