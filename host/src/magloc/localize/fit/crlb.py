"""Cramér-Rao bound of the pose fit for a layout, a magnet pose and the sensor noise.

With independent Gaussian noise σ per sensor axis (``layout.noise``, (S, 3)), the Fisher information of
the parameters is ``I = Jᵀ J`` of the noise-whitened Jacobian
(:func:`magloc.localize.fit.unknowns.predict_and_jacobian`), and no unbiased estimator beats ``C = I⁻¹``.
Reported figures:

* position RMS bound ``sqrt(trace C_pos)`` (m): the bound on ``sqrt(E|p̂ − p|²)``;
* angle RMS bound ``sqrt(C_t1 + C_t2)`` (rad): the bound on the RMS angle between the estimated
  and the true axis (the tangent-plane parameters of :mod:`magloc.localize.fit.unknowns`).

The bound depends on the axis; :func:`worst_case_crlb` maximizes over axes (the study maps use it).
Fisher information is the same for ``u`` and ``−u``, so a hemisphere of axes suffices.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from magloc.errors import InputError
from magloc.layout import Layout, load_layout
from magloc.localize.fit.lm import normal_matrix
from magloc.localize.fit.unknowns import Unknowns, predict_and_jacobian

__all__ = [
    "check_layout",
    "load_solvable_layout",
    "Bound",
    "crlb",
    "joint_bound",
    "dipole_bias",
    "fibonacci_hemisphere",
    "fisher_information",
    "worst_case_crlb",
]


@dataclass(frozen=True, eq=False)
class Bound:
    """Cramér-Rao bound at a batch of poses (leading shape ``...``).

    Attributes
    ----------
    covariance : ndarray, shape (..., n, n)
        Bound on the parameter covariance (order of :class:`magloc.localize.fit.unknowns.Unknowns`).
    position_rms : ndarray, shape (...)
        m.
    angle_rms : ndarray, shape (...)
        rad.
    position_std : ndarray, shape (..., 3)
        Per-coordinate standard deviation bound, m.
    """

    covariance: np.ndarray
    position_rms: np.ndarray
    angle_rms: np.ndarray
    position_std: np.ndarray


def fisher_information(
    layout: Layout,
    position,
    axis,
    *,
    moment=None,
    fit_moment=False,
    fit_background=False,
    group_background=False,
    valid=None,
):
    """Fisher information ``(..., n, n)`` of the fit at poses ``position``, ``axis`` (..., 3) (m, unit).

    ``valid`` (S,) bool restricts the sensors used; ``group_background``: the background is one per
    sensor group (:meth:`magloc.localize.fit.unknowns.Unknowns.for_layout`).
    """
    position = np.asarray(position, float)
    shape = position.shape[:-1]
    pos = position.reshape(-1, 3)
    ax = np.broadcast_to(np.asarray(axis, float), position.shape).reshape(-1, 3)
    ax = ax / np.linalg.norm(ax, axis=-1, keepdims=True)
    F = pos.shape[0]
    mom = np.full(F, layout.moment if moment is None else float(moment))
    unk = Unknowns.for_layout(layout, fit_moment, fit_background, group_background)
    bg = np.zeros((F, 3 * unk.n_groups)) if fit_background else None
    _, jac = predict_and_jacobian(layout.positions, layout.rotations, pos, ax, mom, bg, unk, layout.magnet)
    return _information(layout, jac, valid).reshape(shape + (unk.n, unk.n))


def _information(layout: Layout, jac, valid=None) -> np.ndarray:
    """Fisher information ``(F, n, n)`` from the Jacobian ``jac`` (F, S, 3, n) of the readings (T per
    unit parameter) and the layout's noise per sensor axis; ``valid`` (S,) bool restricts the sensors."""
    w = 1.0 / layout.noise  # (S, 3): per sensor axis
    if valid is not None:
        w = w * np.asarray(valid, bool)[:, None]
    J = (jac * w[None, :, :, None]).reshape(jac.shape[0], -1, jac.shape[-1])
    return normal_matrix(J)


def crlb(layout: Layout, position, axis, **kw) -> Bound:
    """Cramér-Rao bound at the given poses; keywords as :func:`fisher_information`."""
    info = fisher_information(layout, position, axis, **kw)
    with np.errstate(all="ignore"):
        cov = np.linalg.pinv(info, hermitian=True)
        # a singular information matrix means some parameter is not determined at all
        singular = np.linalg.matrix_rank(info, hermitian=True) < info.shape[-1]
    cov = np.where(singular[..., None, None], np.inf, cov)
    var_p = np.einsum("...ii->...i", cov[..., :3, :3])
    return Bound(
        covariance=cov,
        position_rms=np.sqrt(var_p.sum(axis=-1)),
        angle_rms=np.sqrt(cov[..., 3, 3] + cov[..., 4, 4]),
        position_std=np.sqrt(var_p),
    )


def fibonacci_hemisphere(n: int):
    """``n`` nearly uniform unit vectors on the upper hemisphere (z ≥ 0), shape (n, 3)."""
    k = np.arange(n) + 0.5
    z = 1.0 - k / n  # uniform in z on [0, 1]
    phi = np.pi * (1 + 5**0.5) * k
    s = np.sqrt(1 - z * z)
    return np.column_stack([s * np.cos(phi), s * np.sin(phi), z])


def worst_case_crlb(layout: Layout, position, *, n_axes: int = 64, **kw):
    """Largest bound over magnet axes (the 3 array axes and ``n_axes`` on a hemisphere) at each position (..., 3).

    Returns
    -------
    position_rms, angle_rms : ndarray, shape (...)
        Worst-case bounds (m, rad); each maximized separately over the axes.
    worst_axis : ndarray, shape (..., 3)
        Axis giving the worst position bound.
    """
    position = np.asarray(position, float)
    axes = np.vstack([np.eye(3), fibonacci_hemisphere(n_axes)])  # the array axes are common worst cases
    n_axes = axes.shape[0]
    P = np.broadcast_to(position[..., None, :], position.shape[:-1] + (n_axes, 3))
    b = crlb(layout, P, np.broadcast_to(axes, P.shape), **kw)
    i = np.argmax(b.position_rms, axis=-1)
    return b.position_rms.max(axis=-1), b.angle_rms.max(axis=-1), axes[i]


def dipole_bias(layout: Layout, position, axis) -> np.ndarray:
    """Position error (...) m of a point-dipole fit to the exact, noise-free field of ``layout``'s finite magnet.

    The model error a dipole fit makes where the magnet's size matters: compare it with the bound
    (:func:`crlb`) to see where ``[magnet] model`` must be the finite one. Zero for a dipole layout.
    """
    import dataclasses

    from magloc.localize.fit.dipole import to_sensor_frame
    from magloc.localize.fit.magnet_models import magnet_field
    from magloc.localize.fit.solver import levenberg_marquardt

    position = np.asarray(position, float)
    shape = position.shape[:-1]
    pos = position.reshape(-1, 3)
    ax = np.broadcast_to(np.asarray(axis, float), position.shape).reshape(-1, 3)
    ax = ax / np.linalg.norm(ax, axis=-1, keepdims=True)
    spec = layout.magnet
    if spec.model == "dipole":
        return np.zeros(shape)
    field = to_sensor_frame(magnet_field(spec, layout.positions, pos, ax), layout.rotations)
    dip = layout.replace(magnets=(dataclasses.replace(spec, model="dipole", dimensions=()),))
    sol = levenberg_marquardt(dip, field, pos, ax, xtol=1e-6, max_iter=100)
    return np.linalg.norm(sol.position - pos, axis=1).reshape(shape)


def joint_bound(
    layout: Layout, position, axis, *, fit_moment=False, fit_background=False, group_background=False, valid=None
):
    """Joint Cramér-Rao bound of the K magnets of ``layout`` at ``position``/``axis`` (..., K, 3) (m, unit).

    ``fit_moment``, ``fit_background``, ``group_background`` and ``valid`` as :func:`fisher_information`
    (the unknowns of :func:`magloc.localize.fit.joint.solve_joint`).

    Returns
    -------
    position_rms, angle_rms : ndarray, shape (..., K)
        Each magnet's bound in the joint fit (m, rad).
    inflation : ndarray, shape (..., K)
        ``position_rms`` over the bound with the other magnets' poses known (≥ 1): how much the
        other magnets cost this one (:mod:`magloc.localize.fit.joint` flags > 4 as too close).
    """
    from magloc.localize.fit.superposition import block_size, predict_joint_and_jacobian

    position = np.asarray(position, float)
    shape = position.shape[:-2]
    K = layout.n_magnets
    pos = position.reshape(-1, K, 3)
    ax = np.broadcast_to(np.asarray(axis, float), position.shape).reshape(-1, K, 3)
    ax = ax / np.linalg.norm(ax, axis=-1, keepdims=True)
    F = pos.shape[0]
    unk = Unknowns.for_layout(layout, fit_moment, fit_background, group_background)
    bg = np.zeros((F, 3 * unk.n_groups)) if fit_background else None
    _, jac = predict_joint_and_jacobian(layout, pos, ax, np.broadcast_to(layout.moments, (F, K)), bg, unk)
    info = _information(layout, jac, valid)
    b = block_size(unk)
    with np.errstate(all="ignore"):
        cov = np.linalg.pinv(info, hermitian=True)
        # singular (two magnets at one point, say): some parameter is not determined at all, as in crlb
        singular = np.linalg.matrix_rank(info, hermitian=True) < info.shape[-1]
        cov[singular] = np.inf
        pr, ar, inf = (np.empty((F, K)) for _ in range(3))
        for k in range(K):
            sl = slice(b * k, b * k + b)
            c = cov[:, sl, sl]
            alone = np.linalg.pinv(info[:, sl, sl], hermitian=True)
            pr[:, k] = np.sqrt(np.einsum("fii->f", c[:, :3, :3]))
            ar[:, k] = np.sqrt(c[:, 3, 3] + c[:, 4, 4])
            inf[:, k] = pr[:, k] / np.sqrt(np.einsum("fii->f", alone[:, :3, :3]))
    return pr.reshape(shape + (K,)), ar.reshape(shape + (K,)), inf.reshape(shape + (K,))


def load_solvable_layout(path) -> Layout:
    """:func:`magloc.layout.load_layout`, then :func:`check_layout`: a layout file the fit can use."""
    layout = load_layout(path)
    check_layout(layout, str(path))
    return layout


def check_layout(layout, source: str = "layout") -> None:
    """Refuse a layout that cannot determine a 5-DOF pose anywhere (InputError naming ``source``)."""
    p = layout.positions
    if layout.n_sensors < 2 or float(np.max(np.ptp(p, axis=0))) < 1e-6:
        raise InputError(
            f"{source}: the sensors are all at one point ({layout.n_sensors} sensor(s)); a pose cannot be "
            "determined: give at least two sensors at different positions"
        )
    span = float(np.max(np.ptp(p, axis=0)))
    centre = p.mean(axis=0)
    # Probe points around the array, off its symmetry planes, with several axes: the information
    # must have full rank (5) at some of them, or no fit can determine the pose.
    probes = centre + span * np.array([[0.31, 0.17, 0.83], [-0.23, 0.41, -0.67], [0.57, -0.29, 0.11]])
    axes = fibonacci_hemisphere(4)
    best = 0
    for q in probes:
        info = fisher_information(layout, np.broadcast_to(q, axes.shape), axes)
        s = np.linalg.svd(info, compute_uv=False)  # (A, 5)
        rank = (s > s[:, :1] * 1e-10).sum(axis=1)
        best = max(best, int(rank.max()))
    if best < 5:
        raise InputError(
            f"{source}: the sensor geometry cannot determine a pose (Fisher information of rank {best} of 5 "
            "around the array): spread the sensors out"
        )
