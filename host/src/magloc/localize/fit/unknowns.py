"""The fit's unknowns: a 5-DOF pose with the unit-axis constraint built in (paper eq. 5), plus options.

Parameter vector, per frame, in this order:

==========  =====  ================================================================
name        unit   meaning
==========  =====  ================================================================
x, y, z     m      magnet centre in the array frame
t1, t2      rad    axis step in the tangent plane of the current axis (see below)
moment      A·m²   magnitude of the moment — only with ``fit_moment=True``
bx, by, bz  T      uniform background field in the array frame — only with ``fit_background=True``;
                   with ``groups``, one such triple per sensor group (``bx.0, by.0, bz.0, bx.1, …``)
==========  =====  ================================================================

The axis lives on the unit sphere. Rather than spherical angles (singular at the poles), each
Levenberg-Marquardt step is taken in the tangent plane at the current axis ``u`` with an orthonormal
basis ``(e1, e2)`` and mapped back onto the sphere by the exponential map
``u' = cos|t| u + sin|t| (t1 e1 + t2 e2)/|t|``; so ``|u'| = 1`` exactly and the two angle
parameters are rotations in radians. The covariance of ``(t1, t2)`` is the axis covariance in
rad², and its trace is the mean squared angle between the estimated and the true axis.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from magloc.localize.fit.dipole import jacobian_to_sensor_frame, to_sensor_frame
from magloc.localize.fit.magnet_models import MagnetSpec, magnet_field, pose_jacobian
from magloc.localize.fit.sphere import exp_axis

__all__ = [
    "Unknowns",
    "positive_moments",
    "predict",
    "predict_and_jacobian",
    "retract",
    "start_params",
]


@dataclass(frozen=True)
class Unknowns:
    """Which quantities the fit estimates besides the 5-DOF pose.

    Attributes
    ----------
    fit_moment : bool
        Estimate the moment magnitude (otherwise the layout's value is used).
    fit_background : bool
        Estimate a uniform background field (3 components, array frame) per frame.
    groups : tuple of int
        With ``fit_background``: each sensor's group (layout order, ``Layout.group_index``), one uniform
        background per group and frame (a drift shared by a kind of sensor); empty: one for all sensors.
    """

    fit_moment: bool = False
    fit_background: bool = False
    groups: tuple = ()

    @classmethod
    def for_layout(cls, layout, fit_moment: bool = False, fit_background: bool = False, per_group: bool = True):
        """The unknowns for ``layout``: with ``fit_background`` and ``per_group``, one background per
        sensor group when the layout names more than one (its ``group`` keys)."""
        groups = ()
        if fit_background and per_group and len(layout.group_names) > 1:
            groups = tuple(int(g) for g in layout.group_index)
        return cls(fit_moment=fit_moment, fit_background=fit_background, groups=groups)

    @property
    def n_groups(self) -> int:
        """Background triples per frame (0 without a background)."""
        return (max(self.groups) + 1 if self.groups else 1) if self.fit_background else 0

    @property
    def n(self) -> int:
        """Number of parameters per frame: 5, + 1 with the moment, + 3 per background group."""
        return 5 + int(self.fit_moment) + 3 * self.n_groups

    @property
    def names(self) -> tuple[str, ...]:
        """Parameter names in vector order."""
        return ("x", "y", "z", "t1", "t2") + (("moment",) if self.fit_moment else ()) + self.background_names

    @property
    def background_names(self) -> tuple[str, ...]:
        """The background's parameter names: ``bx, by, bz``, or ``bx.0, by.0, bz.0, bx.1, …`` per group."""
        if not self.fit_background:
            return ()
        if not self.groups:
            return ("bx", "by", "bz")
        return tuple(f"b{c}.{g}" for g in range(self.n_groups) for c in "xyz")

    def background_columns(self, n_sensors: int) -> np.ndarray:
        """``∂B_s/∂b`` (S, 3, 3G): the background's Jacobian columns in the array frame."""
        idx = np.asarray(self.groups, int) if self.groups else np.zeros(n_sensors, int)
        cols = np.zeros((n_sensors, 3, 3 * self.n_groups))
        for c in range(3):
            cols[np.arange(n_sensors), c, 3 * idx + c] = 1.0
        return cols

    def background_field(self, background, n_sensors: int):
        """Per-sensor background ``(F, S, 3)`` T from the parameters ``(F, 3G)`` (array frame)."""
        b = np.asarray(background, float)
        if not self.groups:
            return np.broadcast_to(b.reshape(-1, 1, 3), (b.shape[0], n_sensors, 3))
        return b.reshape(b.shape[0], -1, 3)[:, np.asarray(self.groups, int), :]

    def add_background(self, B, background):
        """``B`` (F, S, 3) T plus the background parameters ``background`` (F, 3G) (array frame; None: ``B``)."""
        if background is None:
            return B
        return B + (self.background_field(background, B.shape[-2]) if self.groups else background[:, None, :])

    def with_background_columns(self, jac):
        """``jac`` (F, S, 3, n) with the background's columns (:meth:`background_columns`) appended when fitted."""
        if not self.fit_background:
            return jac
        cols = self.background_columns(jac.shape[-3])
        return np.concatenate([jac, np.broadcast_to(cols, jac.shape[:-1] + cols.shape[-1:])], axis=-1)


_DIPOLE = MagnetSpec(moment=1.0)  # the point dipole; its field takes the moment passed in


def start_params(shape, position, axis, moment, background, unknowns: Unknowns) -> dict:
    """Validated copies of a fit's starting values, as the parameter dict of
    :func:`magloc.localize.fit.lm.iterate`.

    ``shape`` is ``(F,)`` for one magnet, ``(F, K)`` for K (:mod:`magloc.localize.fit.superposition`' order):
    ``position`` and ``axis`` (normalized here) reshape to ``shape + (3,)`` (m, unit), ``moment``
    broadcasts to ``shape`` (A·m²); ``background`` (F, 3G) T (G background groups, 1 without
    ``unknowns.groups``), zeros when fitted but not given, None when neither fitted nor given.
    """
    ax = np.array(axis, dtype=float).reshape(shape + (3,))
    ax /= np.linalg.norm(ax, axis=-1, keepdims=True)
    mom = np.broadcast_to(np.asarray(moment, dtype=float), shape).copy()
    bg = None
    if unknowns.fit_background or background is not None:
        nb = 3 * max(unknowns.n_groups, 1)
        bg = np.zeros((shape[0], nb)) if background is None else np.array(background, float).reshape(shape[0], nb)
    pos = np.array(position, dtype=float).reshape(shape + (3,))
    return {"position": pos, "axis": ax, "moment": mom, "background": bg}


def retract(unknowns: Unknowns):
    """``retract(p, step)`` of :func:`magloc.localize.fit.lm.iterate`: the parameters of
    :func:`start_params` moved by ``step`` (F, n): per magnet block the position, the axis by
    :func:`exp_axis` and the moment, then the background."""
    b = 5 + int(unknowns.fit_moment)

    def moved(p, step):
        shape = p["moment"].shape  # (F,) or (F, K)
        nb = b * int(np.prod(shape[1:]))
        blk = step[:, :nb].reshape(shape + (b,))
        mom, bg = p["moment"], p["background"]
        if unknowns.fit_moment:
            mom = mom + blk[..., 5]
        if unknowns.fit_background:
            bg = bg + step[:, nb:]
        pos, ax = p["position"] + blk[..., :3], exp_axis(p["axis"], blk[..., 3:5])
        return {"position": pos, "axis": ax, "moment": mom, "background": bg}

    return moved


def positive_moments(p: dict) -> None:
    """A fitted negative moment is the flipped axis: make it positive, flipping the axis (in place)."""
    neg = p["moment"] < 0
    p["moment"][neg] *= -1
    p["axis"][neg] *= -1


def predict(sensor_pos, rotations, position, axis, moment, background=None, magnet=None):
    """What each sensor reads, ``(..., S, 3)`` T in sensor axes: the magnet's field plus background.

    ``magnet`` (:class:`magloc.localize.fit.magnet_models.MagnetSpec`) picks the field model; ``None`` is the dipole.
    """
    B = magnet_field(magnet or _DIPOLE, sensor_pos, position, axis, moment)
    if background is not None:
        B = B + np.asarray(background)[..., None, :]
    return to_sensor_frame(B, rotations)


def predict_and_jacobian(sensor_pos, rotations, position, axis, moment, background, unknowns, magnet=None):
    """Predicted readings and their Jacobian with respect to the parameter vector.

    Parameters
    ----------
    sensor_pos : ndarray, shape (S, 3)
        m.
    rotations : ndarray, shape (S, 3, 3) or None
        Array→sensor rotations (see :func:`magloc.localize.fit.dipole.to_sensor_frame`).
    position, axis : ndarray, shape (F, 3)
        m, unit.
    moment : ndarray, shape (F,)
        A·m².
    background : ndarray, shape (F, 3) or (F, 3G) or None
        T, array frame (one triple per group with ``unknowns.groups``).
    unknowns : Unknowns
    magnet : MagnetSpec or None
        Field model (``None``: point dipole); every model's derivatives are analytic
        (:func:`magloc.localize.fit.magnet_models.pose_jacobian` for the finite ones).

    Returns
    -------
    pred : ndarray, shape (F, S, 3)
        T, sensor axes.
    jac : ndarray, shape (F, S, 3, n)
        ``∂pred / ∂params`` in the units of the table in the module docstring.
    """
    B, block = pose_jacobian(
        _DIPOLE if magnet is None else magnet, sensor_pos, position, axis, moment, unknowns.fit_moment
    )
    B = unknowns.add_background(B, background)
    jac = unknowns.with_background_columns(block)
    return to_sensor_frame(B, rotations), jacobian_to_sensor_frame(jac, rotations)
