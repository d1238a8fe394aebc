"""Constant-velocity motion model: an iterated extended Kalman filter over K magnets, and its bound.

State per magnet (error-state order): position ``p`` (3, m), velocity ``v`` (3, m/s), axis ``u``
(unit; its error is the tangent-plane step ``θ`` (2, rad) of :mod:`magloc.localize.pose`) and axis
rate ``ω`` (2, rad/s, the axis' velocity on the sphere in the same tangent basis). Between frames
``dt`` apart the position moves at constant velocity and the axis along a great circle at constant
rate; the deviations are white accelerations with spectral densities

* ``accel²`` for position, ``accel`` in m/s²/√Hz, and
* ``angular²`` for the axis, ``angular`` in rad/s²/√Hz,

so each (position, velocity) pair gets ``Q = q [[dt³/3, dt²/2], [dt²/2, dt]]`` (the standard
discretized white-noise-acceleration model). The update is the maximum a posteriori pose given the
prediction and the frame (Gauss-Newton on the whitened residual plus the prior: the iterated EKF),
with the joint field Jacobian of :mod:`magloc.localize.magnets`. The filter's covariance is reported
with the pose.

:func:`posterior_bound` is the posterior Cramér-Rao bound of this model along a known trajectory
(Tichavský, Muravchik and Nehorai 1998, for additive Gaussian noise and linear dynamics):
``J_k = (Q + F J_{k-1}⁻¹ Fᵀ)⁻¹ + H_kᵀ H_k`` with ``H_k`` the whitened Jacobian at the true pose; no
estimator that uses this motion model does better on average. The axis part treats the tangent
basis as fixed from one frame to the next (its rotation per frame is second order in ``ω dt``).
SI units throughout.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from magloc.errors import InputError
from magloc.localize.lm_single import weighted_dipoles
from magloc.localize.magnets import predict_joint_and_jacobian
from magloc.localize.model import _K
from magloc.localize.pose import Unknowns, exp_axis, tangent_basis

__all__ = ["MOTIONS", "MotionModel", "CVFilter", "posterior_bound"]

MOTIONS = ("none", "cv")
_NS = 10  # error-state size per magnet: p 3, v 3, θ 2, ω 2
_POSE = np.array([0, 1, 2, 6, 7])  # pose entries (x, y, z, t1, t2) within a magnet's state


@dataclass(frozen=True)
class MotionModel:
    """Process noise of the constant-velocity model.

    Attributes
    ----------
    accel : float
        White-acceleration spectral density of the position, m/s²/√Hz.
    angular : float
        White angular-acceleration spectral density of the axis, rad/s²/√Hz.
    """

    accel: float = 0.5
    angular: float = 20.0

    def __post_init__(self):
        for name in ("accel", "angular"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and np.isfinite(v) and v > 0):
                raise InputError(f"Input motion {name} noise must be a positive number; instead received {v!r}.")

    def transition(self, dt: float, K: int = 1):
        """``(F, Q)``, each (10K, 10K), for a step of ``dt`` s."""
        f = np.eye(_NS)
        f[0:3, 3:6] = dt * np.eye(3)
        f[6:8, 8:10] = dt * np.eye(2)
        q = np.zeros((_NS, _NS))
        for sl_p, sl_v, n, dens in (
            (slice(0, 3), slice(3, 6), 3, self.accel**2),
            (slice(6, 8), slice(8, 10), 2, self.angular**2),
        ):
            e = np.eye(n) * dens
            q[sl_p, sl_p] = e * dt**3 / 3
            q[sl_p, sl_v] = q[sl_v, sl_p] = e * dt**2 / 2
            q[sl_v, sl_v] = e * dt
        return np.kron(np.eye(K), f), np.kron(np.eye(K), q)


def _pose_index(K: int) -> np.ndarray:
    return (np.arange(K)[:, None] * _NS + _POSE).reshape(-1)


class CVFilter:
    """Iterated EKF over K magnets with the constant-velocity model (module docstring).

    Parameters
    ----------
    layout : Layout
        Its magnets' moments are used (fixed).
    model : MotionModel
    iterations : int
        Gauss-Newton iterations of the update (1 = the plain EKF).
    """

    def __init__(self, layout, model: MotionModel, *, iterations: int = 2):
        self.layout = layout
        self.model = model
        self.iterations = int(iterations)
        self.K = layout.n_magnets
        self._w = (1.0 / layout.noise).reshape(-1)  # noise (S, 3): per sensor axis
        self._pi = _pose_index(self.K)
        self._unk = Unknowns()
        self._fast = all(m.model == "dipole" for m in layout.magnets)  # the tracker's single-frame model
        self._km = [_K * m.moment for m in layout.magnets]
        self._cache: dict = {}
        self.initialized = False

    def start(self, position, axis, pose_cov, *, sigma_v: float = 0.5, sigma_w: float = 10.0) -> None:
        """Start from a fitted pose: ``position``/``axis`` (K, 3), ``pose_cov`` (5K, 5K) in the fit's order;
        velocities zero with standard deviations ``sigma_v`` (m/s) and ``sigma_w`` (rad/s)."""
        K = self.K
        self.p = np.array(position, float).reshape(K, 3)
        self.u = np.array(axis, float).reshape(K, 3)
        self.v = np.zeros((K, 3))
        self.w = np.zeros((K, 3))  # axis rate as a tangent vector, rad/s
        P = np.zeros((_NS * K, _NS * K))
        P[np.ix_(self._pi, self._pi)] = pose_cov
        for k in range(K):
            P[k * _NS + 3 : k * _NS + 6, k * _NS + 3 : k * _NS + 6] = np.eye(3) * sigma_v**2
            P[k * _NS + 8 : k * _NS + 10, k * _NS + 8 : k * _NS + 10] = np.eye(2) * sigma_w**2
        self.P = P
        self.initialized = True

    def predict(self, dt: float) -> None:
        """Propagate by ``dt`` s: position by velocity, axis along its great circle, covariance by F, Q."""
        K = self.K
        e1, e2 = tangent_basis(self.u)
        self.p = self.p + self.v * dt
        rate = np.linalg.norm(self.w, axis=-1, keepdims=True)
        ang = rate * dt
        dirn = np.where(rate > 0, self.w / np.where(rate > 0, rate, 1.0), 0.0)
        new_u = np.cos(ang) * self.u + np.sin(ang) * dirn
        new_u /= np.linalg.norm(new_u, axis=-1, keepdims=True)
        self.w = rate * (np.cos(ang) * dirn - np.sin(ang) * self.u)  # parallel transport along the circle
        self.u = new_u
        key = round(dt, 9)
        if key not in self._cache:
            if len(self._cache) > 16:
                self._cache.clear()
            self._cache[key] = self.model.transition(dt, K)
        F, Q = self._cache[key]
        # express the axis blocks in the new tangent basis (projection of the old basis onto the new)
        n1, n2 = tangent_basis(self.u)
        T = np.eye(_NS * K)
        for k in range(K):
            R = np.array([[n1[k] @ e1[k], n1[k] @ e2[k]], [n2[k] @ e1[k], n2[k] @ e2[k]]])
            for off in (6, 8):
                T[k * _NS + off : k * _NS + off + 2, k * _NS + off : k * _NS + off + 2] = R
        M = T @ F
        self.P = M @ self.P @ M.T + Q

    def update(self, field, valid=None):
        """MAP update with one frame ``field`` (S, 3) T. Returns ``(chi2_meas, n_valid)``: the weighted
        measurement residual at the updated pose and the number of valid components."""
        K = self.K
        field = np.asarray(field, float).reshape(-1, 3)
        w = np.broadcast_to(self._w.reshape(-1, 3), field.shape)
        if valid is not None:
            w = w * np.asarray(valid, bool)[:, None]
        finite = np.isfinite(field)
        w = np.where(finite, w, 0.0)
        bw = (np.where(finite, field, 0.0) * w).reshape(-1)
        p0, u0, v0, w0 = self.p, self.u, self.v, self.w
        e1, e2 = tangent_basis(u0)
        Pinv = np.linalg.inv(self.P)
        delta = np.zeros(_NS * K)
        pi = self._pi
        for it in range(self.iterations):
            d = delta.reshape(K, _NS)
            p = p0 + d[:, 0:3]
            u = u0 if it == 0 else exp_axis(u0, d[:, 6:8], (e1, e2))
            # the Jacobian's axis columns are in the tangent basis at u, the state's at u0: equal to first order
            pred, H, _ = self._model(p, u, w)
            r = bw - pred
            A = Pinv.copy()
            A[np.ix_(pi, pi)] += H.T @ H
            g = np.zeros(_NS * K)
            g[pi] = H.T @ (r + H @ delta[pi])
            delta = np.linalg.solve(A, g)
        d = delta.reshape(K, _NS)
        self.p = p0 + d[:, 0:3]
        self.v = v0 + d[:, 3:6]
        self.u = exp_axis(u0, d[:, 6:8], (e1, e2))
        self.w = w0 + d[:, 8:9] * e1 + d[:, 9:10] * e2
        P = np.linalg.inv(A)
        self.P = 0.5 * (P + P.T)
        pred, _, _ = self._model(self.p, self.u, w)
        r = bw - pred
        return float(r @ r), int(np.count_nonzero(w))

    def _model(self, p, u, w):
        """Weighted summed prediction (3S,) and Jacobian (3S, 5K) at poses ``p``, ``u`` (K, 3)."""
        if self._fast:
            return weighted_dipoles(self.layout.positions, self.layout.rotations, p, u, self._km, w)
        pred, jac = predict_joint_and_jacobian(
            self.layout, p[None], u[None], self.layout.moments[None], None, self._unk
        )
        wf = w.reshape(-1)
        return pred.reshape(-1) * wf, jac.reshape(wf.size, -1) * wf[:, None], None

    def pose_covariance(self) -> np.ndarray:
        """(5K, 5K) covariance of the pose entries (the fit's parameter order)."""
        return self.P[np.ix_(self._pi, self._pi)]


def posterior_bound(layout, position, axis, dt: float, model: MotionModel, prior_cov=None):
    """Posterior Cramér-Rao bound of the constant-velocity model along a true trajectory.

    Parameters
    ----------
    layout : Layout
        K magnets.
    position, axis : ndarray, shape (T, K, 3)
        True poses, m and unit.
    dt : float
        Frame period, s.
    model : MotionModel
    prior_cov : ndarray, shape (10K, 10K), optional
        Covariance before the first frame (default: 1 m, 1 m/s, 1 rad, 10 rad/s standard deviations,
        effectively uninformative).

    Returns
    -------
    position_rms, angle_rms : ndarray, shape (T, K)
        Bounds on each magnet's RMS position (m) and axis-angle (rad) error at each frame.
    """
    position = np.asarray(position, float)
    T, K = position.shape[:2]
    axis = np.asarray(axis, float).reshape(T, K, 3)
    _, jac = predict_joint_and_jacobian(
        layout, position, axis, np.broadcast_to(layout.moments, (T, K)), None, Unknowns()
    )
    w = (1.0 / layout.noise).reshape(-1)  # noise (S, 3): per sensor axis
    H = jac.reshape(T, -1, 5 * K) * w[None, :, None]
    info = np.einsum("tmi,tmj->tij", H, H)
    pi = _pose_index(K)
    F, Q = model.transition(dt, K)
    if prior_cov is None:
        prior_cov = np.kron(np.eye(K), np.diag([1.0] * 3 + [1.0] * 3 + [1.0] * 2 + [100.0] * 2))
    J = np.linalg.inv(prior_cov)
    pos_rms = np.empty((T, K))
    ang_rms = np.empty((T, K))
    for t in range(T):
        if t > 0:
            J = np.linalg.inv(Q + F @ np.linalg.solve(J, F.T))
        J = J.copy()
        J[np.ix_(pi, pi)] += info[t]
        C = np.linalg.inv(J)
        d = np.diag(C).reshape(K, _NS)
        pos_rms[t] = np.sqrt(d[:, :3].sum(axis=1))
        ang_rms[t] = np.sqrt(d[:, 6:8].sum(axis=1))
    return pos_rms, ang_rms
