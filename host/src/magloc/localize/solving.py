"""Solving a recording: every frame cold-started in batches, or tracked frame by frame.

Above the fit (:mod:`magloc.localize.fit`) and the tracker (:mod:`magloc.localize.tracking`), so that
neither imports the other: :func:`solve` is the library's one call for a whole recording.
"""

from __future__ import annotations

import numpy as np

from magloc.errors import InputError, LocalizationError
from magloc.layout import Layout
from magloc.localize.fit.acceptance import accept
from magloc.localize.fit.coldstart import ColdStart
from magloc.localize.fit.solver import Solution, cold_solve, empty_solution, matching_cold_start
from magloc.localize.fit.unknowns import Unknowns
from magloc.localize.tracking.tracker import track_one_magnet

__all__ = ["solve"]

_MODES = ("batch", "track")


def solve(
    layout: Layout,
    field,
    *,
    valid=None,
    mode: str = "batch",
    fit_moment: bool = False,
    fit_background: bool = False,
    group_background: bool = False,
    cold_start: ColdStart | None = None,
    lost_factor: float = 3.0,
    chunk: int = 2000,
    progress=None,
    acceptance: bool = True,
    **lm,
) -> Solution:
    """Fit the magnet pose in every frame of a recording.

    Parameters
    ----------
    layout : Layout
    field : ndarray, shape (F, S, 3)
        Measured field in T, each sensor in its own axes, sensors in ``layout.ids`` order, with any
        known background already subtracted.
    valid : ndarray of bool, shape (F, S), optional
        Sensors to use per frame (others are excluded from the fit); NaN components are excluded too.
    mode : {'batch', 'track'}
        ``'batch'``: cold start (multi-start) on every frame, frames fitted together.
        ``'track'``: each frame warm-starts from the previous converged pose; a cold start is run
        when the warm fit does not converge or its ``chi2/dof`` exceeds ``lost_factor`` times
        ``max(1, typical chi2/dof of the track)``, and the better of the two fits is kept.
    fit_moment, fit_background : bool
        Estimate the moment magnitude / a uniform background too (see :class:`magloc.localize.fit.unknowns.Unknowns`).
    group_background : bool
        With ``fit_background``: one background per sensor group when the layout names groups (the
        drift each kind of sensor shares; 3 unknowns per group and frame).
    cold_start : ColdStart, optional
        Reuse a prepared cold start (its ``fit_background`` and ``group_background`` must match).
    lost_factor : float
        Track-loss threshold for ``mode='track'``.
    chunk : int
        Frames per vectorized pass in batch mode (bounds memory).
    progress : callable(done, total), optional
        Called after each chunk (batch) or every 100 frames (track).
    acceptance : bool
        Apply :func:`magloc.localize.fit.acceptance.classify` (default): a fit is converged only with a
        magnet above the noise, inside the visible volume, at a plausible chi2/dof. ``False`` keeps
        the bare termination status (statistics of the estimator itself, e.g. against the bound).
    **lm
        ``max_iter``, ``ftol``, ``xtol`` for :func:`levenberg_marquardt`.

    Returns
    -------
    Solution
        One entry per frame; frames that failed have ``status <= 0``.

    Raises
    ------
    LocalizationError
        The layout has fewer measurements than unknowns.
    """
    if mode not in _MODES:
        raise InputError(f"Input mode must be one of {_MODES}; instead received {mode!r}.")
    unknowns = Unknowns.for_layout(layout, fit_moment, fit_background, group_background)
    if 3 * layout.n_sensors < unknowns.n:
        raise LocalizationError(
            f"The layout has {layout.n_sensors} sensors ({3 * layout.n_sensors} measurements) but the fit "
            f"has {unknowns.n} unknowns ({', '.join(unknowns.names)}); add sensors or fit fewer unknowns."
        )
    field = np.asarray(field, dtype=float)
    if field.ndim != 3 or field.shape[1:] != (layout.n_sensors, 3):
        raise InputError(f"Input field must have shape (F, {layout.n_sensors}, 3); instead received {field.shape!r}.")
    F = field.shape[0]
    if valid is not None:
        valid = np.asarray(valid, dtype=bool).reshape(F, layout.n_sensors)
    cold_start = matching_cold_start(layout, unknowns, cold_start)
    if mode == "batch":
        parts = []
        for a in range(0, F, chunk):
            sl = slice(a, min(F, a + chunk))
            vs = None if valid is None else valid[sl]
            part = cold_solve(layout, field[sl], vs, unknowns, cold_start, **lm)
            parts.append(accept(part, layout, field[sl], vs, fit_background, unknowns.groups) if acceptance else part)
            if progress is not None:
                progress(sl.stop, F)
        return Solution.concatenate(parts) if parts else empty_solution(unknowns)
    return track_one_magnet(layout, field, valid, unknowns, cold_start, lost_factor, progress, acceptance, **lm)
