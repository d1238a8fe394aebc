"""Levenberg-Marquardt for one frame and the 5-DOF pose only: the live tracker's fast path.

:func:`magloc.localize.fit.solver.levenberg_marquardt` is written for batches, and for a single frame its array
bookkeeping costs more than the arithmetic. This is the model for the same algorithm run with scalar
bookkeeping (:func:`magloc.localize.fit.lm.iterate_one`), specialized to one frame and the unknowns
``x, y, z, t1, t2``, with the dipole Jacobian written out for (S, 3) arrays (a finite magnet takes its
exact columns from :func:`magloc.localize.fit.magnet_models.pose_jacobian`). The solver dispatches here for
single frames without optional unknowns; tests/fit/test_lm_frame.py checks that both give the
same fit. SI units: m, T, A·m², rad.

For point dipoles the whole fit also exists compiled: ``_framefit.c`` (beside this file) runs the
whitening, the field and Jacobian, the damped steps, the stopping tests and the axis retraction of one
frame in one call, loaded with ctypes (:func:`kernel_fit`). At 20 sensors the numpy path spends most
of a frame's fit on the cost of its numpy calls (about 40 a trial), the kernel on the arithmetic;
tests/fit/test_framekernel.py checks that both give the same fit. The library is built by ``make``
(tools/build_kernel.py) and by the wheel's build hook. Where it is absent (no C compiler), stale
(another ABI than this file's) or switched off with the environment variable ``MAGLOC_KERNEL=numpy``,
the numpy path runs: :func:`kernel_status` says which and why (``magloc --version`` prints it).
"""

from __future__ import annotations

import ctypes
import functools
import math
import os
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from magloc.localize.fit.dipole import DIPOLE_K
from magloc.localize.fit.lm import DAMPING, Stopping, iterate_one
from magloc.localize.fit.magnet_models import pose_jacobian

__all__ = [
    "FrameParts",
    "kernel_available",
    "kernel_status",
    "lm_frame",
    "lm_frame_joint",
    "lm_frame_parts",
    "reset_kernel",
    "weighted_dipoles",
]

# The compiled kernel (_framefit.c beside this file, loaded with ctypes). Must match _framefit.c
# (FRAMEFIT_ABI) and tools/build_kernel.py (LIB_NAME).
KERNEL_ABI = 2
KERNEL_LIB = "_framefit.dll" if sys.platform == "win32" else "_framefit.so"
KERNEL_ENV = "MAGLOC_KERNEL"

_kernel: dict = {}

_EYE3 = np.eye(3)  # must stay float64


@dataclass(frozen=True, eq=False)
class FrameParts:
    """A one-frame fit's own numbers at its final pose, each (3S,) in :func:`magloc.localize.fit.lm.whiten`'s
    component order: the weights ``1/σ`` (1/T, 0 where excluded), the whitened measurement, the
    whitened model field and the whitened residual (their difference). The acceptance test reads them
    instead of computing the field again (:func:`magloc.localize.fit.acceptance.assess_frame`)."""

    weight: np.ndarray
    measured: np.ndarray
    model: np.ndarray
    residual: np.ndarray
    #: The compiled kernel's sums for the acceptance test, or None (the test sums the arrays): the null
    #: χ² ``Σ measured²``, the field's energy ``Σ model²``, and the misfit slope's numerator and
    #: denominator.
    summary: tuple | None = None


def frame_basis(u):
    """:func:`magloc.localize.fit.sphere.tangent_basis` for one axis, in plain floats (numpy calls on 3-vectors cost
    more than the arithmetic)."""
    V = axis_frame(u)
    return V[:, 1], V[:, 2]


def axis_frame(u):
    """(3, 3) array whose columns are the unit axis ``u`` and its tangent basis ``e1, e2``
    (:func:`frame_basis`), built in one call."""
    x, y, z = (float(v) for v in u)
    ax, ay, az = abs(x), abs(y), abs(z)
    k = 0 if ax <= ay and ax <= az else (1 if ay <= az else 2)  # np.argmin: first of the smallest
    if k == 0:  # u × ex
        a, b, c = 0.0, z, -y
    elif k == 1:  # u × ey
        a, b, c = -z, 0.0, x
    else:  # u × ez
        a, b, c = y, -x, 0.0
    n = (a * a + b * b + c * c) ** 0.5
    a, b, c = a / n, b / n, c / n
    return np.array(((x, a, y * c - z * b), (y, b, z * a - x * c), (z, c, x * b - y * a)))


def _model(s, rot, p, u, km, w):
    """Weighted prediction (3S,) and weighted Jacobian (3S, 5) at pose (p, u), and the tangent basis.

    Written for few numpy calls (each costs more than its arithmetic at S = 20): with ``V = [u e1 e2]``
    the field and its derivatives along the tangents share one expression,
    ``T[:, :, k] = 3km (r·V_k) r / R⁵ − km V_k / R³`` (``B = T[:, :, 0]``), and the position columns are
    ``dB_i/dp_j = −(3km/R⁵) [r_i u_j + u_i r_j + (u·r) δ_ij − 5 (u·r) r_i r_j / R²]``.
    """
    r = s - p  # (S, 3)
    iR2 = 1.0 / np.einsum("si,si->s", r, r)
    kiR3 = km * iR2 * np.sqrt(iR2)  # k m / R^3
    q5 = 3.0 * kiR3 * iR2  # 3 k m / R^5
    V = axis_frame(u)
    rV = r @ V  # (S, 3): u·r, e1·r, e2·r
    T = (q5[:, None] * rV)[:, None, :] * r[:, :, None] - kiR3[:, None, None] * V
    a = rV[:, 0]
    qr = q5[:, None] * r
    X = (5.0 * a * iR2)[:, None] * qr - q5[:, None] * u
    J = np.empty((s.shape[0], 3, 5))
    J[:, :, :3] = r[:, :, None] * X[:, None, :] - u[None, :, None] * qr[:, None, :] - (q5 * a)[:, None, None] * _EYE3
    J[:, :, 3:] = T[:, :, 1:]
    B = T[:, :, 0]
    if rot is not None:
        B = np.einsum("sij,sj->si", rot, B)
        J = np.einsum("sij,sjk->sik", rot, J)
    return (B * w).reshape(-1), (J * w[:, :, None]).reshape(-1, 5), (V[:, 1], V[:, 2])


def lm_frame(layout, field, position, axis, moment, valid=None, stop: Stopping = Stopping()):  # noqa: B008 (frozen)
    """Fit one frame from one start; returns the arrays of a one-frame :class:`magloc.localize.fit.solver.Solution`.

    Parameters
    ----------
    layout : Layout
    field : ndarray, shape (S, 3)
        T, sensor axes, ``layout.ids`` order.
    position, axis : ndarray, shape (3,)
        Start, m and unit vector.
    moment : float
        A·m² (fixed).
    valid : ndarray of bool, shape (S,), optional
    stop : Stopping

    Returns
    -------
    dict
        ``position (1,3), axis (1,3), moment (1,), covariance (1,5,5), residual_rms (1,), chi2 (1,),
        dof (1,), iterations (1,), status (1,)`` as in :class:`magloc.localize.fit.solver.Solution`.
    """
    return lm_frame_parts(layout, field, position, axis, moment, valid, stop)[0]


def lm_frame_parts(layout, field, position, axis, moment, valid=None, stop: Stopping = Stopping()):  # noqa: B008
    """:func:`lm_frame` and the fit's :class:`FrameParts` at its final pose."""
    with np.errstate(all="ignore"):  # once: a trial step may overflow; the tests below reject it
        return _lm_frame(layout, field, position, axis, moment, valid, stop)


def lm_frame_joint(layout, field, position, axis, moments, valid=None, stop: Stopping = Stopping()):  # noqa: B008
    """:func:`lm_frame` for K point dipoles at once (the joint tracker's fast path).

    ``position``, ``axis`` (K, 3), ``moments`` (K,) A·m² fixed. Returns the arrays of a one-frame
    joint fit: ``position (1,K,3), axis (1,K,3), covariance (1,5K,5K), residual_rms, chi2, dof,
    iterations, status (1,)``, the parameters magnet-major as :mod:`magloc.localize.fit.superposition`.
    """
    with np.errstate(all="ignore"):
        return _lm_frame(layout, field, position, axis, moments, valid, stop)[0]


def _finite_model(spec, s, rot, p, u, moment, w):
    """:func:`_model` for a finite magnet ``spec`` of ``moment`` A·m² (exact field and columns)."""
    basis = frame_basis(u)
    B, J = pose_jacobian(spec, s, p, u, moment, False, basis=basis)
    if rot is not None:
        B = np.einsum("sij,sj->si", rot, B)
        J = np.einsum("sij,sjk->sik", rot, J)
    return (B * w).reshape(-1), (J * w[:, :, None]).reshape(-1, 5), basis


def _summed(parts):
    """Summed weighted prediction (3S,), Jacobian (3S, 5K) and the K tangent bases of K magnets' parts."""
    pred = parts[0][0] if len(parts) == 1 else sum(b for b, _, _ in parts)
    cols = parts[0][1] if len(parts) == 1 else np.concatenate([j for _, j, _ in parts], axis=1)
    return pred, cols, [e for _, _, e in parts]


def weighted_dipoles(s, rot, P, U, KM, w):
    """Summed weighted prediction (3S,), Jacobian (3S, 5K) and the K tangent bases (``KM`` = μ0 m/4π)."""
    return _summed([_model(s, rot, P[k], U[k], KM[k], w) for k in range(len(KM))])


def _weighted_magnets(layout, s, rot, P, U, moments, w):
    """:func:`weighted_dipoles` for the layout's magnets, each with its own field model."""
    return _summed(
        [
            _model(s, rot, P[k], U[k], DIPOLE_K * m, w)
            if spec.model == "dipole"
            else _finite_model(spec, s, rot, P[k], U[k], m, w)
            for k, (spec, m) in enumerate(zip(layout.magnets, moments))
        ]
    )


def _lm_frame(layout, field, position, axis, moment, valid, stop):
    """The body of :func:`lm_frame` and :func:`lm_frame_joint` (K magnets; K = 1 for the former): the
    arrays of the fit and its :class:`FrameParts`."""
    s = np.asarray(layout.positions, float)
    rot = layout.rotations
    if all(spec.model == "dipole" for spec in layout.magnets):
        done = _compiled(layout, s, rot, field, position, axis, moment, valid, stop)
        if done is not None:
            return done
    # lm.whiten for one frame, in fewer calls: 1/σ where valid and finite, 0 elsewhere
    f = np.asarray(field, float)
    finite = np.isfinite(f)
    w = np.where(finite, 1.0 / layout.noise, 0.0)
    if valid is not None:
        w *= np.asarray(valid, bool)[:, None]
    meas_w = (np.where(finite, f, 0.0) * w).reshape(-1)
    n_valid = int(np.count_nonzero(w))
    mom = np.asarray(moment, float).reshape(-1)
    K = mom.size
    p = np.array(position, float).reshape(K, 3)
    u = np.array(axis, float).reshape(K, 3)
    u /= np.sqrt((u * u).sum(axis=1))[:, None]
    moments = [float(m) for m in mom]
    n = 5 * K

    def evaluate(x):
        pred, J, bases = _weighted_magnets(layout, s, rot, x[0], x[1], moments, w)
        return meas_w - pred, J, bases

    run = iterate_one(evaluate, _retract, (p, u), -2 if n_valid < n else 0, stop)
    (p, u), status, J = run.x, run.status, run.jacobian
    # a failed fit has no covariance (and its Jacobian may not be finite: a start at a sensor)
    cov = np.full((n, n), np.nan) if status < 0 else _inverse(J.T @ J)
    wf = w.reshape(-1)
    resid = run.residual / np.where(wf > 0, wf, 1.0)
    rms = np.sqrt((resid @ resid) / n_valid) if n_valid else np.nan  # lm.residual_rms, in plain arithmetic
    out = _result(p, u, mom, cov, rms, run.cost, n_valid, run.iterations, status)
    return out, FrameParts(wf, meas_w, meas_w - run.residual, run.residual)


def _result(p, u, mom, cov, rms, cost, n_valid, iterations, status) -> dict:
    """The arrays of a one-frame :class:`magloc.localize.fit.solver.Solution` (K = 1) or joint fit (the
    K magnets on a second axis) from a fit's final poses ``p``, ``u`` (K, 3), moments (K,), covariance
    (5K, 5K), residual RMS (T), cost ``½ rᵀr``, valid components, trials and status."""
    K = mom.size
    return {
        "position": p if K == 1 else p[None],
        "axis": u if K == 1 else u[None],
        "moment": mom.copy() if K == 1 else mom[None].copy(),
        "covariance": cov[None],
        "residual_rms": np.array([rms]),
        "chi2": np.array([2 * cost]),
        "dof": np.array([n_valid - 5 * K]),
        "iterations": np.array([iterations]),
        "status": np.array([status]),
    }


def _inverse(A):
    """The covariance ``A⁻¹`` of a fit's normal matrix ``A``; the pseudo-inverse when ``A`` is singular."""
    try:
        cov = np.linalg.inv(A)  # 5×5 and well conditioned in practice; pinv costs 5× more
    except np.linalg.LinAlgError:
        return np.linalg.pinv(A, hermitian=True)
    return cov if np.all(np.isfinite(cov)) else np.linalg.pinv(A, hermitian=True)


def _compiled(layout, s, rot, field, position, axis, moment, valid, stop):
    """:func:`_lm_frame` by the compiled kernel (:func:`kernel_fit`, point dipoles
    only), or None where the numpy path has to run (kernel not built, or its fallback case)."""
    mom = np.asarray(moment, float).reshape(-1)
    K = mom.size
    d = DAMPING
    opts = (stop.xtol, stop.ftol, stop.max_iter, d.initial, d.down, d.up, d.floor, d.ceiling)
    k = kernel_fit(
        np.ascontiguousarray(s),
        None if rot is None else np.ascontiguousarray(rot, float),
        field,
        valid,
        np.ascontiguousarray(layout.noise, float),
        (DIPOLE_K * mom).tolist(),
        opts,
        np.asarray(position, float).reshape(K, 3),
        np.asarray(axis, float).reshape(K, 3),
    )
    if k is None:
        return None
    cov = k["cov"]
    if cov is None:  # JᵀJ not positive definite: the numpy path's inverse
        cov = _inverse(k["J"].T @ k["J"])
    out = _result(k["p"], k["u"], mom, cov, k["rms"], k["cost"], k["n_valid"], k["iterations"], k["status"])
    meas_w, r = k["meas_w"], k["r"]
    return out, FrameParts(k["w"], meas_w, meas_w - r, r, k["summary"])


def _retract(x, bases, step):
    """Poses ``x = (p, u)`` (K, 3) moved by ``step`` (5K,): position, and each axis along the great
    circle in its tangent basis (:func:`magloc.localize.fit.sphere.exp_axis` in plain arithmetic)."""
    p, u = x
    K = p.shape[0]
    st = step.reshape(K, 5)
    t_u = np.empty_like(u)
    for k in range(K):
        # in floats: a dozen numpy calls on 3-vectors cost more than the arithmetic
        s3, s4 = float(st[k, 3]), float(st[k, 4])
        (a0, a1, a2), (b0, b1, b2) = bases[k][0].tolist(), bases[k][1].tolist()
        v0, v1, v2 = s3 * a0 + s4 * b0, s3 * a1 + s4 * b1, s3 * a2 + s4 * b2
        ang = math.sqrt(v0 * v0 + v1 * v1 + v2 * v2)
        c, sc = math.cos(ang), (math.sin(ang) / ang if ang > 0 else 1.0)
        u0, u1, u2 = u[k].tolist()
        t0, t1, t2 = c * u0 + sc * v0, c * u1 + sc * v1, c * u2 + sc * v2
        n = math.sqrt(t0 * t0 + t1 * t1 + t2 * t2)
        t_u[k] = (t0 / n, t1 / n, t2 / n)
    return p + st[:, :3], t_u


def _load_kernel():
    """The library's entry point, or None with the reason kept in _kernel."""
    if "fn" in _kernel:
        return _kernel["fn"]
    fn, why = None, None
    choice = os.environ.get(KERNEL_ENV, "auto")
    path = Path(__file__).with_name(KERNEL_LIB)
    if choice == "numpy":
        why = f"the compiled kernel is switched off by {KERNEL_ENV}=numpy"
    elif choice != "auto":
        why = f"{KERNEL_ENV}={choice!r} is neither auto nor numpy"
    elif not path.exists():
        why = f"not built ({path.name} missing: run `make` or `python tools/build_kernel.py`)"
    else:
        try:
            lib = ctypes.CDLL(str(path))
            abi = lib.magloc_framefit_abi()
        except (OSError, AttributeError) as e:
            why = f"{path.name} did not load ({e})"
        else:
            if abi != KERNEL_ABI:
                why = f"{path.name} is stale (ABI {abi}, this magloc needs {KERNEL_ABI}: rebuild it with `make`)"
            else:
                fn = lib.magloc_framefit
                fn.restype = ctypes.c_int
                fn.argtypes = [ctypes.c_int, ctypes.c_int] + [ctypes.c_void_p] * 15
    _kernel["fn"], _kernel["why"] = fn, why
    return fn


def reset_kernel() -> None:
    """Forget the library looked up (the next fit looks again: after ``MAGLOC_KERNEL`` changed, or a
    rebuild)."""
    _kernel.clear()


def kernel_available() -> bool:
    """Whether :func:`kernel_fit` runs the compiled kernel."""
    return _load_kernel() is not None


def kernel_status() -> str:
    """One line: the kernel in use, or why the numpy path is."""
    return "compiled (C)" if kernel_available() else f"numpy ({_kernel['why']})"


def kernel_work_size(S: int, K: int) -> int:
    """Doubles of scratch the compiled kernel needs for S sensors and K magnets (must match _framefit.c)."""
    n = 5 * K
    return 3 * S * (n + 1) + 3 * n * n + 28 * K


def _ptr(a) -> int | None:
    """The address of an array's first element (None for None)."""
    return None if a is None else a.__array_interface__["data"][0]


def kernel_fit(s, rot, field, valid, noise, km, opts, position, axis):
    """One frame's fit by the kernel, or None (not available, or a damped system that was not positive
    definite: the numpy path has the fallbacks for that).

    Parameters
    ----------
    s : ndarray, shape (S, 3)
        Sensor positions, m (float64, C order).
    rot : ndarray, shape (S, 3, 3) or None
        Sensor rotations (float64, C order).
    field : ndarray, shape (S, 3)
        T; a non-finite component is excluded.
    valid : ndarray of bool, shape (S,), or None
    noise : ndarray, shape (S, 3)
        σ per component, T.
    km : sequence of float, length K
        μ0 m / 4π of each dipole, T·m³.
    opts : tuple of 8 floats
        xtol, ftol, max_iter, and the damping's initial, down, up, floor, ceiling.
    position, axis : ndarray, shape (K, 3)
        Start, m and axis (normalized here).

    Returns
    -------
    dict or None
        ``p, u (K, 3), w, meas_w, r (3S,), J (3S, 5K), cov (5K, 5K) or None (JᵀJ not positive
        definite: the caller inverts it), cost, iterations, status, n_valid, rms`` and ``summary``
        (:attr:`FrameParts.summary`).
    """
    fn = _load_kernel()
    if fn is None:
        return None
    S, K = s.shape[0], len(km)
    M, n = 3 * S, 5 * K
    lay = _layout_of(S, K)
    # one buffer for the outputs (fresh: a caller keeps the poses) and the kernel's scratch
    buf = np.empty(lay[0])
    b = _ptr(buf)
    buf[: 3 * K] = position.reshape(-1)
    buf[3 * K : 6 * K] = axis.reshape(-1)
    o_opt, o_info = lay[6], lay[7]
    buf[o_opt : o_opt + 8 + K] = (*opts, *km)
    if valid is not None and valid.dtype != np.uint8:
        valid = np.ascontiguousarray(valid, bool).view(np.uint8)  # numpy's bool is one byte, 0 or 1
    rc = fn(
        S,
        K,
        _ptr(s),
        _ptr(rot),
        _ptr(np.ascontiguousarray(field, float)),
        _ptr(valid),
        _ptr(noise),
        b + 8 * (o_opt + 8),
        b + 8 * o_opt,
        b,
        *(b + 8 * o for o in lay[1:6]),
        b + 8 * o_info,
        b + 8 * (o_info + 10),
    )
    if rc != 0:
        return None
    cost, iters, st, n_valid, cov_ok, rms, *summary = buf[o_info : o_info + 10].tolist()
    o_w, o_mw, o_r, o_J, o_cov = lay[1:6]
    return {
        "p": buf[: 3 * K].reshape(K, 3),
        "u": buf[3 * K : 6 * K].reshape(K, 3),
        "w": buf[o_w : o_w + M],
        "meas_w": buf[o_mw : o_mw + M],
        "r": buf[o_r : o_r + M],
        "J": buf[o_J : o_J + M * n].reshape(M, n),
        "cov": buf[o_cov : o_cov + n * n].reshape(n, n) if cov_ok else None,
        "cost": cost,
        "iterations": int(iters),
        "status": int(st),
        "n_valid": int(n_valid),
        "rms": rms,
        "summary": tuple(summary),
    }


@functools.cache
def _layout_of(S: int, K: int) -> tuple:
    """The kernel buffer's size and offsets (doubles) for S sensors and K magnets: x (6K), then w, meas_w,
    r (3S each), J (3S x 5K), cov (5K x 5K), opts (8) and km (K), info (10), scratch."""
    M, n = 3 * S, 5 * K
    o_w = 6 * K
    o_mw, o_r, o_J = o_w + M, o_w + 2 * M, o_w + 3 * M
    o_cov = o_J + M * n
    o_opt = o_cov + n * n
    o_info = o_opt + 8 + K
    return (o_info + 10 + kernel_work_size(S, K), o_w, o_mw, o_r, o_J, o_cov, o_opt, o_info)
