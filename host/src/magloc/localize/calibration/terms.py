"""Fit a calibration from frames with known poses: the measurement model, its Jacobian, the fit.

Measurement model, frame ``f``, sensor ``s`` in group ``g(s)`` (sensor axes)::

    raw_fs = A_s R_s (B(p_s + d_s; c_f, u_f, m) + b_{f,g(s)}) + o_s

``R_s`` the layout's sensor rotation, ``A_s`` a 3×3 matrix (identity; ``diag(gain)`` with *gain*; any
matrix with *affine*: misalignment, gains and cross-axis), ``o_s`` the offset, ``d_s`` the position
correction, ``b`` a uniform background per frame and sensor group (*background*: the drift a group of
sensors shares), and the magnet pose ``(c_f, u_f)`` in the array frame from the reference's tracked
point and axis through the registration, the tool offset and the tilt (:mod:`magloc.localize.calibration.reference`).

Gauges the data cannot fix are pinned by constraint rows: the background has zero mean over the
frames (the offsets carry its mean), the mean diagonal of ``A`` is 1 when the moment is fitted (the
moment carries the common scale), and with the registration the position corrections have no net
translation or rotation (the registration carries those). The fit is our own robust Levenberg-Marquardt
(IRLS with a soft-L1 loss on the noise-whitened residual) on the normal equations by blocks of
:mod:`magloc.localize.calibration.normal`, from an analytic Jacobian: the per-sensor and per-frame columns
exactly, the ≤ 12 global pose terms through central differences of the pose map only."""

from __future__ import annotations

import dataclasses
import sys
from dataclasses import dataclass

import numpy as np

from magloc.errors import InputError, LocalizationError
from magloc.layout import Layout
from magloc.localize.calibration.normal import Normal
from magloc.localize.calibration.reference import ToolFrame, rotvec_matrix
from magloc.localize.calibration.start import initial_frame, initial_offsets
from magloc.localize.fit.dipole import to_sensor_frame
from magloc.localize.fit.lm import Damping
from magloc.localize.fit.magnet_models import magnet_jacobian

__all__ = ["TERMS", "Known", "Plan", "fit_terms"]

TERMS = ("offset", "gain", "affine", "positions", "moment", "tilt", "registration", "tool", "background")
_PER_SENSOR = {"offset": 3, "gain": 3, "affine": 9, "positions": 3}
_GAUGE = 1e3  # weight of a gauge constraint row (whitened units)
_MAX_CONDITION = 1e10  # of the column-normalized normal matrix


@dataclass(frozen=True, eq=False)
class Known:
    """The reference's truth: tracked point ``point`` (F, 3) m, tracked unit ``axis`` (F, 3), optional
    ``quaternion`` (F, 4) w, x, y, z of the tool (body → reference). Rows of NaN are frames without the
    magnet (:attr:`present`): they still determine the offsets and the background."""

    point: np.ndarray
    axis: np.ndarray
    quaternion: np.ndarray | None = None

    def take(self, rows) -> Known:
        q = None if self.quaternion is None else self.quaternion[rows]
        return Known(self.point[rows], self.axis[rows], q)

    @property
    def present(self) -> np.ndarray:
        """(F,) bool: the magnet is in the frame."""
        return np.isfinite(self.point).all(axis=1) & np.isfinite(self.axis).all(axis=1)

    def to_array(self, frame: ToolFrame):
        """Magnet centre and axis in the array frame (F, 3) each through ``frame``; a frame without the
        magnet has it :data:`_ABSENT_M` away, where its field is nothing (1e-16 of the field at 0.1 m), so
        every model, Jacobian and sum treats it as absent without a special case."""
        present = self.present
        if present.all():
            return frame.to_array(self.point, self.axis, self.quaternion)
        c, u = frame.to_array(
            np.where(present[:, None], self.point, 0.0),
            np.where(present[:, None], self.axis, [0.0, 0.0, 1.0]),
            None if self.quaternion is None else np.where(present[:, None], self.quaternion, [1.0, 0, 0, 0]),
        )
        return np.where(present[:, None], c, [0.0, 0.0, _ABSENT_M]), u


_ABSENT_M = 1e3  # m: where a frame without the magnet has it


@dataclass(frozen=True)
class Plan:
    """The parameter vector's layout: ``blocks[term] = (start, stop, shape)``; scaled units (see _SCALE)."""

    terms: tuple
    blocks: dict
    n: int
    n_global: int
    frames: int
    groups: int

    @classmethod
    def make(cls, terms, S, F, G, across: bool) -> Plan:
        blocks, k = {}, 0
        for t in ("offset", "gain", "affine", "positions"):
            if t in terms:
                blocks[t] = (k, k + S * _PER_SENSOR[t], (S, _PER_SENSOR[t]))
                k += S * _PER_SENSOR[t]
        g0 = k
        sizes = {"moment": 1, "tilt": 2, "tool": 3 if across else 1, "registration": 6}
        for t in ("moment", "tilt", "tool", "registration"):
            if t in terms:
                blocks[t] = (k, k + sizes[t], (sizes[t],))
                k += sizes[t]
        n_global = k - g0
        if "background" in terms:
            blocks["background"] = (k, k + F * G * 3, (F, G, 3))
            k += F * G * 3
        return cls(tuple(terms), blocks, k, n_global, F, G)

    def get(self, x, term):
        a, b, shape = self.blocks[term]
        return x[a:b].reshape(shape)

    def names(self, ids):
        out = []
        for t, (a, b, shape) in self.blocks.items():
            if t in _PER_SENSOR:
                comp = ["xx", "xy", "xz", "yx", "yy", "yz", "zx", "zy", "zz"] if t == "affine" else list("xyz")
                out += [f"{t} s{i} {c}" for i in ids for c in comp]
            elif t == "background":
                out += [
                    f"background frame {f} group {g} {c}"
                    for f in range(shape[0])
                    for g in range(shape[1])
                    for c in "xyz"
                ]
            else:
                sub = {"moment": ["relative"], "tilt": ["1", "2"], "registration": ["rx", "ry", "rz", "tx", "ty", "tz"]}
                out += [f"{t} {c}" for c in sub.get(t, ["along", "across1", "across2"][: b - a])]
        return out


@dataclass(frozen=True, eq=False)
class State:
    """Physical values (SI) of a parameter vector; see the module docstring."""

    offset: np.ndarray  # (S, 3) T
    matrix: np.ndarray  # (S, 3, 3)
    position_correction: np.ndarray  # (S, 3) m
    moment: float
    frame: ToolFrame
    background: np.ndarray  # (F, G, 3) T


def _unpack(x, plan: Plan, layout: Layout, base: ToolFrame, sigma) -> State:
    S = layout.n_sensors
    has = plan.blocks.__contains__
    off = plan.get(x, "offset") * sigma if has("offset") else np.zeros((S, 3))
    A = np.broadcast_to(np.eye(3), (S, 3, 3)).copy()
    if has("gain"):
        A[:, [0, 1, 2], [0, 1, 2]] += plan.get(x, "gain")
    if has("affine"):
        A += plan.get(x, "affine").reshape(S, 3, 3)
    d = plan.get(x, "positions") * 1e-3 if has("positions") else np.zeros((S, 3))
    # the moment as m0·exp(x): relative near the start, and positive however far a bad start sends it
    m = layout.moment * np.exp(plan.get(x, "moment")[0]) if has("moment") else layout.moment
    R, t, along, across, tilt = base.rotation, base.translation, base.along, base.across, base.tilt
    if has("registration"):
        reg = plan.get(x, "registration")
        R = R @ rotvec_matrix(reg[:3] * 1e-3)
        t = t + reg[3:] * 1e-3
    if has("tool"):
        tool = plan.get(x, "tool") * 1e-3
        along = base.along + tool[0]
        if tool.size == 3:
            across = base.across + tool[1:]
    if has("tilt"):
        tilt = base.tilt + plan.get(x, "tilt") * 1e-3
    bg = plan.get(x, "background") * 1e-6 if has("background") else np.zeros((plan.frames, plan.groups, 3))
    frame = ToolFrame(
        R, t, float(along), np.asarray(across, float), np.asarray(tilt, float), base.reference_axis, base.roll
    )
    return State(off, A, d, float(m), frame, bg)


def _global_pose(xg, x, plan, layout, base, sigma, known):
    """Magnet pose (F, 3), (F, 3) in the array frame for the global block ``xg`` put into ``x``."""
    x = x.copy()
    a = min(plan.blocks[t][0] for t in plan.blocks if t in ("moment", "tilt", "tool", "registration"))
    x[a : a + xg.size] = xg
    st = _unpack(x, plan, layout, base, sigma)
    return known.to_array(st.frame)


class Problem:
    """Residual and normal equations (by blocks) of one calibration fit."""

    def __init__(self, layout, raw, valid, known, plan, base, sigma):
        self.layout, self.known, self.plan, self.base = layout, known, plan, base
        self.sigma = sigma  # (S, 3) T: weights 1/σ
        F, S = raw.shape[:2]
        ok = valid[..., None] & np.isfinite(raw)
        self.w = np.where(ok, 1.0 / sigma, 0.0)  # (F, S, 3)
        self.raw = np.where(ok, raw, 0.0)
        self.gidx = layout.group_index
        self._penalty = self._penalty_matrix()
        self.ridx = self._indices()
        self._pen_r = np.zeros((0, self.ridx.size)) if self._penalty is None else self._penalty[:, self.ridx]

    # -- model ------------------------------------------------------------------------------
    def _parts(self, x, with_jac):
        st = _unpack(x, self.plan, self.layout, self.base, self.sigma)
        c, u = self.known.to_array(st.frame)
        sensors = self.layout.positions + st.position_correction
        F = c.shape[0]
        B, dp, du, dm = magnet_jacobian(self.layout.magnet, sensors, c, u, np.full(F, st.moment))
        Btot = B + st.background[:, self.gidx, :]
        Bs = to_sensor_frame(Btot, self.layout.rotations)  # (F, S, 3) R_s B
        pred = np.einsum("sij,fsj->fsi", st.matrix, Bs) + st.offset
        return st, pred, (Bs, dp, du, dm, c, u) if with_jac else None

    def residual(self, x):
        _, pred, _ = self._parts(x, False)
        r = ((self.raw - pred) * self.w).ravel()
        return np.concatenate([r, self._penalty @ x]) if self._penalty is not None else r

    def normal(self, x, r, weight) -> Normal:
        """The normal equations by blocks (:class:`magloc.localize.calibration.normal.Normal`) at ``x`` for the
        residual ``r`` (:meth:`residual`) and IRLS weights ``weight`` (same length)."""
        plan, layout = self.plan, self.layout
        st, _, (Bs, dp, du, dm, c, u) = self._parts(x, True)
        F, S = Bs.shape[:2]
        AR = st.matrix if layout.rotations is None else np.einsum("sij,sjk->sik", st.matrix, layout.rotations)
        w = self.w[..., None]
        local = []  # ∂pred/∂(the sensor's own terms), in plan order
        for term in plan.blocks:
            if term == "offset":  # ∂pred_i/∂o_j = σ_j δ_ij (offsets in noise units)
                local.append(np.broadcast_to(np.eye(3) * self.sigma[:, None, :], (F, S, 3, 3)))
            elif term == "gain":
                local.append(Bs[..., None] * np.eye(3))
            elif term == "affine":  # ∂pred_i / ∂A_kj = δ_ik (R_s B)_j
                local.append((np.eye(3)[:, :, None] * Bs[:, :, None, None, :]).reshape(F, S, 3, 9))
            elif term == "positions":  # ∂B/∂(sensor position) = −∂B/∂(magnet position)
                local.append(-np.einsum("sij,fsjk->fsik", AR, dp) * 1e-3)
        Jl = -np.concatenate(local, axis=-1) * w
        Jg = np.zeros((F, S, 3, 0))
        if plan.n_global:
            Jg = -self._global_block(x, st, AR, dp, du, dm) * w
        Jb = -(AR * 1e-6)[None] * w if "background" in plan.blocks else None
        n_data = self.w.size
        pr, pw = r[n_data:], weight[n_data:]
        return Normal(
            Jl, Jg, Jb, self.gidx, r[:n_data].reshape(F, S, 3), weight[:n_data].reshape(F, S, 3), self._pen_r, pr, pw
        )

    def expand(self, dr, db) -> np.ndarray:
        """A step in the parameter vector's order from the reduced unknowns and the background."""
        step = np.zeros(self.plan.n)
        step[self.ridx] = dr
        if db is not None:
            a, b, _ = self.plan.blocks["background"]
            step[a:b] = db.ravel()
        return step

    def _indices(self):
        """The parameter vector's index of each reduced unknown (sensor by sensor, then global)."""
        plan, S = self.plan, self.layout.n_sensors
        cols = [
            a + np.arange(S)[:, None] * _PER_SENSOR[t] + np.arange(_PER_SENSOR[t])
            for t, (a, _, _) in plan.blocks.items()
            if t in _PER_SENSOR
        ]
        local = np.concatenate(cols, axis=1).ravel()
        return np.concatenate([local, self._global_columns()]) if plan.n_global else local

    def _global_columns(self):
        if not self.plan.n_global:
            return np.zeros(0, int)
        a = min(self.plan.blocks[t][0] for t in self.plan.blocks if t in ("moment", "tilt", "tool", "registration"))
        return a + np.arange(self.plan.n_global)

    def _global_block(self, x, st, AR, dp, du, dm):
        """∂pred/∂(global terms) ``(F, S, 3, n_global)``: the pose map by central differences, chained."""
        plan = self.plan
        a = self._global_columns()[0]
        xg = x[a : a + plan.n_global]
        F = dp.shape[0]
        dc = np.zeros((F, 3, plan.n_global))
        duu = np.zeros((F, 3, plan.n_global))
        for k in range(plan.n_global):
            h = np.zeros(plan.n_global)
            h[k] = 1e-3
            c1, u1 = _global_pose(xg + h, x, plan, self.layout, self.base, self.sigma, self.known)
            c0, u0 = _global_pose(xg - h, x, plan, self.layout, self.base, self.sigma, self.known)
            dc[..., k], duu[..., k] = (c1 - c0) / 2e-3, (u1 - u0) / 2e-3
        dB = np.einsum("fsij,fjk->fsik", dp, dc) + np.einsum("fsij,fjk->fsik", du, duu)
        if "moment" in plan.blocks:  # the moment is the first global term
            dB[..., 0] += dm * st.moment
        return np.einsum("sij,fsjk->fsik", AR, dB)

    def _penalty_matrix(self):
        """Gauge rows (see the module docstring) as a sparse matrix acting on the parameter vector."""
        plan, S = self.plan, self.layout.n_sensors
        rows = []

        def row(entries):
            r = np.zeros(plan.n)
            for idx, v in entries:
                r[idx] += v
            rows.append(r)

        if "moment" in plan.blocks and ("gain" in plan.blocks or "affine" in plan.blocks):
            entries = []
            if "gain" in plan.blocks:
                entries.append((plan.blocks["gain"][0] + np.arange(3 * S), _GAUGE / (3 * S)))
            if "affine" in plan.blocks:
                entries.append(
                    (plan.blocks["affine"][0] + (np.arange(S)[:, None] * 9 + [0, 4, 8]).ravel(), _GAUGE / (3 * S))
                )
            row(entries)
        if "positions" in plan.blocks and "registration" in plan.blocks:
            a = plan.blocks["positions"][0]
            idx = a + np.arange(3 * S).reshape(S, 3)
            for c in range(3):
                row([(idx[:, c], _GAUGE / S)])
            p = (self.layout.positions - self.layout.positions.mean(axis=0)) / np.ptp(self.layout.positions).max()
            for c in range(3):  # (p × d)_c = p_{c+1} d_{c+2} − p_{c+2} d_{c+1}
                i1, i2 = (c + 1) % 3, (c + 2) % 3
                row([(idx[:, i2], _GAUGE * p[:, i1] / S), (idx[:, i1], -_GAUGE * p[:, i2] / S)])
        return np.array(rows) if rows else None  # (rows, n); they never touch the background


# ----------------------------------------------------------------------------------------------
# the fit


@dataclass(frozen=True, eq=False)
class FitResult:
    """One fit: the physical state, the plan, the vector, residuals, the parameters' variances (scaled units)."""

    state: State
    plan: Plan
    x: np.ndarray
    residual: np.ndarray  # (F, S, 3) T, raw − prediction
    valid: np.ndarray  # (F, S, 3) bool
    sigma: np.ndarray  # (S, 3) T: the noise the weights used
    variance: np.ndarray | None  # (n,) the covariance's diagonal
    names: list
    nfev: int
    residual_before: float  # T RMS without corrections (at the starting registration)
    noise_estimated: bool = False

    def with_noise_estimated(self) -> FitResult:
        """The same fit, marked as weighted by noise estimated from a residual."""
        return dataclasses.replace(self, noise_estimated=True)


def normalize_terms(terms) -> tuple:
    """Terms in :data:`TERMS` order with the offset always in, and the gain dropped when the matrix is fitted."""
    terms = tuple(t for t in TERMS if t in set(terms) | {"offset"})
    if "gain" in terms and "affine" in terms:
        terms = tuple(t for t in terms if t != "gain")  # the matrix contains the gains
    return terms


def fit_terms(
    layout: Layout,
    raw,
    known: Known,
    terms,
    *,
    valid=None,
    sigma=None,
    base: ToolFrame | None = None,
    loss: str = "soft_l1",
    covariance: bool = False,
    x_start=None,
    max_iter: int = 60,
    log=None,
) -> FitResult:
    """Fit the calibration ``terms`` (a subset of :data:`TERMS`; offsets always) to frames with known poses.

    Parameters
    ----------
    raw : ndarray, shape (F, S, 3)
        Readings, T, sensor axes.
    known : Known
    sigma : ndarray, shape (S, 3), optional
        Noise for the weights, T (default: the layout's).
    base : ToolFrame, optional
        Starting registration and tool (default: :func:`magloc.localize.calibration.start.initial_frame` from the data).
    loss : str
        ``least_squares`` loss on the whitened residual (``soft_l1`` with scale 3σ; ``linear`` for none).
    covariance : bool
        Also compute the parameter covariance (and check that every parameter is determined).
    """
    terms = normalize_terms(terms)
    raw = np.asarray(raw, float)
    F, S = raw.shape[:2]
    valid = np.isfinite(raw).all(-1) if valid is None else np.asarray(valid, bool) & np.isfinite(raw).all(-1)
    if sigma is None:
        sigma = np.broadcast_to(np.asarray(layout.noise, float).reshape(S, -1), (S, 3)).copy()
    plan = Plan.make(terms, S, F, len(layout.group_names), True)
    n_eq = int(valid.sum()) * 3
    if n_eq < plan.n:
        raise LocalizationError(
            f"Calibration of {', '.join(terms)} has {plan.n} unknowns but the {F} frame(s) give only {n_eq} "
            "equations; record more frames with the magnet at varied poses, or fit fewer terms."
        )
    if base is None:
        base = initial_frame(layout, raw, valid, known, terms, log)
    prob = Problem(layout, raw, valid, known, plan, base, sigma)
    x0 = np.zeros(plan.n)
    if "offset" in plan.blocks:
        a, b, _ = plan.blocks["offset"]
        x0[a:b] = (initial_offsets(layout, raw, valid, known, base) / sigma).ravel()
    if x_start is not None:
        x0 = x_start
    r0 = prob.residual(np.zeros(plan.n))[: prob.w.size].reshape(prob.w.shape)  # no corrections at all
    before = float(np.sqrt(np.mean((r0 / np.where(prob.w > 0, prob.w, 1.0))[prob.w > 0] ** 2)))
    x, nfev = robust_lm(prob, x0, robust=loss != "linear", max_iter=max_iter, log=log)
    x = _regauge_background(prob, x)
    st, pred, _ = prob._parts(x, False)
    names = plan.names(layout.ids)
    var = _variance(prob, x, names, terms) if covariance else None
    ok = prob.w > 0
    return FitResult(st, plan, x, np.where(ok, raw - pred, np.nan), ok, sigma, var, names, nfev, before)


_DAMPING = Damping(floor=1e-9)
_F_SCALE = 3.0  # soft-L1 scale, in noise standard deviations
_PROGRESS_MIN_SIZE = 15000  # readings (F·S·3) from which a fit reports its iterations (a few seconds)


def _robust(r, robust):
    """Soft-L1 cost ``Σ 2 f² (sqrt(1 + (r/f)²) − 1)`` and the IRLS weights ``1/sqrt(1 + (r/f)²)``."""
    if not robust:
        return 0.5 * float(r @ r), np.ones_like(r)
    z = 1.0 + (r / _F_SCALE) ** 2
    return float(np.sum(_F_SCALE**2 * (np.sqrt(z) - 1.0))), 1.0 / np.sqrt(z)


def robust_lm(prob: Problem, x, *, robust=True, max_iter=60, ftol=1e-7, log=None):
    """Robust (IRLS soft-L1) Levenberg-Marquardt with the per-frame background eliminated (Schur complement,
    :meth:`magloc.localize.calibration.normal.Normal.step`): each step solves a dense system in the per-sensor and
    global terms only. The damping and its scaling are the pose fits' (:mod:`magloc.localize.fit.lm`, with a
    higher floor, :data:`_DAMPING`); the loop is its own: one set of normal equations per accepted point,
    not per trial (it costs far more than the residual here), the robust weights renewed at each accepted
    point, and ``max_iter`` counting accepted steps.
    """
    r = prob.residual(x)
    cost, wts = _robust(r, robust)
    lam, nfev = _DAMPING.initial, 1
    for it in range(max_iter):
        normal = prob.normal(x, r, wts)
        while True:
            x_t = x + prob.expand(*normal.step(lam))
            r_t = prob.residual(x_t)
            nfev += 1
            cost_t, wts_t = _robust(r_t, robust)
            if np.isfinite(cost_t) and cost_t <= cost:
                break
            lam *= _DAMPING.up
            if lam > _DAMPING.ceiling:
                return x, nfev
        done = cost - cost_t <= ftol * cost
        x, r, cost, wts = x_t, r_t, cost_t, wts_t
        lam = max(lam / _DAMPING.down, _DAMPING.floor)
        if log and it % 5 == 4 and prob.raw.size >= _PROGRESS_MIN_SIZE:
            log(f"iteration {it + 1}: cost {cost:.6g}")
        if done:
            break
    return x, nfev


def _regauge_background(prob: Problem, x):
    """Move the background's mean over the frames into the offsets (the model is unchanged)."""
    plan = prob.plan
    if "background" not in plan.blocks or "offset" not in plan.blocks:
        return x
    x = x.copy()
    st = _unpack(x, plan, prob.layout, prob.base, prob.sigma)
    a, b, shape = plan.blocks["background"]
    bg = x[a:b].reshape(shape)
    mean = bg.mean(axis=0)  # (G, 3) µT
    bg -= mean
    AR = st.matrix if prob.layout.rotations is None else np.einsum("sij,sjk->sik", st.matrix, prob.layout.rotations)
    shift = np.einsum("sij,sj->si", AR, mean[prob.gidx] * 1e-6)
    oa, ob, _ = plan.blocks["offset"]
    x[oa:ob] += (shift / prob.sigma).ravel()
    return x


def transfer(res: FitResult, plan: Plan, rows=None) -> np.ndarray:
    """A start for ``plan`` from an earlier fit ``res``: shared terms copied (the background of frames
    ``rows``; a fitted gain into the matrix's diagonal), the rest zero. Both must share the base frame."""
    x = np.zeros(plan.n)
    for term, (a, b, shape) in plan.blocks.items():
        src = term if term in res.plan.blocks else ("gain" if term == "affine" and "gain" in res.plan.blocks else None)
        if src is None:
            continue
        old = res.plan.get(res.x, src)
        if term == "background":
            old = old if rows is None else old[rows]
            if old.shape != shape:
                continue
        if term == "affine" and src == "gain":
            m = np.zeros((shape[0], 3, 3))
            m[:, [0, 1, 2], [0, 1, 2]] = old
            old = m.reshape(shape)
        x[a:b] = old.ravel()
    return x


def _variance(prob: Problem, x, names, terms):
    """The covariance's diagonal ``diag (JᵀJ)⁻¹`` (n,) in scaled units, the background's zero-mean gauge
    included (:meth:`magloc.localize.calibration.normal.Normal.variance`); refuses an undetermined problem
    naming the worst-determined parameters."""
    plan = prob.plan
    r = prob.residual(x)
    normal = prob.normal(x, r, np.ones_like(r))
    names_r = [names[i] for i in prob.ridx]
    names_b = None
    if "background" in plan.blocks:
        a, _, (F, G, _) = plan.blocks["background"]
        names_b = [[names[a + (f * G + g) * 3].rsplit(" ", 1)[0] for g in range(G)] for f in range(F)]
    var_r, var_b = normal.variance(names_r, names_b, _GAUGE, _MAX_CONDITION, terms)
    var = np.zeros(plan.n)
    var[prob.ridx] = var_r
    if var_b is not None:
        a, b, _ = plan.blocks["background"]
        var[a:b] = var_b.ravel()
    return var


def estimate_noise(residual, valid, plan: Plan):
    """Per-sensor, per-axis noise (S, 3) T from fit residuals: a robust RMS (1.4826·MAD), corrected for
    the parameters each sensor spends (its own terms and its share of the per-frame ones)."""
    F = residual.shape[0]
    r = np.where(valid, residual, np.nan)
    mad = 1.4826 * np.nanmedian(np.abs(r - np.nanmedian(r, axis=0)), axis=0)
    per_sensor = sum(_PER_SENSOR[t] // 3 for t in plan.blocks if t in _PER_SENSOR)
    n = valid.sum(axis=0)
    share = plan.groups * 3 * F / max(valid[..., 0].sum(), 1) if "background" in plan.blocks else 0.0
    dof = np.maximum(n - per_sensor - share * n / max(F, 1), 1)
    return mad * np.sqrt(n / dof)


def progress_log(msg: str) -> None:
    """Progress line on stderr."""
    print(f"magloc calibrate: {msg}", file=sys.stderr, flush=True)


def check_terms(terms) -> tuple:
    """Validated term names (``InputError`` naming an unknown one)."""
    bad = [t for t in terms if t not in TERMS]
    if bad:
        raise InputError(f"Input --fit term must be one of {', '.join(TERMS)} or auto; instead received {bad[0]!r}.")
    return tuple(terms)
