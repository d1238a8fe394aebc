"""Noise-weighted Levenberg-Marquardt for the 5-DOF magnet pose, batched over frames, with tracking.

:func:`solve` is the entry point: a whole recording ``(F, S, 3)`` is fitted in vectorized passes
(``mode='batch'``, cold start for every frame), or frame by frame warm-starting from the previous
pose (``mode='track'``), falling back to a cold start when the track is lost. :func:`levenberg_marquardt`
is the bare batched iteration from given starts. SI units throughout (m, T, A·m², rad).

The cost per frame is ``½ Σ ((b − b̂)/σ)²`` over the valid sensor components (paper eqs. 6-9, with
each sensor weighted by its noise). The axis constraint (eq. 5) is built into the parametrization,
see :mod:`magloc.localize.pose`. The covariance is ``(JᵀJ)⁻¹`` of the whitened Jacobian at the solution: the
Cramér-Rao covariance at the estimate for the stated sensor noise (not rescaled by the residual; use
``reduced_chi2`` to judge whether the stated noise and the model fit the data).
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np

from magloc.errors import InputError, LocalizationError
from magloc.layout import Layout
from magloc.localize.acceptance import accept, assess
from magloc.localize.coldstart import ColdStart
from magloc.localize.lm import LMRun, Stopping, iterate, normal_matrix, residual_rms, whiten, whitened
from magloc.localize.lm_single import lm_single
from magloc.localize.pose import Unknowns, positive_moments, predict_and_jacobian, retract, start_params

__all__ = [
    "TERMINATION_MESSAGES",
    "FitOptions",
    "Fits",
    "FrameResult",
    "Solution",
    "Tracker",
    "cold_solve",
    "levenberg_marquardt",
    "solve",
    "warm_options",
    "warm_or_cold",
]

TERMINATION_MESSAGES = {
    # -4..-6: the fit stopped but is not a pose (magloc.localize.acceptance, must match its codes).
    -6: "chi2/dof is implausible: the field is not that of one dipole with the stated noise.",
    -5: "The pose lies outside the volume the layout can see.",
    -4: "No magnet: the field is not above the noise.",
    -3: "The measurements or the model are not finite.",
    -2: "Too few valid measurements for the number of unknowns.",
    0: "The maximum number of iterations is exceeded.",
    1: "`ftol` termination condition is satisfied.",
    2: "`xtol` termination condition is satisfied (step below xtol standard deviations).",
    3: "No downhill step exists: the fit is at a minimum to machine precision.",
}

_MODES = ("batch", "track")


@dataclass(frozen=True)
class FrameResult:
    """The fit of one frame. SI units: m, A·m², T, rad.

    Attributes
    ----------
    position : ndarray, shape (3,)
    axis : ndarray, shape (3,)
        Unit vector, south to north pole.
    moment : float
    background : ndarray, shape (3,) or (3G,)
        Estimated uniform background (array frame), zeros when not estimated; one triple per sensor
        group when fitted per group (:attr:`magloc.localize.pose.Unknowns.groups`).
    covariance : ndarray, shape (n, n)
        In the parameter order of :class:`magloc.localize.pose.Unknowns`; NaN when the fit failed.
    sigma_position : float
        1σ RMS position uncertainty ``sqrt(trace(C_pos))``, m.
    sigma_angle : float
        1σ RMS axis-angle uncertainty ``sqrt(C_t1 + C_t2)``, rad.
    residual_rms : float
        RMS of the unweighted residual over the valid components, T.
    chi2 : float
        Weighted residual sum of squares.
    dof : int
        Valid components minus unknowns.
    iterations : int
    status : int
        Key of :data:`TERMINATION_MESSAGES`; > 0 means converged.
    """

    position: np.ndarray
    axis: np.ndarray
    moment: float
    background: np.ndarray
    covariance: np.ndarray
    sigma_position: float
    sigma_angle: float
    residual_rms: float
    chi2: float
    dof: int
    iterations: int
    status: int

    @property
    def converged(self) -> bool:
        """Whether a termination test was met. An optimistic view, as in lmfit: check ``chi2 / dof`` too."""
        return self.status > 0

    @property
    def message(self) -> str:
        """Text for :attr:`status`."""
        return TERMINATION_MESSAGES[self.status]


def _sqrt_variance(var) -> np.ndarray:
    """√ of summed variances; NaN where they are negative: the inverse of a nearly singular JᵀJ can
    come out with a negative diagonal in floating point (seen with noise 9× the stated), and that is
    no uncertainty at all rather than a warning or a complex number."""
    var = np.asarray(var, float)
    return np.sqrt(np.where(var >= 0, var, np.nan))


@dataclass(frozen=True, eq=False)
class Fits:
    """What every batch of F fits holds (:class:`Solution`, :class:`magloc.localize.joint.JointSolution`):
    per-frame arrays with a leading ``F`` axis, and ``names``, the parameters behind the covariance's
    last two axes. Subclasses add fields; ``_META`` names those that are not per frame."""

    position: np.ndarray
    axis: np.ndarray
    moment: np.ndarray
    background: np.ndarray
    covariance: np.ndarray
    residual_rms: np.ndarray
    chi2: np.ndarray
    dof: np.ndarray
    iterations: np.ndarray
    status: np.ndarray
    names: tuple

    _META = ("names",)
    _MESSAGES = TERMINATION_MESSAGES

    def __len__(self) -> int:
        return int(self.status.shape[0])

    @classmethod
    def _per_frame(cls) -> tuple:
        return tuple(f.name for f in fields(cls) if f.name not in cls._META)

    @property
    def converged(self) -> np.ndarray:
        """Boolean (F,): a termination test was met (and, for K magnets, they are separable)."""
        return self.status > 0

    @property
    def reduced_chi2(self) -> np.ndarray:
        """(F,) ``chi2 / dof`` (≈ 1 when the model and the stated noise fit the data)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            return self.chi2 / self.dof

    def message(self, i: int) -> str:
        """Termination message of frame ``i``."""
        return self._MESSAGES[int(self.status[i])]

    def take(self, idx):
        """Frames ``idx`` (an array index)."""
        return replace(self, **{f: getattr(self, f)[idx] for f in self._per_frame()})

    @classmethod
    def from_run(cls, p: dict, run: LMRun, w, n_valid, n: int, status, covariance, **extra):
        """The fits at the end of :func:`magloc.localize.lm.iterate`: its parameters ``p`` (a negative
        fitted moment already made positive), the weights ``w`` (F, M) and valid counts (F,) of
        :func:`magloc.localize.lm.whiten`, ``n`` unknowns per frame, and the subclass's ``extra``
        fields (``names``...)."""
        F = status.shape[0]
        bg = p["background"]
        return cls(
            position=p["position"],
            axis=p["axis"],
            moment=p["moment"],
            background=np.zeros((F, 3)) if bg is None else bg,
            covariance=covariance,
            residual_rms=residual_rms(run.residual, w, n_valid),
            chi2=2 * run.cost,
            dof=n_valid - n,
            iterations=run.iterations,
            status=status,
            **extra,
        )

    @classmethod
    def concatenate(cls, parts):
        """Join fits of consecutive frame ranges."""
        parts = list(parts)
        return replace(parts[0], **{f: np.concatenate([getattr(p, f) for p in parts]) for f in cls._per_frame()})


@dataclass(frozen=True, eq=False)
class Solution(Fits):
    """Fits of a batch of F frames with one magnet; index it (``sol[i]``) for a :class:`FrameResult`.

    Attributes have the shapes of :class:`FrameResult` with a leading ``F`` axis (see :class:`Fits`).
    """

    @property
    def sigma_position(self) -> np.ndarray:
        """(F,) 1σ RMS position uncertainty, m (NaN where the covariance is not positive)."""
        return _sqrt_variance(np.einsum("fii->f", self.covariance[:, :3, :3]))

    @property
    def sigma_angle(self) -> np.ndarray:
        """(F,) 1σ RMS axis-angle uncertainty, rad (NaN where the covariance is not positive)."""
        return _sqrt_variance(self.covariance[:, 3, 3] + self.covariance[:, 4, 4])

    def __getitem__(self, i: int) -> FrameResult:
        return FrameResult(
            position=self.position[i],
            axis=self.axis[i],
            moment=float(self.moment[i]),
            background=self.background[i],
            covariance=self.covariance[i],
            sigma_position=float(self.sigma_position[i]),
            sigma_angle=float(self.sigma_angle[i]),
            residual_rms=float(self.residual_rms[i]),
            chi2=float(self.chi2[i]),
            dof=int(self.dof[i]),
            iterations=int(self.iterations[i]),
            status=int(self.status[i]),
        )


# ----------------------------------------------------------------------------------------------


def _evaluator(layout, unknowns, meas_w, w):
    """``evaluate(idx, p)`` of :func:`magloc.localize.lm.iterate` for one magnet (every field model with its
    exact Jacobian, :func:`magloc.localize.fields.pose_jacobian`)."""
    pos, rot = layout.positions, layout.rotations
    return whitened(
        lambda p: predict_and_jacobian(
            pos, rot, p["position"], p["axis"], p["moment"], p["background"], unknowns, layout.magnet
        ),
        meas_w,
        w,
    )


def _solution(p: dict, unknowns, run: LMRun, w, n_valid, status) -> Solution:
    """Package the final state: the sign convention, the covariance ``(JᵀJ)⁻¹`` and the residual RMS."""
    if unknowns.fit_moment:
        positive_moments(p)
    with np.errstate(all="ignore"):
        J = run.jacobian
        cov = np.linalg.pinv(normal_matrix(J), hermitian=True)
    cov[status < 0] = np.nan
    return Solution.from_run(p, run, w, n_valid, unknowns.n, status, cov, names=unknowns.names)


@dataclass(frozen=True, eq=False)
class FitOptions:
    """The keyword arguments of :func:`levenberg_marquardt` and :func:`magloc.localize.joint.joint_lm`
    (for K magnets the moment gains a K axis).

    Attributes
    ----------
    moment : ndarray, shape (F,) or float, optional
        Starting (or, without ``fit_moment``, fixed) moment, A·m²; default the layout's.
    background : ndarray, shape (F, 3) or (F, 3G), optional
        Starting (or fixed) uniform background in T, array frame (per group with ``unknowns.groups``);
        default zero.
    valid : ndarray of bool, shape (F, S), optional
        Sensors to use per frame.
    unknowns : Unknowns
    max_iter, ftol, xtol
        When a frame's fit stops: :class:`magloc.localize.lm.Stopping`.
    """

    moment: object = None
    background: object = None
    valid: object = None
    unknowns: Unknowns = Unknowns()  # noqa: RUF009 (frozen dataclass: a shared default is safe)
    max_iter: int = Stopping.max_iter
    ftol: float = Stopping.ftol
    xtol: float = Stopping.xtol

    @property
    def stop(self) -> Stopping:
        return Stopping(self.max_iter, self.ftol, self.xtol)


def _single_frame(layout, field, position, axis, o: FitOptions) -> Solution:
    """One frame, pose only (the live tracker's case): the same algorithm without batch bookkeeping."""
    mom0 = layout.moment if o.moment is None else float(np.asarray(o.moment, float).reshape(-1)[0])
    out = lm_single(
        layout,
        field[0],
        np.asarray(position, float).reshape(3),
        np.asarray(axis, float).reshape(3),
        mom0,
        None if o.valid is None else np.asarray(o.valid, bool).reshape(layout.n_sensors),
        o.stop,
    )
    return Solution(background=np.zeros((1, 3)), names=o.unknowns.names, **out)


def levenberg_marquardt(layout: Layout, field, position, axis, **options) -> Solution:
    """Batched Levenberg-Marquardt from given starts (:func:`magloc.localize.lm.iterate`).

    Parameters
    ----------
    layout : Layout
    field : ndarray, shape (F, S, 3)
        Measured field in T, sensor axes, sensors in ``layout.ids`` order.
    position, axis : ndarray, shape (F, 3)
        Starting pose (m, unit vector).
    **options
        :class:`FitOptions`: ``moment``, ``background``, ``valid``, ``unknowns``, ``max_iter``,
        ``ftol``, ``xtol``.

    Returns
    -------
    Solution
    """
    o = FitOptions(**options)
    unknowns = o.unknowns
    field = np.asarray(field, dtype=float)
    F, S = field.shape[:2]
    if S != layout.n_sensors:
        raise InputError(f"Input field must have {layout.n_sensors} sensors; instead received shape {field.shape!r}.")
    if F == 1 and unknowns.n == 5 and o.background is None:
        return _single_frame(layout, field, position, axis, o)
    p = start_params((F,), position, axis, layout.moment if o.moment is None else o.moment, o.background, unknowns)
    w, meas_w = whiten(layout.noise, field, o.valid)  # a NaN component never enters the fit
    n_valid = np.count_nonzero(w, axis=1)
    status = np.where(n_valid < unknowns.n, -2, 0)
    run = iterate(_evaluator(layout, unknowns, meas_w, w), retract(unknowns), p, status, o.stop)
    return _solution(p, unknowns, run, w, n_valid, status)


# ----------------------------------------------------------------------------------------------


def _select(sol: Solution, F: int, K: int) -> Solution:
    """Per frame, the best of K candidate fits (lowest chi², converged preferred)."""
    key = np.where(sol.status > 0, sol.chi2, np.inf).reshape(F, K)
    fallback = np.where(np.isfinite(sol.chi2), sol.chi2, np.inf).reshape(F, K)
    key = np.where(np.isinf(key).all(axis=1, keepdims=True), fallback, key)
    pick = np.arange(F) * K + np.argmin(key, axis=1)
    return sol.take(pick)


def cold_solve(layout, field, valid, unknowns, cold: ColdStart, **lm) -> Solution:
    """Multi-start fit: the candidates of ``cold`` each refined by LM, best kept per frame."""
    F = field.shape[0]
    w, _ = whiten(layout.noise, field, valid)
    pos, mvec, bg, _ = cold.search(np.nan_to_num(field), w)
    K = pos.shape[1]
    norm = np.linalg.norm(mvec, axis=-1)
    axis = np.where(norm[..., None] > 0, mvec / np.where(norm > 0, norm, 1)[..., None], [0, 0, 1.0])
    mom = norm.reshape(-1) if unknowns.fit_moment else None
    rep = lambda a: None if a is None else np.repeat(a, K, axis=0)  # noqa: E731
    sol = levenberg_marquardt(
        layout,
        rep(field),
        pos.reshape(-1, 3),
        axis.reshape(-1, 3),
        moment=mom,
        background=None if bg is None else bg.reshape(F * K, -1),
        valid=rep(valid),
        unknowns=unknowns,
        **lm,
    )
    return _select(sol, F, K)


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
        Estimate the moment magnitude / a uniform background too (see :class:`magloc.localize.pose.Unknowns`).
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
        Apply :func:`magloc.localize.acceptance.classify` (default): a fit is converged only with a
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
        return Solution.concatenate(parts) if parts else _empty(unknowns)
    return _track(layout, field, valid, unknowns, cold_start, lost_factor, progress, acceptance, **lm)


def matching_cold_start(layout, unknowns: Unknowns, cold_start: ColdStart | None = None) -> ColdStart:
    """The cold start of a fit with ``unknowns`` on ``layout`` (one magnet): a new one, or ``cold_start``
    once checked to project out the same background (InputError otherwise)."""
    if cold_start is None:
        return ColdStart(layout, fit_background=unknowns.fit_background, group_background=bool(unknowns.groups))
    if cold_start.fit_background != unknowns.fit_background or cold_start.groups != unknowns.groups:
        raise InputError("Input cold_start must be built with the same fit_background and group_background as the fit.")
    return cold_start


def _empty(unknowns):
    n = unknowns.n
    z = np.zeros((0, 3))
    e = np.zeros(0)
    return Solution(
        position=z,
        axis=z,
        moment=e,
        background=z,
        covariance=np.zeros((0, n, n)),
        residual_rms=e,
        chi2=e,
        dof=e.astype(int),
        iterations=e.astype(int),
        status=e.astype(int),
        names=unknowns.names,
    )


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
    """One tracking step's choice (:class:`Tracker`, :class:`magloc.localize.multitrack.MultiTracker`).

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
        self._n_misfit = self._next_misfit = 0
        self.reset()

    def reset(self) -> None:
        """Forget the track (the next frame is a cold start); the model error the frames showed is kept."""
        self._prev = None
        self._typical = None

    def _accept(self, best, fr, vf):
        """The acceptance test allowing for the model error the recent frames show (their ε_f² pooled
        with this frame's, :func:`magloc.localize.acceptance.assess`)."""
        unk = self.unknowns
        n = self._n_misfit
        pool = (self._misfit[:n, 0], self._misfit[:n, 1])
        a = assess(best, self.layout, fr, vf, unk.fit_background, unk.groups, pool=pool)
        if a.weight[0] > 0:  # a magnet seen in the volume: its misfit joins the pool (a ring buffer)
            self._misfit[self._next_misfit] = a.misfit[0], a.weight[0]
            self._next_misfit = (self._next_misfit + 1) % len(self._misfit)
            self._n_misfit = min(n + 1, len(self._misfit))
        if np.array_equal(a.status, best.status):
            return best
        return replace(best, status=a.status)

    def update_solution(self, field, valid=None) -> Solution:
        """Fit one frame ``(S, 3)`` (T) and return a one-frame :class:`Solution`."""
        fr = np.asarray(field, float).reshape(1, self.layout.n_sensors, 3)
        vf = None if valid is None else np.asarray(valid, bool).reshape(1, -1)
        prev, unk = self._prev, self.unknowns
        warm = None
        if prev is not None:
            warm = levenberg_marquardt(
                self.layout, fr, prev.position, prev.axis, **warm_options(prev, unk, vf), **self.lm
            )
        best, _ = warm_or_cold(
            warm,
            lambda chi2, dof: chi2 / max(int(dof), 1) <= self.lost_factor * max(1.0, self._typical),
            lambda: cold_solve(self.layout, fr, vf, unk, self.cold, **self.lm),
        )
        if self.acceptance:
            best = self._accept(best, fr, vf)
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
        return Solution.concatenate(out) if out else _empty(self.unknowns)


def _track(layout, field, valid, unknowns, cold, lost_factor, progress, acceptance=True, **lm):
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
