"""Frame-by-frame tracking of K magnets with identities kept, optionally through the motion filter.

Each :meth:`MultiTracker.update` predicts every magnet's position (the last pose, or the filter's
prediction with ``motion='cv'``), fits the frame warm from there with the joint LM, and falls back to
the K-magnet cold start when the warm fit does not converge or its ``chi2/dof`` exceeds
``lost_factor · max(1, typical)`` (as :class:`magloc.localize.tracking.tracker.Tracker`). The magnets of a fit
are then matched to the predicted positions by minimum total distance
(:func:`scipy.optimize.linear_sum_assignment`), so a label follows its magnet. When the cold start
fails that test too, the frame gets status ``BAD_FIT`` and no pose: the fit is a wrong minimum (two
magnets on top of each other, say), not a pose to report. Counted in
:class:`TrackStats`: ``reacquisitions`` (cold starts after the track was lost) and ``swaps`` (frames
where the match reordered the fit's magnets, i.e. labels that would otherwise have changed hands).

With ``motion='cv'`` the pose reported is the filter's (:class:`magloc.localize.tracking.motion.CVFilter`)
and its covariance the filter's posterior; a frame whose filtered residual fails the same
``lost_factor`` test restarts the filter from the single-frame fit.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from magloc.errors import InputError
from magloc.localize.fit.acceptance import BAD_FIT, visible_distance
from magloc.localize.fit.coldstart import ColdStart
from magloc.localize.fit.joint import (
    JointSolution,
    accept_joint,
    check_unknowns,
    checked_cold_start,
    cold_joint,
    joint_lm,
)
from magloc.localize.fit.unknowns import Unknowns
from magloc.localize.tracking.motion import MOTIONS, CVFilter, MotionModel, pose_index
from magloc.localize.tracking.smoother import smooth_segment
from magloc.localize.tracking.tracker import warm_options, warm_or_cold

__all__ = ["MultiTracker", "TrackStats", "smoothed_segments", "track"]


@dataclass
class TrackStats:
    """Counts over a run: frames, cold starts, re-acquisitions, identity swaps, filter restarts."""

    frames: int = 0
    cold_starts: int = 0
    reacquisitions: int = 0
    swaps: int = 0
    filter_restarts: int = 0

    def summary(self) -> str:
        return (
            f"{self.frames} frames, {self.cold_starts} cold starts ({self.reacquisitions} re-acquisitions), "
            f"{self.swaps} identity swaps corrected, {self.filter_restarts} filter restarts"
        )


class MultiTracker:
    """Track the K magnets of ``layout`` frame by frame (module docstring).

    Parameters
    ----------
    layout : Layout
    motion : {'none', 'cv'}
    model : MotionModel
        Process noise for ``motion='cv'``.
    dt : float
        Default frame period (s) when :meth:`update` gets no time.
    fit_moment, fit_background : bool
        ``fit_moment`` not with ``motion='cv'`` (the filter keeps the layout's moments); the filter
        profiles a fitted background out of each frame (:class:`magloc.localize.tracking.motion.CVFilter`).
    group_background : bool
        With ``fit_background``: one background per sensor group when the layout names groups (as
        :class:`magloc.localize.tracking.tracker.Tracker`), in the fits and in the filter.
    lost_factor : float
    cold_start : ColdStart, optional
        On ``layout.single(0)``, with the same background as the fit.
    """

    def __init__(
        self,
        layout,
        *,
        motion: str = "none",
        model: MotionModel | None = None,
        dt: float = 0.02,
        fit_moment: bool = False,
        fit_background: bool = False,
        group_background: bool = False,
        lost_factor: float = 3.0,
        cold_start: ColdStart | None = None,
        record: bool = False,
        **lm,
    ):
        if motion not in MOTIONS:
            raise InputError(f"Input motion must be one of {MOTIONS}; instead received {motion!r}.")
        if motion == "cv" and fit_moment:
            raise InputError(
                "Input motion 'cv' keeps the layout's moments; it cannot be combined with fitting moments."
            )
        self.layout = layout
        self.unknowns = Unknowns.for_layout(layout, fit_moment, fit_background, group_background)
        self._n = check_unknowns(layout, self.unknowns)
        self.cold = checked_cold_start(layout, self.unknowns, cold_start)
        self._visible = visible_distance(layout)
        self._noise = float(np.median(layout.noise))
        self.motion = motion
        self.filter = None
        if motion == "cv":
            bg = {"fit_background": fit_background, "group_background": group_background}
            self.filter = CVFilter(layout, model or MotionModel(), **bg)
            if record:  # keep the filter's states for the smoother (magloc.localize.tracking.smoother)
                self.filter.segments = []
        #: With ``record``: the frame index of each recorded filter step, segment by segment.
        self.segment_frames: list[list[int]] = []
        self.dt = float(dt)
        self.lost_factor = float(lost_factor)
        self.lm = lm
        self.stats = TrackStats()
        self.reset()

    def reset(self) -> None:
        """Forget the track (the next frame is a cold start)."""
        self._prev: JointSolution | None = None
        self._typical = None
        self._t = None
        if self.filter is not None:
            self.filter.initialized = False

    def _gate(self, chi2, dof) -> bool:
        red = chi2 / max(int(dof), 1)
        return bool(np.isfinite(red) and red <= self.lost_factor * max(1.0, self._typical or 1.0))

    def _fit(self, fr, vf, predicted):
        """Single-frame joint fit warm from ``predicted`` (K, 3) positions; cold start when lost."""
        prev, unk = self._prev, self.unknowns
        warm = None
        if prev is not None:
            warm = joint_lm(self.layout, fr, predicted[None], prev.axis, **warm_options(prev, unk, vf), **self.lm)
        best, cold = warm_or_cold(warm, self._gate, lambda: cold_joint(self.layout, fr, vf, unk, self.cold, **self.lm))
        if cold:
            self.stats.cold_starts += 1
            if prev is not None:
                self.stats.reacquisitions += 1
        return best

    def _assign(self, sol: JointSolution, predicted) -> JointSolution:
        if self.layout.n_magnets == 1 or predicted is None:
            return sol
        cost = np.linalg.norm(predicted[:, None, :] - sol.position[0][None, :, :], axis=-1)
        # magnets of different moment must not trade labels: make that expensive
        mom = self.layout.moments
        cost = cost + 1.0 * (np.abs(mom[:, None] - mom[None, :]) > 1e-3 * mom.max())
        # Imported here: scipy.optimize takes about 0.8 s to import, and every `magloc` command (its
        # --help too) loads this module through the live pipeline; only a K-magnet track needs it.
        from scipy.optimize import linear_sum_assignment

        rows, cols = linear_sum_assignment(cost)
        perm = cols[np.argsort(rows)]
        if np.any(perm != np.arange(len(perm))):
            self.stats.swaps += 1
            sol = sol.permuted(perm[None])
        return sol

    def update(self, field, valid=None, t: float | None = None) -> JointSolution:
        """Track one frame ``field`` (S, 3) T (``t`` in s, for the filter's step); a one-frame JointSolution."""
        S = self.layout.n_sensors
        fr = np.asarray(field, float).reshape(1, S, 3)
        vf = None if valid is None else np.asarray(valid, bool).reshape(1, S)
        dt = self.dt if t is None or self._t is None else max(float(t) - self._t, 1e-6)
        self._t = None if t is None else float(t)
        self.stats.frames += 1
        filt = self.filter
        if filt is not None and filt.initialized:
            filt.predict(dt)
            chi2, n_valid = filt.update(fr[0], None if vf is None else vf[0])
            dof = n_valid - self._n
            if self._gate(chi2, dof):
                out = self._filtered(chi2, dof)
                self._remember(out)
                if filt.segments is not None:
                    self.segment_frames[-1].append(self.stats.frames - 1)
                return out
            self.stats.filter_restarts += 1
            filt.initialized = False
            if filt.segments is not None:  # the update just recorded is not this frame's pose
                filt.segments[-1].pop()
        predicted = None if self._prev is None else self._prev.position[0]
        sol = accept_joint(
            self._assign(self._fit(fr, vf, predicted), predicted), self.layout, fr, vf, visible=self._visible
        )
        typical = self._typical
        if sol.status[0] > 0 and typical is not None and not self._gate(sol.chi2[0], sol.dof[0]):
            # neither the warm fit nor the cold start explains the frame nearly as well as the track's
            # frames were: a pose here is a wrong minimum (two magnets on top of each other leave one
            # fitted magnet 30 mm off, at 3-5x the track's chi2/dof), so the frame gets no pose
            sol = replace(sol, status=np.array([BAD_FIT]))
        if sol.status[0] > 0:
            self._remember(sol)
            if filt is not None:
                n = 5 * self.layout.n_magnets  # the pose block (the fit's background comes after)
                filt.start(sol.position[0], sol.axis[0], sol.covariance[0, :n, :n])
                if filt.segments is not None:
                    self.segment_frames.append([self.stats.frames - 1])
        else:
            self.reset()
            self._typical = typical  # the track is lost, not the data's misfit scale the gate measures
        return sol

    def _remember(self, sol):
        self._prev = sol
        red = sol.chi2[0] / max(int(sol.dof[0]), 1)
        self._typical = red if self._typical is None else 0.9 * self._typical + 0.1 * red

    def _filtered(self, chi2, dof) -> JointSolution:
        f, K = self.filter, self.layout.n_magnets
        prev = self._prev
        cov = f.pose_covariance()
        background = np.zeros((1, 3))
        if self.unknowns.fit_background:  # the background profiled out of the update, and its covariance
            background = f.background[None].copy()
            cov = np.block([[cov, f.cross_cov], [f.cross_cov.T, f.background_cov]])
        return JointSolution(
            position=f.p[None].copy(),
            axis=f.u[None].copy(),
            moment=self.layout.moments[None].copy(),
            background=background,
            covariance=cov[None],
            inflation=prev.inflation.copy() if prev is not None else np.ones((1, K)),
            residual_rms=np.array([np.sqrt(chi2 / max(dof + self._n, 1)) * self._noise]),
            chi2=np.array([chi2]),
            dof=np.array([dof]),
            iterations=np.array([f.last_iterations]),
            status=np.array([1]),
            names=prev.names,
            labels=prev.labels,
        )


def track(
    layout, field, *, t=None, valid=None, progress=None, smooth: bool = False, **kw
) -> tuple[JointSolution, TrackStats]:
    """Track every frame of ``field`` (F, S, 3) T with a :class:`MultiTracker` (keywords); ``t`` (F,) s.

    ``smooth`` (with ``motion='cv'``): afterwards, each stretch of filtered frames between two filter
    starts is smoothed backwards (:func:`magloc.localize.tracking.smoother.smooth_segment`): the poses
    and covariances become the smoother's, which use the frames after each one too.
    """
    if smooth and kw.get("motion", "none") != "cv":
        raise InputError("Input smooth needs the motion filter (motion 'cv'); instead received motion 'none'.")
    tr = MultiTracker(layout, record=smooth, **kw)
    F = field.shape[0]
    out = []
    for f in range(F):
        out.append(tr.update(field[f], None if valid is None else valid[f], None if t is None else float(t[f])))
        if progress is not None and (f + 1) % 100 == 0:
            progress(f + 1, F)
    if progress is not None:
        progress(F, F)
    if not out:
        raise InputError("Input field must have at least one frame; instead received none.")
    sol = JointSolution.concatenate(out)
    if smooth:
        sol = _smoothed(tr, sol)
    return sol, tr.stats


def smoothed_segments(tr: MultiTracker):
    """The smoother's poses of a run of ``tr`` (made with ``record=True``), one recorded segment (the
    filtered frames between two filter starts) at a time, those of at least two frames: yields
    ``(frames, position, axis, covariance)``, the tracker's frame indices (n,) (0 = its first
    :meth:`MultiTracker.update`), position and axis (n, K, 3) in the array frame (m, unit) and the
    smoothed pose covariance (n, 5K, 5K) in the order of a :class:`JointSolution`'s pose block."""
    if tr.filter is None or tr.filter.segments is None:
        raise InputError("Input tracker must have run the motion filter with record=True; instead it has no record.")
    pi = pose_index(tr.layout.n_magnets)
    for steps, frames in zip(tr.filter.segments, tr.segment_frames, strict=True):
        if len(steps) < 2:
            continue
        p, u, P = smooth_segment(steps)
        yield np.asarray(frames), p, u, P[:, pi][:, :, pi]


def _smoothed(tr: MultiTracker, sol: JointSolution) -> JointSolution:
    """``sol`` with the filtered frames' poses and pose covariances replaced by the smoother's."""
    position, axis, cov = sol.position.copy(), sol.axis.copy(), sol.covariance.copy()
    for idx, p, u, P in smoothed_segments(tr):
        position[idx], axis[idx] = p, u
        cov[idx, : P.shape[-1], : P.shape[-1]] = P
    return replace(sol, position=position, axis=axis, covariance=cov)
