"""Forward model for K magnets at once: the sum of each magnet's field, computed by its own model.

The joint parameter vector of one frame is magnet-major: for each magnet ``k`` the block
``x, y, z, t1, t2`` (m, rad; the tangent-plane axis step of :mod:`magloc.localize.fit.unknowns`), then its
``moment`` (A·m²) when moments are fitted, and after all K blocks the uniform background
``bx, by, bz`` (T, array frame) when that is fitted, or one such triple per sensor group
(``Unknowns.groups``, as for one magnet: :mod:`magloc.localize.fit.unknowns`). :func:`joint_names` gives the names.

Each magnet's field comes from its :class:`magloc.localize.fit.magnet_models.MagnetSpec` ``model``
(:func:`magloc.localize.fit.magnet_models.pose_jacobian`); when all K are point dipoles they are evaluated for
all F frames in one vectorized call.
"""

from __future__ import annotations

import numpy as np

from magloc.localize.fit.dipole import dipole_field, jacobian_to_sensor_frame, to_sensor_frame
from magloc.localize.fit.magnet_models import magnet_field, pose_jacobian
from magloc.localize.fit.unknowns import Unknowns

__all__ = ["block_size", "each_field", "joint_names", "pose_blocks", "predict_joint", "predict_joint_and_jacobian"]


def block_size(unknowns: Unknowns) -> int:
    """Parameters per magnet block: 5, or 6 with the moment."""
    return 5 + int(unknowns.fit_moment)


def joint_names(K: int, unknowns: Unknowns, labels=None) -> tuple[str, ...]:
    """Names of the joint parameters, ``'<label>.x'`` ... then the background's (``'bx', 'by', 'bz'``, or
    ``'bx.0'`` … per sensor group: :attr:`magloc.localize.fit.unknowns.Unknowns.background_names`)."""
    labels = [str(k) for k in range(K)] if labels is None else list(labels)
    per = ("x", "y", "z", "t1", "t2") + (("moment",) if unknowns.fit_moment else ())
    return tuple(f"{labels[k]}.{p}" for k in range(K) for p in per) + unknowns.background_names


def pose_blocks(layout, position, axis, moment, fit_moment: bool):
    """Each magnet's field and its pose columns, array frame.

    Parameters
    ----------
    layout : Layout
        Its ``magnets`` (K) choose the model per magnet (every model with its exact derivatives).
    position, axis : ndarray, shape (F, K, 3)
        m, unit.
    moment : ndarray, shape (F, K)
        A·m².
    fit_moment : bool

    Returns
    -------
    B : ndarray, shape (F, K, S, 3)
        T.
    cols : ndarray, shape (F, K, S, 3, b)
        The pose block's columns of :func:`magloc.localize.fit.magnet_models.pose_jacobian`, one per magnet.
    """
    if all(m.model == "dipole" for m in layout.magnets):  # one vectorized call for all K
        return pose_jacobian(layout.magnets[0], layout.positions, position, axis, moment, fit_moment)
    parts = [
        pose_jacobian(spec, layout.positions, position[:, k], axis[:, k], moment[:, k], fit_moment)
        for k, spec in enumerate(layout.magnets)
    ]
    return tuple(np.stack([p[i] for p in parts], axis=1) for i in range(2))


def each_field(layout, position, axis, moment):
    """Each magnet's field alone ``(F, K, S, 3)`` T in sensor axes (no background), for ``position``,
    ``axis`` (F, K, 3) and ``moment`` (F, K)."""
    return to_sensor_frame(_array_fields(layout, position, axis, moment), layout.rotations)


def _array_fields(layout, position, axis, moment):
    """Each magnet's field ``(F, K, S, 3)`` T in the array frame."""
    if all(m.model == "dipole" for m in layout.magnets):
        return dipole_field(layout.positions, position, axis, moment)
    return np.stack(
        [
            magnet_field(spec, layout.positions, position[:, k], axis[:, k], moment[:, k])
            for k, spec in enumerate(layout.magnets)
        ],
        axis=1,
    )


def predict_joint(layout, position, axis, moment, background=None):
    """Summed readings ``(F, S, 3)`` T in sensor axes for magnets at ``position``/``axis`` (F, K, 3)."""
    B = _array_fields(layout, position, axis, moment).sum(axis=1)
    if background is not None:
        B = B + np.asarray(background)[:, None, :]
    return to_sensor_frame(B, layout.rotations)


def predict_joint_and_jacobian(layout, position, axis, moment, background, unknowns: Unknowns):
    """Summed readings and their Jacobian with respect to the joint parameter vector.

    Parameters
    ----------
    position, axis : ndarray, shape (F, K, 3)
    moment : ndarray, shape (F, K)
    background : ndarray, shape (F, 3) or (F, 3G) or None
        T, array frame (one triple per sensor group with ``unknowns.groups``).
    unknowns : Unknowns

    Returns
    -------
    pred : ndarray, shape (F, S, 3)
        T, sensor axes.
    jac : ndarray, shape (F, S, 3, N)
        ``N = K · block_size + 3G`` columns (``G = unknowns.n_groups``) in the order of :func:`joint_names`.
    """
    B, blocks = pose_blocks(layout, position, axis, moment, unknowns.fit_moment)  # (F, K, S, 3, b)
    F, K = position.shape[:2]
    S = B.shape[2]
    jac = blocks.transpose(0, 2, 3, 1, 4).reshape(F, S, 3, -1)  # magnet-major columns
    Bsum = unknowns.add_background(B.sum(axis=1), background)
    jac = unknowns.with_background_columns(jac)
    return to_sensor_frame(Bsum, layout.rotations), jacobian_to_sensor_frame(jac, layout.rotations)
