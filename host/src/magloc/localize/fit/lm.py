"""The Levenberg-Marquardt iteration every magnet fit shares, batched over frames.

:func:`iterate` runs F independent fits at once; a model enters only through two callbacks, the
whitened residual with its Jacobian (``evaluate``) and the update of its parameters by a step
(``retract``), so the single-magnet fit (:func:`magloc.localize.fit.solver.levenberg_marquardt`) and
the joint K-magnet fit (:func:`magloc.localize.fit.joint.joint_lm`) are one algorithm:

- the step solves ``(JᵀJ + λ D) δ = Jᵀr`` with ``D`` the diagonal of ``JᵀJ`` (Marquardt's scaling,
  floored so an unconstrained parameter still gets a finite step, :func:`damped_step`);
- a trial that lowers the cost is taken and λ shrinks, otherwise λ grows (:class:`Damping`);
- a frame stops (its own status, the others go on) when a taken step lowered the cost by less than
  ``ftol`` of it (status 1), when the step from a just-accepted point is below ``xtol`` standard
  deviations (status 2; that step is not spent), when λ passes its ceiling (3, no downhill step) or
  after ``max_iter`` trials (0).

:func:`iterate_one` is the same iteration for one frame with scalar bookkeeping: for a single frame
the batch's index arrays cost more than the arithmetic (about half of a live tracker's fit), so the
live fast path (:mod:`magloc.localize.fit.lm_frame`) runs there; tests/fit/test_lm_frame.py checks
that both give the same fit. The cost of a frame is ``½ rᵀr`` of its whitened residual ``r``
(dimensionless: residual over noise); :func:`whiten` builds the weights from a layout's noise.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

__all__ = [
    "DAMPING",
    "Damping",
    "LMRun",
    "damped_step",
    "floored_diagonal",
    "iterate",
    "residual_rms",
    "whiten",
    "whitened",
]


@dataclass(frozen=True)
class Damping:
    """Marquardt's damping schedule.

    λ starts at ``initial``; after an accepted step it is divided by ``down`` (not below ``floor``),
    after a rejected one multiplied by ``up``; past ``ceiling`` no downhill step is left.
    """

    initial: float = 1e-3
    down: float = 3.0
    up: float = 4.0
    floor: float = 1e-12
    ceiling: float = 1e10


DAMPING = Damping()


@dataclass(frozen=True)
class Stopping:
    """When a frame's fit stops (module docstring).

    Attributes
    ----------
    max_iter : int
        Trials (evaluations after the start) per frame.
    ftol : float
        Stop when an accepted step lowers the cost by less than ``ftol`` times the cost.
    xtol : float
        Stop when the step from the start or from a just-accepted point is below ``xtol`` standard
        deviations (``sqrt(δᵀ JᵀJ δ) < xtol``); that last, negligible step is not taken.
    """

    max_iter: int = 100
    ftol: float = 1e-9
    xtol: float = 1e-3


@dataclass(frozen=True, eq=False)
class LMRun:
    """The state :func:`iterate` ends in (the parameters themselves are updated in place).

    Attributes
    ----------
    residual : ndarray, shape (F, M)
        Whitened residual at the final parameters (dimensionless).
    jacobian : ndarray, shape (F, M, n)
        Its Jacobian (per unit of each parameter).
    cost : ndarray, shape (F,)
        ``½ Σ residual²``.
    iterations : ndarray of int, shape (F,)
        Trials evaluated per frame.
    """

    residual: np.ndarray
    jacobian: np.ndarray
    cost: np.ndarray
    iterations: np.ndarray


@dataclass(frozen=True, eq=False)
class OneRun:
    """The state :func:`iterate_one` ends in: the parameters ``x``, the whitened residual ``(M,)`` and
    Jacobian ``(M, n)`` there, the cost ``½ rᵀr``, the trials evaluated and the status code."""

    x: object
    residual: np.ndarray
    jacobian: np.ndarray
    cost: float
    iterations: int
    status: int


def whiten(noise, field, valid=None):
    """Weights and whitened measurements of F frames.

    Parameters
    ----------
    noise : ndarray, shape (S, 3)
        Per-sensor, per-axis noise σ, T.
    field : ndarray, shape (F, S, 3)
        T; a non-finite component gets weight 0 (never enters a fit).
    valid : ndarray of bool, shape (F, S), optional
        Sensors to use.

    Returns
    -------
    w : ndarray, shape (F, 3S)
        ``1/σ`` per component, 0 where excluded, 1/T.
    meas_w : ndarray, shape (F, 3S)
        ``field · w`` (0 where excluded).
    """
    F, S = field.shape[:2]
    w = np.broadcast_to(1.0 / noise, (F, S, 3)).copy()
    if valid is not None:
        w *= np.asarray(valid, bool).reshape(F, S)[..., None]
    finite = np.isfinite(field)
    w[~finite] = 0.0
    w = w.reshape(F, -1)
    return w, np.where(finite, field, 0.0).reshape(F, -1) * w


def whitened(model, meas_w, w):
    """The ``evaluate`` of :func:`iterate` for a model in physical units.

    ``model(p)`` gives the prediction ``(F', ...)`` T at the parameters ``p`` of F' frames and its
    Jacobian ``(F', ..., n)``, in the component order of :func:`whiten`'s ``w`` and ``meas_w`` (F, M).
    """

    def evaluate(idx, p):
        pred, jac = model(p)
        r = meas_w[idx] - pred.reshape(len(idx), -1) * w[idx]
        return r, jac.reshape(len(idx), r.shape[1], -1) * w[idx, :, None]

    return evaluate


def floored_diagonal(d):
    """Marquardt's scaling ``d`` (..., n), the diagonal of ``JᵀJ``, floored at 1e-12 of its largest
    entry so a parameter the data do not constrain still gets a finite, damped step."""
    return np.maximum(d, 1e-12 * d.max(axis=-1, keepdims=True) + 1e-300)


def normal_matrix(J):
    """``JᵀJ`` (..., n, n) of stacked Jacobians ``J`` (..., M, n).

    By ``matmul``, which runs on BLAS: ``einsum`` without ``optimize`` does not, and for (20,000, 60, 15)
    it measured 8× slower here.
    """
    return np.matmul(np.swapaxes(J, -1, -2), J)


def damped_step(J, r, lam):
    """The Levenberg-Marquardt step of F frames.

    Parameters
    ----------
    J : ndarray, shape (F, M, n)
        Whitened Jacobian of the prediction (the residual is ``r = b − b̂``).
    r : ndarray, shape (F, M)
        Whitened residual.
    lam : ndarray, shape (F,)
        Damping.

    Returns
    -------
    step : ndarray, shape (F, n)
        ``(JᵀJ + λ D)⁻¹ Jᵀr``; a singular system falls back to the pseudo-inverse.
    A : ndarray, shape (F, n, n)
        The normal matrix ``JᵀJ``.
    """
    A = normal_matrix(J)
    g = np.matmul(r[:, None, :], J)[:, 0]
    diag = floored_diagonal(np.einsum("fii->fi", A))
    M = A + (lam[:, None] * diag)[..., None] * np.eye(A.shape[-1])
    try:
        step = np.linalg.solve(M, g[..., None])[..., 0]
    except np.linalg.LinAlgError:
        step = np.einsum("fij,fj->fi", np.linalg.pinv(M), g)
    return step, A


def iterate(
    evaluate,
    retract,
    params: dict,
    status,
    stop: Stopping,
    damping: Damping = DAMPING,
) -> LMRun:
    """Levenberg-Marquardt on the frames whose ``status`` is 0 (module docstring).

    Parameters
    ----------
    evaluate : callable(idx, p) -> (r, J)
        Whitened residual ``(len(idx), M)`` and Jacobian ``(len(idx), M, n)`` of frames ``idx`` at
        parameters ``p`` (a dict like ``params``, rows for ``idx`` only). Called under
        ``np.errstate(all="ignore")``: a trial may overflow, and a non-finite cost is rejected.
    retract : callable(p, step) -> dict
        The parameters ``p`` (rows of some frames) moved by ``step`` (rows, n).
    params : dict of str to ndarray or None
        Per-frame parameter arrays (leading axis F; None for an absent one); accepted steps are
        written into them.
    status : ndarray of int, shape (F,)
        0 for the frames to fit; others (already failed) are left alone. Updated in place with the
        codes of the module docstring, −3 where the starting cost is not finite.
    stop : Stopping
    damping : Damping

    Returns
    -------
    LMRun
    """
    F = status.shape[0]
    iters = np.zeros(F, dtype=int)
    with np.errstate(all="ignore"):
        r, J = evaluate(np.arange(F), params)
        cost = 0.5 * np.einsum("fm,fm->f", r, r)
    status[~np.isfinite(cost) & (status == 0)] = -3
    lam = np.full(F, damping.initial)
    active = np.flatnonzero(status == 0)
    fresh = np.ones(F, dtype=bool)  # at the start or just after an accepted step
    for _ in range(stop.max_iter):
        if active.size == 0:
            break
        step, A = damped_step(J[active], r[active], lam[active])
        # xtol: when the step from a freshly accepted point (or the start) is below xtol standard
        # deviations, the fit has converged; stop without spending an evaluation on that step.
        small_x = fresh[active] & (np.sqrt(np.abs(np.einsum("fi,fij,fj->f", step, A, step))) < stop.xtol)
        status[active[small_x]] = 2
        active, step = active[~small_x], step[~small_x]
        if active.size == 0:
            break
        trial = retract({k: None if v is None else v[active] for k, v in params.items()}, step)
        with np.errstate(all="ignore"):
            r_t, J_t = evaluate(active, trial)
            cost_t = 0.5 * np.einsum("fm,fm->f", r_t, r_t)
        iters[active] += 1
        old = cost[active]
        ok = np.isfinite(cost_t) & (cost_t <= old)
        acc, rej = active[ok], active[~ok]
        for k, v in params.items():
            if v is not None:
                v[acc] = trial[k][ok]
        r[acc], J[acc], cost[acc] = r_t[ok], J_t[ok], cost_t[ok]
        lam[acc] = np.maximum(lam[acc] / damping.down, damping.floor)
        lam[rej] *= damping.up
        fresh[acc] = True
        fresh[rej] = False
        # termination tests (accepted steps only; rejected ones retry with a larger damping)
        status[active[ok & ((old - cost_t) <= stop.ftol * old)]] = 1
        status[rej[lam[rej] > damping.ceiling]] = 3
        active = active[status[active] == 0]
    return LMRun(r, J, cost, iters)


def residual_rms(r, w, n_valid):
    """(F,) RMS of the unweighted residual over the valid components, T, from the whitened residual
    ``r`` (F, M), the weights ``w`` (F, M) of :func:`whiten` and the valid counts (F,)."""
    resid = r / np.where(w > 0, w, 1.0)
    with np.errstate(all="ignore"):
        return np.sqrt(np.einsum("fm,fm->f", resid, resid) / n_valid)


@functools.cache
def _dposv():
    """LAPACK's dposv, looked up on first use (scipy.linalg is not imported by every command)."""
    from scipy.linalg.lapack import dposv

    return dposv


def _solve_spd(A, b):
    """``A⁻¹ b`` for one small damped normal matrix ``A`` (positive definite unless the fit degenerated).

    LAPACK's Cholesky solve called directly: ``np.linalg.solve`` spends 4 of its 5 µs on a 5×5 system in
    Python checks (each trial step of the live tracker solves one). Not positive definite, or not
    finite: ``np.linalg.solve``, then the pseudo-inverse, as before.
    """
    _, x, info = _dposv()(A, b)
    if info == 0:
        return x
    try:
        return np.linalg.solve(A, b)
    except np.linalg.LinAlgError:
        return np.linalg.pinv(A) @ b


def iterate_one(
    evaluate,
    retract,
    x,
    status: int,
    stop: Stopping,
    damping: Damping = DAMPING,
) -> OneRun:
    """:func:`iterate` for one frame (same steps, tests and status codes), without index arrays.

    Parameters
    ----------
    evaluate : callable(x) -> (r, J, aux)
        Whitened residual ``(M,)`` and Jacobian ``(M, n)`` at parameters ``x``, and whatever the
        model needs to step from ``x`` (passed on to ``retract``). Called under
        ``np.errstate(all="ignore")`` by the caller's choice (see :func:`magloc.localize.fit.lm_frame.lm_frame`).
    retract : callable(x, aux, step) -> x
        The parameters moved by ``step`` (n,).
    x : object
        Starting parameters (never modified).
    status : int
        0 to fit; otherwise (e.g. −2, too few measurements) the start is only evaluated.
    stop, damping
        As :func:`iterate`.
    """
    iters = 0
    r, J, aux = evaluate(x)
    cost = 0.5 * (r @ r)
    if status == 0 and not np.isfinite(cost):
        status = -3
    lam = damping.initial
    fresh = True  # at the start or just after an accepted step
    while status == 0 and iters < stop.max_iter:
        A = J.T @ J
        g = J.T @ r
        damped = A.copy()
        damped.flat[:: A.shape[0] + 1] += lam * floored_diagonal(A.diagonal())  # the flattened diagonal
        step = _solve_spd(damped, g)
        if fresh and np.sqrt(abs(step @ A @ step)) < stop.xtol:
            status = 2
            break
        x_t = retract(x, aux, step)
        r_t, J_t, aux_t = evaluate(x_t)
        cost_t = 0.5 * (r_t @ r_t)
        iters += 1
        old = cost
        ok = bool(np.isfinite(cost_t) and cost_t <= old)
        if ok:
            x, r, J, cost, aux = x_t, r_t, J_t, cost_t, aux_t
            lam = max(lam / damping.down, damping.floor)
        else:
            lam *= damping.up
        fresh = ok
        if ok and (old - cost_t) <= stop.ftol * old:
            status = 1
        elif not ok and lam > damping.ceiling:
            status = 3
    return OneRun(x, r, J, cost, iters, status)
