"""Frame-by-frame tracking of one magnet: each frame warm-started from the last pose, a cold start
when the track is lost (the live pipeline's entry point; ``solve(mode="track")`` runs it too)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from magloc.layout import Layout
from magloc.localize.fit.acceptance import assess, assess_frame, visible_distance
from magloc.localize.fit.coldstart import ColdStart
from magloc.localize.fit.solver import (
    Fits,
    FrameResult,
    Solution,
    cold_solve,
    empty_solution,
    levenberg_marquardt,
    matching_cold_start,
    single_frame,
)
from magloc.localize.fit.unknowns import Unknowns

__all__ = ["Tracker", "track_one_magnet", "warm_options", "warm_or_cold"]


def warm_options(prev: Fits, unknowns: Unknowns, valid) -> dict:
    """The :class:`FitOptions` of a warm start from the one-frame fit ``prev``: its moment and (when
    fitted) background, the frame's ``valid`` sensors."""
    return {
        "moment": prev.moment,
        "background": prev.background if unknowns.fit_background else None,
        "valid": valid,
        "unknowns": unknowns,
    }


def warm_or_cold(warm: Fits | None, gate, cold):
    """One tracking step's choice (:class:`Tracker`, :class:`magloc.localize.tracking.multi.MultiTracker`).

    The one-frame warm fit ``warm`` (None without a previous pose) when it converged and
    ``gate(chi2, dof)`` holds; otherwise ``cold()``, or still the warm fit where it converged with the
    lower chi². Returns the fit and whether the cold start ran.
    """
    if warm is not None and warm.status[0] > 0 and gate(warm.chi2[0], warm.dof[0]):
        return warm, False
    best = cold()
    if warm is not None and warm.status[0] > 0 and warm.chi2[0] < best.chi2[0]:
        best = warm
    return best, True


# Frames whose model error the tracker pools (about 1.5 s at the board's full rate): enough for a
# steady estimate, few enough to follow a change of set-up.
_MISFIT_FRAMES = 200


class Tracker:
    """Frame-by-frame tracking (the live pipeline's entry point); ``solve(mode='track')`` uses it.

    Each :meth:`update` warm-starts LM from the last converged pose. The track counts as lost when the
    warm fit does not converge or its ``chi2/dof`` exceeds ``lost_factor · max(1, typical)``, where
    ``typical`` is an exponential average (weight 0.1) of the track's ``chi2/dof``; a cold start is
    then run and the better of the two fits kept.
    """

    def __init__(
        self,
        layout: Layout,
        *,
        fit_moment: bool = False,
        fit_background: bool = False,
        group_background: bool = False,
        cold_start: ColdStart | None = None,
        lost_factor: float = 3.0,
        acceptance: bool = True,
        **lm,
    ):
        self.layout = layout
        self.acceptance = acceptance
        self.unknowns = Unknowns.for_layout(layout, fit_moment, fit_background, group_background)
        self.cold = matching_cold_start(layout, self.unknowns, cold_start)
        self.lost_factor = lost_factor
        self.lm = lm
        self._misfit = np.zeros((_MISFIT_FRAMES, 2))  # recent frames' (ε_f², weight)
        self._reach = visible_distance(layout)  # a search over distances: once, not per frame
        # a warm fit of the pose alone takes the single-frame path, whose own numbers the acceptance
        # test reads (levenberg_marquardt dispatches there too, but returns the solution only)
        self._frame_path = self.unknowns.n == 5
        self._n_misfit = self._next_misfit = 0
        self.reset()

    def reset(self) -> None:
        """Forget the track (the next frame is a cold start); the model error the frames showed is kept."""
        self._prev = None
        self._typical = None

    def _accept(self, best, fr, vf, parts=None):
        """The acceptance test allowing for the model error the recent frames show (their ε_f² pooled
        with this frame's, :func:`magloc.localize.fit.acceptance.assess`); ``parts``: the fit's own
        numbers, when it is a single-frame fit (:func:`magloc.localize.fit.acceptance.assess_frame`)."""
        unk = self.unknowns
        n = self._n_misfit
        pool = (self._misfit[:n, 0], self._misfit[:n, 1])
        if parts is not None:
            a = assess_frame(best, self.layout, parts, pool=pool, reach=self._reach)
        else:
            a = assess(best, self.layout, fr, vf, unk.fit_background, unk.groups, pool=pool, reach=self._reach)
        if a.weight[0] > 0:  # a magnet seen in the volume: its misfit joins the pool (a ring buffer)
            self._misfit[self._next_misfit] = a.misfit[0], a.weight[0]
            self._next_misfit = (self._next_misfit + 1) % len(self._misfit)
            self._n_misfit = min(n + 1, len(self._misfit))
        if a.status[0] == best.status[0]:
            return best
        return replace(best, status=a.status)

    def update_solution(self, field, valid=None) -> Solution:
        """Fit one frame ``(S, 3)`` (T) and return a one-frame :class:`Solution`."""
        fr = np.asarray(field, float).reshape(1, self.layout.n_sensors, 3)
        vf = None if valid is None else np.asarray(valid, bool).reshape(1, -1)
        prev, unk = self._prev, self.unknowns
        warm = parts = None
        if prev is not None:
            opts = warm_options(prev, unk, vf)
            if self._frame_path:
                warm, parts = single_frame(self.layout, fr, prev.position, prev.axis, **opts, **self.lm)
            else:
                warm = levenberg_marquardt(self.layout, fr, prev.position, prev.axis, **opts, **self.lm)
        best, _ = warm_or_cold(
            warm,
            lambda chi2, dof: chi2 / max(int(dof), 1) <= self.lost_factor * max(1.0, self._typical),
            lambda: cold_solve(self.layout, fr, vf, unk, self.cold, **self.lm),
        )
        if self.acceptance:
            best = self._accept(best, fr, vf, parts if best is warm else None)
        if best.status[0] > 0:
            self._prev = best
            red = best.chi2[0] / max(int(best.dof[0]), 1)
            self._typical = red if self._typical is None else 0.9 * self._typical + 0.1 * red
        else:
            self.reset()
        return best

    def update(self, field, valid=None) -> FrameResult:
        """Fit one frame ``(S, 3)`` (T); see the class docstring."""
        return self.update_solution(field, valid)[0]

    def run(self, field, valid=None, progress=None) -> Solution:
        """Track the frames ``field`` (F, S, 3) T in order, continuing from the current state (so blocks of
        one recording give the same poses as the whole). ``progress(done)`` every 100 frames and at the end."""
        F = field.shape[0]
        out = []
        for f in range(F):
            out.append(self.update_solution(field[f], None if valid is None else valid[f]))
            if progress is not None and (f + 1) % 100 == 0:
                progress(f + 1)
        if progress is not None:
            progress(F)
        return Solution.concatenate(out) if out else empty_solution(self.unknowns)


def track_one_magnet(layout, field, valid, unknowns, cold, lost_factor, progress, acceptance=True, **lm):
    """Track one magnet through the frames ``field`` (F, S, 3) T with a :class:`Tracker` (``solve(mode="track")``)."""
    F = field.shape[0]
    tracker = Tracker(
        layout,
        fit_moment=unknowns.fit_moment,
        fit_background=unknowns.fit_background,
        group_background=bool(unknowns.groups),
        cold_start=cold,
        lost_factor=lost_factor,
        acceptance=acceptance,
        **lm,
    )
    return tracker.run(field, valid, None if progress is None else lambda done: progress(done, F))
