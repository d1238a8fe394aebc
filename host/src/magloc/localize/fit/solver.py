"""Noise-weighted Levenberg-Marquardt for the 5-DOF magnet pose, batched over frames, with tracking.

:func:`solve` is the entry point: a whole recording ``(F, S, 3)`` is fitted in vectorized passes
(``mode='batch'``, cold start for every frame), or frame by frame warm-starting from the previous
pose (``mode='track'``), falling back to a cold start when the track is lost. :func:`levenberg_marquardt`
is the bare batched iteration from given starts. SI units throughout (m, T, A·m², rad).

The cost per frame is ``½ Σ ((b − b̂)/σ)²`` over the valid sensor components (paper eqs. 6-9, with
each sensor weighted by its noise). The axis constraint (eq. 5) is built into the parametrization,
see :mod:`magloc.localize.fit.unknowns`. The covariance is ``(JᵀJ)⁻¹`` of the whitened Jacobian at the solution: the
Cramér-Rao covariance at the estimate for the stated sensor noise (not rescaled by the residual; use
``reduced_chi2`` to judge whether the stated noise and the model fit the data).
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np

from magloc.errors import InputError
from magloc.layout import Layout
from magloc.localize.fit.acceptance import implausible_chi2
from magloc.localize.fit.coldstart import ColdStart
from magloc.localize.fit.lm import LMRun, Stopping, iterate, normal_matrix, residual_rms, whiten, whitened
from magloc.localize.fit.lm_frame import FrameParts, lm_frame_parts
from magloc.localize.fit.unknowns import Unknowns, positive_moments, predict_and_jacobian, retract, start_params

__all__ = [
    "empty_solution",
    "matching_cold_start",
    "sqrt_variance",
    "TERMINATION_MESSAGES",
    "FitOptions",
    "Fits",
    "FrameResult",
    "Solution",
    "cold_solve",
    "levenberg_marquardt",
    "single_frame",
]

TERMINATION_MESSAGES = {
    # -4..-6: the fit stopped but is not a pose (magloc.localize.fit.acceptance, must match its codes).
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
        group when fitted per group (:attr:`magloc.localize.fit.unknowns.Unknowns.groups`).
    covariance : ndarray, shape (n, n)
        In the parameter order of :class:`magloc.localize.fit.unknowns.Unknowns`; NaN when the fit failed.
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


def sqrt_variance(var) -> np.ndarray:
    """√ of summed variances; NaN where they are negative: the inverse of a nearly singular JᵀJ can
    come out with a negative diagonal in floating point (seen with noise 9× the stated), and that is
    no uncertainty at all rather than a warning or a complex number."""
    var = np.asarray(var, float)
    return np.sqrt(np.where(var >= 0, var, np.nan))


@dataclass(frozen=True, eq=False)
class Fits:
    """What every batch of F fits holds (:class:`Solution`, :class:`magloc.localize.fit.joint.JointSolution`):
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
        """The fits at the end of :func:`magloc.localize.fit.lm.iterate`: its parameters ``p`` (a negative
        fitted moment already made positive), the weights ``w`` (F, M) and valid counts (F,) of
        :func:`magloc.localize.fit.lm.whiten`, ``n`` unknowns per frame, and the subclass's ``extra``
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
        return sqrt_variance(np.einsum("fii->f", self.covariance[:, :3, :3]))

    @property
    def sigma_angle(self) -> np.ndarray:
        """(F,) 1σ RMS axis-angle uncertainty, rad (NaN where the covariance is not positive)."""
        return sqrt_variance(self.covariance[:, 3, 3] + self.covariance[:, 4, 4])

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
    """``evaluate(idx, p)`` of :func:`magloc.localize.fit.lm.iterate` for one magnet (every field model with its
    exact Jacobian, :func:`magloc.localize.fit.magnet_models.pose_jacobian`)."""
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
        A = normal_matrix(run.jacobian)
        finite = np.isfinite(A).all(axis=(1, 2))
        cov = np.full_like(A, np.nan)
        # a frame whose model went non-finite (a fit driven to a zero moment, say) has no covariance; the
        # batched pseudo-inverse would fail for every frame on its account
        cov[finite] = np.linalg.pinv(A[finite], hermitian=True)
    status = np.where(finite | (status < 0), status, -3)
    cov[status < 0] = np.nan
    return Solution.from_run(p, run, w, n_valid, unknowns.n, status, cov, names=unknowns.names)


@dataclass(frozen=True, eq=False)
class FitOptions:
    """The keyword arguments of :func:`levenberg_marquardt` and :func:`magloc.localize.fit.joint.joint_lm`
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
        When a frame's fit stops: :class:`magloc.localize.fit.lm.Stopping`.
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


def single_frame(layout, field, position, axis, **options) -> tuple[Solution, FrameParts]:
    """One frame ``(1, S, 3)`` T, pose only (the live tracker's case; :class:`FitOptions` without a
    background or optional unknowns): the algorithm of :func:`levenberg_marquardt` without batch
    bookkeeping, and the fit's :class:`magloc.localize.fit.lm_frame.FrameParts`."""
    o = FitOptions(**options)
    mom0 = layout.moment if o.moment is None else float(np.asarray(o.moment, float).reshape(-1)[0])
    out, parts = lm_frame_parts(
        layout,
        field[0],
        np.asarray(position, float).reshape(3),
        np.asarray(axis, float).reshape(3),
        mom0,
        None if o.valid is None else np.asarray(o.valid, bool).reshape(layout.n_sensors),
        o.stop,
    )
    return Solution(background=np.zeros((1, 3)), names=o.unknowns.names, **out), parts


def levenberg_marquardt(layout: Layout, field, position, axis, **options) -> Solution:
    """Batched Levenberg-Marquardt from given starts (:func:`magloc.localize.fit.lm.iterate`).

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
    if layout.n_sensors != S:
        raise InputError(f"Input field must have {layout.n_sensors} sensors; instead received shape {field.shape!r}.")
    if F == 1 and unknowns.n == 5 and o.background is None:
        return single_frame(layout, field, position, axis, **options)[0]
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
    """Multi-start fit: the candidates of ``cold`` refined by LM, the best kept per frame.

    The best grid candidate is refined first in every frame; the others only where that fit is in
    doubt (:func:`_in_doubt`: not converged, an implausible chi², or a runner-up the grid ranks nearly
    as well). On 20,000 random frames over the built-in board the first candidate's fit was never worse
    than the best of three, and refining one start instead of three is most of a batch's LM time.
    """
    F = field.shape[0]
    w, _ = whiten(layout.noise, field, valid)
    pos, mvec, bg, cost = cold.search(np.nan_to_num(field), w)
    K = pos.shape[1]
    norm = np.linalg.norm(mvec, axis=-1)
    axis = np.where(norm[..., None] > 0, mvec / np.where(norm > 0, norm, 1)[..., None], [0, 0, 1.0])

    def refine(frames, k):  # LM from candidates k (a slice) of ``frames``
        n = len(range(*k.indices(K)))
        rep = lambda a: None if a is None else np.repeat(a[frames], n, axis=0)  # noqa: E731
        return levenberg_marquardt(
            layout,
            rep(field),
            pos[frames, k].reshape(-1, 3),
            axis[frames, k].reshape(-1, 3),
            moment=norm[frames, k].reshape(-1) if unknowns.fit_moment else None,
            background=None if bg is None else bg[frames, k].reshape(-1, bg.shape[-1]),
            valid=rep(valid),
            unknowns=unknowns,
            **lm,
        ), n

    every = np.arange(F)
    first, _ = refine(every, slice(0, 1))
    if K == 1:
        return first
    doubt = np.flatnonzero(_in_doubt(first, cost))
    if doubt.size == 0:
        return first
    rest, n = refine(doubt, slice(1, K))
    # each frame in doubt: its first fit followed by its n others, then the best of the K
    D = doubt.size
    pooled = Solution.concatenate([first.take(doubt), rest])
    order = np.column_stack([np.arange(D), D + np.arange(D * n).reshape(D, n)]).ravel()
    best = _select(pooled.take(order), D, K)
    idx = every.copy()
    idx[doubt] = F + np.arange(doubt.size)
    return Solution.concatenate([first, best]).take(idx)


#: A runner-up whose linear residual on the grid is within this factor of the best's is refined too.
_AMBIGUOUS_GRID = 1.05


def _in_doubt(first: Solution, cost) -> np.ndarray:
    """(F,) bool: frames whose fit from the best grid candidate may not be the global minimum."""
    return ~(first.status > 0) | implausible_chi2(first, 1e-3) | (cost[:, 1] <= _AMBIGUOUS_GRID * cost[:, 0])


def matching_cold_start(layout, unknowns: Unknowns, cold_start: ColdStart | None = None) -> ColdStart:
    """The cold start of a fit with ``unknowns`` on ``layout`` (one magnet): a new one, or ``cold_start``
    once checked to project out the same background (InputError otherwise)."""
    if cold_start is None:
        return ColdStart(layout, fit_background=unknowns.fit_background, group_background=bool(unknowns.groups))
    if cold_start.fit_background != unknowns.fit_background or cold_start.groups != unknowns.groups:
        raise InputError("Input cold_start must be built with the same fit_background and group_background as the fit.")
    return cold_start


def empty_solution(unknowns):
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
