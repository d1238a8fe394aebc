"""Constant-velocity motion model: an iterated extended Kalman filter over K magnets, and its bound.

State per magnet (error-state order): position ``p`` (3, m), velocity ``v`` (3, m/s), axis ``u``
(unit; its error is the tangent-plane step ``θ`` (2, rad) of :mod:`magloc.localize.fit.unknowns`) and axis
rate ``ω`` (2, rad/s, the axis' velocity on the sphere in the same tangent basis). Between frames
``dt`` apart the position moves at constant velocity and the axis along a great circle at constant
rate; the deviations are white accelerations with spectral densities

* ``accel²`` for position, ``accel`` in m/s²/√Hz, and
* ``angular²`` for the axis, ``angular`` in rad/s²/√Hz,

so each (position, velocity) pair gets ``Q = q [[dt³/3, dt²/2], [dt²/2, dt]]`` (the standard
discretized white-noise-acceleration model). The update is the maximum a posteriori pose given the
prediction and the frame (Gauss-Newton on the whitened residual plus the prior: the iterated EKF),
with the joint field Jacobian of :mod:`magloc.localize.fit.superposition`. The filter's covariance is reported
with the pose.

**Background.** With ``fit_background`` the frame also holds an unknown uniform background, one
per sensor group with ``group_background`` (as the single-frame fits, :mod:`magloc.localize.fit.unknowns`),
new in every frame: it has no motion model and a flat prior. Minimizing over it first leaves the
measurement projected onto the complement of its whitened columns ``E``:
``H → (I − Π) H``, ``r → (I − Π) r`` with ``Π`` the projector onto ``span(E)``, whose information
``Hᵀ (I − Π) H`` is the Schur complement of the background in the joint information (the pose's
marginal); the background then follows from the residual, ``b = E⁺ (r − H δ)``, with
covariance ``(EᵀE)⁻¹ + E⁺ H C Hᵀ E⁺ᵀ`` and ``−E⁺ H C`` with the pose (``C`` the pose posterior).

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
from magloc.localize.fit.dipole import DIPOLE_K, jacobian_to_sensor_frame
from magloc.localize.fit.lm import normal_matrix
from magloc.localize.fit.lm_frame import frame_basis, weighted_dipoles
from magloc.localize.fit.superposition import predict_joint_and_jacobian
from magloc.localize.fit.unknowns import Unknowns

__all__ = [
    "MOTIONS",
    "STATE_SIZE",
    "CVFilter",
    "MotionModel",
    "Step",
    "move_axes",
    "pose_index",
    "posterior_bound",
    "transport",
]

MOTIONS = ("none", "cv")
STATE_SIZE = 10  # error-state size per magnet: p 3, v 3, θ 2, ω 2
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
        f = np.eye(STATE_SIZE)
        f[0:3, 3:6] = dt * np.eye(3)
        f[6:8, 8:10] = dt * np.eye(2)
        q = np.zeros((STATE_SIZE, STATE_SIZE))
        for sl_p, sl_v, n, dens in (
            (slice(0, 3), slice(3, 6), 3, self.accel**2),
            (slice(6, 8), slice(8, 10), 2, self.angular**2),
        ):
            e = np.eye(n) * dens
            q[sl_p, sl_p] = e * dt**3 / 3
            q[sl_p, sl_v] = q[sl_v, sl_p] = e * dt**2 / 2
            q[sl_v, sl_v] = e * dt
        return np.kron(np.eye(K), f), np.kron(np.eye(K), q)


def pose_index(K: int) -> np.ndarray:
    """(5K,): the pose entries (x, y, z, t1, t2 of each magnet) within the 10K error state."""
    return (np.arange(K)[:, None] * STATE_SIZE + _POSE).reshape(-1)


class CVFilter:
    """Iterated EKF over K magnets with the constant-velocity model (module docstring).

    The measurement depends on the 5K pose entries only, so the update works in that subspace: the
    MAP pose from the prediction's pose prior ``P_pp`` and the frame (Gauss-Newton, one 5K × 5K solve
    per iteration), then velocities and axis rates follow through the prior's cross-covariance,
    ``x = x⁻ + L δ`` and ``P = P⁻ − L (P_pp − C) Lᵀ`` with ``L = P_xp P_pp⁻¹`` and ``C`` the pose
    posterior: the same answer as the full 10K-dimensional update at a fraction of its cost.
    The update relinearizes (up to ``iterations`` times) only when the step's second-order term
    matters: its size in noise units, estimated as ``‖H δ‖ · max_k(3 |δp_k| / d_k + |δθ_k|)`` (``d_k``
    the magnet's distance to the nearest sensor; a dipole's field changes by about ``3 δ/d`` of itself
    over ``δ``), exceeds ``relinearize``. The estimate runs about 4× the pose shift a relinearization
    then makes, in the posterior's σ (measured on circles 25–40 mm over the 4×5 board), so the default
    keeps that shift to about σ/4: on smooth motion one linearization per frame is the rule, and the
    chi² returned is then the linearized residual at the updated pose (exact to second order).

    Parameters
    ----------
    layout : Layout
        Its magnets' moments are used (fixed).
    model : MotionModel
    iterations : int
        Most Gauss-Newton iterations of the update (1 = the plain EKF).
    relinearize : float
        Second-order term (noise units) above which the update iterates.
    fit_background, group_background : bool
        A background per frame (per sensor group with ``group_background`` when the layout names
        groups), profiled out of each update (module docstring): after :meth:`update`,
        ``background`` (3G,) T (array frame), ``background_cov`` (3G, 3G) and ``cross_cov`` (5K, 3G).
    """

    def __init__(
        self,
        layout,
        model: MotionModel,
        *,
        iterations: int = 3,
        relinearize: float = 1.0,
        fit_background: bool = False,
        group_background: bool = False,
    ):
        self.layout = layout
        self.model = model
        self.iterations = int(iterations)
        self.relinearize = float(relinearize)
        self.last_iterations = 0
        self.K = layout.n_magnets
        self._w = (1.0 / layout.noise).reshape(-1, 3)  # noise (S, 3): per sensor axis
        self._pi = pose_index(self.K)
        self._unk = Unknowns()
        self._fast = all(m.model == "dipole" for m in layout.magnets)  # the tracker's single-frame model
        self._km = [DIPOLE_K * m.moment for m in layout.magnets]
        self._cache: dict = {}
        self._eye = np.eye(5 * self.K)
        self.unknowns = Unknowns.for_layout(layout, fit_background=fit_background, per_group=group_background)
        self._E = background_design(layout, self.unknowns)
        nb = 3 * self.unknowns.n_groups
        self.background, self.background_cov, self.cross_cov = (
            np.zeros(nb),
            np.zeros((nb, nb)),
            np.zeros((5 * self.K, nb)),
        )
        self.initialized = False
        #: With ``record``: a list of segments, each a list of :class:`Step` (one per started or updated
        #: frame) for the smoother (:mod:`magloc.localize.tracking.smoother`); None: nothing kept.
        self.segments: list | None = None
        #: The last update's innovation negative log-likelihood (its Gaussian's, up to a constant).
        self.last_nll = 0.0
        self._pred = None

    def start(self, position, axis, pose_cov, *, sigma_v: float = 0.5, sigma_w: float = 10.0) -> None:
        """Start from a fitted pose: ``position``/``axis`` (K, 3), ``pose_cov`` (5K, 5K) in the fit's order;
        velocities zero with standard deviations ``sigma_v`` (m/s) and ``sigma_w`` (rad/s)."""
        K = self.K
        self.p = np.array(position, float).reshape(K, 3)
        self.u = np.array(axis, float).reshape(K, 3)
        self.v = np.zeros((K, 3))
        self.w = np.zeros((K, 3))  # axis rate as a tangent vector, rad/s
        P = np.zeros((STATE_SIZE * K, STATE_SIZE * K))
        P[np.ix_(self._pi, self._pi)] = pose_cov
        for k in range(K):
            o = k * STATE_SIZE
            P[o + 3 : o + 6, o + 3 : o + 6] = np.eye(3) * sigma_v**2
            P[o + 8 : o + 10, o + 8 : o + 10] = np.eye(2) * sigma_w**2
        self.P = P
        self.initialized = True
        if self.segments is not None:
            self.segments.append([self._step(None)])

    def predict(self, dt: float) -> None:
        """Propagate by ``dt`` s: position by velocity, axis along its great circle, covariance by F, Q."""
        K = self.K
        key = round(dt, 9)
        if key not in self._cache:
            if len(self._cache) > 16:
                self._cache.clear()
            self._cache[key] = self.model.transition(dt, K)
        F, Q = self._cache[key]
        self.p = self.p + self.v * dt
        M = F.copy()
        for k in range(K):
            u, w = self.u[k], self.w[k]
            e1, e2 = frame_basis(u)
            rate = float(np.sqrt(w @ w))
            if rate > 0:
                ang = rate * dt
                c, s_ = np.cos(ang), np.sin(ang)
                d = w / rate
                new_u = c * u + s_ * d
                new_u /= np.sqrt(new_u @ new_u)
                self.w[k] = rate * (c * d - s_ * u)  # parallel transport along the circle
                self.u[k] = new_u
            # express the axis blocks in the new tangent basis (projection of the old basis onto the new)
            n1, n2 = frame_basis(self.u[k])
            R = np.array([[n1 @ e1, n1 @ e2], [n2 @ e1, n2 @ e2]])
            o = k * STATE_SIZE
            M[o + 6 : o + 8, :] = R @ M[o + 6 : o + 8, :]
            M[o + 8 : o + 10, :] = R @ M[o + 8 : o + 10, :]
        self.P = M @ self.P @ M.T + Q
        if self.segments is not None:  # the prediction and its Jacobian, for the smoother
            self._pred = (self._state(), self.P.copy(), M)

    def update(self, field, valid=None):
        """MAP update with one frame ``field`` (S, 3) T. Returns ``(chi2_meas, n_valid)``: the weighted
        measurement residual at the updated pose and the number of valid components."""
        K = self.K
        field = np.asarray(field, float).reshape(-1, 3)
        w = self._w if valid is None else self._w * np.asarray(valid, bool)[:, None]
        finite = np.isfinite(field)
        if not finite.all():
            w = np.where(finite, w, 0.0)
            field = np.where(finite, field, 0.0)
        bw = (field * w).reshape(-1)
        pi = self._pi
        P = self.P
        Pxp = P[:, pi]
        Ppp = Pxp[pi]
        p0, u0 = self.p, self.u
        bases = [frame_basis(u) for u in u0]
        sensors = self.layout.positions
        delta = np.zeros(5 * K)  # pose error from the prediction, magnet-major (x, y, z, t1, t2)
        p, u = p0, u0
        bgp = None if self._E is None else _Profile(self._E * w.reshape(-1)[:, None])
        for it in range(self.iterations):
            pred, H = self._model(p, u, w)
            r = bw - pred
            if bgp is not None:  # the background profiled out: the pose's marginal (module docstring)
                r0, H0 = r, H
                r, H = bgp.out(r), bgp.out(H)
            lin = delta
            A = self._eye + Ppp @ (H.T @ H)
            if it == 0:
                # the innovation's -log-likelihood: log det S + rᵀS⁻¹r, S = I + H P Hᵀ (whitened), by the
                # determinant lemma and Woodbury in the 5K-dimensional pose space
                g = H.T @ r
                self.last_nll = float(np.linalg.slogdet(A)[1] + r @ r - g @ np.linalg.solve(A, Ppp @ g))
            delta = np.linalg.solve(A, Ppp @ (H.T @ (r + H @ lin)))
            step = (delta - lin).reshape(K, 5)
            if it + 1 == self.iterations:
                break
            d = np.sqrt(np.min(np.square(sensors[None] - p[:, None]).sum(-1), axis=1))  # (K,) m
            rel = np.max(3 * np.sqrt(np.square(step[:, :3]).sum(1)) / d + np.sqrt(np.square(step[:, 3:]).sum(1)))
            Hs = H @ step.reshape(-1)
            if np.sqrt(Hs @ Hs) * rel <= self.relinearize:
                break
            dd = delta.reshape(K, 5)
            p = p0 + dd[:, :3]
            u = move_axes(u0, dd[:, 3:], bases)
        self.last_iterations = it + 1
        C = np.linalg.solve(A, Ppp)  # posterior pose covariance (I + P_pp HᵀH)⁻¹ P_pp
        L = np.linalg.solve(Ppp, Pxp.T).T  # (10K, 5K): the prior's regression of the state on the pose
        x = (L @ delta).reshape(K, STATE_SIZE)
        P = P - L @ (Ppp - C) @ L.T
        self.P = 0.5 * (P + P.T)
        self.p = p0 + x[:, 0:3]
        self.v = self.v + x[:, 3:6]
        self.u = move_axes(u0, x[:, 6:8], bases)
        rate = self.w + np.array([x[k, 8] * bases[k][0] + x[k, 9] * bases[k][1] for k in range(K)])
        # carried to the moved axis by parallel transport: a projection onto its tangent plane would shrink
        # the rate by the square of each step, and on noisy frames that adds up to a rate biased low
        self.w = transport(rate, u0, self.u)
        r_lin = r - H @ (delta - lin)  # the residual at the updated pose, to second order
        if bgp is not None:
            self.background, self.background_cov, self.cross_cov = bgp.estimate(r0 - H0 @ (delta - lin), H0, C)
        if self.segments is not None and self.segments and self._pred is not None:
            self.segments[-1].append(self._step(self._pred))
        self._pred = None
        return float(r_lin @ r_lin), int(np.count_nonzero(w))

    def _state(self):
        return (self.p.copy(), self.v.copy(), self.u.copy(), self.w.copy())

    def _step(self, pred) -> Step:
        """The filtered state now, with the prediction it was updated from (None: a start)."""
        bg = None
        if self._E is not None:
            bg = (self.background.copy(), self.background_cov.copy(), self.cross_cov.copy())
        return Step(self._state(), self.P.copy(), pred, bg)

    def _model(self, p, u, w):
        """Weighted summed prediction (3S,) and Jacobian (3S, 5K) at poses ``p``, ``u`` (K, 3); the
        Jacobian's axis columns in the tangent basis at ``u`` (the state's at the prediction: equal to
        first order after a step)."""
        if self._fast:
            return weighted_dipoles(self.layout.positions, self.layout.rotations, p, u, self._km, w)[:2]
        pred, jac = predict_joint_and_jacobian(
            self.layout, p[None], u[None], self.layout.moments[None], None, self._unk
        )
        wf = np.broadcast_to(w, pred.shape[1:]).reshape(-1)
        return pred.reshape(-1) * wf, jac.reshape(wf.size, -1) * wf[:, None]

    def pose_covariance(self) -> np.ndarray:
        """(5K, 5K) covariance of the pose entries (the fit's parameter order)."""
        return self.P[np.ix_(self._pi, self._pi)]


@dataclass(frozen=True, eq=False)
class Step:
    """One frame of a recorded filter run: the filtered ``state`` (p, v, u, w: each (K, 3)) and its
    covariance ``P`` (10K, 10K) in the error-state order, the prediction it came from ``pred``
    ((state, P⁻, M): the predicted state, its covariance and the transition's Jacobian; None where the
    filter started), and the frame's ``background`` (b, its covariance, its covariance with the pose)
    when one was profiled out."""

    state: tuple
    P: np.ndarray
    pred: tuple | None
    background: tuple | None = None


def background_design(layout, unknowns: Unknowns):
    """(3S, 3G): the readings (sensor axes) per unit background of each group, or None when not fitted."""
    if not unknowns.fit_background:
        return None
    cols = jacobian_to_sensor_frame(unknowns.background_columns(layout.n_sensors), layout.rotations)
    return cols.reshape(3 * layout.n_sensors, -1)


class _Profile:
    """The background of one frame profiled out of a whitened linear model: ``Ew`` (M, 3G) are its
    whitened columns (zero rows for invalid components). Directions ``Ew`` does not determine (a group
    without a valid sensor) are left out, as a pseudo-inverse does."""

    def __init__(self, Ew):
        U, sv, Vt = np.linalg.svd(Ew, full_matrices=False)
        keep = sv > 1e-9 * sv.max() if sv.size and sv.max() > 0 else np.zeros(sv.size, bool)
        self.Q = U[:, keep]  # orthonormal basis of span(Ew)
        self.pinv = (Vt[keep].T / sv[keep]) @ U[:, keep].T  # Ew⁺ (3G, M)

    def out(self, a):
        """``a`` (M,) or (M, n) with its part in the background's span removed."""
        return a - self.Q @ (self.Q.T @ a)

    def estimate(self, r, H, C):
        """The background ``Ew⁺ r`` (3G,), its covariance and its covariance with the pose (5K, 3G)
        for the residual ``r`` (M,) at the updated pose, the unprojected Jacobian ``H`` (M, 5K) and the
        pose posterior ``C`` (5K, 5K)."""
        G = self.pinv @ H  # (3G, 5K)
        cross = -(G @ C)
        return self.pinv @ r, self.pinv @ self.pinv.T + G @ C @ G.T, cross.T


def transport(w, u_from, u_to):
    """Tangent vectors ``w`` (K, 3) at ``u_from`` carried to ``u_to`` (K, 3) by the rotation that takes one
    axis to the other (parallel transport along the great circle): length kept, tangent at ``u_to``."""
    out = np.empty_like(w)
    for k in range(len(w)):
        a, b = u_from[k], u_to[k]
        n = np.cross(a, b)
        s_, c = float(np.sqrt(n @ n)), float(a @ b)
        if s_ < 1e-15:
            out[k] = w[k] - (w[k] @ b) * b
            continue
        n = n / s_
        v = w[k]
        # Rodrigues: v cos + (n × v) sin + n (n·v)(1 − cos)
        out[k] = v * c + np.cross(n, v) * s_ + n * (n @ v) * (1 - c)
    return out


def move_axes(u0, t, bases):
    """Axes ``u0`` (K, 3) moved by tangent steps ``t`` (K, 2) in ``bases`` (K of (e1, e2)) along great circles."""
    out = np.empty_like(u0)
    for k in range(len(u0)):
        v = t[k, 0] * bases[k][0] + t[k, 1] * bases[k][1]
        ang = float(np.sqrt(v @ v))
        n = np.cos(ang) * u0[k] + (np.sin(ang) / ang if ang > 0 else 1.0) * v
        out[k] = n / np.sqrt(n @ n)
    return out


def posterior_bound(
    layout,
    position,
    axis,
    dt: float,
    model: MotionModel,
    prior_cov=None,
    *,
    fit_background: bool = False,
    group_background: bool = False,
):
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
    fit_background, group_background : bool
        A background per frame (per sensor group) unknown too, as :class:`CVFilter`'s: each frame's
        information is its Schur complement.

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
    E = background_design(
        layout, Unknowns.for_layout(layout, fit_background=fit_background, per_group=group_background)
    )
    if E is not None:
        H = _Profile(E * w[:, None]).out(H.transpose(1, 0, 2).reshape(w.size, -1)).reshape(w.size, T, -1)
        H = H.transpose(1, 0, 2)
    info = normal_matrix(H)
    pi = pose_index(K)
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
        d = np.diag(C).reshape(K, STATE_SIZE)
        pos_rms[t] = np.sqrt(d[:, :3].sum(axis=1))
        ang_rms[t] = np.sqrt(d[:, 6:8].sum(axis=1))
    return pos_rms, ang_rms
