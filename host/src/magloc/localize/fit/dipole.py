"""Point-dipole forward model of the magnet and its analytic Jacobian (paper eqs. 1-4).

SI units throughout: positions in m, fields in T, moments in A·m². The field of a dipole with
moment ``m`` (A·m²) and unit axis ``u`` (south to north pole) at ``p``, seen at a sensor at ``s``, is

    B = μ0 m / (4π) · (3 (u·r) r / |r|⁵ − u / |r|³),   r = s − p.

Every function is vectorized over a batch of magnet states (leading ``...`` axes) and over the
``S`` sensors. The field is expressed in the *array frame*; :func:`to_sensor_frame` turns it into
what each sensor measures when the sensors are mounted rotated.

Examples
--------
>>> import numpy as np
>>> B = dipole_field(np.array([[0.0, 0.0, 0.0]]), np.array([0.0, 0.0, 0.03]),
...                  np.array([0.0, 0.0, 1.0]), 6.5e-3)
>>> B.shape
(1, 3)
>>> round(float(B[0, 2]) * 1e6, 3)  # µT, on the axis: μ0 m / (2π z³)
48.148
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "MU0",
    "dipole_field",
    "dipole_jacobian",
    "dipole_pose_jacobian",
    "moment_from_cylinder",
    "jacobian_to_sensor_frame",
    "to_sensor_frame",
]

MU0 = 4e-7 * np.pi  # T·m/A; the 2019 SI value differs by 1e-10, far below any sensor noise
DIPOLE_K = MU0 / (4 * np.pi)  # = 1e-7 T·m/A


def moment_from_cylinder(remanence: float, diameter: float, length: float) -> float:
    """Magnetic moment of a uniformly magnetized cylinder.

    Parameters
    ----------
    remanence : float
        Remanent flux density Br in T.
    diameter, length : float
        Cylinder size in m.

    Returns
    -------
    float
        Moment ``Br · V / μ0`` in A·m² (a 2 mm × 2 mm N45 cylinder, Br = 1.3 T, gives 6.5e-3).
    """
    volume = np.pi * (diameter / 2.0) ** 2 * length
    return float(remanence * volume / MU0)


def _geometry(sensor_pos, magnet_pos):
    s = np.asarray(sensor_pos, dtype=float)
    p = np.asarray(magnet_pos, dtype=float)
    r = s - p[..., None, :]  # (..., S, 3)
    r2 = np.einsum("...i,...i->...", r, r)
    inv_r = 1.0 / np.sqrt(r2)  # faster than np.linalg.norm
    return r, inv_r


def dipole_field(sensor_pos, magnet_pos, axis, moment):
    """Field of a point dipole at each sensor, in the array frame.

    Parameters
    ----------
    sensor_pos : ndarray, shape (S, 3)
        Sensor positions in m.
    magnet_pos : ndarray, shape (..., 3)
        Magnet centre in m.
    axis : ndarray, shape (..., 3)
        Unit vector from the south to the north pole (not re-normalized here).
    moment : float or ndarray, shape (...)
        Magnitude of the moment in A·m².

    Returns
    -------
    ndarray, shape (..., S, 3)
        Flux density in T.
    """
    r, inv_r = _geometry(sensor_pos, magnet_pos)
    u = np.asarray(axis, dtype=float)[..., None, :]
    k = DIPOLE_K * np.asarray(moment, dtype=float)[..., None, None]
    inv_r3 = inv_r[..., None] ** 3
    ur = np.einsum("...i,...i->...", u, r)[..., None]
    return k * (3.0 * ur * r * inv_r[..., None] ** 2 - u) * inv_r3


def dipole_jacobian(sensor_pos, magnet_pos, axis, moment):
    """Field and its analytic derivatives with respect to the magnet's position, axis and moment.

    Parameters
    ----------
    sensor_pos, magnet_pos, axis, moment
        As :func:`dipole_field`: sensors (S, 3) and magnet centre (..., 3) in m, unit axis (..., 3) from
        the south to the north pole, moment (...) in A·m².

    Returns
    -------
    B : ndarray, shape (..., S, 3)
        Field in T (as :func:`dipole_field`).
    dB_dpos : ndarray, shape (..., S, 3, 3)
        ``dB_dpos[..., s, i, j] = ∂B_i / ∂p_j`` in T/m (p = magnet position).
    dB_daxis : ndarray, shape (..., S, 3, 3)
        ``∂B_i / ∂u_j`` in T, treating the three axis components as free (the field is linear in u;
        the unit-norm constraint is applied by the parametrization, see :mod:`magloc.localize.fit.unknowns`).
    dB_dmoment : ndarray, shape (..., S, 3)
        ``∂B / ∂m`` in T/(A·m²), equal to ``B / m``.
    """
    r, inv_r = _geometry(sensor_pos, magnet_pos)
    u = np.asarray(axis, dtype=float)[..., None, :]
    m = np.asarray(moment, dtype=float)
    k = (DIPOLE_K * m)[..., None, None]
    inv_r2 = (inv_r**2)[..., None]
    inv_r3 = (inv_r**3)[..., None]
    ur = np.einsum("...i,...i->...", u, r)[..., None]  # (..., S, 1)
    unit_field = (3.0 * ur * r * inv_r2 - u) * inv_r3  # field per unit k
    B = k * unit_field
    eye = np.eye(3)
    rr = r[..., :, None] * r[..., None, :]  # (..., S, 3, 3)
    # ∂B_i/∂u_j = k (3 r_i r_j / R^5 − δ_ij / R^3)
    dB_daxis = k[..., None] * (3.0 * rr * inv_r2[..., None] - eye) * inv_r3[..., None]
    # ∂B_i/∂r_j = k [3 (u_j r_i + (u·r) δ_ij + u_i r_j) / R^5 − 15 (u·r) r_i r_j / R^7]
    ur2 = ur[..., None]
    dB_dr = (
        3.0 * (r[..., :, None] * u[..., None, :] + u[..., :, None] * r[..., None, :] + ur2 * eye)
        - 15.0 * ur2 * rr * inv_r2[..., None]
    ) * (k * inv_r3 * inv_r2)[..., None]
    dB_dmoment = DIPOLE_K * unit_field
    return B, -dB_dr, dB_daxis, np.broadcast_to(dB_dmoment, B.shape)


def dipole_pose_jacobian(sensor_pos, magnet_pos, axis, moment, fit_moment: bool, basis):
    """Field ``(..., S, 3)`` T and its pose columns ``(..., S, 3, 5 or 6)`` for a point dipole.

    The columns of :func:`magloc.localize.fit.magnet_models.pose_jacobian` (must match its order): ``∂B/∂(x, y, z)``
    of the magnet's position (T/m), ``∂B/∂(t1, t2)`` along the tangent basis ``basis = (e1, e2)``
    (..., 3) of :func:`magloc.localize.fit.sphere.tangent_basis` (T/rad), then ``∂B/∂m = B/m`` with
    ``fit_moment``. Built from per-sensor scalars: the 3×3 axis derivative of
    :func:`dipole_jacobian` is never formed, since the field is linear in ``u`` and its derivative
    along ``e`` is the field of a dipole pointing along ``e``.
    """
    r, inv_r = _geometry(sensor_pos, magnet_pos)
    u = np.asarray(axis, dtype=float)[..., None, :]
    inv2 = inv_r * inv_r
    a3 = (DIPOLE_K * np.asarray(moment, dtype=float))[..., None] * inv2 * inv_r  # k / R³, (..., S)
    ur = np.einsum("...i,...i->...", u, r)
    cols = np.empty(r.shape + (5 + int(fit_moment),))
    B = a3[..., None] * ((3.0 * ur * inv2)[..., None] * r - u)
    # ∂B_i/∂p_j = −(3k/R⁵) [r_i (u_j − 5 (u·r) r_j / R²) + u_i r_j + (u·r) δ_ij]
    v = u - (5.0 * ur * inv2)[..., None] * r
    P = cols[..., :3]
    np.multiply(r[..., :, None], v[..., None, :], out=P)
    P += u[..., :, None] * r[..., None, :]
    P += ur[..., None, None] * np.eye(3)
    P *= (-3.0 * a3 * inv2)[..., None, None]
    for c, e in ((3, basis[0]), (4, basis[1])):
        e = np.asarray(e, dtype=float)[..., None, :]
        er = np.einsum("...i,...i->...", e, r)
        cols[..., c] = a3[..., None] * ((3.0 * er * inv2)[..., None] * r - e)
    if fit_moment:
        cols[..., 5] = B / np.asarray(moment, dtype=float)[..., None, None]
    return B, cols


def to_sensor_frame(field, rotations):
    """Express array-frame field vectors in each sensor's own axes.

    Parameters
    ----------
    field : ndarray, shape (..., S, 3)
        Fields in the array frame, T.
    rotations : ndarray, shape (S, 3, 3) or None
        ``rotations[s]`` has as rows the sensor's x, y and z axes written in the array frame, so it
        maps array-frame components to sensor components: ``b_sensor = R_s @ b_array``. ``None``
        means every sensor is aligned with the array (the result is ``field`` itself).

    Returns
    -------
    ndarray, shape (..., S, 3)
    """
    if rotations is None:
        return field
    return np.einsum("sij,...sj->...si", np.asarray(rotations, dtype=float), field)


def jacobian_to_sensor_frame(jac, rotations):
    """Rotate Jacobian blocks ``(..., S, 3, k)`` (rows = field components) like :func:`to_sensor_frame`."""
    if rotations is None:
        return jac
    return np.einsum("sij,...sjk->...sik", np.asarray(rotations, dtype=float), jac)
