"""Incremental tracking: one frame at a time, warm-started from the previous pose.

The live daemon gets cycles one by one and cannot hand the solver a whole recording, so this is
the frame-by-frame form of ``solve(mode='track')``: each frame warm-starts Levenberg-Marquardt from
the last converged pose; when the warm fit does not converge, or its reduced chi² exceeds
``lost_factor`` times the track's typical value, a cold start (multi-start) runs and the better of
the two fits is kept. SI units (m, T, A·m²).
"""

from __future__ import annotations

import numpy as np

from magloc.initial import ColdStart
from magloc.layout import Layout
from magloc.pose import Unknowns
from magloc.solver import Solution, cold_solve, levenberg_marquardt

__all__ = ["Tracker"]


class Tracker:
    """Frame-by-frame pose tracking with cold-start fallback.

    Parameters
    ----------
    layout : Layout
    unknowns : Unknowns
        Which optional unknowns are fitted (moment, uniform background).
    lost_factor : float
        Track-loss threshold on the reduced chi², relative to the track's typical value.
    cold_start : ColdStart, optional
        A prepared cold start (built from the layout otherwise).
    **lm
        ``max_iter``, ``ftol``, ``xtol`` for :func:`magloc.solver.levenberg_marquardt`.

    Attributes
    ----------
    cold_starts : int
        How many frames needed a cold start (the first frame, and every lost track).
    """

    def __init__(self, layout: Layout, *, unknowns: Unknowns = Unknowns(), lost_factor: float = 3.0,
                 cold_start: ColdStart | None = None, **lm):
        self.layout = layout
        self.unknowns = unknowns
        self.lost_factor = float(lost_factor)
        self.cold = cold_start or ColdStart(layout, fit_background=unknowns.fit_background)
        self.lm = lm
        self.cold_starts = 0
        self.frames = 0
        self.reset()

    def reset(self) -> None:
        """Forget the track: the next frame is cold-started."""
        self._prev: Solution | None = None
        self._typical = 1.0

    def step(self, field, valid=None) -> Solution:
        """Fit one frame.

        Parameters
        ----------
        field : ndarray, shape (S, 3)
            Measured field, T, sensor axes, ``layout.ids`` order, background already removed.
        valid : ndarray of bool, shape (S,), optional

        Returns
        -------
        Solution
            Of length 1.
        """
        fr = np.asarray(field, float).reshape(1, self.layout.n_sensors, 3)
        vf = None if valid is None else np.asarray(valid, bool).reshape(1, -1)
        prev = self._prev
        best = warm = None
        if prev is not None:
            warm = levenberg_marquardt(
                self.layout, fr, prev.position, prev.axis, moment=prev.moment,
                background=prev.background if self.unknowns.fit_background else None,
                valid=vf, unknowns=self.unknowns, **self.lm,
            )
            red = warm.chi2[0] / max(int(warm.dof[0]), 1)
            if warm.status[0] > 0 and red <= self.lost_factor * max(1.0, self._typical):
                best = warm
        if best is None:
            self.cold_starts += 1
            best = cold_solve(self.layout, fr, vf, self.unknowns, self.cold, **self.lm)
            if warm is not None and warm.status[0] > 0 and warm.chi2[0] < best.chi2[0]:
                best = warm
        if best.status[0] > 0:
            red = best.chi2[0] / max(int(best.dof[0]), 1)
            self._typical = 0.9 * self._typical + 0.1 * red if self._prev is not None else red
            self._prev = best
        else:
            self.reset()
        self.frames += 1
        return best
